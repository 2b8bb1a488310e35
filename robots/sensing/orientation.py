"""Torso orientation maths: roll/pitch/yaw (ZYX, intrinsic) <-> rotation matrices, and the
body-rate to Euler-rate transform that the seed's complementary filter left out (3.4.4).

Convention: R = Rz(yaw) @ Ry(pitch) @ Rx(roll) maps torso-frame vectors to the level
frame (x forward, y left, z up). Positive pitch tilts the nose down, positive roll
lowers the right (-y) side."""
from __future__ import annotations

import math

import numpy as np

from field.units import GRAVITY  # noqa: F401 (re-exported: the IMU filters read it here)
from robots.nao.kinematics import rot_x, rot_y, rot_z, rpy_to_matrix  # noqa: F401 (re-exported)



def matrix_to_rpy(r: np.ndarray) -> tuple[float, float, float]:
    pitch = math.asin(max(-1.0, min(1.0, -float(r[2, 0]))))
    roll = math.atan2(float(r[2, 1]), float(r[2, 2]))
    yaw = math.atan2(float(r[1, 0]), float(r[0, 0]))
    return roll, pitch, yaw


def tilt_from_gravity(up_body: np.ndarray) -> tuple[float, float]:
    """Roll and pitch from the 'up' direction expressed in the torso frame (an
    accelerometer at rest measures +g along it)."""
    ux, uy, uz = float(up_body[0]), float(up_body[1]), float(up_body[2])
    roll = math.atan2(uy, uz)
    pitch = math.atan2(-ux, math.hypot(uy, uz))
    return roll, pitch


def body_rates_to_euler_rates(roll: float, pitch: float,
                              omega_body: np.ndarray) -> tuple[float, float, float]:
    """(roll', pitch', yaw') from the gyro's body rates (wx, wy, wz) for ZYX angles.
    The seed integrated wx and wy directly; while turning (wz != 0) with the torso
    leaning, that misses the -wz*sin(roll) and wz*cos(roll)*tan(pitch) coupling terms."""
    wx, wy, wz = float(omega_body[0]), float(omega_body[1]), float(omega_body[2])
    sr, cr = math.sin(roll), math.cos(roll)
    cp = max(math.cos(pitch), 1e-3)
    tp = math.sin(pitch) / cp
    roll_rate = wx + (wy * sr + wz * cr) * tp
    pitch_rate = wy * cr - wz * sr
    yaw_rate = (wy * sr + wz * cr) / cp
    return roll_rate, pitch_rate, yaw_rate


def euler_rates_to_body_rates(roll: float, pitch: float,
                              rates: tuple[float, float, float]) -> np.ndarray:
    """Inverse of body_rates_to_euler_rates (used to synthesise gyro readings)."""
    rd, pd, yd = rates
    sr, cr = math.sin(roll), math.cos(roll)
    sp, cp = math.sin(pitch), math.cos(pitch)
    return np.array([rd - yd * sp, pd * cr + yd * sr * cp, -pd * sr + yd * cr * cp])

