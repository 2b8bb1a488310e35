"""The sensing stages' faster paths compute exactly what the generic ones do (a faster
path must not change a single bit): the head chain from two angles, the frame's rays
in one stacked product, the robot filter's stacked frame transforms; the ball filter's
closed-form 2 x 2 algebra equals numpy.linalg's within 1e-12."""
from __future__ import annotations

import math

import numpy as np

from robots.interface import BOTTOM_CAMERA, TOP_CAMERA, LinePercept, Percepts, PostPercept, RobotPercept
from robots.nao import kinematics
from robots.nao.joints import JOINT_INDEX
from robots.nao.poses import STAND
from robots.sensing import ball_filter
from robots.sensing.projection import (ORIENTED_KINDS, Projector, RobotObservation, ground_point,
                                       robot_to_torso, torso_to_head)
from robots.sensing.robot_filter import RobotFilter


def _q(rng: np.random.Generator, head: tuple[float, float]) -> np.ndarray:
    q = np.array(STAND) + rng.normal(0.0, 0.05, len(STAND))
    q[JOINT_INDEX["HeadYaw"]], q[JOINT_INDEX["HeadPitch"]] = head
    return q


def test_head_chain_and_camera_poses_are_bit_identical_to_the_whole_chain():
    rng = np.random.default_rng(3)
    projector = Projector()
    for _ in range(50):
        head = (float(rng.uniform(-1.5, 1.5)), float(rng.uniform(-0.6, 0.5)))
        roll, pitch = (float(v) for v in rng.normal(0.0, 0.05, 2))
        q = _q(rng, head)
        assert np.array_equal(torso_to_head(*head), kinematics.link_transform(q, "Head"))
        cams = projector.camera_poses(q.tolist(), head, roll, pitch)
        torso_head = robot_to_torso(q, roll, pitch) @ kinematics.link_transform(q, "Head")
        assert np.array_equal(cams[TOP_CAMERA], torso_head @ kinematics.HEAD_TO_TOP_CAMERA)
        assert np.array_equal(cams[BOTTOM_CAMERA], torso_head @ kinematics.HEAD_TO_BOTTOM_CAMERA)


def test_stacked_rays_give_each_ray_s_own_ground_point():
    rng = np.random.default_rng(4)
    projector = Projector()
    for _ in range(30):
        cams = projector.camera_poses(_q(rng, (float(rng.uniform(-1, 1)), 0.3)).tolist(),
                                      (float(rng.uniform(-1, 1)), 0.3), 0.01, 0.04)

        def angles():
            return float(rng.uniform(-0.5, 0.5)), float(rng.uniform(-0.3, 0.6))
        posts = [PostPercept(int(rng.integers(0, 2)), *angles(), -1) for _ in range(4)]
        robots = [RobotPercept(int(rng.integers(0, 2)), *angles(), 0) for _ in range(3)]
        lines = [LinePercept(int(rng.integers(0, 2)), str(rng.choice(["segment", "L", "circle"])),
                             *angles(), *angles()) for _ in range(5)]
        out = projector.project_with(Percepts(posts=posts, lines=lines, robots=robots), cams)
        expected_posts = [pt for pt in (ground_point(cams[o.camera], o.yaw, o.pitch, 0.0) for o in posts)
                          if pt is not None]
        assert [o.post_rel for o in out.posts] == expected_posts
        expected_robots = [pt for pt in (ground_point(cams[o.camera], o.yaw, o.pitch, 0.0) for o in robots)
                           if pt is not None]
        assert [o.robot_rel for o in out.robots] == expected_robots
        expected_lines = []
        for line in lines:
            pt = ground_point(cams[line.camera], line.yaw, line.pitch, 0.0)
            pt2 = ground_point(cams[line.camera], line.yaw2, line.pitch2, 0.0)
            if pt is None or (line.kind == "segment" and pt2 is None):
                continue
            expected_lines.append((pt, pt2 if line.kind == "segment" or line.kind in ORIENTED_KINDS else None))
        assert [(o.point_rel, o.point2_rel) for o in out.lines] == expected_lines


