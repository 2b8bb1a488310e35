"""Minimal skills and head angles for FieldPlayer's tests and for running the team logic
before the shared ones (behaviours/skills/, behaviours/head_action.py) are plugged in
(behaviours/team/seam.py). Deliberately plain: a proportional walk like behaviours/simple.py,
a waypoint round the first robot on the path, a kick when the ball is close in front."""
from __future__ import annotations

import math

from behaviours.team import positions as pos
from behaviours.team.params import TeamParams
from field.presets import FieldDims
from robots.motion.request import MotionRequest
from robots.representations import Blackboard, HeadRequest

STAND = MotionRequest(kind="stand")
_WALK_SPEED = 0.35          # m/s, the walk's command limit (robots/motion/walk_engine.py max_forward)
_MAX_TURN = 1.2             # rad/s commanded
_TURN_GAIN = 1.5            # rad/s per rad
_KICK_DISTANCE = 0.20       # m: ball this close in front: kick (behaviours/simple.py)
_KICK_ALIGNMENT = 0.25      # rad
_BEHIND_BALL = 0.25         # m: the approach point behind the ball on the kick line


class LocalSkills:
    def __init__(self, dims: FieldDims, params: TeamParams = TeamParams()) -> None:
        self.dims, self.params = dims, params

    def walk_to_point(self, board: Blackboard, target_team, urgency: float = 1.0,
                      keep_facing: bool = False, use_avoidance: bool = True) -> MotionRequest:
        pose = board.estimate.pose.pose_team
        if pose is None:
            return STAND
        goal = (target_team[0], target_team[1])
        if use_avoidance:
            mates = [t.message.pose_team[:2] for t in board.teammates.values()
                     if board.sim_time - t.received_time <= self.params.teammate_timeout]
            obstacles = pos.obstacles_team(pose, [r.rel for r in board.estimate.robots], mates)
            goal = pos.path_waypoint(pose[:2], goal, obstacles, self.params.obstacle_clearance,
                                     self.dims, self.params)
        dx, dy = goal[0] - pose[0], goal[1] - pose[1]
        c, s = math.cos(pose[2]), math.sin(pose[2])
        fx, fy = c * dx + s * dy, -s * dx + c * dy
        distance = math.hypot(fx, fy)
        speed = max(0.05, min(1.0, urgency))
        if distance < self.params.position_tolerance:
            err = _wrap(target_team[2] - pose[2])
            if abs(err) < 0.2:
                return STAND
            return MotionRequest(kind="walk", walk=(0.0, 0.0, _clip(_TURN_GAIN * err, _MAX_TURN)), speed=speed)
        if keep_facing and distance < 1.0:
            err = _wrap(target_team[2] - pose[2])
            v = min(_WALK_SPEED, distance) / max(distance, 1e-6)
            return MotionRequest(kind="walk", walk=(fx * v, _clip(fy * v, 0.15), _clip(_TURN_GAIN * err, _MAX_TURN)),
                                 speed=speed)
        bearing = math.atan2(fy, fx)
        forward = _WALK_SPEED * max(0.0, math.cos(bearing)) if abs(bearing) < 0.8 else 0.0
        return MotionRequest(kind="walk", walk=(forward, 0.0, _clip(_TURN_GAIN * bearing, _MAX_TURN)), speed=speed)

    def strike(self, board: Blackboard, target_team, dribble: bool = False) -> MotionRequest:
        """`dribble` is ignored: the minimal skill only kicks."""
        ball = board.estimate.ball
        pose = board.estimate.pose.pose_team
        if ball.rel is not None and ball.valid:
            bx, by = ball.rel
            if math.hypot(bx, by) < _KICK_DISTANCE and abs(math.atan2(by, bx)) < _KICK_ALIGNMENT:
                return MotionRequest(kind="kick", kick_foot="left" if by >= 0.0 else "right")
        ball_team = ball.team if ball.valid and ball.team is not None else board.estimate.team_ball.team
        if pose is None or ball_team is None:
            return self.search(board)
        ux, uy = target_team[0] - ball_team[0], target_team[1] - ball_team[1]
        n = math.hypot(ux, uy) or 1.0
        heading = math.atan2(uy, ux)
        behind = (ball_team[0] - ux / n * _BEHIND_BALL, ball_team[1] - uy / n * _BEHIND_BALL, heading)
        if math.hypot(behind[0] - pose[0], behind[1] - pose[1]) < 0.15:
            return MotionRequest(kind="walk", walk=(0.15, 0.0, _clip(_TURN_GAIN * _wrap(heading - pose[2]), _MAX_TURN)))
        return self.walk_to_point(board, behind, 1.0, keep_facing=True, use_avoidance=False)

    def search(self, board: Blackboard) -> MotionRequest:
        return MotionRequest(kind="walk", walk=(0.0, 0.0, 0.6))


class LocalHead:
    """Head angles: the ball's bearing when tracking it, a slow sweep when localising."""
    SWEEP_PERIOD = 4.0      # s for one sweep left-right-left
    SWEEP_YAW = 1.4         # rad

    def head(self, board: Blackboard, action: str) -> HeadRequest | None:
        if action == "track_ball":
            rel = board.estimate.ball.rel
            if rel is None:
                return HeadRequest(yaw=self.SWEEP_YAW * math.sin(2 * math.pi * board.sim_time / self.SWEEP_PERIOD),
                                   pitch=0.3)
            d = math.hypot(rel[0], rel[1])
            return HeadRequest(yaw=_clip(math.atan2(rel[1], rel[0]), 2.0),
                               pitch=max(-0.3, min(0.45, math.atan2(0.45, max(d, 0.1)) - 0.1)))
        if action == "localise":
            return HeadRequest(yaw=self.SWEEP_YAW * math.sin(2 * math.pi * board.sim_time / self.SWEEP_PERIOD),
                               pitch=0.0, speed=1.5)
        return None


def _clip(v: float, limit: float) -> float:
    return max(-limit, min(limit, v))


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi
