"""The localisation's measurement model, vectorised: one numpy pass scores every particle
against every observation of a camera frame (no Python loop over particles, observations
or map features).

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
from functools import lru_cache

import numpy as np

from robots.sensing.feature_grid import LINE_TABLE, FeatureGrid
from robots.sensing.field_features import ANGLE_PERIOD, POINT_KINDS
from robots.sensing.projection import GroundPercepts

ORIENTED_KINDS = tuple(ANGLE_PERIOD)
ARM_LENGTH = 0.25   # m, a corner's second point from it (the cameras' ORIENTATION_ARM)


@dataclass(frozen=True)
class ModelParams:
    obs_std_base: float          # m, feature position noise at 0 m
    angle_std: float             # rad, camera-angle error (incl. torso tilt error)
    orientation_angle_std: float  # rad, the independent angle error of a corner's two points ...
    orientation_angle_per_metre: float  # ... growing with distance (rad per m)
    orientation_floor: float     # rad, the detector's own direction error
    orientation_cost_cap: float  # the direction's squared error counts at most this much
    max_feature_range: float     # m, farther features are ignored


@dataclass(slots=True)   # not frozen: a frozen init costs a call per field, every frame
class FrameObservations:
    """One camera frame's usable observations, P point features and S segments, with the
    measurement model's per-observation terms (they depend only on the frame: computed once
    here, in scalars, not for every particle). The compared rows are the points, then the
    segments' first and second ends: K = P + 2S of them, O the points with a direction."""
    kinds: list[str]              # (P,) point kinds, as in feature_grid.KINDS
    orientation_list: list[float]  # (P,) rad, robot frame; NaN when not known
    n_points: int
    n_segments: int
    # (S + P + 2S + K, 2) robot frame: the segments' midpoints (looked up only), the points,
    # the segments' first and second ends, then conj(row - camera) of the K compared rows
    ends: np.ndarray
    # x + iy views of `ends`: the midpoints, points and ends (S + P + 2S, 1), and the
    # compared rows as seen from the camera, conjugated (K, 1): the bearings' reference
    ground: np.ndarray
    seen_conj: np.ndarray
    look_offset: np.ndarray       # (S + P, 1) the looked-up rows' table in FeatureGrid.nearest_flat
    look_oriented: np.ndarray     # (O,) the looked-up rows of the points with a direction
    # the error rows: K depression angles, K bearings, O directions (2K + O, 1): minus
    # this, times that; the directions as orientation + half period, modulo the period
    error_offset: np.ndarray      # the seen depression angle, 0, half the period
    error_scale: np.ndarray       # 1 / sigma
    oriented_plus_half: np.ndarray  # (O, 1)
    oriented_period: np.ndarray     # (O, 1)
    orientation_cost_cap: float
    camera_xy: complex            # the camera's ground position, robot frame, as x + iy
    camera_height: float          # m
    # (P + S, 2K + O): cost_scale x each feature's sum of its squared errors (a segment:
    # the mean of its two ends)
    combine: np.ndarray

    @property
    def count(self) -> int:
        return self.n_points + self.n_segments

    @property
    def points(self) -> np.ndarray:
        """(P, 2) robot frame."""
        return self.ends[self.n_segments:self.n_segments + self.n_points]

    @property
    def segments(self) -> np.ndarray:
        """(S, 2, 2) end points, robot frame."""
        n_s, start = self.n_segments, self.n_segments + self.n_points
        return self.ends[start:start + 2 * n_s].reshape(2, n_s, 2).transpose(1, 0, 2)

    @property
    def orientation(self) -> np.ndarray:
        return np.array(self.orientation_list, dtype=float)


def _post_kind(side: int) -> str:
    return {0: "post_left", 1: "post_right"}.get(side, "post")


