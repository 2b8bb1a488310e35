"""A motion engine's inputs without physics, for the get-up tests: a body state with only
roll and pitch, and a sensor frame that reports the joints where the engine put them."""
from __future__ import annotations

from dataclasses import dataclass

from robots.interface import CONTROL_DT, SensorFrame


@dataclass
class RigBody:
    roll: float = 0.0
    pitch: float = 0.0


def rig_frame(tick: int, joints) -> SensorFrame:
    return SensorFrame(tick=tick, sim_time=tick * CONTROL_DT, joint_position=list(joints),
                       joint_stiffness=[1.0] * 25, gyro=(0.0, 0.0, 0.0), accelerometer=(0.0, 0.0, 9.81),
                       fsr_left=(0.0,) * 4, fsr_right=(0.0,) * 4)


class RigRobot:
    """A motion engine stepped on the rig: its joints stay in the stance, its body at
    `pitch` until a test moves it (`robot.body.pitch = ...`)."""

    def __init__(self, engine, pitch: float) -> None:
        from robots.motion.request import MotionRequest
        self.engine = engine
        self.joints = list(engine.stance())
        self.body = RigBody(pitch=pitch)
        self.tick = 0
        self._stand = MotionRequest("stand")

    def step(self, request=None):
        out = self.engine.step(request or self._stand, rig_frame(self.tick, self.joints), self.body, CONTROL_DT)
        self.tick += 1
        return out

    def until(self, motion: str, limit_s: float = 3.0):
        """Step until the engine plays `motion`; AssertionError after `limit_s`."""
        for _ in range(int(limit_s / CONTROL_DT)):
            out = self.step()
            if out.active_motion == motion:
                return out
        raise AssertionError(f"{motion} not reached within {limit_s} s")
