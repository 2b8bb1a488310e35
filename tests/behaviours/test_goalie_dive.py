"""Seed 5.7.1 dive detection (steps 1, 2 and 4) and 5.7.2's sequence after the dive."""
import dataclasses
import math

import pytest

from behaviours.goalie import Goalie, GoalieParams, ball_time_to_pass_goalie
from behaviours.goalie import dive as dive_mod
from behaviours.goalie.dive import DiveSequence, choose_dive, dive_check
from behaviours.goalie.situation import situation
from boards import DIMS, GOAL_X, POST_Y, board

P = GoalieParams()
POSE = (GOAL_X + 0.25, 0.0, 0.0)


# ---- step 1: ballTimeToPassGoalie -------------------------------------------------------

def test_step1_quadratic_with_carpet_deceleration():
    # 2 m ahead at 2 m/s towards the goalie, a = 0.4 m/s^2: 2 = 2t - 0.2 t^2
    t = ball_time_to_pass_goalie((2.0, 0.0), (-2.0, 0.0), True)
    assert t == pytest.approx((2.0 - math.sqrt(4.0 - 1.6)) / 0.4)
    assert t > 2.0 / 2.0                                   # slower than without deceleration
    assert ball_time_to_pass_goalie((2.0, 0.0), (-2.0, 0.0), True, deceleration=0.0) == pytest.approx(1.0)
    assert ball_time_to_pass_goalie((2.0, 0.0), (-2.0, 0.0), True, deceleration=0.5) != pytest.approx(t)


def test_step1_ball_moving_gate():
    assert ball_time_to_pass_goalie((2.0, 0.0), (-2.0, 0.0), False) == math.inf


def test_step1_determinant_a_ball_that_stops_short_never_passes():
    # v^2 = 2 a x exactly reaches the goalie; a little slower stops in front of it
    x = 1.0
    v = math.sqrt(2 * 0.4 * x) + 1e-9
    assert ball_time_to_pass_goalie((x, 0.0), (-v, 0.0), True) == pytest.approx(v / 0.4, rel=1e-3)
    assert ball_time_to_pass_goalie((x, 0.0), (-(v - 0.01), 0.0), True) == math.inf


def test_step1_rolling_away_or_behind_never_passes():
    assert ball_time_to_pass_goalie((0.2, 0.0), (1.0, 0.0), True) == math.inf
    assert ball_time_to_pass_goalie((-0.3, 0.0), (-1.0, 0.0), True) == math.inf


# ---- step 2: destY, the post and the 3000 mm checks -------------------------------------

def _check(ball_rel, vel_rel, params=P):
    ball_team = (POSE[0] + ball_rel[0], POSE[1] + ball_rel[1])
    b = board(pose=POSE, ball=ball_team, ball_velocity_team=vel_rel, ball_moving=True)
    return dive_check(situation(b, params, DIMS), params)


def test_step2_dest_y_projects_the_ball_sideways():
    c = _check((2.0, 0.2), (-2.0, 0.1))
    t = ball_time_to_pass_goalie((2.0, 0.2), (-2.0, 0.1), True)
    assert c.time == pytest.approx(t) and c.dest_y == pytest.approx(0.2 + 0.1 * t)


def test_step2_beyond_1_1_times_the_post_no_dive():
    t = ball_time_to_pass_goalie((2.0, 0.0), (-2.0, 0.0), True)
    inside = POST_Y * 1.1 - 0.01
    outside = POST_Y * 1.1 + 0.01
    assert _check((2.0, 0.0), (-2.0, inside / t)).time < math.inf
    wide = _check((2.0, 0.0), (-2.0, outside / t))
    assert wide.time == math.inf and wide.label == "5.7.1.2:wide"
    assert _check((2.0, 0.0), (-2.0, (POST_Y * 1.05) / t)).time < math.inf   # the 1.1 leniency


def test_step2_balls_beyond_3000_mm_are_ignored():
    assert _check((2.95, 0.0), (-4.0, 0.0)).time < math.inf
    far = _check((3.05, 0.0), (-4.0, 0.0))
    assert far.time == math.inf and far.label == "5.7.1.2:far"


# ---- step 4: which dive ------------------------------------------------------------------

def test_step4_dive_centre_within_280_mm():
    assert choose_dive(0.27, -1.0, P) == "dive_centre"
    assert choose_dive(-0.27, -1.0, P) == "dive_centre"
    assert choose_dive(0.29, -1.0, P) == "dive_left"
    assert choose_dive(-0.29, -1.0, P) == "dive_right"


