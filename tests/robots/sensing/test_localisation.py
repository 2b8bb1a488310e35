"""Localisation on synthetic percepts from the field map (known truth)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from field.presets import preset
from match.bench.percept_synthetic import visible_ground_percepts
from robots.sensing.field_features import field_features
from robots.sensing.localisation import Localisation

DIMS = preset("current").field
FEATURES = field_features(DIMS)


def _rel(p, pose):
    dx, dy = p[0] - pose[0], p[1] - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (c * dx + s * dy, -s * dx + c * dy)


def _errors(est, pose):
    return (math.dist(est.pose_team[:2], pose[:2]),
            abs(math.remainder(est.pose_team[2] - pose[2], 2 * math.pi)))


def _head_yaw(k):
    return 1.2 * math.sin(2 * math.pi * k / 90)  # a 3 s look-around at 30 fps


def test_field_features_of_the_current_pitch():
    assert len(FEATURES.points["L"]) == 12      # 4 corners, 4 goal-area, 4 penalty-area corners
    assert len(FEATURES.points["T"]) == 10
    assert len(FEATURES.points["X"]) == 2
    assert len(FEATURES.posts) == 4


@pytest.mark.parametrize("pose", [(-2.0, 1.0, 0.5), (-3.5, -2.0, 2.0), (-0.8, 0.3, -1.2)])
def test_known_pose_looking_around_localises(pose):
    rng = np.random.default_rng(1)
    loc = Localisation(DIMS, np.random.default_rng(2))
    loc.reset_own_half()  # GameController: INITIAL -> the robot is in its own half
    for k in range(150):  # 5 s of camera frames
        est = loc.update(visible_ground_percepts(FEATURES, pose, _head_yaw(k), rng))
    d, a = _errors(est, pose)
    assert d < 0.2 and a < math.radians(10)
    assert not est.is_lost
    assert est.std_xy < 0.2


def test_kidnapped_robot_becomes_lost_and_recovers():
    rng = np.random.default_rng(3)
    loc = Localisation(DIMS, np.random.default_rng(4), initial_poses=[(-2.0, 1.0, 0.5)])
    pose = (-2.0, 1.0, 0.5)
    for k in range(60):
        est = loc.update(visible_ground_percepts(FEATURES, pose, _head_yaw(k), rng))
    assert not est.is_lost and _errors(est, pose)[0] < 0.2
    pose = (1.5, -1.0, 2.5)          # picked up and put down elsewhere, in the other half
    ball_team = (2.0, 0.3)           # a teammate sees the ball here (breaks the symmetry)
    lost, recovered_at = False, None
    for k in range(60, 360):
        est = loc.update(visible_ground_percepts(FEATURES, pose, _head_yaw(k), rng),
                         ball_rel=_rel(ball_team, pose), team_ball=(ball_team, 0.1))
        lost = lost or est.is_lost
        d, a = _errors(est, pose)
        if lost and recovered_at is None and not est.is_lost and d < 0.2 and a < math.radians(10):
            recovered_at = k
    assert lost
    assert recovered_at is not None and recovered_at - 60 < 150   # within 5 s
    d, a = _errors(est, pose)
    assert d < 0.2 and a < math.radians(10) and not est.is_lost


def test_team_ball_resolves_the_field_symmetry():
    rng = np.random.default_rng(5)
    loc = Localisation(DIMS, np.random.default_rng(6))   # uniform over the whole pitch
    pose = (1.0, -1.5, 2.8)
    ball_team = (-0.5, -1.0)
    for k in range(200):
        est = loc.update(visible_ground_percepts(FEATURES, pose, _head_yaw(k), rng),
                         ball_rel=_rel(ball_team, pose), team_ball=(ball_team, 0.15))
    d, a = _errors(est, pose)
    assert d < 0.2 and a < math.radians(10)


def test_penalty_return_picks_the_right_touch_line():
    rng = np.random.default_rng(7)
    loc = Localisation(DIMS, np.random.default_rng(8), initial_poses=[(2.0, 0.0, 0.0)])
    loc.penalty_return()
    x = -(DIMS.half_length - DIMS.penalty_mark_distance)
    pose = (x, -DIMS.half_width, math.pi / 2)   # placed on the right touch line
    for k in range(90):
        est = loc.update(visible_ground_percepts(FEATURES, pose, _head_yaw(k), rng))
    d, a = _errors(est, pose)
    assert d < 0.2 and a < math.radians(10) and not est.is_lost


def test_walk_with_noisy_odometry_stays_localised():
    rng = np.random.default_rng(9)
    loc = Localisation(DIMS, np.random.default_rng(10), initial_poses=[(-3.0, 0.0, 0.0)])
    pose = np.array([-3.0, 0.0, 0.0])
    errs = []
    for k in range(600):  # 20 s walking at 0.2 m/s, turning slowly; odometry 10 % off
        step = np.array([0.2 / 30, 0.0, 0.15 / 30])
        c, s = math.cos(pose[2]), math.sin(pose[2])
        pose = pose + np.array([c * step[0], s * step[0], step[2]])
        loc.predict(tuple(step * np.array([1.1, 1.0, 0.9])))
        est = loc.update(visible_ground_percepts(FEATURES, tuple(pose), _head_yaw(k), rng))
        errs.append(_errors(est, pose)[0])
    assert np.median(errs) < 0.15 and max(errs[100:]) < 0.4


def test_fall_spreads_heading_and_relocalises():
    rng = np.random.default_rng(11)
    pose = (-1.5, 1.5, 1.0)
    loc = Localisation(DIMS, np.random.default_rng(12), initial_poses=[pose])
    loc.on_fall()
    assert loc.estimate().std_theta > 0.2
    for k in range(90):
        est = loc.update(visible_ground_percepts(FEATURES, pose, _head_yaw(k), rng))
    d, a = _errors(est, pose)
    assert d < 0.2 and a < math.radians(10)
