"""The walk's and the motion engine's scalar clips give numpy.clip's floats (the tick clips
25 Python floats instead of building arrays): limits, signed zeros, NaN and infinities."""
import math

import numpy as np

from robots.motion.engine import _unit_clipped
from robots.motion.walk_engine import _LIMITS, _clipped
from robots.nao.joints import JOINTS, NUM_JOINTS


def _same(a, b):
    return all((x != x and y != y) or (x == y and math.copysign(1.0, x) == math.copysign(1.0, y))
               for x, y in zip(a, b)) and len(a) == len(b)


def _edge_values(lo, hi):
    return [lo, hi, -0.0, 0.0, math.nan, math.inf, -math.inf, lo - 1e-12, hi + 1e-12,
            np.nextafter(lo, hi), np.nextafter(hi, lo), 0.5 * (lo + hi)]


def test_joint_limit_clip_equals_numpy_clip():
    lower = np.array([j.lower for j in JOINTS])
    upper = np.array([j.upper for j in JOINTS])
    assert all(lo < hi for lo, hi in _LIMITS)      # the written-out clip relies on it
    rng = np.random.default_rng(3)
    rows = [rng.uniform(lower - 0.5, upper + 0.5).tolist() for _ in range(200)]
    for k in range(12):   # every joint gets each edge value once per row
        rows.append([float(_edge_values(lo, hi)[k]) for lo, hi in _LIMITS])
    for q in rows:
        got = _clipped(q)
        assert _same(got, np.clip(np.array(q), lower, upper).tolist())
        assert all(type(v) is float for v in got)


def test_unit_clip_equals_numpy_clip():
    rng = np.random.default_rng(5)
    rows = [rng.uniform(-0.5, 1.5, NUM_JOINTS).tolist() for _ in range(100)]
    rows.append([float(v) for v in _edge_values(0.0, 1.0)])
    for i in range(NUM_JOINTS):      # each position once: numpy's vector loop and its tail
        for v in (-0.0, 0.0, 1.0, math.nan):
            row = [0.5] * NUM_JOINTS
            row[i] = v
            rows.append(row)
    for s in rows:
        assert _same(_unit_clipped(s), np.clip(np.array(s), 0.0, 1.0).tolist())
