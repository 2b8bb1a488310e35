"""Ball filter with a stationary and a moving mode (the seed's ball filter [6], used by
the goalie's ballMoving test in 5.4), robust to false positives and to the spike a
stand-to-squat transition puts into the ball's apparent position (seed 5.10: DiveCentre
false positives).

State (x, y, vx, vy) in the odometry frame (robots.sensing.odometry_frame), output in the
robot frame. Stationary mode: velocity held at 0, position a slow random walk. Moving mode:
constant velocity with the carpet's rolling deceleration. The filter switches to moving
only when the recent observations are explained by a straight-line motion (a linear fit
with small residuals and a speed well above its own uncertainty) on several consecutive
camera frames with a consistent direction: a jump-and-return spike reverses, so it does
not make the ball "move". Observations outside a Mahalanobis gate are held as
candidates; a cluster of consistent candidates re-initialises the track (the ball was
moved while unseen), single ones are false positives and are dropped.

Negative information (`missed_in_view`): the sensing pipeline reports each camera frame
on which the track's position lay well inside a camera's view, near enough to be seen
almost surely, and no ball was accepted; after `view_miss_frames` such frames in a row
the track is dropped. At close range the bottom camera's footprint on the ground is a
fraction of a square metre, so the rare false positives (world: 0.5 % of images) fall
near each other and near an old track: two of them made a ghost ball 0.44 m from the
real one at a goalie's feet, the head then centred the ghost, never saw the real ball
beside it, and further false positives kept the ghost alive (goalie_physics scenario
`still_ball_in_goal_area_cleared`, seed 1).
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import msgspec
import numpy as np

from robots.sensing.odometry_frame import OdometryFrame
from robots.sensing.projection import BallObservation

BALL_LOST_AFTER = 1.0  # s; seed 5.x: ball information kept for 30 cycles at 30 fps
_EYE2 = np.eye(2)
_EYE4 = np.eye(4)


def _norm(v: np.ndarray) -> float:
    """np.linalg.norm of a contiguous 1-D float vector, without its wrapper (the same dot
    product and square root, so the same value): the filter takes a few a frame."""
    return math.sqrt(v.dot(v))


def _near(a: tuple[float, float], bx: float, by: float, radius: float) -> bool:
    """|a - b| < radius, in scalars: only compared, never used in the filter's maths (the
    distance may differ from _norm's in the last bit, which no comparison meets in practice)."""
    dx, dy = a[0] - bx, a[1] - by
    return math.sqrt(dx * dx + dy * dy) < radius


# Every matrix the filter inverts or decomposes is a 2 x 2 covariance (positive definite
# by construction, so never singular): closed forms, in place of numpy.linalg's wrappers,
# whose checks cost several times the 2 x 2 arithmetic itself.

