"""Gyro offset while walking: the gait is periodic, so over each gait cycle the
integrated gyro must match the accelerometer's change of mean lean; the calibration's
walking estimate follows a drifting x/y offset although the robot never stands still."""
from __future__ import annotations

import math

import numpy as np
import pytest

from robots.sensing.gyro_calibration import GyroCalibrationParams, GyroCalibrator
from robots.sensing.imu_synthetic import circle_walk

BIAS = np.array([0.02, -0.015, 0.01])      # rad/s at t = 0
DRIFT = np.array([3e-4, 2e-4, -2e-4])      # rad/s per s (match/bench/robot_sensing.py's drift)
SWAY = 2.0                                 # m/s^2 sideways, the gait's (about 0.2 rad of tilt)
STAND = 5.0                                # s standing first (INITIAL / SET)


def _walk(seconds: float, speed: float, seed: int):
    """STAND s standing still (the calibration learns all three axes), then walking."""
    rng = np.random.default_rng(seed)
    stand = circle_walk(duration=STAND, speed=0.0, turn_rate=0.0, rock_roll=0.0, rock_pitch=0.0, rng=rng)
    walk = circle_walk(duration=seconds, speed=speed, turn_rate=0.0, rng=rng)
    both = {f: np.concatenate([getattr(stand, f), getattr(walk, f)])
            for f in ("roll", "pitch", "gyro", "accel", "fsr_left", "fsr_right")}
    stand_fsr = np.full((len(stand.roll), 4), 12.5)          # both feet loaded
    both["fsr_left"][:len(stand.roll)] = stand_fsr
    both["fsr_right"][:len(stand.roll)] = stand_fsr
    traj = type(walk)(walk.dt, both["roll"], both["pitch"], None, None, both["gyro"], both["accel"],
                      None, both["fsr_left"], both["fsr_right"])
    t = np.arange(len(traj.roll)) * traj.dt
    gyro = traj.gyro + BIAS + np.outer(t, DRIFT)
    w_gait = 2.0 * math.pi * 2.0 / 2.0
    accel = traj.accel.copy()
    walking = t >= STAND
    accel[walking, 1] += SWAY * np.sin(w_gait * t[walking] + 0.7)   # the sway the accelerometer feels
    return traj, t, gyro, accel


def _run(cal: GyroCalibrator, traj, gyro, accel, tilt_from_truth: bool):
    out = []
    for i in range(len(gyro)):
        tilt = (traj.roll[i], traj.pitch[i]) if tilt_from_truth else None
        out.append(cal.step(gyro[i], accel[i], traj.fsr_left[i], traj.fsr_right[i], traj.dt, tilt).offset)
    return np.array(out)


@pytest.mark.parametrize("speed", [0.0, 0.15])
def test_walking_estimate_follows_a_drifting_offset(speed):
    traj, t, gyro, accel = _walk(60.0, speed, seed=3)
    off = _run(GyroCalibrator(), traj, gyro, accel, tilt_from_truth=True)
    truth = BIAS + np.outer(t, DRIFT)
    err = np.abs(off[:, :2] - truth[:, :2])
    after = t > STAND + 20.0
    # x/y within 3.5 mrad/s from 20 s into the walk, 2 on average (measured 3.1 and
    # 1.7: the slope over a few cycles lags a drifting offset by ~3 s, and the yaw
    # offset's own drift, 12 mrad/s by the end, leaks in through the 0.1 rad lean); held,
    # the error grows to the drift over the walk, 18 and 12 mrad/s
    assert err[after].max() < 0.0035, err[after].max(axis=0)
    assert err[after].mean() < 0.002
    held = np.abs(DRIFT[:2] * 60.0)
    assert (err[-1] < held / 4).all()
    # the yaw offset has no reference while walking: held at what standing found
    stood = int(STAND / traj.dt)
    assert abs(off[-1, 2] - off[stood - 1, 2]) < 1e-9


def test_without_walking_estimate_the_offset_is_held():
    traj, t, gyro, accel = _walk(30.0, 0.15, seed=4)
    off = _run(GyroCalibrator(GyroCalibrationParams(walk=False)), traj, gyro, accel, tilt_from_truth=True)
    stood = int(STAND / traj.dt)
    # never still while walking: nothing learnt (the old behaviour), the drift not followed
    assert np.abs(off[-1] - off[stood - 1]).max() < 1e-9
    truth = BIAS + DRIFT * t[-1]
    assert (np.abs(off[-1, :2] - truth[:2]) > 0.8 * np.abs(DRIFT[:2]) * 30.0).all()


def test_walking_estimate_uses_the_accelerometer_lean_without_a_tilt():
    traj, t, gyro, accel = _walk(40.0, 0.15, seed=5)
    off = _run(GyroCalibrator(), traj, gyro, accel, tilt_from_truth=False)
    truth = BIAS + np.outer(t, DRIFT)
    after = t > STAND + 20.0
    assert np.abs(off[after, :2] - truth[after, :2]).max() < 0.004


def test_bad_walking_parameters_are_rejected_naming_the_field():
    with pytest.raises(ValueError, match="walk_span_cycles: 0"):
        GyroCalibrationParams(walk_span_cycles=0)
    with pytest.raises(ValueError, match="cycle_min, cycle_max: 2.0, 1.0"):
        GyroCalibrationParams(cycle_min=2.0, cycle_max=1.0)