def test_step4_dive_centre_when_the_ball_rolls_away_from_the_goal():
    assert choose_dive(0.6, 0.05, P) == "dive_centre"
    assert choose_dive(0.6, -0.05, P) == "dive_left"


# ---- threshold and the state machine ---------------------------------------------------

def _shot(dest_y, t_pass, vel_x_team=-2.0):
    """A board whose ball passes the goalie in `t_pass` s at `dest_y`."""
    # pick x so that the quadratic gives t_pass for speed 2 m/s
    v = -vel_x_team
    x = v * t_pass - 0.5 * 0.4 * t_pass ** 2
    vy = dest_y / t_pass
    return board(pose=POSE, ball=(POSE[0] + x, 0.0), ball_velocity_team=(vel_x_team, vy), ball_moving=True,
                 visible=2)


def test_dive_threshold_triggers_the_matching_dive():
    for dest_y, kind, sub in ((0.5, "dive_left", "DiveLeft"), (-0.5, "dive_right", "DiveRight"),
                              (0.1, "dive_centre", "DiveCentre")):
        g = Goalie(P, DIMS)
        out = g.decide(_shot(dest_y, P.dive_threshold - 0.02))
        assert out.decision.state == "Dive" and out.motion.kind == kind and out.decision.sub_state == sub
        assert out.decision.values["dive"] == kind
    g = Goalie(P, DIMS)
    assert g.decide(_shot(0.5, P.dive_threshold + 0.02)).decision.state != "Dive"


def test_side_dive_then_flick_when_available_then_getup_and_heading_update(monkeypatch):
    p = P
    g = Goalie(p, DIMS)
    out = g.decide(_shot(0.5, 0.5))
    assert out.motion.kind == "dive_left"
    lying = dict(pose=POSE, ball=(POSE[0] + 0.1, 0.3), visible=1, active_motion="DiveLeft")
    out = g.decide(board(now=10.0 + p.dive_side_time - 0.05, **lying))
    assert out.motion.kind == "dive_left" and out.decision.sub_state == "DiveLeft"
    # without an arm_flick motion the goalie goes straight to the get-up
    monkeypatch.setattr(dive_mod, "arm_flick_available", lambda: False)
    out = g.decide(board(now=10.0 + p.dive_side_time + 0.05, **lying))
    assert out.motion.kind == "stand" and out.decision.sub_state == "getup"
    assert out.decision.values["dive_heading_update"] == pytest.approx(p.dive_heading_update)
    assert g.dive_heading_update == pytest.approx(math.radians(15.0))
    out = g.decide(board(now=12.0, fallen=True, active_motion="getup_back", **{k: v for k, v in lying.items() if k != "active_motion"}))
    assert out.decision.state == "Dive" and out.decision.sub_state == "getup"
    out = g.decide(board(now=22.0, active_motion="stand", **{k: v for k, v in lying.items() if k != "active_motion"}))
    assert out.decision.state != "Dive"


def test_arm_flick_when_the_ball_lies_within_arm_reach(monkeypatch):
    monkeypatch.setattr(dive_mod, "arm_flick_available", lambda: True)
    seq = DiveSequence("dive_right", 0.0)
    near = situation(board(pose=POSE, ball=(POSE[0] + 0.2, -0.3)), P, DIMS)
    far = situation(board(pose=POSE, ball=(POSE[0] + 0.5, -0.5)), P, DIMS)
    assert seq.step(P.dive_side_time - 0.1, near, "DiveRight", P, False).sub_state == "DiveRight"
    if "arm_flick" in dive_mod.motion_request.KINDS:
        step = seq.step(P.dive_side_time + 0.1, near, "DiveRight", P, False)
        assert step.sub_state == "flick" and step.motion.kind == "arm_flick"
    else:
        with pytest.raises(ValueError):        # the motion kind does not exist yet
            seq.step(P.dive_side_time + 0.1, near, "DiveRight", P, False)
    seq2 = DiveSequence("dive_right", 0.0)
    assert seq2.step(P.dive_side_time + 0.1, far, "DiveRight", P, False).sub_state == "getup"
    assert seq2.heading_update(P) == pytest.approx(-P.dive_heading_update)


