"""A get-up that has failed takes another way at the next attempt (robots/motion/engine.py,
docs/motion.md, Get-ups against another robot): after a failed back get-up the robot tips
over its legs onto its front (getup_back_over) for the front get-up; after a failed front
get-up the front get-up is mirrored. The engine is stepped by hand with synthetic sensor
frames and a body-state stub; one physics trial shows the way out working against a robot
lying beside."""
from __future__ import annotations

import math

import numpy as np

from robots.interface import CONTROL_DT
from robots.motion import engine as motion_engine
from robots.motion.engine import GETUP_BACK_OVER, GETUP_FRONT_MIRRORED, MotionEngine
from robots.motion.keyframes import load_motion, mirrored
from tests.helpers.motion_rig import RigRobot
from robots.nao.joints import JOINT_NAMES

BACK, FRONT = -math.pi / 2, math.radians(80)




class _Robot(RigRobot):
    def __init__(self, pitch: float, other_way: bool = True) -> None:
        super().__init__(MotionEngine(getup_other_way=other_way), pitch)

    def fall_back(self, motion: str, lying: float) -> None:
        """Play `motion` past its committed time sitting up, then fall back to `lying`."""
        self.body.pitch = 0.0
        for _ in range(int(motion_engine.GETUP_COMMITTED[motion] / CONTROL_DT) + 5):
            assert self.step().active_motion == motion
        self.body.pitch = lying
        for _ in range(100):
            if self.step().active_motion != motion:
                return
        raise AssertionError(f"{motion} was not given up")


def test_the_mirrored_dive_left_is_the_dive_right():
    left, right = load_motion("DiveLeft"), load_motion("DiveRight")
    image = mirrored(left)
    assert [f.kind for f in image.frames] == [f.kind for f in right.frames]
    for a, b in zip(image.frames, right.frames):
        np.testing.assert_allclose(a.values, b.values, atol=1e-9)
        assert a.duration == b.duration


def test_the_mirror_swaps_the_arms_and_negates_the_rolls():
    front = load_motion("getup_front")
    image = mirrored(front)
    i = {n: k for k, n in enumerate(JOINT_NAMES)}
    for a, b in zip(front.frames, image.frames):
        if a.kind != "angles":
            continue
        assert b.values[i["RShoulderPitch"]] == a.values[i["LShoulderPitch"]]
        assert b.values[i["RShoulderRoll"]] == -a.values[i["LShoulderRoll"]]
        assert b.values[i["LHipRoll"]] == -a.values[i["RHipRoll"]]
        assert b.values[i["LHipYawPitch"]] == a.values[i["LHipYawPitch"]]
    # twice mirrored is the motion again
    for a, b in zip(front.frames, mirrored(image).frames):
        np.testing.assert_allclose(a.values, b.values, atol=math.radians(1.0))


def test_after_a_failed_back_getup_the_robot_tips_onto_its_front_for_the_front_getup():
    robot = _Robot(BACK)
    robot.until("getup_back")
    robot.fall_back("getup_back", BACK)
    out = robot.until(GETUP_BACK_OVER, limit_s=2.0)
    assert out.head_free is False
    over = robot.engine.motion(GETUP_BACK_OVER).duration
    robot.body.pitch = FRONT             # it has tipped over onto its front
    robot.until("getup_front", limit_s=over + 2.0)


def test_by_default_a_failed_getup_is_followed_by_the_same_one():
    robot = _Robot(BACK, other_way=False)
    robot.until("getup_back")
    robot.fall_back("getup_back", BACK)
    robot.until("getup_back", limit_s=2.0)
    robot = _Robot(FRONT, other_way=False)
    robot.until("getup_front")
    robot.fall_back("getup_front", FRONT)
    robot.until("getup_front", limit_s=2.0)


def test_the_way_over_that_ends_on_a_side_counts_as_failed():
    robot = _Robot(BACK)
    robot.until("getup_back")
    robot.fall_back("getup_back", BACK)
    robot.until(GETUP_BACK_OVER, limit_s=2.0)
    robot.body.roll, robot.body.pitch = math.radians(85.0), -math.radians(10.0)   # on its side
    over = robot.engine.motion(GETUP_BACK_OVER).duration
    robot.until("getup_back", limit_s=over + 2.0)    # the plain back get-up, not the way over again


def test_after_a_failed_front_getup_the_next_one_is_mirrored_then_the_plain_one_again():
    robot = _Robot(FRONT)
    robot.until("getup_front")
    robot.fall_back("getup_front", FRONT)
    robot.until(GETUP_FRONT_MIRRORED, limit_s=2.0)
    robot.fall_back(GETUP_FRONT_MIRRORED, FRONT)
    robot.until("getup_front", limit_s=2.0)


