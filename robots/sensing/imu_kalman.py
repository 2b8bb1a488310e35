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
P = FPF' + Q; update with H = I and the Joseph form) at about 8 times the cost, which
every robot pays 100 times a second. `backend="filterpy"` runs the filter on filterpy
itself: the reference the scalar version is tested against, step for step.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import msgspec
import numpy as np

from robots.sensing.orientation import GRAVITY, body_rates_to_euler_rates, tilt_from_gravity


@dataclass(frozen=True)
class KalmanImuParams:
    torso_height: float = 0.33      # m, h: torso above the ground in the walk stance
    accel_angle_std: float = 0.05   # rad, accelerometer tilt noise (incl. walk accelerations)
    gyro_std: float = 0.02          # rad/s
    accel_disturbance_std: float = 15.0  # rad/s^2, unmodelled angular acceleration (pushes, gait)
    initial_std: float = 0.2        # rad and rad/s
    euler_rates: bool = True        # False: the seed's filter, gyro x/y taken as roll/pitch rates
    # The pendulum's pivot offset f is the CoP relative to the ankle. A standing robot's
    # CoP sits ahead of its ankles for good (bent knees, arms): taken at face value the
    # model then pulls the lean towards atan(f/h) and biases it (measured ~0.01 rad).
    # Only the CoP's change against its slow average drives the pendulum here; None
    # keeps the seed's model.
    cop_highpass_time: float | None = 2.0   # s
    backend: str = "scalar"         # "scalar" (the 100 Hz default) or "filterpy" (the reference)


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

    def __init__(self, params: KalmanImuParams) -> None:
        self.x0 = self.x1 = 0.0
        v = params.initial_std ** 2
        self.p00, self.p01, self.p10, self.p11 = v, 0.0, 0.0, v
        self.r0, self.r1 = params.accel_angle_std ** 2, params.gyro_std ** 2

    @property
    def x(self) -> np.ndarray:
        return np.array([[self.x0], [self.x1]])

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

    def __init__(self, params: KalmanImuParams) -> None:
        from filterpy.kalman import KalmanFilter   # 0.6 s import: only when asked for
        self.kf = KalmanFilter(dim_x=2, dim_z=2, dim_u=1)
        self.kf.x = np.zeros((2, 1))
        self.kf.P = np.eye(2) * params.initial_std ** 2
        self.kf.H = np.eye(2)
        self.kf.R = np.diag([params.accel_angle_std ** 2, params.gyro_std ** 2])

    x0 = property(lambda self: float(self.kf.x[0, 0]), lambda self, v: self.kf.x.__setitem__((0, 0), v))
    x1 = property(lambda self: float(self.kf.x[1, 0]), lambda self, v: self.kf.x.__setitem__((1, 0), v))
    p00 = property(lambda self: float(self.kf.P[0, 0]))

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
        self._kf = {"roll": axis(params), "pitch": axis(params)}
        self._started = False
        self._cop_mean = (0.0, 0.0)
        self._dt_cache = (None,)   # _dt_terms(dt) of the last step: dt rarely changes

    def _dt_terms(self, dt: float) -> tuple:
        """(dt, the CoP high-pass gain, dt^2/2 and the process noise Q's entries): what
        depends on dt alone, computed again only when dt changes."""
        if self._dt_cache[0] != dt:
            p = self.params
            q = p.accel_disturbance_std ** 2
            gain = None if p.cop_highpass_time is None else 1.0 - math.exp(-dt / p.cop_highpass_time)
            self._dt_cache = (dt, gain, dt * dt / 2.0, q * (dt ** 4 / 4.0), q * (dt ** 3 / 2.0), q * (dt * dt))
        return self._dt_cache

    def _predict(self, kf: _AxisFilter, f: float, dt: float, terms: tuple) -> None:
        h = self.params.torso_height
        alpha = math.atan2(f, h)
        k = GRAVITY / math.hypot(f, h)
        # theta'' = k * (theta - alpha): linear in theta plus a constant input -k*alpha.
        _, _, half_dt2, q00, q01, q11 = terms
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
            self._predict(r, -cy, dt, terms)
            self._predict(p, cx, dt, terms)
        else:
            r.x0, r.x1 = roll_acc, rr
            p.x0, p.x1 = pitch_acc, pr
        r.update(roll_acc, rr)
        p.update(pitch_acc, pr)
        self._started = True
        return KalmanTilt(r.x0, p.x0, r.x1, p.x1, math.sqrt(r.p00), math.sqrt(p.p00))
