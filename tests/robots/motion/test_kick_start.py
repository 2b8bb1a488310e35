"""A kick starts from a settled body (robots/motion/engine.py): asked for once the walk has
stopped stepping, it waits while the torso still rocks from the last steps, starts after
KICK_SETTLE_TIME of a still torso, and at the latest after KICK_MAX_WAIT. Synthetic sensor
frames: the engine is stepped by hand, tick by tick."""
from __future__ import annotations

import math

from robots.interface import CONTROL_DT, SensorFrame
from robots.motion import engine as motion_engine
from robots.motion.engine import MotionEngine
from robots.motion.request import MotionRequest

KICK = MotionRequest("kick", kick_foot="right")
ROCK_PERIOD = 0.4      # s, the torso's sideways rocking after the walk stops (measured in the world)
ROCK_AMPLITUDE = 0.8   # rad/s of gyro x


def _frame(tick: int, stance, gyro_x: float = 0.0) -> SensorFrame:
    return SensorFrame(tick=tick, sim_time=tick * CONTROL_DT, joint_position=list(stance),
                       joint_stiffness=[1.0] * 25, gyro=(gyro_x, 0.0, 0.0), accelerometer=(0.0, 0.0, 9.81),
                       fsr_left=(6.0,) * 4, fsr_right=(6.0,) * 4)


class _Robot:
    """An engine brought to standing in the walk's stance (walk mode, not stepping)."""

    def __init__(self) -> None:
        self.engine = MotionEngine()
        self.stance = self.engine.stance()
        self.tick = 0
        for _ in range(100):
            self.step(MotionRequest("stand"))
        assert self.engine.mode == "walk" and self.engine.walk.walking is False

    def step(self, request: MotionRequest, gyro_x: float = 0.0) -> str:
        out = self.engine.step(request, _frame(self.tick, self.stance, gyro_x), None, CONTROL_DT)
        self.tick += 1
        return out.active_motion


def _rocking(i: int) -> float:
    return ROCK_AMPLITUDE * math.cos(2.0 * math.pi * i * CONTROL_DT / ROCK_PERIOD)


def test_kick_waits_while_the_torso_rocks_and_starts_once_it_has_been_still():
    robot = _Robot()
    # a period and a half of rocking: the gyro passes through zero at every turning point
    # of the sway, and those short lulls are no settled body
    for i in range(int(round(1.5 * ROCK_PERIOD / CONTROL_DT))):
        assert robot.step(KICK, _rocking(i)) == "stand", i
    still_ticks = 0
    while robot.step(KICK) != "kick_right":
        still_ticks += 1
        assert still_ticks < 200
    assert still_ticks == round(motion_engine.KICK_SETTLE_TIME / CONTROL_DT) - 1


def test_kick_starts_after_the_longest_wait_even_if_the_torso_never_settles():
    robot = _Robot()
    ticks = 0
    while robot.step(KICK, _rocking(ticks)) != "kick_right":
        ticks += 1
        assert ticks < 500
    assert ticks == round(motion_engine.KICK_MAX_WAIT / CONTROL_DT) - 1


def test_a_still_robot_kicks_after_the_settle_time():
    robot = _Robot()
    first = next(i for i in range(200) if robot.step(KICK) == "kick_right")
    assert first == round(motion_engine.KICK_SETTLE_TIME / CONTROL_DT) - 1
