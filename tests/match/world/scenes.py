"""Shared world scenes for the camera tests: robots crowded in front of a goal, hiding
lines, posts, the ball and each other, with their heads turning."""
from __future__ import annotations

import math

from match.world.config import PlayerSpec, TeamSpec, WorldConfig
from match.world.world import World
from robots.interface import ActuatorFrame
from robots.nao.joints import JOINT_INDEX
from robots.nao.poses import STAND

CROWD = [[(-3.6, 0.2, 0.1), (-3.0, -0.3, 0.5), (-2.6, 0.6, -0.4)],
         [(-3.9, 0.6, 3.0), (-3.3, 0.0, 2.6), (-3.8, -0.9, 3.6)]]


def crowded_world(poses=CROWD) -> World:
    """Two teams at `poses` (per team, (x, y, theta) field frame), the ball among them."""
    cfg = WorldConfig(teams=tuple(TeamSpec(t + 1, c, [PlayerSpec(n + 1, p) for n, p in enumerate(poses[t])])
                                  for t, c in enumerate(("blue", "red"))), seed=4, ball_start=(-3.3, 0.4))
    w = World(cfg)
    w.settle(0.1)
    return w


def turn_heads(w: World, k: int, rate: float = 1.0) -> None:
    """One tick of every robot turning its head (step k of a sweep, `rate` times as fast);
    robot 1 of team 0 holds its arms forward, into its own cameras' view."""
    acts = {}
    for rid in w.robot_ids:
        target = list(STAND)
        target[JOINT_INDEX["HeadYaw"]] = 1.1 * math.sin(0.25 * rate * k + rid.number)
        target[JOINT_INDEX["HeadPitch"]] = 0.4 * math.sin(0.2 * rate * k + rid.team)
        if rid.team == 0 and rid.number == 1:
            target[JOINT_INDEX["LShoulderPitch"]] = target[JOINT_INDEX["RShoulderPitch"]] = 0.0
        acts[rid] = ActuatorFrame(tick=w.tick, joint_target=target, joint_stiffness=[1.0] * 25)
    w.step(acts)
