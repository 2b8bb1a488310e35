"""The referee's hands in the world (match/world/referee_link.py apply_placements): a robot
is put down standing in STAND whatever its joints were, the ball where asked, and a
placement the world refuses is reported while the others still happen."""
from __future__ import annotations

import numpy as np

from gamecontroller.referee_view import Placement
from match.world.config import standard_config
from match.world.referee_link import apply_placements
from match.world.world import World
from robots.interface import ActuatorFrame
from robots.nao.joints import NUM_JOINTS
from robots.nao.poses import STAND


def test_a_lying_robot_is_put_down_standing_and_a_refused_placement_is_reported():
    world = World(standard_config((1, 1)))
    a, _ = world.robot_ids
    world.set_limp(a, True)
    world.settle(2.0)
    assert world.robot_truth(a).fallen
    world.set_limp(a, False)
    rejected = []
    apply_placements(world, [Placement("0/1", (9.0, 9.0, 0.0), "off the carpet"),
                             Placement("0/1", (0.0, -3.3, 1.57), "removed to the touch line"),
                             Placement("", (1.0, 0.5, 0.0), "ball placement")],
                     lambda kind, data: rejected.append((kind, data["robot"])))
    assert rejected == [("placement_rejected", "0/1")]
    assert np.allclose(world.sensor_frame(a).joint_position, STAND, atol=1e-6)
    assert world.ball_truth().position[:2] == (1.0, 0.5)
    for _ in range(50):
        world.step({a: ActuatorFrame(world.tick, list(STAND), [1.0] * NUM_JOINTS)})
    truth = world.robot_truth(a)
    assert not truth.fallen and abs(truth.pose_field[1] + 3.3) < 0.05
