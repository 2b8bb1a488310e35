"""The field's landmark features as the cameras report them and the localisation matches
them: goal posts, line segments, L/T/X line intersections, the centre circle (its centre)
and the penalty marks. Derived from field.markings, in the field frame, which for a
point-symmetric pitch is also the team frame of the team attacking +x.

Intersections carry their characteristic direction (as the cameras report it,
robots.sensing.projection.LineObservation): L the bisector of its two arms,
pointing between them; T along the stem, away from the bar; X along one of its two
crossing lines, either sense: known only modulo ANGLE_PERIOD["X"]."""
from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dataclass_field
from functools import lru_cache

import numpy as np

from field import markings
from field.presets import FieldDims

POINT_KINDS = ("L", "T", "X", "circle", "penalty_mark")
# The period of each intersection kind's direction: an X's two lines cross at right angles
# on every pitch so far, and which of them the camera reports is not said.
ANGLE_PERIOD = {"L": 2 * math.pi, "T": 2 * math.pi, "X": math.pi / 2}
_EPS = 1e-6


@dataclass(frozen=True)
class FieldFeatures:
    posts: np.ndarray                     # (4, 2) post centres
    segments: np.ndarray                  # (n, 2, 2) line centre segments
    points: dict[str, np.ndarray]         # kind -> (m, 2)
    circle_radius: float
    half_length: float
    half_width: float
    # kind ("L", "T", "X") -> (m,) direction (rad, field frame), rows as `points`
    point_angles: dict[str, np.ndarray] = dataclass_field(default_factory=dict)


def _intersections(segs: list[markings.Segment]) -> dict[str, list[tuple[float, float]]]:
    out: dict[str, list[tuple[float, float]]] = {"L": [], "T": [], "X": []}
    for i in range(len(segs)):
        for j in range(i + 1, len(segs)):
            a0, a1 = np.array(segs[i].start), np.array(segs[i].end)
            b0, b1 = np.array(segs[j].start), np.array(segs[j].end)
            da, db = a1 - a0, b1 - b0
            den = da[0] * db[1] - da[1] * db[0]
            if abs(den) < _EPS:
                continue  # parallel (collinear overlaps are one line)
            w = b0 - a0
            s = (w[0] * db[1] - w[1] * db[0]) / den
            t = (w[0] * da[1] - w[1] * da[0]) / den
            if not (-_EPS <= s <= 1 + _EPS and -_EPS <= t <= 1 + _EPS):
                continue
            end_a = s < _EPS or s > 1 - _EPS
            end_b = t < _EPS or t > 1 - _EPS
            kind = "L" if end_a and end_b else ("X" if not end_a and not end_b else "T")
            p = a0 + s * da
            pt = (round(float(p[0]), 6), round(float(p[1]), 6))
            if all(math.dist(pt, q) > 1e-3 for k in out for q in out[k]):
                out[kind].append(pt)
    return out


def _direction(kind: str, p: np.ndarray, segments: np.ndarray) -> float:
    """Direction (rad, field frame) of the intersection of `kind` at p, from the lines
    that end at p (arms) or pass through it."""
    arms, through = [], []
    for a, b in segments:
        ab = b - a
        length = float(np.hypot(*ab))
        t = float(np.dot(p - a, ab)) / (length * length)
        if float(np.hypot(*(a + t * ab - p))) > 1e-4 or not -1e-4 <= t * length <= length + 1e-4:
            continue
        if t * length <= 1e-4:
            arms.append(ab / length)
        elif t * length >= length - 1e-4:
            arms.append(-ab / length)
        else:
            through.append(ab / length)
    if kind == "L" and len(arms) == 2:
        d = arms[0] + arms[1]
    elif kind == "T" and len(arms) == 1:
        d = arms[0]
    elif kind == "X" and through:
        d = through[0]      # the halfway line at the centre circle's X (the circle: at 90 deg)
    else:
        raise ValueError(f"line intersection {kind} at {p.tolist()}: its lines are not on the pitch")
    return math.atan2(float(d[1]), float(d[0]))


@lru_cache(maxsize=8)
def field_features(dims: FieldDims) -> FieldFeatures:
    segs = markings.line_segments(dims)
    inter = _intersections(segs)
    r = markings.centre_circle_radius(dims)
    inter["X"] += [(0.0, r), (0.0, -r)]   # halfway line through the centre circle
    points = {k: np.array(v, dtype=float).reshape(-1, 2) for k, v in inter.items()}
    points["circle"] = np.array([[0.0, 0.0]])
    points["penalty_mark"] = np.array(markings.penalty_marks(dims), dtype=float)
    posts = np.array([p.centre for p in markings.goal_posts(dims)], dtype=float)
    seg_arr = np.array([[s.start, s.end] for s in segs], dtype=float)
    angles = {k: np.array([_direction(k, p, seg_arr) for p in points[k]], dtype=float)
              for k in ANGLE_PERIOD}
    return FieldFeatures(posts, seg_arr, points, r, dims.half_length, dims.half_width, angles)