def frame_observations(percepts: GroundPercepts, grid: FeatureGrid, prm: ModelParams,
                       camera: tuple[float, float, float], extra_angle_std: float = 0.0,
                       cost_scale: float = 1.0) -> FrameObservations:
    """cost_scale: the factor of pose_costs' costs (the localisation takes -1/2: the log of
    the Gaussian part of the likelihood, without a multiplication per particle)."""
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
            # The direction only with its second point (as the cameras report it): a
            # percept without one carries a placeholder orientation.
            known = (line.kind in ORIENTED_KINDS and line.point2_rel is not None
                     and math.isfinite(line.orientation))
            orient.append(float(line.orientation) if known else math.nan)
    n_s, n_p = len(segs), len(pts)
    compared = pts + [a for a, _ in segs] + [b for _, b in segs]
    # per compared row, from the camera: the bearing's reference, the seen depression
    # angle atan(h / d) and the two angles' 1 / sigma, angle_std + obs_std_base h / (d^2 + h^2)
    # and angle_std + obs_std_base / d
    cx, cy, h = camera
    a_std = prm.angle_std + extra_angle_std
    base, base_h, h2 = prm.obs_std_base, prm.obs_std_base * h, h * h
    seen_conj, depression, inv_depression, inv_bearing = [], [], [], []
    for x, y in compared:
        vx, vy = x - cx, y - cy
        d = max(math.hypot(vx, vy), 1e-6)
        seen_conj.append(complex(vx, -vy))
        depression.append(math.atan2(h, d))
        inv_depression.append(1.0 / (a_std + base_h / (d * d + h2)))
        inv_bearing.append(1.0 / (a_std + base / d))
    known = [i for i, phi in enumerate(orient) if phi == phi]
    half = [0.5 * ANGLE_PERIOD[kinds[i]] for i in known]
    k, n_o = len(compared), len(known)
    # x + iy as Python complex numbers: numpy makes an array of them 4x faster than of
    # (x, y) pairs; `ends` is the same memory as (rows, 2) floats
    mids = [complex((a[0] + b[0]) * 0.5, (a[1] + b[1]) * 0.5) for a, b in segs]
    as_complex = np.array(mids + [complex(x, y) for x, y in compared] + seen_conj, dtype=complex).reshape(-1, 1)
    ends = as_complex.view(float)
    hw = grid.shape[0] * grid.shape[1]
    # the looked-up rows' table offsets, then the looked-up rows of the oriented points
    look = np.array([LINE_TABLE * hw] * n_s + [grid.kind_index[kd] * hw for kd in kinds]
                    + [n_s + i for i in known], dtype=np.intp)
    terms = np.array(depression + [0.0] * k + half
                     + inv_depression + inv_bearing
                     + [1.0 / _orientation_std(pts[i], orient[i], prm, camera, extra_angle_std) for i in known]
                     + [orient[i] + hh for i, hh in zip(known, half)] + [2.0 * hh for hh in half],
                     dtype=float).reshape(-1, 1)
    e = 2 * k + n_o
    return FrameObservations(kinds, orient, n_p, n_s, ends, as_complex[:n_s + k], as_complex[n_s + k:],
                             look[:n_s + n_p].reshape(-1, 1), look[n_s + n_p:],
                             terms[:e], terms[e:2 * e], terms[2 * e:2 * e + n_o], terms[2 * e + n_o:],
                             prm.orientation_cost_cap, complex(cx, cy), h,
                             _combination(n_p, n_s, tuple(known), cost_scale))


@lru_cache(maxsize=512)
def _combination(n_p: int, n_s: int, known: tuple[int, ...], scale: float) -> np.ndarray:
    """(P + S, 2K + O) the matrix that sums the squared error rows into the features' costs
    (one matrix product per frame for the sums, the segments' means and the scale). Frames
    share few layouts: cached (read-only)."""
    k = n_p + 2 * n_s
    m = np.zeros((n_p + n_s, 2 * k + len(known)))
    for i in range(n_p):
        m[i, i] = m[i, k + i] = scale
    for j in range(n_s):
        for r in (n_p + j, n_p + n_s + j):
            m[n_p + j, r] = m[n_p + j, k + r] = 0.5 * scale
    for o, i in enumerate(known):
        m[i, 2 * k + o] = scale
    m.flags.writeable = False
    return m


@lru_cache(maxsize=16)
def _cell_limits(shape: tuple[int, int], n: int) -> np.ndarray:
    """(2n,) the last column and row of a grid of `shape` (rows, columns), interleaved
    as x, y for n points (cached: the particle counts are few)."""
    out = np.tile([shape[1] - 1.0, shape[0] - 1.0], n)
    out.flags.writeable = False
    return out


def _orientation_std(pt: tuple[float, float], phi: float, prm: ModelParams,
                     camera: tuple[float, float, float], extra_angle_std: float) -> float:
    """1-sigma of a corner's seen direction: its second point, 0.25 m away, moves with its
    own angle error (the camera-pose error the two points share cancels; motion blur does
    not), along the ray d^2/h and across it d times as far; what moves it across the arm
    turns the direction. In scalars: a frame has a few corners."""
    cx, cy, h = camera
    rx, ry = pt[0] - cx, pt[1] - cy
    d = max(math.hypot(rx, ry), 1e-6)
    a = prm.orientation_angle_std + prm.orientation_angle_per_metre * d + extra_angle_std
    rel = phi - math.atan2(ry, rx)    # the arm against the ray: radial error turns it by the sine
    s_perp = math.hypot(a * (d * d + h * h) / h * math.sin(rel), a * d * math.cos(rel))
    return prm.orientation_floor + math.sqrt(2.0) * s_perp / ARM_LENGTH


