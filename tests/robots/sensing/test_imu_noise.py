"""The IMU Kalman filter's noise values are the simulated IMU's, measured (issue 18): the
bench's noise model is the world's, the world's own SensorNoise on physics readings gives
the filter's gyro noise, a short physics walk gives its accelerometer and process noise,
and the steady-state gain is what those values give."""
from __future__ import annotations

from dataclasses import fields

import numpy as np
import pytest

from match.world.ids import RobotId
from match.world.sensor_noise import SensorNoise, SensorNoiseConfig
from robots.interface import CONTROL_DT
from robots.motion.request import MotionRequest
from robots.motion.sim_harness import stance_harness
from match.bench.robot_sensing import WorldImuNoise, WorldImuNoiseConfig, record_run
from robots.sensing.imu_kalman import UNMEASURED_PARAMS, KalmanImuParams
from robots.sensing.imu_noise import (allan_variance, derive_noise, steady_state_gain,
                                      white_equivalent_std)


def test_the_bench_noise_model_is_the_worlds():
    world = SensorNoiseConfig()
    for f in fields(WorldImuNoiseConfig):
        assert getattr(WorldImuNoiseConfig(), f.name) == getattr(world, f.name), f.name
    # and the same process: the offset after 60 s (drift towards a target + random walk)
    # spreads as the world's does (100 robots each: the std is known to about 10 %)
    rng = np.random.default_rng(0)
    ours = []
    for _ in range(100):
        n = WorldImuNoise(rng)
        for _ in range(60):
            n.apply((0.0, 0.0, 0.0), (0.0, 0.0, 9.81), 1.0)
        ours.append(n.gyro_bias)
    theirs = []
    frame = _frame()
    for i in range(100):
        s = SensorNoise(RobotId(0, 1 + i % 5), seed=i)
        for k in range(61):
            s.apply(frame.__class__(**{**_fields(frame), "sim_time": float(k)}))
        theirs.append(s.gyro_bias)
    assert np.std(ours) == pytest.approx(np.std(theirs), rel=0.2)


def _frame():
    h, _ = stance_harness()
    return h.sensor_frame()


def _fields(frame) -> dict:
    return {f: getattr(frame, f) for f in frame.__struct_fields__}


def test_gyro_noise_of_the_worlds_sensor_model_is_the_filters():
    """20 s of a standing robot in physics through the world's SensorNoise: the gyro's
    white noise (Allan deviation at one tick) is KalmanImuParams.gyro_std."""
    h, runner = stance_harness()
    noise = SensorNoise(RobotId(0, 1), seed=5)
    err = []
    for _ in range(2000):
        sf = h.sensor_frame()
        noisy = noise.apply(sf)
        err.append(np.subtract(noisy.gyro, sf.gyro))
        runner.step(MotionRequest("stand"))
    err = np.array(err)[200:]
    white = np.sqrt(np.mean([allan_variance(err[:, i], CONTROL_DT, CONTROL_DT) for i in range(2)]))
    assert white == pytest.approx(KalmanImuParams().gyro_std, rel=0.05)


def test_kalman_params_are_what_a_short_physics_walk_measures():
    rng = np.random.default_rng(11)
    standing = record_run(None, 10.0, rng, False, stand_first=0.0).imu
    walks = [record_run(v, 8.0, rng, p) for v, p in (((0.001, 0.0, 0.0), True), ((0.2, 0.0, 0.0), False),
                                                      ((0.12, 0.0, 0.7), False))]
    d = derive_noise(standing, [w.imu for w in walks])
    p = KalmanImuParams()
    # 8 s of standing after the skip: the white noise's std is known to 2 % (3 sigma: 6 %)
    assert d.gyro_white_std == pytest.approx(p.gyro_std, rel=0.06)
    # 8 s walks (the bench's are 20 s, five gaits): measured 1.17 / 1.0 / 0.90 / 0.93 of the
    # parameters; the 2 s window's white equivalent is known to about 30 % from 6 s
    assert d.accel_roll_std == pytest.approx(p.accel_roll_std, rel=0.35)
    assert d.accel_pitch_std == pytest.approx(p.accel_pitch_std, rel=0.35)
    assert d.roll_disturbance_std == pytest.approx(p.roll_disturbance_std, rel=0.25)
    assert d.pitch_disturbance_std == pytest.approx(p.pitch_disturbance_std, rel=0.25)
    # the gain the filter settles to is the one the measured values give
    for axis, measured in (("roll", (d.accel_roll_std, d.gyro_white_std, d.roll_disturbance_std)),
                           ("pitch", (d.accel_pitch_std, d.gyro_white_std, d.pitch_disturbance_std))):
        k_params = steady_state_gain(*p.axis_noise(axis), CONTROL_DT)
        k_measured = steady_state_gain(*measured, CONTROL_DT)
        assert k_params[0, 0] == pytest.approx(k_measured[0, 0], rel=0.4)
        assert k_params[1, 1] == pytest.approx(k_measured[1, 1], abs=0.01)
    # and not the unmeasured values': their roll takes 4x more of the accelerometer
    k_old = steady_state_gain(*KalmanImuParams(**UNMEASURED_PARAMS).axis_noise("roll"), CONTROL_DT)
    assert k_old[0, 0] > 2.5 * steady_state_gain(*p.axis_noise("roll"), CONTROL_DT)[0, 0]


def test_white_equivalent_of_white_noise_is_its_std_and_a_sine_averages_out():
    rng = np.random.default_rng(2)
    assert white_equivalent_std(rng.normal(0.0, 0.3, 20000), 0.01, 2.0) == pytest.approx(0.3, rel=0.1)
    t = np.arange(20000) * 0.01
    # a 1 Hz sway of 0.25 rad: large, but it averages out over whole cycles
    assert white_equivalent_std(0.25 * np.sin(2 * np.pi * t), 0.01, 2.0) < 0.01
    with pytest.raises(ValueError, match="window: 500"):
        white_equivalent_std(np.zeros(100), 0.01, 500.0)


def test_steady_state_gain_is_the_filters():
    """The scalar filter run long on a still input settles to steady_state_gain's K:
    checked through its posterior angle std against the gain formula's."""
    from robots.sensing.imu_kalman import PendulumKalman
    p = KalmanImuParams()
    kf = PendulumKalman(p)
    for _ in range(8000):
        e = kf.step((0.0, 0.0, 0.0), (0.0, 0.0, 9.81), CONTROL_DT)
    k = steady_state_gain(*p.axis_noise("roll"), CONTROL_DT)
    # posterior P = (I - K) P_prior and K = P_prior (P_prior + R)^-1 give P00 = K00 R00 + K01 ... ;
    # with the cross terms small, the angle variance is K00 * R00 to a few per cent
    assert e.roll_std ** 2 == pytest.approx(k[0, 0] * p.accel_roll_std ** 2, rel=0.1)
