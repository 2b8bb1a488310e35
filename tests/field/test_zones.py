"""field/zones.py and field/markings.py: regions, goal and out predicates, restart points."""
import pytest

from field.markings import goal_posts, line_segments, penalty_marks
from field.presets import CURRENT, SPL2012
from field.zones import (BallOut, BoundaryLine, SetPlay, ball_in_goal, ball_out, ball_restart,
                         in_centre_circle, in_field, in_goal_area, in_opponent_penalty_area,
                         in_own_goal_area, in_own_half, in_own_penalty_area, in_penalty_area,
                         kick_in_point, on_carpet)

D = CURRENT.field            # 9 x 6 m, lines 50 mm, ball r = 50 mm
R = D.ball_radius


def test_field_includes_its_lines_and_not_the_border():
    assert in_field(D, (4.5, 3.0))
    assert in_field(D, (4.52, 0.0))            # on the goal line's outer half
    assert not in_field(D, (4.53, 0.0))
    assert not in_field(D, (0.0, 3.1))
    assert on_carpet(D, (5.1, 3.6)) and not on_carpet(D, (5.3, 0.0))


def test_goal_and_penalty_areas_current():
    # goal area 0.6 x 2.2 in front of the goal at -x (own goal in the team frame)
    assert in_own_goal_area(D, (-4.2, 0.0))
    assert in_own_goal_area(D, (-3.88, 1.12))      # on its lines (lines belong to the area)
    assert not in_own_goal_area(D, (-3.8, 0.0))
    assert not in_own_goal_area(D, (-4.2, 1.2))
    assert not in_own_goal_area(D, (4.2, 0.0))       # the opponent's goal area
    assert in_goal_area(D, (4.2, 0.0), goal_sign=1)
    # penalty area 1.65 x 4.0
    assert in_own_penalty_area(D, (-3.0, 1.9))
    assert not in_own_penalty_area(D, (-2.8, 0.0))
    assert in_opponent_penalty_area(D, (3.0, -1.9))
    assert not in_penalty_area(D, (3.0, -2.1), goal_sign=1)


def test_2012_penalty_area_is_its_single_box():
    d = SPL2012.field
    assert in_penalty_area(d, (-2.6, 0.0), -1) and in_goal_area(d, (-2.6, 0.0), -1)
    assert not in_penalty_area(d, (-2.3, 0.0), -1)


def test_centre_circle_and_halves():
    assert in_centre_circle(D, (0.0, 0.77)) and not in_centre_circle(D, (0.0, 0.8))
    assert in_own_half(D, (-1.0, 0.0))
    assert not in_own_half(D, (-0.02, 0.0))      # touching the halfway line: no half
    assert not in_own_half(D, (1.0, 0.0))


def test_goal_only_when_entirely_over_the_line_between_posts_under_bar():
    line_out = D.half_length + D.line_width / 2   # goal-side edge of the goal line
    assert ball_in_goal(D, (line_out + R + 0.001, 0.0, R)) == 1
    assert ball_in_goal(D, (-(line_out + R + 0.001), 0.3, R)) == -1
    assert ball_in_goal(D, (line_out + R - 0.001, 0.0, R)) == 0      # touches the line
    assert ball_in_goal(D, (line_out + 0.2, 0.76, R)) == 0            # beside the posts
    assert ball_in_goal(D, (line_out + 0.2, 0.0, 0.85)) == 0          # over the crossbar
    assert ball_in_goal(D, (line_out + 0.2, 0.0, 0.5)) == 1           # in the air, inside
    assert ball_in_goal(D, (line_out + 1.0, 0.0, R)) == 0             # behind the net


def test_goal_is_not_out_and_inside_is_not_out():
    assert ball_out(D, (4.7, 0.0, R)) is None          # in the goal
    assert ball_out(D, (4.5, 3.0, R)) is None          # on the corner of the lines
    assert ball_out(D, (0.0, 3.0 + 0.025 + R - 0.001, R)) is None   # a sliver still over the line


def test_out_over_touch_line_and_where():
    out = ball_out(D, (1.2, 3.2, R))
    assert out == BallOut(BoundaryLine.TOUCH_LEFT, (1.2, 3.025))
    out = ball_out(D, (-2.0, -3.5, R), previous_ball_field=(-1.0, -2.5, R))
    assert out.line is BoundaryLine.TOUCH_RIGHT
    # path from (-1, -2.5) to (-2, -3.5) meets y = -3.025 at x = -1.525
    assert out.crossing_field == pytest.approx((-1.525, -3.025))
    assert out.side_sign == -1 and out.goal_sign == 0


def test_out_over_goal_line_beside_the_goal():
    out = ball_out(D, (4.8, 1.5, R))
    assert out.line is BoundaryLine.GOAL_LINE_POS and out.goal_sign == 1 and out.side_sign == 1
    out = ball_out(D, (-4.9, -2.0, R), previous_ball_field=(-4.4, -2.0, R))
    assert out.line is BoundaryLine.GOAL_LINE_NEG and out.side_sign == -1
    assert out.crossing_field == pytest.approx((-4.525, -2.0))


