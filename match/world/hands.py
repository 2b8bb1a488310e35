"""The world's hands: the only teleports, between physics steps. The referee's (ball
placement for set plays, a penalized robot removed to the sideline and returned, robots
placed at SET; the GameController asks, match/world/referee_link.py applies), the scenario
director's (match/scenario/director.py: kick_ball, push_robot, and the same placements),
and the start placement. One API for all of them, mixed into World (match/world/world.py):
the methods use its model, data and index tables."""
from __future__ import annotations

import math
from collections.abc import Iterator

import mujoco
import numpy as np

from field.frames import wrap_angle
from field.zones import on_carpet
from match.world.config import MIN_START_SEPARATION
from match.world.ids import RobotId
from robots.nao.joints import NUM_JOINTS


class WorldError(ValueError):
    """Bad input to the world API: names the field, the value and what is allowed."""


class WorldHands:
    # ---- the referee's hands ------------------------------------------------------

    def place_ball(self, xy: tuple[float, float], velocity_xy: tuple[float, float] = (0.0, 0.0)
                   ) -> tuple[float, float]:
        """Put the ball on the carpet at the free spot nearest to `xy`, rolling (not
        sliding) at `velocity_xy`. Returns where it was put."""
        self._version += 1
        xy = _finite_pair("place_ball xy", xy)
        velocity_xy = _finite_pair("place_ball velocity_xy", velocity_xy)
        d = self.preset.field
        if not on_carpet(d, xy, margin=d.ball_radius):
            raise WorldError(f"place_ball xy: {xy!r}; allowed: on the carpet, |x| <= "
                             f"{d.carpet_length / 2 - d.ball_radius:.2f}, |y| <= {d.carpet_width / 2 - d.ball_radius:.2f} m")
        for cand in _spiral(xy, step=0.05):
            if not on_carpet(d, cand, margin=d.ball_radius):
                continue
            self._set_ball(cand, velocity_xy)
            mujoco.mj_forward(self.model, self.data)
            if not self._ball_touches_anything():
                return cand
        raise WorldError(f"place_ball xy: {xy!r}; no free spot found near it")

    def place_robot(self, rid: RobotId, pose_field: tuple[float, float, float],
                    joint_positions: list[float] | None = None) -> tuple[float, float, float]:
        """Stand the robot upright (soles flat on the carpet) at the free spot nearest to
        `pose_field`, velocities zero. Its joint angles are kept, or set to
        `joint_positions` (25, official order) as hands fold a limp robot into a stance.
        Returns the pose used."""
        i = self._robot(rid)
        self._version += 1
        if joint_positions is not None:
            q = np.asarray(joint_positions, dtype=float)
            if q.shape != (NUM_JOINTS,) or not np.all(np.isfinite(q)):
                raise WorldError(f"place_robot joint_positions: {joint_positions!r}; "
                                 f"allowed: {NUM_JOINTS} finite angles")
            self.data.qpos[self._qadr[i]] = q
        pose = tuple(float(v) for v in pose_field)
        if len(pose) != 3 or not all(math.isfinite(v) for v in pose):
            raise WorldError(f"place_robot pose_field: {pose_field!r}; allowed: finite (x, y, theta)")
        d = self.preset.field
        margin = 0.15
        if not on_carpet(d, pose[:2], margin=margin):
            raise WorldError(f"place_robot pose_field: {pose!r}; allowed: on the carpet, |x| <= "
                             f"{d.carpet_length / 2 - margin:.2f}, |y| <= {d.carpet_width / 2 - margin:.2f} m")
        others = [self.robot_truth(r).pose_field[:2] for r in self.robot_ids if r != rid]
        for cand in _spiral(pose[:2], step=0.1):
            if not on_carpet(d, cand, margin=margin):
                continue
            if any(math.dist(cand, o) < MIN_START_SEPARATION - 1e-9 for o in others):
                continue   # keep the clearance a start pose has, not just no contact
            placed = (cand[0], cand[1], wrap_angle(pose[2]))
            self._put_upright(i, placed)
            mujoco.mj_forward(self.model, self.data)
            if not self._robot_touches_others(i):
                return placed
        raise WorldError(f"place_robot pose_field: {pose!r}; no free spot found near it")

    # ---- the test director's hands (scenarios, match/scenario/director.py) -------------

    def kick_ball(self, velocity_xy: tuple[float, float]) -> None:
        """The ball rolling at `velocity_xy` (m/s, world frame) from where it is now."""
        velocity_xy = _finite_pair("kick_ball velocity_xy", velocity_xy)
        q = self._ball_q
        self._set_ball((float(self.data.qpos[q]), float(self.data.qpos[q + 1])), velocity_xy)
        mujoco.mj_forward(self.model, self.data)

    def push_robot(self, rid: RobotId, velocity_xy: tuple[float, float]) -> None:
        """A shove: `velocity_xy` (m/s, world frame) added to the robot's torso velocity."""
        velocity_xy = _finite_pair("push_robot velocity_xy", velocity_xy)
        v = int(self._root_d[self._robot(rid)])
        self._version += 1
        self.data.qvel[v] += velocity_xy[0]
        self.data.qvel[v + 1] += velocity_xy[1]

    # ---- placing bodies ----------------------------------------------------------

    def _set_ball(self, xy, velocity_xy) -> None:
        self._version += 1
        r = self.preset.field.ball_radius
        q, v = self._ball_q, self._ball_d
        self.data.qpos[q:q + 7] = [xy[0], xy[1], r, 1.0, 0.0, 0.0, 0.0]
        vx, vy = velocity_xy
        # free joint: linear velocity in the world frame, angular in the body frame (here
        # aligned with the world): rolling without slipping, w = z x v / r
        self.data.qvel[v:v + 6] = [vx, vy, 0.0, -vy / r, vx / r, 0.0]

    def _put_upright(self, i: int, pose: tuple[float, float, float]) -> None:
        """Root placed so the soles are level and just on the carpet under `pose`."""
        self._version += 1
        m, d = self.model, self.data
        q0 = self._root_q[i]
        yaw = pose[2]
        d.qpos[q0:q0 + 7] = [0.0, 0.0, 1.0, math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
        d.qvel[self._robot_d[i]] = 0.0
        mujoco.mj_kinematics(m, d)
        # level the soles: rotate the root by the inverse of the mean sole tilt
        sole_rot = d.site_xmat[self._soles[i]].reshape(2, 3, 3).mean(axis=0)
        u, _, vt = np.linalg.svd(sole_rot)
        sole_rot = u @ vt
        torso_rot = d.xmat[self._torso[i]].reshape(3, 3)
        z_sole = sole_rot[:, 2]
        fix = _rotation_between(z_sole, np.array([0.0, 0.0, 1.0]))
        new_rot = fix @ torso_rot
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, new_rot.reshape(-1))
        d.qpos[q0 + 3:q0 + 7] = quat
        mujoco.mj_kinematics(m, d)
        # the same heading as asked: turn about z so the soles' forward axis points at yaw
        soles = d.site_xmat[self._soles[i]].reshape(2, 3, 3).mean(axis=0)
        dyaw = wrap_angle(yaw - math.atan2(soles[1, 0], soles[0, 0]))
        rz = np.array([[math.cos(dyaw), -math.sin(dyaw), 0.0], [math.sin(dyaw), math.cos(dyaw), 0.0],
                       [0.0, 0.0, 1.0]])
        mujoco.mju_mat2Quat(quat, (rz @ new_rot).reshape(-1))
        d.qpos[q0 + 3:q0 + 7] = quat
        mujoco.mj_kinematics(m, d)
        mid = d.site_xpos[self._soles[i]].mean(axis=0)
        low = d.site_xpos[self._soles[i]][:, 2].min()
        d.qpos[q0:q0 + 3] = [d.qpos[q0] + pose[0] - mid[0], d.qpos[q0 + 1] + pose[1] - mid[1],
                             d.qpos[q0 + 2] - low + self.physics.start_clearance]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_collision(m, d)
        depth = max((-c.dist for c in self._robot_carpet_contacts(i)), default=0.0)
        if depth > 0.0:   # another geom (a hand, a knee) reaches below the soles
            d.qpos[q0 + 2] += depth + self.physics.start_clearance

    def _robot_carpet_contacts(self, i: int):
        d = self.data
        for k in range(d.ncon):
            c = d.contact[k]
            g1, g2 = c.geom
            if self._carpet_geom in (g1, g2) and i in (self._geom_robot[g1], self._geom_robot[g2]):
                yield c

    def _robot_touches_others(self, i: int) -> bool:
        for g1, g2 in self._contacts_now():
            r1, r2 = self._geom_robot[g1], self._geom_robot[g2]
            if (r1 == i) != (r2 == i):
                other = g2 if r1 == i else g1
                if other != self._carpet_geom:
                    return True
        return False

    def _ball_touches_anything(self) -> bool:
        for g1, g2 in self._contacts_now():
            if self._ball_geom in (g1, g2):
                other = g2 if g1 == self._ball_geom else g1
                if other != self._carpet_geom:
                    return True
        return False


def _finite_pair(name: str, value) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in value)
    except (TypeError, ValueError):
        raise WorldError(f"{name}: {value!r}; allowed: two finite numbers") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise WorldError(f"{name}: {value!r}; allowed: two finite numbers")
    return (x, y)


def _spiral(xy: tuple[float, float], step: float, rings: int = 30, per_ring: int = 12
            ) -> Iterator[tuple[float, float]]:
    """The spot itself, then rings of candidates around it, nearest first (deterministic)."""
    yield (float(xy[0]), float(xy[1]))
    for k in range(1, rings + 1):
        n = per_ring * k
        for j in range(n):
            a = 2.0 * math.pi * j / n
            yield (xy[0] + k * step * math.cos(a), xy[1] + k * step * math.sin(a))


def _rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The smallest rotation taking unit vector a onto unit vector b."""
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    v = np.cross(a, b)
    c = float(np.dot(a, b))
    if np.linalg.norm(v) < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    vx = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    return np.eye(3) + vx + vx @ vx * (1.0 / (1.0 + c))
