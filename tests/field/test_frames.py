"""field/frames.py: every conversion, against hand-worked cases and as round trips."""
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from field.frames import (point_field_to_rel, point_field_to_team, point_rel_to_field,
                          point_team_to_field, pose_compose, pose_field_to_rel, pose_field_to_team,
                          pose_inverse, pose_rel_to_field, pose_team_to_field, vector_field_to_rel,
                          vector_field_to_team, vector_rel_to_field, wrap_angle)

coord = st.floats(-20, 20, allow_nan=False)
angle = st.floats(-10, 10, allow_nan=False)
pose = st.tuples(coord, coord, angle)
point = st.tuples(coord, coord)


def close_pose(a, b, tol=1e-9):
    return (math.isclose(a[0], b[0], abs_tol=tol) and math.isclose(a[1], b[1], abs_tol=tol)
            and abs(wrap_angle(a[2] - b[2])) < tol)


def test_wrap_angle_range_and_values():
    assert wrap_angle(0.0) == 0.0
    assert wrap_angle(math.pi) == pytest.approx(-math.pi)
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert wrap_angle(-3 * math.pi / 2) == pytest.approx(math.pi / 2)
    for a in (-100.0, -7.0, 7.0, 100.0):
        assert -math.pi <= wrap_angle(a) < math.pi


def test_wrap_angle_wraps_numpy_arrays_as_it_wraps_each_float():
    """The particle filter wraps its particles' headings as one array."""
    import numpy as np
    a = np.random.default_rng(0).uniform(-30.0, 30.0, 1000)
    assert wrap_angle(a).tolist() == [wrap_angle(float(x)) for x in a]


def test_rel_to_field_worked_cases():
    robot = (1.0, 2.0, math.pi / 2)           # at (1, 2), facing +y
    # 1 m ahead of it is (1, 3); 1 m to its left is (0, 2)
    assert point_rel_to_field((1.0, 0.0), robot) == pytest.approx((1.0, 3.0))
    assert point_rel_to_field((0.0, 1.0), robot) == pytest.approx((0.0, 2.0))
    assert point_field_to_rel((1.0, 3.0), robot) == pytest.approx((1.0, 0.0))
    assert point_field_to_rel((2.0, 2.0), robot) == pytest.approx((0.0, -1.0))   # on its right
    # a ball 2 m ahead of a robot at the centre facing -x is at (-2, 0)
    assert point_rel_to_field((2.0, 0.0), (0.0, 0.0, math.pi)) == pytest.approx((-2.0, 0.0))


def test_pose_rel_to_field_worked_case():
    robot = (1.0, 0.0, math.pi / 2)
    target_rel = (0.0, -1.0, -math.pi / 2)   # 1 m to its right, facing its right
    assert close_pose(pose_rel_to_field(target_rel, robot), (2.0, 0.0, 0.0))
    assert close_pose(pose_field_to_rel((2.0, 0.0, 0.0), robot), target_rel)


def test_team_frame_worked_cases():
    # team 1 in the first half attacks -x: its own goal (field +x) is at team -x
    assert point_field_to_team((4.5, 0.0), attacks_positive_x=False) == (-4.5, 0.0)
    assert point_field_to_team((1.0, 2.0), attacks_positive_x=True) == (1.0, 2.0)
    assert point_field_to_team((1.0, 2.0), attacks_positive_x=False) == (-1.0, -2.0)
    assert close_pose(pose_field_to_team((1.0, 2.0, 0.0), False), (-1.0, -2.0, math.pi))
    assert close_pose(pose_field_to_team((1.0, 2.0, 0.3), True), (1.0, 2.0, 0.3))
    assert vector_field_to_team((0.5, -0.2), False) == (-0.5, 0.2)


def test_vectors_rotate_without_translation():
    assert vector_rel_to_field((1.0, 0.0), math.pi / 2) == pytest.approx((0.0, 1.0))
    assert vector_field_to_rel((0.0, 1.0), math.pi / 2) == pytest.approx((1.0, 0.0))


@settings(max_examples=200, deadline=None)
@given(pose, point)
def test_point_rel_field_round_trip(robot, p):
    back = point_field_to_rel(point_rel_to_field(p, robot), robot)
    assert back == pytest.approx(p, abs=1e-9)
    # distance is frame-independent
    f = point_rel_to_field(p, robot)
    assert math.hypot(f[0] - robot[0], f[1] - robot[1]) == pytest.approx(math.hypot(*p), abs=1e-9)


@settings(max_examples=200, deadline=None)
@given(pose, pose)
def test_pose_rel_field_round_trip(robot, p):
    assert close_pose(pose_field_to_rel(pose_rel_to_field(p, robot), robot), p, 1e-8)
    assert close_pose(pose_compose(robot, pose_inverse(robot)), (0.0, 0.0, 0.0), 1e-8)
    # composing poses agrees with transforming points
    composed = pose_compose(robot, p)
    assert point_rel_to_field((p[0], p[1]), robot) == pytest.approx(composed[:2], abs=1e-9)


@settings(max_examples=200, deadline=None)
@given(pose, st.booleans())
def test_team_round_trip_and_involution(p, attacks):
    assert close_pose(pose_team_to_field(pose_field_to_team(p, attacks), attacks), p)
    q = (p[0], p[1])
    assert point_team_to_field(point_field_to_team(q, attacks), attacks) == pytest.approx(q)


@settings(max_examples=100, deadline=None)
@given(pose, pose, st.booleans())
def test_relative_view_is_the_same_in_team_and_field_frames(robot, obj, attacks):
    # what a robot sees of an object does not depend on which global frame was used
    rel_field = pose_field_to_rel(obj, robot)
    rel_team = pose_field_to_rel(pose_field_to_team(obj, attacks), pose_field_to_team(robot, attacks))
    assert close_pose(rel_field, rel_team, 1e-8)
