"""Keyframe motions and the safety skill through the MotionEngine, in physics."""
import math

import numpy as np
import pytest

from robots.motion.request import MotionRequest
from robots.motion.sim_harness import stance_harness


def _robot_frame(h, start):
    """(forward, left) of the torso relative to a start pose2d."""
    x, y, _ = h.pose2d()
    dx, dy = x - start[0], y - start[1]
    c, s = math.cos(start[2]), math.sin(start[2])
    return c * dx + s * dy, -s * dx + c * dy


@pytest.mark.parametrize("kind, side", [("dive_left", 1), ("dive_right", -1)])
def test_side_dive_lands_on_the_back_towards_its_side(kind, side):
    h, r = stance_harness()
    r.run(MotionRequest("squat"), 1.5)
    assert h.upright()
    start = h.pose2d()
    heading_odo = r.odometry[2]
    seen_limp = False
    for _ in range(200):
        out = r.step(MotionRequest(kind))
        seen_limp = seen_limp or max(out.joint_stiffness[7:18]) == 0.0
    assert h.on_ground()
    fwd, left = _robot_frame(h, start)
    assert side * left > 0.15                      # towards the dive side
    assert h.torso_rot[2, 0] > 0.7                 # chest up: rolled onto the back (seed 5.7.2)
    assert seen_limp                               # leg stiffness off before impact
    from robots.motion.engine import DIVE_HEADING_CHANGE
    assert r.odometry[2] - heading_odo == pytest.approx(DIVE_HEADING_CHANGE["DiveLeft" if side > 0 else "DiveRight"])
    assert side * (r.odometry[2] - heading_odo) > 0                           # heading update towards the dive


def test_dive_centre_blocks_wide_within_half_a_second_and_stays_sitting():
    """seed 5.7.2: from the squat to the block in about 0.4 s, at least 48 cm wide; it
    does not make the robot fall."""
    from match.bench.motion import _lateral_extent
    h, r = stance_harness()
    r.run(MotionRequest("squat"), 1.5)
    x, y, th = h.pose2d()
    t_wide = None
    for i in range(120):
        r.step(MotionRequest("dive_centre"))
        lo, hi = _lateral_extent(h, th, np.array([x, y]))
        if t_wide is None and hi - lo >= 0.48:
            t_wide = (i + 1) * 0.01
    assert t_wide is not None and t_wide <= 0.5
    assert hi - lo >= 0.48
    assert h.torso_pos[2] < 0.2                  # down in the block
    assert h.tilt() < math.radians(45)           # sitting, not fallen
    fwd, left = _robot_frame(h, (x, y, th))
    assert abs(left) < 0.1


@pytest.mark.parametrize("foot", ["left", "right"])
def test_kick_keeps_the_robot_standing(foot):
    h, r = stance_harness()
    r.run(MotionRequest("stand"), 0.3)
    seen_kick = False
    for _ in range(400):
        out = r.step(MotionRequest("kick", kick_foot=foot))
        seen_kick = seen_kick or out.active_motion == f"kick_{foot}"
        assert h.upright()
    assert seen_kick
    assert abs(h.pose2d()[2]) < math.radians(15)


def test_kick_reaches_the_ball_within_0_8_s_of_its_start_at_2_m_s_straight_ahead():
    """The kick frames (robots/motion/pos/kick_*.pos): the foot meets a ball 0.16 m ahead of
    the torso, 5 cm out, within 0.8 s of the motion's first tick; the ball leaves at about
    2 m/s within a few degrees of the robot's heading, and the robot stays up."""
    from match.bench.motion import kicks
    res = kicks()
    for foot in ("left", "right"):
        assert res[f"kick_{foot}_robot_upright"]
        assert res[f"kick_{foot}_motion_to_contact_s"] <= 0.8
        assert res[f"kick_{foot}_ball_speed_mps"] >= 1.9
        assert abs(res[f"kick_{foot}_direction_error_deg"]) < 4.0


def test_safety_drops_stiffness_when_pushed_over():
    h, r = stance_harness()
    r.run(MotionRequest("stand"), 0.5)
    h.push((-60.0, 0.0, 0.0), 0.15)       # a hard shove backwards at the torso
    min_leg_stiffness = 1.0
    states = set()
    for _ in range(150):
        out = r.step(MotionRequest("stand"))
        states.add(out.active_motion)
        min_leg_stiffness = min(min_leg_stiffness, max(out.joint_stiffness))
    assert h.on_ground()
    assert "falling" in states
    assert min_leg_stiffness == 0.0
    assert r.engine.safety.fall_side == "back"


def test_squat_and_back_to_walking_is_smooth():
    h, r = stance_harness()
    for kind, secs in (("squat", 1.5), ("stand", 2.0), ("walk", 2.0), ("squat", 2.0), ("walk", 2.0)):
        for _ in range(int(secs / 0.01)):
            r.step(MotionRequest(kind, walk=(0.15, 0.0, 0.0)))
            assert h.upright() or (kind == "squat" and h.tilt() < math.radians(30))


@pytest.mark.parametrize("side", ["front", "back"])
def test_getup_from_lying_ends_standing(side):
    """Lying limp on the front or back: the safety skill notices, waits for the robot to
    settle, runs the matching get-up, and the walk takes over standing."""
    from robots.motion.sim_harness import EngineRunner, SimHarness
    from robots.motion.engine import MotionEngine
    stance = MotionEngine().stance()
    h = SimHarness(pose=stance, lying=side, yaw=0.7)
    rng = np.random.default_rng(3)
    pose = stance + rng.normal(0.0, 0.05, len(stance))
    for _ in range(100):
        h.step_tick(pose, np.zeros(len(pose)))
    r = EngineRunner(h)
    seen = set()
    for _ in range(1500):
        out = r.step(MotionRequest("stand"))
        seen.add(out.active_motion)
        if out.active_motion == "stand" and h.upright():
            break
    assert f"getup_{side}" in seen
    r.run(MotionRequest("stand"), 1.0)
    assert h.upright()
    assert r.last.active_motion == "stand"


def test_kick_asked_while_walking_stops_first_then_kicks_and_walks_on():
    h, r = stance_harness()
    r.run(MotionRequest("walk", walk=(0.25, 0.0, 0.0)), 2.5)
    kinds = []
    for _ in range(450):
        out = r.step(MotionRequest("kick", kick_foot="right"))
        if not kinds or kinds[-1] != out.active_motion:
            kinds.append(out.active_motion)
        assert h.upright()
    assert kinds[0] == "walk" and "kick_right" in kinds
    assert kinds.index("kick_right") > kinds.index("stand") if "stand" in kinds else True
    r.run(MotionRequest("walk", walk=(0.2, 0.0, 0.0)), 2.0)
    assert h.upright() and r.last.active_motion == "walk"


def test_after_dive_centre_the_robot_gets_back_up():
    h, r = stance_harness()
    r.run(MotionRequest("squat"), 1.5)
    r.run(MotionRequest("dive_centre"), 1.0)
    seen = set()
    for _ in range(1800):
        out = r.step(MotionRequest("stand"))
        seen.add(out.active_motion)
        if out.active_motion == "stand" and h.upright():
            break
    assert "DiveCentre_exit" in seen
    r.run(MotionRequest("stand"), 1.0)
    assert h.upright() and r.last.active_motion == "stand"
