"""The team's goalie steps out of a fallen teammate's way and is otherwise the seed's."""
import math

import msgspec

from behaviours.goalie import Goalie
from behaviours.goalie.goalie import SQUAT
from behaviours.registry import BehaviourContext, build
from behaviours.team.collision_guard import escape_speed
from behaviours.team.params import TeamParams
from behaviours.team.team_goalie import TeamGoalie
from gamecontroller.wire import GameState
from robots.comm.team_message import TeamMessage
from robots.representations import (BallModel, Blackboard, Estimate, GameInfo, PoseModel, RobotObstacle,
                                    TeamBallModel, Teammate)

P = TeamParams()
GOALIE_POSE = (-4.2, 0.0, 0.0)       # team frame: in front of its own goal, facing the field
BALL = (1.5, 0.0)


def _board(mate_xy, fallen, now=10.0):
    b = Blackboard(1, 7)
    b.sim_time = now
    rel = (BALL[0] - GOALIE_POSE[0], BALL[1] - GOALIE_POSE[1])
    b.estimate = Estimate(pose=PoseModel(pose_team=GOALIE_POSE, std=(0.05, 0.05, 0.05), is_lost=False),
                          ball=BallModel(valid=True, seen=True, rel=rel, team=BALL, age=0.0),
                          team_ball=TeamBallModel(team=BALL, balls_visible_to_team=1))
    b.game = GameInfo(state=GameState.PLAYING)
    msg = TeamMessage(player_number=3, team_number=7, pose_team=(mate_xy[0], mate_xy[1], 0.0),
                      ball_team=BALL, sim_time=now - 0.2, fallen=fallen)
    b.teammates[3] = Teammate(msg, now - 0.2)
    return b


def _closing(motion, rel):
    if motion.kind != "walk":
        return 0.0
    return (motion.walk[0] * rel[0] + motion.walk[1] * rel[1]) / math.hypot(*rel)


def test_the_default_team_builds_the_team_goalie():
    goalie = build("runswift2012", BehaviourContext(player_number=1))
    assert isinstance(goalie, TeamGoalie) and isinstance(goalie.team, TeamParams)


def test_beside_a_fallen_teammate_the_goalie_steps_back_out():
    mate = (GOALIE_POSE[0], GOALIE_POSE[1] + 0.3)       # lying 0.3 m to its left
    rel = (0.0, 0.3)
    out = TeamGoalie().decide(_board(mate, fallen=True))
    assert out.motion.kind == "walk"
    assert _closing(out.motion, rel) <= -escape_speed(0.0, -1.0, P) + 1e-9
    assert "lying_guard" in out.decision.values


def test_beside_a_teammate_the_camera_sees_lying_the_goalie_steps_back_out_whatever_it_reports():
    # the teammate's message says it stands 2 m off (its belief from before the fall); the
    # camera sees it lying 0.3 m to the goalie's left
    b = _board((GOALIE_POSE[0] + 2.0, GOALIE_POSE[1]), fallen=False)
    b.estimate = msgspec.structs.replace(
        b.estimate, robots=(RobotObstacle(rel=(0.0, 0.3), side="team", age=0.05, fallen=True),))
    out = TeamGoalie().decide(b)
    assert out.motion.kind == "walk" and _closing(out.motion, (0.0, 0.3)) <= -escape_speed(0.0, -1.0, P) + 1e-9


def test_beside_a_standing_teammate_the_goalie_is_the_seeds():
    mate = (GOALIE_POSE[0], GOALIE_POSE[1] + 0.3)
    seed, team = Goalie(), TeamGoalie()
    for _ in range(3):      # a few frames, so that both state machines move alike
        a, b = seed.decide(_board(mate, fallen=False)), team.decide(_board(mate, fallen=False))
    assert a.motion == b.motion and a.decision == b.decision


def test_a_fallen_teammate_far_off_changes_nothing():
    mate = (GOALIE_POSE[0] + 1.5, GOALIE_POSE[1])
    seed, team = Goalie(), TeamGoalie()
    a, b = seed.decide(_board(mate, fallen=True)), team.decide(_board(mate, fallen=True))
    assert a.motion == b.motion and "lying_guard" not in b.decision.values


class _AnticipatingSeed(Goalie):
    """The seed's goalie in Anticipate (5.6): its squat, whatever it sees."""

    def decide(self, board):
        return msgspec.structs.replace(super().decide(board), motion=SQUAT)


class _AnticipatingTeamGoalie(TeamGoalie, _AnticipatingSeed):
    pass        # TeamGoalie's guard over the squatting seed goalie (method order)


def test_squatting_beside_a_fallen_teammate_the_goalie_steps_back_out_and_squats_beyond():
    g = _AnticipatingTeamGoalie()
    near = g.decide(_board((GOALIE_POSE[0], GOALIE_POSE[1] + 0.3), fallen=True))
    far = g.decide(_board((GOALIE_POSE[0] + 1.5, GOALIE_POSE[1]), fallen=True))
    assert near.motion.kind == "walk" and _closing(near.motion, (0.0, 0.3)) <= -escape_speed(0.0, -1.0, P) + 1e-9
    assert far.motion == SQUAT
