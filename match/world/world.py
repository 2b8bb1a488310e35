"""The MuJoCo world: the pitch, the ball and every robot in one model, stepped per tick.

Assembled by code: the pitch spec (field/pitch.py) gets one Nao spec (robots/nao/model.py)
attached per robot, each under a frame at its start pose with the prefix `t{team}p{n}/`.

Actuation is the Nao's: each tick a robot sends 25 joint targets and stiffnesses. A
target goes to the joint's position servo; the stiffness scales the servo's torque limit
(as on a Nao, where stiffness caps the motor current), and the limit shrinks further with
joint speed along the motor's torque-speed line (stall torque at rest, none at the
published no-load speed), re-evaluated every physics step.

The only teleports are the world's hands (match/world/hands.py): the referee's placements,
the scenario director's kicks and pushes.
"""
from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field as dataclass_field

import mujoco
import numpy as np

from field.pitch import PitchParams, pitch_spec
from match.world.config import TEAM_COLOURS, WorldConfig, WorldConfigError
from match.world.hands import WorldError, WorldHands
from match.world.ids import RobotId
from match.world.truth import BallTruth, RobotTruth, robot_truth_from_state
from robots.interface import CONTROL_DT, ActuatorFrame, FrameError, SensorFrame
from robots.nao import model as nao_model
from robots.nao.joints import JOINT_NAMES, JOINTS, NUM_JOINTS
from robots.nao.poses import STAND

FSR_NAMES_LEFT = ("LFsrFL", "LFsrFR", "LFsrRL", "LFsrRR")
FSR_NAMES_RIGHT = ("RFsrFL", "RFsrFR", "RFsrRL", "RFsrRR")

_SENSOR_OFF = int(mujoco.mjtDisableBit.mjDSBL_SENSOR)
_SOLVERS = {"newton": mujoco.mjtSolver.mjSOL_NEWTON, "cg": mujoco.mjtSolver.mjSOL_CG,
            "pgs": mujoco.mjtSolver.mjSOL_PGS}
_CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}


@dataclass(frozen=True)
class PhysicsParams:
    """Solver settings, chosen from measurements (docs/performance.md)."""
    solver: str = "newton"
    iterations: int = 20          # Newton converges in a few; the cap only bounds the worst tick
    ls_iterations: int = 10
    cone: str = "pyramidal"
    torque_speed_limit: bool = True   # motor torque falls linearly to 0 at no-load speed
    start_clearance: float = 0.0005   # m, soles above the carpet at a start or placement
    pitch: PitchParams = dataclass_field(default_factory=PitchParams)   # carpet, ball, goal contacts