def test_out_near_a_corner_uses_the_line_crossed_first():
    # the path crosses the touch line (y = 3.025) before the goal line (x = 4.525)
    out = ball_out(D, (4.8, 3.4, R), previous_ball_field=(4.4, 2.9, R))
    assert out.line is BoundaryLine.TOUCH_LEFT
    # this one crosses the goal line (at y = 2.9625) before the touch line
    out = ball_out(D, (4.8, 3.1, R), previous_ball_field=(4.4, 2.9, R))
    assert out.line is BoundaryLine.GOAL_LINE_POS
    assert out.crossing_field == pytest.approx((4.525, 2.9625))


def test_current_rules_restart_points():
    # kick-in: on the touch line where it went out
    out = BallOut(BoundaryLine.TOUCH_LEFT, (1.2, 3.025))
    r = ball_restart(D, out, last_touch_own_goal_sign=-1)
    assert r.set_play is SetPlay.KICK_IN and r.ball_field == (1.2, 3.0)
    assert kick_in_point(D, (6.0, -3.025), -1) == (4.5, -3.0)   # never beyond the corner
    # over the +x goal line by the team defending +x: corner kick at that corner
    out = BallOut(BoundaryLine.GOAL_LINE_POS, (4.525, -2.0))
    r = ball_restart(D, out, last_touch_own_goal_sign=1)
    assert r.set_play is SetPlay.CORNER_KICK and r.ball_field == (4.5, -3.0)
    # by the attackers: goal kick at the goal area's field-side corner on that side
    r = ball_restart(D, out, last_touch_own_goal_sign=-1)
    assert r.set_play is SetPlay.GOAL_KICK and r.ball_field == pytest.approx((3.9, -1.1))
    with pytest.raises(ValueError, match="last_touch_own_goal_sign.*0.*allowed"):
        ball_restart(D, out, last_touch_own_goal_sign=0)


def test_2012_throw_in_points():
    d = SPL2012.field           # 6 x 4 m; throw-in lines 0.4 m inside, 4 m long
    y = d.half_width - 0.4
    # 2012 example 4: blue at midfield kicks over the left line 2 m into the yellow half
    # (here: blue defends -x, yellow half is +x): replaced 1 m behind the robot
    out = BallOut(BoundaryLine.TOUCH_LEFT, (2.0, 2.025))
    r = ball_restart(d, out, last_touch_own_goal_sign=-1, last_kicker_field=(0.0, 1.0))
    assert r.set_play is SetPlay.THROW_IN and r.ball_field == pytest.approx((-1.0, y))
    # example 5: kicked 2 m towards its own goal: 1 m back from where it went out
    out = BallOut(BoundaryLine.TOUCH_LEFT, (-2.0, 2.025))
    assert ball_restart(d, out, -1, (0.0, 1.0)).ball_field == pytest.approx((-2.0, y))
    # never beyond the end of the throw-in line
    out = BallOut(BoundaryLine.TOUCH_RIGHT, (-2.9, -2.025))
    assert ball_restart(d, out, -1).ball_field == pytest.approx((-2.0, -y))
    # over the goal line by a defender: the closest end point of the throw-in line
    out = BallOut(BoundaryLine.GOAL_LINE_POS, (3.025, 1.5))
    assert ball_restart(d, out, 1).ball_field == pytest.approx((2.0, y))
    # by an attacker far up the field: the halfway line
    assert ball_restart(d, out, -1, (2.5, 1.0)).ball_field == pytest.approx((0.0, y))
    # by an attacker in its own half: one metre behind it
    assert ball_restart(d, out, -1, (-0.5, 1.0)).ball_field == pytest.approx((-1.5, y))


def test_markings_geometry():
    names = {s.name for s in line_segments(D)}
    assert {"touch_left", "goal_line_pos", "halfway", "goal_area_pos_front",
            "penalty_area_neg_front"} <= names
    seg = next(s for s in line_segments(D) if s.name == "penalty_area_pos_front")
    assert seg.start[0] == pytest.approx(4.5 - 1.65) and seg.length == pytest.approx(4.0)
    assert penalty_marks(D) == [(pytest.approx(3.2), 0.0), (pytest.approx(-3.2), 0.0)]
    posts = goal_posts(D)
    assert len(posts) == 4
    inner = [abs(p.centre[1]) - p.radius for p in posts]
    assert inner == pytest.approx([0.75] * 4)   # inner faces 1.5 m apart
    assert not any(s.name.startswith("penalty_area") for s in line_segments(SPL2012.field))


def test_ball_path_at_goal_line():
    from field.zones import ball_path_at_goal_line
    dims = CURRENT.field
    y, length = ball_path_at_goal_line(dims, (3.5, 0.0), (2.0, 0.5), 1)
    assert y == pytest.approx(0.25) and length == pytest.approx((1.0 + 0.25 ** 2) ** 0.5)
    assert ball_path_at_goal_line(dims, (3.5, 0.0), (-2.0, 0.5), 1) is None      # rolling away
    assert ball_path_at_goal_line(dims, (3.5, 0.0), (0.0, 0.5), 1) is None       # along the line
    y, _ = ball_path_at_goal_line(dims, (-3.5, 0.2), (-1.0, 0.0), -1)
    assert y == pytest.approx(0.2)
