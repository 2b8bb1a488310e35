"""Ball filter on synthetic observations with known truth (seed 5.4, 5.10)."""
from __future__ import annotations

import math

import numpy as np

from robots.sensing.ball_filter import BallFilter
from robots.sensing.projection import BallObservation

DT = 0.03  # camera frame period (33 Hz)


def _obs(pos, rng, std_base=0.02, angle_std=0.008, camera_height=0.5):
    """A ball seen at pos with a camera's error: an angle error moves a ground point
    d^2/h times as far along the ray as an angle error d times across it."""
    pos = np.asarray(pos, dtype=float)
    d = float(np.hypot(*pos))
    u = pos / d
    v = np.array([-u[1], u[0]])
    noisy = (pos + u * rng.normal(0, std_base + angle_std * d * d / camera_height)
             + v * rng.normal(0, std_base + angle_std * d))
    return BallObservation((float(noisy[0]), float(noisy[1])), float(np.hypot(*noisy)), 0)


def test_stationary_ball_converges_and_never_moves():
    rng = np.random.default_rng(1)
    f = BallFilter()
    truth = (2.0, 0.5)
    moving = []
    for _ in range(150):
        est = f.step([_obs(truth, rng)], (0.0, 0.0, 0.0), DT)
        moving.append(est.ball_moving)
    assert est.valid and est.seen_recently
    assert math.dist(est.ball_rel, truth) < 0.05
    assert not any(moving)
    assert est.uncertainty < 0.05


def test_rolling_ball_switches_to_moving_and_tracks_velocity():
    rng = np.random.default_rng(2)
    f = BallFilter()
    pos = np.array([3.0, 0.0])
    vel = np.array([-1.5, 0.2])
    for _ in range(30):  # at rest first
        f.step([_obs(pos, rng)], (0.0, 0.0, 0.0), DT)
    switched_at = None
    for k in range(40):
        speed = np.linalg.norm(vel)
        vel = vel * max(0.0, speed - 0.4 * DT) / speed
        pos = pos + vel * DT
        est = f.step([_obs(pos, rng)], (0.0, 0.0, 0.0), DT)
        if est.ball_moving and switched_at is None:
            switched_at = k * DT
    assert switched_at is not None and switched_at < 0.5
    assert est.ball_moving
    assert np.linalg.norm(np.array(est.velocity_rel) - vel) < 0.25
    assert math.dist(est.ball_rel, pos) < 0.15


def test_false_positives_are_rejected():
    rng = np.random.default_rng(3)
    f = BallFilter()
    truth = (1.5, -0.4)
    for k in range(200):
        obs = [_obs(truth, rng)]
        if rng.random() < 0.15:  # a false positive somewhere within 5 m
            fp = rng.uniform(-5, 5, 2)
            obs.insert(0, BallObservation((float(fp[0]), float(fp[1])), float(np.hypot(*fp)), 0))
            if rng.random() < 0.5:
                obs = obs[:1]  # sometimes only the false positive
        est = f.step(obs, (0.0, 0.0, 0.0), DT)
        assert not est.ball_moving
    assert math.dist(est.ball_rel, truth) < 0.06


def test_stand_to_squat_spike_does_not_make_the_ball_move():
    """Seed 5.10: the transition between standing and squatting created a spike in the ball
    filter and the ball was thought to be moving. The camera drops ~0.1 m in 0.3 s; until the
    kinematics catch up the ball appears up to 0.3 m closer, then returns. The motion engine
    knows the transition is running and tells the filter (camera_unstable)."""
    rng = np.random.default_rng(4)
    for trial in range(5):
        f = BallFilter()
        truth = np.array([1.8, 0.2])
        for k in range(120):
            t = k * DT
            offset = 0.0
            unstable = 1.45 <= t < 1.85
            if 1.5 <= t < 1.8:
                offset = -0.3 * math.sin(math.pi * (t - 1.5) / 0.3)  # jump towards and back
            seen = truth * (1.0 + offset / np.linalg.norm(truth))
            est = f.step([_obs(seen, rng)], (0.0, 0.0, 0.0), DT, camera_unstable=unstable)
            assert not est.ball_moving, f"trial {trial}: moving at t={t:.2f}"
        assert math.dist(est.ball_rel, truth) < 0.08


