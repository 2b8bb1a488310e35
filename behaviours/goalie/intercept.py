"""Intercept (seed 5.4): shouldClear (5.4.1), shouldBeAggressive (5.4.2), and the Striker
skill with the goalie's exceptions.

Each condition returns (result, label); the label names the numbered step that returned,
e.g. "5.4.1.3:True", for the decision's values. `transition_out` (5.9.3) widens the zones
and loosens the distances so that a goalie already in Intercept stays committed.
"""
from __future__ import annotations

import dataclasses
import math

from behaviours import zones
from behaviours.goalie.params import GoalieParams
from behaviours.goalie.situation import Situation
from behaviours.skills.kick_guard import forward_target, push_safe, refused_kick_params
from behaviours.skills.kick_hold import KickHold
from behaviours.skills.search import search_for_ball
from behaviours.skills.striker import STRIKER, StrikerAction, striker
from field.presets import FieldDims
from robots.comm.team_message import TeamMessage
from robots.representations import Blackboard

# The goalie's exception to the Striker skill: it never kicks with its heading more than
# 80 deg from +x of the team frame, so a clearance never goes towards its own goal.
GOALIE_STRIKER = dataclasses.replace(STRIKER, max_kick_heading_team=math.radians(80.0))


def is_close_to_goal(sit: Situation, params: GoalieParams, dims: FieldDims) -> bool:
    """isCloseToGoal (5.4.1 step 2): the goalie stands in its goal area grown by
    `close_to_goal_margin` on every side (the goal itself included)."""
    if sit.pose is None:
        return False
    x, y = sit.pose[0], sit.pose[1]
    goal_x, m = -dims.half_length, params.close_to_goal_margin
    return (goal_x - dims.goal_depth - m <= x <= goal_x + dims.goal_area_length + m
            and abs(y) <= dims.goal_area_width / 2.0 + m)


def teammate_sees_ball(t: TeamMessage, params: GoalieParams) -> bool:
    """Not NaN distToBall (5.4.1 step 6): the teammate reports a ball seen recently."""
    return t.ball_valid and t.ball_age < params.teammate_ball_age and math.isfinite(t.distance_to_ball)


def find_striker(sit: Situation, params: GoalieParams) -> TeamMessage | None:
    """5.4.1 step 6: the teammate nearest the ball that is not fallen and sees the ball."""
    best = None
    for t in sit.teammates:
        if not t.fallen and not t.penalized:
            if teammate_sees_ball(t, params) and (best is None or t.distance_to_ball < best.distance_to_ball):
                best = t
    return best


def should_clear(sit: Situation, params: GoalieParams, dims: FieldDims,
                 transition_out: bool = False, striker_hold_margin: float = 0.0) -> tuple[bool, str]:
    """Seed 5.4.1. `striker_hold_margin`: how far outside the goal area the team's field
    players hold off a ball (step 8 clears every ball they stop for; 0: the area itself)."""
    p = params
    if not p.should_clear:
        return False, "5.4.1:off"
    zone_buffer = p.transition_out_zone_buffer if transition_out else 0.0
    dist_buffer = p.transition_out_distance_buffer if transition_out else 0.0
    # 1: the team knows nothing of the ball
    if sit.balls_visible_to_team == 0:
        return False, "5.4.1.1:False"
    # 2: not seen by the goalie and the goalie away from its goal: no circling outside
    if not sit.my_ball_seen and not is_close_to_goal(sit, p, dims):
        return False, "5.4.1.2:False"
    # 3: the ball in the goal box: only the goalie may go there
    if zones.is_ball_in_goal_box(dims, sit.ball_team):
        return True, "5.4.1.3:True"
    # 4: the ball must be near the goal box (Figure 5.1)
    if not zones.ball_near_goal_box(dims, sit.ball_team, p.near_goal_box_depth + zone_buffer,
                                    p.near_goal_box_half_width + zone_buffer):
        return False, "5.4.1.4:False"
    # 5: far from the ball with an enemy at it: the cover would be open too long
    if sit.my_dist_to_ball > p.clear_enemy_my_distance + dist_buffer:
        if not transition_out and not robots_confirmed(sit, p):
            return False, "5.4.1.5:robots_unconfirmed"
        for enemy in sit.enemies_rel:
            if sit.dist_to_ball(enemy) < p.clear_enemy_ball_distance:
                return False, "5.4.1.5:False"
    # 6: a striker that is up and sees the ball; none: clear
    striker_mate = find_striker(sit, p)
    if striker_mate is None:
        return True, "5.4.1.6:True"
    # 7: the goalie gets there first, with a margin in the striker's favour
    if sit.my_dist_to_ball > p.striker_near_distance and \
            striker_mate.distance_to_ball - (p.striker_margin - dist_buffer) > sit.my_dist_to_ball:
        return True, "5.4.1.7:True"
    # 8: the striker stops because it thinks the ball is in the goal box: clear (the field
    # players' own isInGoalBox, margin included, as the seed shares the function)
    if zones.striker_stops_for(dims, striker_mate.ball_team, striker_hold_margin):
        return True, "5.4.1.8:True"
    return False, "5.4.1.8:False"