def observation_costs(poses: np.ndarray, obs: FrameObservations, grid: FeatureGrid) -> np.ndarray:
    """(N, P + S) squared normalised errors (times the observations' cost_scale) of every
    observation for every pose (N, 3), points first, then segments."""
    poses = np.ascontiguousarray(poses, dtype=float)
    th = poses[:, 2]
    return pose_costs(poses[:, :2].view(complex)[:, 0], unit_complex(th), th, obs, grid).T


def unit_complex(th: np.ndarray) -> np.ndarray:
    """exp(i theta) as cos + i sin: two real ufuncs (no float-to-complex cast)."""
    out = np.empty(len(th), complex)
    np.cos(th, out=out.real)
    np.sin(th, out=out.imag)
    return out


def pose_costs(pos: np.ndarray, rot: np.ndarray, th: np.ndarray, obs: FrameObservations,
               grid: FeatureGrid) -> np.ndarray:
    """observation_costs transposed, (P + S, N), for poses given as pos = x + iy (N,),
    rot = exp(i theta) (N,) and theta (N,). Ground points as complex numbers: a pose's
    rotation is one multiplication. The particles lie along the last axis, so that
    every numpy call runs one long inner loop per feature (a frame's few features along
    it would cost a loop start per particle), and a fixed, small number of calls per frame:
    one grid lookup for points and segments, one error array for all angles and one
    matrix product that sums them into the costs."""
    n_p, n_s = obs.n_points, obs.n_segments
    k = n_p + 2 * n_s
    n_look = n_s + n_p
    f = obs.ground * rot
    f += pos                                           # (S + P + 2S, N) team frame
    # the grid cells of the midpoints and the points: (x, y) - origin in cells, clipped,
    # as the flat index into the table of each one's kind
    cell = f[:n_look] - complex(grid.x0, grid.y0)
    cell *= 1.0 / grid.cell
    xy = cell.view(float)                              # (S + P, 2N): x, y, x, y ...
    # against (W - 1, H - 1, W - 1, ...): one long inner loop (a (2,) operand would make
    # the iterator loop over pairs)
    np.minimum(xy, _cell_limits(grid.shape, len(pos)), out=xy)
    ci = xy.astype(np.intp)
    np.maximum(ci, 0, out=ci)
    flat = ci[:, 1::2] * grid.shape[1]                 # row * W + column
    flat += ci[:, 0::2]
    flat += obs.look_offset
    near = grid.nearest_flat.take(flat)                # (S + P, N)
    q = np.empty((k, len(pos)), complex)               # the map point each is compared with
    if n_p:
        grid.points_complex.take(near[n_s:], out=q[:n_p])
    if n_s:
        # both end points against the line nearest to the midpoint, each against its
        # closest point on it: start + clip(t, 0, 1) (end - start)
        start, projection, vector = grid.line_table.take(near[:n_s], axis=1)   # (3, S, N)
        t = f[n_look:].reshape(2, n_s, -1) - start     # (2, S, N) for both ends
        t *= projection
        t_real = t.real
        np.minimum(t_real, 1.0, out=t_real)
        np.maximum(t_real, 0.0, out=t_real)
        q_seg = q[n_p:].reshape(2, n_s, -1)
        np.multiply(t_real, vector, out=q_seg)         # real times complex: cast in the loop
        q_seg += start
    q -= pos
    q *= rot.conj()
    q -= obs.camera_xy                                 # robot frame, from the camera
    # the error rows: the map point's depression angle atan(h / d_p) and its bearing seen
    # along the observed one (the angle of q * conj(seen)), then the seen minus the map
    # direction (team frame) of the oriented points
    err = np.empty((2 * k + len(obs.look_oriented), len(pos)))
    np.arctan2(obs.camera_height, np.abs(q), out=err[:k])
    q *= obs.seen_conj
    np.arctan2(q.imag, q.real, out=err[k:2 * k])
    if len(obs.look_oriented):
        oriented = err[2 * k:]
        np.add(obs.oriented_plus_half, th, out=oriented)
        oriented -= grid.point_angle.take(near.take(obs.look_oriented, axis=0))
        np.remainder(oriented, obs.oriented_period, out=oriented)   # - half: in error_offset
    err -= obs.error_offset
    err *= obs.error_scale
    err *= err
    if len(obs.look_oriented):
        # truncated: a corner whose direction came out wrong (far, blurred, half
        # occluded) still counts by its position
        np.minimum(oriented, obs.orientation_cost_cap, out=oriented)
    return obs.combine @ err
