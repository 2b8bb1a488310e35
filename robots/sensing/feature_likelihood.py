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

from robots.sensing.feature_grid import LINE_TABLE, FeatureGrid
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
    points: np.ndarray            # (P, 2) robot frame
    orientation: np.ndarray       # (P,) rad, robot frame; NaN when not known
    segments: np.ndarray          # (S, 2, 2) end points, robot frame
    # x + iy, robot frame: the segments' midpoints (looked up only), then the points and
    # the segments' first and second ends (compared): (S + P + 2S, 1)
    ground: np.ndarray
    look_offset: np.ndarray       # (S + P, 1) the looked-up rows' table in FeatureGrid.nearest_flat
    oriented: np.ndarray          # indices of the points with a known orientation
    # rows for the oriented points: orientation + half period, period, half period, 1 / std
    oriented_terms: np.ndarray    # (4, len(oriented), 1)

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
    n_s, n_p = len(segs), len(pts)
    # x + iy: the (K, 2) floats viewed as complex (the same numbers as complex(x, y),
    # without a Python loop of them); the points and segments are views of them
    mids = [((a[0] + b[0]) * 0.5, (a[1] + b[1]) * 0.5) for a, b in segs]
    ends = np.array(mids + pts + [a for a, _ in segs] + [b for _, b in segs], dtype=float).reshape(-1, 2)
    ground = ends.view(complex)
    hw = grid.shape[0] * grid.shape[1]
    codes = [grid.kind_index[k] for k in kinds]
    look_offset = np.array([LINE_TABLE * hw] * n_s + [c * hw for c in codes], dtype=np.intp).reshape(-1, 1)
    std = _orientation_std(pts, orient, prm, camera, extra_angle_std)
    known = [i for i, phi in enumerate(orient) if phi == phi]
    half = [0.5 * ANGLE_PERIOD[kinds[i]] for i in known]
    oriented_terms = np.array([[orient[i] + hh for i, hh in zip(known, half)],
                               [2.0 * hh for hh in half], half,
                               [1.0 / std[i] for i in known]], dtype=float).reshape(4, -1, 1)
    return FrameObservations(kinds, ends[n_s:n_s + n_p], np.array(orient, dtype=float),
                             ends[n_s + n_p:].reshape(2, n_s, 2).transpose(1, 0, 2), ground, look_offset,
                             np.array(known, dtype=np.intp), oriented_terms)


def _orientation_std(pts: list, orient: list, prm: ModelParams,
                     camera: tuple[float, float, float], extra_angle_std: float) -> list[float]:
    """1-sigma of a corner's seen direction: its second point, 0.25 m away, moves with its
    own angle error (the camera-pose error the two points share cancels; motion blur does
    not), along the ray d^2/h and across it d times as far; what moves it across the arm
    turns the direction. In scalars: a frame has a few corners."""
    cx, cy, h = camera
    out = []   # a list: the caller takes the few it needs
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
    return out


def observation_costs(poses: np.ndarray, obs: FrameObservations, grid: FeatureGrid,
                      prm: ModelParams, camera: tuple[float, float, float],
                      extra_angle_std: float = 0.0) -> np.ndarray:
    """(N, P + S) squared normalised errors of every observation for every pose (N, 3),
    points first, then segments."""
    n = len(poses)
    with_identity = np.zeros((n + 1, 3))
    with_identity[:n] = poses
    th = with_identity[:, 2]
    return pose_costs(with_identity[:, :2].view(complex)[:, 0], unit_complex(th), th, obs, grid, prm,
                      camera, extra_angle_std)[:, :n].T


def unit_complex(th: np.ndarray) -> np.ndarray:
    """exp(i theta) as cos + i sin: two real ufuncs (no float-to-complex cast)."""
    out = np.empty(len(th), complex)
    np.cos(th, out=out.real)
    np.sin(th, out=out.imag)
    return out


