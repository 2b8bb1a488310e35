"""The referee's hands stand a penalized robot on its feet (robots/motion/engine.py
MotionEngine.placed, match/world/referee_link.py; docs/motion.md, Get-ups in matches): the
motion drops the get-up it was playing and goes to the stance, and judges no fall while
its body state catches up with the teleport. A get-up played on instead folds the
standing robot back onto the carpet."""
from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from robots.interface import CONTROL_DT
from robots.motion import engine as motion_engine
from robots.motion.engine import MotionEngine
from robots.motion.request import MotionRequest
from robots.motion.sim_harness import EngineRunner, SimHarness
from robots.nao import kinematics as kin
from robots.nao.joints import JOINT_NAMES
from robots.nao.poses import STAND
from tests.helpers.motion_rig import RigRobot

WORLD_TIMESTEP = 0.0025
PLACEMENT_CLEARANCE = 0.0005   # m, the world's soles above the carpet at a placement


def test_placed_ends_the_getup_and_judges_no_fall_until_the_body_state_agrees():
    robot = RigRobot(MotionEngine(), -math.pi / 2)      # lying on its back
    robot.until("getup_back")
    robot.engine.placed()
    assert robot.step().active_motion == "to_stance"
    assert robot.engine.placements == 1
    # the body state still says lying (its filters saw no turn): no fall for the minimum hold
    for _ in range(int(motion_engine.PLACED_MIN_HOLD / CONTROL_DT) - 2):
        assert robot.step().active_motion not in ("falling", "fallen")
    robot.body.pitch = 0.0                               # the filters agree: it stands
    outs = [robot.step() for _ in range(100)]
    assert outs[-1].active_motion == "stand"
    assert all(o.active_motion not in ("falling", "fallen") for o in outs)


def test_a_fall_is_judged_again_after_the_hold():
    robot = RigRobot(MotionEngine(), 0.0)
    for _ in range(100):
        robot.step()
    robot.engine.placed()
    for _ in range(int(motion_engine.PLACED_HOLD / CONTROL_DT) + 5):
        robot.step()
    robot.body.pitch = math.radians(80.0)                # now it really falls
    assert any(robot.step().active_motion in ("falling", "fallen") for _ in range(20))


def _place_mid_getup(side: str, placed_after_ticks: int | None, getup_s: float = 2.0) -> SimHarness:
    """The harness robot lying on `side`, `getup_s` into its get-up, then put on its feet in
    STAND as the world's hands do; the engine told `placed_after_ticks` later (None: never)."""
    stance = MotionEngine().stance()
    h = SimHarness(pose=stance, lying=side, timestep=WORLD_TIMESTEP)
    for _ in range(50):
        h.step_tick(stance, np.zeros(len(stance)))      # limp: settle lying
    r = EngineRunner(h, MotionEngine())
    stand = MotionRequest("stand")
    r.run(stand, getup_s)
    assert r.last.active_motion.startswith("getup")
    d, q = h.data, np.array(STAND)
    d.qpos[h.qadr] = q
    d.qpos[h.rhyp_qadr] = q[JOINT_NAMES.index("LHipYawPitch")]
    d.qpos[h.root_q + 2] = kin.torso_height_above_soles(q) + PLACEMENT_CLEARANCE
    d.qpos[h.root_q + 3:h.root_q + 7] = (1.0, 0.0, 0.0, 0.0)
    d.qvel[:] = 0.0
    mujoco.mj_forward(h.model, d)
    for k in range(int(4.0 / CONTROL_DT)):
        if k == placed_after_ticks:
            r.engine.placed()
        r.step(stand)
    return h


@pytest.mark.parametrize("side", ["back", "front"])
def test_a_robot_stood_on_its_feet_mid_getup_stays_standing_when_told(side):
    # in a match the world steps one tick on the robot's answer from before the placement
    # and the packet rides the next tick's inputs (docs/architecture.md, Pipelining): one
    # tick of the get-up after the hands let go; two here, for margin
    h = _place_mid_getup(side, placed_after_ticks=2)
    assert h.upright()


def test_without_word_of_it_the_getup_folds_the_standing_robot_up():
    h = _place_mid_getup("back", placed_after_ticks=None)
    assert not h.upright()
