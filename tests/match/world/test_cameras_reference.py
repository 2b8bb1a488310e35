"""The batched cameras (match/world/cameras.py) against their slow reference
(tests/match/world/cameras_reference.py), robot by robot, in perception level perfect."""
from __future__ import annotations

import math

from match.world.cameras import Cameras
from match.world.perception_config import PerceptionConfig
from match.world.config import PlayerSpec, TeamSpec, WorldConfig
from match.world.world import World
from robots.interface import ActuatorFrame
from robots.nao.joints import JOINT_INDEX
from robots.nao.poses import STAND
from tests.match.world.cameras_reference import ReferenceCameras

TOL = 1e-9   # rad: the batch's products and the reference's differ in rounding only


def _rows(p):
    """Every percept as (kind, camera, values), sorted: the lists' order is not the contract."""
    rows = [("ball", b.camera, (b.yaw, b.pitch, b.radius_angle)) for b in p.balls]
    rows += [("post", q.camera, (q.yaw, q.pitch, float(q.side))) for q in p.posts]
    rows += [(f"line {q.kind}", q.camera, (q.yaw, q.pitch, q.yaw2, q.pitch2)) for q in p.lines]
    rows += [("robot", q.camera, (q.yaw, q.pitch, float(q.team))) for q in p.robots]
    return sorted(rows)


def _same(batch, reference) -> bool:
    a, b = _rows(batch), _rows(reference)
    return len(a) == len(b) and all(
        ka == kb and ca == cb and all(abs(x - y) <= TOL for x, y in zip(va, vb))
        for (ka, ca, va), (kb, cb, vb) in zip(a, b))


def test_the_batched_cameras_see_what_the_per_robot_reference_sees():
    """Crowded robots in front of a goal (hiding lines, posts, the ball and each other),
    heads turning, one robot's arms forward; every robot's frame on every tick."""
    poses = [[(-3.6, 0.2, 0.1), (-3.0, -0.3, 0.5), (-2.6, 0.6, -0.4), (-1.0, 1.5, 2.5)],
             [(-3.9, 0.6, 3.0), (-3.3, 0.0, 2.6), (-3.8, -0.9, 3.6), (0.5, -1.0, 2.0)]]
    cfg = WorldConfig(teams=tuple(TeamSpec(t + 1, c, [PlayerSpec(n + 1, p) for n, p in enumerate(poses[t])])
                                  for t, c in enumerate(("blue", "red"))), seed=4, ball_start=(-3.3, 0.4))
    w = World(cfg)
    w.settle(0.1)
    perception = PerceptionConfig(level="perfect")
    batch, reference = Cameras(w, 1, perception), ReferenceCameras(w, perception)
    seen = {"frames": 0, "balls": 0, "posts": 0, "lines": 0, "robots": 0}
    for k in range(12):
        acts = {}
        for rid in w.robot_ids:
            target = list(STAND)
            target[JOINT_INDEX["HeadYaw"]] = 1.1 * math.sin(0.5 * k + rid.number)
            target[JOINT_INDEX["HeadPitch"]] = 0.4 * math.sin(0.4 * k + rid.team)
            if rid.number == 1 and rid.team == 0:
                target[JOINT_INDEX["LShoulderPitch"]] = target[JOINT_INDEX["RShoulderPitch"]] = 0.0
            acts[rid] = ActuatorFrame(tick=w.tick, joint_target=target, joint_stiffness=[1.0] * 25)
        w.step(acts)
        for rid in w.robot_ids:
            got, want = batch.percepts(rid), reference.percepts(rid)
            assert _same(got, want), (k, rid, _rows(got), _rows(want))
            seen["frames"] += 1
            for kind in ("balls", "posts", "lines", "robots"):
                seen[kind] += len(getattr(want, kind))
    # the comparison met every kind of percept, often
    assert seen["frames"] == 96 and min(seen["balls"], seen["posts"], seen["robots"]) >= 10 and seen["lines"] >= 100