def _close(a, b, tol=1e-12) -> bool:
    """Equal within tol relative to the largest magnitude among them (absolute below 1)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return bool(np.all(np.abs(a - b) <= tol * max(1.0, float(np.max(np.abs(b))))))


def test_ball_filter_closed_forms_equal_numpy_linalg_within_1e_12():
    rng = np.random.default_rng(5)
    for _ in range(500):
        # covariances as the filter meets them: any orientation and scale, a condition
        # number up to 1e3 (an error of Cramer's rule or LAPACK grows with it)
        turn = rng.uniform(0.0, math.pi)
        rot = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
        scale = 10.0 ** rng.uniform(-4.0, 4.0)
        spd = rot @ np.diag([scale, scale * 10.0 ** rng.uniform(-3.0, 0.0)]) @ rot.T
        b, m = rng.normal(size=2), rng.normal(size=(2, 2))
        assert _close(ball_filter._solve(spd, b), np.linalg.solve(spd, b))
        assert _close(ball_filter._solve(spd, m), np.linalg.solve(spd, m))
        assert _close(ball_filter._inv(spd), np.linalg.inv(spd))
        assert _close(ball_filter._largest_eigenvalue(spd), float(np.linalg.eigvalsh(spd)[-1]))


def _ball_run(seed: int) -> list:
    """A ball at rest, kicked, rolling out and seen again after a gap, with false positives,
    an unstable camera for a while and the robot walking: every estimate of the filter."""
    from robots.sensing.projection import BallObservation
    rng = np.random.default_rng(seed)
    f = ball_filter.BallFilter()
    pos, vel = np.array([rng.uniform(1.0, 3.0), rng.uniform(-1.0, 1.0)]), np.zeros(2)
    out = []
    for k in range(400):
        if k == 60:
            vel = rng.normal(0.0, 1.2, 2)
        speed = float(np.hypot(*vel))
        if speed > 0:
            vel = vel * max(0.0, speed - 0.4 * 0.03) / speed
        pos = pos + vel * 0.03
        obs = []
        if not 250 <= k < 280:
            d = float(np.hypot(*pos))
            noisy = pos + rng.normal(0.0, 0.02 + 0.01 * d, 2)
            obs.append(BallObservation((float(noisy[0]), float(noisy[1])), d, 0))
        if rng.random() < 0.05:
            obs.append(BallObservation((float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3))), 1.0, 1))
        odom = (0.003, 0.0, 0.002) if k % 100 < 50 else (0.0, 0.0, -0.004)
        out.append(f.step(obs, odom, 0.03, camera_unstable=120 <= k < 130,
                          extra_angle_std=0.002 * (k % 7)))
    return out


def test_ball_filter_estimates_equal_numpy_linalg_within_1e_12(monkeypatch):
    closed = [_ball_run(seed) for seed in range(6)]
    monkeypatch.setattr(ball_filter, "_solve", np.linalg.solve)
    monkeypatch.setattr(ball_filter, "_inv", np.linalg.inv)
    monkeypatch.setattr(ball_filter, "_largest_eigenvalue", lambda s: float(np.linalg.eigvalsh(s)[-1]))
    reference = [_ball_run(seed) for seed in range(6)]
    moving_frames = 0
    for run, ref in zip(closed, reference):
        for e, r in zip(run, ref):
            assert (e.valid, e.seen_recently, e.ball_moving) == (r.valid, r.seen_recently, r.ball_moving)
            assert _close(e.ball_rel, r.ball_rel) and _close(e.velocity_rel, r.velocity_rel)
            assert _close(e.covariance_rel, r.covariance_rel) and _close(e.age, r.age)
            assert _close(e.uncertainty, r.uncertainty)
            moving_frames += e.ball_moving
    assert moving_frames > 100   # the moving mode, its line fit and its prediction were exercised


def test_robot_tracks_are_reported_through_the_odometry_frame_exactly():
    rng = np.random.default_rng(6)
    f = RobotFilter(own_team=0)
    for _ in range(20):
        obs = [RobotObservation((float(x), float(y)), 1) for x, y in rng.uniform(-2.0, 2.0, (4, 2))]
        tracks = f.step(obs, (0.01, 0.002, 0.03), 0.03)
        confirmed = [t for t in f._tracks if t.confirmed]
        assert len(tracks) == len(confirmed)
        for track, t in zip(tracks, confirmed):
            assert track.robot_rel == tuple(f.odom.to_rel(t.pos).tolist())
            assert math.isclose(track.uncertainty, math.sqrt(t.var))
