"""Ground truth the world reports about a robot and the ball (for the referee, the
spectator, the recorder and tests; never for a robot process)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# A robot is fallen when its torso leans more than this from upright, or is this low.
FALLEN_TILT = math.radians(50.0)
FALLEN_TORSO_HEIGHT = 0.18   # m; standing ~0.31, the deepest squat pose ~0.24, lying < 0.12


@dataclass(frozen=True)
class RobotTruth:
    pose_field: tuple[float, float, float]        # between the soles on the ground; heading
    torso_pos: tuple[float, float, float]         # m, field frame
    torso_rpy: tuple[float, float, float]         # rad, roll pitch yaw (z-y-x), field frame
    torso_vel: tuple[float, float, float]         # m/s, linear, field frame
    fallen: bool


@dataclass(frozen=True)
class BallTruth:
    position: tuple[float, float, float]   # m, centre, field frame
    velocity: tuple[float, float, float]   # m/s


def rpy_from_matrix(rot: np.ndarray) -> tuple[float, float, float]:
    """Roll, pitch, yaw of a rotation matrix R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r = np.asarray(rot, dtype=float).reshape(3, 3)
    pitch = math.asin(max(-1.0, min(1.0, -r[2, 0])))
    roll = math.atan2(r[2, 1], r[2, 2])
    yaw = math.atan2(r[1, 0], r[0, 0])
    return (roll, pitch, yaw)


def tilt_from_matrix(rot: np.ndarray) -> float:
    """Angle between the body's z axis and the vertical."""
    r = np.asarray(rot, dtype=float).reshape(3, 3)
    return math.acos(max(-1.0, min(1.0, float(r[2, 2]))))


def heading_from_matrix(rot: np.ndarray) -> float:
    """Direction of the body's x axis projected on the ground (its forward direction)."""
    r = np.asarray(rot, dtype=float).reshape(3, 3)
    return math.atan2(r[1, 0], r[0, 0])


def is_fallen(tilt: float, torso_height: float) -> bool:
    return tilt > FALLEN_TILT or torso_height < FALLEN_TORSO_HEIGHT


def robot_truth_from_state(xmat: list[float], soles: list[list[float]], torso: list[float],
                           vel: list[float]) -> RobotTruth:
    """A robot's truth from its torso's row-major rotation (9 floats), its two sole centres,
    torso position and linear velocity: scalar maths, since the world asks for every robot
    on every tick."""
    r00, _, _, r10, _, _, r20, r21, r22 = xmat
    (lx, ly, _), (rx, ry, _) = soles
    yaw = math.atan2(r10, r00)
    tilt = math.acos(max(-1.0, min(1.0, r22)))
    return RobotTruth(
        pose_field=(0.5 * (lx + rx), 0.5 * (ly + ry), yaw),
        torso_pos=(torso[0], torso[1], torso[2]),
        torso_rpy=(math.atan2(r21, r22), math.asin(max(-1.0, min(1.0, -r20))), yaw),
        torso_vel=(vel[0], vel[1], vel[2]),
        fallen=is_fallen(tilt, torso[2]))
