"""The seed's numbers where the other tests read them through the parameters: each is
pinned here once, with its seed value (a change to a default fails here)."""
import math

import pytest

from behaviours.goalie import Goalie, GoalieParams, get_goal_cover_pos
from behaviours.goalie import dive as dive_mod
from behaviours.goalie.dive import DiveSequence
from behaviours.goalie.goalie import head_action_params
from behaviours.goalie.intercept import clear_target
from behaviours.goalie.situation import situation
from behaviours.head_action import HeadActionParams
from boards import DIMS, GOAL_X, board
from robots.motion import request as motion_request

P = GoalieParams()
POSE = (GOAL_X + 0.25, 0.0, 0.0)


def test_head_action_numbers_are_the_seeds_in_seconds():
    h = head_action_params(P)
    assert h == HeadActionParams()
    assert (h.min_balls_visible, h.enemy_near_ball) == (2, pytest.approx(0.9))
    assert h.localise_interval == pytest.approx(60 / 30) and h.localise_interval_our_side == pytest.approx(30 / 30)
    assert h.localise_start == pytest.approx(120 / 30) and h.period == pytest.approx(600 / 30)


def test_dive_threshold_derived_value():
    # 0.55 s side dive to 0.40 m + 0.03 s camera + 0.01 s actuation + 0.033 s frame, rounded up
    assert P.dive_threshold == pytest.approx(0.65)
    assert P.dive_threshold >= 0.55 + 0.03 + 0.01 + 1 / 30


def _shot(t_pass, dest_y=0.5, v=2.0):
    x = v * t_pass - 0.2 * t_pass ** 2
    return board(pose=POSE, ball=(POSE[0] + x, 0.0), ball_velocity_team=(-v, dest_y / t_pass), ball_moving=True)


def test_dive_fires_below_0_65_s():
    assert Goalie(P, DIMS).decide(_shot(0.63)).decision.state == "Dive"
    assert Goalie(P, DIMS).decide(_shot(0.67)).decision.state != "Dive"


def test_side_dive_lies_1_s_then_flicks_1_5_s(monkeypatch):
    monkeypatch.setattr(motion_request, "KINDS", motion_request.KINDS + ("arm_flick",))
    near = situation(board(pose=POSE, ball=(POSE[0] + 0.3, 0.25)), P, DIMS)     # 0.39 m away
    seq = DiveSequence("dive_left", 0.0)
    assert seq.step(0.95, near, "DiveLeft", P, False).sub_state == "DiveLeft"
    assert seq.step(1.05, near, "DiveLeft", P, False).motion.kind == "arm_flick"
    assert seq.step(1.05 + 1.45, near, "DiveLeft", P, False).sub_state == "flick"
    assert seq.step(1.05 + 1.55, near, "DiveLeft", P, False).sub_state == "getup"
    beyond = situation(board(pose=POSE, ball=(POSE[0] + 0.5, 0.0)), P, DIMS)    # 0.50 m away
    assert DiveSequence("dive_left", 0.0).step(1.05, beyond, "DiveLeft", P, False).sub_state == "getup"


def test_centre_block_held_1_s():
    sit = situation(board(pose=POSE, ball=(POSE[0] + 0.5, 0.0)), P, DIMS)
    seq = DiveSequence("dive_centre", 0.0)
    assert seq.step(0.95, sit, "DiveCentre", P, False).motion.kind == "dive_centre"
    assert seq.step(1.05, sit, "DiveCentre", P, False).motion.kind == "stand"


def test_heading_update_is_15_degrees():
    assert DiveSequence("dive_left", 0.0).heading_update(P) == pytest.approx(math.radians(15.0))


def test_clearance_target():
    assert clear_target((GOAL_X + 0.3, 0.6), DIMS, P) == pytest.approx((GOAL_X + 1.8, 0.8 * DIMS.half_width))
    assert clear_target((GOAL_X + 0.3, -0.6), DIMS, P) == pytest.approx((GOAL_X + 1.8, -0.8 * DIMS.half_width))


def test_cover_constants_through_the_goalies_parameters():
    """get_goal_cover_pos's defaults are the goalie's parameter set's."""
    ball = (GOAL_X + 0.05, 1.5)
    assert get_goal_cover_pos(ball, DIMS) == get_goal_cover_pos(ball, DIMS, P)
    assert get_goal_cover_pos((0.0, 0.0), DIMS, P) == pytest.approx((GOAL_X + 0.25, 0.0))
    assert get_goal_cover_pos(ball, DIMS, P)[0] == pytest.approx(GOAL_X + 0.15)
