"""Team-frame <-> robot-frame points for skills, through field/frames.py (its conversions
are frame-generic rigid transforms: `point_field_to_rel(p, pose)` maps a point given in the
frame `pose` is expressed in, here the team frame)."""
from __future__ import annotations

import math

from field import frames

Point = tuple[float, float]
Pose = tuple[float, float, float]

wrap_angle = frames.wrap_angle


def team_to_rel(point_team: Point, pose_team: Pose) -> Point:
    return frames.point_field_to_rel(point_team, pose_team)


def rel_to_team(point_rel: Point, pose_team: Pose) -> Point:
    return frames.point_rel_to_field(point_rel, pose_team)


def bearing_team(from_team: Point, to_team: Point) -> float:
    """Direction (team frame, rad) from one point to another."""
    return math.atan2(to_team[1] - from_team[1], to_team[0] - from_team[0])


def clamp(value: float, limit: float) -> float:
    return limit if value > limit else (-limit if value < -limit else value)
