"""Nearest-landmark lookup tables over the field (the localisation's likelihood without a
loop over map features).

For every cell of a grid over the pitch and its surroundings (5 cm cells), the index of
the nearest landmark of each point kind and of the nearest line. The localisation places
each observation through every particle into the team frame, finds its map feature by
integer indexing, and scores only that one. Nearest by ground distance is what the
angle-space score would pick for any particle near the truth; for particles far off,
which of two distant features they are scored against does not change that they score
badly. Points outside the grid are looked up at its border.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from field.presets import FieldDims
from robots.sensing.field_features import POINT_KINDS, field_features

CELL = 0.05            # m
MARGIN = 2.0           # m around the field lines: the carpet and beyond
# Goal posts: all four, or, when the camera saw both posts of one goal, the left or right
# one as seen from the field (left: +y at the +x goal and -y at the -x goal).
POST_KINDS = ("post", "post_left", "post_right")
KINDS = POST_KINDS + POINT_KINDS
LINE_TABLE = len(KINDS)   # the nearest line's table follows the point kinds' in `nearest_flat`


@dataclass(frozen=True)
class FeatureGrid:
    x0: float                     # team-frame corner of cell (0, 0)
    y0: float
    cell: float
    shape: tuple[int, int]        # (rows along y, columns along x)
    kind_index: dict[str, int]    # kind -> its table in `nearest_flat`
    points: np.ndarray            # (M, 2) every kind's landmarks, concatenated
    point_angle: np.ndarray       # (M,) direction (rad, team frame); NaN where none
    kind_rows: dict[str, slice]   # kind -> its rows of `points`
    points_complex: np.ndarray    # (M,) `points` as x + iy
    # the nearest point of each kind and the nearest line, raveled into one table (the
    # lines after the K point kinds, at offset LINE_TABLE * H * W): one flat index
    # (table * H * W + row * W + column) per camera frame for points and segment midpoints
    nearest_flat: np.ndarray          # ((K + 1) * H * W,) as intp: its results index further
    # per line: start, conj(vector) / |vector|^2 and vector (x + iy): one lookup of all three,
    # each contiguous (the lines along the last axis)
    line_table: np.ndarray            # (3, S) complex

    def landmarks(self, kind: str) -> np.ndarray:
        """(m, 2) the landmarks of one kind."""
        return self.points[self.kind_rows[kind]]


def _posts_by_side(posts: np.ndarray, left: bool) -> np.ndarray:
    """Left posts seen from the field: +y at the +x goal, -y at the -x goal."""
    keep = (np.sign(posts[:, 0]) * np.sign(posts[:, 1]) > 0) == left
    return posts[keep]


@lru_cache(maxsize=8)
def feature_grid(dims: FieldDims) -> FeatureGrid:
    f = field_features(dims)
    hl, hw = f.half_length + MARGIN, f.half_width + MARGIN
    w, h = int(math.ceil(2 * hl / CELL)), int(math.ceil(2 * hw / CELL))
    xs = -hl + (np.arange(w) + 0.5) * CELL
    ys = -hw + (np.arange(h) + 0.5) * CELL
    gx, gy = np.meshgrid(xs, ys)                          # (H, W)
    groups = {"post": f.posts, "post_left": _posts_by_side(f.posts, True),
              "post_right": _posts_by_side(f.posts, False)}
    groups.update({k: f.points[k] for k in POINT_KINDS})
    points, angles, nearest, rows = [], [], [], {}
    offset = 0
    for kind in KINDS:
        pts = np.asarray(groups[kind], dtype=float).reshape(-1, 2)
        d2 = (gx[..., None] - pts[:, 0]) ** 2 + (gy[..., None] - pts[:, 1]) ** 2
        nearest.append(offset + np.argmin(d2, axis=2))
        points.append(pts)
        angles.append(f.point_angles.get(kind, np.full(len(pts), np.nan)))
        rows[kind] = slice(offset, offset + len(pts))
        offset += len(pts)
    a, b = f.segments[:, 0], f.segments[:, 1]
    ab = b - a
    inv_len2 = 1.0 / (ab ** 2).sum(1)
    px, py = gx[..., None] - a[:, 0], gy[..., None] - a[:, 1]
    t = np.clip((px * ab[:, 0] + py * ab[:, 1]) * inv_len2, 0.0, 1.0)
    line_d2 = (px - t * ab[:, 0]) ** 2 + (py - t * ab[:, 1]) ** 2
    all_points = np.vstack(points)
    nearest_point = np.stack(nearest)                     # (K, H, W) index into all_points
    nearest_line = np.argmin(line_d2, axis=2)             # (H, W) index into the lines
    return FeatureGrid(-hl, -hw, CELL, (h, w), {k: i for i, k in enumerate(KINDS)},
                       all_points, np.concatenate(angles), rows,
                       all_points[:, 0] + 1j * all_points[:, 1],
                       np.concatenate([nearest_point.ravel(), nearest_line.ravel()]).astype(np.intp),
                       np.stack([a[:, 0] + 1j * a[:, 1], (ab[:, 0] - 1j * ab[:, 1]) * inv_len2,
                                 ab[:, 0] + 1j * ab[:, 1]]))