def robots_confirmed(sit: Situation, params: GoalieParams) -> bool:
    """Has the own ball been seen long enough for the robot filter to report the robots
    beside it (`robots_confirm_time`, its confirm window)? Before, no track near the ball
    is no evidence that nobody is there (a goalie already in Intercept is not asked)."""
    return sit.ball_seen_for >= params.robots_confirm_time


def nearest_to_ball(sit: Situation) -> float:
    """getNearestToBall (5.4.2 step 2): the distance to the ball of the robot nearest to it
    other than the goalie, from the robot filter's tracks and the teammates' messages."""
    best = math.inf
    for r in sit.robots_rel:
        best = min(best, sit.dist_to_ball(r))
    if sit.ball_team is not None:
        bx, by = sit.ball_team
        for t in sit.teammates:
            if t.penalized:
                continue
            px, py = t.pose_team[0], t.pose_team[1]
            best = min(best, math.hypot(px - bx, py - by))
    return best


def should_be_aggressive(sit: Situation, params: GoalieParams, dims: FieldDims,
                         transition_out: bool = False) -> tuple[bool, str]:
    p = params
    if not p.should_be_aggressive:
        return False, "5.4.2:off"
    zone_buffer = p.transition_out_zone_buffer if transition_out else 0.0
    dist_buffer = p.transition_out_distance_buffer if transition_out else 0.0
    # 1: the goalie sees the ball and it is in the aggro zone
    in_zone = zones.ball_in_aggro_zone(dims, sit.ball_team, p.aggro_zone_depth + zone_buffer,
                                       p.aggro_zone_half_width + zone_buffer)
    if not sit.my_ball_seen or not in_zone:
        return False, "5.4.2.1:False"
    # 2: the one safe case: nobody within 500 mm of the ball, and nobody nearer than the goalie
    if not transition_out and not robots_confirmed(sit, p):
        return False, "5.4.2.2:robots_unconfirmed"
    closest = nearest_to_ball(sit)
    if closest > p.aggressive_closest_distance - dist_buffer and closest + dist_buffer > sit.my_dist_to_ball:
        return True, "5.4.2.2:True"
    return False, "5.4.2.2:False"


def clear_target(ball_team: tuple[float, float], dims: FieldDims, params: GoalieParams) -> tuple[float, float]:
    """Where a clearance aims: ahead of the ball towards the touch line on its side, so it
    leaves the goal's front and never goes towards the own goal."""
    x = min(ball_team[0] + params.clear_forward, dims.half_length)
    y = math.copysign(params.clear_side_fraction * dims.half_width, ball_team[1])
    return (x, y)


def intercept(board: Blackboard, sit: Situation, params: GoalieParams, dims: FieldDims,
              hold: KickHold | None = None) -> StrikerAction:
    """The Striker skill with the goalie's exceptions; without its own sight of the ball
    the goalie searches for it (towards the team ball: 5.4.1 step 2). `hold`: the goalie's
    KickHold (behaviours/skills/kick_hold.py), which keeps a kick asked for until it runs."""
    if not sit.my_ball_seen or sit.ball_team is None:
        return StrikerAction(search_for_ball(board, sit.ball_team), "search")
    target = forward_target(sit.ball_team, clear_target(sit.ball_team, dims, params))
    action = striker(board, target, GOALIE_STRIKER)
    pose = board.estimate.pose

    def safe() -> bool:
        return push_safe(pose.pose_team, pose.std[2], sit.ball_team, lost=pose.is_lost)

    if action.sub_state == "kick" and not safe():
        # the own-goal guard (behaviours/skills/kick_guard.py): its heading, widened by its
        # uncertainty, could send the clearance back: line up instead
        action = striker(board, target, refused_kick_params(GOALIE_STRIKER))
    if hold is not None:
        action = hold.apply(board, action, target, safe=safe)
    return action
