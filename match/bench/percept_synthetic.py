"""Synthetic ground percepts from the field map for a robot at a known pose, for tests
and the bench of the localisation without a world: what a camera with the Nao's
horizontal field of view would see, as robot-relative ground positions with noise."""
from __future__ import annotations

import math

import numpy as np

from robots.nao.kinematics import CAMERA_FOV
from robots.sensing.field_features import FieldFeatures
from robots.sensing.projection import GroundPercepts, LineObservation, PostObservation

ARM = 0.25   # m, a corner's second point along its direction (the cameras' ORIENTATION_ARM)


def _rel(p, pose):
    dx, dy = p[0] - pose[0], p[1] - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return np.array([c * dx + s * dy, -s * dx + c * dy])


def visible_ground_percepts(features: FieldFeatures, pose_team: tuple[float, float, float],
                            head_yaw: float, rng: np.random.Generator,
                            max_range: float = 5.0, min_range: float = 0.3,
                            std_base: float = 0.03, std_per_metre: float = 0.05,
                            detect_prob: float = 0.9,
                            fov: float = CAMERA_FOV[0],
                            corner_directions: bool = False,
                            range_scale: float = 1.0, bearing_offset: float = 0.0) -> GroundPercepts:
    """corner_directions: L/T/X carry a second point 0.25 m along their direction and its
    orientation (as the cameras report them; X with a random sense), else point2 None and NaN.
    range_scale, bearing_offset: a systematic projection error (a wrong torso tilt or
    camera pose), applied to every seen point before the noise."""
    def visible(rel):
        d = float(np.hypot(*rel))
        ang = math.atan2(rel[1], rel[0]) - head_yaw
        ang = (ang + math.pi) % (2 * math.pi) - math.pi
        return min_range < d < max_range and abs(ang) < fov / 2

    c_b, s_b = math.cos(bearing_offset), math.sin(bearing_offset)

    def noisy(rel):
        rel = range_scale * np.array([c_b * rel[0] - s_b * rel[1], s_b * rel[0] + c_b * rel[1]])
        return rel + rng.normal(0, std_base + std_per_metre * float(np.hypot(*rel)), 2)

    out = GroundPercepts()
    for post in features.posts:
        rel = _rel(post, pose_team)
        if visible(rel) and rng.random() < detect_prob:
            out.posts.append(PostObservation(tuple(noisy(rel)), -1))
    for kind, pts in features.points.items():
        angles = features.point_angles.get(kind)
        for i, p in enumerate(pts):
            rel = _rel(p, pose_team)
            if visible(rel) and rng.random() < detect_prob:
                seen = noisy(rel)
                if corner_directions and angles is not None:
                    a = angles[i] - pose_team[2] + (math.pi * rng.integers(0, 2) if kind == "X" else 0.0)
                    # the arm as the camera sees it: the same systematic error, its own noise
                    arm = range_scale * ARM * np.array([math.cos(a + bearing_offset), math.sin(a + bearing_offset)])
                    second = seen + arm + rng.normal(0, std_base, 2)
                    phi = math.atan2(second[1] - seen[1], second[0] - seen[0])
                    out.lines.append(LineObservation(kind, tuple(seen), tuple(second), phi))
                else:
                    out.lines.append(LineObservation(kind, tuple(seen), None, math.nan))
    c, s = math.cos(pose_team[2]), math.sin(pose_team[2])
    for a, b in features.segments:
        ts = np.linspace(0.0, 1.0, max(2, int(np.hypot(*(b - a)) / 0.05)))
        pts = a[None] + ts[:, None] * (b - a)[None]
        dx, dy = pts[:, 0] - pose_team[0], pts[:, 1] - pose_team[1]
        rx, ry = c * dx + s * dy, -s * dx + c * dy
        d = np.hypot(rx, ry)
        ang = (np.arctan2(ry, rx) - head_yaw + math.pi) % (2 * math.pi) - math.pi
        idx = np.nonzero((d > min_range) & (d < max_range) & (np.abs(ang) < fov / 2))[0]
        if len(idx) < 2:
            continue
        p1 = np.array([rx[idx[0]], ry[idx[0]]])
        p2 = np.array([rx[idx[-1]], ry[idx[-1]]])
        if np.hypot(*(p2 - p1)) > 0.3 and rng.random() < detect_prob:
            out.lines.append(LineObservation("segment", tuple(noisy(p1)), tuple(noisy(p2)), 0.0))
    return out
