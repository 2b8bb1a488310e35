"""Transitions (seed 5.9): sharedTransition (5.9.1), the Anticipate entry and exit
hysteresis (5.9.2) and the Intercept commitment (5.9.3).

Pure functions of already evaluated conditions, each returning (next state, label naming
the step that decided).
"""
from __future__ import annotations

from behaviours.goalie.params import GoalieParams

LOST_SCAN = "LostScan"
RETURN_ORIGIN = "ReturnOrigin"
INTERCEPT = "Intercept"
COVER_GOAL = "CoverGoal"
ANTICIPATE = "Anticipate"
DIVE = "Dive"
STATES = (LOST_SCAN, RETURN_ORIGIN, INTERCEPT, COVER_GOAL, ANTICIPATE, DIVE)


def shared_transition(time_to_pass: float, is_lost: bool, clear: bool, aggressive: bool,
                      balls_visible_to_team: int, my_ball_seen: bool,
                      params: GoalieParams) -> tuple[str, str]:
    """5.9.1: Dive, LostScan, Intercept, CoverGoal, ReturnOrigin, in that priority.
    `time_to_pass` is ballTimeToPassGoalie after the dive checks of 5.7.1 step 2."""
    # 1: save the ball even when lost
    if time_to_pass < params.dive_threshold:
        return DIVE, "5.9.1.1"
    # 2: localised before anything else
    if is_lost:
        return LOST_SCAN, "5.9.1.2"
    # 3: shouldClear or shouldBeAggressive
    if clear or aggressive:
        return INTERCEPT, "5.9.1.3"
    # 4: a reliable ball: cover; otherwise return to the origin
    if balls_visible_to_team >= params.cover_min_balls_visible or my_ball_seen:
        return COVER_GOAL, "5.9.1.4:cover"
    return RETURN_ORIGIN, "5.9.1.4:origin"


def _enter_anticipate(shared: tuple[str, str], state: str, distance: float, heading_diff: float,
                      params: GoalieParams, reason: str) -> tuple[str, str]:
    """5.9.2's entry: in `state` and at its target (150 mm, 10 deg): Anticipate."""
    if shared[0] == state and distance < params.anticipate_enter_distance \
            and abs(heading_diff) < params.anticipate_enter_heading:
        return ANTICIPATE, reason
    return shared


def transition_return_origin(shared: tuple[str, str], distance_to_goal: float, heading_diff: float,
                             params: GoalieParams) -> tuple[str, str]:
    """5.9.2, from ReturnOrigin: at the origin (150 mm, 10 deg): Anticipate."""
    return _enter_anticipate(shared, RETURN_ORIGIN, distance_to_goal, heading_diff, params, "5.9.2:origin_reached")


def transition_cover_goal(shared: tuple[str, str], distance_to_cover: float, heading_diff: float,
                          params: GoalieParams) -> tuple[str, str]:
    """5.9.2, from CoverGoal: at the cover point (150 mm, 10 deg): Anticipate."""
    return _enter_anticipate(shared, COVER_GOAL, distance_to_cover, heading_diff, params, "5.9.2:cover_reached")


def transition_anticipate(shared: tuple[str, str], distance_to_cover: float, distance_to_goal: float,
                          heading_diff_cover: float, heading_diff_origin: float, time_to_pass: float,
                          params: GoalieParams) -> tuple[str, str]:
    """5.9.2, from Anticipate: wider margins to stand up again (450 mm / 20 deg for
    CoverGoal, 250 mm / 20 deg for ReturnOrigin), and no Intercept while the ball will
    pass within 4 s (`time_to_pass`: ballTimeToPassGoalie itself)."""
    state = shared[0]
    p = params
    if state == COVER_GOAL:
        if distance_to_cover < p.anticipate_exit_cover_distance and abs(heading_diff_cover) < p.anticipate_exit_heading:
            return ANTICIPATE, "5.9.2:hold_cover"
    elif state == RETURN_ORIGIN:
        if distance_to_goal < p.anticipate_exit_origin_distance and abs(heading_diff_origin) < p.anticipate_exit_heading:
            return ANTICIPATE, "5.9.2:hold_origin"
    elif state == INTERCEPT:
        if time_to_pass < p.anticipate_no_intercept_time:
            return ANTICIPATE, "5.9.2:ball_coming"
    return shared


def transition_intercept(shared: tuple[str, str], clear_out: bool, my_ball_seen: bool,
                         aggressive_out: bool) -> tuple[str, str]:
    """5.9.3: Dive and LostScan go first; otherwise stay committed while shouldClear
    (with transitionOut, the goalie seeing the ball) or shouldBeAggressive(transitionOut)."""
    if shared[0] in (DIVE, LOST_SCAN):
        return shared
    if (clear_out and my_ball_seen) or aggressive_out:
        return INTERCEPT, "5.9.3:committed"
    return shared
