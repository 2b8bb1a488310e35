"""Line percepts with a direction: L/T/X second points, segments, no-direction kinds."""
from __future__ import annotations

import math

import numpy as np

from robots.interface import BOTTOM_CAMERA, LinePercept, Percepts
from robots.nao.joints import JOINT_INDEX
from robots.nao.poses import STAND
from robots.sensing.projection import Projector, angles_from_ray, robot_to_camera

HEAD = (0.3, 0.1)


def _q() -> np.ndarray:
    q = np.array(STAND)
    q[JOINT_INDEX["HeadYaw"]], q[JOINT_INDEX["HeadPitch"]] = HEAD
    return q


def _angles(point_rel: tuple[float, float]) -> tuple[float, float]:
    cam = robot_to_camera(_q(), 0.0, 0.0, BOTTOM_CAMERA)
    return angles_from_ray(cam[:3, :3].T @ (np.array([point_rel[0], point_rel[1], 0.0]) - cam[:3, 3]))


def _project(line: LinePercept):
    return Projector().project(Percepts(lines=[line]), _q(), HEAD, 0.0, 0.0).lines


def test_corner_with_a_second_point_gets_its_direction_in_the_robot_frame():
    corner, direction = (0.45, 0.12), math.radians(-130.0)
    second = (corner[0] + 0.25 * math.cos(direction), corner[1] + 0.25 * math.sin(direction))
    for kind in ("L", "T", "X"):
        (obs,) = _project(LinePercept(BOTTOM_CAMERA, kind, *_angles(corner), *_angles(second)))
        assert math.dist(obs.point_rel, corner) < 1e-6 and math.dist(obs.point2_rel, second) < 1e-6
        assert abs(math.remainder(obs.orientation - direction, 2 * math.pi)) < 1e-6


def test_corner_without_a_second_point_has_no_direction_and_no_nan_point():
    y, p = _angles((0.45, 0.12))
    for kind in ("L", "T", "X", "circle", "penalty_mark"):
        (obs,) = _project(LinePercept(BOTTOM_CAMERA, kind, y, p, y, p))
        assert obs.point2_rel is None and math.isnan(obs.orientation)
        assert math.dist(obs.point_rel, (0.45, 0.12)) < 1e-6
    # a second point above the horizon does not meet the ground: the direction is unknown
    (obs,) = _project(LinePercept(BOTTOM_CAMERA, "L", y, p, y, -1.2))
    assert obs.point2_rel is None and math.isnan(obs.orientation)


def test_segment_orientation_is_its_direction_modulo_pi():
    a, b = (0.6, -0.3), (0.3, 0.2)
    (obs,) = _project(LinePercept(BOTTOM_CAMERA, "segment", *_angles(a), *_angles(b)))
    assert math.dist(obs.point_rel, a) < 1e-6 and math.dist(obs.point2_rel, b) < 1e-6
    expected = math.atan2(b[1] - a[1], b[0] - a[0]) % math.pi
    assert 0.0 <= obs.orientation < math.pi and abs(obs.orientation - expected) < 1e-6
    (back,) = _project(LinePercept(BOTTOM_CAMERA, "segment", *_angles(b), *_angles(a)))
    assert abs(back.orientation - obs.orientation) < 1e-6
