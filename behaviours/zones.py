"""Ball-zone predicates that behaviours share, in the team frame (own goal at negative x),
built on the rule zones of field/zones.py.

`is_ball_in_goal_box` is the one function the goalie and the field players both call (seed
5.4.1 step 8: "Since the isInGoalBox function is shared between striker and goalie, the
goalie will always clear the ball if striker stops because it thinks the ball is in the
goal box"). The zones of the seed's Figure 5.1 (ballNearGoalBox, ballInAggroZone) have no
numbers in the text; their sizes are parameters of the caller (behaviours.goalie.params),
measured from the own goal line and the goal's centre line.
"""
from __future__ import annotations

from field import zones
from field.presets import FieldDims

Point = tuple[float, float]


def is_ball_in_goal_box(dims: FieldDims, ball_team: Point | None) -> bool:
    """The ball is in the own goal area (the seed's "goal box"; its lines included, as the
    rulebook counts a line to the area it bounds). No ball: False."""
    if ball_team is None:
        return False
    return zones.in_own_goal_area(dims, ball_team)


def striker_stops_for(dims: FieldDims, ball_team: Point | None, margin: float) -> bool:
    """The field players' isInGoalBox: the ball in the own goal area grown by `margin` (the
    team's goal_area_margin), where a field player holds off rather than enter the area.
    The goalie's 5.4.1 step 8 asks the same function with the same margin, so that the
    goalie clears every ball the striker stops for (the seed's shared isInGoalBox). No
    ball: False."""
    if ball_team is None:
        return False
    return (ball_team[0] < -dims.half_length + dims.goal_area_length + margin
            and abs(ball_team[1]) < dims.goal_area_width / 2.0 + margin)


def in_box_in_front_of_own_goal(dims: FieldDims, point_team: Point, depth: float, half_width: float) -> bool:
    """`point_team` lies in the rectangle from behind the own goal line (its width included)
    to `depth` in front of it, within `half_width` of the goal's centre line."""
    goal_x = -dims.half_length
    x, y = point_team
    return goal_x - dims.line_width <= x <= goal_x + depth and abs(y) <= half_width


def ball_near_goal_box(dims: FieldDims, ball_team: Point | None, depth: float, half_width: float) -> bool:
    """Seed 5.4.1 step 4, Figure 5.1: the area near the goal box (sizes from the caller)."""
    return ball_team is not None and in_box_in_front_of_own_goal(dims, ball_team, depth, half_width)


def ball_in_aggro_zone(dims: FieldDims, ball_team: Point | None, depth: float, half_width: float) -> bool:
    """Seed 5.4.2 step 1, Figure 5.1: the zone "much further away from the goal" in which
    the goalie may clear aggressively (sizes from the caller)."""
    return ball_team is not None and in_box_in_front_of_own_goal(dims, ball_team, depth, half_width)


def is_ball_on_our_side(ball_team: Point | None) -> bool:
    """Seed 5.8 step 3, isBallOnOurSide: the ball is in the own half (x < 0)."""
    return ball_team is not None and ball_team[0] < 0.0
