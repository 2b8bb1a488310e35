"""Complementary filter for torso roll and pitch (seed 3.4.3), and its fix.

The seed's filter (mode "seed") runs per axis:
    theta = (1 - alpha) * (theta + gyro * dt) + alpha * theta_acc,   alpha = 0.02
with theta_acc = -atan2(accX, accZ). It drifted whenever the robot turned in a circle
(3.4.4). Two causes, both shown by tests/robots/sensing/test_imu_complementary.py:
1. gyro x/y are body rates, not Euler-angle rates: with yaw rate wz and a leaning torso,
   pitch' = wy cos(roll) - wz sin(roll) and roll' = wx + (wy sin(roll) + wz cos(roll)) tan(pitch).
   With a 6 deg forward lean and 1 rad/s turn the seed integrates a spurious roll rate of
   ~0.1 rad/s, and alpha = 0.02 at 100 Hz holds that at a steady error of ~(1-a)/a*dt*rate.
2. the accelerometer measures centripetal acceleration (omega x v) on a circular path,
   which tilts the apparent gravity towards the centre of the circle.
The fix (mode "fixed") propagates the gravity direction in the torso frame with the full
gyro vector (u' = -omega x u, exact for any rotation), subtracts the centripetal acceleration
(yaw rate x v) when the walk's velocity is known, ignores readings far from 1 g (falls,
impacts), and blends vectors with the seed's alpha.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import msgspec
import numpy as np

from robots.sensing.orientation import GRAVITY, body_rates_to_euler_rates, tilt_from_gravity

COMPLEMENTARY_ALPHA = 0.02  # seed 3.4.3: alpha = 0.02 (at the 100 Hz motion cycle)
MODES = ("seed", "fixed")


@dataclass(frozen=True)
class ComplementaryParams:
    alpha: float = COMPLEMENTARY_ALPHA
    alpha_dt: float = 0.01          # s, the cycle alpha was tuned for (seed: 100 Hz motion)
    mode: str = "fixed"
    start_gate: float = 0.3         # the first reading used must be within g*(1 +- start_gate)
    accel_min: float = 0.3          # fixed: readings outside [min, max] * g are ignored
    accel_max: float = 3.0          #   (free fall, foot impacts); no weighting inside: a
                                    #   weight by |a| selects gait phases and biases the pitch

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f"ComplementaryParams.mode: {self.mode!r}; allowed: {MODES}")
        if not (0.0 < self.alpha < 1.0):
            raise ValueError(f"ComplementaryParams.alpha: {self.alpha!r}; allowed: 0 < alpha < 1")


# A frozen Struct, not a frozen dataclass: made every tick, and built
# several times faster (no object.__setattr__ per field).
class TiltEstimate(msgspec.Struct, frozen=True):
    roll: float         # rad
    pitch: float        # rad
    roll_rate: float    # rad/s, Euler-angle rates
    pitch_rate: float


class ComplementaryFilter:
    def __init__(self, params: ComplementaryParams = ComplementaryParams()) -> None:
        self.params = params
        self._roll = 0.0
        self._pitch = 0.0
        self._up = None  # gravity direction in the torso frame (x, y, z); mode seed: a started flag
        self._alpha_of = (None, 0.0)   # (dt, _alpha(dt)) of the last step: dt rarely changes

    def _alpha(self, dt: float) -> float:
        # Same time constant as the seed's alpha at its cycle, for any dt.
        last_dt, alpha = self._alpha_of
        if dt != last_dt:
            p = self.params
            alpha = 1.0 - (1.0 - p.alpha) ** (dt / p.alpha_dt)
            self._alpha_of = (dt, alpha)
        return alpha

    def step(self, gyro, accelerometer, dt: float,
             velocity_body: tuple[float, float, float] | None = None) -> TiltEstimate:
        """gyro: calibrated body rates (rad/s); accelerometer: specific force (m/s^2);
        velocity_body: the torso's velocity in its own frame, if known (walk odometry)."""
        if dt <= 0.0:
            raise ValueError(f"dt: {dt!r}; allowed: > 0")
        alpha = self._alpha(dt)
        if self.params.mode == "seed":
            return self._step_seed(np.asarray(gyro, dtype=float), np.asarray(accelerometer, dtype=float),
                                   dt, alpha)
        return self._step_fixed(gyro, accelerometer, dt, alpha, velocity_body)

    def _plausible(self, a: np.ndarray) -> bool:
        """An accelerometer reading that can start the filter: near 1 g (not the zero
        frame before the first physics step, not a robot in free fall)."""
        return abs(float(np.linalg.norm(a)) - GRAVITY) < self.params.start_gate * GRAVITY

    def _step_seed(self, w, a, dt, alpha) -> TiltEstimate:
        pitch_acc = -math.atan2(a[0], a[2])   # seed (3.2): theta_a = -atan2(accX, accZ)
        roll_acc = math.atan2(a[1], a[2])
        if self._up is None and not self._plausible(a):
            return TiltEstimate(0.0, 0.0, float(w[0]), float(w[1]))
        if self._up is None:
            self._roll, self._pitch = roll_acc, pitch_acc
            self._up = np.zeros(3)
        self._roll = (1 - alpha) * (self._roll + w[0] * dt) + alpha * roll_acc
        self._pitch = (1 - alpha) * (self._pitch + w[1] * dt) + alpha * pitch_acc
        return TiltEstimate(self._roll, self._pitch, float(w[0]), float(w[1]))

    def _step_fixed(self, w, a, dt, alpha, velocity_body) -> TiltEstimate:
        # In scalars: numpy's 3-vector temporaries cost more than the maths, every tick.
        wx, wy, wz = float(w[0]), float(w[1]), float(w[2])
        ax, ay, az = float(a[0]), float(a[1]), float(a[2])
        if velocity_body is not None and self._up is not None:
            # Centripetal acceleration of a path curving at the yaw rate (w . up) about the
            # vertical. Only the turn counts: the gait's rocking does not bend the path.
            ux, uy, uz = self._up
            vx, vy, vz = float(velocity_body[0]), float(velocity_body[1]), float(velocity_body[2])
            turn = wx * ux + wy * uy + wz * uz
            ax -= turn * (uy * vz - uz * vy)
            ay -= turn * (uz * vx - ux * vz)
            az -= turn * (ux * vy - uy * vx)
        norm = math.sqrt(ax * ax + ay * ay + az * az)
        if self._up is None:
            if not self._plausible(np.array([ax, ay, az])):
                return TiltEstimate(0.0, 0.0, wx, wy)
            self._up = (ax / norm, ay / norm, az / norm)
        # Exact propagation of a fixed world vector seen from a rotating frame.
        ux, uy, uz = self._up
        w_norm = math.sqrt(wx * wx + wy * wy + wz * wz)
        angle = w_norm * dt
        if angle > 1e-12:
            kx, ky, kz = wx / w_norm, wy / w_norm, wz / w_norm
            # Rodrigues rotation by -angle about axis k: u c - (k x u) s + k (k . u)(1 - c).
            c, s = math.cos(angle), math.sin(angle)
            kdu = (kx * ux + ky * uy + kz * uz) * (1 - c)
            ux, uy, uz = (ux * c - (ky * uz - kz * uy) * s + kx * kdu,
                          uy * c - (kz * ux - kx * uz) * s + ky * kdu,
                          uz * c - (kx * uy - ky * ux) * s + kz * kdu)
        if self.params.accel_min * GRAVITY < norm < self.params.accel_max * GRAVITY:
            ux, uy, uz = ((1 - alpha) * ux + alpha * (ax / norm), (1 - alpha) * uy + alpha * (ay / norm),
                          (1 - alpha) * uz + alpha * (az / norm))
        n = math.sqrt(ux * ux + uy * uy + uz * uz)
        self._up = (ux / n, uy / n, uz / n)
        roll, pitch = tilt_from_gravity(self._up)
        roll_rate, pitch_rate, _ = body_rates_to_euler_rates(roll, pitch, (wx, wy, wz))
        return TiltEstimate(roll, pitch, roll_rate, pitch_rate)
