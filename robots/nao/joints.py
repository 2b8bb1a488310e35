"""The Nao V6 joint table shared by the MJCF model and the robot software.

Names, order, axes, limits and motor data from docs/reference.md (Aldebaran
documentation, ros-naoqi nao_description URDF V5.0). Order: the V6 low-level interface
(LoLA), 25 joints, no separate RHipYawPitch (it is coupled to LHipYawPitch).
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Joint:
    name: str
    axis: tuple[float, float, float]  # in the parent link frame, zero pose
    lower: float                      # rad (LHand/RHand: 0..1 open fraction)
    upper: float
    max_speed: float                  # rad/s, output no-load speed
    stall_torque: float               # Nm
    continuous_torque: float          # Nm


_S = 0.70710678
# (axis, limits, motor: speed, stall, continuous)
_HEAD_YAW = ((0, 0, 1), (-2.08567, 2.08567), (7.46, 2.15, 0.93))
_HEAD_PITCH = ((0, 1, 0), (-0.67195, 0.51487), (6.47, 2.48, 1.07))
_M_ARM_BIG = (7.94, 3.37, 0.39)
_M_SMALL = (6.47, 2.48, 1.07)
_M_YAW = (7.46, 2.15, 0.93)
_M_WRIST = (17.4, 0.48, 0.25)
_M_HAND = (24.3, 0.34, 0.18)
_M_HIP_ROLL = (4.53, 13.1, 3.58)
_M_PITCH = (6.96, 8.51, 2.33)


def _j(name, axis, limits, motor) -> Joint:
    return Joint(name, tuple(float(a) for a in axis), limits[0], limits[1], *motor)


JOINTS: tuple[Joint, ...] = (
    _j("HeadYaw", *_HEAD_YAW),
    _j("HeadPitch", *_HEAD_PITCH),
    _j("LShoulderPitch", (0, 1, 0), (-2.08567, 2.08567), _M_ARM_BIG),
    _j("LShoulderRoll", (0, 0, 1), (-0.31416, 1.32645), _M_SMALL),
    _j("LElbowYaw", (1, 0, 0), (-2.08567, 2.08567), _M_YAW),
    _j("LElbowRoll", (0, 0, 1), (-1.54462, -0.03491), _M_SMALL),
    _j("LWristYaw", (1, 0, 0), (-1.82387, 1.82387), _M_WRIST),
    _j("LHipYawPitch", (0, _S, -_S), (-1.14529, 0.74072), _M_HIP_ROLL),
    _j("LHipRoll", (1, 0, 0), (-0.37944, 0.79046), _M_HIP_ROLL),
    _j("LHipPitch", (0, 1, 0), (-1.53589, 0.48398), _M_PITCH),
    _j("LKneePitch", (0, 1, 0), (-0.09233, 2.11255), _M_PITCH),
    _j("LAnklePitch", (0, 1, 0), (-1.18944, 0.92258), _M_PITCH),
    _j("LAnkleRoll", (1, 0, 0), (-0.39776, 0.76899), _M_HIP_ROLL),
    _j("RHipRoll", (1, 0, 0), (-0.79046, 0.37944), _M_HIP_ROLL),
    _j("RHipPitch", (0, 1, 0), (-1.53589, 0.48398), _M_PITCH),
    _j("RKneePitch", (0, 1, 0), (-0.09233, 2.11255), _M_PITCH),
    _j("RAnklePitch", (0, 1, 0), (-1.1863, 0.93201), _M_PITCH),
    _j("RAnkleRoll", (1, 0, 0), (-0.76899, 0.39776), _M_HIP_ROLL),
    _j("RShoulderPitch", (0, 1, 0), (-2.08567, 2.08567), _M_ARM_BIG),
    _j("RShoulderRoll", (0, 0, 1), (-1.32645, 0.31416), _M_SMALL),
    _j("RElbowYaw", (1, 0, 0), (-2.08567, 2.08567), _M_YAW),
    _j("RElbowRoll", (0, 0, 1), (0.03491, 1.54462), _M_SMALL),
    _j("RWristYaw", (1, 0, 0), (-1.82387, 1.82387), _M_WRIST),
    _j("LHand", (0, 0, 0), (0.0, 1.0), _M_HAND),
    _j("RHand", (0, 0, 0), (0.0, 1.0), _M_HAND),
)

# The coupled joint NAOqi calls RHipYawPitch: driven by the LHipYawPitch motor.
R_HIP_YAW_PITCH = _j("RHipYawPitch", (0, _S, _S), (-1.14529, 0.74072), _M_HIP_ROLL)

JOINT_NAMES: tuple[str, ...] = tuple(j.name for j in JOINTS)
NUM_JOINTS = len(JOINTS)  # 25
JOINT_INDEX: dict[str, int] = {n: i for i, n in enumerate(JOINT_NAMES)}
assert NUM_JOINTS == 25
