import math

import pytest

from behaviours.simple import SimpleBehaviour
from field.formations import kickoff_position_team
from field.presets import preset
from gamecontroller.wire import GameState
from robots.representations import BallModel, Blackboard, Estimate, GameInfo, PoseModel

RULES = preset("current")


@pytest.mark.parametrize("our_kick_off", [True, False])
def test_kickoff_positions_are_legal_and_distinct(our_kick_off):
    r = RULES.field.centre_circle_diameter / 2
    poses = [kickoff_position_team(n, 7, our_kick_off, RULES) for n in range(1, 8)]
    assert len({p[:2] for p in poses}) == 7
    for n, (x, y, _) in enumerate(poses, start=1):
        assert -RULES.field.half_length < x < 0 and abs(y) < RULES.field.half_width
        inside_circle = math.hypot(x, y) < r
        assert not inside_circle or (our_kick_off and n == 2)


def _board(state=GameState.PLAYING, ball_rel=None, ball_age=1e6, pose_team=None) -> Blackboard:
    board = Blackboard(player_number=2, team_number=1)
    board.game = GameInfo(state=state)
    ball = BallModel(valid=True, rel=ball_rel, age=ball_age) if ball_rel is not None else BallModel()
    board.estimate = Estimate(pose=PoseModel(pose_team=pose_team, is_lost=pose_team is None), ball=ball)
    return board


def test_plays_to_the_ball_and_kicks_with_the_foot_on_its_side():
    b = SimpleBehaviour(players=2)
    far = b.decide(_board(ball_rel=(1.0, 0.3), ball_age=0.1))
    assert far.motion.kind == "walk" and far.motion.walk[0] > 0 and far.motion.walk[2] > 0
    near = b.decide(_board(ball_rel=(0.15, -0.03), ball_age=0.1))
    assert near.motion.kind == "kick" and near.motion.kick_foot == "right" and near.intent.intention == "kick"


def test_ready_walks_to_the_kickoff_position_and_stands_there():
    b = SimpleBehaviour(players=2)
    target = kickoff_position_team(2, 2, True, RULES)
    walking = b.decide(_board(GameState.READY, pose_team=(-3.0, 2.0, 0.0)))
    assert walking.motion.kind == "walk"
    there = b.decide(_board(GameState.READY, pose_team=target))
    assert there.motion.kind == "stand"
    unknown = b.decide(_board(GameState.READY))
    assert unknown.motion.kind == "stand"  # no pose estimate yet: stand rather than wander


@pytest.mark.parametrize("state", [GameState.INITIAL, GameState.SET, GameState.FINISHED, GameState.STANDBY])
def test_stands_in_the_still_states(state):
    out = SimpleBehaviour(players=2).decide(_board(state, ball_rel=(0.1, 0.0), ball_age=0.0))
    assert out.motion.kind == "stand" and out.decision.state == state.name
