"""Seed 5.3 ReturnOrigin, step by step: each test sits on both sides of its constant."""
import pytest

from behaviours.goalie import GoalieParams
from behaviours.goalie.return_origin import my_distance_to_goal, origin_pose, return_origin
from behaviours.goalie.situation import situation
from boards import DIMS, GOAL_X, POST_Y, board

P = GoalieParams()
ORIGIN_X = GOAL_X + 0.25


def plan(pose, ball=(-2.0, 0.0)):
    return return_origin(situation(board(pose=pose, ball=ball), P, DIMS), P, DIMS)


def test_origin_is_250_mm_in_front_of_the_goal_centre_facing_the_field():
    assert origin_pose(DIMS, P) == pytest.approx((GOAL_X + 0.25, 0.0, 0.0))
    sit = situation(board(pose=(ORIGIN_X + 0.3, 0.4, 0.0)), P, DIMS)
    assert my_distance_to_goal(sit, DIMS, P) == pytest.approx(0.5)


def test_step1_keep_facing_only_within_1000_mm_of_the_goal():
    assert plan((ORIGIN_X + 0.95, 0.0, 0.0)).keep_facing is True
    assert plan((ORIGIN_X + 1.05, 0.0, 0.0)).keep_facing is False


def test_step2_target_moves_400_mm_out_while_beside_the_posts():
    beside = plan((GOAL_X - 0.1, POST_Y + 0.45, 0.0))     # |y| - 400 mm beyond the post
    assert beside.target[0] == pytest.approx(ORIGIN_X + 0.4)
    assert beside.target[1] == 0.0
    inside = plan((GOAL_X - 0.1, POST_Y + 0.35, 0.0))     # within 400 mm of the post's y
    assert inside.target[0] == pytest.approx(ORIGIN_X)
    right = plan((GOAL_X - 0.1, -(POST_Y + 0.45), 0.0))   # either side
    assert right.target[0] == pytest.approx(ORIGIN_X + 0.4)


def test_step3_urgency_drops_to_0_6_within_300_mm():
    assert plan((ORIGIN_X + 0.25, 0.0, 0.0)).urgency == pytest.approx(0.6)
    assert plan((ORIGIN_X + 0.35, 0.0, 0.0)).urgency == 1.0
