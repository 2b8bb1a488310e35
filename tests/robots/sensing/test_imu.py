"""IMU filters on synthetic trajectories with known truth (seed ch. 3)."""
from __future__ import annotations

import numpy as np
import pytest

from match.bench.imu_synthetic import circle_walk
from robots.sensing.gyro_calibration import GyroCalibrationParams, GyroCalibrator
from robots.sensing.imu_complementary import ComplementaryFilter, ComplementaryParams
from robots.sensing.imu_kalman import KalmanImuParams, PendulumKalman

SETTLE = 200  # ticks (2 s) before errors count

# Measured with this file's trajectories (20 s, 100 Hz): fixed filter's roll RMSE while
# turning in a circle is 0.0016 rad, max 0.0051 rad; the bound leaves margin for noise seeds.
FIXED_TURNING_RMSE_BOUND = 0.004
FIXED_TURNING_MAX_BOUND = 0.012


def _run_comp(tr, mode, with_velocity=True):
    f = ComplementaryFilter(ComplementaryParams(mode=mode))
    err = []
    for i in range(len(tr.roll)):
        e = f.step(tr.gyro[i], tr.accel[i], tr.dt, tr.velocity_body[i] if with_velocity else None)
        err.append((e.roll - tr.roll[i], e.pitch - tr.pitch[i]))
    return np.array(err[SETTLE:])


def _rmse(a):
    return float(np.sqrt(np.mean(a ** 2)))


def test_complementary_converges_from_wrong_start_standing():
    tr = circle_walk(duration=6.0, speed=0.0, turn_rate=0.0, lean_pitch=0.2, rock_roll=0.0,
                     rock_pitch=0.0)
    f = ComplementaryFilter()
    f.step(tr.gyro[0], (0.0, 0.0, 9.81), tr.dt)  # starts believing upright
    for i in range(1, len(tr.roll)):
        est = f.step(tr.gyro[i], tr.accel[i], tr.dt)
    assert abs(est.pitch - 0.2) < 0.01
    assert abs(est.roll) < 0.01


@pytest.mark.parametrize("seed", [1, 2])
def test_seed_filter_drifts_while_turning_and_fix_stays_within_bound(seed):
    tr = circle_walk(rng=np.random.default_rng(seed))
    seed_err = _run_comp(tr, "seed")
    fixed_err = _run_comp(tr, "fixed")
    # The seed's failure (3.4.4): roll error grows to ~(1-a)/a*dt*wz*sin(lean) ~ 0.03 rad.
    assert _rmse(seed_err[:, 0]) > 0.02
    assert _rmse(fixed_err[:, 0]) < FIXED_TURNING_RMSE_BOUND
    assert np.abs(fixed_err).max() < FIXED_TURNING_MAX_BOUND
    assert _rmse(seed_err[:, 0]) > 5 * _rmse(fixed_err[:, 0])


def test_both_causes_matter_euler_transform_and_centripetal():
    tr = circle_walk(rng=np.random.default_rng(3), speed=0.25, turn_rate=1.0)
    no_velocity = _run_comp(tr, "fixed", with_velocity=False)
    full = _run_comp(tr, "fixed")
    seed = _run_comp(tr, "seed")
    # Without centripetal compensation a residual roll of a_c/g = 0.25*1.0/9.81 remains
    # (apparent gravity tilted towards the circle's centre); the seed has both errors.
    assert _rmse(full[:, 0]) < 0.3 * _rmse(no_velocity[:, 0])
    assert 0.5 < float(np.mean(no_velocity[:, 0])) / (0.25 * 1.0 / 9.81) < 1.2
    assert _rmse(seed[:, 0]) > 5 * _rmse(full[:, 0])


def test_straight_walk_seed_and_fixed_agree():
    tr = circle_walk(turn_rate=0.0, rng=np.random.default_rng(4))
    assert abs(_rmse(_run_comp(tr, "seed")) - _rmse(_run_comp(tr, "fixed"))) < 0.001


def test_bad_mode_is_rejected_naming_field():
    with pytest.raises(ValueError, match="mode"):
        ComplementaryParams(mode="magic")


@pytest.mark.parametrize("euler_rates,bound", [(True, 0.006), (False, None)])
def test_pendulum_kalman_tracks_rocking_and_turning(euler_rates, bound):
    tr = circle_walk(rng=np.random.default_rng(5))
    kf = PendulumKalman(KalmanImuParams(euler_rates=euler_rates))
    err, rate_err = [], []
    for i in range(len(tr.roll)):
        e = kf.step(tr.gyro[i], tr.accel[i], tr.dt)
        err.append((e.roll - tr.roll[i], e.pitch - tr.pitch[i]))
        rate_err.append((e.roll_rate - tr.roll_rate[i], e.pitch_rate - tr.pitch_rate[i]))
    err = np.array(err[SETTLE:])
    if bound is None:
        assert _rmse(err[:, 0]) > 0.05  # the seed's filter breaks the same way when turning
    else:
        assert _rmse(err) < bound
        raw_rate_err = tr.gyro[SETTLE:, :2] - np.stack([tr.roll_rate, tr.pitch_rate], 1)[SETTLE:]
        assert _rmse(np.array(rate_err[SETTLE:])) < _rmse(raw_rate_err)


