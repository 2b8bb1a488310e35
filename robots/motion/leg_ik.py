"""Leg inverse kinematics of the Nao with its coupled HipYawPitch.

The HipYawPitch axis of the left leg is (0, 1, -1)/sqrt2 and of the right (0, 1, 1)/sqrt2,
both driven by one motor, so both legs share one angle. Rotating the hip frame by
-+45 degrees about x turns that axis into z, and each leg becomes the textbook
yaw-roll-pitch-knee-pitch-roll chain, solved in closed form (the idea B-Human published).

Targets: ankle joint position relative to the leg's hip joint (the HipYawPitch origin),
expressed in torso axes, and the foot's rotation in torso axes (identity = sole parallel to
the torso's xy plane, toes forward).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robots.nao.kinematics import (FOOT_HEIGHT, HIP_OFFSET_Y, HIP_OFFSET_Z, THIGH_LENGTH, TIBIA_LENGTH,
                                   rot_z)

LEG_JOINTS_LEFT = ("LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll")
LEG_JOINTS_RIGHT = ("RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll")


@dataclass(frozen=True)
class LegAngles:
    hip_yaw_pitch: float
    hip_roll: float
    hip_pitch: float
    knee_pitch: float
    ankle_pitch: float
    ankle_roll: float

    def as_tuple(self) -> tuple[float, float, float, float, float, float]:
        return (self.hip_yaw_pitch, self.hip_roll, self.hip_pitch, self.knee_pitch,
                self.ankle_pitch, self.ankle_roll)


def hip_position(side: str) -> np.ndarray:
    """Hip joint (HipYawPitch origin) in the torso frame."""
    sign = 1.0 if side == "left" else -1.0
    return np.array([0.0, sign * HIP_OFFSET_Y, -HIP_OFFSET_Z])


def ankle_from_sole(sole_in_hip: np.ndarray, foot_rot: np.ndarray) -> np.ndarray:
    """The ankle joint position for a sole centre position (same frame) and foot rotation."""
    return np.asarray(sole_in_hip, float) + foot_rot @ np.array([0.0, 0.0, FOOT_HEIGHT])


# Scalar 3x3 algebra on row tuples: the IK runs twice a tick in every robot process, and
# numpy's per-call overhead on 3x3 products cost four times the arithmetic (docs/performance.md).
def _mat(m) -> tuple:
    return tuple(map(tuple, m.tolist())) if isinstance(m, np.ndarray) else m


def _vec(v) -> tuple[float, float, float]:
    return float(v[0]), float(v[1]), float(v[2])


def _mm(a, b) -> tuple:
    (b00, b01, b02), (b10, b11, b12), (b20, b21, b22) = b
    (a00, a01, a02), (a10, a11, a12), (a20, a21, a22) = a
    return ((a00 * b00 + a01 * b10 + a02 * b20, a00 * b01 + a01 * b11 + a02 * b21, a00 * b02 + a01 * b12 + a02 * b22),
            (a10 * b00 + a11 * b10 + a12 * b20, a10 * b01 + a11 * b11 + a12 * b21, a10 * b02 + a11 * b12 + a12 * b22),
            (a20 * b00 + a21 * b10 + a22 * b20, a20 * b01 + a21 * b11 + a22 * b21, a20 * b02 + a21 * b12 + a22 * b22))


def _mv(a, v) -> tuple[float, float, float]:
    return (a[0][0] * v[0] + a[0][1] * v[1] + a[0][2] * v[2],
            a[1][0] * v[0] + a[1][1] * v[1] + a[1][2] * v[2],
            a[2][0] * v[0] + a[2][1] * v[1] + a[2][2] * v[2])


def _mtv(a, v) -> tuple[float, float, float]:   # a.T @ v
    return (a[0][0] * v[0] + a[1][0] * v[1] + a[2][0] * v[2],
            a[0][1] * v[0] + a[1][1] * v[1] + a[2][1] * v[2],
            a[0][2] * v[0] + a[1][2] * v[1] + a[2][2] * v[2])


def _rx(a: float) -> tuple:
    c, s = math.cos(a), math.sin(a)
    return ((1.0, 0.0, 0.0), (0.0, c, -s), (0.0, s, c))


def _ry(a: float) -> tuple:
    c, s = math.cos(a), math.sin(a)
    return ((c, 0.0, s), (0.0, 1.0, 0.0), (-s, 0.0, c))


def _rz(a: float) -> tuple:
    c, s = math.cos(a), math.sin(a)
    return ((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0))


def _norm(v) -> float:
    return math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


# Frame in which the leg's HipYawPitch axis is -z (left) or +z (right); once for both legs.
_SIDE_ROT = {"left": _rx(-math.pi / 4), "right": _rx(math.pi / 4)}


def _knee(dist: float) -> float:
    l1, l2 = THIGH_LENGTH, TIBIA_LENGTH
    dist = min(max(dist, abs(l1 - l2) + 1e-9), l1 + l2)
    c = (l1 * l1 + l2 * l2 - dist * dist) / (2.0 * l1 * l2)
    return math.pi - math.acos(min(1.0, max(-1.0, c)))


def required_hip_yaw_pitch(side: str, ankle_in_hip, foot_rot) -> float:
    """The HipYawPitch angle that reaches this foot pose exactly with this leg."""
    q = _SIDE_ROT[side]
    p = _mv(q, _vec(ankle_in_hip))
    r = _mm(q, _mat(foot_rot))
    v = _mtv(r, p)
    v = (-v[0], -v[1], -v[2])          # hip seen from the ankle, in foot axes
    ankle_roll = math.atan2(v[1], v[2])
    knee = _knee(_norm(v))
    rx = _rx(ankle_roll)
    vr = _mv(rx, v)                    # the hip in the ankle-pitch frame (x-z plane)
    ankle_pitch = _ankle_pitch(vr, knee)
    ry = _ry(knee + ankle_pitch)
    m = _mm(_mm(r, tuple(zip(*rx))), tuple(zip(*ry)))   # = Rz(yaw) Rx(roll') Ry(pitch)
    yaw = math.atan2(-m[0][1], m[1][1])
    return -yaw if side == "left" else yaw


def _ankle_pitch(v_in_ankle_pitch_frame, knee: float) -> float:
    # Angle of the ankle->hip line from the foot z axis, less the tibia's angle from that line.
    l1, l2 = THIGH_LENGTH, TIBIA_LENGTH
    x, z = float(v_in_ankle_pitch_frame[0]), float(v_in_ankle_pitch_frame[2])
    line = math.atan2(x, z)
    # Thigh as seen from the ankle: the tibia turns by -alpha from the line.
    alpha = math.atan2(l1 * math.sin(knee), l2 + l1 * math.cos(knee))
    return -(line + alpha)


def leg_ik(side: str, ankle_in_hip, foot_rot, hip_yaw_pitch: float) -> LegAngles:
    """Joint angles for one leg with the HipYawPitch fixed (shared with the other leg).

    The ankle position is reached exactly (within reach); the foot's roll and pitch exactly
    when the foot yaw agrees with the given HipYawPitch, else as close as the leg allows."""
    yaw = -hip_yaw_pitch if side == "left" else hip_yaw_pitch
    unyaw_q = _mm(_rz(-yaw), _SIDE_ROT[side])
    p = _mv(unyaw_q, _vec(ankle_in_hip))
    r = _mm(unyaw_q, _mat(foot_rot))
    # Position: hip roll from the lateral direction, then the planar pitch chain.
    roll_q = math.atan2(p[1], -p[2])
    unroll = _rx(-roll_q)
    pp = _mv(unroll, p)                 # in the hip-pitch plane: (x, 0, z)
    knee = _knee(_norm(pp))
    l1, l2 = THIGH_LENGTH, TIBIA_LENGTH
    alpha = math.atan2(l2 * math.sin(knee), l1 + l2 * math.cos(knee))
    hip_pitch = math.atan2(-pp[0], -pp[2]) - alpha
    # Orientation: what is left after hip roll must be Ry(pitch_sum) Rx(ankle_roll).
    m = _mm(unroll, r)
    pitch_sum = math.atan2(-m[2][0], m[0][0])
    ankle_roll = math.atan2(-m[1][2], m[1][1])
    ankle_pitch = pitch_sum - hip_pitch - knee
    hip_roll = roll_q + (math.pi / 4 if side == "left" else -math.pi / 4)
    return LegAngles(hip_yaw_pitch, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll)


def legs_ik(left_ankle_in_hip, left_foot_rot, right_ankle_in_hip, right_foot_rot) -> tuple[LegAngles, LegAngles]:
    """Both legs; the shared HipYawPitch is the mean of what each leg would need
    (exact for both when the feet are yawed symmetrically, as the walk does). Positions are
    3-vectors and rotations 3x3 (numpy arrays or nested sequences)."""
    hyp = 0.5 * (required_hip_yaw_pitch("left", left_ankle_in_hip, left_foot_rot)
                 + required_hip_yaw_pitch("right", right_ankle_in_hip, right_foot_rot))
    return (leg_ik("left", left_ankle_in_hip, left_foot_rot, hyp),
            leg_ik("right", right_ankle_in_hip, right_foot_rot, hyp))