class World(WorldHands):
    def __init__(self, config: WorldConfig, physics: PhysicsParams = PhysicsParams()):
        self.config = config
        self.physics = physics
        self.preset = config.validate()
        if physics.solver not in _SOLVERS:
            raise WorldConfigError(f"solver: {physics.solver!r}; allowed: {sorted(_SOLVERS)}")
        if physics.cone not in _CONES:
            raise WorldConfigError(f"cone: {physics.cone!r}; allowed: {sorted(_CONES)}")
        self.robot_ids: list[RobotId] = [RobotId(t, p.number) for t, team in enumerate(config.teams)
                                         for p in team.players]
        self._index = {rid: i for i, rid in enumerate(self.robot_ids)}
        self._all_rows = list(range(len(self.robot_ids)))
        spec = self._build_spec()
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        self._substeps = int(round(CONTROL_DT / self.model.opt.timestep))
        self._bind()
        self.tick = 0
        # the hardware readings of every robot, read in one pass when first asked for after
        # the state changed (every method that changes it bumps the version)
        self._version = 0
        self._readings_version = -1
        self._readings: tuple[list, list, list] = ([], [], [])
        self._contacts: set[tuple[int, int]] = set()
        self._ball_touched: set[int] = set()
        self._place_start()

    # ---- assembly -------------------------------------------------------------------

    def _build_spec(self) -> mujoco.MjSpec:
        cfg = self.config
        spec = pitch_spec(self.preset, cfg.rolling_deceleration, self.physics.pitch,
                          cone=self.physics.cone)
        opt = spec.option
        opt.timestep = cfg.timestep
        opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        opt.solver = _SOLVERS[self.physics.solver]
        opt.iterations = self.physics.iterations
        opt.ls_iterations = self.physics.ls_iterations
        opt.cone = _CONES[self.physics.cone]
        for t, team in enumerate(cfg.teams):
            for p in team.players:
                rid = RobotId(t, p.number)
                robot = nao_model.nao_spec(TEAM_COLOURS[team.color], number=p.number)
                for name in ("timestep", "integrator", "solver", "iterations", "ls_iterations", "cone"):
                    setattr(robot.option, name, getattr(opt, name))   # no attach conflicts
                x, y, theta = p.start_pose_field
                frame = spec.worldbody.add_frame(
                    pos=[x, y, 0.0], quat=[math.cos(theta / 2), 0.0, 0.0, math.sin(theta / 2)])
                spec.attach(robot, frame=frame, prefix=rid.prefix)
        return spec

    def _bind(self) -> None:
        """Index arrays into the model for every robot (rows in robot_ids order)."""
        m = self.model
        n = len(self.robot_ids)
        self._act = np.zeros((n, NUM_JOINTS), dtype=np.int64)
        self._qadr = np.zeros((n, NUM_JOINTS), dtype=np.int64)
        self._dadr = np.zeros((n, NUM_JOINTS), dtype=np.int64)
        self._gyro = np.zeros((n, 3), dtype=np.int64)
        self._acc = np.zeros((n, 3), dtype=np.int64)
        self._fsr = np.zeros((n, 8), dtype=np.int64)
        self._torso = np.zeros(n, dtype=np.int64)
        self._root_q = np.zeros(n, dtype=np.int64)
        self._root_d = np.zeros(n, dtype=np.int64)
        self._soles = np.zeros((n, 2), dtype=np.int64)
        self._robot_q: list[np.ndarray] = []
        self._robot_d: list[np.ndarray] = []
        for i, rid in enumerate(self.robot_ids):
            p = rid.prefix
            for k, name in enumerate(JOINT_NAMES):
                self._act[i, k] = m.actuator(p + name).id
                j = m.joint(p + name)
                self._qadr[i, k] = j.qposadr[0]
                self._dadr[i, k] = j.dofadr[0]
            self._gyro[i] = m.sensor_adr[m.sensor(p + "gyro").id] + np.arange(3)
            self._acc[i] = m.sensor_adr[m.sensor(p + "accelerometer").id] + np.arange(3)
            for k, name in enumerate(FSR_NAMES_LEFT + FSR_NAMES_RIGHT):
                self._fsr[i, k] = m.sensor_adr[m.sensor(p + name).id]
            self._torso[i] = m.body(p + "torso").id
            root = m.joint(p + "root")
            self._root_q[i], self._root_d[i] = root.qposadr[0], root.dofadr[0]
            self._soles[i] = (m.site(p + "LSole").id, m.site(p + "RSole").id)
        self._root_vel = self._root_d[:, None] + np.arange(3)   # linear velocity of the root
        self._imu_fsr = np.hstack([self._gyro, self._acc, self._fsr])   # one read a sensor frame
        root_of_body = m.body_rootid
        body_robot = np.full(m.nbody, -1, dtype=np.int64)
        for i in range(n):
            body_robot[root_of_body == self._torso[i]] = i
        self._geom_robot = body_robot[m.geom_bodyid]
        self._geom_moving = self._geom_robot >= 0
        jnt_robot = body_robot[m.jnt_bodyid]
        for i in range(n):
            joints = np.flatnonzero(jnt_robot == i)
            q = [np.arange(m.jnt_qposadr[j], m.jnt_qposadr[j] + _qpos_size(m.jnt_type[j])) for j in joints]
            d = [np.arange(m.jnt_dofadr[j], m.jnt_dofadr[j] + _dof_size(m.jnt_type[j])) for j in joints]
            self._robot_q.append(np.concatenate(q))
            self._robot_d.append(np.concatenate(d))
        ball = m.joint("ball")
        self._ball_q, self._ball_d = ball.qposadr[0], ball.dofadr[0]
        self._ball_geom = m.geom("ball").id
        self._geom_moving[self._ball_geom] = True
        self._geom_moving_u8 = self._geom_moving.astype(np.uint8)
        self._carpet_geom = m.geom("carpet").id
        # actuation constants, flattened over robots
        self._act_flat = self._act.reshape(-1)
        self._dof_flat = self._dadr.reshape(-1)
        full = np.array([nao_model.ACTUATOR_FULL_FORCE[j.name] for j in JOINTS])
        speed = np.array([nao_model.ACTUATOR_MAX_SPEED[j.name] for j in JOINTS])
        self._full_force = np.tile(full, n)
        self._inv_max_speed = 1.0 / np.tile(speed, n)
        self._target = np.tile(np.asarray(STAND, dtype=float), (n, 1))
        self._stiffness = np.ones((n, NUM_JOINTS))
        self._limp = np.zeros(n, dtype=bool)
        # the torque-speed line per (actuator, [lower, upper] force limit): the limits are
        # signed_peak * clip(1 + qvel * signed_inv_speed, 0, 1) with the signs (-, +) and
        # (+, -): lower -clip(1 + frac) peak, upper clip(1 - frac) peak, frac = qvel / max speed
        self._dof_pairs = np.repeat(self._dof_flat, 2).reshape(-1, 2)
        self._signed_inv_speed = self._inv_max_speed[:, None] * np.array([1.0, -1.0])
        self._signed_peak = np.zeros((n * NUM_JOINTS, 2))
        self._qvel_pairs = np.zeros((n * NUM_JOINTS, 2))
        self._lo_hi = np.zeros((n * NUM_JOINTS, 2))
        contiguous = np.array_equal(self._act_flat, np.arange(n * NUM_JOINTS)) and m.nu == n * NUM_JOINTS
        # the usual case: the limits are computed straight into the model's array
        self._forcerange_out = m.actuator_forcerange if contiguous else None
        self._opt = m.opt

    def _place_start(self) -> None:
        """Every robot in STAND at its start pose, soles flat on the carpet, ball placed."""
        for i, rid in enumerate(self.robot_ids):
            team = self.config.teams[rid.team]
            pose = next(p.start_pose_field for p in team.players if p.number == rid.number)
            self.data.qpos[self._qadr[i]] = STAND
            self._put_upright(i, pose)
        bx, by = self.config.ball_start
        self._set_ball((bx, by), (0.0, 0.0))
        self.data.ctrl[self._act_flat] = self._target.reshape(-1)
        mujoco.mj_forward(self.model, self.data)

    # ---- properties -----------------------------------------------------------------

    @property
    def sim_time(self) -> float:
        return float(self.data.time)

    @property
    def substeps(self) -> int:
        """Physics steps per 10 ms control tick."""
        return self._substeps

    # ---- stepping -------------------------------------------------------------------

    def step(self, actuators: Mapping[RobotId, ActuatorFrame] | None = None) -> None:
        """One 10 ms control tick. Robots absent from `actuators` keep their last command."""
        if actuators:
            rows, targets, stiffnesses = self._checked_frames(actuators)
            if rows == self._all_rows:   # the usual case: every robot, in order
                self._target[:], self._stiffness[:] = targets, stiffnesses
            else:
                self._target[rows], self._stiffness[rows] = targets, stiffnesses
        stiffness = np.where(self._limp[:, None], 0.0, self._stiffness).reshape(-1)
        self.data.ctrl[self._act_flat] = self._target.reshape(-1)
        peak = stiffness * self._full_force
        m, d, opt = self.model, self.data, self._opt
        self._contacts.clear()
        self._ball_touched.clear()
        # sensors are read once a tick: computing them (touch sensors scan every contact,
        # the accelerometer needs body accelerations) only in the last physics step saves
        # about a third of a step's time
        flags = opt.disableflags & ~_SENSOR_OFF
        last = self._substeps - 1
        if last > 0:
            opt.disableflags = flags | _SENSOR_OFF
        limits = self._lo_hi if self._forcerange_out is None else self._forcerange_out
        if self.physics.torque_speed_limit:
            np.negative(peak, out=self._signed_peak[:, 0])
            self._signed_peak[:, 1] = peak
        else:
            limits[:, 0], limits[:, 1] = -peak, peak
        qvel, pairs = d.qvel, self._qvel_pairs
        for k in range(self._substeps):
            if k == last:
                opt.disableflags = flags
            if self.physics.torque_speed_limit:
                # torque along the motion falls with speed to 0 at the no-load speed;
                # braking against the motion keeps the full torque
                np.take(qvel, self._dof_pairs, out=pairs)
                np.multiply(pairs, self._signed_inv_speed, out=limits)
                limits += 1.0
                np.maximum(limits, 0.0, out=limits)
                np.minimum(limits, 1.0, out=limits)
                limits *= self._signed_peak
            if self._forcerange_out is None:
                m.actuator_forcerange[self._act_flat] = limits
            mujoco.mj_step(m, d)
            self._collect_contacts()
        self.tick += 1
        self._version += 1

    def settle(self, seconds: float) -> None:
        """Step without new commands for `seconds` (robots keep their last command)."""
        for _ in range(int(round(seconds / CONTROL_DT))):
            self.step()

    def _checked_frames(self, actuators: Mapping[RobotId, ActuatorFrame]
                        ) -> tuple[list[int], np.ndarray, np.ndarray]:
        """Rows, targets and stiffnesses of all frames, every one checked before any is
        applied (one array check for all robots; a FrameError names the robot and field)."""
        index = self._index
        try:
            rows = [index[rid] for rid in actuators]
        except KeyError as exc:
            raise WorldError(f"actuators: robot {exc.args[0]!r}; "
                             f"allowed: {[str(r) for r in self.robot_ids]}") from None
        frames = list(actuators.values())
        n = len(frames)
        try:   # one conversion: targets in the first n rows, stiffnesses in the next n
            both = np.array([f.joint_target for f in frames] + [f.joint_stiffness for f in frames], dtype=float)
            target, stiffness = both[:n], both[n:]
            ok = (both.shape == (2 * n, NUM_JOINTS)
                  and bool(((stiffness >= 0.0) & (stiffness <= 1.0) & (np.abs(target) <= 10.0)).all()))
        except (TypeError, ValueError):   # ragged: some frame has the wrong joint count
            ok = False
        if not ok:
            for rid, frame in actuators.items():
                _checked_frame(rid, frame)   # raises, naming the robot and the field
        return rows, target, stiffness

    def _collect_contacts(self) -> None:
        ncon = self.data.ncon
        if ncon == 0 or not self.robot_ids:
            return
        geoms = self.data.contact.geom[:ncon]
        # only contacts between two moving things matter (robot-robot, robot-ball); most
        # are feet on the carpet, so one lookup rules them out: a pair's two 0/1 bytes
        # read as one uint16 are 0x0101 only when both geoms move
        if self._geom_moving_u8.take(geoms).view(np.uint16).max() != 0x0101:
            return
        owners = self._geom_robot.take(geoms)
        a, b = owners[:, 0], owners[:, 1]
        hit = (a != b) & (a >= 0) & (b >= 0)
        if hit.any():   # rare: robots touching
            for x, y in owners[hit]:
                self._contacts.add((min(x, y), max(x, y)))
        on_ball = geoms == self._ball_geom
        if on_ball.any():
            toucher = owners[on_ball[:, ::-1]]   # the other geom's robot, -1 for the pitch
            self._ball_touched.update(int(r) for r in toucher if r >= 0)

    # ---- readings -------------------------------------------------------------------

    def sensor_frame(self, rid: RobotId) -> SensorFrame:
        """What the robot's hardware reads now: true values, no noise."""
        i = self._robot(rid)
        if self._readings_version != self._version:
            self._read_all()
        joints, sensors, stiffness = self._readings
        q, s = joints[i], sensors[i]                    # s: gyro, accelerometer, FSRs left, right
        return SensorFrame(
            tick=self.tick, sim_time=float(self.data.time), joint_position=list(q),
            joint_stiffness=list(stiffness[i]), gyro=tuple(s[0:3]), accelerometer=tuple(s[3:6]),
            fsr_left=tuple(s[6:10]), fsr_right=tuple(s[10:14]), head_angles=(q[0], q[1]))

    def _read_all(self) -> None:
        """Every robot's joint angles, IMU and FSR readings and applied stiffness (a
        commanded -0.0 reads as 0.0), as lists: a tick asks for all of them."""
        d = self.data
        applied = np.where(self._limp[:, None], 0.0, self._stiffness + 0.0)
        self._readings = (d.qpos[self._qadr].tolist(), d.sensordata[self._imu_fsr].tolist(), applied.tolist())
        self._readings_version = self._version

    def robot_truth(self, rid: RobotId) -> RobotTruth:
        i = self._robot(rid)
        d = self.data
        b, v = int(self._torso[i]), int(self._root_d[i])
        return robot_truth_from_state(d.xmat[b].tolist(), d.site_xpos[self._soles[i]].tolist(),
                                      d.xpos[b].tolist(), d.qvel[v:v + 3].tolist())

    def robot_truths(self) -> dict[RobotId, RobotTruth]:
        """Every robot's truth (robot_ids order), as robot_truth gives it, read from the
        state in one pass: the referee view and the world state need all of them every tick."""
        d = self.data
        xmat = d.xmat[self._torso].tolist()
        soles = d.site_xpos[self._soles].tolist()
        torso = d.xpos[self._torso].tolist()
        vel = d.qvel[self._root_vel].tolist()
        return {rid: robot_truth_from_state(xmat[i], soles[i], torso[i], vel[i])
                for i, rid in enumerate(self.robot_ids)}

    def ball_truth(self) -> BallTruth:
        q, v = self._ball_q, self._ball_d
        return BallTruth(position=tuple(self.data.qpos[q:q + 3].tolist()),
                         velocity=tuple(self.data.qvel[v:v + 3].tolist()))

    def robot_contacts(self) -> list[tuple[RobotId, RobotId]]:
        """Pairs of robots whose bodies touched during the last tick (any team)."""
        return sorted((self.robot_ids[a], self.robot_ids[b]) for a, b in self._contacts)

    def ball_contacts(self) -> list[RobotId]:
        """Robots that touched the ball during the last tick (the referee's 'last touch')."""
        return sorted(self.robot_ids[i] for i in self._ball_touched)

    def _contacts_now(self) -> Iterator[tuple[int, int]]:
        geoms = self.data.contact.geom[:self.data.ncon]
        for g1, g2 in geoms:
            yield int(g1), int(g2)

    # ---- actuation ----------------------------------------------------------------

    def set_limp(self, rid: RobotId, limp: bool) -> None:
        """All of the robot's stiffness 0 regardless of its commands (a dead process)."""
        self._limp[self._robot(rid)] = bool(limp)
        self._version += 1

    # ---- internals ------------------------------------------------------------------

    def _robot(self, rid: RobotId) -> int:
        try:
            return self._index[rid]
        except KeyError:
            raise WorldError(f"robot: {rid!r}; allowed: {[str(r) for r in self.robot_ids]}") from None

