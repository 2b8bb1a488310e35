"""Forward kinematics of the Nao V6 in pure numpy: torso -> every link, cameras, soles.

The published link offsets (docs/reference.md; Aldebaran documentation, ros-naoqi
nao_description URDF V5.0) are the named constants below, in metres. The MuJoCo model
(robots/nao/model.py) is built from the same constants, and the motion engine's leg
inverse kinematics uses them, so there is one source for the robot's geometry.

Conventions (as on the real robot): every link frame coincides in orientation with the
torso frame at the zero pose (x forward, y left, z up); a link frame sits at its joint
and turns about the joint axis of robots.nao.joints. The torso frame's origin is the
Nao's torso origin (126.5 mm below HeadYaw, 85 mm above the hips). A sole frame is the
ankle frame moved down by FOOT_HEIGHT (the URDF's l_sole/r_sole), not the centre of the
sole plate, which is SOLE_CENTRE_X forward of it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robots.nao.joints import JOINTS, NUM_JOINTS, R_HIP_YAW_PITCH

# --- link offsets (docs/reference.md, "link offsets") ---
NECK_OFFSET_Z = 0.1265        # 126.5 mm: torso origin -> HeadYaw
SHOULDER_OFFSET_Y = 0.098     # 98 mm
SHOULDER_OFFSET_Z = 0.100     # 100 mm
UPPER_ARM_LENGTH = 0.105      # 105 mm: ShoulderRoll -> ElbowYaw (x)
ELBOW_OFFSET_Y = 0.015        # 15 mm: ShoulderRoll -> ElbowYaw (y, outwards)
LOWER_ARM_LENGTH = 0.05595    # 55.95 mm: ElbowRoll -> WristYaw
HAND_OFFSET_X = 0.05775       # 57.75 mm: WristYaw -> hand (gripper) point
HAND_OFFSET_Z = 0.01231       # 12.31 mm, downwards
HIP_OFFSET_Y = 0.050          # 50 mm: torso origin -> hip (sideways)
HIP_OFFSET_Z = 0.085          # 85 mm: torso origin -> hip (downwards)
THIGH_LENGTH = 0.100          # 100 mm: hip -> knee
TIBIA_LENGTH = 0.1029         # 102.9 mm: knee -> ankle
FOOT_HEIGHT = 0.04519         # 45.19 mm: ankle -> sole

# --- cameras in the Head frame (docs/reference.md; pitch positive = looking down) ---
TOP_CAMERA_POS = (0.05871, 0.0, 0.06364)       # (58.71, 0, 63.64) mm
TOP_CAMERA_PITCH = math.radians(1.2)           # 1.2 deg
BOTTOM_CAMERA_POS = (0.05071, 0.0, 0.01774)    # (50.71, 0, 17.74) mm
BOTTOM_CAMERA_PITCH = math.radians(39.7)       # 39.7 deg
CAMERA_FOV = (math.radians(56.3), math.radians(43.7))  # (horizontal, vertical): OV5640, 56.3 x 43.7 deg

# --- IMU in the torso frame ---
ACCELEROMETER_POS = (-0.008, 0.00606, 0.027)   # (-8, 6.06, 27) mm
GYRO_POS = (-0.008, 0.006, 0.029)              # (-8, 6, 29) mm

# --- foot sole (ankle frame) ---
SOLE_TOE = 0.100              # 100 mm: ankle -> toe edge
SOLE_HEEL = 0.050             # 50 mm: ankle -> heel edge
SOLE_LENGTH = SOLE_TOE + SOLE_HEEL   # 150 mm
SOLE_WIDTH = 0.089            # 89 mm
SOLE_CENTRE_X = (SOLE_TOE - SOLE_HEEL) / 2   # 25 mm forward of the ankle
FSR_Z = -0.04511              # -45.11 mm: FSR plane in the ankle frame
FSR_MAX_FORCE = 25.0          # N, range of each FSR
ROBOT_MASS = 5.3              # kg, what the feet carry: about the published total (URDF V5 5.305 kg)
# FSR (x, y) in the ankle frame, mm in the comments (docs/reference.md)
FSR_POSITIONS: dict[str, tuple[float, float]] = {
    "LFsrFL": (0.07025, 0.0299),     # (70.25, 29.9)
    "LFsrFR": (0.07025, -0.0231),    # (70.25, -23.1)
    "LFsrRL": (-0.03025, 0.0299),    # (-30.25, 29.9)
    "LFsrRR": (-0.02965, -0.0191),   # (-29.65, -19.1)
    "RFsrFL": (0.07025, 0.0231),     # (70.25, 23.1)
    "RFsrFR": (0.07025, -0.0299),    # (70.25, -29.9)
    "RFsrRL": (-0.02965, 0.0191),    # (-29.65, 19.1)
    "RFsrRR": (-0.03025, -0.0299),   # (-30.25, -29.9)
}
# The sole is not published as offset sideways; the FSRs sit about 4.4 mm outwards of the
# ankle on average, so the modelled sole plate is centred there (an assumption).
SOLE_CENTRE_Y_LEFT = float(np.mean([p[1] for n, p in FSR_POSITIONS.items() if n[0] == "L"]))


@dataclass(frozen=True)
class Link:
    """A link frame: its parent, the offset of its joint in the parent frame, its joint."""
    name: str
    parent: str | None
    offset: tuple[float, float, float]
    joint: str | None


def _arm(side: str) -> tuple[Link, ...]:
    s = 1.0 if side == "L" else -1.0
    return (
        Link(f"{side}Shoulder", "torso", (0.0, s * SHOULDER_OFFSET_Y, SHOULDER_OFFSET_Z), f"{side}ShoulderPitch"),
        Link(f"{side}Bicep", f"{side}Shoulder", (0.0, 0.0, 0.0), f"{side}ShoulderRoll"),
        Link(f"{side}Elbow", f"{side}Bicep", (UPPER_ARM_LENGTH, s * ELBOW_OFFSET_Y, 0.0), f"{side}ElbowYaw"),
        Link(f"{side}ForeArm", f"{side}Elbow", (0.0, 0.0, 0.0), f"{side}ElbowRoll"),
        Link(f"{side}Wrist", f"{side}ForeArm", (LOWER_ARM_LENGTH, 0.0, 0.0), f"{side}WristYaw"),
    )


def _leg(side: str) -> tuple[Link, ...]:
    s = 1.0 if side == "L" else -1.0
    return (
        Link(f"{side}Pelvis", "torso", (0.0, s * HIP_OFFSET_Y, -HIP_OFFSET_Z), f"{side}HipYawPitch"),
        Link(f"{side}Hip", f"{side}Pelvis", (0.0, 0.0, 0.0), f"{side}HipRoll"),
        Link(f"{side}Thigh", f"{side}Hip", (0.0, 0.0, 0.0), f"{side}HipPitch"),
        Link(f"{side}Tibia", f"{side}Thigh", (0.0, 0.0, -THIGH_LENGTH), f"{side}KneePitch"),
        Link(f"{side}AnklePitch", f"{side}Tibia", (0.0, 0.0, -TIBIA_LENGTH), f"{side}AnklePitch"),
        Link(f"{side}Foot", f"{side}AnklePitch", (0.0, 0.0, 0.0), f"{side}AnkleRoll"),
    )


# The kinematic tree, parents before children. Hand joints (LHand/RHand) open the fingers
# and move no link frame used here.
LINKS: tuple[Link, ...] = (
    Link("torso", None, (0.0, 0.0, 0.0), None),
    Link("Neck", "torso", (0.0, 0.0, NECK_OFFSET_Z), "HeadYaw"),
    Link("Head", "Neck", (0.0, 0.0, 0.0), "HeadPitch"),
    *_arm("L"), *_arm("R"), *_leg("L"), *_leg("R"),
)
LINK_NAMES: tuple[str, ...] = tuple(link.name for link in LINKS)

_AXIS: dict[str, np.ndarray] = {j.name: np.asarray(j.axis, dtype=float) for j in JOINTS}
_AXIS[R_HIP_YAW_PITCH.name] = np.asarray(R_HIP_YAW_PITCH.axis, dtype=float)
_UNIT_AXIS: dict[str, tuple[float, float, float]] = {
    name: tuple((a / np.linalg.norm(a)).tolist()) for name, a in _AXIS.items() if np.linalg.norm(a) > 0.0}
_LINK_INDEX = {link.name: i for i, link in enumerate(LINKS)}


def rot_x(a: float) -> np.ndarray:
    """Rotation about x by `a` (rad); rot_y, rot_z likewise. Shared by FK, leg IK and the
    IMU filters."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rpy_to_matrix(roll: float, pitch: float, yaw: float = 0.0) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) (ZYX intrinsic)."""
    return rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)


