"""The scripted shooter of scenarios/machinery/shooter_scores_empty_goal.toml in one process,
stepped as the world server's pipelined lockstep steps it (docs/architecture.md, the tick):
tick k with the robot's answer to tick k-1's sensor frame, one tick of actuation latency.
This reproduces the real process run tick for tick until the goal (the same world, sensor
source and robot arguments; no GameController, which only stops play after the goal).

On seed 1 the robot stops walking with the torso still rocking sideways onto its kicking
foot; a kick begun then did not touch the ball and the robot fell. The motion engine now
starts a kick only from a settled body (robots/motion/engine.py, KICK_SETTLE_*)."""
from __future__ import annotations

from pathlib import Path

from field.presets import preset as rule_preset
from match.conductor import Conductor
from match.robot_process import build_runtime, parse_args
from match.scenario.spec import load
from match.world.perception_config import PerceptionConfig
from match.world.robot_senses import RobotSenses
from match.world.server import build_world
from match.zenoh_session import free_port

SCENARIO = Path(__file__).resolve().parents[3] / "scenarios" / "machinery" / "shooter_scores_empty_goal.toml"
TICKS = 1000  # the scenario's 10 s: the kick starts after about 4.3 s, the ball is in the goal 2 s later


def test_shooter_scores_with_one_tick_of_actuation_latency(tmp_path):
    scenario = load(SCENARIO)
    conf = scenario.match_config(1, "kick_lockstep", port=free_port())
    argv = Conductor(conf, workdir=str(tmp_path)).robot_argv(0, 2)[3:]   # without python -m ...
    world = build_world(conf)
    senses = RobotSenses(world, conf.seed, PerceptionConfig(level=conf.perception))
    (robot,) = world.robot_ids
    runtime = build_runtime(parse_args(argv))
    goal_line = rule_preset(conf.preset).field.length / 2.0
    answer = None     # the robot's answer to the last tick's sensor frame
    kicked_at = None
    for _ in range(TICKS):
        frame, _, _ = runtime.step(senses(robot), [], None)
        world.step({robot: answer} if answer is not None else {})
        answer = frame
        assert not world.robot_truth(robot).fallen, f"fell at {world.sim_time:.2f} s"
        if kicked_at is None and runtime.board.active_motion.startswith("kick_"):
            kicked_at = world.sim_time
        if world.ball_truth().position[0] > goal_line:
            break
    ball = world.ball_truth().position
    assert kicked_at is not None
    assert ball[0] > goal_line and abs(ball[1]) < rule_preset(conf.preset).field.goal_inner_width / 2.0, (
        f"ball at {ball[:2]} {world.sim_time:.2f} s, kick started at {kicked_at:.2f} s")
