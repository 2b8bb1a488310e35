"""The robot's debug stream: its beliefs (pose, ball, team ball) converted from its team
frame into the world frame, as the spectator's overlays and the recorder need them."""
from __future__ import annotations

from types import SimpleNamespace

import msgspec
import pytest

from match.recording.schemas import RobotDebug
from match.robot_process import debug_message
from robots.motion.head import HeadController
from robots.representations import (BallModel, BehaviourOutput, Blackboard, Decision, Estimate, GameInfo,
                                    PoseModel, RobotObstacle, StateChange, TeamBallModel, TeamIntent)


def _runtime(first_half: bool):
    est = Estimate(pose=PoseModel((-2.0, 1.0, 0.0), (0.1, 0.2, 0.05), is_lost=False),
                   ball=BallModel(valid=True, rel=(3.0, -1.5), team=(1.0, -0.5), age=0.1),
                   team_ball=TeamBallModel(team=(1.5, 0.5), balls_visible_to_team=2),
                   robots=(RobotObstacle(rel=(1.2, -0.3), side="opponent", age=0.4),))
    board = Blackboard(player_number=3, team_number=2)
    board.estimate, board.game = est, GameInfo(first_half=first_half)
    head = HeadController()
    head.angles = (0.3, 0.1)
    changes = [StateChange(12, 0.12, "state", "CoverGoal", "Anticipate")]
    out = BehaviourOutput(intent=TeamIntent(role="striker"),
                          decision=Decision(role="striker", state="Approach", sub_state="align",
                                            head_action="track_ball", values={"ttb": 1.5}))
    return SimpleNamespace(board=board, output=out, head=head,
                           take_changes=lambda: [changes.pop()] if changes else [])


@pytest.mark.parametrize("team,first_half,sign", [(0, True, 1), (1, True, -1), (0, False, -1), (1, False, 1)])
def test_debug_beliefs_are_in_the_world_frame(team, first_half, sign):
    msg = msgspec.msgpack.decode(debug_message(_runtime(first_half), team, 4.2), type=RobotDebug)
    assert msg.team == team and msg.number == 3 and msg.role == "striker"
    assert msg.pose_field_belief[:2] == pytest.approx((sign * -2.0, sign * 1.0))
    assert msg.ball_field_belief == pytest.approx((sign * 1.0, sign * -0.5))
    assert msg.team_ball_field == pytest.approx((sign * 1.5, sign * 0.5))
    assert msg.pose_uncertainty_m == pytest.approx(0.2) and msg.head_yaw == pytest.approx(0.3)


def test_debug_carries_the_decision_path_and_every_change_once():
    rt = _runtime(True)
    first = msgspec.msgpack.decode(debug_message(rt, 0, 1.0), type=RobotDebug)
    assert (first.behaviour_state, first.sub_state, first.head_action) == ("Approach", "align", "track_ball")
    assert first.decision == {"ttb": 1.5}
    assert [(c.tick, c.what, c.old, c.new) for c in first.changes] == [(12, "state", "CoverGoal", "Anticipate")]
    assert msgspec.msgpack.decode(debug_message(rt, 0, 1.1), type=RobotDebug).changes == []


def test_debug_carries_the_robot_filter_s_tracks_robot_relative():
    msg = msgspec.msgpack.decode(debug_message(_runtime(True), 1, 2.0), type=RobotDebug)
    assert msg.robots_rel == [(1.2, -0.3, "opponent", 0.4)]