def _rotation_rows(x: float, y: float, z: float, angle: float) -> list[list[float]]:
    """Rows of the rotation about the unit axis (x, y, z) by angle (Rodrigues, written out:
    the kinematic chains run every tick, where small numpy temporaries dominate)."""
    c, s = math.cos(angle), math.sin(angle)
    t = 1.0 - c
    return [[c + t * x * x, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, c + t * y * y, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, c + t * z * z]]


def rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """3x3 rotation about a (not necessarily unit) axis by angle (Rodrigues)."""
    a = np.asarray(axis, dtype=float)
    x, y, z = (a / np.linalg.norm(a)).tolist()
    return np.array(_rotation_rows(x, y, z, angle))


def _joint_transform(axis: tuple[float, float, float], angle: float, pos) -> np.ndarray:
    """4x4: rotation about the unit `axis` by `angle`, then the offset `pos`."""
    r = _rotation_rows(*axis, angle)
    return np.array([[*r[0], pos[0]], [*r[1], pos[1]], [*r[2], pos[2]], [0.0, 0.0, 0.0, 1.0]])


def transform(rot: np.ndarray | None = None, pos=(0.0, 0.0, 0.0)) -> np.ndarray:
    t = np.eye(4)
    if rot is not None:
        t[:3, :3] = rot
    t[:3, 3] = pos
    return t


