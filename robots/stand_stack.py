"""The stand-only stack (`[robots] stack = "stand"`, `--stack stand`): RobotRuntime stages
that cost next to nothing, for measuring the process machinery without the robot's software
(match/bench/lockstep.py's machinery runs).

- `GravitySensing`: only whether the robot is down, from the accelerometer's gravity
  direction.
- `StandMotion`: every request is answered with the STAND pose at full stiffness
  (a "limp" request goes limp), ramped from the measured joint angles so the first
  frames do not jerk the robot.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from robots.interface import SensorFrame
from robots.motion.output import MotionOutput
from robots.motion.request import MotionRequest
from robots.nao.joints import NUM_JOINTS
from robots.nao.poses import STAND
from robots.representations import Estimate


@dataclass(frozen=True)
class GravityParams:
    fallen_tilt: float = 0.87   # rad (50 deg, as BodyStateParams.fallen_angle): gravity this far off the torso z axis


class GravitySensing:
    def __init__(self, params: GravityParams = GravityParams()) -> None:
        self.params = params

    def on_event(self, event) -> None:
        """No localisation or team ball: game events change nothing."""

    def on_teammate(self, message, sim_time: float) -> None:
        """No team ball: teammates' messages change nothing."""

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

    def placed(self) -> None:
        """Put on its feet by the referee's hands: it holds STAND anyway."""
