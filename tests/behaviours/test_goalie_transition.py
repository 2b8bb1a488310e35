"""Seed 5.9: sharedTransition's priorities (5.9.1), the Anticipate entry and exit
hysteresis (5.9.2) and the Intercept commitment (5.9.3), as pure functions and through
the state machine on hand-built blackboards."""
import math

from behaviours.goalie import Goalie, GoalieParams, get_goal_cover_pos
from behaviours.goalie import transition as tr
from boards import DIMS, GOAL_X, board

P = GoalieParams()
D = math.radians


def shared(t=math.inf, lost=False, clear=False, aggressive=False, visible=0, seen=False):
    return tr.shared_transition(t, lost, clear, aggressive, visible, seen, P)


def test_5911_dive_first_even_when_lost():
    assert shared(t=P.dive_threshold - 0.01, lost=True, clear=True)[0] == tr.DIVE
    assert shared(t=P.dive_threshold + 0.01, lost=True)[0] == tr.LOST_SCAN


def test_5912_lost_before_intercept():
    assert shared(lost=True, clear=True, seen=True)[0] == tr.LOST_SCAN
    assert shared(lost=False, clear=True, seen=True)[0] == tr.INTERCEPT


def test_5913_either_condition_intercepts():
    assert shared(clear=True)[0] == tr.INTERCEPT
    assert shared(aggressive=True)[0] == tr.INTERCEPT
    assert shared(seen=True)[0] == tr.COVER_GOAL


def test_5914_cover_with_two_team_sightings_or_own_sight_else_return():
    assert shared(visible=2)[0] == tr.COVER_GOAL
    assert shared(visible=1, seen=True)[0] == tr.COVER_GOAL
    assert shared(visible=1, seen=False)[0] == tr.RETURN_ORIGIN


def test_592_entry_from_return_origin_at_150_mm_and_10_deg():
    s = (tr.RETURN_ORIGIN, "")
    assert tr.transition_return_origin(s, 0.14, D(9), P)[0] == tr.ANTICIPATE
    assert tr.transition_return_origin(s, 0.16, D(9), P)[0] == tr.RETURN_ORIGIN
    assert tr.transition_return_origin(s, 0.14, D(11), P)[0] == tr.RETURN_ORIGIN
    assert tr.transition_return_origin((tr.COVER_GOAL, ""), 0.0, 0.0, P)[0] == tr.COVER_GOAL


def test_592_entry_from_cover_goal_at_150_mm_and_10_deg():
    s = (tr.COVER_GOAL, "")
    assert tr.transition_cover_goal(s, 0.14, D(-9), P)[0] == tr.ANTICIPATE
    assert tr.transition_cover_goal(s, 0.16, 0.0, P)[0] == tr.COVER_GOAL
    assert tr.transition_cover_goal(s, 0.1, D(-11), P)[0] == tr.COVER_GOAL
    assert tr.transition_cover_goal((tr.INTERCEPT, ""), 0.0, 0.0, P)[0] == tr.INTERCEPT


def test_592_exit_hysteresis_from_anticipate():
    a = tr.transition_anticipate
    cover, origin, inter = (tr.COVER_GOAL, ""), (tr.RETURN_ORIGIN, ""), (tr.INTERCEPT, "")
    assert a(cover, 0.44, 9.0, D(19), 0.0, math.inf, P)[0] == tr.ANTICIPATE
    assert a(cover, 0.46, 9.0, D(19), 0.0, math.inf, P)[0] == tr.COVER_GOAL
    assert a(cover, 0.44, 9.0, D(21), 0.0, math.inf, P)[0] == tr.COVER_GOAL
    assert a(origin, 9.0, 0.24, 0.0, D(19), math.inf, P)[0] == tr.ANTICIPATE
    assert a(origin, 9.0, 0.26, 0.0, D(19), math.inf, P)[0] == tr.RETURN_ORIGIN
    assert a(origin, 9.0, 0.24, 0.0, D(21), math.inf, P)[0] == tr.RETURN_ORIGIN
    assert a(inter, 9.0, 9.0, 0.0, 0.0, 3.9, P)[0] == tr.ANTICIPATE
    assert a(inter, 9.0, 9.0, 0.0, 0.0, 4.1, P)[0] == tr.INTERCEPT
    assert a((tr.DIVE, ""), 0.0, 0.0, 0.0, 0.0, 0.1, P)[0] == tr.DIVE


