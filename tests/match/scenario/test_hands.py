"""The pieces outside match/scenario/ a scenario relies on: the start state through the
real operator interface, the line-up in the match config (world and robot arguments), and
the director's hands on a real world (kick_ball, push_robot) and WiFi emulator."""
from __future__ import annotations

import json

import msgspec
import pytest

from gamecontroller.game import SetPlayKind, State
from gamecontroller.operator import OperatorCommand, execute
from gamecontroller.referee import Referee
from gamecontroller.config import GameConfig
from match.conductor import Conductor
from match.config import MatchConfig, StartSpot
from match.scenario.spec import gc_start_commands
from match.world.wifi import LinkParams, WifiEmulator, WifiParams
from match.world.ids import RobotId


@pytest.mark.parametrize("state, set_play, preset", [
    ("INITIAL", "NONE", "current"), ("STANDBY", "NONE", "current"), ("READY", "NONE", "current"),
    ("SET", "NONE", "current"), ("PLAYING", "NONE", "current"), ("PLAYING", "KICK_IN", "current"),
    ("PLAYING", "GOAL_KICK", "current"), ("PLAYING", "NONE", "spl2012"), ("SET", "NONE", "spl2012")])
def test_the_start_commands_reach_the_state_on_a_real_referee(state, set_play, preset):
    referee = Referee(config=GameConfig.from_preset(preset))
    for fields in gc_start_commands(state, set_play, "away", preset):
        result = execute(referee, OperatorCommand(**fields, reason="scenario"))
        assert result.ok, (fields, result.message)
    game = referee.game
    assert game.state == State[state]
    if state == "PLAYING":
        assert game.set_play == SetPlayKind[set_play]
        assert game.kicking_team == (1 if set_play != "NONE" else None)


def lineup_conf() -> MatchConfig:
    return MatchConfig(players=3, lineup=(
        StartSpot(team=0, number=1, pose_field=(-4.25, 0.0, 0.0), behaviour="runswift2012", role="goalie",
                  belief_team=(-4.0, 0.5, 0.1)),
        StartSpot(team=1, number=3, pose_field=(-3.0, 0.1, 3.1), behaviour="shooter",
                  script=json.dumps({"target": [4.5, 0.0]}))), ball_start=(-3.9, 0.2))


def test_the_conductor_starts_the_line_up_with_its_arguments(tmp_path):
    conductor = Conductor(lineup_conf(), workdir=str(tmp_path))
    assert conductor.robots() == [(0, 1), (1, 3)]
    goalie = conductor.robot_argv(0, 1)
    assert goalie[goalie.index("--behaviour") + 1] == "runswift2012"
    assert goalie[goalie.index("--role") + 1] == "goalie"
    assert "--start-pose=-4.0,0.5,0.1" in goalie
    shooter = conductor.robot_argv(1, 3)
    assert json.loads(shooter[shooter.index("--script") + 1]) == {"target": [4.5, 0.0]}
    assert "--role" not in shooter
    plain = Conductor(MatchConfig(players=2), workdir=str(tmp_path))
    assert plain.robots() == [(0, 1), (0, 2), (1, 1), (1, 2)]
    argv = plain.robot_argv(0, 1)
    assert argv.count("--behaviour") == 1 and argv[argv.index("--behaviour") + 1] == "runswift2012"
    assert "--role" not in argv and "--script" not in argv


def test_the_world_and_the_log_info_hold_exactly_the_line_up():
    from match.recording.bus import info_from_config
    from match.world.server import build_world
    conf = msgspec.json.decode(msgspec.json.encode(lineup_conf()), type=MatchConfig)   # as the world reads it
    world = build_world(conf)
    assert world.robot_ids == [RobotId(0, 1), RobotId(1, 3)]
    assert world.robot_truth(RobotId(0, 1)).pose_field[:2] == pytest.approx((-4.25, 0.0), abs=0.01)
    assert world.ball_truth().position[:2] == pytest.approx((-3.9, 0.2))
    assert [(r.team, r.number) for r in info_from_config(conf).robots] == [(0, 1), (1, 3)]
    world.kick_ball((1.0, -0.5))
    assert world.ball_truth().velocity[:2] == pytest.approx((1.0, -0.5))
    assert world.ball_truth().position[:2] == pytest.approx((-3.9, 0.2))
    world.push_robot(RobotId(1, 3), (0.0, 2.0))
    world.step()
    assert world.robot_truth(RobotId(1, 3)).pose_field[1] > 0.1 + 0.01   # pushed to +y


def test_set_wifi_changes_every_link_of_a_team_and_keeps_the_streams():
    emulator = WifiEmulator(WifiParams(budget=None), {0: [1, 2], 1: [1, 2]}, seed=3)
    rng = emulator.links[(0, 1, 2)].rng
    emulator.set_link_params(LinkParams(loss_model="bernoulli", loss=1.0), team=0)
    assert emulator.links[(0, 1, 2)].rng is rng
    assert [f for _, f, _ in emulator.send(0, 0, 1, b"x")] == ["lost"]
    assert [f for _, f, _ in emulator.send(0, 1, 1, b"x")] == ["delivered"]
