"""A minimal physics scene for motion development and tests: a ground plane and one Nao.

Stiffness is applied as the world does (match/world/world.py): each actuator's force range is the
motor's full force scaled by the stiffness, targets go to data.ctrl, one control tick is
10 ms of 2 ms physics steps. robots/ may not import match/, so this stands alone, with the
world's physics choices copied: the carpet contact of field/pitch.py (PitchParams), Newton
with 20/10 iterations, and the motor torque falling linearly to zero at the no-load speed
along the motion (match/world/world.py, PhysicsParams.torque_speed_limit).
Pushes are external forces on the torso (a perturbation for tests and the bench).
"""
from __future__ import annotations

import math

import mujoco
import numpy as np

from robots.interface import CONTROL_DT, SensorFrame
from robots.nao import kinematics as kin
from robots.nao.joints import JOINT_NAMES, NUM_JOINTS
from field.pitch import PitchParams
from robots.nao.model import ACTUATOR_FULL_FORCE, ACTUATOR_MAX_SPEED, nao_spec
from robots.nao.poses import STAND

TIMESTEP = 0.002
FSR_ORDER = ("FL", "FR", "RL", "RR")


class SimHarness:
    def __init__(self, pose=STAND, xy=(0.0, 0.0), yaw: float = 0.0, timestep: float = TIMESTEP,
                 lying: str | None = None, extra_bodies=None) -> None:
        world = mujoco.MjSpec()
        world.option.timestep = timestep
        world.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        world.option.solver = mujoco.mjtSolver.mjSOL_NEWTON
        world.option.iterations = 20
        world.option.ls_iterations = 10
        world.option.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL
        world.compiler.degree = False
        carpet = PitchParams()
        g = world.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=(10.0, 10.0, 0.1), name="ground")
        g.friction = carpet.carpet_friction
        g.solref = carpet.carpet_solref
        g.solimp = carpet.carpet_solimp
        g.priority = 1
        g.condim = 3
        if extra_bodies is not None:
            extra_bodies(world)
        frame = world.worldbody.add_frame(pos=(0.0, 0.0, 0.0))
        world.attach(nao_spec(), frame=frame, prefix="r/")
        self.model = world.compile()
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.qadr = np.array([m.jnt_qposadr[m.joint(f"r/{n}").id] for n in JOINT_NAMES])
        self.dadr = np.array([m.jnt_dofadr[m.joint(f"r/{n}").id] for n in JOINT_NAMES])
        self.rhyp_qadr = m.jnt_qposadr[m.joint("r/RHipYawPitch").id]
        self.act = np.array([m.actuator(f"r/{n}").id for n in JOINT_NAMES])
        self.full_force = np.array([ACTUATOR_FULL_FORCE[n] for n in JOINT_NAMES])
        self.inv_max_speed = 1.0 / np.array([ACTUATOR_MAX_SPEED[n] for n in JOINT_NAMES])
        self.torque_speed_limit = True
        self._peak = self.full_force.copy()
        self.torso = m.body("r/torso").id
        root = m.joint("r/root")
        self.root_q = m.jnt_qposadr[root.id]
        self.root_d = m.jnt_dofadr[root.id]
        self._sens = {n: (m.sensor_adr[m.sensor(f"r/{n}").id], m.sensor_dim[m.sensor(f"r/{n}").id])
                      for n in ["gyro", "accelerometer", "torso_quat"] + [f"{s}Fsr{c}" for s in "LR" for c in FSR_ORDER]}
        self.tick = 0
        self._push = None
        self.set_pose(pose, xy, yaw, lying)
        self.apply(np.asarray(pose, float), np.ones(NUM_JOINTS))

    # ----- state -----
    def set_pose(self, pose, xy=(0.0, 0.0), yaw: float = 0.0, lying: str | None = None) -> None:
        d = self.data
        mujoco.mj_resetData(self.model, d)
        q = np.asarray(pose, float)
        d.qpos[self.qadr] = q
        d.qpos[self.rhyp_qadr] = q[JOINT_NAMES.index("LHipYawPitch")]
        if lying is None:
            z = kin.torso_height_above_soles(q) + 0.002
            quat = np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
        else:
            # lying on the front (pitch +90 deg) or the back (pitch -90 deg), torso 6 cm up
            z = 0.07
            pitch = math.pi / 2 if lying == "front" else -math.pi / 2
            qy = np.array([math.cos(pitch / 2), 0.0, math.sin(pitch / 2), 0.0])
            qz = np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
            quat = np.zeros(4)
            mujoco.mju_mulQuat(quat, qz, qy)
        d.qpos[self.root_q:self.root_q + 3] = (xy[0], xy[1], z)
        d.qpos[self.root_q + 3:self.root_q + 7] = quat
        d.ctrl[self.act] = q
        mujoco.mj_forward(self.model, d)
        self.tick = 0

    def apply(self, targets, stiffness) -> None:
        targets = np.asarray(targets, float)
        s = np.clip(np.asarray(stiffness, float), 0.0, 1.0)
        self._peak = self.full_force * s
        self.model.actuator_forcerange[self.act, 0] = -self._peak
        self.model.actuator_forcerange[self.act, 1] = self._peak
        lo = self.model.actuator_ctrlrange[self.act, 0]
        hi = self.model.actuator_ctrlrange[self.act, 1]
        self.data.ctrl[self.act] = np.clip(targets, lo, hi)

    def push(self, force_world, duration: float) -> None:
        """An external force (N, world frame) on the torso for `duration` seconds."""
        self._push = (np.asarray(force_world, float), duration)

    def step_tick(self, targets=None, stiffness=None) -> None:
        if targets is not None:
            self.apply(targets, stiffness)
        n = int(round(CONTROL_DT / self.model.opt.timestep))
        for _ in range(n):
            if self._push is not None:
                f, left = self._push
                self.data.xfrc_applied[self.torso, :3] = f
                left -= self.model.opt.timestep
                self._push = (f, left) if left > 0 else None
            else:
                self.data.xfrc_applied[self.torso, :3] = 0.0
            if self.torque_speed_limit:
                # torque along the motion falls with speed to 0 at the no-load speed;
                # braking against the motion keeps the full torque (as the world)
                frac = self.data.qvel[self.dadr] * self.inv_max_speed
                self.model.actuator_forcerange[self.act, 1] = np.clip(1.0 - frac, 0.0, 1.0) * self._peak
                self.model.actuator_forcerange[self.act, 0] = -np.clip(1.0 + frac, 0.0, 1.0) * self._peak
            mujoco.mj_step(self.model, self.data)
        self.tick += 1

    # ----- readings -----
    def _s(self, name):
        a, n = self._sens[name]
        return self.data.sensordata[a:a + n]

    def sensor_frame(self) -> SensorFrame:
        d = self.data
        fsr = {s: tuple(float(self._s(f"{s}Fsr{c}")[0]) for c in FSR_ORDER) for s in "LR"}
        stiff = self._peak / self.full_force
        return SensorFrame(
            tick=self.tick, sim_time=float(d.time),
            joint_position=[float(v) for v in d.qpos[self.qadr]],
            joint_stiffness=[float(v) for v in stiff],
            gyro=tuple(float(v) for v in self._s("gyro")),
            accelerometer=tuple(float(v) for v in self._s("accelerometer")),
            fsr_left=fsr["L"], fsr_right=fsr["R"])

    @property
    def torso_pos(self) -> np.ndarray:
        return self.data.xpos[self.torso].copy()

    @property
    def torso_rot(self) -> np.ndarray:
        return self.data.xmat[self.torso].reshape(3, 3).copy()

    def torso_rpy(self) -> tuple[float, float, float]:
        r = self.torso_rot
        roll = math.atan2(r[2, 1], r[2, 2])
        pitch = math.asin(max(-1.0, min(1.0, -r[2, 0])))
        yaw = math.atan2(r[1, 0], r[0, 0])
        return roll, pitch, yaw

    def tilt(self) -> float:
        """Angle of the torso's z axis from vertical."""
        return math.acos(max(-1.0, min(1.0, self.torso_rot[2, 2])))

    def upright(self) -> bool:
        return self.tilt() < math.radians(35.0) and self.torso_pos[2] > 0.22

    def on_ground(self) -> bool:
        return self.torso_pos[2] < 0.18

    def pose2d(self) -> tuple[float, float, float]:
        """(x, y, heading) of the robot on the ground: torso position, torso x-axis heading."""
        p = self.torso_pos
        r = self.torso_rot
        return float(p[0]), float(p[1]), math.atan2(r[1, 0], r[0, 0])

    def torso_velocity(self) -> np.ndarray:
        """Linear velocity of the torso, world frame."""
        return self.data.qvel[self.root_d:self.root_d + 3].copy()