def test_odometry_moves_a_resting_ball_in_the_robot_frame():
    rng = np.random.default_rng(5)
    f = BallFilter()
    truth_field = np.array([2.0, 0.0])
    robot = np.array([0.0, 0.0])
    for _ in range(30):
        f.step([_obs(truth_field - robot, rng)], (0.0, 0.0, 0.0), DT)
    for _ in range(60):  # walk forward 0.9 m without seeing the ball
        robot = robot + np.array([0.015, 0.0])
        est = f.step([], (0.015, 0.0, 0.0), DT)
    assert math.dist(est.ball_rel, truth_field - robot) < 0.06
    assert not est.seen_recently  # 1.8 s unseen > 30 cycles at 30 fps
    assert est.valid


def test_ball_kicked_away_while_unseen_is_reacquired():
    rng = np.random.default_rng(6)
    f = BallFilter()
    for _ in range(30):
        f.step([_obs((1.0, 0.0), rng)], (0.0, 0.0, 0.0), DT)
    for _ in range(30):
        f.step([], (0.0, 0.0, 0.0), DT)
    for _ in range(10):
        est = f.step([_obs((2.5, 1.0), rng)], (0.0, 0.0, 0.0), DT)
    assert math.dist(est.ball_rel, (2.5, 1.0)) < 0.2


def test_ball_rolling_towards_the_robot_after_a_transition_is_detected():
    rng = np.random.default_rng(7)
    f = BallFilter()
    pos = np.array([2.5, 0.0])
    for k in range(30):
        f.step([_obs(pos, rng)], (0.0, 0.0, 0.0), DT, camera_unstable=k > 20)
    states = []
    for k in range(30):
        pos = pos + np.array([-1.2, 0.0]) * DT
        states.append(f.step([_obs(pos, rng)], (0.0, 0.0, 0.0), DT).ball_moving)
    assert states[-1] and sum(states) > 10


# ---- negative information: a track in view but unseen is dropped -------------------------

def _ghost_filter():
    """Two false positives near each other at a robot's feet: a confirmed ghost track."""
    f = BallFilter()
    f.step([BallObservation((0.25, 0.08), 0.26, 1)], (0.0, 0.0, 0.0), DT)
    est = f.step([BallObservation((0.27, 0.10), 0.29, 1)], (0.0, 0.0, 0.0), DT)
    assert est.valid
    return f


def test_a_track_unseen_in_view_for_view_miss_frames_is_dropped():
    f = _ghost_filter()
    n = f.params.view_miss_frames
    for _ in range(n - 1):
        f.step([], (0.0, 0.0, 0.0), DT)
        assert not f.missed_in_view()
    assert f.estimate().valid
    f.step([], (0.0, 0.0, 0.0), DT)
    assert f.missed_in_view()
    assert not f.estimate().valid
    # the real ball, 0.44 m from the ghost, is a new track at once
    real = (0.2, -0.35)
    f.step([BallObservation(real, 0.4, 1)], (0.0, 0.0, 0.0), DT)
    est = f.step([BallObservation(real, 0.4, 1)], (0.0, 0.0, 0.0), DT)
    assert est.valid and math.dist(est.ball_rel, real) < 0.01


def test_without_the_misses_the_ghost_holds_against_the_real_ball():
    f = _ghost_filter()
    real = (0.2, -0.35)
    for _ in range(2):               # fewer than the candidate hits that re-initialise
        est = f.step([BallObservation(real, 0.4, 1)], (0.0, 0.0, 0.0), DT)
    assert est.valid and math.dist(est.ball_rel, real) > 0.3


def test_a_hit_resets_the_miss_count():
    f = _ghost_filter()
    n = f.params.view_miss_frames
    for _ in range(n - 1):
        f.step([], (0.0, 0.0, 0.0), DT)
        f.missed_in_view()
    f.step([BallObservation((0.26, 0.09), 0.28, 1)], (0.0, 0.0, 0.0), DT)
    for _ in range(n - 1):
        f.step([], (0.0, 0.0, 0.0), DT)
        assert not f.missed_in_view()
    assert f.estimate().valid
