"""walkToPoint (seed 5.3, footnote 1: "an external function that handles all walking tasks
and how you want to walk, such as whether you should face the ball or use avoidance for
obstacles").

`walk_to_point(board, target_team, urgency, keep_facing, use_avoidance)` returns the
MotionRequest that walks the robot to the team-frame pose `target_team` (x, y, heading):
- far from the target (beyond `far_distance`) and not keep_facing: face the target and
  walk forwards (turning on the spot first when it lies well to the side);
- near it, or with keep_facing: walk omnidirectionally, facing the ball (keep_facing,
  when a ball is known) or the target's heading;
- obstacle avoidance (use_avoidance): every robot-filter track (board.estimate.robots)
  and every fixed obstacle the caller names (goal posts) within `avoid_radius` ahead
  pushes the walk sideways, away from it, the harder the closer it is;
- at the target (within `arrived_distance` and `arrived_heading`): stand.

The walk is asked for in m/s and rad/s (MotionRequest.walk = forward, left, turn; robot
frame); `speed` is the urgency 0..1 that scales the walk engine's limits
(robots/motion/walk_engine.py: 0.35 m/s, 0.15 m/s, 100 deg/s commanded).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from behaviours.skills.geometry import Pose
from robots.motion.request import MotionRequest
from robots.motion.walk_engine import WalkParameters
from robots.representations import Blackboard

_WALK = WalkParameters()
_PI, _TWO_PI = math.pi, 2.0 * math.pi
STAND = MotionRequest(kind="stand")


@dataclass(frozen=True)
class WalkToPointParams:
    max_forward: float = _WALK.max_forward    # m/s, the walk engine's command limits
    max_left: float = _WALK.max_left          # m/s
    max_turn: float = _WALK.max_turn          # rad/s
    position_gain: float = 1.5                # (m/s) per m of distance: full speed beyond ~0.25 m
    turn_gain: float = 1.5                    # (rad/s) per rad of heading error
    far_distance: float = 0.5                 # m: beyond, face the target and walk forwards
    turn_first_angle: float = 0.8             # rad: a target further to the side: turn on the spot first
    arrived_distance: float = 0.05            # m
    arrived_heading: float = 0.1              # rad
    avoid_radius: float = 0.6                 # m: tracks this close ahead push the walk sideways
    avoid_gain: float = 0.3                   # m/s of sideways push at contact
    avoid_max_age: float = 1.0                # s: older tracks are ignored


WALK_TO_POINT = WalkToPointParams()


def known_ball_team(board: Blackboard) -> tuple[float, float] | None:
    """The own ball in the team frame if the filter has one, else the team ball."""
    ball = board.estimate.ball
    if ball.valid and ball.team is not None:
        return ball.team
    return board.estimate.team_ball.team


def walk_to_point(board: Blackboard, target_team: Pose, urgency: float = 1.0, keep_facing: bool = False,
                  use_avoidance: bool = True, face_team: tuple[float, float] | None = None,
                  fixed_obstacles_team: tuple[tuple[float, float], ...] = (),
                  params: WalkToPointParams = WALK_TO_POINT) -> MotionRequest:
    """The walk to `target_team` (x, y, heading; team frame). keep_facing: face
    `face_team` (default: the known ball) while walking; urgency 0..1 scales the speed.
    use_avoidance: the robot filter's tracks and `fixed_obstacles_team` (team-frame
    points such as goal posts) push the walk aside."""
    pose = board.estimate.pose.pose_team
    if pose is None:
        return STAND
    p = params
    px, py, pt = pose
    c, s = math.cos(pt), math.sin(pt)
    dx, dy = target_team[0] - px, target_team[1] - py
    fx, fy = c * dx + s * dy, -s * dx + c * dy          # team_to_rel, the rotation written out
    distance = math.hypot(fx, fy)
    bearing = math.atan2(fy, fx)
    face = None
    if keep_facing:
        face = face_team
        if face is None:       # known_ball_team written out
            ball = board.estimate.ball
            face = ball.team if ball.valid and ball.team is not None else board.estimate.team_ball.team
    # geometry.wrap_angle written out: on a robot every call runs cold, and each function a
    # call enters costs a few us more than its arithmetic
    if face is not None:
        heading_error = (math.atan2(face[1] - py, face[0] - px) - pt + _PI) % _TWO_PI - _PI
    elif distance > p.far_distance:
        heading_error = bearing
    else:
        heading_error = (target_team[2] - pt + _PI) % _TWO_PI - _PI
    if distance < p.arrived_distance and abs(heading_error) < p.arrived_heading:
        return STAND
    speed = min(distance * p.position_gain, p.max_forward)
    if face is None and distance > p.far_distance:
        forward = speed * max(0.0, math.cos(bearing)) if abs(bearing) < p.turn_first_angle else 0.0
        left = 0.0
    else:
        scale = speed / distance if distance > 1e-9 else 0.0
        forward, left = fx * scale, fy * scale
    if use_avoidance:
        max_age = p.avoid_max_age
        points = []
        for t in board.estimate.robots:
            if t.age <= max_age:
                points.append(t.rel)
        for ox, oy in fixed_obstacles_team:
            dx, dy = ox - px, oy - py
            points.append((c * dx + s * dy, -s * dx + c * dy))
        push = _avoidance(points, fx, fy, distance, p) if points else 0.0
        if push:
            forward -= push * fy / distance   # along the path's left normal (-uy, ux)
            left += push * fx / distance
    # geometry.clamp written out, as wrap_angle above
    turn, limit = heading_error * p.turn_gain, p.max_turn
    turn = limit if turn > limit else (-limit if turn < -limit else turn)
    limit = p.max_forward
    forward = limit if forward > limit else (-limit if forward < -limit else forward)
    limit = p.max_left
    left = limit if left > limit else (-limit if left < -limit else left)
    return MotionRequest("walk", (forward, left, turn), max(0.0, min(1.0, urgency)))   # kind, walk, speed


def _avoidance(points: list[tuple[float, float]], fx: float, fy: float, distance: float,
               p: WalkToPointParams) -> float:
    """Push (m/s) along the path's left normal, away from tracks ahead on the way to the
    target (negative: to the right)."""
    if distance < 1e-9:
        return 0.0
    ux, uy = fx / distance, fy / distance
    push = 0.0
    for ox, oy in points:
        along = ox * ux + oy * uy
        if along <= 0.0 or along > distance + p.avoid_radius:
            continue
        across = -ox * uy + oy * ux        # + : the track is left of the path
        d = math.hypot(ox, oy)
        if d >= p.avoid_radius or abs(across) >= p.avoid_radius:
            continue
        strength = p.avoid_gain * (1.0 - d / p.avoid_radius)
        side = -1.0 if across >= 0.0 else 1.0
        push += side * strength
    return push
