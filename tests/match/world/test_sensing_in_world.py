"""The robot's sensing pipeline fed by the world's noisy sensors and cameras."""
from __future__ import annotations

import math

from match.world.config import PlayerSpec, TeamSpec, WorldConfig
from match.world.ids import RobotId
from match.world.robot_senses import RobotSenses
from match.world.world import World
from robots.interface import ActuatorFrame
from robots.nao.joints import JOINT_INDEX
from robots.nao.poses import STAND
from robots.sensing.pipeline import SensingPipeline

A = RobotId(0, 1)


def test_standing_robot_looking_around_localises_and_finds_the_ball():
    pose = (-2.0, 1.0, 0.3)
    cfg = WorldConfig(teams=(TeamSpec(1, "blue", [PlayerSpec(1, pose)]),
                             TeamSpec(2, "red", [PlayerSpec(1, (1.5, -1.0, 3.0))])),
                      seed=5, ball_start=(-0.5, 0.5))
    world = World(cfg)
    senses = RobotSenses(world, seed=5)
    sensing = SensingPipeline(world.preset.field, own_team=0, seed=5)
    sensing.reset_own_half()      # GameController: the robot starts in its own half
    for k in range(400):          # 4 s: a head sweep of +-1 rad
        est = sensing.step(senses(A), (0.0, 0.0, 0.0), 0.01)
        target = list(STAND)
        target[JOINT_INDEX["HeadYaw"]] = 1.0 * math.sin(2 * math.pi * k / 300)
        target[JOINT_INDEX["HeadPitch"]] = 0.15
        world.step({A: ActuatorFrame(tick=world.tick, joint_target=target, joint_stiffness=[1.0] * 25)})
    truth = world.robot_truth(A)
    assert math.dist(est.pose.pose_team[:2], truth.pose_field[:2]) < 0.2
    assert abs(math.remainder(est.pose.pose_team[2] - truth.pose_field[2], 2 * math.pi)) < math.radians(10)
    assert not sensing.pose.is_lost
    ball = world.ball_truth().position
    assert est.ball.team is not None and math.dist(est.ball.team, ball[:2]) < 0.25
    assert abs(est.body.pitch - truth.torso_rpy[1]) < 0.03 and not est.fallen