def _checked_frame(rid: RobotId, frame: ActuatorFrame) -> tuple[np.ndarray, np.ndarray]:
    """Targets and stiffnesses of a frame as arrays; FrameError naming the bad field."""
    target = np.asarray(frame.joint_target, dtype=float)
    stiffness = np.asarray(frame.joint_stiffness, dtype=float)
    if target.shape != (NUM_JOINTS,):
        raise FrameError(f"{rid} joint_target: {target.size} values; allowed: {NUM_JOINTS}")
    if stiffness.shape != (NUM_JOINTS,):
        raise FrameError(f"{rid} joint_stiffness: {stiffness.size} values; allowed: {NUM_JOINTS}")
    bad = ~((stiffness >= 0.0) & (stiffness <= 1.0))
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise FrameError(f"{rid} joint_stiffness[{k}]: {float(stiffness[k])!r}; allowed: 0..1")
    bad = ~(np.abs(target) <= 10.0)
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise FrameError(f"{rid} joint_target[{k}]: {float(target[k])!r}; allowed: finite, |value| <= 10 rad")
    return target, stiffness


def _qpos_size(jtype: int) -> int:
    return {int(mujoco.mjtJoint.mjJNT_FREE): 7, int(mujoco.mjtJoint.mjJNT_BALL): 4}.get(int(jtype), 1)


def _dof_size(jtype: int) -> int:
    return {int(mujoco.mjtJoint.mjJNT_FREE): 6, int(mujoco.mjtJoint.mjJNT_BALL): 3}.get(int(jtype), 1)
