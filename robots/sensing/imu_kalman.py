"""The seed's IMU Kalman filter (3.4.1): per axis, state (theta, theta'), process model
an inverted pendulum pivoting at the support foot's centre of pressure.

    alpha = atan(f / h),  phi = theta - alpha,  l = sqrt(f^2 + h^2)
    phi'' = g * phi / l (linearised), theta'' = phi''
    theta_{t+1} = theta_t + theta'_t dt + theta'' dt^2 / 2,  theta'_{t+1} = theta'_t + theta'' dt
f: pivot (CoP) relative to the ankle along the axis's direction of motion; h: height of
the robot (torso above the ground). Observations: the accelerometer's tilt angle and the
calibrated gyro rate. One two-state Kalman filter per axis (pitch: f = CoP x, roll: f = CoP y
with the sign that makes a positive roll move the torso towards -y), written out in
scalars: filterpy's KalmanFilter runs the same equations (predict x = Fx + Bu,
P = FPF' + Q; update with H = I and the Joseph form) at about 8 times the cost (measured
by `python -m match.bench robot_sensing --json --parts cost`: +55-60 us a tick, 14 % of a
robot's tick, an estimated 7 % of 5v5 RTF; docs/sensing.md). `backend="filterpy"` runs
the filter on filterpy itself: the reference the scalar version is tested against, step
for step. The noise values are measured from the simulated IMU (KalmanImuParams).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import msgspec
import numpy as np

from robots.sensing.orientation import GRAVITY, body_rates_to_euler_rates, tilt_from_gravity


@dataclass(frozen=True)
class KalmanImuParams:
    """The noise values are measured, not tuned: `python -m match.bench robot_sensing --json
    --parts derivation`, entry "kalman_noise_derivation" (robots/sensing/imu_noise.py says
    how), from the simulated IMU of one Nao in physics (robots/motion/sim_harness.py, the
    robot's own walk) through the world's sensor-noise model (match/world/sensor_noise.py,
    SensorNoiseConfig): a 120 s standing recording for the gyro, five 20 s walks (on the
    spot with pushes, forward, turning, sideways, forward and turning) for the rest; three
    trials (noise seeds, push phases), mean (spread in docs/sensing.md):
    - gyro_std: Allan deviation of the gyro's error at one tick (its white noise):
      0.0100 rad/s (the world's gyro_std is 0.01);
    - accel_roll_std / accel_pitch_std: the error of the accelerometer tilt (eq. 3.2)
      against the true tilt while walking (the sway and step accelerations; the sensor's own
      0.05 m/s^2 is 0.005 rad of it) as a white-equivalent noise at 2 s (four gait
      cycles): 0.128 and 0.059 rad. The error's plain std is 0.25 and 0.10 rad, but it is
      periodic and averages out over gait cycles, which is all a filter blending it over
      seconds sees;
    - roll/pitch_disturbance_std: the true angular acceleration per tick minus the
      pendulum model's, while walking and pushed: 8.4 and 9.4 rad/s^2 (the model explains
      little: the angular acceleration's own std is 7.5-10 rad/s^2).
    The steady-state gain follows (imu_noise.steady_state_gain): the rate takes 0.99 of the
    gyro (the simulated gyro's 0.01 rad/s is 8 times less than what the walk's unmodelled
    angular acceleration adds in one tick, 0.085 rad/s: the model cannot predict the rate
    better than the gyro measures it), the angle 0.0007 (roll) and 0.0017 (pitch) of the
    accelerometer, against 0.004 with the unmeasured values (UNMEASURED_PARAMS)."""
    torso_height: float = 0.33      # m, h: torso above the ground in the walk stance
    gyro_std: float = 0.010         # rad/s, R for the rate (measured, see above)
    accel_roll_std: float = 0.128   # rad, R for the accelerometer roll (measured)
    accel_pitch_std: float = 0.059  # rad, R for the accelerometer pitch (measured)
    roll_disturbance_std: float = 8.4    # rad/s^2, Q: unmodelled angular acceleration (measured)
    pitch_disturbance_std: float = 9.4   # rad/s^2
    initial_std: float = 0.2        # rad and rad/s
    euler_rates: bool = True        # False: the seed's filter, gyro x/y taken as roll/pitch rates
    # The pendulum's pivot offset f is the CoP relative to the ankle. A standing robot's
    # CoP sits ahead of its ankles for good (bent knees, arms): taken at face value the
    # model then pulls the lean towards atan(f/h) and biases it (measured ~0.01 rad).
    # Only the CoP's change against its slow average drives the pendulum here; None
    # keeps the seed's model.
    cop_highpass_time: float | None = 2.0   # s
    backend: str = "scalar"         # "scalar" (the 100 Hz default) or "filterpy" (the reference)

    def axis_noise(self, axis: str) -> tuple[float, float, float]:
        """(accelerometer angle std, gyro std, disturbance std) of axis "roll" or "pitch"."""
        if axis == "roll":
            return self.accel_roll_std, self.gyro_std, self.roll_disturbance_std
        return self.accel_pitch_std, self.gyro_std, self.pitch_disturbance_std


# The values this filter ran with before they were measured (a hand-tuned guess): the
# bench's "without" column.
UNMEASURED_PARAMS = dict(gyro_std=0.02, accel_roll_std=0.05, accel_pitch_std=0.05,
                         roll_disturbance_std=15.0, pitch_disturbance_std=15.0)


# A frozen Struct, not a frozen dataclass: made every tick, and built
# several times faster (no object.__setattr__ per field).
class KalmanTilt(msgspec.Struct, frozen=True):
    roll: float
    pitch: float
    roll_rate: float
    pitch_rate: float
    roll_std: float
    pitch_std: float


class _AxisFilter:
    """One axis: state x = (theta, theta'), covariance P (2x2, row-major scalars),
    observation z = (accelerometer tilt, gyro rate) with H = I and diagonal R."""

    def __init__(self, params: KalmanImuParams, axis: str) -> None:
        self.x0 = self.x1 = 0.0
        v = params.initial_std ** 2
        self.p00, self.p01, self.p10, self.p11 = v, 0.0, 0.0, v
        accel_std, gyro_std, _ = params.axis_noise(axis)
        self.r0, self.r1 = accel_std ** 2, gyro_std ** 2

    @property
    def x(self) -> np.ndarray:
        return np.array([[self.x0], [self.x1]])

    def reset(self, x0: float, x1: float, variance: float) -> None:
        self.x0, self.x1 = x0, x1
        self.p00, self.p01, self.p10, self.p11 = variance, 0.0, 0.0, variance

    @property
    def P(self) -> np.ndarray:
        return np.array([[self.p00, self.p01], [self.p10, self.p11]])

    def predict(self, f00: float, f01: float, f10: float, f11: float,
                b0: float, b1: float, u: float, q00: float, q01: float, q11: float) -> None:
        x0, x1 = self.x0, self.x1
        self.x0, self.x1 = f00 * x0 + f01 * x1 + b0 * u, f10 * x0 + f11 * x1 + b1 * u
        # F P F' + Q
        a00 = f00 * self.p00 + f01 * self.p10
        a01 = f00 * self.p01 + f01 * self.p11
        a10 = f10 * self.p00 + f11 * self.p10
        a11 = f10 * self.p01 + f11 * self.p11
        self.p00 = a00 * f00 + a01 * f01 + q00
        self.p01 = a00 * f10 + a01 * f11 + q01
        self.p10 = a10 * f00 + a11 * f01 + q01
        self.p11 = a10 * f10 + a11 * f11 + q11

    def update(self, z0: float, z1: float) -> None:
        p00, p01, p10, p11 = self.p00, self.p01, self.p10, self.p11
        s00, s01, s10, s11 = p00 + self.r0, p01, p10, p11 + self.r1      # S = P + R
        det = s00 * s11 - s01 * s10
        i00, i01, i10, i11 = s11 / det, -s01 / det, -s10 / det, s00 / det
        k00 = p00 * i00 + p01 * i10                                     # K = P S^-1
        k01 = p00 * i01 + p01 * i11
        k10 = p10 * i00 + p11 * i10
        k11 = p10 * i01 + p11 * i11
        y0, y1 = z0 - self.x0, z1 - self.x1
        self.x0 += k00 * y0 + k01 * y1
        self.x1 += k10 * y0 + k11 * y1
        # Joseph form: (I - K) P (I - K)' + K R K'
        m00, m01, m10, m11 = 1.0 - k00, -k01, -k10, 1.0 - k11
        a00 = m00 * p00 + m01 * p10
        a01 = m00 * p01 + m01 * p11
        a10 = m10 * p00 + m11 * p10
        a11 = m10 * p01 + m11 * p11
        r0, r1 = self.r0, self.r1
        self.p00 = a00 * m00 + a01 * m01 + k00 * r0 * k00 + k01 * r1 * k01
        self.p01 = a00 * m10 + a01 * m11 + k00 * r0 * k10 + k01 * r1 * k11
        self.p10 = a10 * m00 + a11 * m01 + k10 * r0 * k00 + k11 * r1 * k01
        self.p11 = a10 * m10 + a11 * m11 + k10 * r0 * k10 + k11 * r1 * k11


class _FilterpyAxisFilter:
    """The same axis filter on filterpy's KalmanFilter (x = Fx + Bu, Joseph-form update)."""

    def __init__(self, params: KalmanImuParams, axis: str) -> None:
        from filterpy.kalman import KalmanFilter   # 0.6 s import: only when asked for
        self.kf = KalmanFilter(dim_x=2, dim_z=2, dim_u=1)
        self.kf.x = np.zeros((2, 1))
        self.kf.P = np.eye(2) * params.initial_std ** 2
        self.kf.H = np.eye(2)
        accel_std, gyro_std, _ = params.axis_noise(axis)
        self.kf.R = np.diag([accel_std ** 2, gyro_std ** 2])

    x0 = property(lambda self: float(self.kf.x[0, 0]), lambda self, v: self.kf.x.__setitem__((0, 0), v))
    x1 = property(lambda self: float(self.kf.x[1, 0]), lambda self, v: self.kf.x.__setitem__((1, 0), v))
    p00 = property(lambda self: float(self.kf.P[0, 0]))

    def reset(self, x0: float, x1: float, variance: float) -> None:
        self.kf.x = np.array([[x0], [x1]])
        self.kf.P = np.eye(2) * variance

    def predict(self, f00: float, f01: float, f10: float, f11: float,
                b0: float, b1: float, u: float, q00: float, q01: float, q11: float) -> None:
        self.kf.predict(u=np.array([[u]]), B=np.array([[b0], [b1]]),
                        F=np.array([[f00, f01], [f10, f11]]), Q=np.array([[q00, q01], [q01, q11]]))

    def update(self, z0: float, z1: float) -> None:
        self.kf.update(np.array([[z0], [z1]]))


_BACKENDS = {"scalar": _AxisFilter, "filterpy": _FilterpyAxisFilter}


class PendulumKalman:
    """The seed's Kalman filter for both tilt axes."""

    def __init__(self, params: KalmanImuParams = KalmanImuParams()) -> None:
        self.params = params
        if params.backend not in _BACKENDS:
            raise ValueError(f"KalmanImuParams.backend: {params.backend!r}; allowed: {', '.join(_BACKENDS)}")
        axis = _BACKENDS[params.backend]
        self._kf = {"roll": axis(params, "roll"), "pitch": axis(params, "pitch")}
        self._started = False
        self._cop_mean = (0.0, 0.0)
        self._dt_cache = (None,)   # _dt_terms(dt) of the last step: dt rarely changes

    def reset(self, roll: float, pitch: float, roll_rate: float, pitch_rate: float) -> None:
        """Start again from this state (initial_std): after the pendulum model has left its
        range (a fall, a dive), where its tiny accelerometer gain would take tens of
        seconds to pull a diverged estimate back."""
        v = self.params.initial_std ** 2
        self._kf["roll"].reset(roll, roll_rate, v)
        self._kf["pitch"].reset(pitch, pitch_rate, v)
        self._started = True

    def _dt_terms(self, dt: float) -> tuple:
        """(dt, the CoP high-pass gain, dt^2/2, the roll and the pitch process noise Q's
        entries): what depends on dt alone, computed again only when dt changes."""
        if self._dt_cache[0] != dt:
            p = self.params
            gain = None if p.cop_highpass_time is None else 1.0 - math.exp(-dt / p.cop_highpass_time)
            qs = tuple((q * (dt ** 4 / 4.0), q * (dt ** 3 / 2.0), q * (dt * dt))
                       for q in (p.roll_disturbance_std ** 2, p.pitch_disturbance_std ** 2))
            self._dt_cache = (dt, gain, dt * dt / 2.0, *qs)
        return self._dt_cache

    def _predict(self, kf: _AxisFilter, f: float, dt: float, half_dt2: float, q: tuple) -> None:
        h = self.params.torso_height
        alpha = math.atan2(f, h)
        k = GRAVITY / math.hypot(f, h)
        # theta'' = k * (theta - alpha): linear in theta plus a constant input -k*alpha.
        q00, q01, q11 = q
        kdt = k * dt
        kf.predict(1.0 + kdt * dt / 2.0, dt, kdt, 1.0, half_dt2, dt, -k * alpha, q00, q01, q11)

    def step(self, gyro, accelerometer, dt: float,
             cop_offset: tuple[float, float] = (0.0, 0.0)) -> KalmanTilt:
        """gyro: calibrated rates (rad/s); accelerometer: specific force; cop_offset:
        support foot's CoP relative to its ankle (x forward, y left), m."""
        if dt <= 0.0:
            raise ValueError(f"dt: {dt!r}; allowed: > 0")
        if not self._started:
            acc = np.asarray(accelerometer, dtype=float)
            if abs(float(np.linalg.norm(acc)) - GRAVITY) > 0.3 * GRAVITY:
                # not a reading to start from (the zero frame before physics, free fall)
                return KalmanTilt(0.0, 0.0, 0.0, 0.0, self.params.initial_std, self.params.initial_std)
        roll_acc, pitch_acc = tilt_from_gravity(accelerometer)
        r, p = self._kf["roll"], self._kf["pitch"]
        if self.params.euler_rates and self._started:
            # The fix of imu_complementary (3.4.4) applies here too: body rates -> Euler rates.
            rr, pr, _ = body_rates_to_euler_rates(r.x0, p.x0, gyro)
        else:
            rr, pr = float(gyro[0]), float(gyro[1])
        cx, cy = float(cop_offset[0]), float(cop_offset[1])
        terms = self._dt_terms(dt)
        if self.params.cop_highpass_time is not None:
            if not self._started:
                self._cop_mean = (cx, cy)
            g = terms[1]
            mx, my = self._cop_mean
            mx, my = self._cop_mean = (mx + g * (cx - mx), my + g * (cy - my))
            cx, cy = cx - mx, cy - my
        # A forward CoP (f > 0) is a pivot ahead of the ankle: the torso's pitch
        # (nose down positive) leans towards +x. For roll, positive roll leans to -y.
        # Both axes written out (not a loop over dicts): this runs every tick.
        if self._started:
            self._predict(r, -cy, dt, terms[2], terms[3])
            self._predict(p, cx, dt, terms[2], terms[4])
        else:
            r.x0, r.x1 = roll_acc, rr
            p.x0, p.x1 = pitch_acc, pr
        r.update(roll_acc, rr)
        p.update(pitch_acc, pr)
        self._started = True
        return KalmanTilt(r.x0, p.x0, r.x1, p.x1, math.sqrt(r.p00), math.sqrt(p.p00))
