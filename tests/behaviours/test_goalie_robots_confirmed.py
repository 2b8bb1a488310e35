""""Nobody near the ball" (5.4.1 step 5, 5.4.2 step 2) is concluded only once the own ball
has been seen for the robot filter's confirm window: before, a robot beside the ball may
not be reported yet (robots/sensing/robot_filter.py: 4 detections within 0.5 s)."""
import pytest

from behaviours.goalie import Goalie, GoalieParams
from behaviours.goalie import transition as tr
from boards import DIMS, GOAL_X, board
from robots.sensing.robot_filter import RobotFilterParams

P = GoalieParams()
POSE = (GOAL_X + 0.25, 0.0, 0.0)
FRAME = 0.03


def test_the_wait_is_the_robot_filters_confirm_window():
    assert P.robots_confirm_time == pytest.approx(RobotFilterParams().confirm_window)
    assert P.robots_confirm_time == pytest.approx(0.5)


def _first_intercept(ball, seconds=1.5):
    """The time of the goalie's first Intercept with the ball seen from t = 0 and no robot."""
    g, t = Goalie(P, DIMS), 0.0
    while t <= seconds:
        out = g.decide(board(pose=POSE, ball=ball, now=t))
        if out.decision.state == tr.INTERCEPT:
            return t, out.decision.values
        t += FRAME
    return None, out.decision.values


def test_should_clear_waits_for_the_robot_picture():
    # ball near the goal box, 1 m from the goalie (step 5 applies), nobody tracked: clear,
    # but not before the robot filter could have reported an opponent at the ball
    ball = (GOAL_X + 1.0, 0.6)
    g = Goalie(P, DIMS)
    first = g.decide(board(pose=POSE, ball=ball, now=0.0))
    assert first.decision.values["should_clear"] == "5.4.1.5:robots_unconfirmed"
    assert first.decision.state != tr.INTERCEPT
    t, values = _first_intercept(ball)
    assert t == pytest.approx(P.robots_confirm_time, abs=1.5 * FRAME)
    assert values["should_clear"].endswith("True")


def test_should_be_aggressive_waits_for_the_robot_picture():
    ball = (GOAL_X + 1.6, 0.3)           # in the aggro zone, not near the goal box
    g = Goalie(P, DIMS)
    first = g.decide(board(pose=POSE, ball=ball, now=0.0))
    assert first.decision.values["should_be_aggressive"] == "5.4.2.2:robots_unconfirmed"
    t, values = _first_intercept(ball)
    assert t == pytest.approx(P.robots_confirm_time, abs=1.5 * FRAME)
    assert values["should_be_aggressive"] == "5.4.2.2:True"


def test_an_opponent_reported_in_time_keeps_the_goalie_covering():
    ball = (GOAL_X + 1.6, 0.3)
    g, t = Goalie(P, DIMS), 0.0
    while t <= 2.0:
        robots = [((ball[0] + 0.3, ball[1]), "opponent")] if t >= 0.2 else []   # confirmed at 0.2 s
        assert g.decide(board(pose=POSE, ball=ball, now=t, robots=robots)).decision.state != tr.INTERCEPT
        t += FRAME


def test_a_break_in_the_sighting_starts_the_wait_again():
    ball = (GOAL_X + 1.6, 0.3)
    g = Goalie(P, DIMS)
    for k in range(30):                  # 0.9 s seen
        g.decide(board(pose=POSE, ball=ball, now=k * FRAME))
    g.decide(board(pose=POSE, ball=ball, ball_seen=False, now=1.0))
    out = g.decide(board(pose=POSE, ball=ball, now=1.03))
    assert out.decision.values["should_be_aggressive"] == "5.4.2.2:robots_unconfirmed"
