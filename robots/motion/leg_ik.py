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
# numpy's per-call overhead on 3x3 products costs four times the arithmetic. Rotations are
# row tuples ((r00, r01, r02), (r10, ...), ...). A product with an elementary rotation
# (about x or z) is written as the rows it mixes; only the entries that are read are
# computed.
def _mat(m) -> tuple:
    return tuple(map(tuple, m.tolist())) if isinstance(m, np.ndarray) else m


def _vec(v) -> tuple[float, float, float]:
    return float(v[0]), float(v[1]), float(v[2])


def _rx(a: float) -> tuple:
    c, s = math.cos(a), math.sin(a)
    return ((1.0, 0.0, 0.0), (0.0, c, -s), (0.0, s, c))


# Frame in which the leg's HipYawPitch axis is -z (left) or +z (right); once for both legs.
_SIDE_ROT = {"left": _rx(-math.pi / 4), "right": _rx(math.pi / 4)}


# The knee's constants, once.
_L1, _L2 = THIGH_LENGTH, TIBIA_LENGTH
_MIN_REACH = abs(_L1 - _L2) + 1e-9
_MAX_REACH = _L1 + _L2
_L1L1_L2L2 = _L1 * _L1 + _L2 * _L2
_TWO_L1L2 = 2.0 * _L1 * _L2
_QUARTER_PI = math.pi / 4


def _knee(dist: float) -> float:
    """The knee angle that puts the ankle `dist` from the hip (law of cosines), the
    distance clamped to what the leg reaches."""
    # min/max written as comparisons (the same result as the builtins, no call)
    dist = _MIN_REACH if _MIN_REACH > dist else dist
    dist = _MAX_REACH if _MAX_REACH < dist else dist
    c = (_L1L1_L2L2 - dist * dist) / _TWO_L1L2
    c = c if c > -1.0 else -1.0
    c = c if c < 1.0 else 1.0
    return math.pi - math.acos(c)


def _rotate_pose(q, ankle_in_hip, foot_rot) -> tuple:
    """(q ankle_in_hip, q foot_rot): a rotation (row tuples) applied to a converted pose."""
    (q00, q01, q02), (q10, q11, q12), (q20, q21, q22) = q
    a0, a1, a2 = ankle_in_hip
    (f00, f01, f02), (f10, f11, f12), (f20, f21, f22) = foot_rot
    return ((q00 * a0 + q01 * a1 + q02 * a2, q10 * a0 + q11 * a1 + q12 * a2, q20 * a0 + q21 * a1 + q22 * a2),
            ((q00 * f00 + q01 * f10 + q02 * f20, q00 * f01 + q01 * f11 + q02 * f21, q00 * f02 + q01 * f12 + q02 * f22),
             (q10 * f00 + q11 * f10 + q12 * f20, q10 * f01 + q11 * f11 + q12 * f21, q10 * f02 + q11 * f12 + q12 * f22),
             (q20 * f00 + q21 * f10 + q22 * f20, q20 * f01 + q21 * f11 + q22 * f21, q20 * f02 + q21 * f12 + q22 * f22)))


def required_hip_yaw_pitch(side: str, ankle_in_hip, foot_rot) -> float:
    """The HipYawPitch angle that reaches this foot pose exactly with this leg."""
    return _hip_yaw_pitch(side, _vec(ankle_in_hip), _mat(foot_rot))


def _hip_yaw_pitch(side: str, ankle_in_hip, foot_rot) -> float:
    """required_hip_yaw_pitch for a pose converted by _vec and _mat.

    In the side frame the leg is Rz(yaw) Rx(roll) Ry(pitches) Rx(ankle roll). Seen from the
    ankle (v = -r^T p, foot axes) the hip gives the ankle roll; undoing it leaves
    Rz(yaw) Rx(roll) Ry(pitch), whose middle column does not depend on the pitch, so the
    yaw follows from the foot's y axis alone (neither knee nor ankle pitch is needed)."""
    (p0, p1, p2), ((_, r01, r02), (_, r11, r12), (_, r21, r22)) = _rotate_pose(
        _SIDE_ROT[side], ankle_in_hip, foot_rot)
    v1 = -(r01 * p0 + r11 * p1 + r21 * p2)
    v2 = -(r02 * p0 + r12 * p1 + r22 * p2)
    ankle_roll = math.atan2(v1, v2)
    c, s = math.cos(ankle_roll), math.sin(ankle_roll)
    m01 = r01 * c - r02 * s          # (r Rx(ankle_roll)^T), column 1, rows 0 and 1
    m11 = r11 * c - r12 * s
    yaw = math.atan2(-m01, m11)
    return -yaw if side == "left" else yaw


