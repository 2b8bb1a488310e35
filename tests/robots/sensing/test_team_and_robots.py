"""Team ball fusion and the robot filter on synthetic data."""
from __future__ import annotations

import math

import numpy as np

from robots.sensing.projection import RobotObservation
from robots.sensing.robot_filter import RobotFilter
from robots.sensing.team_ball import BallReport, TeamBall


def test_team_ball_with_one_teammate_equals_its_ball_within_uncertainty():
    tb = TeamBall()
    tb.receive(BallReport(player=3, ball_team=(1.2, -0.7), std=0.15, age=0.1, received_at=10.0))
    est = tb.step(now=10.05)
    assert est.valid and est.contributors == (3,)
    assert math.dist(est.ball_team, (1.2, -0.7)) <= est.std
    assert 0.15 <= est.std < 0.2
    assert est.balls_visible_to_team == 1


def test_team_ball_weights_by_age_and_uncertainty_and_drops_outliers():
    tb = TeamBall()
    now = 20.0
    tb.receive(BallReport(1, (2.0, 0.0), 0.1, 0.0, now))       # fresh and sure
    tb.receive(BallReport(2, (2.3, 0.1), 0.1, 2.0, now))       # 2 s old
    tb.receive(BallReport(4, (-2.0, 0.0), 0.1, 0.0, now))      # mirrored teammate, fresh
    tb.receive(BallReport(5, (2.1, -0.1), 0.3, 0.2, now))
    est = tb.step(now)
    assert 4 not in est.contributors
    assert est.contributors == (1, 2, 5)
    assert math.dist(est.ball_team, (2.0, 0.0)) < 0.1          # the old report counts little
    assert est.balls_visible_to_team == 3                      # 1, 4, 5 saw it < 1 s ago


def test_team_ball_forgets_old_reports():
    tb = TeamBall()
    tb.receive(BallReport(2, (0.0, 0.0), 0.1, 0.0, 0.0))
    assert tb.step(1.0).valid
    assert not tb.step(10.0).valid


def test_robot_filter_tracks_and_classifies_within_2m():
    rng = np.random.default_rng(1)
    rf = RobotFilter(own_team=0)
    near, far = np.array([1.2, 0.4]), np.array([3.0, -1.0])
    for k in range(60):
        obs = []
        # near robot: an opponent, misclassified 10 % of the time
        team = 1 if rng.random() > 0.1 else 0
        obs.append(RobotObservation(tuple(near + rng.normal(0, 0.05, 2)), team))
        obs.append(RobotObservation(tuple(far + rng.normal(0, 0.15, 2)), -1))
        if rng.random() < 0.05:
            obs.append(RobotObservation(tuple(rng.uniform(-3, 3, 2)), -1))   # false positive
        tracks = rf.step(obs, (0.0, 0.0, 0.0), 0.033)
    by_dist = sorted(tracks, key=lambda t: math.hypot(*t.robot_rel))
    assert math.dist(by_dist[0].robot_rel, near) < 0.1
    assert by_dist[0].team == 1 and by_dist[0].is_teammate is False
    far_track = min(tracks, key=lambda t: math.dist(t.robot_rel, far))
    assert math.dist(far_track.robot_rel, far) < 0.25 and far_track.team == -1
    for _ in range(90):       # 3 s unseen: forgotten
        tracks = rf.step([], (0.0, 0.0, 0.0), 0.033)
    assert tracks == []


def test_robot_filter_follows_odometry():
    rf = RobotFilter(own_team=1)
    for _ in range(5):
        rf.step([RobotObservation((1.0, 0.0), 1)], (0.0, 0.0, 0.0), 0.033)
    tracks = rf.step([], (0.0, 0.0, math.pi / 2), 0.033)   # turned left 90 deg
    assert math.dist(tracks[0].robot_rel, (0.0, -1.0)) < 0.05


