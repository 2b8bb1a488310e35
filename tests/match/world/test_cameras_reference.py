"""The batched cameras (match/world/cameras.py) against their slow reference
(tests/match/world/cameras_reference.py), robot by robot, in perception level perfect."""
from __future__ import annotations

from match.world.cameras import Cameras
from match.world.perception_config import PerceptionConfig
from tests.match.world.cameras_reference import ReferenceCameras
from tests.match.world.scenes import CROWD, crowded_world, turn_heads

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
    w = crowded_world([[*CROWD[0], (-1.0, 1.5, 2.5)], [*CROWD[1], (0.5, -1.0, 2.0)]])
    perception = PerceptionConfig(level="perfect")
    batch, reference = Cameras(w, 1, perception), ReferenceCameras(w, perception)
    seen = {"frames": 0, "balls": 0, "posts": 0, "lines": 0, "robots": 0}
    for k in range(12):
        turn_heads(w, k, rate=2.0)
        for rid in w.robot_ids:
            got, want = batch.percepts(rid), reference.percepts(rid)
            assert _same(got, want), (k, rid, _rows(got), _rows(want))
            seen["frames"] += 1
            for kind in ("balls", "posts", "lines", "robots"):
                seen[kind] += len(getattr(want, kind))
    # the comparison met every kind of percept, often
    assert seen["frames"] == 96 and min(seen["balls"], seen["posts"], seen["robots"]) >= 10 and seen["lines"] >= 100
