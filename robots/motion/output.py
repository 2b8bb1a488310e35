"""What motion answers every tick: joint targets and stiffnesses, the odometry of the tick
and the active motion. One type for the motion engine and every stand-in stage."""
from __future__ import annotations

import msgspec

from robots.interface import ActuatorFrame


class MotionOutput(msgspec.Struct, frozen=True):   # every tick: a Struct builds far faster than a frozen dataclass
    joint_target: list[float]
    joint_stiffness: list[float]
    odometry_delta: tuple[float, float, float] = (0.0, 0.0, 0.0)   # (dx, dy, dtheta) robot frame, this tick
    active_motion: str = "stand"     # "walk", "stand", motion file stem, "limp", "falling", "fallen"
    support: str = "double"
    # whether a behaviour's head request may drive the head joints this tick: False while a
    # get-up, dive or fall owns the whole body (a 12 deg head pitch alone tips the get-ups
    # back over, docs/motion.md, Get-ups in matches)
    head_free: bool = True

    def actuator_frame(self, tick: int) -> ActuatorFrame:
        return ActuatorFrame(tick=tick, joint_target=self.joint_target, joint_stiffness=self.joint_stiffness)