def leg_ik(side: str, ankle_in_hip, foot_rot, hip_yaw_pitch: float) -> LegAngles:
    """Joint angles for one leg with the HipYawPitch fixed (shared with the other leg).

    The ankle position is reached exactly (within reach); the foot's roll and pitch exactly
    when the foot yaw agrees with the given HipYawPitch, else as close as the leg allows."""
    return LegAngles(*_leg_ik(side, _vec(ankle_in_hip), _mat(foot_rot), hip_yaw_pitch))


def _leg_ik(side: str, ankle_in_hip, foot_rot, hip_yaw_pitch: float) -> tuple[float, ...]:
    """leg_ik's angles as a tuple (LegAngles order), for a pose converted by _vec and _mat."""
    yaw = -hip_yaw_pitch if side == "left" else hip_yaw_pitch
    # u = Rz(-yaw) side rotation: undo the hip's yaw in the side frame
    s0, s1, s2 = _SIDE_ROT[side]
    c, s = math.cos(-yaw), math.sin(-yaw)
    u = ((c * s0[0] - s * s1[0], c * s0[1] - s * s1[1], c * s0[2] - s * s1[2]),
         (s * s0[0] + c * s1[0], s * s0[1] + c * s1[1], s * s0[2] + c * s1[2]),
         s2)
    (p0, p1, p2), ((r00, _, _), (r10, r11, r12), (r20, r21, r22)) = _rotate_pose(u, ankle_in_hip, foot_rot)
    # Position: hip roll from the lateral direction, then the planar pitch chain in the
    # leg's plane, Rx(-roll) p = (x, 0, z).
    roll = math.atan2(p1, -p2)
    c, s = math.cos(-roll), math.sin(-roll)
    x, y, z = p0, c * p1 - s * p2, s * p1 + c * p2
    knee = _knee(math.sqrt(x * x + y * y + z * z))
    alpha = math.atan2(_L2 * math.sin(knee), _L1 + _L2 * math.cos(knee))
    hip_pitch = math.atan2(-x, -z) - alpha
    # Orientation: what is left after the hip roll, m = Rx(-roll) r, must be
    # Ry(pitch sum) Rx(ankle roll).
    m00 = r00
    m11 = c * r11 - s * r21
    m12 = c * r12 - s * r22
    m20 = s * r10 + c * r20
    pitch_sum = math.atan2(-m20, m00)
    ankle_roll = math.atan2(-m12, m11)
    ankle_pitch = pitch_sum - hip_pitch - knee
    hip_roll = roll + (_QUARTER_PI if side == "left" else -_QUARTER_PI)
    return (hip_yaw_pitch, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll)


def legs_ik_tuples(left_ankle_in_hip, left_foot_rot, right_ankle_in_hip, right_foot_rot
                   ) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """legs_ik's angles as two tuples (LegAngles order), for the walk's tick."""
    left_ankle, left_rot = _vec(left_ankle_in_hip), _mat(left_foot_rot)
    right_ankle, right_rot = _vec(right_ankle_in_hip), _mat(right_foot_rot)
    hyp = 0.5 * (_hip_yaw_pitch("left", left_ankle, left_rot) + _hip_yaw_pitch("right", right_ankle, right_rot))
    return (_leg_ik("left", left_ankle, left_rot, hyp), _leg_ik("right", right_ankle, right_rot, hyp))


def legs_ik(left_ankle_in_hip, left_foot_rot, right_ankle_in_hip, right_foot_rot) -> tuple[LegAngles, LegAngles]:
    """Both legs; the shared HipYawPitch is the mean of what each leg would need
    (exact for both when the feet are yawed symmetrically, as the walk does). Positions are
    3-vectors and rotations 3x3 (numpy arrays or nested sequences)."""
    left, right = legs_ik_tuples(left_ankle_in_hip, left_foot_rot, right_ankle_in_hip, right_foot_rot)
    return LegAngles(*left), LegAngles(*right)
