"""The body state's wiring of the Kalman filter: a filter that has left its range (after a
fall its linearised model diverges, and the measured noise values blend the accelerometer
in only over seconds) is restarted from the complementary filter."""
from __future__ import annotations

import pytest

from robots.interface import CONTROL_DT
from robots.motion.sim_harness import stance_harness
from robots.sensing.body_state import BodyStateEstimator


def test_a_diverged_kalman_filter_is_restarted_from_the_complementary_one():
    h, _ = stance_harness()
    est = BodyStateEstimator()
    for _ in range(100):
        b = est.step(h.sensor_frame(), CONTROL_DT)
    assert b.roll == pytest.approx(b.complementary_roll, abs=0.01)
    est.kalman._kf["roll"].x0 = 3.0           # as after a fall: far from any tilt
    b = est.step(h.sensor_frame(), CONTROL_DT)
    assert b.roll == b.complementary_roll      # not the diverged value ...
    b = est.step(h.sensor_frame(), CONTROL_DT)
    assert b.roll == pytest.approx(b.complementary_roll, abs=0.01)   # ... and the filter restarted
    assert b.roll != b.complementary_roll      # the Kalman filter's own estimate again
