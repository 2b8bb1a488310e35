"""The localisation's side belief: the pitch is point-symmetric, so a pose and its mirror
(-x, -y, theta + pi) explain the same features. The anchor is the last sure pose, carried
along by odometry, with a region (its sigmas) that grows with the distance walked; poses
are judged by how close they are to it and to its mirror (robots/sensing/localisation.py).

Poses as numpy arrays: (N, 3) C-contiguous rows (x, y, theta), or their x + iy and
exp(i theta) as complex arrays (robots.sensing.feature_likelihood.unit_complex)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from field.frames import wrap_angle


@dataclass
class SideAnchor:
    """The side belief: the last sure pose, moved by odometry, and its region's sigmas."""
    pose: tuple[float, float, float]
    std_xy: float
    std_theta: float

    @property
    def mirror(self) -> tuple[float, float, float]:
        """The anchor's mirror pose (its angle not wrapped: it only enters cos and sin)."""
        ax, ay, at = self.pose
        return (-ax, -ay, at + math.pi)


def pose_xy(poses: np.ndarray) -> np.ndarray:
    """(N,) x + iy of C-contiguous (N, 3) poses, a view (writes move the poses)."""
    return poses[:, :2].view(complex)[:, 0]


def mirror_poses(poses: np.ndarray) -> np.ndarray:
    """(N, 3) the mirror images (-x, -y, theta + pi) of (N, 3) poses."""
    out = poses.copy()
    out[:, :2] *= -1.0
    out[:, 2] = wrap_angle(out[:, 2] + np.pi)
    return out


def scaled_distance2(xy: np.ndarray, rot: np.ndarray, centre, a: SideAnchor) -> np.ndarray:
    """std_xy^2 (d^2 - k) of poses (x + iy and exp(i theta)) against a centre pose,
    where d^2 = |xy - c|^2 / std_xy^2 + k (1 - cos(theta - ct)), k = 2 / std_theta^2, is
    the distance in the anchor's sigmas (2 (1 - cos) for the squared angle: no wrap,
    the same near 0). Scaled, it is one call shorter: cos(theta - ct) is
    Re(exp(i theta) exp(-i ct)), times -k std_xy^2 in the same product."""
    cx, cy, ct = centre
    d2 = np.abs(xy - complex(cx, cy))
    d2 *= d2
    ks2 = 2.0 * a.std_xy ** 2 / a.std_theta ** 2
    d2 += (rot * complex(-ks2 * math.cos(ct), ks2 * math.sin(ct))).real
    return d2


def closeness(xy: np.ndarray, rot: np.ndarray, centre, a: SideAnchor) -> np.ndarray:
    """exp(-d^2/2) of poses against a centre pose, in the anchor's sigmas."""
    d2 = scaled_distance2(xy, rot, centre, a)
    d2 *= -0.5 / a.std_xy ** 2
    d2 -= 1.0 / a.std_theta ** 2                   # - k / 2
    return np.exp(d2, out=d2)


def mirror_closeness(a: SideAnchor | None, poses: np.ndarray, rot: np.ndarray) -> np.ndarray:
    """How close poses (C-contiguous (N, 3), rot their exp(i theta)) are to the mirror of
    the anchor; 0 without one."""
    if a is None:
        return np.zeros(len(poses))
    return closeness(pose_xy(poses), rot, a.mirror, a)


def sure_pose_moves_anchor(a: SideAnchor, pose, gate: float, released: bool) -> bool:
    """Whether a sure pose replaces the anchor: when it lies in the anchor's region (within
    `gate` sigmas), or, `released` (confirmed for the own-half release count of frames),
    when it lies near neither the anchor nor its mirror (a kidnap, a long unsure walk). A
    sure pose at the anchor's mirror (a flip) never carries the side belief with it."""
    ax, ay, at = a.pose
    gate2 = gate ** 2

    def d2(cx, cy, ct):   # the distance of scaled_distance2, in scalars: once per frame
        return (((pose[0] - cx) ** 2 + (pose[1] - cy) ** 2) / a.std_xy ** 2
                + 2.0 * (1.0 - math.cos(pose[2] - ct)) / a.std_theta ** 2)
    return d2(ax, ay, at) < gate2 or (d2(-ax, -ay, at + math.pi) > gate2 and released)