def test_centre_block_is_held_while_the_ball_still_comes():
    sit = situation(board(pose=POSE, ball=(POSE[0] + 0.5, 0.0)), P, DIMS)
    seq = DiveSequence("dive_centre", 0.0)
    assert seq.step(P.dive_centre_hold - 0.1, sit, "DiveCentre", P, False).motion.kind == "dive_centre"
    assert seq.step(P.dive_centre_hold + 0.5, sit, "DiveCentre", P, True).motion.kind == "dive_centre"
    step = seq.step(P.dive_centre_hold + 0.6, sit, "DiveCentre", P, False)
    assert step.motion.kind == "stand" and step.sub_state == "getup" and not step.done
    assert seq.heading_update(P) == 0.0


def test_dive_threshold_is_a_parameter():
    slow = dataclasses.replace(P, dive_threshold=1.0)
    g = Goalie(slow, DIMS)
    assert g.decide(_shot(0.5, 0.9)).decision.state == "Dive"


def test_step3_the_dive_is_decided_on_robot_relative_information_alone():
    from robots.representations import PoseModel
    shot = _shot(0.5, 0.4)
    wrong = _shot(0.5, 0.4)
    wrong.estimate = msgspec_replace(wrong.estimate, pose=PoseModel(pose_team=(1.0, 2.0, 2.5), is_lost=False))
    none = _shot(0.5, 0.4)
    none.estimate = msgspec_replace(none.estimate, pose=PoseModel())          # no pose at all, lost
    kinds = {Goalie(P, DIMS).decide(b).motion.kind for b in (shot, wrong, none)}
    assert kinds == {"dive_left"}


def msgspec_replace(struct, **changes):
    import msgspec
    return msgspec.structs.replace(struct, **changes)


# ---- not in the seed: no dive at a goalward ball that stops short of the goal line -------

def _slow_ball(speed, goalie_x=GOAL_X + 0.8, ball_ahead=0.3, **kwargs):
    """The goalie out of its goal (Intercept), a slow ball rolling straight at it."""
    pose = (goalie_x, 0.0, 0.0)
    return board(pose=pose, ball=(goalie_x + ball_ahead, 0.1), ball_velocity_team=(-speed, 0.3 * speed),
                 ball_moving=True, visible=2, **kwargs)


def test_ball_stop_x_is_v_squared_over_2a_along_its_path():
    assert dive_mod.ball_stop_x((0.0, 0.0), (-1.0, 0.0), 0.4) == pytest.approx(-1.25)
    assert dive_mod.ball_stop_x((0.0, 0.0), (-0.6, 0.8), 0.5) == pytest.approx(-0.6)   # 1 m along (-0.6, 0.8)


def test_no_dive_at_a_slow_ball_that_stops_before_the_goal_line():
    # 0.7 m/s stops 0.64 m further on, 0.46 m in front of the line: it passes the goalie's
    # lateral line within the threshold but never the goal line
    b = _slow_ball(0.7)
    c = dive_check(situation(b, P, DIMS), P)
    assert c.raw_time < P.dive_threshold
    assert c.time == math.inf and c.label == "5.7.1.2:stops"
    assert Goalie(P, DIMS).decide(b).decision.state != "Dive"


def test_a_ball_that_reaches_the_goal_line_is_still_dived_at():
    # 1.4 m/s stops 2.45 m further on, behind the goal line
    b = _slow_ball(1.4, ball_ahead=0.8)
    c = dive_check(situation(b, P, DIMS), P)
    assert c.label == "5.7.1.2:ok" and c.time < P.dive_threshold
    assert Goalie(P, DIMS).decide(b).decision.state == "Dive"


def test_the_stop_check_can_be_switched_off_and_its_margin_moved():
    b = _slow_ball(0.7)
    off = dataclasses.replace(P, dive_stop_check=False)
    assert dive_check(situation(b, off, DIMS), off).label == "5.7.1.2:ok"
    # the ball stops 0.46 m before the line: a margin of 1 m counts that as a threat
    wide = dataclasses.replace(P, dive_stop_margin=1.0)
    assert dive_check(situation(b, wide, DIMS), wide).label == "5.7.1.2:ok"


def test_the_stop_check_needs_a_pose_and_leaves_balls_rolling_away_to_step_4():
    from robots.representations import PoseModel
    lost = _slow_ball(0.7, lost=True)
    assert dive_check(situation(lost, P, DIMS), P).label != "5.7.1.2:stops"
    # a goalie facing its own goal, the ball rolling away from the goal towards it
    pose = (GOAL_X + 1.5, 0.0, math.pi)
    away = board(pose=pose, ball=(GOAL_X + 1.0, 0.0), ball_velocity_team=(0.8, 0.0), ball_moving=True, visible=2)
    assert dive_check(situation(away, P, DIMS), P).label == "5.7.1.2:ok"
