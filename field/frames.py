"""Conversions between the project's 2D frames, for points (x, y) and poses (x, y, theta).

Frames (docs/architecture.md, Frames and units):
- field: origin at the centre spot, x towards the goal the home team (team 0) attacks in
  the first half, y left. The world, the GameController and the spectator use it.
- team: own goal at negative x whatever the half. A team that attacks +x of the field is
  in a team frame equal to the field frame; the other team's is rotated by pi.
- robot-relative (`_rel`): origin between the robot's feet on the ground, x forward, y left.

Every conversion goes through this module, so a frame mix-up is fixed in one place.
Angles come out wrapped to [-pi, pi).
"""
from __future__ import annotations

import math

Point = tuple[float, float]
Pose = tuple[float, float, float]


def wrap_angle(angle: float) -> float:
    """`angle` wrapped to [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


# ---- poses as rigid transforms -------------------------------------------------------

def pose_compose(a: Pose, b: Pose) -> Pose:
    """The pose `b` (given in the frame of `a`) expressed in `a`'s parent frame."""
    ax, ay, at = a
    c, s = math.cos(at), math.sin(at)
    return (ax + c * b[0] - s * b[1], ay + s * b[0] + c * b[1], wrap_angle(at + b[2]))


def pose_inverse(a: Pose) -> Pose:
    """The parent frame's pose seen from `a` (so `pose_compose(a, pose_inverse(a))` = 0)."""
    ax, ay, at = a
    c, s = math.cos(at), math.sin(at)
    return (-c * ax - s * ay, s * ax - c * ay, wrap_angle(-at))


# ---- robot-relative <-> field ---------------------------------------------------------

def point_rel_to_field(point_rel: Point, robot_pose_field: Pose) -> Point:
    """A point seen by the robot (x forward, y left) in field coordinates."""
    x, y, _ = pose_compose(robot_pose_field, (point_rel[0], point_rel[1], 0.0))
    return (x, y)


def point_field_to_rel(point_field: Point, robot_pose_field: Pose) -> Point:
    """A field point as the robot at `robot_pose_field` sees it."""
    rx, ry, rt = robot_pose_field
    dx, dy = point_field[0] - rx, point_field[1] - ry
    c, s = math.cos(rt), math.sin(rt)
    return (c * dx + s * dy, -s * dx + c * dy)


def pose_rel_to_field(pose_rel: Pose, robot_pose_field: Pose) -> Pose:
    return pose_compose(robot_pose_field, pose_rel)


def pose_field_to_rel(pose_field: Pose, robot_pose_field: Pose) -> Pose:
    return pose_compose(pose_inverse(robot_pose_field), pose_field)


# ---- field <-> team ------------------------------------------------------------------
# `attacks_positive_x`: the team attacks the goal at +x of the field frame (team 0 in the
# first half, team 1 in the second). The map is a rotation by pi otherwise, its own inverse.

def attacks_positive_x(team: int, first_half: bool) -> bool:
    """Team 0 (home) attacks +x in the first half, team 1 in the second."""
    return (team == 0) == first_half


def point_field_to_team(point_field: Point, attacks_positive_x: bool) -> Point:
    if attacks_positive_x:
        return (float(point_field[0]), float(point_field[1]))
    return (-point_field[0], -point_field[1])


def point_team_to_field(point_team: Point, attacks_positive_x: bool) -> Point:
    return point_field_to_team(point_team, attacks_positive_x)


def pose_field_to_team(pose_field: Pose, attacks_positive_x: bool) -> Pose:
    x, y, t = pose_field
    if attacks_positive_x:
        return (float(x), float(y), wrap_angle(t))
    return (-x, -y, wrap_angle(t + math.pi))


def pose_team_to_field(pose_team: Pose, attacks_positive_x: bool) -> Pose:
    return pose_field_to_team(pose_team, attacks_positive_x)


def vector_field_to_team(vector_field: Point, attacks_positive_x: bool) -> Point:
    """A direction or velocity (no origin): same map as points, the origin is shared."""
    return point_field_to_team(vector_field, attacks_positive_x)


def vector_rel_to_field(vector_rel: Point, robot_heading_field: float) -> Point:
    """A direction or velocity seen by the robot, in field axes (rotation only)."""
    c, s = math.cos(robot_heading_field), math.sin(robot_heading_field)
    return (c * vector_rel[0] - s * vector_rel[1], s * vector_rel[0] + c * vector_rel[1])


def vector_field_to_rel(vector_field: Point, robot_heading_field: float) -> Point:
    c, s = math.cos(robot_heading_field), math.sin(robot_heading_field)
    return (c * vector_field[0] + s * vector_field[1], -s * vector_field[0] + c * vector_field[1])