def joint_angles(q) -> dict[str, float]:
    """Angles by joint name from a 25-vector in the official order (plus RHipYawPitch,
    which the single hip motor holds equal to LHipYawPitch)."""
    q = np.asarray(q, dtype=float)
    if q.shape != (NUM_JOINTS,):
        raise ValueError(f"q: shape {q.shape}; allowed: ({NUM_JOINTS},) in the order of robots.nao.joints")
    angles = {j.name: float(q[i]) for i, j in enumerate(JOINTS)}
    angles[R_HIP_YAW_PITCH.name] = angles["LHipYawPitch"]
    return angles


def link_transforms(q) -> dict[str, np.ndarray]:
    """torso -> link frame (4x4) for every link of LINKS at joint angles q (25, official order)."""
    angles = joint_angles(q)
    out: dict[str, np.ndarray] = {}
    for link in LINKS:
        if link.parent is None:
            out[link.name] = np.eye(4)
            continue
        out[link.name] = out[link.parent] @ _joint_transform(_UNIT_AXIS[link.joint], angles[link.joint],
                                                             link.offset)
    return out


def link_transform(q, name: str) -> np.ndarray:
    """torso -> one link frame (4x4): only the chain from the torso to that link."""
    angles = joint_angles(q)
    chain = []
    link = LINKS[_LINK_INDEX[name]]
    while link.parent is not None:
        chain.append(link)
        link = LINKS[_LINK_INDEX[link.parent]]
    t = np.eye(4)
    for link in reversed(chain):
        t = t @ _joint_transform(_UNIT_AXIS[link.joint], angles[link.joint], link.offset)
    return t


def _pitch(angle: float) -> np.ndarray:
    return rotation(np.array([0.0, 1.0, 0.0]), angle)


HEAD_TO_TOP_CAMERA = transform(_pitch(TOP_CAMERA_PITCH), TOP_CAMERA_POS)
HEAD_TO_BOTTOM_CAMERA = transform(_pitch(BOTTOM_CAMERA_PITCH), BOTTOM_CAMERA_POS)
FOOT_TO_SOLE = transform(None, (0.0, 0.0, -FOOT_HEIGHT))
WRIST_TO_HAND = transform(None, (HAND_OFFSET_X, 0.0, -HAND_OFFSET_Z))


