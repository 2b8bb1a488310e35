"""The walk engine's pure parts: the seed's lift function, ramps, the acceleration bend,
odometry, the coronal stabilisation's wait and its FSR fault handling."""
import math

import numpy as np
import pytest

from robots.motion.walk_engine import (PARAMETER_SETS, WalkEngine, WalkParameters, WalkSensors,
                                       lift_fraction)

STILL = WalkSensors((0.0, 0.0, 0.0), (0.0, 0.0, 9.81), (6.5,) * 4, (6.5,) * 4)


def test_lift_function_is_the_seeds_skewed_sinusoid():
    xs = np.linspace(0.0, 1.0, 201)
    ls = np.array([lift_fraction(x) for x in xs])
    assert ls[0] == 0.0 and ls[-1] == 0.0 and ls.max() <= 1.0
    assert 0.55 <= xs[ls.argmax()] <= 0.65          # peak near x = 0.6 (seed 4.6.2)
    assert lift_fraction(0.3) == pytest.approx(math.cos((0.3 - math.pi) * 5) / 2 + 0.5)
    assert lift_fraction(0.8) == pytest.approx(math.cos((0.8 - math.pi / 2.2) * 7.6) / 2 + 0.5)
    # skewed: the foot comes down in the last 40 % of the step
    assert lift_fraction(0.3) < lift_fraction(0.7)


def test_parameter_sets_of_seed_4_6_1():
    p = WalkParameters()
    assert p.step_period == 0.5 and p.knee_bend == pytest.approx(math.radians(20))
    fast = p.with_set("fast2011")
    assert fast.step_period == 0.38 and fast.knee_bend == pytest.approx(math.radians(40))
    assert set(PARAMETER_SETS) == {"walk2012", "fast2011", "conservative2011"}


def _ticks_to_reach(params, target):
    eng = WalkEngine(params)
    for i in range(1000):
        eng.step(target, 1.0, STILL, 0.01)
        if abs(eng.forward - target[0]) < 1e-9:
            return i * 0.01
    return math.inf


def test_the_fast_ramp_and_the_acceleration_bend_are_separate_switches():
    full = (WalkParameters().max_forward, 0.0, 0.0)
    fast = _ticks_to_reach(WalkParameters(), full)
    slow = _ticks_to_reach(WalkParameters(fast_ramp=False), full)
    assert fast < slow
    assert slow == pytest.approx(2.2, abs=0.3)        # the 2010-2011 ramp of seed 4.2.1
    # the bend off leaves the ramp as it is (the ablation's fast ramp without the bend)
    assert _ticks_to_reach(WalkParameters(acceleration_bend=False), full) == fast


def test_no_bend_is_left_in_the_hips_after_a_slow_walk_stops():
    """The step that ramps a slow walk down to a stop sets a bend for its change and no step
    follows to clear it: once standing, the bend returns to zero."""
    eng = WalkEngine()
    for _ in range(300):
        eng.step((0.02, 0.0, 0.0), 1.0, STILL, 0.01)
    for _ in range(400):
        eng.step((0.0, 0.0, 0.0), 1.0, STILL, 0.01)
    assert eng.walking is False
    assert abs(eng.to_fall) < math.radians(0.01)


def test_each_arm_swings_against_its_own_leg():
    """seed 4.4: the arms counter-balance the legs; the left arm comes forward (smaller
    shoulder pitch) while the left foot is behind its hip."""
    from robots.motion.walk_engine import ARM_POSE
    from robots.nao.joints import JOINT_INDEX
    eng = WalkEngine()
    seen = 0
    for _ in range(300):
        out = eng.step((0.3, 0.0, 0.0), 1.0, STILL, 0.01)
        xl, xr = eng.feet.xl, eng.feet.xr
        if abs(xl) > 0.01:
            seen += 1
            l_fwd = out.targets[JOINT_INDEX["LShoulderPitch"]] < ARM_POSE["LShoulderPitch"]
            r_fwd = out.targets[JOINT_INDEX["RShoulderPitch"]] < ARM_POSE["RShoulderPitch"]
            assert l_fwd == (xl < 0) and r_fwd == (xr < 0)
    assert seen > 50


def test_acceleration_bend_leans_into_the_acceleration():
    eng = WalkEngine()
    offs = []
    for _ in range(40):
        eng.step((0.3, 0.0, 0.0), 1.0, STILL, 0.01)
        offs.append(eng.to_fall)
    assert min(offs) < -math.radians(0.5)              # hip pitch more negative: torso forward
    eng2 = WalkEngine(WalkParameters(acceleration_bend=False))
    for _ in range(40):
        eng2.step((0.3, 0.0, 0.0), 1.0, STILL, 0.01)
    assert eng2.to_fall == 0.0


def test_odometry_integrates_to_the_commanded_travel():
    eng = WalkEngine(WalkParameters(cop_wait=False, odometry_scale=(1.0, 1.0, 1.0)))
    total = np.zeros(3)
    for _ in range(800):
        out = eng.step((0.2, 0.0, 0.0), 1.0, STILL, 0.01)
        total += out.odometry
    # ramped up in about a second, then 0.2 m/s
    assert 1.2 < total[0] < 1.6 and abs(total[1]) < 1e-9 and abs(total[2]) < 1e-9
    eng = WalkEngine(WalkParameters(cop_wait=False, odometry_scale=(1.0, 1.0, 1.0)))
    yaw = 0.0
    for _ in range(600):
        yaw += eng.step((0.0, 0.0, 0.8), 1.0, STILL, 0.01).odometry[2]
    assert 3.0 < yaw < 4.8


