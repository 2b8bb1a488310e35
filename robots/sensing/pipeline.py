"""The robot's whole sensing stage (docs/architecture.md, pipeline steps 1-3), as the
runtime's SensingStage (robots/runtime.py): every tick the body state and odometry; on
camera frames percept projection (own kinematics, own torso tilt) -> ball filter ->
localisation (with the team ball against the field's symmetry) -> robot filter; the team
ball from teammates' messages.

The runtime calls `step(sensor, odometry_delta, dt)` every tick, `on_teammate` with every
teammate's message (the team ball) and `on_event` with game events (a penalty return and
a new half reset localisation's side belief). The Estimate it returns is
robots.representations.Estimate; its pose, ball, robot and team-ball parts change only
on camera frames and are built once a frame.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from field import frames
from field.presets import FieldDims
from robots.interface import SensorFrame
from robots.comm.team_message import TeamMessage
from robots.representations import (
    BallModel,
    Estimate,
    GameEvent,
    PoseModel,
    RobotObstacle,
    TeamBallModel,
)
from robots.sensing.ball_filter import BallEstimate, BallFilter, BallFilterParams
from robots.sensing.body_state import BodyState, BodyStateEstimator, BodyStateParams
from robots.sensing.fall_odometry import FallOdometry, FallOdometryParams
from robots.sensing.localisation import Localisation, LocalisationEstimate, LocalisationParams
from robots.sensing.projection import Projector, point_in_view
from robots.sensing.robot_filter import RobotFilter, RobotFilterParams, RobotTrack
from robots.sensing.team_ball import BallReport, TeamBall, TeamBallEstimate, TeamBallParams
from robots.stage_timer import StageTimer


@dataclass(frozen=True)
class SensingParams:
    body: BodyStateParams = field(default_factory=BodyStateParams)
    ball: BallFilterParams = field(default_factory=BallFilterParams)
    localisation: LocalisationParams = field(default_factory=LocalisationParams)
    robots: RobotFilterParams = field(default_factory=RobotFilterParams)
    team_ball: TeamBallParams = field(default_factory=TeamBallParams)
    fall: FallOdometryParams = field(default_factory=FallOdometryParams)
    unstable_camera_speed: float = 0.15   # m/s of camera height change: a posture transition
    unstable_torso_rate: float = 1.0      # rad/s of torso roll/pitch rate
    blur_std_per_rad_s: float = 0.01      # rad of extra angle error per rad/s of camera rotation
    ball_report_std_base: float = 0.1     # m, a teammate's ball: 1-sigma at 0 m ...
    ball_report_std_per_metre: float = 0.1  # ... plus this per m of its distance to the ball
    # negative information for the ball filter (BallFilter.missed_in_view): a track this near,
    # inside this fraction of a camera's half field of view, unseen on a stable camera frame
    view_miss_range: float = 2.0          # m (world: detection 0.95 out to 2 m)
    view_miss_fov_fraction: float = 0.8
    view_miss_head_yaw: float = 0.75      # rad: beyond, the own shoulder may hide the bottom camera's view


class SensingPipeline:
    def __init__(self, dims: FieldDims, own_team: int, seed: int,
                 params: SensingParams = SensingParams(),
                 initial_poses: list[tuple[float, float, float]] | None = None,
                 timer: StageTimer | None = None) -> None:
        """`timer` times each step below (robots/stage_timer.py); None: not timed."""
        self.params = params
        self.timer = timer
        self.body_estimator = BodyStateEstimator(params.body)
        self.projector = Projector()
        self.ball_filter = BallFilter(params.ball)
        self.localisation = Localisation(dims, np.random.default_rng([seed, 7101]),
                                         params.localisation, initial_poses)
        self.robot_filter = RobotFilter(own_team, params.robots)
        self.team_ball_fusion = TeamBall(params.team_ball)
        self.body: BodyState | None = None
        self.ball: BallEstimate = self.ball_filter.estimate()
        self.pose: LocalisationEstimate = self.localisation.estimate()
        self.robots: list[RobotTrack] = []
        self.team_ball: TeamBallEstimate = self.team_ball_fusion.step(0.0)
        self._odometry = (0.0, 0.0, 0.0)    # since the last camera frame (scalars: every tick)
        self._camera_dt = 0.0
        self._last_camera_height: float | None = None
        self._last_head: tuple[float, float] | None = None
        self.fall_odometry = FallOdometry(params.fall)
        self._now = 0.0
        self._fields = self._frame_fields()

    # ---- side information ---------------------------------------------------------
    def reset_own_half(self) -> None:
        self.localisation.reset_own_half()

    def penalty_return(self) -> None:
        self.localisation.penalty_return()

    def on_event(self, event: GameEvent) -> None:
        if event.kind == "unpenalized":
            self.penalty_return()
        elif event.kind == "half":
            self.reset_own_half()

    def on_teammate(self, message: TeamMessage, sim_time: float) -> None:
        report = self.ball_report_from_message(message, sim_time)
        if report is not None:
            self.team_ball_fusion.receive(report)

    def receive_teammates(self, reports: list[BallReport]) -> None:
        for r in reports:
            self.team_ball_fusion.receive(r)

    def ball_report_from_message(self, msg, received_at: float) -> BallReport | None:
        """A teammate's TeamMessage (robots.comm.team_message) as a team-ball report."""
        if not msg.ball_valid:
            return None
        p = self.params
        std = math.hypot(p.ball_report_std_base + p.ball_report_std_per_metre * msg.distance_to_ball,
                         max(msg.pose_std[0], msg.pose_std[1]))
        return BallReport(msg.player_number, tuple(msg.ball_team), std, msg.ball_age, received_at)

    # ---- the stage ----------------------------------------------------------------
    def _own_report(self) -> BallReport | None:
        b, pose = self.ball, self.pose
        if not b.valid:
            return None
        bt = frames.point_rel_to_field(b.ball_rel, pose.pose_team)   # team frame
        d = math.hypot(*b.ball_rel)
        std = math.hypot(b.uncertainty, pose.std_xy + d * pose.std_theta)
        return BallReport(0, bt, std, b.age, self._now)

    def step(self, sensor: SensorFrame, odometry_delta: tuple[float, float, float], dt: float) -> Estimate:
        self._now = sensor.sim_time
        timer = self.timer
        v = (odometry_delta[0] / dt, odometry_delta[1] / dt, 0.0) if dt > 0 else None
        t = timer.start() if timer is not None else 0.0
        body = self.body_estimator.step(sensor, dt, velocity_body=v)
        if timer is not None:
            timer.stop("body_state", t)
        self.body = body
        fall = self.fall_odometry.step(sensor.gyro, body.gyro_offset, body.roll, body.pitch,
                                       body.fallen, dt, odometry_delta[2])
        if fall is not None:     # up again after a fall: what it turned and moved
            self.localisation.on_fall(fall.dtheta, fall.shift)
        t = timer.start() if timer is not None else 0.0
        self.localisation.predict(odometry_delta, dt)
        if timer is not None:
            timer.stop("localisation.predict", t)
        ox, oy, oth = self._odometry
        self._odometry = (ox + odometry_delta[0], oy + odometry_delta[1], oth + odometry_delta[2])
        self._camera_dt += dt
        if sensor.percepts is not None:
            self._camera_frame(sensor, body)
        return self._estimate(body)

    def _camera_frame(self, sensor: SensorFrame, body: BodyState) -> None:
        p, timer = self.params, self.timer
        t = timer.start() if timer is not None else 0.0
        cams = self.projector.camera_poses(sensor.joint_position, sensor.head_angles, body.roll, body.pitch)
        if timer is not None:
            timer.stop("projection.camera_poses", t)
            t = timer.start()
        ground = self.projector.project_with(sensor.percepts, cams)
        if timer is not None:
            timer.stop("projection.project", t)
        height = float(cams[0][2, 3])
        unstable = (max(abs(body.roll_rate), abs(body.pitch_rate)) > p.unstable_torso_rate
                    or body.fallen)
        if self._last_camera_height is not None and self._camera_dt > 0:
            unstable |= abs(height - self._last_camera_height) / self._camera_dt > p.unstable_camera_speed
        self._last_camera_height = height
        # The camera turns with the torso (gyro) and the neck (head joint rates): blur.
        head_rate = 0.0
        if self._last_head is not None and self._camera_dt > 0:
            head_rate = math.dist(sensor.head_angles, self._last_head) / self._camera_dt
        self._last_head = tuple(sensor.head_angles)
        omega = head_rate + math.sqrt(body.roll_rate ** 2 + body.pitch_rate ** 2 + body.yaw_rate ** 2)
        blur = p.blur_std_per_rad_s * omega
        ox, oy, oth = self._odometry
        odo = (float(ox), float(oy), float(oth))
        t = timer.start() if timer is not None else 0.0
        self.ball = self.ball_filter.step(ground.balls, odo, self._camera_dt, camera_unstable=unstable,
                                          extra_angle_std=blur)
        if timer is not None:
            timer.stop("ball_filter", t)
        if not unstable and abs(sensor.head_angles[0]) < p.view_miss_head_yaw \
                and self._ball_missed_in_view(cams) and self.ball_filter.missed_in_view():
            self.team_ball_fusion.forget(0)
            self.ball = self.ball_filter.estimate()
        own = self._own_report()
        if own is not None:
            self.team_ball_fusion.receive(own)
        t = timer.start() if timer is not None else 0.0
        self.team_ball = self.team_ball_fusion.step(self._now)
        if timer is not None:
            timer.stop("team_ball", t)
        seen = self.ball.age < 1e-9
        team_ball = None
        if self.team_ball.valid and set(self.team_ball.contributors) - {0}:
            team_ball = (self.team_ball.ball_team, self.team_ball.std)
        if not body.fallen:
            t = timer.start() if timer is not None else 0.0
            self.pose = self.localisation.update(ground, self.ball.ball_rel if seen else None, team_ball,
                                                 extra_angle_std=blur)
            if timer is not None:
                timer.stop("localisation.update", t)
        t = timer.start() if timer is not None else 0.0
        in_view = None
        if not unstable and abs(sensor.head_angles[0]) < p.view_miss_head_yaw:
            def in_view(rel: tuple[float, float]) -> bool:
                return any(point_in_view((rel[0], rel[1], 0.0), cam, p.view_miss_fov_fraction)
                           for cam in cams.values())
        self.robots = self.robot_filter.step(ground.robots, odo, self._camera_dt, in_view)
        if timer is not None:
            timer.stop("robot_filter", t)
        self._fields = self._frame_fields()
        self._odometry = (0.0, 0.0, 0.0)
        self._camera_dt = 0.0

    def _ball_missed_in_view(self, cams: dict[int, np.ndarray]) -> bool:
        """The ball track was not seen on this frame although it lies near, well inside a
        camera's view (a ghost from false positives, or a ball taken away)."""
        b, p = self.ball, self.params
        if not math.isfinite(b.age) or b.age < 1e-9:
            return False
        rx, ry = b.ball_rel
        if math.hypot(rx, ry) > p.view_miss_range:
            return False
        point = (rx, ry, self.projector.params.ball_radius)
        return any(point_in_view(point, cam, p.view_miss_fov_fraction) for cam in cams.values())

    def _frame_fields(self) -> tuple[PoseModel, BallModel, tuple[RobotObstacle, ...], TeamBallModel]:
        """The Estimate's parts that only a camera frame changes: made once a frame, not
        every tick."""
        loc = self.pose
        x, y, th = loc.pose_team
        pose = PoseModel(pose_team=(x, y, th), std=(loc.std_xy, loc.std_xy, loc.std_theta),
                         is_lost=loc.is_lost)
        b = self.ball
        if b.valid:
            ball = BallModel(valid=True, seen=b.age < 1e-9, rel=b.ball_rel,
                             team=frames.point_rel_to_field(b.ball_rel, loc.pose_team),
                             velocity_rel=b.velocity_rel,
                             velocity_team=frames.vector_rel_to_field(b.velocity_rel, th),
                             moving=b.ball_moving, age=b.age, uncertainty=b.uncertainty)
        else:
            ball = BallModel()
        robots = tuple(RobotObstacle(rel=t.robot_rel, side=_SIDES[t.is_teammate], age=t.age,
                                     uncertainty=t.uncertainty, fallen=t.fallen) for t in self.robots)
        tb = self.team_ball
        team_ball = TeamBallModel(team=tb.ball_team if tb.valid else None, std=tb.std,
                                  balls_visible_to_team=tb.balls_visible_to_team,
                                  contributors=tb.contributors)
        return pose, ball, robots, team_ball

    def _estimate(self, body: BodyState) -> Estimate:
        pose, ball, robots, team_ball = self._fields
        return Estimate(body=body, fallen=body.fallen, pose=pose, ball=ball, robots=robots,
                        team_ball=team_ball)


_SIDES = {True: "team", False: "opponent", None: "unknown"}