def torso_to_camera(q, camera: str) -> np.ndarray:
    """torso -> camera frame ("top" or "bottom"); camera frame x along the optical axis,
    y left, z up."""
    head = link_transform(q, "Head")
    if camera == "top":
        return head @ HEAD_TO_TOP_CAMERA
    if camera == "bottom":
        return head @ HEAD_TO_BOTTOM_CAMERA
    raise ValueError(f"camera: {camera!r}; allowed: 'top', 'bottom'")


def torso_to_sole(q, side: str) -> np.ndarray:
    """torso -> sole frame ("left" or "right"): below the ankle on the sole plane."""
    if side not in ("left", "right"):
        raise ValueError(f"side: {side!r}; allowed: 'left', 'right'")
    foot = link_transform(q, "LFoot" if side == "left" else "RFoot")
    return foot @ FOOT_TO_SOLE


def torso_to_hand(q, side: str) -> np.ndarray:
    """torso -> hand (gripper) point ("left" or "right")."""
    if side not in ("left", "right"):
        raise ValueError(f"side: {side!r}; allowed: 'left', 'right'")
    wrist = link_transform(q, "LWrist" if side == "left" else "RWrist")
    return wrist @ WRIST_TO_HAND


def leg_to_sole(side: str, hip_yaw_pitch: float, hip_roll: float, hip_pitch: float,
                knee_pitch: float, ankle_pitch: float, ankle_roll: float) -> np.ndarray:
    """torso -> sole (4x4) of one leg from its six angles, without building the whole
    body (the motion engine's inner loop)."""
    if side not in ("left", "right"):
        raise ValueError(f"side: {side!r}; allowed: 'left', 'right'")
    s = 1.0 if side == "left" else -1.0
    # Composed in scalars (rotation r, position p), using that the other five joints turn
    # about x or y: this runs for both legs every tick, where 4x4 numpy products cost more.
    r = _rotation_rows(*_UNIT_AXIS["LHipYawPitch" if side == "left" else "RHipYawPitch"], hip_yaw_pitch)
    p = [0.0, s * HIP_OFFSET_Y, -HIP_OFFSET_Z]
    r = _times_rot_y(_times_rot_x(r, hip_roll), hip_pitch)
    _advance_z(p, r, -THIGH_LENGTH)
    r = _times_rot_y(r, knee_pitch)
    _advance_z(p, r, -TIBIA_LENGTH)
    r = _times_rot_x(_times_rot_y(r, ankle_pitch), ankle_roll)
    _advance_z(p, r, -FOOT_HEIGHT)
    return np.array([[*r[0], p[0]], [*r[1], p[1]], [*r[2], p[2]], [0.0, 0.0, 0.0, 1.0]])


def _times_rot_x(r: list[list[float]], angle: float) -> list[list[float]]:
    """r @ Rx(angle), rows."""
    c, s = math.cos(angle), math.sin(angle)
    return [[a, b * c + d * s, d * c - b * s] for a, b, d in r]


def _times_rot_y(r: list[list[float]], angle: float) -> list[list[float]]:
    """r @ Ry(angle), rows."""
    c, s = math.cos(angle), math.sin(angle)
    return [[a * c - d * s, b, a * s + d * c] for a, b, d in r]


def _advance_z(p: list[float], r: list[list[float]], dz: float) -> None:
    """p += r @ (0, 0, dz): the next joint, dz along the current frame's z."""
    for i in range(3):
        p[i] += r[i][2] * dz


def torso_height_above_soles(q) -> float:
    """Height of the torso origin above the lower of the two soles, torso upright (a pose's
    standing height: where to place the torso so the soles touch the ground)."""
    left = torso_to_sole(q, "left")[2, 3]
    right = torso_to_sole(q, "right")[2, 3]
    return -float(min(left, right))


# Torso origin above the ground at the zero pose: 333.09 mm
TORSO_HEIGHT_ZERO_POSE = HIP_OFFSET_Z + THIGH_LENGTH + TIBIA_LENGTH + FOOT_HEIGHT
