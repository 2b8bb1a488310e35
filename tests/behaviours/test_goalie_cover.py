"""Seed 5.5.1 getGoalCoverPos (every step) and CoverGoal's walk (step 5), plus the
properties the cover position keeps for any ball on the pitch."""
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from behaviours.goalie import GoalieParams, get_goal_cover_pos
from behaviours.goalie.cover_goal import cover_goal
from behaviours.goalie.situation import situation
from boards import DIMS, GOAL_X, POST_Y, board
from field import zones
from field.presets import preset

P = GoalieParams()


def seed_cover(ball, post_y=POST_Y, goal_x=GOAL_X, skew_deg=10.0):
    """Steps 2-3 written out once more from the seed's symbols (an independent check)."""
    bx, by = ball
    m = by / (bx - goal_x)
    mb = -1.0 / m
    mb = math.tan(math.atan(mb) + math.copysign(math.radians(skew_deg), m))
    c = by - m * bx
    d = math.copysign(post_y, by) - mb * goal_x
    x = (d - c) / (m - mb)
    return x, m * x + c


def test_step1_ball_near_the_goal_line_uses_the_post_position():
    x, y = get_goal_cover_pos((GOAL_X + 0.05, 1.5), DIMS)
    assert y == pytest.approx(POST_Y + 0.05)
    assert x == pytest.approx(GOAL_X + 0.15)          # GOAL_X + 100 mm, then step 4's cap
    x, y = get_goal_cover_pos((GOAL_X + 0.05, -1.5), DIMS)
    assert y == pytest.approx(-(POST_Y + 0.05))
    # just beyond 100 mm the gradient is used (y no longer the post's)
    _, y = get_goal_cover_pos((GOAL_X + 0.11, 1.5), DIMS)
    assert y != pytest.approx(POST_Y + 0.05)


def test_step1_ball_on_the_goal_axis_stands_250_mm_out():
    assert get_goal_cover_pos((0.0, 0.0005), DIMS) == pytest.approx((GOAL_X + 0.25, 0.0))
    x, _ = get_goal_cover_pos((0.0, 0.0015), DIMS)    # beyond 1 mm: the seed's line of cover
    assert x != pytest.approx(GOAL_X + 0.25)


@pytest.mark.parametrize("ball", [(-3.0, 1.0), (0.0, -2.0), (2.0, 2.5), (-4.0, -0.5)])
def test_steps2_3_skewed_line_of_cover_meets_the_midline(ball):
    x, y = get_goal_cover_pos(ball, DIMS)
    assert (x, y) == pytest.approx(seed_cover(ball), abs=1e-9)
    # on the midline from the ball to the goal centre
    assert y * (ball[0] - GOAL_X) == pytest.approx(ball[1] * (x - GOAL_X), abs=1e-9)


def test_step2_the_skew_pushes_the_cover_forward_by_ten_degrees():
    ball = (-3.0, 1.0)
    x, _ = get_goal_cover_pos(ball, DIMS)
    assert x > seed_cover(ball, skew_deg=0.0)[0] + 0.05
    assert x == pytest.approx(seed_cover(ball, skew_deg=10.0)[0])
    assert x != pytest.approx(seed_cover(ball, skew_deg=12.0)[0])


def test_step3_line_of_cover_goes_through_the_post_on_the_balls_side():
    x, y = get_goal_cover_pos((-3.0, -1.0), DIMS)
    assert (x, y) == pytest.approx(seed_cover((-3.0, -1.0)))
    assert y < 0
    # through the 2012 posts (1.4 m inner width) the point differs
    dims12 = preset("spl2012").field
    post12 = dims12.goal_inner_width / 2 + dims12.post_diameter / 2
    x12, _ = get_goal_cover_pos((-2.0, 1.0), dims12)
    assert x12 == pytest.approx(seed_cover((-2.0, 1.0), post_y=post12, goal_x=-dims12.half_length)[0])


def test_step4_cap_150_mm_before_the_goal_line():
    ball = (GOAL_X + 0.2, 2.5)                        # steep: the uncapped point is behind the cap
    assert seed_cover(ball)[0] - GOAL_X < 0.15
    x, y = get_goal_cover_pos(ball, DIMS)
    assert x == pytest.approx(GOAL_X + 0.15)
    assert y == pytest.approx(seed_cover(ball)[1])    # y from the uncapped x


def test_step5_cover_walk_flags():
    near = situation(board(pose=(GOAL_X + 0.3, 0.1, 0.0), ball=(-3.0, 1.0)), P, DIMS)
    plan = cover_goal(near, P, DIMS)
    cx, cy = get_goal_cover_pos((-3.0, 1.0), DIMS)
    assert plan.target[:2] == pytest.approx((cx, cy))
    assert plan.keep_facing is True
    assert plan.use_avoidance is False                 # in the own goal area
    assert plan.urgency == pytest.approx(0.6)          # within 300 mm
    assert plan.target[2] == pytest.approx(math.atan2(1.0 - cy, -3.0 - cx))
    far = situation(board(pose=(GOAL_X + 1.2, 1.5, 0.0), ball=(-3.0, 1.0)), P, DIMS)
    plan = cover_goal(far, P, DIMS)
    assert plan.urgency == 1.0 and plan.use_avoidance is True
    edge = situation(board(pose=(cx + 0.29, cy, 0.0), ball=(-3.0, 1.0)), P, DIMS)
    assert cover_goal(edge, P, DIMS).urgency == pytest.approx(0.6)
    edge = situation(board(pose=(cx + 0.31, cy, 0.0), ball=(-3.0, 1.0)), P, DIMS)
    assert cover_goal(edge, P, DIMS).urgency == 1.0


PITCH = preset("current").field
balls = st.tuples(st.floats(-PITCH.half_length, PITCH.half_length),
                  st.floats(-PITCH.half_width, PITCH.half_width))


@settings(max_examples=500, deadline=None)
@given(balls, st.sampled_from(["current", "spl2012"]))
def test_cover_position_properties(ball, name):
    dims = preset(name).field
    ball = (max(-dims.half_length, min(dims.half_length, ball[0])),
            max(-dims.half_width, min(dims.half_width, ball[1])))
    goal_x = -dims.half_length
    x, y = get_goal_cover_pos(ball, dims)
    assert zones.in_own_goal_area(dims, (x, y))
    assert x - goal_x >= 0.15 - 1e-12
    if x - goal_x > 0.15 + 1e-9:                       # the cap did not move it
        if abs(ball[1]) < 0.001:                       # on the axis at the seed's 1 mm resolution
            assert y == 0.0
        else:
            cross = y * (ball[0] - goal_x) - ball[1] * (x - goal_x)
            assert abs(cross) / math.hypot(ball[0] - goal_x, ball[1]) < 1e-6   # m off the line
