"""The walk's per-foot FSR check (robots/sensing/fsr_faults.py, FootLoadCheck)."""
from __future__ import annotations

import math

from robots.sensing.fsr_faults import FootLoadCheck, FootLoadParams, FsrFaultDetector, FsrFaultParams

HALF = (6.5, 6.5, 6.5, 6.5)   # N per FSR: half the robot's weight on a foot


def test_the_foot_check_and_the_sensor_detector_share_one_range():
    p, d = FootLoadParams(), FsrFaultParams()
    assert (p.min_force, p.max_force) == (d.min_force, d.max_force)
    for bad in (d.max_force + 0.5, d.min_force - 0.5, math.nan):
        check, detector = FootLoadCheck(), FsrFaultDetector()
        reading = (bad, 6.5, 6.5, 6.5)
        assert check.step(reading, HALF, walking=False, dt=0.01) == (False, True)
        assert detector.step(reading, HALF)[0] is True
    check = FootLoadCheck()
    assert check.step((d.max_force, 6.5, 6.5, 6.5), HALF, walking=False, dt=0.01) == (True, True)


def test_a_foot_whose_fsrs_all_freeze_while_walking_is_distrusted_after_stuck_time():
    p = FootLoadParams()
    check = FootLoadCheck(p)
    ticks = round(p.stuck_time / 0.01)
    results = [check.step(HALF, (6.0 + 0.1 * (k % 2),) * 4, walking=True, dt=0.01) for k in range(ticks + 2)]
    assert results[ticks - 2] == (True, True)
    assert results[-1] == (False, True)
    # standing still, the same readings are no evidence
    check = FootLoadCheck(p)
    assert all(check.step(HALF, HALF, walking=False, dt=0.01) == (True, True) for _ in range(2 * ticks))


def test_a_foot_that_reads_nothing_while_the_load_is_missing_is_distrusted():
    p = FootLoadParams()
    check = FootLoadCheck(p)
    light = (1.0, 1.0, 1.0, 1.0)   # far less than the robot's weight
    ticks = round(p.missing_time / 0.01)
    results = [check.step((0.0,) * 4, light, walking=True, dt=0.01) for _ in range(ticks + 2)]
    assert results[0] == (True, True) and results[-1] == (False, True)
    # the swing foot of a walk reads nothing while the other carries the robot: trusted
    check = FootLoadCheck(p)
    full = (13.0, 13.0, 13.0, 13.0)
    assert all(check.step((0.0,) * 4, full, walking=True, dt=0.01)[0] for _ in range(3 * ticks))