class EngineRunner:
    """A MotionEngine driving the harness robot through the robot's own body-state
    estimate (robots.sensing.body_state), one 10 ms tick per `step`."""

    def __init__(self, harness: SimHarness, engine=None) -> None:
        from robots.motion.engine import MotionEngine
        from robots.sensing.body_state import BodyStateEstimator
        self.h = harness
        self.engine = engine or MotionEngine()
        self.estimator = BodyStateEstimator()
        self.odometry = np.zeros(3)     # integrated in the start frame
        self.last = None

    def step(self, request):
        sf = self.h.sensor_frame()
        body = self.estimator.step(sf, CONTROL_DT)
        out = self.engine.step(request, sf, body, CONTROL_DT)
        dx, dy, dth = out.odometry_delta
        th = self.odometry[2]
        self.odometry += (dx * math.cos(th) - dy * math.sin(th), dx * math.sin(th) + dy * math.cos(th), dth)
        self.h.step_tick(out.joint_target, out.joint_stiffness)
        self.last = out
        return out

    def run(self, request, seconds: float):
        out = None
        for _ in range(int(round(seconds / CONTROL_DT))):
            out = self.step(request)
        return out


def stance_harness(engine=None, **kw) -> tuple[SimHarness, "EngineRunner"]:
    """A robot standing in the walk's stance, with a runner around it."""
    from robots.motion.engine import MotionEngine
    engine = engine or MotionEngine()
    h = SimHarness(pose=engine.stance(), **kw)
    return h, EngineRunner(h, engine)