def test_pipeline_fuses_a_teammates_message_into_the_team_ball():
    from field.presets import preset
    from robots.comm.team_message import TeamMessage
    from robots.interface import Percepts, SensorFrame
    from robots.nao.poses import STAND
    from robots.sensing.pipeline import SensingPipeline
    pipe = SensingPipeline(preset("current").field, own_team=0, seed=1, initial_poses=[(-2.0, 0.0, 0.0)])
    msg = TeamMessage(player_number=3, team_number=5, pose_team=(1.0, 1.0, 0.0), pose_std=(0.1, 0.1, 0.05),
                      ball_team=(2.0, -1.0), ball_age=0.2, ball_valid=True, distance_to_ball=1.4)
    pipe.receive_teammates([pipe.ball_report_from_message(msg, received_at=0.0)])
    frame = SensorFrame(tick=0, sim_time=0.05, joint_position=list(STAND), joint_stiffness=[1.0] * 25,
                        gyro=(0.0, 0.0, 0.0), accelerometer=(0.0, 0.0, 9.81),
                        fsr_left=(6.0,) * 4, fsr_right=(6.0,) * 4, percepts=Percepts())
    pipe.step(frame, (0.0, 0.0, 0.0), 0.01)
    tb = pipe.team_ball
    assert tb.valid and tb.contributors == (3,) and tb.balls_visible_to_team == 1
    assert math.dist(tb.ball_team, (2.0, -1.0)) <= tb.std
    not_seen = TeamMessage(player_number=4, team_number=5, ball_valid=False)
    assert pipe.ball_report_from_message(not_seen, 0.0) is None


def _pipeline_frame(tick, head, balls=()):
    from robots.interface import Percepts, SensorFrame
    from robots.nao.poses import STAND
    return SensorFrame(tick=tick, sim_time=0.05 + 0.03 * tick, joint_position=list(STAND),
                       joint_stiffness=[1.0] * 25, gyro=(0.0, 0.0, 0.0), accelerometer=(0.0, 0.0, 9.81),
                       fsr_left=(6.0,) * 4, fsr_right=(6.0,) * 4, head_angles=head,
                       percepts=Percepts(balls=list(balls)))


def _ball_percept(pipe, head, point_rel):
    """The bottom camera's percept of a ball at a robot-frame ground point."""
    import numpy as np
    from robots.interface import BOTTOM_CAMERA, BallPercept
    from robots.nao.poses import STAND
    from robots.sensing.projection import angles_from_ray
    cam = pipe.projector.camera_poses(list(STAND), head, 0.0, 0.0)[BOTTOM_CAMERA]
    p = np.array([point_rel[0], point_rel[1], 0.05])
    d = cam[:3, :3].T @ (p - cam[:3, 3])
    yaw, pitch = angles_from_ray(d)
    return BallPercept(BOTTOM_CAMERA, yaw, pitch, math.asin(0.05 / float(np.linalg.norm(d))))


def test_pipeline_drops_a_ball_it_looks_at_and_does_not_see():
    from field.presets import preset
    from robots.sensing.pipeline import SensingPipeline
    from robots.sensing.projection import point_in_view

    def pipe_with_ball(head):
        pipe = SensingPipeline(preset("current").field, own_team=0, seed=1, initial_poses=[(-4.25, 0.0, 0.0)])
        for k in range(3):
            pipe.step(_pipeline_frame(k, head, [_ball_percept(pipe, head, (0.3, 0.05))]), (0.0, 0.0, 0.0), 0.03)
        assert pipe.ball.valid and math.dist(pipe.ball.ball_rel, (0.3, 0.05)) < 0.05
        return pipe

    down = (0.0, 0.3)          # the bottom camera looks at the ball's spot
    cams = SensingPipeline(preset("current").field, own_team=0, seed=1).projector.camera_poses(
        list(__import__("robots.nao.poses", fromlist=["STAND"]).STAND), down, 0.0, 0.0)
    assert point_in_view((0.3, 0.05, 0.05), cams[1], 0.8)
    pipe = pipe_with_ball(down)
    misses = pipe.params.ball.view_miss_frames
    for k in range(3, 3 + misses - 1):
        pipe.step(_pipeline_frame(k, down), (0.0, 0.0, 0.0), 0.03)
    assert pipe.ball.valid
    pipe.step(_pipeline_frame(3 + misses, down), (0.0, 0.0, 0.0), 0.03)
    assert not pipe.ball.valid
    assert 0 not in pipe.team_ball.contributors        # the own report went with it
    # looking elsewhere the unseen ball is kept (it may still lie there)
    away = (1.5, 0.3)
    pipe = pipe_with_ball(down)
    for k in range(3, 3 + 2 * misses):
        pipe.step(_pipeline_frame(k, away), (0.0, 0.0, 0.0), 0.03)
    assert pipe.ball.valid
