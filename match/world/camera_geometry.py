"""The pitch as the simulated cameras see it, computed once per pitch (match/world/cameras.py).

The line intersections of robots.sensing.field_features with their characteristic
direction in the field frame (robots.interface.LinePercept's second point lies
`ORIENTATION_ARM` along it):
- L: the bisector of the two arms, pointing between them (into the region they enclose);
- T: along the stem, away from the bar;
- X: along the halfway line (the X marks where the centre circle crosses it), by
  convention the sense pointing away from the centre spot; an X of two crossing straight
  lines (none on today's pitches) points along the first of them. The robot treats an X
  direction as 2-fold ambiguous.
And the lines sampled every `spacing` metres for the occlusion rays.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from field.presets import FieldDims
from robots.sensing.field_features import field_features

ORIENTATION_ARM = 0.25   # m from the intersection to its second point (LinePercept)
_ON_LINE = 1e-4          # m: a point this close to a line lies on it
_END = 1e-4              # m: ... and this close to its end is at the end


@dataclass(frozen=True)
class LineSamples:
    points: np.ndarray     # (n, 3) ground points along every line, z = 0
    line: np.ndarray       # (n,) index of the line (FieldFeatures.segments) of each sample


def _unit(v: np.ndarray) -> np.ndarray:
    return v / float(np.hypot(v[0], v[1]))


def _direction(kind: str, p: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """Unit direction (field frame) of the intersection of `kind` at p."""
    arms, crossing = [], []       # directions from p along lines ending at p / through p
    for a, b in segments:
        ab = b - a
        length = float(np.hypot(ab[0], ab[1]))
        t = float(np.dot(p - a, ab)) / (length * length)
        if float(np.hypot(*(a + t * ab - p))) > _ON_LINE or not -_END <= t * length <= length + _END:
            continue
        if t * length <= _END:
            arms.append(_unit(ab))
        elif t * length >= length - _END:
            arms.append(_unit(-ab))
        else:
            crossing.append(_unit(ab))
    if kind == "L" and len(arms) == 2:
        return _unit(arms[0] + arms[1])
    if kind == "T" and arms:
        return arms[0]
    if kind == "X":
        if abs(p[0]) < _ON_LINE and abs(p[1]) > _ON_LINE:   # halfway line x centre circle
            return np.array([0.0, math.copysign(1.0, p[1])])
        if crossing:
            return crossing[0]
    raise ValueError(f"line intersection {kind} at {p.tolist()}: its lines are not on the pitch")


@lru_cache(maxsize=8)
def feature_directions(dims: FieldDims) -> dict[str, np.ndarray]:
    """kind ("L", "T", "X") -> (m, 2) unit directions, rows as field_features(dims).points[kind]."""
    f = field_features(dims)
    return {kind: np.array([_direction(kind, p, f.segments) for p in f.points[kind]]).reshape(-1, 2)
            for kind in ("L", "T", "X")}


@lru_cache(maxsize=8)
def line_samples(dims: FieldDims, spacing: float) -> LineSamples:
    pts, line = [], []
    for i, (a, b) in enumerate(field_features(dims).segments):
        n = max(2, int(math.ceil(float(np.hypot(*(b - a))) / spacing)) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        pts.append(np.hstack([a[None] + t * (b - a)[None], np.zeros((n, 1))]))
        line.append(np.full(n, i))
    return LineSamples(np.vstack(pts), np.concatenate(line))
