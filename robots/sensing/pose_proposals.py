"""Poses that explain a camera frame's observations, for the localisation's new particles
(augmented MCL, robots/sensing/localisation.py): from pairs of point features matched to
pairs of map features of the same kinds and spacing, from each corner whose direction is
known matched to each map corner of its kind, else from one point feature and a random
heading. Candidates are drawn by weight: rarely at the mirror of the side belief, and,
with a team ball, where the robot's own ball lands near it."""
from __future__ import annotations

import math

import numpy as np

from field.frames import wrap_angle
from robots.sensing.feature_grid import FeatureGrid
from robots.sensing.feature_likelihood import unit_complex
from robots.sensing.field_features import ANGLE_PERIOD, FieldFeatures
from robots.sensing.side_anchor import SideAnchor, mirror_closeness


def proposals(obs, k: int, rng: np.random.Generator, features: FieldFeatures, grid: FeatureGrid, params,
              anchor: SideAnchor | None, ball_now, own_half_only: bool) -> np.ndarray:
    """Up to k poses (team frame) for the frame's observations `obs`
    (robots.sensing.feature_likelihood.FrameObservations) on the pitch (within the
    params' field margin; in the own half when `own_half_only`). params: the
    LocalisationParams; ball_now: ((own ball, robot frame), (team ball, its variance)) or
    None."""
    points = obs.points
    pts = [(kind, points[i], obs.orientation_list[i]) for i, kind in enumerate(obs.kinds)]
    if not pts:
        return np.zeros((0, 3))
    cands = []
    for i in range(len(pts)):
        for j in range(i + 1, len(pts)):
            (k1, o1, _), (k2, o2, _) = pts[i], pts[j]
            do = o2 - o1
            sep = float(np.hypot(*do))
            if sep < 0.3:
                continue
            for m1 in grid.landmarks(k1):
                for m2 in grid.landmarks(k2):
                    dm = m2 - m1
                    if abs(float(np.hypot(*dm)) - sep) > params.pair_distance_tolerance:
                        continue
                    th = math.atan2(dm[1], dm[0]) - math.atan2(do[1], do[0])
                    c, s = math.cos(th), math.sin(th)
                    pos = m1 - np.array([c * o1[0] - s * o1[1], s * o1[0] + c * o1[1]])
                    cands.append((pos[0], pos[1], th))
    for kind, o, phi in pts:
        if not math.isfinite(phi):
            continue
        period = ANGLE_PERIOD[kind]
        for m, ang in zip(features.points[kind], features.point_angles[kind]):
            for turn in np.arange(0.0, 2 * math.pi - 1e-9, period):
                th = ang + turn - phi
                c, s = math.cos(th), math.sin(th)
                cands.append((m[0] - (c * o[0] - s * o[1]), m[1] - (s * o[0] + c * o[1]), th))
    if cands:
        pool = np.array(cands)
        noise_scale = np.array([0.1, 0.1, 0.05])
    else:
        pool = np.zeros((4 * k, 3))
        for r in range(len(pool)):
            kind, o, _ = pts[int(rng.integers(0, len(pts)))]
            marks = grid.landmarks(kind)
            m = marks[rng.integers(0, len(marks))]
            th = rng.uniform(-np.pi, np.pi)
            c, s = math.cos(th), math.sin(th)
            pool[r] = (m[0] - (c * o[0] - s * o[1]), m[1] - (s * o[0] + c * o[1]), th)
        noise_scale = np.array([0.05, 0.05, 0.02])
    base = pool[rng.choice(len(pool), k, p=proposal_weights(pool, params, anchor, ball_now))]
    noise = rng.normal(0, 1, (k, 3)) * noise_scale
    out = base + noise
    out[:, 2] = wrap_angle(out[:, 2])
    hl, hw, mg = features.half_length, features.half_width, params.field_margin
    keep = (np.abs(out[:, 0]) < hl + mg) & (np.abs(out[:, 1]) < hw + mg)
    if own_half_only:
        keep &= out[:, 0] < 0.0
    return out[keep]


def proposal_weights(pool: np.ndarray, params, anchor: SideAnchor | None, ball_now) -> np.ndarray:
    """Sampling weights of candidate poses. The pitch is point-symmetric, so every pair of
    features matches the true pose and its mirror (-x, -y, theta + pi) equally; a robot
    that just lost track is almost never at the mirror of where it last was sure, so
    candidates there are rare (a kidnapped robot anywhere else recovers)."""
    poses = np.ascontiguousarray(pool)
    rot = unit_complex(poses[:, 2]) if anchor is not None else None
    w = 1.0 - (1.0 - params.mirror_floor) * mirror_closeness(anchor, poses, rot)
    if ball_now is not None:
        # The team ball tells a candidate from its mirror: the own ball, placed through
        # the candidate, must land near it.
        (bx, by), ((tx, ty), s2) = ball_now
        c, s = np.cos(pool[:, 2]), np.sin(pool[:, 2])
        qx = pool[:, 0] + c * bx - s * by
        qy = pool[:, 1] + s * bx + c * by
        w = w * (params.team_ball_floor + np.exp(-((qx - tx) ** 2 + (qy - ty) ** 2) / (2 * s2)))
    return w / w.sum()