def test_a_robot_that_stood_up_starts_with_the_plain_getup_again():
    robot = _Robot(BACK)
    robot.until("getup_back")
    robot.fall_back("getup_back", BACK)
    robot.until(GETUP_BACK_OVER, limit_s=2.0)
    robot.body.pitch = 0.0               # up after all: the engine hands over to the walk
    for _ in range(int(10.0 / CONTROL_DT)):
        if robot.step().active_motion == "stand":
            break
    else:
        raise AssertionError("never handed over to the walk")
    robot.body.pitch = BACK              # fallen again, on the back
    robot.until("getup_back", limit_s=3.0)


def test_the_way_over_tips_a_robot_lying_on_its_back_onto_its_front():
    """Physics at the world's 2.5 ms step, with a second robot lying against it (the getups
    bench's nao_lying_left case): getup_back_over ends with the robot lying on its front,
    where the safety skill starts the front get-up."""
    from match.bench import getups
    from robots.motion.keyframes import KeyframePlayer
    from robots.motion.safety import SafetySkill
    from robots.motion.sim_harness import SimHarness
    stance = MotionEngine().stance()
    for yaw in (0.3, 2.0):
        h = SimHarness(pose=stance, lying="back", yaw=yaw, timestep=getups.WORLD_TIMESTEP,
                       extra_bodies=getups._add_nao)
        getups._place_nao(h, "nao_lying_left", "back", yaw, stance)
        for _ in range(100):
            h.step_tick(stance, np.zeros(len(stance)))
        player = KeyframePlayer(MotionEngine().motion(GETUP_BACK_OVER), h.sensor_frame().joint_position,
                                np.zeros(len(stance)))
        while not player.done:
            h.step_tick(*player.step(CONTROL_DT))
        roll, pitch, _ = h.torso_rpy()
        assert SafetySkill.side(roll, pitch) == "front", (yaw, math.degrees(pitch))
        assert h.tilt() > math.radians(40.0), yaw


def _settle(skill, pitch: float, seconds: float = 1.0):
    out = []
    for _ in range(int(seconds / CONTROL_DT)):
        out.append(skill.step(0.0, pitch, (0.0, 0.0, 0.0), CONTROL_DT))
    return out


def test_a_fallen_robot_propped_up_between_upright_and_lying_gets_its_getup():
    from robots.motion.safety import SafetySkill
    skill = SafetySkill()
    _settle(skill, math.radians(80.0), 0.1)           # lying on the front: fallen
    assert skill.state == "fallen"
    decisions = _settle(skill, math.radians(40.0))    # comes to rest folded over its legs
    assert [d.getup for d in decisions if d.getup] == ["getup_front"]
    skill = SafetySkill()
    _settle(skill, -math.radians(80.0), 0.1)
    decisions = _settle(skill, -math.radians(40.0))   # leaning back on another robot
    assert [d.getup for d in decisions if d.getup] == ["getup_back"]


def test_a_robot_tipping_through_the_band_is_not_fallen_before_it_lies():
    from robots.motion.safety import SafetySkill
    skill = SafetySkill()
    decisions = _settle(skill, math.radians(40.0))    # leaning 40 deg, never lying
    assert all(d.getup is None for d in decisions)
    assert skill.state != "fallen"


def test_a_fallen_robot_at_rest_upright_is_no_longer_fallen():
    from robots.motion.safety import SafetySkill
    skill = SafetySkill()
    _settle(skill, math.radians(80.0), 0.1)
    assert skill.state == "fallen"
    _settle(skill, 0.0, 0.2)
    assert skill.state == "ok"


def test_the_goal_cases_put_the_post_or_net_where_they_say():
    """The getups bench's goal cases (goalies down by their posts): the obstacle stands at
    GAP from the lying robot's outline, beside its left arm, beyond its head or its feet."""
    from field.pitch import PitchParams
    from field.presets import CURRENT
    from match.bench import getups
    from robots.motion.sim_harness import SimHarness
    stance = MotionEngine().stance()
    yaw = 0.7
    feet = np.array([math.cos(yaw), math.sin(yaw)])          # on the back, the feet point at yaw
    left = np.array([-math.sin(yaw), math.cos(yaw)])
    want = {"post_beside": (left, getups.HALF_WIDTH), "post_at_head": (-feet, getups.TO_HEAD),
            "post_at_feet": (feet, getups.TO_FEET), "net_beside": (left, getups.HALF_WIDTH)}
    for case, (direction, reach) in want.items():
        h = SimHarness(pose=stance, lying="back", yaw=yaw, timestep=getups.WORLD_TIMESTEP,
                       extra_bodies=getups._obstacle(case, "back", yaw))
        m, d = h.model, h.data
        geom = next(g for g in range(m.ngeom) if m.geom(g).name == "goal_post" or m.body(m.geom_bodyid[g]).name == "goal_net")
        centre = d.geom_xpos[geom][:2]
        along = float(np.dot(centre, direction))
        off = float(np.linalg.norm(centre - along * direction))
        face = CURRENT.field.post_diameter / 2 if case != "net_beside" else PitchParams().net_thickness / 2
        assert abs(along - (reach + getups.GAP + face)) < 1e-6 and off < 1e-6, case
        assert m.geom_priority[geom] == 3, case       # the pitch's goal contact
    assert getups._obstacle("still", "back", yaw) is None

