"""Which rays from a robot's cameras reach their targets (match/world/cameras.py).

The occluders are what mj_ray sees in the world model's geom groups 0 (pitch, goals,
ball) and 3 (robot collision geoms), the camera's own head excluded. Casting every ray
is what made the cameras slow: one mj_multiRay costs ~60 us whatever the number of rays
(a set-up per geom), one mj_ray ~4.5 us (a loop over all ~730 geoms of a 5v5 model),
while most rays of a frame pass far from everything. So:
1. rays are culled in numpy: against bounding spheres of the ball and of each other
   robot (over its collision geoms); the box around each ray against the box around each
   goal (a ray to a field point seldom reaches behind the goal line); against the
   sphere of each collision geom of the camera's own robot whose box reaches into the
   camera's view pyramid (a sphere over the whole robot would hold the camera);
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
        # robots: their collision geoms (one Nao model; padded by repetition all the same)
        self.head_body = [m.body(rid.prefix + "Head").id for rid in world.robot_ids]
        per_robot = [np.flatnonzero(occluder & (self.geom_robot == i)) for i in range(n)]
        k = max(len(g) for g in per_robot)
        self._robot_geoms = np.array([np.resize(g, k) for g in per_robot])
        self._robot_geom_r = m.geom_rbound[self._robot_geoms]
        self._robot_geom_r2 = self._robot_geom_r ** 2
        own = [g[m.geom_bodyid[g] != self.head_body[i]] for i, g in enumerate(per_robot)]
        self._own_geoms = np.array([np.resize(g, max(len(o) for o in own)) for g in own])
        self._own_r = m.geom_rbound[self._own_geoms]
        self._own_half = m.geom_aabb[self._own_geoms][..., 3:]      # box half sizes, geom frames
        self._own_offset = m.geom_aabb[self._own_geoms][..., :3]    # box centres (0 for primitives)
        self._own_offset_any = bool(np.any(self._own_offset))
        th, tv = (math.tan(a / 2) for a in CAMERA_FOV)
        # outward unit normals of the view pyramid's four side planes, camera frame
        self._planes = np.array([[-th, 1.0, 0.0], [-th, -1.0, 0.0], [-tv, 0.0, 1.0], [-tv, 0.0, -1.0]])
        self._planes /= np.linalg.norm(self._planes, axis=1)[:, None]
        self.robot_sphere0 = 1
        self._centre = np.zeros((1 + n, 3))                        # ball, robots
        self._r2 = np.full(1 + n, -1.0)
        self._r2[_BALL_SPHERE] = float(m.geom_rbound[self.ball_geom]) ** 2
        self._build_copy(occluder)
        self._key = b""
        self._geom_centre = np.zeros((n, k, 3))
        self._own_centre = np.zeros(self._own_geoms.shape + (3,))
        self._geomid = np.zeros((0, 1), dtype=np.int32)    # mj_ray's hit geom, one row a ray
        self._geomid_rows: list[np.ndarray] = []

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
        pos = d.geom_xpos[self._robot_geoms]                       # (n, k, 3)
        c = pos.sum(axis=1) * (1.0 / pos.shape[1])
        off = pos - c[:, None]
        r = np.sqrt(np.einsum("nkj,nkj->nk", off, off)) + self._robot_geom_r
        s0 = self.robot_sphere0
        self._centre[s0:] = c
        self._r2[s0:] = r.max(axis=1) ** 2
        self._geom_centre = pos
        self._own_centre = d.geom_xpos[self._own_geoms]
        np.take(d.geom_xpos, self._copy_source, axis=0, out=self._copy_data.geom_xpos)
        np.take(d.geom_xmat, self._copy_source, axis=0, out=self._copy_data.geom_xmat)

    def clear(self, cam_pos: np.ndarray, cam_rot: np.ndarray, cam_robot: np.ndarray,
              fov_tan: tuple[float, float], cam: np.ndarray, targets: np.ndarray,
              own_sphere: np.ndarray, own_geom: np.ndarray, own_robot: np.ndarray) -> np.ndarray:
        """(k,) True where the ray from camera cam[i] to targets[i] is not hidden: nothing
        hit before the target (less the tolerance) but the target itself (geom
        own_geom[i], or any geom of robot own_robot[i]; -1: none). The cameras are at
        cam_pos (C, 3), cam_rot (C, 3, 3) (site frames), on the robots (indices)
        cam_robot (C,: a robot's two cameras side by side), with the half-FOV tangents
        fov_tan. own_sphere[i] (-1: none) is
        the target's own bounding sphere, left out of the culling."""
        k = len(targets)
        ok = np.ones(k, dtype=bool)
        if k == 0:
            return ok
        robot = cam_robot[cam]
        origin = cam_pos[cam]
        vec = targets - origin
        dist = np.sqrt(np.einsum("ij,ij->i", vec, vec))
        vec /= dist[:, None]
        reach = np.maximum(dist - self.params.tolerance, 0.0)
        # 1. ball and robots: closest approach of each ray (0..reach) to each sphere centre,
        # against the sphere's clearance |centre - camera|^2 - r^2 per camera
        centre = self._centre
        t = vec @ centre.T - np.einsum("ij,ij->i", vec, origin)[:, None]      # (k, S)
        oc = centre[None] - cam_pos[:, None]                       # (C, S, 3)
        clearance = np.einsum("csj,csj->cs", oc, oc) - self._r2
        clearance[np.arange(len(cam_pos)), self.robot_sphere0 + cam_robot] = np.inf   # the own robot: by its geoms
        tc = np.minimum(np.maximum(t, 0.0), reach[:, None])
        hit = tc * (2.0 * t - tc) > clearance[cam]
        has = np.flatnonzero(own_sphere >= 0)
        hit[has, own_sphere[has]] = False
        cast = hit[:, _BALL_SPHERE].copy()
        # goals: the ray's box against each goal's box (a ray to a field point seldom
        # reaches behind the goal line); through it, against the goal's geoms' boxes
        lo, hi = np.minimum(origin, targets), np.maximum(origin, targets)
        ray, goal = np.nonzero((hi[:, 0, None] >= self._group_lo[None, :, 0])
                               & (lo[:, 0, None] <= self._group_hi[None, :, 0]))   # x first: cheap
        if len(ray):
            both = ((hi[ray] >= self._group_lo[goal]) & (lo[ray] <= self._group_hi[goal])).all(axis=1)
            ray, goal = ray[both], goal[both]
        if len(ray):
            self._goal_boxes(ray, goal, origin, vec, reach, cast)
        ray, other = np.nonzero(hit[:, self.robot_sphere0:])
        if len(ray) > self.params.direct_cast:   # 2. against the other robots' geoms' spheres
            # geom centres from each camera (C, n, K, 3): fewer than the (ray, robot) pairs
            from_cam = self._geom_centre[None] - cam_pos[:, None, None]
            c = cam[ray]
            w = from_cam[c, other]                                 # (p, K, 3)
            tt = np.einsum("pkj,pj->pk", w, vec[ray])
            tc = np.minimum(np.maximum(tt, 0.0), reach[ray][:, None])
            w2 = np.einsum("cnkj,cnkj->cnk", from_cam, from_cam)[c, other]
            inside = w2 - tc * (2.0 * tt - tc) < self._robot_geom_r2[other]
            ray = ray[inside.any(axis=1)]
        cast[ray] = True
        # the own robot's geoms, for the cameras that have one in their view pyramid
        seen = self._own_in_view(cam_pos, cam_rot, cam_robot, fov_tan)   # (C, K)
        if seen.any():
            ray, geom = np.nonzero(seen[cam])
            w = self._own_centre[robot[ray], geom] - origin[ray]
            tt = np.einsum("ij,ij->i", w, vec[ray])
            tc = np.minimum(np.maximum(tt, 0.0), reach[ray])
            r = self._own_r[robot[ray], geom]
            cast[ray[np.einsum("ij,ij->i", w, w) - tc * (2.0 * tt - tc) < r * r]] = True
        cast = np.flatnonzero(cast)
        if len(cast):
            self._cast(origin, robot, vec, dist, cast, own_geom, own_robot, ok)
        return ok

    def _goal_boxes(self, ray, goal, origin, vec, reach, cast) -> None:
        if len(ray) > self.params.direct_cast:   # 2. slabs against the group's geoms' boxes
            o, v = origin[ray][:, None], vec[ray][:, None]
            inv = 1.0 / np.where(np.abs(v) < _TINY, _TINY, v)
            t1 = (self._box_lo[goal] - o) * inv
            t2 = (self._box_hi[goal] - o) * inv
            t_in = np.minimum(t1, t2).max(axis=2)
            t_out = np.maximum(t1, t2).min(axis=2)
            through = (t_out >= np.maximum(t_in, 0.0)) & (t_in <= reach[ray][:, None])
            ray = ray[through.any(axis=1)]
        cast[ray] = True

    def _own_in_view(self, cam_pos, cam_rot, cam_robot, fov_tan) -> np.ndarray:
        """(C, K): may the own robot's geom reach into the camera's view pyramid? Rays
        leave a camera only inside it. The geom's box (its bounding box along the world
        axes) is out of view when it lies wholly beyond one of the pyramid's side planes
        (the planes pass through the camera)."""
        robots = cam_robot[::2]                                     # two cameras a robot
        rot = self.world.data.geom_xmat[self._own_geoms[robots]].reshape(len(robots), -1, 3, 3)
        box = self._own_centre[robots]
        if self._own_offset_any:
            box = box + (rot @ self._own_offset[robots][..., None])[..., 0]
        extent = np.repeat((np.abs(rot) @ self._own_half[robots][..., None])[..., 0], 2, axis=0)
        normals = cam_rot @ self._planes.T                          # (C, 3, 4) world frame
        centre = (np.repeat(box, 2, axis=0) - cam_pos[:, None]) @ normals     # (C, K, 4)
        return (centre < extent @ np.abs(normals)).all(axis=2)      # extent: the world-axes box

    def _cast(self, origin, robot, vec, dist, cast, own_geom, own_robot, ok) -> None:
        m, d, ray = self._copy_model, self._copy_data, mujoco.mj_ray
        n = len(cast)
        if n > len(self._geomid_rows):   # each ray writes its hit geom into its own row
            self._geomid = np.zeros((2 * n, 1), dtype=np.int32)
            self._geomid_rows = list(self._geomid)
        heads = self._copy_head_ids[robot[cast]].tolist()
        hit = np.array([ray(m, d, o, v, None, 1, head, g)
                        for o, v, head, g in zip(origin[cast], vec[cast], heads, self._geomid_rows)])
        geomid = self._copy_source_or_none[self._geomid[:n, 0]]   # world geom ids, -1: none
        tol = self.params.tolerance
        clear = (geomid < 0) | (hit < 0) | (hit >= dist[cast] - tol) | (geomid == self.carpet_geom)
        target_robot = own_robot[cast]
        own = (geomid == own_geom[cast]) | ((target_robot >= 0) & (self._geom_robot_or_none[geomid] == target_robot))
        ok[cast] = clear | own