def test_593_intercept_commitment():
    i = tr.transition_intercept
    assert i((tr.DIVE, ""), True, True, True)[0] == tr.DIVE
    assert i((tr.LOST_SCAN, ""), True, True, True)[0] == tr.LOST_SCAN
    assert i((tr.COVER_GOAL, ""), True, True, False)[0] == tr.INTERCEPT
    assert i((tr.COVER_GOAL, ""), True, False, False)[0] == tr.COVER_GOAL   # shouldClear needs own sight
    assert i((tr.COVER_GOAL, ""), False, False, True)[0] == tr.INTERCEPT
    assert i((tr.RETURN_ORIGIN, ""), False, True, False)[0] == tr.RETURN_ORIGIN


# ---- through the state machine ------------------------------------------------------------

def test_machine_return_origin_to_anticipate_and_hold():
    g = Goalie(P, DIMS)
    origin = (GOAL_X + 0.25, 0.0, 0.0)
    out = g.decide(board(pose=(origin[0] + 0.1, 0.0, 0.0), ball=None))
    assert out.decision.state == tr.ANTICIPATE and out.motion.kind == "squat"
    # drifting 0.2 m (localisation noise) keeps the squat; 0.3 m stands up
    assert g.decide(board(pose=(origin[0] + 0.2, 0.0, 0.0), ball=None)).decision.state == tr.ANTICIPATE
    out = g.decide(board(pose=(origin[0] + 0.3, 0.0, 0.0), ball=None))
    assert out.decision.state == tr.RETURN_ORIGIN and out.motion.kind == "walk"


def test_machine_cover_goal_to_anticipate():
    ball = (-2.0, 1.0)
    cx, cy = get_goal_cover_pos(ball, DIMS)
    heading = math.atan2(ball[1] - cy, ball[0] - cx)
    g = Goalie(P, DIMS)
    out = g.decide(board(pose=(cx, cy + 0.3, heading), ball=ball))
    assert out.decision.state == tr.COVER_GOAL and out.motion.kind == "walk"
    out = g.decide(board(pose=(cx, cy + 0.1, heading), ball=ball))
    assert out.decision.state == tr.ANTICIPATE
    out = g.decide(board(pose=(cx, cy + 0.4, heading), ball=ball))
    assert out.decision.state == tr.ANTICIPATE                  # 450 mm hysteresis
    out = g.decide(board(pose=(cx, cy + 0.5, heading), ball=ball))
    assert out.decision.state == tr.COVER_GOAL


def test_machine_anticipate_does_not_stand_up_to_intercept_a_ball_rolling_in():
    g = Goalie(P, DIMS)
    pose = (GOAL_X + 0.25, 0.0, 0.0)
    g.decide(board(pose=pose, ball=None))                       # Anticipate at the origin
    assert g.state == tr.ANTICIPATE
    slow = board(pose=pose, ball=(pose[0] + 0.6, 0.0), ball_velocity_team=(-0.9, 0.0), ball_moving=True)
    out = g.decide(slow)                                         # would clear (ball near the box), passes in 0.8 s
    assert out.decision.values["should_clear"].endswith("True")
    assert out.decision.state == tr.ANTICIPATE and out.decision.values["transition"] == "5.9.2:ball_coming"


def test_machine_intercept_commits_with_transition_out_buffers():
    g = Goalie(P, DIMS)
    pose = (GOAL_X + 0.25, 0.0, 0.0)
    g.decide(board(pose=pose, ball=(GOAL_X + 0.95, 0.0), now=9.4))   # first sight: robots unconfirmed
    out = g.decide(board(pose=pose, ball=(GOAL_X + 0.95, 0.0)))
    assert out.decision.state == tr.INTERCEPT
    out = g.decide(board(pose=pose, ball=(GOAL_X + 1.15, 0.0)))  # outside the zone, inside its buffer
    assert out.decision.state == tr.INTERCEPT and out.decision.values["transition"] == "5.9.3:committed"
    ball = (GOAL_X + 1.4, 0.0)                                   # beyond the buffer, an opponent at it
    out = g.decide(board(pose=pose, ball=ball, robots=[((ball[0] + 0.4, 0.0), "opponent")]))
    assert out.decision.state == tr.COVER_GOAL


def test_machine_lost_scans():
    g = Goalie(P, DIMS)
    out = g.decide(board(lost=True, ball=(-2.0, 0.0)))
    assert out.decision.state == tr.LOST_SCAN and out.decision.head_action == "localise"
    assert out.motion.kind == "walk" and out.motion.walk[2] != 0.0 and out.motion.walk[:2] == (0.0, 0.0)
