"""Stages for RobotRuntime that stand in while the full ones are being built.

- `BodySensing`: the body-state estimator (IMU filters, fall state, CoP) and nothing
  else: no localisation or ball filter yet, so pose and ball are unknown.
- `GravitySensing`: only whether the robot is down, from the accelerometer's gravity
  direction: nearly free, for measuring the process machinery without the robot stack.
- `StandMotion`: every request is answered with the STAND pose at full stiffness
  (a "limp" request goes limp), ramped from the measured joint angles so the first
  frames do not jerk the robot.
- `EngineMotion`: adapts a full motion engine (robots/motion/engine.py MotionEngine) to the
  runtime's MotionStage, whatever its output type (a frame-like object or a tuple).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from robots.interface import SensorFrame
from robots.motion.request import MotionRequest
from robots.nao.joints import NUM_JOINTS
from robots.nao.poses import STAND
from robots.representations import Estimate
from robots.motion.output import MotionOutput


class _NoSideInformation:
    """Sensing stages that keep no team ball and no localisation ignore game events and
    teammates' messages."""

    def on_event(self, event) -> None:
        pass

    def on_teammate(self, message, sim_time: float) -> None:
        pass


class BodySensing(_NoSideInformation):
    def __init__(self) -> None:
        from robots.sensing.body_state import BodyStateEstimator  # pulls in the IMU filters
        self.body = BodyStateEstimator()

    def step(self, sensor: SensorFrame, odometry_delta: tuple[float, float, float], dt: float) -> Estimate:
        body = self.body.step(sensor, dt)
        return Estimate(body=body, fallen=body.fallen)


@dataclass(frozen=True)
class GravityParams:
    fallen_tilt: float = 0.87   # rad (50 deg, as BodyStateParams.fallen_angle): gravity this far off the torso z axis


class GravitySensing(_NoSideInformation):
    def __init__(self, params: GravityParams = GravityParams()) -> None:
        self.params = params

    def step(self, sensor: SensorFrame, odometry_delta: tuple[float, float, float], dt: float) -> Estimate:
        ax, ay, az = sensor.accelerometer
        norm = math.sqrt(ax * ax + ay * ay + az * az)
        tilt = math.acos(max(-1.0, min(1.0, az / norm))) if norm > 1e-6 else 0.0
        return Estimate(fallen=tilt > self.params.fallen_tilt)


@dataclass(frozen=True)
class StandParams:
    ramp_time: float = 1.0     # s from the measured angles to STAND at start-up


class StandMotion:
    def __init__(self, params: StandParams = StandParams(), pose: tuple[float, ...] = STAND):
        self.params = params
        self.pose = list(pose)
        self._start: list[float] | None = None
        self._t = 0.0

    def step(self, request: MotionRequest, sensor: SensorFrame, body: Any, dt: float) -> MotionOutput:
        if request.kind == "limp":
            return MotionOutput(list(sensor.joint_position), [0.0] * NUM_JOINTS, active_motion="limp")
        if self._start is None:
            self._start = list(sensor.joint_position)
        self._t += dt
        a = min(1.0, self._t / self.params.ramp_time)
        targets = [s + a * (p - s) for s, p in zip(self._start, self.pose)]
        return MotionOutput(targets, [1.0] * NUM_JOINTS, active_motion="stand")


class EngineMotion:
    """A motion engine as a MotionStage: robots/motion/engine.py's MotionEngine answers a
    MotionOutput, passed on as it is; any other engine's (targets, stiffnesses) or
    frame-like answer, with odometry_delta and active_motion as attributes, is converted."""

    def __init__(self, engine: Any):
        self.engine = engine

    def step(self, request: MotionRequest, sensor: SensorFrame, body: Any, dt: float) -> MotionOutput:
        out = self.engine.step(request, sensor, body, dt)
        if type(out) is MotionOutput:
            return out
        if isinstance(out, tuple):
            targets, stiffness = out[0], out[1]
        else:
            targets, stiffness = out.joint_target, out.joint_stiffness
        odometry = getattr(out, "odometry_delta", None) or getattr(self.engine, "odometry_delta", (0.0, 0.0, 0.0))
        active = getattr(out, "active_motion", None) or getattr(self.engine, "active_motion", request.kind)
        return MotionOutput([float(v) for v in targets], [float(v) for v in stiffness],
                            tuple(float(v) for v in odometry), str(active))
