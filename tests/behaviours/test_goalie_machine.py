"""The goalie's decide(): game states, the decision it reports, and whole sequences."""
import math

import msgspec
import pytest

from behaviours.goalie import Goalie, GoalieParams
from boards import DIMS, GOAL_X, POST_Y, board
from gamecontroller.wire import GameState
from robots.representations import GameEvent

P = GoalieParams()


@pytest.mark.parametrize("state", [GameState.INITIAL, GameState.SET, GameState.FINISHED, GameState.STANDBY])
def test_non_playing_states_stand(state):
    out = Goalie(P, DIMS).decide(board(state=state, ball=(-2.0, 0.0)))
    assert out.motion.kind == "stand"
    assert out.decision.role == "goalie" and out.decision.state == state.name


def test_penalized_stands():
    out = Goalie(P, DIMS).decide(board(penalized=True, ball=(GOAL_X + 0.5, 0.0)))
    assert out.motion.kind == "stand" and out.decision.state == "PENALIZED"


def test_ready_walks_to_the_kick_off_position_in_front_of_the_own_goal():
    out = Goalie(P, DIMS).decide(board(state=GameState.READY, pose=(-1.0, 2.0, 0.0)))
    assert out.decision.state == "READY" and out.motion.kind == "walk"
    fx, fl, turn = out.motion.walk
    assert turn < 0.0 and fx == 0.0                    # the target lies behind-right: turn to it first
    at = Goalie(P, DIMS).decide(board(state=GameState.READY, pose=(GOAL_X + 0.3, 0.0, 0.0)))
    assert at.motion.kind == "stand"


def test_decision_carries_role_state_sub_state_head_and_scalar_values():
    g = Goalie(P, DIMS)
    out = g.decide(board(pose=(GOAL_X + 0.25, 0.0, 0.0), ball=(GOAL_X + 0.5, 0.3), visible=2))
    d = out.decision
    assert d.role == "goalie" and d.state == "Intercept" and d.sub_state in ("approach", "align", "kick")
    assert d.head_action in ("track_ball", "localise")
    assert d.values["should_clear"] == "5.4.1.3:True"
    assert d.values["should_be_aggressive"].startswith("5.4.2")
    assert all(isinstance(v, (str, float, int, bool)) for v in d.values.values())
    msgspec.msgpack.encode(out)                        # the debug stream can carry it
    assert out.intent.role == "goalie" and out.intent.intention == "kick" and out.intent.urgent


def test_events_restart_from_return_origin():
    g = Goalie(P, DIMS)
    g.decide(board(pose=(GOAL_X + 0.25, 0.0, 0.0), ball=(GOAL_X + 0.5, 0.3)))
    assert g.state == "Intercept"
    g.on_event(GameEvent(kind="penalized", tick=10, sim_time=10.0))
    out = g.decide(board(pose=(GOAL_X + 1.5, 0.0, 0.0), ball=None))
    assert out.decision.state == "ReturnOrigin"


def test_fallen_outside_a_dive_waits_for_the_safety_get_up():
    out = Goalie(P, DIMS).decide(board(fallen=True, ball=(-2.0, 0.0)))
    assert out.motion.kind == "stand" and out.decision.sub_state == "getup"


def test_goalie_beside_the_goal_returns_round_the_post_and_squats():
    """A kinematic walk of the decisions (no physics): the goalie starts beside the goal,
    follows its own walk requests, loops in front of the post and ends squatting."""
    g = Goalie(P, DIMS)
    x, y, th = GOAL_X - 0.1, POST_Y + 0.8, -math.pi / 2
    closest_to_post = math.inf
    state = None
    for i in range(3000):
        out = g.decide(board(pose=(x, y, th), ball=None, now=i * 0.03))
        state = out.decision.state
        if state == "Anticipate":
            break
        m = out.motion
        if m.kind == "walk":
            f, l, t = m.walk
            f, l, t = f * 0.78 * m.speed, l * 0.86 * m.speed, t * 0.7 * m.speed   # walked vs commanded
            c, s = math.cos(th), math.sin(th)
            x += (c * f - s * l) * 0.03
            y += (s * f + c * l) * 0.03
            th += t * 0.03
        closest_to_post = min(closest_to_post, math.hypot(x - GOAL_X, y - POST_Y))
    assert state == "Anticipate" and out.motion.kind == "squat"
    assert closest_to_post > 0.2                      # never brushed the post
    assert math.hypot(x - (GOAL_X + 0.25), y) < 0.15


def test_dive_only_on_the_own_ball_not_the_team_ball():
    g = Goalie(P, DIMS)
    b = board(pose=(GOAL_X + 0.25, 0.0, 0.0), ball=(GOAL_X + 1.0, 0.0), ball_seen=False, visible=2)
    assert g.decide(b).decision.state != "Dive"
