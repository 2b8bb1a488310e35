"""ReturnOrigin (seed 5.3): back to the goal centre, looping round the posts.

The origin is GOAL_X + origin_offset on the goal's axis, facing the field (the seed's
"goal centre" as a place to stand: its on-axis cover position, 5.5.1 step 1);
myDistanceToGoal is the goalie's distance to it.
"""
from __future__ import annotations

import math

from behaviours.goalie.cover_goal import WalkPlan
from behaviours.goalie.params import GoalieParams
from behaviours.goalie.situation import Situation
from field.presets import FieldDims


def origin_pose(dims: FieldDims, params: GoalieParams) -> tuple[float, float, float]:
    return (-dims.half_length + params.origin_offset, 0.0, 0.0)


def my_distance_to_goal(sit: Situation, dims: FieldDims, params: GoalieParams) -> float:
    if sit.pose is None:
        return math.inf
    ox, oy, _ = origin_pose(dims, params)
    return math.hypot(sit.pose[0] - ox, sit.pose[1] - oy)


def return_origin(sit: Situation, params: GoalieParams, dims: FieldDims) -> WalkPlan:
    assert sit.pose is not None
    p = params
    distance = my_distance_to_goal(sit, dims, p)
    target_x, target_y, heading = origin_pose(dims, p)
    # step 1: face the ball while walking only within 1000 mm of the goal
    keep_facing = False
    if distance < p.keep_facing_distance:
        keep_facing = True
    # step 2: still beside the posts: aim 400 mm further out so the walk loops round them
    if abs(sit.pose[1]) - p.post_avoid_margin > sit.goal_post_y:
        target_x += p.post_avoid_x
    # step 3: slow down close to the goal (hysteresis against overshoot)
    urgency = 1.0
    if distance < p.return_slow_distance:
        urgency = p.slow_urgency
    return WalkPlan((target_x, target_y, heading), urgency, keep_facing, True)


def return_heading(sit: Situation, dims: FieldDims, params: GoalieParams) -> float:
    """The heading ReturnOrigin turns to: the ball's bearing while keepFacing with a ball
    known, else the origin's heading."""
    if sit.pose is not None and sit.ball_team is not None \
            and my_distance_to_goal(sit, dims, params) < params.keep_facing_distance:
        return math.atan2(sit.ball_team[1] - sit.pose[1], sit.ball_team[0] - sit.pose[0])
    return origin_pose(dims, params)[2]
