"""The robots' simulated cameras, at the percept level (docs/architecture.md).

For each robot on each camera frame, from the true camera poses (the MuJoCo sites
`t{team}p{n}/CameraTop` and `.../CameraBottom`, which move with the head joints and the
torso): the ball, goal posts, field line features (segments, L/T/X intersections, the
centre circle, penalty marks) and other robots, each reported only when inside that
camera's field of view (OV5640: 56.3 x 43.7 deg), within range, and not occluded (rays
from the camera against robots, goals and the ball: match/world/occlusion.py). Reported as
camera-frame angles (robots.interface) with noise growing with distance and with the
camera's angular speed (motion blur), a detection probability falling with distance,
rare false positives, and a robot's team colour within 2 m (seed 5.4.1) with occasional
misclassification. Every noise level is in PerceptionConfig, one table
(match/world/perception_config.py).

Line intersections carry a direction (robots.interface.LinePercept): an L, T or X
also reports the angles of a second ground point ORIENTATION_ARM (0.25 m) from it along its
characteristic direction (match/world/camera_geometry.py: an L's bisector, a T's stem, an
X along the halfway line away from the centre spot), with the detection's noise, when that
point is in the camera's field of view (range and occlusion are not asked of it: it lies
on the lines that make the corner); otherwise, as for the circle and the penalty marks,
yaw2/pitch2 equal yaw/pitch.

Perception level `simulated` (default) or `perfect`: the same field of view, range and
occlusion (what the robot could know), but no noise, no misses, no false positives, and
the team of every seen robot (as SimRobot's perfect mode), to separate behaviour effects
from perception effects in a sweep.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from field import markings
from match.world.camera_geometry import ORIENTATION_ARM, feature_directions, line_samples
from match.world.ids import RobotId
from match.world.occlusion import Occlusion, OcclusionParams
from match.world.perception_config import DetectionNoise, PerceptionConfig
from match.world.truth import FALLEN_TILT, FALLEN_TORSO_HEIGHT
from robots.interface import (BOTTOM_CAMERA, TOP_CAMERA, BallPercept, LinePercept, Percepts,
                              PostPercept, RobotPercept, camera_phase)
from robots.nao.kinematics import CAMERA_FOV
from robots.sensing.field_features import field_features

_CAMERAS = ((TOP_CAMERA, "CameraTop"), (BOTTOM_CAMERA, "CameraBottom"))


# Row categories of the point table (Cameras._build_rows)
_TARGET, _SECOND, _CIRCLE, _LINE = 0, 1, 2, 3
# Target kinds
_BALL, _ROBOT, _POST, _POINT = 0, 1, 2, 3
_COS_FALLEN_TILT = math.cos(FALLEN_TILT)   # a lying robot's torso z axis: world z below this
_ORIENTED = ("L", "T", "X")
_FIRST = np.zeros(1, dtype=np.int64)   # the first run starts at the first line sample


class Cameras:
    """Percepts for every robot of a World (match/world/world.py).

    The camera frames of the robots that share a camera phase (robots.interface.camera_phase:
    their frames fall on the same ticks) are computed together: the first call of such a
    robot in a world state computes the batch, its fellows get theirs from it (a second
    call for the same robot, or a world that has moved, starts a new batch). A batch is a
    few numpy passes over one table of points for all its cameras at once: the ball and
    the robots (moving), goal posts, line intersections and their second points, penalty
    marks, centre circle samples and line samples (fixed, built once per pitch). Rays are
    cast only where an occluder may be in the way (match/world/occlusion.py). Each robot
    has its own Generator (seeded from the match seed and the robot); a frame's random
    numbers are two calls to it."""

    def __init__(self, world, seed: int, config: PerceptionConfig = PerceptionConfig()) -> None:
        self.world = world
        self.config = config
        self.model = m = world.model
        self.dims = world.preset.field
        self.features = field_features(self.dims)
        self._robot_ids = list(world.robot_ids)
        self._rngs = [np.random.default_rng([seed, 7001, rid.team, rid.number]) for rid in self._robot_ids]
        self._index = {rid: i for i, rid in enumerate(self._robot_ids)}
        self._sites = np.array([[m.site(rid.prefix + name).id for _, name in _CAMERAS]
                                for rid in self._robot_ids])       # (robots, 2)
        # robots whose camera frames fall on the same ticks are computed together
        self._phase = [camera_phase(rid.team, rid.number) for rid in self._robot_ids]
        self._groups = {ph: np.array([i for i, q in enumerate(self._phase) if q == ph])
                        for ph in sorted(set(self._phase))}
        self._head_body = [m.body(rid.prefix + "Head").id for rid in self._robot_ids]
        self._head_body_ids = np.array(self._head_body)
        self._soles = np.array([[m.site(rid.prefix + s).id for s in ("LSole", "RSole")] for rid in self._robot_ids])
        self._torso = np.array([m.body(rid.prefix + "torso").id for rid in self._robot_ids])
        self._ball_q = int(m.joint("ball").qposadr[0])
        self.occlusion = Occlusion(world, OcclusionParams(tolerance=config.occlusion_tolerance))
        self._fov = (CAMERA_FOV[0] / 2, CAMERA_FOV[1] / 2)
        self._fov_tan = (math.tan(self._fov[0]), math.tan(self._fov[1]))
        self._build_rows()
        self._max_fp = max(config.ball.false_positive_rate, config.post.false_positive_rate,
                           config.point.false_positive_rate, config.robot.false_positive_rate)
        self._layout = {ph: self._batch_layout(group) for ph, group in self._groups.items()}
        self._key = b""
        self._lying: list[bool] = []          # per robot, this world state (_refresh)
        self._batches: dict[int, tuple[bytes, dict[int, Percepts]]] = {}   # phase -> (world key, frames)

    def _batch_layout(self, group: np.ndarray) -> "_BatchLayout":
        """The index arrays of a batch of robots that stay the same from frame to frame."""
        n_cams, n_rows = 2 * len(group), len(self._pts)
        cam_robot = np.repeat(group, 2)
        w = np.zeros((4, n_cams, 5))
        w[3, :, 4] = 1.0
        return _BatchLayout(
            group=group, robots=group.tolist(), sites=self._sites[group].reshape(-1), cam_robot=cam_robot,
            self_entry=np.arange(n_cams) * n_rows + 1 + cam_robot,
            plane_offset=(np.arange(4) * n_cams * n_rows)[:, None],
            rays_from=np.tile(self._rays_from, n_cams),
            head_spin=self._head_body_ids[group][:, None] * 6 + np.arange(3),
            edges=2 * np.arange(len(group) + 1), w=w)

    # ---- the point table ---------------------------------------------------------------
    def _build_rows(self) -> None:
        """Rows: ball, every robot (foot point; ray to the torso), goal posts (foot; ray
        0.3 m up), L/T/X and penalty marks, the L/T/X second points, circle samples, line
        samples. Per row: category, kind, range, noise and occlusion bookkeeping."""
        cfg, m, occ = self.config, self.model, self.occlusion
        n = len(self.world.robot_ids)
        pts, ray, cat, kind, label, rows = [], [], [], [], [], []
        own_sphere, own_geom, own_robot, max_range = [], [], [], []

        def add(p, r, c, k, lab, row, rng, sphere=-1, geom=-1, robot=-1):
            pts.append(p), ray.append(r), cat.append(c), kind.append(k), label.append(lab)
            rows.append(row), max_range.append(rng)
            own_sphere.append(sphere), own_geom.append(geom), own_robot.append(robot)

        zero = np.zeros(3)
        add(zero, zero, _TARGET, _BALL, "ball", cfg.ball, cfg.ball.max_range, 0, self.occlusion.ball_geom)
        for i in range(n):
            add(zero, zero, _TARGET, _ROBOT, "robot", cfg.robot, cfg.robot.max_range, occ.robot_sphere(i), -1, i)
        self._posts = markings.goal_posts(self.dims)
        for post in self._posts:
            name = f"goal_{'pos' if post.goal_sign > 0 else 'neg'}_post_{'left' if post.side_sign > 0 else 'right'}"
            foot = np.array([post.centre[0], post.centre[1], 0.0])
            add(foot, foot + np.array([0.0, 0.0, 0.3]), _TARGET, _POST, "post", cfg.post, cfg.post.max_range,
                -1, m.geom(name).id)
        directions = feature_directions(self.dims)
        oriented = []                    # (row of the feature, direction)
        for k, points in self.features.points.items():
            if k == "circle":
                continue
            for j, p in enumerate(points):
                q = np.array([p[0], p[1], 0.0])
                if k in _ORIENTED:
                    oriented.append((len(pts), directions[k][j]))
                add(q, q, _TARGET, _POINT, k, cfg.point, cfg.point.max_range)
        self._second = np.full(len(pts), -1)
        for row, direction in oriented:  # in view is enough: no range, no ray (see LinePercept)
            self._second[row] = len(pts)
            q = pts[row] + ORIENTATION_ARM * np.array([direction[0], direction[1], 0.0])
            add(q, q, _SECOND, -1, "second", cfg.point, math.inf)
        r = self.features.circle_radius
        for a in np.linspace(0, 2 * math.pi, cfg.circle_samples, endpoint=False):
            q = np.array([r * math.cos(a), r * math.sin(a), 0.0])
            add(q, q, _CIRCLE, -1, "circle", cfg.circle, cfg.circle.max_range)
        self._line0 = len(pts)
        samples = line_samples(self.dims, cfg.segment_spacing)
        for q in samples.points:
            add(q, q, _LINE, -1, "segment", cfg.segment, cfg.segment.max_range)
        self._second = np.concatenate([self._second, np.full(len(pts) - len(self._second), -1)])
        self._line_of = np.concatenate([np.full(self._line0, -1), samples.line])
        self._pts = np.array(pts)
        self._pts_aug_t = np.vstack([self._pts.T, np.ones((1, len(pts))),
                                     (self._pts[:, 0] ** 2 + self._pts[:, 1] ** 2)[None]])   # (5, N)
        self._ray = np.array(ray)
        self._cat = np.array(cat)
        self._kind = kind                    # lists: read per percept
        self._label = label
        self._second_of = self._second.tolist()
        self._range2 = np.array(max_range) ** 2
        self._own = np.array([own_sphere, own_geom, own_robot]).T    # (N, 3): for occlusion.clear
        # rays per category are cast from this many entries in one image: targets always,
        # second points never, the circle from circle_min_visible samples, lines from 2
        self._rays_from = np.array([0, 1 << 30, cfg.circle_min_visible, 2])
        # every row's noise, one line of this (6, N) table a quantity: near range, 1 / (max - near),
        # p_near, p_at_max - p_near, angle std, per m
        self._noise_t = np.array([(rw.near_range, 1.0 / max(rw.max_range - rw.near_range, 1e-9), rw.p_near,
                                   rw.p_at_max - rw.p_near, rw.angle_std, rw.angle_std_per_metre)
                                  for rw in rows]).T.copy()
        # line samples: whether the next row is on the same line, distance along the line
        same = np.zeros(len(pts), dtype=bool)
        same[:-1] = self._line_of[1:] == self._line_of[:-1]
        self._linked_next = same & (self._line_of >= 0)
        self._unlinked_next = ~self._linked_next
        self._along = np.zeros(len(pts))
        self._along[self._line0:] = np.concatenate(
            [np.hypot(*(samples.points[samples.line == i, :2] - samples.points[samples.line == i][0, :2]).T)
             for i in np.unique(samples.line)])

    def _refresh(self, key: bytes) -> None:
        """The moving rows (ball, robots) and the occluders, once per world state (key:
        the world's qpos bytes)."""
        d = self.world.data
        if key == self._key:
            return
        self._key = key
        ball = d.qpos[self._ball_q:self._ball_q + 3]
        self._pts[0] = ball
        self._ray[0] = ball
        n = len(self._robot_ids)
        site_xpos = d.site_xpos
        feet = (site_xpos.take(self._soles[:, 0], axis=0) + site_xpos.take(self._soles[:, 1], axis=0)) * 0.5
        feet[:, 2] = 0.0
        self._pts[1:1 + n] = feet
        torso = d.xpos.take(self._torso, axis=0)
        self._ray[1:1 + n] = torso
        # lying as the world judges it (match/world/truth.py is_fallen): the torso's z axis
        # tilted past FALLEN_TILT (its world z component, xmat[8]) or the torso low
        up = d.xmat.take(self._torso, axis=0)[:, 8]
        self._lying = ((up < _COS_FALLEN_TILT) | (torso[:, 2] < FALLEN_TORSO_HEIGHT)).tolist()
        moving = self._pts[:1 + n]
        self._pts_aug_t[:3, :1 + n] = moving.T
        self._pts_aug_t[4, :1 + n] = moving[:, 0] * moving[:, 0] + moving[:, 1] * moving[:, 1]
        self.occlusion.refresh(key)

    # ---- geometry ----------------------------------------------------------------------
    def camera_pose(self, rid: RobotId, camera: int) -> tuple[np.ndarray, np.ndarray]:
        """(position, rotation) of the camera in the world: site frame x optical axis, y left, z up."""
        s = self._sites[self._index[rid], camera]
        return self.world.data.site_xpos[s].copy(), self.world.data.site_xmat[s].reshape(3, 3).copy()

    def camera_angular_speed(self, rid: RobotId) -> float:
        """rad/s of the head (the cameras' body) in the world: motion blur."""
        w = np.zeros(6)
        mujoco.mj_objectVelocity(self.model, self.world.data, mujoco.mjtObj.mjOBJ_BODY,
                                 self._head_body[self._index[rid]], w, 0)
        return float(math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]))

    # ---- percepts ----------------------------------------------------------------------
    def percepts(self, rid: RobotId) -> Percepts:
        """The robot's camera frame now (both cameras)."""
        me = self._index[rid]
        phase = self._phase[me]
        key = self.world.data.qpos.tobytes()
        batch = self._batches.get(phase)
        if batch is None or batch[0] != key or me not in batch[1]:
            batch = (key, self._frames(self._layout[phase], key))
            self._batches[phase] = batch
        return batch[1].pop(me)

    def _frames(self, b: "_BatchLayout", key: bytes) -> dict[int, Percepts]:
        """The camera frames of the batch's robots in this world state."""
        self._refresh(key)
        d = self.world.data
        sites = b.sites                                    # camera 2j + c: camera c of group[j]
        n_cams, n_rows = len(sites), len(self._pts)
        pos = d.site_xpos.take(sites, axis=0)              # (C, 3); take: cheaper than fancy indexing
        rot = d.site_xmat.take(sites, axis=0).reshape(-1, 3, 3)
        cam_robot = b.cam_robot
        origin_cam = -np.einsum("cj,cjk->ck", pos, rot)    # the world origin in each camera frame
        # one product for every row in every camera: rows c, C + c, 2C + c the camera-frame
        # x, y, z in camera c, row 3C + c the squared ground distance from camera c
        w = b.w                                            # the constant entries are set
        w[:3, :, :3] = rot.transpose(2, 0, 1)
        w[:3, :, 3] = origin_cam.T
        w[3, :, :2] = -2.0 * pos[:, :2]
        w[3, :, 3] = pos[:, 0] * pos[:, 0] + pos[:, 1] * pos[:, 1]
        q = w.reshape(4 * n_cams, 5) @ self._pts_aug_t      # (4C, N)
        x, g2 = q[:n_cams], q[3 * n_cams:]
        # image-plane angles |atan(y/x)| < half FOV compared as tangents (x > 0 follows)
        mask = ((np.abs(q[n_cams:2 * n_cams]) < self._fov_tan[0] * x)
                & (np.abs(q[2 * n_cams:3 * n_cams]) < self._fov_tan[1] * x) & (g2 <= self._range2))
        mask.put(b.self_entry, False)                      # a robot does not see itself
        entry = mask.reshape(-1).nonzero()[0]              # camera-major, rows ascending
        cam, row = np.divmod(entry, n_rows)
        cat = self._cat.take(row)
        # rays: targets; circle samples where enough are in view; line samples where 2 are
        cam_cat = cam * 4 + cat
        counts = np.bincount(cam_cat, minlength=4 * n_cams)
        visible = (counts >= b.rays_from).take(cam_cat)
        rays = visible.nonzero()[0]
        ray_rows = row.take(rays)
        own = self._own.take(ray_rows, axis=0)
        visible[rays] = self.occlusion.clear(pos, w[:3, :, :4].reshape(3 * n_cams, 4), cam_robot, cam.take(rays),
                                             self._ray.take(ray_rows, axis=0), own[:, 0], own[:, 1], own[:, 2])
        view = _View(cam=cam, row=row, cat=cat, visible=visible, pos=pos, rot=rot, centre=origin_cam,
                     q=q, mask=mask, entry=entry, plane_offset=b.plane_offset)
        return self._detections(b, view)

    # ---- detections --------------------------------------------------------------------
    def _detections(self, b: "_BatchLayout", v: "_View") -> dict[int, Percepts]:
        """Each robot's percepts from the batch's geometry: detection draws, noise, false
        positives, from the robot's own Generator."""
        cfg = self.config
        perfect = cfg.perfect
        n_robots = len(b.robots)
        # the batch's candidate detections: visible targets, circles, line runs
        seen_cat = np.where(v.visible, v.cat, -1)          # the category of visible entries
        tgt = (seen_cat == _TARGET).nonzero()[0]
        t_cam, t_rows = v.cam.take(tgt), v.row.take(tgt)
        circles = self._circles(v, seen_cat)
        r_cam, r_first, r_last, r_mid = self._runs(v, seen_cat)
        n_tgt, n_run = len(tgt), len(r_cam)
        # angles and ground distances of just the entries read: the targets, the runs'
        # middles (their noise), the runs' ends; one gather from q's 4 planes
        xe, ye, ze, g2 = v.q.take(v.entry.take(np.concatenate((tgt, r_mid, r_first, r_last))) + v.plane_offset)
        ground = np.sqrt(g2)
        ends = _Ends(yaw=np.arctan2(ye, xe).tolist(), pitch=np.arctan2(-ze, np.sqrt(xe * xe + ye * ye)).tolist(),
                     ground=ground.tolist(), first=n_tgt + n_run, last=n_tgt + 2 * n_run)
        t_at = t_cam.searchsorted(b.edges).tolist()
        r_at = r_cam.searchsorted(b.edges).tolist()
        targets = list(zip(t_cam.tolist(), t_rows.tolist()))
        run_cam = r_cam.tolist()
        if perfect:
            blur_s = [0.0] * n_robots
        else:
            # the heads' angular speeds (cvel: rotation first), as camera_angular_speed
            spin = self.world.data.cvel.reshape(-1).take(b.head_spin)
            omega = np.sqrt(np.einsum("ij,ij->i", spin, spin))
            blur_p = np.maximum(0.0, 1.0 - cfg.blur_miss_per_rad_s * omega)
            blur_s = (cfg.blur_std_per_rad_s * omega).tolist()
            # detection probability and angle noise of the targets and (at their middle) the runs
            near, inv_span, p_near, p_slope, std0, per_m = self._noise_t.take(
                np.concatenate((t_rows, v.row.take(r_mid))), axis=1)
            g = ground[:n_tgt + n_run]
            robot_of = np.concatenate((t_cam, r_cam)) // 2
            f = np.minimum(np.maximum((g - near) * inv_span, 0.0), 1.0)
            p = ((p_near + p_slope * f) * blur_p.take(robot_of)).tolist()
            s = std0 + per_m * g + cfg.blur_std_per_rad_s * omega.take(robot_of)
            p_t, p_r = p[:n_tgt], p[n_tgt:]
            s_t = s[:n_tgt].tolist()
            blur_p = blur_p.tolist()
            max_fp = self._max_fp
        out = {}
        for r, robot in enumerate(b.robots):
            t0, t1, r0, r1 = t_at[r], t_at[r + 1], r_at[r], r_at[r + 1]
            circ = [c for c in circles if c[0] // 2 == r] if circles else circles
            n_t, n_c, n_r = t1 - t0, len(circ), r1 - r0
            frame = Percepts(balls=[], posts=[], lines=[], robots=[])
            if perfect:
                det_t, det_c, det_r = [True] * n_t, [True] * n_c, [True] * n_r
                u_team = s_r = z = None
            else:
                rng = self._rngs[robot]
                u = rng.random(2 * n_t + n_c + n_r + 8).tolist()
                det_t = [a < b for a, b in zip(u[:n_t], p_t[t0:t1])]
                det_c = [a < self._p_detect(cfg.circle, c[3]) * blur_p[r] for a, c in zip(u[n_t:n_t + n_c], circ)]
                det_r = [a < b for a, b in zip(u[n_t + n_c:n_t + n_c + n_r], p_r[r0:r1])]
                u_team = u[n_t + n_c + n_r:2 * n_t + n_c + n_r]
                u_fp = u[2 * n_t + n_c + n_r:]
                n_det = sum(det_t) + sum(det_c) + sum(det_r)
                z = iter(rng.standard_normal((n_det, 5)).tolist())
                s_r = s_t[t0:t1]
            self._targets(frame, v, targets, t0, ends, det_t, s_r, u_team, z, blur_s[r])
            for (c, cy, cp, g), det in zip(circ, det_c):
                if det:
                    if z is not None:
                        sd = self._std(cfg.circle, g, blur_s[r])
                        n = next(z)
                        cy, cp = cy + sd * n[0], cp + sd * n[1]
                    frame.lines.append(LinePercept(c % 2, "circle", cy, cp, cy, cp))
            if n_r:
                self._segments(frame, run_cam, r0, ends, det_r, z, blur_s[r])
            if not perfect and min(u_fp) < max_fp:
                for c in (0, 1):
                    self._false_positives(c, v.rot[2 * r + c], self._rngs[robot], frame, u_fp[4 * c:4 * c + 4])
            out[robot] = frame
        return out

    def _circles(self, v: "_View", seen_cat: np.ndarray) -> list[tuple[int, float, float, float]]:
        """(camera index, yaw, pitch, ground distance) of the centre circle's centre for the
        cameras that see enough of it unhidden, with the centre below the optical axis."""
        cfg = self.config
        on = v.cam.compress(seen_cat == _CIRCLE)
        if len(on) < cfg.circle_min_visible:
            return []
        out = []
        for c in (np.bincount(on) >= cfg.circle_min_visible).nonzero()[0].tolist():
            cx, cy, cz = v.centre[c].tolist()
            cp = math.atan2(-cz, math.sqrt(cx * cx + cy * cy))
            if cp > 0.0:
                out.append((c, math.atan2(cy, cx), cp, math.hypot(v.pos[c, 0], v.pos[c, 1])))
        return out

    def _p_detect(self, row: DetectionNoise, d: float) -> float:
        f = min(1.0, max(0.0, (d - row.near_range) / max(row.max_range - row.near_range, 1e-9)))
        return row.p_near + (row.p_at_max - row.p_near) * f

    @staticmethod
    def _std(row: DetectionNoise, d: float, blur_s: float) -> float:
        return row.angle_std + row.angle_std_per_metre * d + blur_s

    def _targets(self, frame: Percepts, v: "_View", targets, t0: int, ends: "_Ends", det_t, s_t, u_team, z,
                 blur_s) -> None:
        """Percepts of one robot's detected targets (the batch's targets[t0 + j]: (camera
        index, row); their angles and ground distances at t0 + j in ends)."""
        cfg = self.config
        posts: list[tuple[int, float, float, markings.GoalPost]] = []
        kinds, labels, second = self._kind, self._label, self._second_of
        yaw, pitch, ground = ends.yaw, ends.pitch, ends.ground
        n_post0 = 1 + len(self._robot_ids)
        for j, det in enumerate(det_t):
            if not det:
                continue
            e = t0 + j
            ci, r = targets[e]
            c = ci % 2
            y, p = yaw[e], pitch[e]
            n = None
            if z is not None:
                n = next(z)
                s = s_t[j]
                y, p = y + s * n[0], p + s * n[1]
            kind = kinds[r]
            if kind == _BALL:
                b = self._pts[0] - v.pos[ci]
                rad = math.asin(min(1.0, self.dims.ball_radius / math.sqrt(float(b @ b))))
                if n is not None:
                    rad *= 1.0 + cfg.ball_size_rel_std * n[2]
                frame.balls.append(BallPercept(c, y, p, max(rad, 1e-4)))
            elif kind == _ROBOT:
                frame.robots.append(RobotPercept(c, y, p, self._team_of(self._robot_ids[r - 1], ground[e], u_team, j),
                                                 bool(self._lying[r - 1] and (cfg.perfect or ground[e] <= cfg.team_range))))
            elif kind == _POST:
                posts.append((c, y, p, self._posts[r - n_post0]))
            else:
                y2, p2 = y, p                              # no direction known
                r2 = second[r]
                if r2 >= 0 and v.mask[ci, r2]:
                    y2, p2 = v.angles(ci, r2)
                    if n is not None:
                        g2 = math.sqrt(max(0.0, float(v.q[3 * len(v.pos) + ci, r2])))
                        s2 = self._std(cfg.point, g2, blur_s)
                        y2, p2 = y2 + s2 * n[3], p2 + s2 * n[4]
                frame.lines.append(LinePercept(c, labels[r], y, p, y2, p2))
        # Side of a post is known when its goal's other post is in the same image.
        for c, y, p, post in posts:
            pair = [q for q in posts if q[0] == c and q[3].goal_sign == post.goal_sign]
            side = -1
            if len(pair) == 2:
                side = 0 if y == max(q[1] for q in pair) else 1
            frame.posts.append(PostPercept(c, y, p, side))

    def _team_of(self, other: RobotId, ground: float, u_team, j: int) -> int:
        cfg = self.config
        if cfg.perfect:
            return other.team
        if ground > cfg.team_range:
            return -1
        if u_team[j] < cfg.team_misclassification:
            return 1 - other.team
        return other.team

    def _runs(self, v: "_View", seen_cat: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(camera index, first entry, last entry, middle entry) of each contiguous visible
        run of line samples on one line at least segment_min_length long, by camera."""
        li = (seen_cat == _LINE).nonzero()[0]
        if len(li) < 2:
            e = np.zeros(0, dtype=np.int64)
            return e, e, e, e
        cam, row = v.cam.take(li), v.row.take(li)
        key = v.entry.take(li)                             # camera * N + row
        breaks = (((key[1:] - key[:-1]) != 1) | self._unlinked_next.take(row[:-1])).nonzero()[0]
        starts = np.concatenate((_FIRST, breaks + 1))
        ends = np.concatenate((breaks, (len(li) - 1,)))
        along = self._along
        length = along.take(row.take(ends)) - along.take(row.take(starts))
        long = (length >= self.config.segment_min_length).nonzero()[0]
        starts, ends = starts.take(long), ends.take(long)
        return cam.take(starts), li.take(starts), li.take(ends), li.take((starts + ends) // 2)

    def _segments(self, frame: Percepts, run_cam: list[int], r0: int, ends: "_Ends", det_r, z, blur_s) -> None:
        """Percepts of one robot's detected line runs (the batch's runs r0, r0 + 1, ...)."""
        row = self.config.segment
        std0, per_m = row.angle_std, row.angle_std_per_metre
        yaw, pitch, ground = ends.yaw, ends.pitch, ends.ground
        first, last = ends.first, ends.last
        for i, det in enumerate(det_r, r0):
            if not det:
                continue
            a, b = first + i, last + i
            ya, pa, yb, pb = yaw[a], pitch[a], yaw[b], pitch[b]
            if z is not None:
                n = next(z)
                sa, sb = std0 + per_m * ground[a] + blur_s, std0 + per_m * ground[b] + blur_s   # as _std
                ya, pa, yb, pb = ya + sa * n[0], pa + sa * n[1], yb + sb * n[2], pb + sb * n[3]
            frame.lines.append(LinePercept(run_cam[i] % 2, "segment", ya, pa, yb, pb))

    def _false_positives(self, camera, rot, rng, out: Percepts, u: list[float]) -> None:
        """Rare: each kind fires with its rate per image (u: the image's 4 uniforms)."""
        cfg = self.config
        hfov, vfov = self._fov

        def below_horizon_angles():
            for _ in range(10):
                y, v = rng.uniform(-hfov, hfov), rng.uniform(-vfov, vfov)
                d = rot @ np.array([1.0, math.tan(y), math.tan(v)])
                if d[2] < -0.05:   # on the ground in front of the robot
                    return float(y), float(-v)
            return None

        if u[0] < cfg.ball.false_positive_rate and (a := below_horizon_angles()):
            out.balls.append(BallPercept(camera, a[0], a[1], float(rng.uniform(0.01, 0.08))))
        if u[1] < cfg.post.false_positive_rate and (a := below_horizon_angles()):
            out.posts.append(PostPercept(camera, a[0], a[1], -1))
        if u[2] < cfg.point.false_positive_rate and (a := below_horizon_angles()):
            out.lines.append(LinePercept(camera, str(rng.choice(_ORIENTED)), a[0], a[1], a[0], a[1]))
        if u[3] < cfg.robot.false_positive_rate and (a := below_horizon_angles()):
            out.robots.append(RobotPercept(camera, a[0], a[1], -1))


@dataclass(frozen=True)
class _BatchLayout:
    """The constant index arrays of one batch (robots of one camera phase): the robots,
    their camera sites (camera 2j + c: camera c of robot j) and robot per camera, the entry
    (flat index into a (C, N) array) of each camera's own robot, the offsets of the 4
    planes of the point product, the ray thresholds per (camera, category), the heads'
    bodies, the first camera of each robot (and one past the last), and the buffer of the
    product's left factor (its constant entries set)."""
    group: np.ndarray
    robots: list[int]
    sites: np.ndarray
    cam_robot: np.ndarray
    self_entry: np.ndarray
    plane_offset: np.ndarray
    rays_from: np.ndarray
    head_spin: np.ndarray   # (robots, 3) flat indices of the heads' angular velocities in cvel
    edges: np.ndarray
    w: np.ndarray


@dataclass(frozen=True)
class _View:
    """One batch's geometry: the in-view entries (camera index 2j + c, row of the point
    table) and, per entry, category and visibility; the cameras' poses, the world origin
    in each camera frame, the product of Cameras._frames (every row in every camera
    frame: x, y, z, squared ground distance, 4 planes), its in-view mask (C, N), each
    entry's flat index into it and the offsets of its planes."""
    cam: np.ndarray
    row: np.ndarray
    cat: np.ndarray
    visible: np.ndarray
    pos: np.ndarray
    rot: np.ndarray
    centre: np.ndarray
    q: np.ndarray
    mask: np.ndarray
    entry: np.ndarray     # flat index of each entry into (C, N): camera * N + row
    plane_offset: np.ndarray

    def angles(self, ci: int, row: int) -> tuple[float, float]:
        """(yaw, pitch) of a row in camera ci (robots.interface: yaw left, pitch below the axis)."""
        n = len(self.pos)
        q = self.q
        x, y, z = float(q[ci, row]), float(q[n + ci, row]), float(q[2 * n + ci, row])
        return math.atan2(y, x), math.atan2(-z, math.sqrt(x * x + y * y))


@dataclass(frozen=True)
class _Ends:
    """Camera-frame angles (robots.interface: yaw left, pitch below the optical axis) and
    ground distances of the entries a batch reads, as floats: its targets from 0, its line
    runs' middles (ground distance only), first ends from `first`, last ends from `last`."""
    yaw: list[float]
    pitch: list[float]
    ground: list[float]
    first: int
    last: int
