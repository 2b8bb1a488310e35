"""The robot filter's track confirmation against the world's false robot detections: with
the head down on a ball, false detections (0.5 % of images per camera, at random angles in
the image: match/world/perception_config.py, match/world/cameras.py) land in the bottom
camera's small footprint; they must not confirm a track, and a real robot must."""
from __future__ import annotations

import math

import numpy as np
import pytest

from robots.interface import BOTTOM_CAMERA, TOP_CAMERA
from robots.nao.kinematics import CAMERA_FOV
from robots.nao.poses import STAND
from robots.sensing.projection import Projector, RobotObservation, ground_point, point_in_view
from robots.sensing.robot_filter import RobotFilter, RobotFilterParams

FRAME_DT = 0.03              # s, a camera frame (both cameras)
FALSE_RATE = 0.005           # per camera image: the world's robot false-positive rate
HEAD_DOWN = (0.0, 0.45)      # rad: yaw, pitch looking at a ball ~0.4 m ahead


def _cameras():
    return Projector().camera_poses(list(STAND), HEAD_DOWN, 0.0, 0.0)


def _false_detections(rng: np.random.Generator, cams, rate: float) -> list[RobotObservation]:
    """As the world's cameras: per image, with `rate`, one detection at a random angle
    in the field of view that meets the ground; team unknown."""
    out = []
    hfov, vfov = CAMERA_FOV[0] / 2, CAMERA_FOV[1] / 2
    for camera in (TOP_CAMERA, BOTTOM_CAMERA):
        if rng.random() < rate:
            pt = ground_point(cams[camera], float(rng.uniform(-hfov, hfov)), float(rng.uniform(-vfov, vfov)), 0.0)
            if pt is not None:
                out.append(RobotObservation(pt, -1))
    return out


def _in_view(cams):
    """As the pipeline: a ground point within 0.8 of a camera's half field of view."""
    def in_view(rel):
        return any(point_in_view((rel[0], rel[1], 0.0), cam, 0.8) for cam in cams.values())
    return in_view


def _phantom_share(params: RobotFilterParams, seconds: float, seed: int, rate: float = FALSE_RATE,
                   negative: bool = True) -> float:
    rng = np.random.default_rng(seed)
    cams = _cameras()
    in_view = _in_view(cams) if negative else None
    f = RobotFilter(own_team=0, params=params)
    frames = int(seconds / FRAME_DT)
    with_track = 0
    for _ in range(frames):
        if f.step(_false_detections(rng, cams, rate), (0.0, 0.0, 0.0), FRAME_DT, in_view):
            with_track += 1
    return with_track / frames


def test_the_bottom_camera_footprint_is_small_so_false_detections_fall_close_together():
    rng = np.random.default_rng(2)
    cams = _cameras()
    pts = [o.robot_rel for _ in range(4000) for o in _false_detections(rng, cams, 1.0)]
    near = [p for p in pts if math.hypot(*p) < 1.2]
    assert len(near) > 0.4 * len(pts)                    # the bottom camera's share
    spread = np.ptp(np.array(near), axis=0)
    assert spread[0] < 1.5 and spread[1] < 1.5            # well inside a track's grown gate


def test_two_false_detections_no_longer_confirm_a_phantom_track():
    old = RobotFilterParams(confirm_hits=2, confirm_window=math.inf)
    # the old rule: two hits anywhere in the gate, which grows unseen, confirmed a track
    assert _phantom_share(old, 300.0, seed=3, negative=False) > 0.05
    assert _phantom_share(RobotFilterParams(), 300.0, seed=3, negative=False) < 0.005
    assert _phantom_share(RobotFilterParams(), 300.0, seed=3) < 0.005


def test_a_phantom_in_view_and_not_seen_is_dropped_even_at_ten_times_the_rate():
    # at 10x the world's rate false detections do confirm tracks now and then; a confirmed
    # one keeps growing its gate and taking later false detections unless it is dropped
    # once it lies in view and is not seen
    without = _phantom_share(RobotFilterParams(), 120.0, seed=4, rate=0.05, negative=False)
    with_negative = _phantom_share(RobotFilterParams(), 120.0, seed=4, rate=0.05)
    assert with_negative < 0.1 and with_negative < without / 4


def test_a_real_robot_is_confirmed_within_a_few_frames_and_stays_tracked():
    rng = np.random.default_rng(5)
    cams = _cameras()
    f = RobotFilter(own_team=0)
    in_view = _in_view(cams)
    real = np.array([0.6, 0.1])
    assert in_view(tuple(real))
    first, tracked = None, 0
    frames = 300
    for k in range(frames):
        obs = _false_detections(rng, cams, FALSE_RATE)
        if rng.random() < 0.9:       # the world's p_near for robots
            obs.append(RobotObservation(tuple(real + rng.normal(0.0, 0.03, 2)), 1 if rng.random() > 0.05 else 0))
        tracks = f.step(obs, (0.0, 0.0, 0.0), FRAME_DT, in_view)
        if any(math.dist(t.robot_rel, real) < 0.2 for t in tracks):
            tracked += 1
            first = k if first is None else first
    assert first is not None and first <= 6
    assert tracked >= frames - first - 1
    robot = min(tracks, key=lambda t: math.dist(t.robot_rel, real))
    assert robot.team == 1 and robot.is_teammate is False


