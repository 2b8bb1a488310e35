"""Where each robot and the ball live in a MuJoCo world model, and the WorldStateFrame
conversions both ways: from the world's MjData (the world process publishes it) and back
into an MjData (the spectator runs forward kinematics on it to pose every body).

Robots are found by the name prefix the world attaches them with (`t{team}p{number}/`,
docs/architecture.md), the ball as the body `ball`.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

import mujoco
import numpy as np

import msgspec

from match.recording.schemas import BusRobotState, WorldStateFrame

ROBOT_PREFIX = re.compile(r"^t(\d+)p(\d+)/")
ROOT_BODY = "torso"        # the Nao's root body (robots/nao/model.py)
BALL_BODY = "ball"
DECIMALS = 5               # 10 µm / 1e-5 rad: far below anything visible; keeps the JSON short


@dataclass(frozen=True)
class RobotLayout:
    team: int
    number: int
    root_body: int              # body id of the torso (or the robot's first body)
    qpos_index: np.ndarray      # indices into qpos of the robot's joints, model order
    free_qpos: int | None       # qpos address of the root free joint
    free_dof: int | None        # dof address of the root free joint
    bodies: tuple[int, ...]     # every body id of the robot

    @property
    def key(self) -> tuple[int, int]:
        return (self.team, self.number)

    @property
    def prefix(self) -> str:
        return f"t{self.team}p{self.number}/"


@dataclass(frozen=True)
class ModelLayout:
    robots: tuple[RobotLayout, ...]
    ball_body: int | None
    ball_qpos: int | None       # qpos address of the ball's free joint
    ball_dof: int | None

    @staticmethod
    def from_model(model: mujoco.MjModel) -> "ModelLayout":
        by_robot: dict[tuple[int, int], list[int]] = {}
        for b in range(1, model.nbody):
            match = ROBOT_PREFIX.match(model.body(b).name)
            if match:
                by_robot.setdefault((int(match[1]), int(match[2])), []).append(b)
        robots = []
        for (team, number), bodies in sorted(by_robot.items()):
            prefix = f"t{team}p{number}/"
            root_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, prefix + ROOT_BODY)
            root = root_id if root_id >= 0 else bodies[0]
            body_set = set(bodies)
            qpos_index: list[int] = []
            free_qpos = free_dof = None
            for j in range(model.njnt):
                if int(model.jnt_bodyid[j]) not in body_set:
                    continue
                adr = int(model.jnt_qposadr[j])
                jtype = int(model.jnt_type[j])
                width = {mujoco.mjtJoint.mjJNT_FREE: 7, mujoco.mjtJoint.mjJNT_BALL: 4}.get(jtype, 1)
                if jtype == mujoco.mjtJoint.mjJNT_FREE and int(model.jnt_bodyid[j]) == root:
                    free_qpos, free_dof = adr, int(model.jnt_dofadr[j])
                qpos_index.extend(range(adr, adr + width))
            robots.append(RobotLayout(team, number, root, np.array(qpos_index, dtype=int),
                                      free_qpos, free_dof, tuple(bodies)))
        ball = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, BALL_BODY)
        ball_body = ball if ball >= 0 else None
        ball_qpos = ball_dof = None
        if ball_body is not None and model.body_jntnum[ball_body] > 0:
            j = int(model.body_jntadr[ball_body])
            if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
                ball_qpos, ball_dof = int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j])
        return ModelLayout(tuple(robots), ball_body, ball_qpos, ball_dof)

    def robot(self, team: int, number: int) -> RobotLayout | None:
        for r in self.robots:
            if r.team == team and r.number == number:
                return r
        return None


def _round(values) -> list[float]:
    return np.round(np.asarray(values, dtype=float), DECIMALS).tolist()


def round_world_state(frame: WorldStateFrame) -> WorldStateFrame:
    """The frame with its qpos rounded to DECIMALS: about half the JSON in the log."""
    return msgspec.structs.replace(frame, qpos=_round(frame.qpos))


def yaw_from_quat(wxyz) -> float:
    w, x, y, z = wxyz
    return float(np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)))


def capture_world_state(layout: ModelLayout, data: mujoco.MjData, tick: int, sim_time: float,
                        fallen: dict[tuple[int, int], bool] | None = None) -> WorldStateFrame:
    """The world-state frame of an MjData as the world process publishes it (match.world.
    server does the same for a World). Positions come from qpos, not xpos: after mj_step
    xpos is one physics step older than qpos, and the spectator poses bodies from qpos."""
    fallen = fallen or {}
    robots = []
    for r in layout.robots:
        if r.free_qpos is not None:
            q = data.qpos[r.free_qpos:r.free_qpos + 7]
            x, y, yaw = q[0], q[1], yaw_from_quat(q[3:7])
        else:
            x, y, yaw = data.xpos[r.root_body][0], data.xpos[r.root_body][1], \
                yaw_from_quat(data.xquat[r.root_body])
        robots.append(BusRobotState(
            team=r.team, number=r.number, pose_field=tuple(_round((x, y, yaw))),
            fallen=bool(fallen.get(r.key, False)), alive=True, limp=False))
    if layout.ball_qpos is not None:
        ball_pos = tuple(_round(data.qpos[layout.ball_qpos:layout.ball_qpos + 3]))
        ball_vel = tuple(_round(data.qvel[layout.ball_dof:layout.ball_dof + 3]))
    else:
        ball_pos, ball_vel = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    return WorldStateFrame(tick=int(tick), sim_time=round(float(sim_time), 6),
                           qpos=_round(data.qpos), ball_position=ball_pos,
                           ball_velocity=ball_vel, robots=robots)


class FrameLayoutError(ValueError):
    pass


def apply_world_state(model: mujoco.MjModel, frame: WorldStateFrame, data: mujoco.MjData) -> None:
    """Write a frame's configuration into `data.qpos`; a qpos of another length than the
    model's is an error naming both (the frame is of another world)."""
    if len(frame.qpos) != model.nq:
        raise FrameLayoutError(f"world state qpos: {len(frame.qpos)} values; the model has "
                               f"nq = {model.nq} (a frame of another world?)")
    data.qpos[:] = frame.qpos
