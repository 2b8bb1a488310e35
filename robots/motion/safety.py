"""The SafetySkill: notice a fall, go limp to soften the impact, tell which side the
robot lies on, and ask for the matching get-up once it has settled (docs/motion.md, Safety).

Falling: the torso tilt passes `falling_angle`, or passes `tilt_rate_angle` while still
tipping faster than `falling_rate`. Fallen side: the sign of the larger of pitch (front /
back) and roll (left / right). Settled: gyro quiet for `settle_time`. Once judged lying, a
robot that comes to rest propped up between `upright_angle` and `lying_angle` gets its
get-up from there too, and one at rest upright is no longer fallen.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from field.units import DEG


@dataclass(frozen=True)
class SafetyParameters:
    falling_angle: float = 45.0 * DEG    # rad: beyond this the fall cannot be caught
    tilt_rate_angle: float = 25.0 * DEG  # rad: past this, tipping fast is a fall too
    falling_rate: float = 2.0            # rad/s of tilt increase
    settle_rate: float = 0.5             # rad/s: gyro below this counts as lying still
    settle_time: float = 0.4             # s
    lying_angle: float = 55.0 * DEG      # rad: tilt at which the robot is lying
    upright_angle: float = 25.0 * DEG    # rad: back below this is upright again


@dataclass(frozen=True)
class SafetyDecision:
    state: str            # "ok", "falling", "fallen", "getup"
    fall_side: str | None  # "front", "back", "left", "right"
    getup: str | None     # "getup_front" / "getup_back" when a get-up should start now


class SafetySkill:
    def __init__(self, params: SafetyParameters | None = None) -> None:
        self.p = params or SafetyParameters()
        self.state = "ok"
        self.fall_side: str | None = None
        self._still = 0.0
        self._prev_tilt: float | None = None
        self.falls = 0

    def set_upright(self) -> None:
        """Upright again without a get-up (the referee's hands stood the robot on its feet)."""
        self.state = "ok"
        self.fall_side = None
        self._still = 0.0
        self._prev_tilt = None

    @staticmethod
    def tilt(roll: float, pitch: float) -> float:
        """Angle of the torso z axis from vertical for roll/pitch Euler angles."""
        c = math.cos(roll) * math.cos(pitch)
        return math.acos(max(-1.0, min(1.0, c)))

    @staticmethod
    def side(roll: float, pitch: float) -> str:
        if abs(pitch) >= abs(roll):
            return "front" if pitch > 0 else "back"
        return "right" if roll > 0 else "left"

    def step(self, roll: float, pitch: float, gyro: tuple[float, float, float], dt: float,
             getup_running: bool = False, intended_fall: bool = False) -> SafetyDecision:
        """roll, pitch: torso (rad; pitch forward +, roll right +, as the body state)."""
        p = self.p
        tilt = self.tilt(roll, pitch)
        rate = 0.0 if self._prev_tilt is None else (tilt - self._prev_tilt) / dt
        self._prev_tilt = tilt
        spin = math.sqrt(gyro[0] ** 2 + gyro[1] ** 2)
        getup = None
        if getup_running:
            self.state = "getup"
        elif self.state in ("ok", "getup"):
            if self.state == "getup" and tilt > p.lying_angle:
                self.state = "fallen"            # the get-up failed: settle and retry
                self._still = 0.0
            elif not intended_fall and (tilt > p.falling_angle or (tilt > p.tilt_rate_angle and rate > p.falling_rate)):
                self.state = "falling"
                self.falls += 1
                self._still = 0.0
            elif self.state == "getup" and tilt < p.upright_angle:
                self.state = "ok"
        if self.state in ("falling", "fallen"):
            self.fall_side = self.side(roll, pitch)
            # once lying, a robot propped up between upright and lying (folded forward over its
            # legs, leaning on another robot) gets up from there too, instead of waiting for ever
            if tilt > p.lying_angle or (self.state == "fallen" and tilt > p.upright_angle):
                self.state = "fallen"
                self._still = self._still + dt if spin < p.settle_rate else 0.0
                if self._still >= p.settle_time:
                    getup = "getup_front" if self.fall_side == "front" else (
                        "getup_back" if self.fall_side == "back" else
                        ("getup_front" if pitch > 0 else "getup_back"))
                    self.state = "getup"
                    self._still = 0.0
            elif tilt < p.upright_angle and spin < p.settle_rate:
                self.state = "ok"                # caught itself, or a motion ended upright after all
        if self.state == "ok":
            return _OK       # the usual tick: one shared (frozen) decision, not a new one
        return SafetyDecision(self.state, self.fall_side, getup)


_OK = SafetyDecision("ok", None, None)