def test_waits_for_the_centre_of_pressure_then_releases():
    """seed 4.6.4: at the end of a step the support switches only when the CoP has moved,
    or after max_double_support when it never does."""
    p = WalkParameters()
    eng = WalkEngine(p)
    eng.step((0.2, 0.0, 0.0), 1.0, STILL, 0.01)
    first = eng.support
    # all the weight stays on the current support foot
    heavy = WalkSensors((0, 0, 0), (0, 0, 9.81), (13.0,) * 4 if first == "left" else (0.0,) * 4,
                        (0.0,) * 4 if first == "left" else (13.0,) * 4)
    ticks = 0
    while eng.support == first:
        eng.step((0.2, 0.0, 0.0), 1.0, heavy, 0.01)
        ticks += 1
    step_ticks = round(p.step_period / 2 / 0.01)
    assert ticks * 0.01 == pytest.approx(step_ticks * 0.01 + p.max_double_support, abs=0.03)
    # with the weight moved across it switches on time
    eng = WalkEngine(p)
    eng.step((0.2, 0.0, 0.0), 1.0, STILL, 0.01)
    first = eng.support
    moved = WalkSensors((0, 0, 0), (0, 0, 9.81), (0.0,) * 4 if first == "left" else (13.0,) * 4,
                        (13.0,) * 4 if first == "left" else (0.0,) * 4)
    ticks = 0
    while eng.support == first:
        eng.step((0.2, 0.0, 0.0), 1.0, moved, 0.01)
        ticks += 1
    assert ticks <= step_ticks + 1


def test_a_stuck_fsr_foot_is_ignored_instead_of_pausing_the_walk():
    """The seed's unsolved case: a malfunctioning foot sensor reports a constant value.
    The health check flags it and the weight is judged from the other foot alone."""
    eng = WalkEngine()
    rng = np.random.default_rng(0)
    for i in range(300):
        # left foot stuck at a plausible constant, right foot alive and carrying half the weight
        s = WalkSensors((0, 0, 0), (0, 0, 9.81), (5.0, 5.0, 5.0, 5.0),
                        tuple(6.5 + rng.normal(0, 0.3, 4)))
        eng.step((0.2, 0.0, 0.0), 1.0, s, 0.01)
    assert eng.fsr_health.ok == [False, True]
    # a dead foot (reads nothing while the other reads half the weight) is flagged too
    eng = WalkEngine()
    for i in range(100):
        s = WalkSensors((0, 0, 0), (0, 0, 9.81), (0.0,) * 4, tuple(6.5 + rng.normal(0, 0.3, 4)))
        eng.step((0.2, 0.0, 0.0), 1.0, s, 0.01)
    assert eng.fsr_health.ok[0] is False


def test_walk_stops_with_feet_together():
    eng = WalkEngine()
    for _ in range(300):
        eng.step((0.2, 0.05, 0.3), 1.0, STILL, 0.01)
    for _ in range(400):
        out = eng.step((0.0, 0.0, 0.0), 1.0, STILL, 0.01)
    assert out.standing and not eng.walking
    f = eng.feet
    assert max(abs(v) for v in (f.xl, f.xr, f.yl, f.yr, f.yaw)) < 1e-4


def test_arm_stiffness_defaults_and_limp_on_arm_collision():
    eng = WalkEngine()
    out = eng.step((0.1, 0, 0), 1.0, STILL, 0.01)
    from robots.nao.joints import JOINT_INDEX as I
    assert out.stiffness[I["LShoulderPitch"]] == pytest.approx(0.10)   # seed 4.4
    assert out.stiffness[I["RElbowRoll"]] == pytest.approx(0.30)
    # an arm held far from its target (an obstacle) -> arms limp
    q = list(out.targets)
    q[I["LShoulderPitch"]] += 0.8
    blocked = WalkSensors((0, 0, 0), (0, 0, 9.81), (6.5,) * 4, (6.5,) * 4, joint_position=tuple(q))
    limp = False
    for _ in range(60):
        o = eng.step((0.1, 0, 0), 1.0, blocked, 0.01)
        limp = limp or o.arms_limp
    assert limp and o.stiffness[I["LShoulderPitch"]] == 0.0


def test_the_combined_request_is_clamped_to_the_diamond_or_on_request_an_ellipsoid():
    p = WalkParameters()
    assert p.command_clamp == "diamond"
    diag = (p.max_forward, p.max_left, 0.0)
    assert WalkEngine(p)._clip_request(diag, 1.0) == pytest.approx((0.5 * p.max_forward, 0.5 * p.max_left, 0.0))
    eng = WalkEngine(WalkParameters(command_clamp="ellipsoid"))
    f, l, t = eng._clip_request(diag, 1.0)
    assert (f / p.max_forward) ** 2 + (l / p.max_left) ** 2 == pytest.approx(1.0)
    assert f == pytest.approx(p.max_forward / math.sqrt(2.0)) and t == 0.0
    for clamp in ("diamond", "ellipsoid"):
        eng = WalkEngine(WalkParameters(command_clamp=clamp))
        # along one axis both clamps leave the limit as it is
        assert eng._clip_request((0.0, 0.0, 2.0 * p.max_turn), 1.0) == pytest.approx((0.0, 0.0, p.max_turn))
        # inside the volume nothing changes; the urgency scales first
        assert eng._clip_request((0.1, 0.03, 0.2), 1.0) == pytest.approx((0.1, 0.03, 0.2))
        assert eng._clip_request(diag, 0.5) == pytest.approx((0.5 * p.max_forward, 0.5 * p.max_left, 0.0))
    with pytest.raises(ValueError, match="command_clamp: 'square' is not allowed; allowed: ellipsoid, diamond"):
        WalkParameters(command_clamp="square")
