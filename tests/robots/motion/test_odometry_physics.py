"""The walk's odometry against the travel in physics (robots/motion/walk_engine.py
odometry_scale, docs/motion.md Figures beside the seed): at the top commands the support
foot's motion, scaled by the measured slip, gives the distance and the turn walked."""
import math

import pytest

from robots.motion.request import MotionRequest
from robots.motion.sim_harness import stance_harness
from robots.motion.walk_engine import WalkParameters


def _unwrapped_heading(h, r, request, seconds):
    prev, total = h.pose2d()[2], 0.0
    for _ in range(int(round(seconds / 0.01))):
        r.step(request)
        yaw = h.pose2d()[2]
        total += (yaw - prev + math.pi) % (2 * math.pi) - math.pi
        prev = yaw
    return total


def test_forward_odometry_at_the_top_command_agrees_with_the_travel_to_3_percent():
    h, r = stance_harness()
    r.run(MotionRequest("walk", walk=(WalkParameters().max_forward, 0.0, 0.0)), 12.5)
    assert h.upright()
    x = h.pose2d()[0]
    assert x > 2.5
    assert r.odometry[0] == pytest.approx(x, rel=0.03)


@pytest.mark.parametrize("sign", [1, -1])
def test_turn_odometry_at_the_top_command_agrees_with_the_turn_to_3_percent(sign):
    h, r = stance_harness()
    turned = _unwrapped_heading(h, r, MotionRequest("walk", walk=(0.0, 0.0, sign * WalkParameters().max_turn)), 10.0)
    assert h.upright()
    assert sign * turned > math.radians(400.0)
    assert r.odometry[2] == pytest.approx(turned, rel=0.03)