def test_scalar_kalman_equals_the_filterpy_reference_step_for_step():
    """The 100 Hz scalar filter is the seed's filter run on filterpy, to rounding."""
    tr = circle_walk(duration=5.0, rng=np.random.default_rng(8))
    fast, ref = PendulumKalman(), PendulumKalman(KalmanImuParams(backend="filterpy"))
    rng = np.random.default_rng(9)
    for i in range(len(tr.roll)):
        cop = tuple(rng.normal(0.0, 0.02, 2))
        a, b = fast.step(tr.gyro[i], tr.accel[i], tr.dt, cop), ref.step(tr.gyro[i], tr.accel[i], tr.dt, cop)
        assert (a.roll, a.pitch, a.roll_rate, a.pitch_rate, a.roll_std) == pytest.approx(
            (b.roll, b.pitch, b.roll_rate, b.pitch_rate, b.roll_std), abs=1e-9)
    with pytest.raises(ValueError, match="backend: 'numba'; allowed: scalar, filterpy"):
        PendulumKalman(KalmanImuParams(backend="numba"))


def test_pendulum_kalman_converges_on_the_spot():
    tr = circle_walk(speed=0.0, turn_rate=0.0, rng=np.random.default_rng(6))
    kf = PendulumKalman()
    for i in range(len(tr.roll)):
        e = kf.step(tr.gyro[i], tr.accel[i], tr.dt, cop_offset=(0.02, 0.0))
    assert abs(e.pitch - tr.pitch[-1]) < 0.02
    assert e.pitch_std < 0.05


def test_gyro_offset_converges_and_follows_drift():
    rng = np.random.default_rng(7)
    bias = np.array([0.03, -0.02, 0.015])
    cal = GyroCalibrator()
    dt = 0.01
    accel = np.array([0.0, 0.0, 9.81])
    fsr = (5.0, 5.0, 5.0, 5.0)
    for i in range(3000):
        drift = np.array([1e-4, 0.0, -1e-4]) * i * dt   # slow drift, 3 mrad/s over 30 s
        g = bias + drift + rng.normal(0, 0.01, 3)
        out = cal.step(g, accel + rng.normal(0, 0.05, 3), fsr, fsr, dt)
    truth = bias + np.array([1e-4, 0.0, -1e-4]) * 3000 * dt
    assert out.still
    assert np.abs(np.array(out.offset) - truth).max() < 0.004


def test_gyro_offset_not_updated_while_airborne_or_rocking():
    cal = GyroCalibrator()
    dt = 0.01
    for i in range(500):  # lifted: no foot on the ground
        out = cal.step((0.5, 0.5, 0.5), (0.0, 0.0, 9.81), (0,) * 4, (0,) * 4, dt)
    assert not out.still and max(abs(o) for o in out.offset) < 1e-9
    tr = circle_walk(duration=5.0, speed=0.0, turn_rate=0.0, rock_roll=0.1)
    stills = [cal.step(tr.gyro[i], tr.accel[i], tr.fsr_left[i], tr.fsr_right[i], dt).still
              for i in range(len(tr.roll))]
    assert np.mean(stills) < 0.2


def test_scalar_gyro_calibration_equals_the_filterpy_reference_step_for_step():
    """The calibration's three 1-D Kalman filters in scalars are filterpy's, to rounding:
    standing (every tick an update) and walking (the gait-cycle updates)."""
    stand = circle_walk(duration=3.0, speed=0.0, turn_rate=0.0, rock_roll=0.0, rock_pitch=0.0,
                        gyro_bias=(0.02, -0.01, 0.005), rng=np.random.default_rng(10))
    walk = circle_walk(duration=10.0, turn_rate=0.0, gyro_bias=(0.02, -0.01, 0.005),
                       rng=np.random.default_rng(11))
    fast, ref = GyroCalibrator(), GyroCalibrator(GyroCalibrationParams(backend="filterpy"))
    n_walk_updates = 0
    prev = None
    for tr, standing in ((stand, True), (walk, False)):
        for i in range(len(tr.roll)):
            fl, fr = ((12.5,) * 4, (12.5,) * 4) if standing else (tr.fsr_left[i], tr.fsr_right[i])
            a = fast.step(tr.gyro[i], tr.accel[i], fl, fr, tr.dt, (tr.roll[i], tr.pitch[i]))
            b = ref.step(tr.gyro[i], tr.accel[i], fl, fr, tr.dt, (tr.roll[i], tr.pitch[i]))
            assert a.offset == pytest.approx(b.offset, abs=1e-12)
            assert a.offset_std == pytest.approx(b.offset_std, rel=1e-9)
            n_walk_updates += (not standing) and prev is not None and a.offset[0] != prev[0]
            prev = a.offset
    assert a.still is False and n_walk_updates >= 3   # the walking estimate ran, too (1 s cycles)
    with pytest.raises(ValueError, match="backend: 'numba'; allowed: scalar, filterpy"):
        GyroCalibrationParams(backend="numba")