def test_a_false_detection_nearer_the_track_of_a_real_robot_does_not_take_it():
    f = RobotFilter(own_team=0)
    real = (1.0, 0.0)
    for _ in range(10):
        f.step([RobotObservation(real, 1)], (0.0, 0.0, 0.0), FRAME_DT)
    # one frame: the real robot's detection and a nearer false one 0.25 m off it; the
    # cheaper pair (the real detection) keeps the track, the false one starts its own
    tracks = f.step([RobotObservation((0.8, 0.15), -1), RobotObservation(real, 1)], (0.0, 0.0, 0.0), FRAME_DT)
    assert len(tracks) == 1 and math.dist(tracks[0].robot_rel, real) < 0.02
    assert len(f._tracks) == 2


def test_a_tentative_track_not_confirmed_in_its_window_is_dropped():
    f = RobotFilter(own_team=0)
    for k in range(30):   # a detection every 10th frame: 3 in 0.9 s, fewer than 4 in 0.5 s
        f.step([RobotObservation((1.5, 0.5), -1)] if k % 10 == 0 else [], (0.0, 0.0, 0.0), FRAME_DT)
        assert f.tracks() == []
    assert all(f.time - t.born <= f.params.confirm_window for t in f._tracks)


def test_a_real_robot_out_of_view_is_kept_and_one_in_view_but_gone_is_dropped():
    cams = _cameras()
    in_view = _in_view(cams)
    seen, behind = (0.6, 0.1), (-0.8, 0.0)
    assert in_view(seen) and not in_view(behind)
    f = RobotFilter(own_team=0)
    for _ in range(10):
        f.step([RobotObservation(seen, 1), RobotObservation(behind, 1)], (0.0, 0.0, 0.0), FRAME_DT, in_view)
    assert len(f.tracks()) == 2
    for _ in range(f.params.view_miss_frames):
        tracks = f.step([], (0.0, 0.0, 0.0), FRAME_DT, in_view)
    assert [t.robot_rel for t in tracks] == [pytest.approx(behind)]
    for _ in range(30):     # a frame that cannot tell (None) counts no miss
        tracks = f.step([], (0.0, 0.0, 0.0), FRAME_DT, None)
    assert len(tracks) == 1


def test_a_robot_seen_by_both_cameras_in_one_frame_is_one_track():
    rng = np.random.default_rng(7)
    f = RobotFilter(own_team=0)
    real = np.array([1.7, 0.3])
    for _ in range(30):
        obs = [RobotObservation(tuple(real + rng.normal(0.0, 0.08, 2)), 1, camera) for camera in (TOP_CAMERA, BOTTOM_CAMERA)]
        tracks = f.step(obs, (0.0, 0.0, 0.0), FRAME_DT)
    assert len(tracks) == 1 and math.dist(tracks[0].robot_rel, real) < 0.1
    # the robot leaves the bottom camera's image; a false detection by the ball, 1 m off,
    # has no old duplicate track to move onto
    for k in range(30):
        obs = [RobotObservation(tuple(real + rng.normal(0.0, 0.08, 2)), 1, TOP_CAMERA)]
        if k == 10:
            obs.append(RobotObservation((0.7, -0.1), -1, BOTTOM_CAMERA))
        tracks = f.step(obs, (0.0, 0.0, 0.0), FRAME_DT)
        assert len(tracks) == 1 and math.dist(tracks[0].robot_rel, real) < 0.15


def test_a_false_detection_does_not_pull_an_unseen_robot_s_track_onto_itself():
    f = RobotFilter(own_team=0)
    real = (1.8, 0.1)
    for _ in range(10):
        f.step([RobotObservation(real, 1, TOP_CAMERA)], (0.0, 0.0, 0.0), FRAME_DT)
    for _ in range(30):       # out of view for 0.9 s: its gate has grown past a metre
        f.step([], (0.0, 0.0, 0.0), FRAME_DT)
    tracks = f.step([RobotObservation((1.4, -0.2), -1, BOTTOM_CAMERA)], (0.0, 0.0, 0.0), FRAME_DT)
    assert len(tracks) == 1 and math.dist(tracks[0].robot_rel, real) < 0.01


def test_a_track_is_lying_as_its_last_observation_within_the_team_range_says():
    f = RobotFilter(own_team=0)
    tracks = []
    for k in range(6):                       # seen standing, then lying, 1.2 m ahead
        tracks = f.step([RobotObservation((1.2, 0.0), 0, TOP_CAMERA, fallen=k >= 4)], (0.0, 0.0, 0.0), FRAME_DT)
        if k == 3:
            assert len(tracks) == 1 and not tracks[0].fallen   # confirmed on its 4th hit, standing then
    assert len(tracks) == 1 and tracks[0].fallen
    far = RobotFilter(own_team=0)            # beyond the team range the percept cannot tell: not lying
    for _ in range(5):
        tracks = far.step([RobotObservation((3.0, 0.0), -1, TOP_CAMERA, fallen=True)], (0.0, 0.0, 0.0), FRAME_DT)
    assert len(tracks) == 1 and not tracks[0].fallen