def _solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a^-1 b for a 2 x 2 matrix a and b a 2-vector or a 2 x k matrix (Cramer's rule)."""
    (a00, a01), (a10, a11) = a.tolist()
    det = a00 * a11 - a01 * a10
    return np.array([(a11 * b[0] - a01 * b[1]) / det, (a00 * b[1] - a10 * b[0]) / det])


def _inv(a: np.ndarray) -> np.ndarray:
    """The inverse of a 2 x 2 matrix (its adjugate over its determinant)."""
    (a00, a01), (a10, a11) = a.tolist()
    det = a00 * a11 - a01 * a10
    return np.array([[a11 / det, -a01 / det], [-a10 / det, a00 / det]])


def _largest_eigenvalue(sym: np.ndarray) -> float:
    """The larger eigenvalue of a symmetric 2 x 2 matrix (read from its lower triangle):
    mean of the diagonal plus the radius sqrt(((a - c) / 2)^2 + b^2)."""
    a, b, c = float(sym[0, 0]), float(sym[1, 0]), float(sym[1, 1])
    return (a + c) / 2.0 + math.hypot((a - c) / 2.0, b)


@dataclass(frozen=True)
class BallFilterParams:
    obs_std_base: float = 0.03          # m, observation noise at 0 m
    angle_std: float = 0.01             # rad, camera angle + torso tilt error: a ground point
    camera_height: float = 0.5          # m   moves d^2/h * angle along the ray, d * angle across
    stationary_drift_std: float = 0.05  # m/sqrt(s), random walk of a resting ball
    moving_accel_std: float = 1.0       # m/s^2, unmodelled acceleration of a rolling ball
    deceleration: float = 0.4           # m/s^2, rolling deceleration (world default)
    gate_chi2: float = 13.8             # 2 dof, 99.9 %
    candidate_window: float = 0.5       # s
    candidate_hits: int = 3             # consistent gated-out hits that re-initialise
    candidate_radius: float = 0.3       # m
    fit_window: float = 0.5             # s of observations for the moving test
    fit_min_obs: int = 6
    fit_radius: float = 2.0             # m, observations farther from the track are ignored
    moving_speed: float = 0.3           # m/s, slower fits are stationary
    stop_speed: float = 0.1             # m/s, moving mode ends below this
    speed_significance: float = 3.0     # fitted speed must exceed this many of its sigmas
    line_accept_chi2: float = 2.5       # per-dof chi2 below which a line is accepted
    direction_consistency: float = 0.8  # cos of the angle between consecutive votes' velocities
    moving_confirm_frames: int = 4      # consecutive camera frames of evidence
    unstable_std_factor: float = 3.0    # observation noise while the camera is unstable
    confirm_hits: int = 2               # hits before a new track is valid
    view_miss_frames: int = 10          # camera frames in view but unseen, in a row, that drop the track
    lost_after: float = BALL_LOST_AFTER


# A frozen Struct, not a frozen dataclass: made every camera frame, and built
# several times faster (no object.__setattr__ per field).
class BallEstimate(msgspec.Struct, frozen=True):
    valid: bool                          # a confirmed track exists
    seen_recently: bool                  # seen within lost_after
    ball_rel: tuple[float, float]        # m, robot frame
    velocity_rel: tuple[float, float]    # m/s, robot frame (ground velocity, not relative)
    ball_moving: bool
    uncertainty: float                   # m, 1-sigma along the worst axis
    covariance_rel: tuple[tuple[float, float], tuple[float, float]]
    age: float                           # s since last accepted observation


class BallFilter:
    def __init__(self, params: BallFilterParams = BallFilterParams()) -> None:
        self.params = params
        self.odom = OdometryFrame()
        self.time = 0.0
        self.x = np.zeros(4)
        self.P = np.eye(4)
        self.moving = False
        self.hits = 0
        self.last_seen = -math.inf
        self._initialised = False
        self._candidates: deque = deque()   # (time, position odom (x, y))
        self._recent: deque = deque()       # (time, position odom (x, y), std)
        self._moving_votes = 0
        self._last_vote_velocity: np.ndarray | None = None
        self._extra_angle_std = 0.0
        self._view_misses = 0

    def missed_in_view(self) -> bool:
        """The track lay in view on this camera frame and no ball was accepted. Returns
        True when that has now happened `view_miss_frames` times in a row and the track is
        dropped (the next observation starts a new one)."""
        if not self._initialised:
            return False
        self._view_misses += 1
        if self._view_misses < self.params.view_miss_frames:
            return False
        self._initialised = False
        self.hits = 0
        self.moving = False
        self._view_misses = 0
        self._moving_votes = 0
        self._last_vote_velocity = None
        self._candidates.clear()
        return True

    def _observation(self, rel, rot: np.ndarray, origin: tuple[float, float], inflate: float
                     ) -> tuple[tuple[float, float], np.ndarray, float]:
        """A ball seen at rel in the odometry frame (rot, origin: the frame's rotation and
        origin): its position, 2x2 covariance and 1-sigma (sqrt of half the trace)."""
        p = self.params
        rx, ry = float(rel[0]), float(rel[1])
        d = max(float(np.hypot(rx, ry)), 1e-6)
        a = p.angle_std + self._extra_angle_std
        sr = p.obs_std_base + a * d * d / p.camera_height
        st = p.obs_std_base + a * d
        # rot @ rel (OdometryFrame.to_odom, + origin) and rot @ (rel / d) (the direction) in
        # one stacked product: numpy computes each the same way as the single one
        (zx, zy), (u0, u1) = np.matmul(rot, np.array([[rx, ry], [rx / d, ry / d]])[:, :, None])[:, :, 0].tolist()
        z = (zx + origin[0], zy + origin[1])
        # inflate^2 (sr^2 u u' + st^2 v v') with v = (-u1, u0), element by element as
        # numpy would compute it (each entry is the same products and sum)
        f2, ss, tt = inflate ** 2, sr * sr, st * st
        c00 = f2 * (ss * (u0 * u0) + tt * (u1 * u1))
        c01 = f2 * (ss * (u0 * u1) + tt * (-u1 * u0))
        c11 = f2 * (ss * (u1 * u1) + tt * (u0 * u0))
        return z, np.array([[c00, c01], [c01, c11]]), math.sqrt((c00 + c11) / 2.0)

    def _predict(self, dt: float) -> None:
        p = self.params
        if self.moving:
            v = self.x[2:]
            speed = _norm(v)
            if speed > 1e-9:
                dec = min(p.deceleration * dt, speed)
                # Move with the mean speed over the step, then slow down.
                self.x[:2] += v * dt * (1.0 - dec / (2.0 * speed))
                self.x[2:] = v * (1.0 - dec / speed)
            F = np.array([[1.0, 0.0, dt, 0.0], [0.0, 1.0, 0.0, dt], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
            q = p.moving_accel_std ** 2
            q4, q3, q2 = q * dt ** 4 / 4, q * dt ** 3 / 2, q * dt ** 2
            Q = np.array([[q4, 0.0, q3, 0.0], [0.0, q4, 0.0, q3], [q3, 0.0, q2, 0.0], [0.0, q3, 0.0, q2]])
            self.P = F @ self.P @ F.T + Q
            if _norm(self.x[2:]) < p.stop_speed:
                self._set_stationary()
        else:
            self.P[:2, :2] += _EYE2 * (p.stationary_drift_std ** 2 * dt)

    def _set_stationary(self) -> None:
        self.moving = False
        self.x[2:] = 0.0
        self.P[2:, :] = 0.0
        self.P[:, 2:] = 0.0
        self.P[2:, 2:] = _EYE2 * 1e-6

    def _init_track(self, pos: tuple[float, float], cov: np.ndarray) -> None:
        self.x = np.array([pos[0], pos[1], 0.0, 0.0])
        self.P = np.diag([1.0, 1.0, 1e-6, 1e-6])
        self.P[:2, :2] = cov
        self.moving = False
        self._initialised = True
        self.hits = 1
        self._view_misses = 0
        self._moving_votes = 0
        px, py = pos
        self._recent = deque(r for r in self._recent if _near(r[1], px, py, self.params.fit_radius))

    def _nis(self, z: tuple[float, float], cov: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
        """The observation's normalised innovation squared, its innovation covariance S
        and its innovation r = z - x[:2]."""
        S = self.P[:2, :2] + cov
        x0, x1 = self.x[:2].tolist()
        r = np.array([z[0] - x0, z[1] - x1])
        return float(r @ _solve(S, r)), S, r

    def _update(self, r: np.ndarray, S: np.ndarray) -> None:
        """r, S: the innovation and its covariance (from _nis, with the same x and P)."""
        # H = [I 0] (position observed) written out: H P H' = P[:2, :2], P H' = P[:, :2],
        # H x = x[:2] and K H = [K 0] select exactly what the products would give.
        K = self.P[:, :2].copy() @ _inv(S)
        self.x = self.x + K @ r
        I_KH = _EYE4.copy()   # I - [K 0]
        I_KH[:, :2] -= K
        self.P = I_KH @ self.P
        if not self.moving:
            self.x[2:] = 0.0

    def _moving_evidence(self) -> tuple[bool, np.ndarray | None, np.ndarray | None]:
        """Is the recent track a line with a significant speed? Returns (evidence, pos, vel)."""
        p = self.params
        x0, x1 = float(self.x[0]), float(self.x[1])
        pts = [r for r in self._recent if _near(r[1], x0, x1, p.fit_radius)]
        if len(pts) < p.fit_min_obs:
            return False, None, None
        t = np.array([r[0] for r in pts]) - self.time
        z = np.array([r[1] for r in pts])
        w = 1.0 / np.array([r[2] for r in pts]) ** 2
        n = len(pts)
        A = np.empty((n, 2))            # columns 1, t (np.stack's values, without its wrapper)
        A[:, 0] = 1.0
        A[:, 1] = t
        Aw = A * w[:, None]
        normal = A.T @ Aw
        coef = _solve(normal, Aw.T @ z)   # rows: position now, velocity
        resid = z - A @ coef
        chi_line = float((w * (resid ** 2).sum(1)).sum()) / max(2 * n - 4, 1)
        speed = _norm(coef[1])
        speed_std = math.sqrt(float(_inv(normal)[1, 1]))
        evidence = (speed > p.moving_speed and speed > p.speed_significance * speed_std
                    and chi_line < p.line_accept_chi2)
        if evidence and self._last_vote_velocity is not None:
            # A spike reverses; a rolling ball keeps its direction.
            prev = self._last_vote_velocity
            evidence = float(prev @ coef[1]) > p.direction_consistency * _norm(prev) * speed
        self._last_vote_velocity = coef[1] if evidence else None
        return evidence, coef[0], coef[1]

    def step(self, observations: list[BallObservation],
             odometry_delta: tuple[float, float, float], dt: float,
             camera_unstable: bool = False, extra_angle_std: float = 0.0) -> BallEstimate:
        """camera_unstable: the camera pose is changing fast (a keyframe transition such as
        stand-to-squat, or a high torso rate): the kinematic chain's lag then moves the
        ball's apparent position. Observations are down-weighted and cannot vote for moving.
        extra_angle_std: rad of angle error on top of angle_std (motion blur)."""
        p = self.params
        self._extra_angle_std = extra_angle_std
        self.time += dt
        self.odom.apply(odometry_delta)
        if self._initialised:
            self._predict(dt)
        while self._recent and self._recent[0][0] < self.time - p.fit_window:
            self._recent.popleft()
        while self._candidates and self._candidates[0][0] < self.time - p.candidate_window:
            self._candidates.popleft()
        inflate = p.unstable_std_factor if camera_unstable else 1.0
        if observations:
            # the odometry frame's rotation and origin once for all observations
            rot, origin = self.odom.rotation(), (self.odom.x, self.odom.y)
            obs = [self._observation(o.ball_rel, rot, origin, inflate) for o in observations]
            if not self._initialised:
                z, cov, std = obs[0]
                self._init_track(z, cov)
                self.last_seen = self.time
                self._recent.append((self.time, z, std))
            else:
                gated = [self._nis(z, cov) for z, cov, _ in obs]
                best = 0 if len(gated) == 1 else int(np.argmin([g[0] for g in gated]))
                z, cov, std = obs[best]
                nis, S, r = gated[best]
                zx, zy = z
                if not camera_unstable:
                    self._recent.append((self.time, z, std))
                if nis < p.gate_chi2:
                    self._update(r, S)
                    self.hits += 1
                    self.last_seen = self.time
                    self._view_misses = 0
                else:
                    self._candidates.append((self.time, z))
                    radius = max(p.candidate_radius, 2.0 * std)
                    close = [c for c in self._candidates if _near(c[1], zx, zy, radius)]
                    if len(close) >= p.candidate_hits:
                        self._init_track(z, cov)
                        self.last_seen = self.time
                        self._candidates.clear()
            evidence, pos, vel = self._moving_evidence()
            self._moving_votes = self._moving_votes + 1 if evidence and not camera_unstable else 0
            if not self.moving and self._moving_votes >= p.moving_confirm_frames:
                self.moving = True
                self.x = np.array([pos[0], pos[1], vel[0], vel[1]])
                self.P = np.diag([0.05 ** 2, 0.05 ** 2, 0.2 ** 2, 0.2 ** 2])
        return self.estimate()

    def estimate(self) -> BallEstimate:
        p = self.params
        age = self.time - self.last_seen
        rot = self.odom.rotation()   # once, for what to_rel and vector_to_rel compute
        rot_t = rot.T
        # to_rel of the position and vector_to_rel of the velocity as one stacked product
        # (numpy computes each the same way as one rot_t @ vector; x - 0.0 is x)
        offsets = self.x.reshape(2, 2) - np.array([[self.odom.x, self.odom.y], [0.0, 0.0]])
        (rx, ry), (vx, vy) = np.matmul(rot_t, offsets[:, :, None])[:, :, 0].tolist()
        cov = rot_t @ self.P[:2, :2] @ rot
        unc = math.sqrt(max(_largest_eigenvalue(cov), 0.0)) if self._initialised else math.inf
        (c00, c01), (c10, c11) = cov.tolist()
        return BallEstimate(
            valid=self._initialised and self.hits >= p.confirm_hits,
            seen_recently=self._initialised and age < p.lost_after,
            ball_rel=(rx, ry),
            velocity_rel=(vx, vy),
            ball_moving=self.moving,
            uncertainty=unc,
            covariance_rel=((c00, c01), (c10, c11)),
            age=age if self._initialised else math.inf,
        )
