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
