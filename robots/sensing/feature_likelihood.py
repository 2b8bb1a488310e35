"""The localisation's measurement model, vectorised: one numpy pass scores every particle
against every observation of a camera frame (issue 5: no Python loop over particles,
observations or map features).

Each observation is placed through every particle into the team frame, its map feature
found in the lookup grid (robots.sensing.feature_grid), and the pair compared in the
camera's own terms, bearing and depression angle from the camera, where the angle noise
is Gaussian (a ground-plane Gaussian lets far features drag the pose: measured 0.2-0.3 m).
- point features (posts, L/T/X, centre circle, penalty marks): the nearest landmark of
  the kind; L/T/X with a known direction also by the angle between the seen and the
  map direction (modulo the kind's period), which tells the corners of one kind apart;
- segments: both end points against the map line nearest to the segment's midpoint, each
  against that line's point closest to it (an end point of a partly seen line may lie
  anywhere along it).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robots.sensing.feature_grid import FeatureGrid
from robots.sensing.field_features import ANGLE_PERIOD, POINT_KINDS
from robots.sensing.projection import GroundPercepts

ORIENTED_KINDS = tuple(ANGLE_PERIOD)
ARM_LENGTH = 0.25   # m, a corner's second point from it (issue 7's contract with the cameras)


@dataclass(frozen=True)
class ModelParams:
    obs_std_base: float          # m, feature position noise at 0 m
    angle_std: float             # rad, camera-angle error (incl. torso tilt error)
    orientation_angle_std: float  # rad, the independent angle error of a corner's two points ...
    orientation_angle_per_metre: float  # ... growing with distance (rad per m)
    orientation_floor: float     # rad, the detector's own direction error
    orientation_cost_cap: float  # the direction's squared error counts at most this much
    max_feature_range: float     # m, farther features are ignored


@dataclass(frozen=True)
class FrameObservations:
    """One camera frame's usable observations as arrays: P point features, S segments."""
    kinds: list[str]              # (P,) point kinds, as in feature_grid.KINDS
    kind_codes: np.ndarray        # (P,) index into FeatureGrid.kind_index
    points: np.ndarray            # (P, 2) robot frame
    orientation: np.ndarray       # (P,) rad, robot frame; NaN when not known
    orientation_std: np.ndarray   # (P,) rad
    segments: np.ndarray          # (S, 2, 2) end points, robot frame
    seen: np.ndarray              # (P + 2S,) points, then first and second segment ends, x + iy
    oriented: np.ndarray          # indices of the points with a known orientation

    @property
    def count(self) -> int:
        return len(self.points) + len(self.segments)


def _post_kind(side: int) -> str:
    return {0: "post_left", 1: "post_right"}.get(side, "post")


def frame_observations(percepts: GroundPercepts, grid: FeatureGrid, prm: ModelParams,
                       camera: tuple[float, float, float], extra_angle_std: float = 0.0) -> FrameObservations:
    kinds, pts, orient, segs = [], [], [], []
    r_max = prm.max_feature_range
    for post in percepts.posts:
        if math.hypot(*post.post_rel) < r_max:
            kinds.append(_post_kind(post.side))
            pts.append(post.post_rel)
            orient.append(math.nan)
    for line in percepts.lines:
        if math.hypot(*line.point_rel) > r_max:
            continue
        if line.kind == "segment":
            if line.point2_rel is not None:
                segs.append((line.point_rel, line.point2_rel))
        elif line.kind in POINT_KINDS:
            kinds.append(line.kind)
            pts.append(line.point_rel)
            # The direction only with its second point (the contract of issue 7): a
            # percept without one carries a placeholder orientation.
            known = (line.kind in ORIENTED_KINDS and line.point2_rel is not None
                     and math.isfinite(line.orientation))
            orient.append(float(line.orientation) if known else math.nan)
    points = np.array(pts, dtype=float).reshape(-1, 2)
    orientation = np.array(orient, dtype=float)
    # x + iy of the points, then the segments' first and second ends: the (K, 2) floats
    # viewed as complex (the same numbers as complex(x, y), without a Python loop of them)
    ends = np.array(pts + [a for a, _ in segs] + [b for _, b in segs], dtype=float)
    seen = ends.reshape(-1, 2).view(complex)[:, 0]
    return FrameObservations(kinds, np.array([grid.kind_index[k] for k in kinds], dtype=np.intp),
                             points, orientation,
                             _orientation_std(pts, orient, prm, camera, extra_angle_std),
                             np.array(segs, dtype=float).reshape(-1, 2, 2), seen,
                             np.flatnonzero(np.isfinite(orientation)))


