"""Self-localisation: a particle filter in the team frame (own goal at -x) on goal posts,
line segments, L/T/X intersections (with their direction when the camera gives it), the
centre circle and the penalty marks, with walk odometry.

- Measurement model (robots/sensing/feature_likelihood.py): each feature is compared in
  the camera's own terms, bearing and depression angle, against its map feature found in
  a lookup grid, all particles and features in one numpy pass. The features of one image
  share its camera-pose error, so an image counts as sqrt(n) of its n features.
- Cost: 300 particles while lost or after a reset, `particles_tracking` (100)
  once the pose is confirmed and tight; odometry is applied once per camera frame (its
  noise summed as per tick); resampling only when the effective sample size drops.
- Symmetry: the pitch is point-symmetric, so features alone leave two mirrored clusters
  that no camera frame tells apart. What does: the GameController's side information
  (start of the game and penalty return: the robot is in its own half), the team ball
  (a robot that sees the ball weights its particles by how well its own ball, placed
  through them, lands on the team ball), and continuity: the side belief (`anchor`), the
  last sure pose carried along by odometry with a region growing with the distance walked.
  It moves only with sure poses near it, never with one at its mirror
  (robots/sensing/side_anchor.py). Without a team ball, particles (and new candidates)
  closer to the anchor's mirror than to the anchor are replaced by their mirror image,
  which explains the same features: a mirror hypothesis cannot grow, however the
  particles were drawn.
- Kidnapping and recovery (augmented MCL): when the estimate stops explaining what is
  seen for a while (the slow quality), particles are injected from the current
  observations (robots/sensing/pose_proposals.py: two matched point features give a
  pose; a corner with its direction gives one per map corner of its kind; one feature
  gives a pose for a random heading).
- is_lost: the share of observed features the estimate explains (smoothed), the spread,
  the main cluster's weight, and a jumped estimate not yet confirmed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from field.frames import wrap_angle
from field.presets import FieldDims
from robots.sensing.feature_grid import FeatureGrid, feature_grid
from robots.sensing.feature_likelihood import ModelParams, frame_observations, pose_costs, unit_complex
from robots.sensing.field_features import FieldFeatures, field_features
from robots.sensing.pose_proposals import proposals
from robots.sensing.projection import GroundPercepts
from robots.sensing.side_anchor import (SideAnchor, mirror_closeness, mirror_poses, pose_xy, scaled_distance2,
                                        sure_pose_moves_anchor)


@dataclass(frozen=True)
class LocalisationParams:
    particles: int = 300                # while lost, after a reset
    particles_tracking: int = 100       # once confirmed and tight
    tracking_std_xy: float = 0.25       # m: tight enough to track with fewer particles
    odom_trans_noise: float = 0.10      # 1-sigma, fraction of the distance walked per tick
    odom_rot_noise: float = 0.10        # fraction of the rotation
    # after a fall and get-up (on_fall, moved by the fall odometry): what the gyro's turn and
    # the get-up's bench shift leave unknown. On the bench (match/bench/fall_odometry.py) the
    # turn was a median 4-6 deg off (at most 12), the shift 0.05-0.2 m after falls forward,
    # backward and right, 0.5 m after falls to the left; before the fall odometry the spread
    # was 0.1 m and 0.4 rad round no motion at all
    fall_std_xy: float = 0.15
    fall_std_theta: float = 0.2
    odom_rot_per_metre: float = 0.05    # rad of heading noise per metre walked
    diffusion_xy: float = 0.02          # m per resampling, keeps the cloud alive (no collapse
    diffusion_theta: float = 0.01       # rad per resampling   onto a slightly wrong pose)
    obs_std_base: float = 0.05          # m, feature position noise at 0 m
    angle_std: float = 0.015            # rad, camera-angle error (incl. torso tilt error)
    orientation_angle_std: float = 0.005  # rad, a corner's two points' independent angle error
    orientation_angle_per_metre: float = 0.0015  # ... per m of distance (match/world/cameras.py)
    orientation_floor: float = 0.1      # rad, the corner detector's own direction error
    orientation_cost_cap: float = 4.0   # a wrong direction costs at most 2 sigma
    camera_height: float = 0.5          # m, nominal, when the percepts do not say (camera_rel)
    outlier_floor: float = 0.2          # likelihood floor: false positives, wrong matches
    max_feature_range: float = 7.0      # m, farther projected features are ignored
    team_ball_floor: float = 0.3        # the team ball may be stale or wrong
    team_ball_extra_std: float = 0.3    # m added to the team ball's uncertainty
    alpha_slow: float = 0.02            # augmented MCL averages of the likelihood
    alpha_fast: float = 0.3
    inject_max_fraction: float = 0.25
    inject_ratio: float = 0.7           # inject when the fast average falls below this x the slow one
    switch_ratio: float = 1.5           # another cluster must weigh this x more to take over
    pair_distance_tolerance: float = 0.35  # m, matching two observed features to two map ones
    anchor_std_xy: float = 1.0          # m: the side belief's region around the last sure pose ...
    anchor_std_theta: float = 0.6       # rad
    anchor_growth_per_metre: float = 0.15   # ... growing with the distance walked (m per m) ...
    anchor_theta_per_metre: float = 0.05    # (rad per m)
    anchor_theta_per_rad: float = 0.1       # (rad per rad turned)
    anchor_growth_per_s: float = 0.01       # ... and with time (m and rad per s)
    anchor_max_std_theta: float = 1.6   # rad: beyond, the side is not known any more
    anchor_gate: float = 3.0            # sigmas: a sure pose this near moves the anchor
    mirror_floor: float = 0.002         # relative weight of a candidate right at the mirror
    mirror_weight: float = 0.2          # per image, of a particle right at the mirror
    reflect_closeness: float = 1e-4     # reflect particles at least this close to the mirror (4.3 sigma)
    quality_alpha: float = 0.3          # smoothing of the explained-feature share (is_lost)
    slow_quality_alpha: float = 0.04    # ... and its slow average (injection): ~1 s of frames
    quality_gate: float = 2.5           # sigmas: a feature is explained within this
    lost_quality: float = 0.6
    inject_quality: float = 0.45        # new particles only below this (a dip is not kidnapping)
    lost_share_alpha: float = 0.02      # smoothing of the lost flag: ~1.7 s of frames
    inject_lost_share: float = 0.5      # ... or when lost this much of the time with the slow
                                        # quality under lost_quality (a kidnap whose wrong
                                        # pose explains lines by chance, 0.5-0.6)
    confirm_quality: float = 0.75       # a pose counts as confirmed only this well explained ...
    confirm_cluster_weight: float = 0.6  # ... and this clearly the main cluster
    jump_distance: float = 0.7          # m: an estimate that jumps this far is unconfirmed
    jump_angle: float = 0.7             # rad
    confirm_frames: int = 10            # explained camera frames that confirm a jumped estimate
    own_half_release_frames: int = 90   # frames confirmed (3 s) before the own-half prior ends
    lost_std_xy: float = 0.6            # m
    lost_cluster_weight: float = 0.35   # below: the cloud has several (e.g. mirrored) poses
    cluster_radius: float = 0.6         # m, the estimate's cluster
    cluster_angle: float = 0.6          # rad
    field_margin: float = 0.7           # m, particles live on the carpet

    def __post_init__(self) -> None:
        if not 1 <= self.particles_tracking <= self.particles:
            raise ValueError(f"LocalisationParams.particles_tracking: {self.particles_tracking!r}; "
                             f"allowed: 1 .. particles ({self.particles})")


@dataclass(frozen=True)
class LocalisationEstimate:
    pose_team: tuple[float, float, float]    # team frame (own goal at -x): x, y, theta
    std_xy: float                            # m
    std_theta: float                         # rad
    is_lost: bool
    quality: float                           # share of recent features explained, 0..1
    cluster_weight: float                    # share of the particles in the estimate's cluster


@lru_cache(maxsize=64)
def _root_exponents(m: int) -> np.ndarray:
    """(2, 1): 1 / m and 1 / sqrt(m), the likelihood product's roots per feature and per
    image, in one power call (cached: a frame has at most a few dozen features)."""
    out = np.array([[1.0 / m], [1.0 / math.sqrt(m)]])
    out.flags.writeable = False
    return out


class Localisation:
    def __init__(self, dims: FieldDims, rng: np.random.Generator,
                 params: LocalisationParams = LocalisationParams(),
                 initial_poses: list[tuple[float, float, float]] | None = None) -> None:
        self.params = params
        self.dims = dims
        self.rng = rng
        self.map: FieldFeatures = field_features(dims)
        self.grid: FeatureGrid = feature_grid(dims)
        self._model = ModelParams(params.obs_std_base, params.angle_std, params.orientation_angle_std,
                                  params.orientation_angle_per_metre, params.orientation_floor,
                                  params.orientation_cost_cap, params.max_feature_range)
        n = params.particles
        self._set_particles(np.zeros((n, 3)))
        self.w = np.full(n, 1.0 / n)
        self._w_slow = None
        self._w_fast = None
        self.quality = 0.0
        self.slow_quality = 0.0
        self.lost_share = 0.0
        self._confirmed = 0
        self._own_half_prior = False
        self._anchor: SideAnchor | None = None
        self._extra_angle_std = 0.0
        self._camera = (0.0, 0.0, params.camera_height)
        self._ball_now = None
        self._time = 0.0
        self._last_update = 0.0
        self._clear_odometry()
        if initial_poses:
            self.reset_poses(initial_poses)
        else:
            self.reset_uniform()
        self._estimate = self._compute_estimate()

    # ---- the particles ----------------------------------------------------------------
    def _set_particles(self, poses: np.ndarray) -> None:
        """self.p (n, 3): the first n rows of a buffer whose last row carries the estimate
        through the measurement model (update), with the views of it and the particles'
        exp(i theta) that every camera frame uses, made once here (fewer numpy calls per
        frame). Writes to self.p in place must clear _rot_valid."""
        n = len(poses)
        buf = np.zeros((n + 1, 3))
        buf[:n] = poses
        self._poses = buf
        self.p = buf[:n]
        self._xy_all = pose_xy(buf)                 # (n + 1,) x + iy
        self._xy = self._xy_all[:n]
        self._th_all = buf[:, 2]
        self._th = buf[:n, 2]
        self._rot_all = np.empty(n + 1, complex)   # exp(i theta), valid when _rot_valid
        self._rot = self._rot_all[:n]
        self._rot_parts = (self._rot_all.real, self._rot_all.imag)
        self._rot_valid = False
        self._noise = np.ones((4, n))           # odometry: the draws, and a row of ones
        self._step = np.empty((n, 3))           # ... the particles' steps, robot frame
        self._step_xy = pose_xy(self._step)
        self._step_th = self._step[:, 2]

    def _rotations(self) -> np.ndarray:
        """exp(i theta) of every buffer row (the particles and the estimate's row)."""
        cos, sin = self._rot_parts
        np.cos(self._th_all, out=cos)
        np.sin(self._th_all, out=sin)
        self._rot_valid = True
        return self._rot_all

    # ---- resets from the GameController's side information ------------------------
    def _reset_particles(self, n: int) -> None:
        self._set_particles(np.zeros((n, 3)))
        self.w = np.full(n, 1.0 / n)
        self._clear_odometry()
        self._w_slow = self._w_fast = None

    def reset_uniform(self, own_half_only: bool = False) -> None:
        n = self.params.particles
        self._reset_particles(n)
        hl, hw, m = self.map.half_length, self.map.half_width, self.params.field_margin
        x_hi = -0.2 if own_half_only else hl + m
        self.p[:, 0] = self.rng.uniform(-hl - m, x_hi, n)
        self.p[:, 1] = self.rng.uniform(-hw - m, hw + m, n)
        self.p[:, 2] = self.rng.uniform(-np.pi, np.pi, n)
        self.quality = self.slow_quality = 0.0
        self.lost_share = 0.0
        self._anchor = None

    def reset_own_half(self) -> None:
        """INITIAL/READY from the GameController: the robot starts in its own half.
        Until it is localised, new particles go to the own half only."""
        self.reset_uniform(own_half_only=True)
        self._own_half_prior = True

    def reset_poses(self, poses, std_xy: float = 0.15, std_theta: float = 0.15) -> None:
        prm = self.params
        n = prm.particles
        self._reset_particles(n)
        idx = np.arange(n) % len(poses)
        base = np.asarray(poses, dtype=float)[idx]
        self._set_particles(base + self.rng.normal(0, 1, (n, 3)) * np.array([std_xy, std_xy, std_theta]))
        self.p[:, 2] = wrap_angle(self.p[:, 2])
        self.quality = self.slow_quality = 0.5
        self.lost_share = 0.0
        self._confirmed = prm.confirm_frames  # a pose given by the rules is trusted
        # ... and so is the side it gives: one known pose is a sure pose, whose mirror
        # particles avoid (without it, a robot whose first frames explain little got
        # mirrored candidates at full weight and could settle on the mirror at kick-off).
        self._anchor = (SideAnchor(tuple(float(v) for v in poses[0]), prm.anchor_std_xy, prm.anchor_std_theta)
                        if len(poses) == 1 else None)

    def penalty_return(self) -> None:
        """Back from a penalty: on either touch line of the own half, facing the field
        (the placement poses of the GameController's rules; either side may be used)."""
        x = -(self.dims.half_length - self.dims.penalty_mark_distance)
        hw = self.dims.half_width
        self.reset_poses([(x, hw, -math.pi / 2), (x, -hw, math.pi / 2)], std_xy=0.2, std_theta=0.15)
        self._confirmed = 0            # which touch line is not known yet
        self._own_half_prior = True

    def on_fall(self, dtheta: float = 0.0, shift: tuple[float, float] = (0.0, 0.0)) -> None:
        """A fall and get-up turned the robot by `dtheta` (rad) and moved its feet by `shift`
        (m, the robot frame before the fall): robots/sensing/fall_odometry.py, from the
        gyro. Each particle moves by it in its own frame, then spreads by what that estimate
        leaves unknown (`fall_std_xy`, `fall_std_theta`)."""
        self._apply_odometry()
        prm = self.params
        n = len(self.p)
        th = self.p[:, 2].copy()
        c, s = np.cos(th), np.sin(th)
        self.p[:, 0] += c * shift[0] - s * shift[1] + self.rng.normal(0, prm.fall_std_xy, n)
        self.p[:, 1] += s * shift[0] + c * shift[1] + self.rng.normal(0, prm.fall_std_xy, n)
        self.p[:, 2] = wrap_angle(th + dtheta + self.rng.normal(0, prm.fall_std_theta, n))
        self._rot_valid = False
        a = self._anchor
        if a is not None:   # the side belief moves with the robot, less sure
            ax, ay, at = a.pose
            ca, sa = math.cos(at), math.sin(at)
            a.pose = (ax + ca * shift[0] - sa * shift[1], ay + sa * shift[0] + ca * shift[1], at + dtheta)
            a.std_xy += prm.fall_std_xy
            a.std_theta += prm.fall_std_theta
        self._estimate = self._compute_estimate()

    # ---- odometry -------------------------------------------------------------------
    def _clear_odometry(self) -> None:
        self._odo = [0.0, 0.0, 0.0]        # composed since the last camera frame, robot frame
        self._odo_var = [0.0, 0.0, 0.0]    # the per-tick noise variances, summed
        self._odo_dist = 0.0

    def predict(self, odometry_delta: tuple[float, float, float], dt: float = 0.01) -> None:
        """Every tick: the walk's odometry (dx, dy, dtheta) in the robot frame. Composed
        here and applied to the particles on the next camera frame (update)."""
        self._time += dt
        dx, dy, dth = odometry_delta
        if dx == 0.0 and dy == 0.0 and dth == 0.0:
            return
        prm = self.params
        o, v = self._odo, self._odo_var
        c, s = math.cos(o[2]), math.sin(o[2])
        o[0] += c * dx - s * dy
        o[1] += s * dx + c * dy
        o[2] += dth
        dist = math.hypot(dx, dy)
        self._odo_dist += dist
        v[0] += (prm.odom_trans_noise * abs(dx) + 1e-4) ** 2
        v[1] += (prm.odom_trans_noise * abs(dy) + 1e-4) ** 2
        v[2] += (prm.odom_rot_noise * abs(dth) + prm.odom_rot_per_metre * dist + 1e-4) ** 2

    def _apply_odometry(self) -> None:
        dx, dy, dth = self._odo
        if dx == 0.0 and dy == 0.0 and dth == 0.0:
            return
        prm = self.params
        n = len(self.p)
        vx, vy, vt = self._odo_var
        noise = self._noise              # (4, n): the draws of dx, dy, dtheta, then ones
        self.rng.standard_normal(out=noise[:3])
        # per particle: sigma times the noise plus the mean (+ pi: wrap_angle's), transposed to
        # rows of (dx, dy, dtheta): one product with the ones row (few numpy calls)
        step = self._step
        np.matmul(noise.T, np.array(((math.sqrt(vx), 0.0, 0.0), (0.0, math.sqrt(vy), 0.0),
                                     (0.0, 0.0, math.sqrt(vt)), (dx, dy, dth + np.pi))), out=step)
        step_xy = self._step_xy                          # dx + i dy, robot frame
        step_xy *= self._rot if self._rot_valid else unit_complex(self._th)
        self._xy += step_xy
        th = self._th
        th += self._step_th
        np.remainder(th, 2 * np.pi, out=th)              # wrap_angle in place
        th -= np.pi
        self._rot_valid = False
        a = self._anchor
        if a is not None:   # the side belief moves with the robot, less sure with every metre
            ax, ay, at = a.pose
            c, s = math.cos(at), math.sin(at)
            a.pose = (ax + c * dx - s * dy, ay + s * dx + c * dy, at + dth)
            a.std_xy += prm.anchor_growth_per_metre * self._odo_dist
            a.std_theta += prm.anchor_theta_per_metre * self._odo_dist + prm.anchor_theta_per_rad * abs(dth)
        self._clear_odometry()

    def _age_anchor(self, dt: float) -> None:
        a = self._anchor
        if a is None:
            return
        g = self.params.anchor_growth_per_s * dt
        a.std_xy += g
        a.std_theta += g
        if a.std_theta > self.params.anchor_max_std_theta:
            self._anchor = None        # too long unsure: the side is not known any more

    # ---- the filter -----------------------------------------------------------------
    def _std(self, rel) -> float:
        """Ground-plane 1-sigma of a point seen at rel (for the team ball check): an angle
        error moves it along the ray d^2/h times as far as across."""
        prm = self.params
        d = math.hypot(rel[0], rel[1])
        a = prm.angle_std + self._extra_angle_std
        return math.sqrt((prm.obs_std_base + a * d * d / prm.camera_height) * (prm.obs_std_base + a * d))

    def update(self, percepts: GroundPercepts,
               ball_rel: tuple[float, float] | None = None,
               team_ball: tuple[tuple[float, float], float] | None = None,
               extra_angle_std: float = 0.0) -> LocalisationEstimate:
        """On a camera frame. ball_rel: the robot's own ball (if seen); team_ball:
        ((x, y) team frame, 1-sigma m) fused from teammates (robots.sensing.team_ball);
        extra_angle_std: rad of angle error on top of angle_std this frame (motion blur
        of a fast-turning head)."""
        prm = self.params
        dt = self._time - self._last_update
        self._last_update = self._time
        self._apply_odometry()
        self._age_anchor(dt)
        self._extra_angle_std = extra_angle_std
        self._camera = tuple(getattr(percepts, "camera_rel", (0.0, 0.0, prm.camera_height)))
        obs = frame_observations(percepts, self.grid, self._model, self._camera, extra_angle_std,
                                 cost_scale=-0.5)
        n = len(self.p)
        with_ball = ball_rel is not None and team_ball is not None
        rot = None          # exp(i theta) of the particles, while they stay as they are
        if obs.count:
            # The estimate rides along as row n: how much of the frame it explains.
            self._poses[n] = self._estimate.pose_team
            rot = self._rotations()
            if not with_ball:
                self._reflect_to_anchor()
            # -cost / 2: the log of each feature's Gaussian likelihood (features, particles)
            log_lik = pose_costs(self._xy_all, rot, self._th_all, obs, self.grid)
            rot = self._rot
            explained = sum(c > -0.5 * prm.quality_gate ** 2 for c in log_lik[:, n].tolist())
            # Per particle the product over features of floor + exp(-cost / 2) (a few dozen
            # factors >= floor: no underflow), so the weights are updated as products, not
            # as sums of logs (fewer numpy calls).
            np.exp(log_lik, out=log_lik)
            log_lik += prm.outlier_floor
            lik_prod = np.multiply.reduce(log_lik, axis=0)[:n]
            m = obs.count
            # per feature (1 / m: independent of how many were seen) and per image (below)
            per_feature, per_image = lik_prod ** _root_exponents(m)
            w_avg = float(self.w @ per_feature)
            if self._w_slow is None:
                self._w_slow = self._w_fast = w_avg
            self._w_slow += prm.alpha_slow * (w_avg - self._w_slow)
            self._w_fast += prm.alpha_fast * (w_avg - self._w_fast)
            self.quality += prm.quality_alpha * (explained / m - self.quality)
            self.slow_quality += prm.slow_quality_alpha * (explained / m - self.slow_quality)
            # The features of one image share its camera-pose error (tilt, head angles):
            # they are not independent, so an image counts as sqrt(n) of them.
            w = self.w + 1e-300
            w *= per_image
            self._ball_now = None
            if with_ball:
                (tbx, tby), tb_std = team_ball
                s2 = tb_std ** 2 + prm.team_ball_extra_std ** 2 + self._std(ball_rel) ** 2
                self._ball_now = (tuple(ball_rel), ((tbx, tby), s2))
                # the own ball placed through every particle, against the team ball
                d2 = np.abs(self._xy + rot * complex(ball_rel[0], ball_rel[1]) - complex(tbx, tby))
                d2 *= d2
                d2 *= -1.0 / (2 * s2)
                np.exp(d2, out=d2)
                d2 += prm.team_ball_floor
                w *= d2
                if self._anchor is not None:
                    # The team ball decides the side: the anchor only keeps a mirror
                    # cluster at a fifth of its weight per image.
                    w *= 1.0 - (1.0 - prm.mirror_weight) * mirror_closeness(self._anchor, self.p, rot)
            w /= np.add.reduce(w)
            self.w = w
            if self._resample(obs):
                rot = None
        previous = self._estimate.pose_team
        self._estimate = self._compute_estimate(rot)
        if obs.count:
            self.lost_share += prm.lost_share_alpha * (self._estimate.is_lost - self.lost_share)
            x, y, th = self._estimate.pose_team
            jumped = (math.dist((x, y), previous[:2]) > prm.jump_distance
                      or abs(math.remainder(th - previous[2], 2 * math.pi)) > prm.jump_angle)
            good = (self.quality >= prm.confirm_quality
                    and self._estimate.cluster_weight >= prm.confirm_cluster_weight)
            if jumped:
                self._confirmed = 0
            elif good:
                self._confirmed += 1
        if not self._estimate.is_lost and self._confirmed >= prm.confirm_frames:
            self._update_anchor(self._estimate)
            if self._confirmed >= prm.own_half_release_frames:
                self._own_half_prior = False   # surely localised: tracking keeps the side
        if self._confirmed < prm.confirm_frames and not self._estimate.is_lost:
            e = self._estimate
            self._estimate = LocalisationEstimate(e.pose_team, e.std_xy, e.std_theta, True,
                                                  e.quality, e.cluster_weight)
        return self._estimate

    # ---- the side belief ------------------------------------------------------------
    def _update_anchor(self, e: LocalisationEstimate) -> None:
        """A sure pose moves the anchor only when it lies in the anchor's region: a sure
        pose at the anchor's mirror (a flip) must not carry the side belief with it. A sure
        pose near neither (a kidnap, a long unsure walk) replaces it once the own-half
        release count of frames confirms it."""
        prm = self.params
        a = self._anchor
        pose = e.pose_team
        if a is None:
            self._anchor = SideAnchor(pose, prm.anchor_std_xy, prm.anchor_std_theta)
            return
        if sure_pose_moves_anchor(a, pose, prm.anchor_gate, self._confirmed >= prm.own_half_release_frames):
            self._anchor = SideAnchor(pose, prm.anchor_std_xy, prm.anchor_std_theta)

    def _reflect_to_anchor(self) -> None:
        """Particles closer to the anchor's mirror than to the anchor take their mirror
        image: it explains every feature as well, and the side belief prefers it. (In
        d^2: closeness exp(-d^2 / 2) > reflect_closeness is d^2 < -2 ln reflect_closeness.)
        Uses and keeps the particles' exp(i theta) (self._rot, valid)."""
        a = self._anchor
        if a is None:
            return
        rot = self._rot
        mirror = scaled_distance2(self._xy, rot, a.mirror, a)
        # d^2 < limit in the scaled distance: std_xy^2 (limit - k)
        limit = a.std_xy ** 2 * (-2.0 * math.log(self.params.reflect_closeness) - 2.0 / a.std_theta ** 2)
        if np.minimum.reduce(mirror) >= limit:
            return
        near = (mirror < limit).nonzero()[0]
        flip = near[mirror[near] < scaled_distance2(self._xy[near], rot[near], a.pose, a)]
        self.p[flip] = mirror_poses(self.p[flip])
        rot[flip] = unit_complex(self.p[flip, 2])

    # ---- resampling and new particles -------------------------------------------------
    def _target_particles(self) -> int:
        prm = self.params
        e = self._estimate
        tight = (not e.is_lost and self._confirmed >= prm.confirm_frames and e.std_xy < prm.tracking_std_xy
                 and e.cluster_weight > 0.9 and self.quality > prm.confirm_quality
                 and self.slow_quality > prm.lost_quality)
        return prm.particles_tracking if tight else prm.particles

    def _resample(self, obs) -> bool:
        """Whether the particles were drawn anew."""
        prm = self.params
        n = len(self.p)
        target = self._target_particles()
        ess = 1.0 / float(self.w @ self.w)
        inject = 0.0
        if self.slow_quality < prm.inject_quality or (
                self.lost_share > prm.inject_lost_share and self.slow_quality < prm.lost_quality):
            # Only a robot whose estimate has not explained what it sees for a while gets
            # new particles: injecting on every dip would seed wrong (mirrored) poses.
            inject = prm.inject_max_fraction * 0.5
            if self._w_slow and self._w_slow > 0:
                ratio = self._w_fast / (prm.inject_ratio * self._w_slow)
                inject = max(inject, min(prm.inject_max_fraction, 1.0 - ratio))
        if ess > n / 2 and inject == 0.0 and target >= n:
            return False
        # Low-variance resampling, to the particle count the state calls for.
        positions = (self.rng.random() + np.arange(target)) / target
        idx = np.searchsorted(np.cumsum(self.w), positions).clip(0, n - 1)
        self._set_particles(self.p[idx])
        self.p[:, :2] += self.rng.normal(0, prm.diffusion_xy, (target, 2))
        self.p[:, 2] = wrap_angle(self.p[:, 2] + self.rng.normal(0, prm.diffusion_theta, target))
        self.w = np.full(target, 1.0 / target)
        k = int(round(inject * target))
        if k > 0:
            new = proposals(obs, k, self.rng, self.map, self.grid, prm, self._anchor, self._ball_now,
                            self._own_half_prior)
            if len(new):
                slots = self.rng.choice(target, len(new), replace=False)
                self.p[slots] = new
        return True

    # ---- the estimate -----------------------------------------------------------------
    def _compute_estimate(self, rot: np.ndarray | None = None) -> LocalisationEstimate:
        """rot: exp(i theta) of the particles if the caller has it."""
        prm = self.params
        n = len(self.p)
        xy = self._xy
        if rot is None:
            rot = self._rot if self._rot_valid else self._rotations()[:n]
        cos_r = math.cos(prm.cluster_angle)
        prev = getattr(self, "_estimate", None)
        members, mass_best = None, 0.0
        if prev is not None:
            # Hysteresis: stay with the cluster around the previous estimate unless another
            # clearly outweighs it (mirrored clusters weigh the same).
            px, py, pt = prev.pose_team
            # |(x, y) - prev| < r and cos(theta - pt) > cos_r
            keep = np.abs(xy - complex(px, py)) < prm.cluster_radius
            cos_d = rot * complex(math.cos(pt), -math.sin(pt))
            keep &= cos_d.real > cos_r
            w_keep = self.w * keep
            keep_mass = float(np.add.reduce(w_keep))
            if keep_mass > 1.0 / prm.switch_ratio:
                # no other cluster can outweigh it
                members, mass_best, w = keep, keep_mass, w_keep
        if members is None:
            x_all, y_all = self.p[:, 0], self.p[:, 1]
            c_all, s_all = rot.real, rot.imag
            seeds = self.rng.choice(n, min(n, 40), replace=False, p=self.w)
            dxy = (x_all[seeds, None] - x_all[None, :]) ** 2 + (y_all[seeds, None] - y_all[None, :]) ** 2
            # |wrap(a - b)| < r is cos(a - b) > cos(r) for r < pi: no wrap of the 40 x N angles
            cos_d = c_all[seeds, None] * c_all[None, :] + s_all[seeds, None] * s_all[None, :]
            near = (dxy < prm.cluster_radius ** 2) & (cos_d > cos_r)
            mass = near @ self.w
            best = int(np.argmax(mass))
            members, mass_best = near[best], float(mass[best])
            if prev is not None and keep_mass > 0.05 and mass_best < prm.switch_ratio * keep_mass:
                members, mass_best = keep, keep_mass
            w = self.w * members
        # the members' weighted means (w: their weights, summing to mass_best)
        mean_xy = complex(w @ xy)
        mean_rot = complex(w @ rot)
        wc, ws = mean_rot.real, mean_rot.imag
        x = mean_xy.real / mass_best
        y = mean_xy.imag / mass_best
        th = math.atan2(ws, wc)
        u = xy - complex(x, y)
        # sum of w |u|^2 as sum of conj(u) w u: one call
        sxy = math.sqrt(np.vdot(u, w * u).real / mass_best / 2.0)
        # circular spread from the mean resultant length: no wrap of N angles
        r = math.hypot(ws, wc) / mass_best
        sth = math.sqrt(max(0.0, -2.0 * math.log(max(r, 1e-12))))
        lost = (self.quality < prm.lost_quality or sxy > prm.lost_std_xy
                or mass_best < prm.lost_cluster_weight)
        return LocalisationEstimate((x, y, th), sxy, sth, lost, self.quality, mass_best)

    def estimate(self) -> LocalisationEstimate:
        return self._estimate
