"""The in-match sensing benchmark's comparison of beliefs with truth, on a made-up log."""
from types import SimpleNamespace as NS

import pytest

from match.bench.match_sensing import compare
from match.messages import RobotState, WorldState
from match.recording.schemas import RobotDebug


class _Log:
    def __init__(self, topics):
        self._topics = topics

    def topics(self):
        return set(self._topics)

    def topic(self, name):
        return [NS(message=m) for m in self._topics.get(name, [])]


def _state(t, pose, fallen=False):
    return WorldState(tick=int(t * 100), sim_time=t, qpos=[], ball_position=(1.0, 0.0, 0.05),
                      ball_velocity=(0.0, 0.0, 0.0),
                      robots=[RobotState(team=0, number=1, pose_field=pose, fallen=fallen, alive=True, limp=False)])


def test_beliefs_are_scored_against_the_nearest_truth_and_mirrors_are_counted():
    states = [_state(0.0, (2.0, 1.0, 0.0)), _state(0.1, (2.0, 1.0, 0.0)), _state(0.2, (2.0, 1.0, 0.0), fallen=True)]
    debug = [RobotDebug(sim_time=0.0, team=0, number=1, pose_field_belief=(2.1, 1.0, 0.1),
                        ball_field_belief=(1.0, 0.3), ball_age_s=0.2),
             RobotDebug(sim_time=0.1, team=0, number=1, pose_field_belief=(-2.0, -1.0, 3.14),
                        ball_field_belief=(1.0, 0.0), ball_age_s=5.0),           # stale ball: not counted
             RobotDebug(sim_time=0.2, team=0, number=1, pose_field_belief=(9.0, 9.0, 0.0))]  # fallen: left out
    row = compare(_Log({"/world/state": states, "/robot/0/1/debug": debug}), half_x=4.5, half_y=3.0)
    assert row["samples"] == 2 and row["mirrored_fraction"] == 0.5
    assert row["position_m"]["n"] == 2 and row["position_m"]["median"] == pytest.approx((0.1 + 4.472) / 2, abs=0.01)
    assert row["ball_m"] == {"n": 1, "median": 0.3, "p95": 0.3}
