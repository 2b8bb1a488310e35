"""Get-ups under match conditions (robots/motion/engine.py, robots/runtime.py; docs/motion.md,
Get-ups in matches): a get-up owns the head (the behaviour's head request is ignored while it
runs), and a get-up that has fallen back is given up and started again at once instead of
being played to its end. Synthetic sensor frames and a body-state stub: the engine is
stepped by hand, tick by tick."""
from __future__ import annotations

import math

from robots.interface import CONTROL_DT
from robots.motion import engine as motion_engine
from robots.motion.engine import MotionEngine
from robots.motion.request import MotionRequest
from tests.helpers.motion_rig import RigBody, RigRobot, rig_frame

STAND = MotionRequest("stand")




class _LyingRobot(RigRobot):
    """An engine whose body lies on its back (pitch -90 deg) until told otherwise."""

    def __init__(self) -> None:
        super().__init__(MotionEngine(), -math.pi / 2)


def test_a_getup_owns_the_head_and_the_walk_leaves_it_to_the_behaviour():
    robot = _LyingRobot()
    assert robot.step().head_free is False            # fallen: motion owns the head
    out = robot.until("getup_back")
    assert out.head_free is False
    walking = MotionEngine()
    stance = walking.stance()
    outs = [walking.step(MotionRequest("walk", walk=(0.1, 0.0, 0.0)), rig_frame(k, stance), RigBody(), CONTROL_DT)
            for k in range(200)]
    assert outs[-1].active_motion == "walk" and outs[-1].head_free is True


def test_a_getup_that_falls_back_is_given_up_and_started_again():
    robot = _LyingRobot()
    robot.until("getup_back")
    robot.body.pitch = 0.0                        # it sits up
    committed = motion_engine.GETUP_COMMITTED["getup_back"]
    for _ in range(int(committed / CONTROL_DT) + 5):
        assert robot.step().active_motion == "getup_back"
    robot.body.pitch = -math.radians(85)          # and falls back onto its back
    ticks = 0
    while robot.step().active_motion == "getup_back":
        ticks += 1
        assert ticks < 100
    assert ticks == round(motion_engine.GETUP_ABORT_TIME / CONTROL_DT) - 1
    assert robot.engine.getups_aborted == 1
    # settles lying and starts the back get-up again, long before the failed one would have ended
    robot.until("getup_back", limit_s=2.0)
    assert robot.engine.player.elapsed < 0.05


def test_a_getup_leaning_far_early_in_the_motion_is_not_given_up():
    robot = _LyingRobot()
    robot.until("getup_back")
    # still lying during the first seconds (legs curled, arms under the back): that is the motion
    for _ in range(int((motion_engine.GETUP_COMMITTED["getup_back"] - 0.1) / CONTROL_DT)):
        assert robot.step().active_motion == "getup_back"
    assert robot.engine.getups_aborted == 0


def test_the_back_getup_stands_at_headings_along_the_carpets_friction_axes():
    """Physics at the world's 2.5 ms step: lying on the back at heading 0 or 90 deg (the
    pyramidal friction cone's axes), the back get-up stands at the first attempt (with its
    arms level in the forward squat it tipped onto the front there)."""
    import numpy as np
    from robots.motion.sim_harness import EngineRunner, SimHarness
    stance = MotionEngine().stance()
    for yaw in (0.0, math.pi / 2):
        h = SimHarness(pose=stance, lying="back", yaw=yaw, timestep=0.0025)
        for _ in range(100):
            h.step_tick(stance, np.zeros(len(stance)))
        r = EngineRunner(h)
        getups, prev = 0, None
        for _ in range(1300):
            out = r.step(STAND)
            getups += out.active_motion.startswith("getup") and out.active_motion != prev
            prev = out.active_motion
            if out.active_motion == "stand" and h.upright():
                break
        assert getups == 1 and r.engine.getups_aborted == 0, yaw
        r.run(STAND, 1.0)
        assert h.upright(), yaw
