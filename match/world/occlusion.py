"""Which rays from a robot's cameras reach their targets (match/world/cameras.py).

The occluders are what mj_ray sees in the world model's geom groups 0 (pitch, goals,
ball) and 3 (robot collision geoms), the camera's own head excluded. Casting every ray
would make the cameras slow: one mj_multiRay costs ~60 us whatever the number of rays
(a set-up per geom), one mj_ray ~4.5 us (a loop over all ~730 geoms of a 5v5 model),
while most rays of a frame pass far from everything. So:
1. rays are culled in numpy: against bounding spheres of the ball and of each other
   robot (over its collision geoms); the box around each ray against the box around each
   goal (a ray to a field point seldom reaches behind the goal line); against the
   bounding sphere of each collision geom of the camera's own robot (a sphere over the
   whole robot would hold the camera). A culling test need only be conservative (let
   through every ray an occluder may hide): the casts decide;
2. where more than a few rays are left near one kind of occluder, a ray near a goal is
   tested against the axis-aligned boxes of that goal's geoms (they do not move), a ray
   near a robot against its geoms' spheres;
3. the rays left (about 12 a robot's frame in a 5v5, 60% of them really hidden) are
   cast with mj_ray in a copy of the world reduced to the occluders (~160 geoms, their
   poses copied from the world when it has moved), ~2 us a ray. (mj_multiRay in the copy
   missed geoms, as if it culled by body poses, which the copy leaves in place; its
   per-geom set-up would cost more than these few rays anyway.)
Every other ray is clear, as mj_ray would find. The border boards are left out of the
culling: they stand outside the carpet, and a ray between two points above the carpet
(a convex region) never reaches them; the copy keeps them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from robots.nao.kinematics import CAMERA_FOV

# The occluders are the world's geoms in groups 0 (pitch, goals, ball) and 3 (robot
# collision geoms). The copy holds nothing else, so its rays need no group filter
# (geomgroup None: all groups; a group array costs each mj_ray call a conversion).
_OCCLUDER_GROUPS = (0, 3)
_BALL_SPHERE = 0
_TINY = 1e-12
_CULL_MARGIN = 1e-9   # m added to every bounding radius of the culling: rounding never culls a hit


@dataclass(frozen=True)
class OcclusionParams:
    tolerance: float = 0.05        # m: a hit this close before the target does not hide it
    direct_cast: int = 8           # up to this many rays near one kind of occluder are cast
                                   # without the finer test of step 2 (it costs ~10 casts)


class Occlusion:
    """Bounding volumes of a World's occluders (refreshed when the world moves) and the
    culled ray casts against the world model."""

    def __init__(self, world, params: OcclusionParams = OcclusionParams()) -> None:
        self.world = world
        self.params = params
        self.model = m = world.model
        n = len(world.robot_ids)
        # the robot (index) of each geom, -1 for the pitch: by the root body of its body
        torsos = [m.body(rid.prefix + "torso").id for rid in world.robot_ids]
        root = m.body_rootid[m.geom_bodyid]
        self.geom_robot = np.full(m.ngeom, -1, dtype=np.int64)
        for i, torso in enumerate(torsos):
            self.geom_robot[root == torso] = i
        occluder = np.isin(m.geom_group, _OCCLUDER_GROUPS)
        self.carpet_geom = m.geom("carpet").id
        self.ball_geom = m.geom("ball").id
        # static occluders grouped per goal ("goal_pos_..."), any other one alone
        groups: dict[str, list[int]] = {}
        for g in np.flatnonzero(occluder & (self.geom_robot < 0)).tolist():
            name = m.geom(g).name
            if g in (self.carpet_geom, self.ball_geom) or name.startswith("border"):
                continue
            key = "_".join(name.split("_")[:2]) if name.startswith("goal_") else f"{name}#{g}"
            groups.setdefault(key, []).append(g)
        static = mujoco.MjData(m)     # static geoms stand where they stand for any qpos
        mujoco.mj_kinematics(m, static)
        lo, hi = [], []
        width = max((len(gs) for gs in groups.values()), default=1)
        for gs in groups.values():
            pos = static.geom_xpos[gs]
            rot = static.geom_xmat[gs].reshape(-1, 3, 3)
            local = m.geom_aabb[gs]                                    # (centre, half) per geom
            centre = pos + np.einsum("gij,gj->gi", rot, local[:, :3])
            half = np.einsum("gij,gj->gi", np.abs(rot), local[:, 3:])
            lo.append(np.resize(centre - half, (width, 3)))            # padded by repetition
            hi.append(np.resize(centre + half, (width, 3)))
        self._box_lo = np.array(lo).reshape(-1, width, 3)
        self._box_hi = np.array(hi).reshape(-1, width, 3)
        self._group_lo = self._box_lo.min(axis=1)                      # (G, 3) box of each group
        self._group_hi = self._box_hi.max(axis=1)
        self._group_lo_x = self._group_lo[:, :1].copy()                # (G, 1): the x test first
        self._group_hi_x = self._group_hi[:, :1].copy()
        self._group_lo_t, self._group_hi_t = self._group_lo.T.copy(), self._group_hi.T.copy()   # (3, G)
        self._box_lo_t = self._box_lo.transpose(2, 0, 1).copy()         # (3, G, W)
        self._box_hi_t = self._box_hi.transpose(2, 0, 1).copy()
        # robots: their collision geoms (one Nao model; padded by repetition all the same)
        self.head_body = [m.body(rid.prefix + "Head").id for rid in world.robot_ids]
        per_robot = [np.flatnonzero(occluder & (self.geom_robot == i)) for i in range(n)]
        k = max(len(g) for g in per_robot)
        self._robot_geoms = np.array([np.resize(g, k) for g in per_robot])
        self._robot_geoms_kn = self._robot_geoms.T.reshape(-1)       # geom-major: (K, n) flat
        self._robot_geom_r_t = m.geom_rbound[self._robot_geoms].T    # (K, n)
        self._robot_geom_r2_t = (self._robot_geom_r_t + _CULL_MARGIN) ** 2
        own = [g[m.geom_bodyid[g] != self.head_body[i]] for i, g in enumerate(per_robot)]
        self._own_geoms = np.array([np.resize(g, max(len(o) for o in own)) for g in own])
        self._own_geoms_flat = self._own_geoms.reshape(-1)            # robot-major: (n, K) flat
        self._own_r = m.geom_rbound[self._own_geoms] + _CULL_MARGIN    # (n, K)
        self._own_r2 = self._own_r.reshape(-1) ** 2
        self._fov_tan = tuple(math.tan(a / 2) for a in CAMERA_FOV)
        self.robot_sphere0 = 1
        self._centre = np.zeros((1 + n, 3))                        # ball, robots
        self._r2 = np.full(1 + n, -1.0)
        self._r2[_BALL_SPHERE] = (float(m.geom_rbound[self.ball_geom]) + _CULL_MARGIN) ** 2
        self._build_copy(occluder)
        self._key = b""
        self._geom_centre_t = np.zeros((3, k, n))          # components first (see clear)
        self._own_centre = np.zeros((self._own_geoms.size, 3))        # (n * K, 3)
        self._own_aug = np.zeros((4, self._own_geoms.size))          # the same columns, and ones
        self._own_aug[3] = 1.0
        self._geomid = np.zeros((0, 1), dtype=np.int32)    # mj_ray's hit geom, one row a ray
        self._geomid_rows: list[np.ndarray] = []
        self._layouts: dict[bytes, _CamLayout] = {}

    def _build_copy(self, occluder: np.ndarray) -> None:
        """The occluders alone in a model of their own (step 3): static bodies whose geom
        poses are written from the world's; per robot one body for its head (excluded
        from its own cameras' rays) and one for the rest."""
        m = self.model
        spec = mujoco.MjSpec()
        bodies: dict[str, mujoco.MjsBody] = {}
        source = [g for g in np.flatnonzero(occluder).tolist() if g != self.carpet_geom]
        for g in source:
            r = int(self.geom_robot[g])
            parent = spec.worldbody
            if r >= 0:
                name = f"{'head' if m.geom_bodyid[g] == self.head_body[r] else 'body'}{r}"
                if name not in bodies:
                    bodies[name] = spec.worldbody.add_body(name=name)
                parent = bodies[name]
            parent.add_geom(name=f"g{g}", type=mujoco.mjtGeom(m.geom_type[g]), size=m.geom_size[g].copy(),
                            group=0)   # all in one group: the rays need no group filter
        self._copy_model = spec.compile()
        self._copy_data = mujoco.MjData(self._copy_model)
        cm = self._copy_model
        self._copy_source = np.array([int(cm.geom(i).name[1:]) for i in range(cm.ngeom)])
        self._copy_head = [cm.body(f"head{r}").id for r in range(len(self.head_body))]
        self._copy_head_ids = np.array(self._copy_head)
        self._copy_source_or_none = np.append(self._copy_source, -1)   # index -1 (no hit) -> -1
        self._geom_robot_or_none = np.append(self.geom_robot, -1)

    def robot_sphere(self, index: int) -> int:
        return self.robot_sphere0 + index

    def refresh(self, key: bytes) -> None:
        """Bounding volumes of the ball and every robot and the copy's poses, recomputed
        only when the world has moved (key: the world's qpos bytes)."""
        d = self.world.data
        if key == self._key:
            return
        self._key = key
        self._centre[_BALL_SPHERE] = d.geom_xpos[self.ball_geom]
        n, k = self._robot_geoms.shape
        # robots' bounding spheres (culling only: any centre will do), components first
        pos_t = d.geom_xpos.take(self._robot_geoms_kn, axis=0).T.reshape(3, k, n)   # (3, K, n)
        c = pos_t.sum(axis=1) * (1.0 / k)                          # (3, n)
        off = pos_t - c[:, None]
        r = np.sqrt((off * off).sum(axis=0)) + self._robot_geom_r_t   # (K, n)
        s0 = self.robot_sphere0
        self._centre[s0:] = c.T
        self._r2[s0:] = (r.max(axis=0) + _CULL_MARGIN) ** 2
        self._geom_centre_t = pos_t
        self._own_centre = d.geom_xpos.take(self._own_geoms_flat, axis=0)
        self._own_aug[:3] = self._own_centre.T
        np.take(d.geom_xpos, self._copy_source, axis=0, out=self._copy_data.geom_xpos)
        np.take(d.geom_xmat, self._copy_source, axis=0, out=self._copy_data.geom_xmat)

    def clear(self, cam_pos: np.ndarray, cam_to_frame: np.ndarray, cam_robot: np.ndarray, cam: np.ndarray,
              targets: np.ndarray, own_sphere: np.ndarray, own_geom: np.ndarray,
              own_robot: np.ndarray) -> np.ndarray:
        """(k,) True where the ray from camera cam[i] to targets[i] is not hidden: nothing
        hit before the target (less the tolerance) but the target itself (geom
        own_geom[i], or any geom of robot own_robot[i]; -1: none). The cameras are at
        cam_pos (C, 3), their frames (x the optical axis) by cam_to_frame (3C, 4): row
        i * C + c the camera-frame coordinate i of [world point, 1] in camera c; on the
        robots (indices) cam_robot (C,: a robot's two cameras side by side). own_sphere[i]
        (-1: none) is the target's own bounding sphere, left out of the culling."""
        k = len(targets)
        ok = np.ones(k, dtype=bool)
        if k == 0:
            return ok
        lay = self._layout(cam_robot)
        # rows gathered with take: fancy indexing costs several times more per call
        robot = cam_robot.take(cam)
        origin = cam_pos.take(cam, axis=0)
        vec = targets - origin
        dist = np.sqrt(np.einsum("ij,ij->i", vec, vec))
        vec /= dist[:, None]
        reach = np.maximum(dist - self.params.tolerance, 0.0)
        # The culling works on components first, (3, k) and (S, k) arrays: numpy iterates
        # slowly over a short last axis (3). It only has to be conservative (let through
        # every ray an occluder may hide; the bounding radii carry a margin for rounding).
        o_t, u_t = origin.T.copy(), vec.T.copy()
        # 1. ball and robots: closest approach of each ray (0..reach) to each sphere centre,
        # against the sphere's clearance |centre - camera|^2 - r^2 per camera
        centre = self._centre                                      # (S, 3)
        t = centre @ u_t - (o_t * u_t).sum(axis=0)                 # (S, k)
        oc = centre[:, None] - cam_pos[None]                       # (S, C, 3)
        clearance = np.einsum("scj,scj->sc", oc, oc) - self._r2[:, None]
        clearance.put(lay.own_sphere, np.inf)                      # the own robot: by its geoms
        tc = np.minimum(np.maximum(t, 0.0), reach)
        hit = tc * (2.0 * t - tc) > clearance.take(cam, axis=1)
        has = (own_sphere >= 0).nonzero()[0]
        hit.put(own_sphere.take(has) * k + has, False)
        cast = hit[_BALL_SPHERE].copy()
        # goals: the ray's box against each goal's box (a ray to a field point seldom
        # reaches behind the goal line); through it, against the goal's geoms' boxes
        targets_t = targets.T
        lo_t, hi_t = np.minimum(o_t, targets_t), np.maximum(o_t, targets_t)
        goal, ray = ((hi_t[0] >= self._group_lo_x) & (lo_t[0] <= self._group_hi_x)).nonzero()   # x first: cheap
        if len(ray):
            both = ((hi_t.take(ray, axis=1) >= self._group_lo_t.take(goal, axis=1))
                    & (lo_t.take(ray, axis=1) <= self._group_hi_t.take(goal, axis=1))).all(axis=0)
            ray, goal = ray.compress(both), goal.compress(both)
        if len(ray):
            self._goal_boxes(ray, goal, o_t, u_t, reach, cast)
        other, ray = hit[self.robot_sphere0:].nonzero()
        if len(ray) > self.params.direct_cast:   # 2. against the other robots' geoms' spheres
            o_r, u_r = o_t.take(ray, axis=1), u_t.take(ray, axis=1)              # (3, p)
            w = self._geom_centre_t.take(other, axis=2) - o_r[:, None]          # (3, K, p)
            tt = (w * u_r[:, None]).sum(axis=0)                                  # (K, p)
            tc = np.minimum(np.maximum(tt, 0.0), reach.take(ray))
            near = (w * w).sum(axis=0) - tc * (2.0 * tt - tc) < self._robot_geom_r2_t.take(other, axis=1)
            ray = ray.compress(near.any(axis=0))
        cast[ray] = True
        # the own robot's geoms, for the cameras that may have one in their view pyramid:
        # its bounding sphere not wholly beyond a side plane (|y| < tan * x, camera frame)
        x, y, z = (cam_to_frame @ self._own_aug).take(lay.own_view)         # (C, K) each
        seen = (np.abs(y) - self._fov_tan[0] * x < lay.own_rh) & (np.abs(z) - self._fov_tan[1] * x < lay.own_rv)
        if seen.any():
            ray, geom = seen.take(cam, axis=0).nonzero()
            flat = robot.take(ray) * seen.shape[1] + geom          # into the (n * K) own geoms
            w = self._own_centre.take(flat, axis=0) - origin.take(ray, axis=0)
            tt = np.einsum("ij,ij->i", w, vec.take(ray, axis=0))
            tc = np.minimum(np.maximum(tt, 0.0), reach.take(ray))
            near = np.einsum("ij,ij->i", w, w) - tc * (2.0 * tt - tc) < self._own_r2.take(flat)
            cast[ray.compress(near)] = True
        cast = cast.nonzero()[0]
        if len(cast):
            self._cast(origin, robot, vec, dist, cast, own_geom, own_robot, ok)
        return ok

    def _layout(self, cam_robot: np.ndarray) -> "_CamLayout":
        """The index arrays that depend only on which robots' cameras a call has (cached:
        a world's camera batches are few and fixed)."""
        key = cam_robot.tobytes()
        lay = self._layouts.get(key)
        if lay is None:
            n_cams, n_spheres = len(cam_robot), len(self._centre)
            n_own, k_own = self._own_geoms.shape
            col = cam_robot[:, None] * k_own + np.arange(k_own)               # (C, K) own geom columns
            row = np.arange(3)[:, None, None] * n_cams + np.arange(n_cams)[None, :, None]   # (3, C, 1)
            r = self._own_r.take(cam_robot, axis=0)
            lay = _CamLayout(own_sphere=(self.robot_sphere0 + cam_robot) * n_cams + np.arange(n_cams),
                             own_view=row * (n_own * k_own) + col,
                             own_rh=r * math.hypot(1.0, self._fov_tan[0]), own_rv=r * math.hypot(1.0, self._fov_tan[1]))
            self._layouts[key] = lay
        return lay

    def _goal_boxes(self, ray, goal, o_t, u_t, reach, cast) -> None:
        if len(ray) > self.params.direct_cast:   # 2. slabs against the group's geoms' boxes
            o, v = o_t.take(ray, axis=1)[:, :, None], u_t.take(ray, axis=1)[:, :, None]   # (3, p, 1)
            inv = 1.0 / np.where(np.abs(v) < _TINY, _TINY, v)
            t1 = (self._box_lo_t.take(goal, axis=1) - o) * inv                          # (3, p, W)
            t2 = (self._box_hi_t.take(goal, axis=1) - o) * inv
            t_in = np.minimum(t1, t2).max(axis=0)
            t_out = np.maximum(t1, t2).min(axis=0)
            through = (t_out >= np.maximum(t_in, 0.0)) & (t_in <= reach.take(ray)[:, None])
            ray = ray.compress(through.any(axis=1))
        cast[ray] = True

    def _cast(self, origin, robot, vec, dist, cast, own_geom, own_robot, ok) -> None:
        m, d, ray = self._copy_model, self._copy_data, mujoco.mj_ray
        n = len(cast)
        if n > len(self._geomid_rows):   # each ray writes its hit geom into its own row
            self._geomid = np.zeros((2 * n, 1), dtype=np.int32)
            self._geomid_rows = list(self._geomid)
        heads = self._copy_head_ids.take(robot.take(cast)).tolist()
        hit = np.array([ray(m, d, o, v, None, 1, head, g)
                        for o, v, head, g in zip(origin.take(cast, axis=0), vec.take(cast, axis=0), heads,
                                                 self._geomid_rows)])
        geomid = self._copy_source_or_none.take(self._geomid[:n, 0])   # world geom ids, -1: none
        tol = self.params.tolerance
        clear = (geomid < 0) | (hit < 0) | (hit >= dist.take(cast) - tol) | (geomid == self.carpet_geom)
        target_robot = own_robot.take(cast)
        own = (geomid == own_geom.take(cast)) | ((target_robot >= 0)
                                                 & (self._geom_robot_or_none.take(geomid) == target_robot))
        ok[cast] = clear | own


@dataclass(frozen=True)
class _CamLayout:
    """Per set of cameras (Occlusion._layout): the flat index of each camera's own robot
    sphere in the (S, C) clearances; the flat index of each camera's robot's collision
    geoms (3, C, K) in the product of cam_to_frame and the own geoms' columns, and their
    bounding radii scaled to the side planes' offsets (C, K: horizontal, vertical)."""
    own_sphere: np.ndarray
    own_view: np.ndarray
    own_rh: np.ndarray
    own_rv: np.ndarray