def _orientation_std(pts: list, orient: list, prm: ModelParams,
                     camera: tuple[float, float, float], extra_angle_std: float) -> np.ndarray:
    """1-sigma of a corner's seen direction: its second point, 0.25 m away, moves with its
    own angle error (the camera-pose error the two points share cancels; motion blur does
    not), along the ray d^2/h and across it d times as far; what moves it across the arm
    turns the direction. In scalars: a frame has a few corners."""
    cx, cy, h = camera
    out = []
    for (x, y), phi in zip(pts, orient):
        if phi != phi:                    # NaN: no direction
            out.append(math.pi)
            continue
        rx, ry = x - cx, y - cy
        d = max(math.hypot(rx, ry), 1e-6)
        a = prm.orientation_angle_std + prm.orientation_angle_per_metre * d + extra_angle_std
        rel = phi - math.atan2(ry, rx)    # the arm against the ray: radial error turns it by the sine
        s_perp = math.hypot(a * (d * d + h * h) / h * math.sin(rel), a * d * math.cos(rel))
        out.append(prm.orientation_floor + math.sqrt(2.0) * s_perp / ARM_LENGTH)
    return np.array(out, dtype=float)


def observation_costs(poses: np.ndarray, obs: FrameObservations, grid: FeatureGrid,
                      prm: ModelParams, camera: tuple[float, float, float],
                      extra_angle_std: float = 0.0) -> np.ndarray:
    """(N, P + S) squared normalised errors of every observation for every pose (N, 3),
    points first, then segments. Ground points as complex numbers x + iy: a pose's
    rotation is one multiplication, which halves the numpy passes of the inner loop."""
    cx, cy, h = camera
    th = poses[:, 2]
    rot = np.exp(1j * th)[:, None]                     # (N, 1)
    pos = (poses[:, 0] + 1j * poses[:, 1])[:, None]
    n_p, n_s = len(obs.points), len(obs.segments)
    o = obs.seen
    f = pos + rot * o                                  # (N, P + 2S) team frame
    q = np.empty_like(f)                               # the map point each is compared with
    # one grid lookup for the point features and the segments' midpoints
    look = f[:, :n_p] if not n_s else np.concatenate(
        [f[:, :n_p], 0.5 * (f[:, n_p:n_p + n_s] + f[:, n_p + n_s:])], axis=1)
    cell = grid.flat_cells(look.real, look.imag)
    idx = None
    if n_p:
        # the flat index: kind * H * W + row * W + column
        idx = grid.nearest_point_flat[cell[:, :n_p] + obs.kind_codes * (grid.shape[0] * grid.shape[1])]
        q[:, :n_p] = grid.points_complex[idx]
    if n_s:
        line = grid.nearest_line_flat[cell[:, n_p:]]
        line = np.concatenate([line, line], axis=1)    # both end points against the same line
        a, ab = grid.line_start_complex[line], grid.line_vector_complex[line]
        t = ((f[:, n_p:] - a) * ab.conj()).real
        t *= grid.line_inv_len2[line]
        np.minimum(t, 1.0, out=t)
        np.maximum(t, 0.0, out=t)
        q[:, n_p:] = a + t * ab
    cam = cx + 1j * cy
    q -= pos
    q *= rot.conj()
    q -= cam                                           # robot frame, from the camera
    v = o - cam
    d_o = np.maximum(np.abs(v), 1e-6)
    a_std = prm.angle_std + extra_angle_std
    s_psi = a_std + prm.obs_std_base * h / (d_o * d_o + h * h)
    s_b = a_std + prm.obs_std_base / d_o
    d_p = np.abs(q)
    # depression-angle difference atan(h/d_o) - atan(h/d_p) as one arctan2, and the
    # bearing of the map point seen along the observed one
    dpsi = np.arctan2(h * (d_o - d_p), d_p * d_o + h * h)
    dpsi /= s_psi
    dpsi *= dpsi
    z = q * v.conj()
    db = np.arctan2(z.imag, z.real)
    db /= s_b
    db *= db
    cost = dpsi
    cost += db
    if n_p and idx is not None:
        known = obs.oriented
        if len(known):
            k_idx = idx[:, known]
            period = grid.point_period[k_idx]
            err = obs.orientation[known] - (grid.point_angle[k_idx] - th[:, None])
            err = np.remainder(err + 0.5 * period, period) - 0.5 * period
            # truncated: a corner whose direction came out wrong (far, blurred, half
            # occluded) still counts by its position
            cost[:, known] += np.minimum((err / obs.orientation_std[known]) ** 2, prm.orientation_cost_cap)
    if not n_s:
        return cost
    out = cost[:, :n_p + n_s]
    out[:, n_p:] += cost[:, n_p + n_s:]
    out[:, n_p:] *= 0.5
    return out
