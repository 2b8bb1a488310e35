"""The IMU filters on a simulated Nao (robots/motion/sim_harness.py) with the world's
sensor-noise model (match/bench/robot_sensing.py): turning in a circle, the seed's failure case
(3.4.4), before and after the fix; walking on the spot with pushes, the seed's test of its
Kalman filter (3.4.2): the filter beats the raw readings."""
from __future__ import annotations

import numpy as np

from robots.interface import CONTROL_DT
from match.bench.robot_sensing import SCENARIOS, SETTLE, _errors, estimate_run, record_run


def _run(name: str, seconds: float, seed: int):
    velocity, pushes = SCENARIOS[name]
    run = record_run(velocity, seconds, np.random.default_rng(seed), pushes)
    est, offsets = estimate_run(run)
    mask = np.arange(len(run.imu.roll)) >= run.motion_start + int(round(SETTLE / CONTROL_DT))
    return run, _errors(run, est, mask), offsets


def test_turning_in_a_circle_fixed_filters_beat_the_seed_ones():
    run, r, offsets = _run("turn_in_circle", 5.0, 3)
    assert run.upright.all() and int(np.sum(np.arange(len(run.upright)) >= run.motion_start + 200)) > 250
    seed_c, fixed_c = r["complementary_seed"], r["complementary_fixed"]
    seed_k, fixed_k = r["kalman_seed"], r["kalman"]
    # Measured (docs/sensing.md): roll rate 0.037 -> 0.010-0.013 rad/s, Kalman roll 0.17 ->
    # 0.005 rad: the yaw rate leaks into roll without the Euler transform.
    assert fixed_c["roll_rate_rmse"] < 0.5 * seed_c["roll_rate_rmse"]
    assert fixed_k["roll_rate_rmse"] < 0.5 * seed_k["roll_rate_rmse"]
    assert fixed_k["roll_rmse"] < 0.5 * seed_k["roll_rmse"]
    assert fixed_k["roll_rmse"] < 0.2 * r["raw"]["roll_rmse"]
    assert fixed_c["pitch_rmse"] < 0.02 and fixed_k["pitch_rmse"] < 0.02
    # the gyro offset calibrated while standing is still close after the walk's drift
    assert np.abs(offsets[-1] - run.gyro_bias[-1]).max() < 0.005


def test_walking_on_the_spot_pushed_the_kalman_filter_beats_the_raw_readings():
    """The seed's test (3.4.2): the filtered angle against the accelerometer's (eq. 3.2),
    the filtered rate against the calibrated gyro; 6 s of physics."""
    run, r, _ = _run("walk_on_spot_pushes", 6.0, 4)
    assert len(run.push_ticks) >= 1 and run.upright.all()
    k, raw = r["kalman"], r["raw"]
    # measured: angle 0.003 / 0.008 rad against 0.24 / 0.09; rate 0.010 against 0.017 / 0.012
    assert k["roll_rmse"] < 0.1 * raw["roll_rmse"]
    assert k["pitch_rmse"] < 0.2 * raw["pitch_rmse"]
    assert k["roll_rate_rmse"] < raw["roll_rate_rmse"]
    assert k["pitch_rate_rmse"] < raw["pitch_rate_rmse"]
    # and the measured noise values beat the unmeasured ones on roll (docs/sensing.md)
    assert k["roll_rmse"] < 0.7 * r["kalman_unmeasured"]["roll_rmse"]
