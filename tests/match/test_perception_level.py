"""The match's perception level reaches the world's cameras: `perfect` gives noise-free
percepts (SimRobot's fast mode), `simulated` the noisy ones, `truth` no percepts at all."""
from __future__ import annotations

from match import config as mc
from match.world.config import standard_config
from match.world.server import _sensor_source
from match.world.world import World
from robots.interface import is_camera_tick


def _source(world, **world_table):
    return _sensor_source(world, mc.resolve({"world": world_table}))


def test_perception_level_reaches_the_cameras():
    world = World(standard_config(1))
    perfect = _source(world, perception="perfect")
    simulated = _source(world, perception="simulated")
    assert perfect.cameras.config.perfect and not simulated.cameras.config.perfect
    assert _source(world, senses="truth") == world.sensor_frame   # true readings, no cameras
    rid = world.robot_ids[0]
    while not is_camera_tick(world.tick, rid.team, rid.number):
        world.step()
    a, b = perfect(rid), perfect(rid)      # this robot's camera frame
    assert a.percepts is not None and a.percepts.posts     # the goal posts are in view
    assert a.percepts == b.percepts                        # noise-free: the same every time
