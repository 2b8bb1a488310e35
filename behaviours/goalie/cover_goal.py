"""CoverGoal (seed 5.5) and getGoalCoverPos (5.5.1), team frame, metres.

GOAL_X = -dims.half_length (the own goal line), GOAL_Y = 0, GOAL_POST_Y = the post centres'
|y| (goal_inner_width / 2 + post_diameter / 2).
"""
from __future__ import annotations

import math

import msgspec

from behaviours.goalie.params import GoalieParams
from behaviours.goalie.situation import Situation, goal_post_y
from field import zones
from field.presets import FieldDims

_DEFAULT = GoalieParams()


def _sign(v: float) -> float:
    return 1.0 if v > 0.0 else (-1.0 if v < 0.0 else 0.0)


def get_goal_cover_pos(ball: tuple[float, float], dims: FieldDims,
                       params: GoalieParams = _DEFAULT) -> tuple[float, float]:
    """The best position to cover the goal against a ball at `ball` (team frame): on the
    midline from the ball to the goal centre, where it meets the line of cover through the
    post on the ball's side, pushed forward by a constant 10 degree skew; never closer than
    150 mm to the goal line."""
    p = params
    goal_x, goal_y, post_y = -dims.half_length, 0.0, goal_post_y(dims)
    ball_x, ball_y = ball
    # step 1: near the axes, hard-coded positions (no gradient to compute)
    if ball_x - goal_x < p.cover_near_line:
        target_x = goal_x + p.cover_near_line_x
        target_y = _sign(ball_y) * (post_y + p.cover_near_line_y)
    elif abs(ball_y - goal_y) < p.cover_axis_tolerance:
        target_y = goal_y
        target_x = goal_x + p.cover_axis_x
    else:
        # step 2: the midline's gradient m, the line of cover's m_bar, skewed by 10 degrees
        m = ball_y / (ball_x - goal_x)
        m_bar = -1.0 / m
        angle = _sign(m) * p.cover_skew
        s = math.tan(math.atan(m_bar) + angle) - m_bar
        m_bar += s
        # step 3: the intersection of the midline and the line of cover (through the post)
        c = ball_y - m * ball_x
        post_yy = _sign(ball_y) * post_y
        post_x = goal_x
        d = post_yy - m_bar * post_x
        target_x = (d - c) / (m - m_bar)
        target_y = m * target_x + c
    # step 4: capped 150 mm before the goal line
    if target_x - goal_x < p.cover_min_x:
        target_x = goal_x + p.cover_min_x
    return (target_x, target_y)


class WalkPlan(msgspec.Struct, frozen=True):
    """How a state calls walkToPoint: target pose (team frame), urgency and flags."""
    target: tuple[float, float, float]
    urgency: float
    keep_facing: bool
    use_avoidance: bool


def cover_goal(sit: Situation, params: GoalieParams, dims: FieldDims) -> WalkPlan:
    """5.5.1 step 5: walk to the cover point; urgency 0.6 within 300 mm (hysteresis), no
    robot avoidance in the own goal area, always facing the ball."""
    assert sit.ball_team is not None and sit.pose is not None
    tx, ty = get_goal_cover_pos(sit.ball_team, dims, params)
    heading = math.atan2(sit.ball_team[1] - ty, sit.ball_team[0] - tx)
    urgency = 1.0
    if my_dist_to_cover_point(sit, (tx, ty)) < params.cover_slow_distance:
        urgency = params.slow_urgency
    use_avoidance = not zones.in_own_goal_area(dims, (sit.pose[0], sit.pose[1]))
    return WalkPlan((tx, ty, heading), urgency, True, use_avoidance)


def my_dist_to_cover_point(sit: Situation, cover: tuple[float, float]) -> float:
    if sit.pose is None:
        return math.inf
    return math.hypot(sit.pose[0] - cover[0], sit.pose[1] - cover[1])
