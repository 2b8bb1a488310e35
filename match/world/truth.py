"""Ground truth the world reports about a robot and the ball (for the referee, the
spectator, the recorder and tests; never for a robot process)."""
from __future__ import annotations

import math

import msgspec
import numpy as np

# A robot is fallen when its torso leans more than this from upright, or is this low.
FALLEN_TILT = math.radians(50.0)
FALLEN_TORSO_HEIGHT = 0.18   # m; standing ~0.31, the deepest squat pose ~0.24, lying < 0.12


# msgspec Structs, not dataclasses: the world builds one per robot every tick, and a
# Struct is built ~10x faster than a frozen dataclass
class RobotTruth(msgspec.Struct, frozen=True):
    pose_field: tuple[float, float, float]        # between the soles on the ground; heading
    torso_pos: tuple[float, float, float]         # m, field frame
    torso_rpy: tuple[float, float, float]         # rad, roll pitch yaw (z-y-x), field frame
    torso_vel: tuple[float, float, float]         # m/s, linear, field frame
    fallen: bool


class BallTruth(msgspec.Struct, frozen=True):
    position: tuple[float, float, float]   # m, centre, field frame
    velocity: tuple[float, float, float]   # m/s


def _flat(rot) -> list[float]:
    return np.asarray(rot, dtype=float).reshape(9).tolist()


# The maths on a row-major rotation's 9 floats: the world asks for every robot every tick.
def _rpy(r: list[float]) -> tuple[float, float, float]:
    return (math.atan2(r[7], r[8]), math.asin(max(-1.0, min(1.0, -r[6]))), math.atan2(r[3], r[0]))


def _tilt(r: list[float]) -> float:
    return math.acos(max(-1.0, min(1.0, r[8])))


def rpy_from_matrix(rot: np.ndarray) -> tuple[float, float, float]:
    """Roll, pitch, yaw of a rotation matrix R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return _rpy(_flat(rot))


def tilt_from_matrix(rot: np.ndarray) -> float:
    """Angle between the body's z axis and the vertical."""
    return _tilt(_flat(rot))


def heading_from_matrix(rot: np.ndarray) -> float:
    """Direction of the body's x axis projected on the ground (its forward direction)."""
    r = _flat(rot)
    return math.atan2(r[3], r[0])


def is_fallen(tilt: float, torso_height: float) -> bool:
    return tilt > FALLEN_TILT or torso_height < FALLEN_TORSO_HEIGHT


def robot_truth_from_state(xmat: list[float], soles: list[list[float]], torso: list[float],
                           vel: list[float]) -> RobotTruth:
    """A robot's truth from its torso's row-major rotation (9 floats), its two sole centres,
    torso position and linear velocity."""
    (lx, ly, _), (rx, ry, _) = soles
    rpy = _rpy(xmat)
    return RobotTruth(
        pose_field=(0.5 * (lx + rx), 0.5 * (ly + ry), rpy[2]),
        torso_pos=(torso[0], torso[1], torso[2]), torso_rpy=rpy,
        torso_vel=(vel[0], vel[1], vel[2]),
        fallen=is_fallen(_tilt(xmat), torso[2]))