def pose_costs(pos: np.ndarray, rot: np.ndarray, th: np.ndarray, obs: FrameObservations,
               grid: FeatureGrid, prm: ModelParams, camera: tuple[float, float, float],
               extra_angle_std: float = 0.0) -> np.ndarray:
    """observation_costs transposed, (P + S, N), for poses given as pos = x + iy (N,),
    rot = exp(i theta) (N,) and theta (N,), whose last is the identity (0, 0, 0): its
    column carries the observations themselves (their distance and depression angle from
    the camera, computed with the rest), its costs are not meaningful. Ground points as
    complex numbers: a pose's rotation is one multiplication. Issue 5: the particles along the last axis, so that
    every numpy call runs one long inner loop per feature (a frame's few features along
    it would cost a loop start per particle), and a fixed number of calls per frame: one
    grid lookup for points and segments, one arctan2 for both angles."""
    cx, cy, h = camera
    n_p, n_s = len(obs.points), len(obs.segments)
    k = n_p + 2 * n_s
    ground = obs.ground
    f = ground * rot
    f += pos                                           # (S + P + 2S, N) team frame
    # the grid cells of the midpoints and the points: (x, y) - origin in cells, clipped,
    # as the flat index into the table of each one's kind
    cell = f[:n_s + n_p] - complex(grid.x0, grid.y0)
    xy = cell.view(float)                              # (S + P, 2N): x, y, x, y ...
    xy *= 1.0 / grid.cell
    ci = xy.astype(np.intp)
    np.maximum(ci, 0, out=ci)
    col, row = ci[:, 0::2], ci[:, 1::2]
    np.minimum(col, grid.shape[1] - 1, out=col)
    np.minimum(row, grid.shape[0] - 1, out=row)
    flat = row * grid.shape[1]
    flat += col
    flat += obs.look_offset
    near = grid.nearest_flat.take(flat)                # (S + P, N)
    q = np.empty((k, len(pos)), complex)               # the map point each is compared with
    if n_p:
        grid.points_complex.take(near[n_s:], out=q[:n_p])
    if n_s:
        # both end points against the line nearest to the midpoint, each against its
        # closest point on it
        line = near[:n_s]
        a = grid.line_start_complex.take(line)         # (S, N) for (2, S, N) ends
        t = f[n_s + n_p:].reshape(2, n_s, -1) - a
        t *= grid.line_conj_over_len2.take(line)
        t_real = t.real                                # t stays complex (imaginary part 0):
        np.minimum(t_real, 1.0, out=t_real)            # no float-to-complex cast below
        np.maximum(t_real, 0.0, out=t_real)
        t.imag = 0.0
        q_seg = q[n_p:].reshape(2, n_s, -1)
        np.multiply(t, grid.line_vector_complex.take(line), out=q_seg)
        q_seg += a
    q[:, -1:] = ground[n_s:]                           # the identity's column: the observations
    q -= pos
    q *= rot.conj()
    q -= complex(cx, cy)                               # robot frame, from the camera
    # one arctan2 for both angles: the map point's depression angle atan(h / d_p) and its
    # bearing seen along the observed one (the angle of q * conj(v), v = q[:, -1])
    z = np.empty((2, k, len(pos)), complex)
    z_psi, z_b = z
    d_p = z_psi.real
    np.abs(q, out=d_p)
    d_o = d_p[:, -1:]                                  # (K, 1) the observations' distances
    np.maximum(d_o, 1e-6, out=d_o)
    z_psi.imag = h
    np.multiply(q, q[:, -1:].conj(), out=z_b)
    ang = np.arctan2(z.imag, z.real)
    a_psi = ang[0]
    a_psi -= a_psi[:, -1:]                             # depression: minus the seen one's
    # 1 / sigma of the depression angle and of the bearing, of each observation (K, 1):
    # angle_std + obs_std_base h / (d^2 + h^2) and angle_std + obs_std_base / d
    a_std = prm.angle_std + extra_angle_std
    inv = np.empty((2, k, 1))
    np.multiply(d_o, d_o, out=inv[0])
    inv[0] += h * h
    np.divide(prm.obs_std_base * h, inv[0], out=inv[0])
    np.divide(prm.obs_std_base, d_o, out=inv[1])
    inv += a_std
    np.divide(1.0, inv, out=inv)
    if n_s:
        inv[:, n_p:] *= math.sqrt(0.5)                 # a segment's two ends average
    ang *= inv
    ang *= ang
    cost = a_psi
    cost += ang[1]
    known = obs.oriented
    if len(known):
        plus_half, period, half, inv_std = obs.oriented_terms
        # seen minus map direction (team frame), wrapped to +-half the kind's period
        err = plus_half + th
        err -= grid.point_angle.take(near[known + n_s])
        np.remainder(err, period, out=err)
        err -= half
        err *= inv_std
        err *= err
        # truncated: a corner whose direction came out wrong (far, blurred, half
        # occluded) still counts by its position
        np.minimum(err, prm.orientation_cost_cap, out=err)
        cost[known] += err
    if not n_s:
        return cost
    cost[n_p:n_p + n_s] += cost[n_p + n_s:]            # a segment: its two ends' mean (halved above)
    return cost[:n_p + n_s]
