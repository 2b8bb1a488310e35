"""The Striker skill: bring the ball towards a team-frame target with one kick.

    striker(board, target_team, params=STRIKER) -> StrikerAction(motion, sub_state)

1. approach: walk to the point `approach_distance` behind the ball on the line from the
   target through the ball, facing along that line. A robot in front of the ball (on the
   target's side) goes round it: the approach point moves sideways by `circle_offset`
   to the robot's side until it is behind.
2. align: close to the approach point and facing the target: small omnidirectional steps
   until the ball lies in front of the kicking foot (the foot on the ball's side).
3. kick: MotionRequest(kind="kick", kick_foot=...) when the ball is in the kick window
   and the robot faces the target within `kick_heading_tolerance`.

`max_kick_heading_team` (rad) is the exception a role can make: the robot kicks only when
its heading in the team frame is within it of +x (the goalie passes a value below pi/2,
so it never kicks towards its own goal; field players keep pi, any direction). Without a
ball in the robot's own filter the skill cannot align; it walks to the team ball.

The team-play roles extend this skill (dribble, pass) through its parameters and target;
its signature stays (board, target_team, params) -> StrikerAction.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import msgspec

from behaviours.skills.geometry import clamp, rel_to_team, wrap_angle
from behaviours.skills.walk import WALK_TO_POINT, WalkToPointParams, walk_to_point
from robots.motion.request import MotionRequest
from robots.representations import Blackboard


@dataclass(frozen=True)
class StrikerParams:
    approach_distance: float = 0.30       # m behind the ball on the line to the target
    circle_offset: float = 0.35           # m sideways while going round the ball
    behind_margin: float = 0.10           # m: the robot counts as behind the ball beyond this
    align_distance: float = 0.15          # m from the approach point: start aligning
    align_heading: float = 0.35           # rad of heading error: start aligning
    # the kick window 0.165-0.235 m ahead: the kick drives the ball at 1.85-2.0 m/s from 0.15
    # to 0.22 m and only taps it (0.2-0.35 m/s) from 0.10-0.14 m, where the foot already
    # touches it (robots/motion kick, in the world; left foot, ball 5 cm out); the robot
    # still steps in by 3-5 cm while the walk stops before the kick
    kick_x: float = 0.20                  # m, ball ahead of the feet for the kick
    kick_x_tolerance: float = 0.035       # m
    kick_y: float = 0.05                  # m, ball beside the robot's centre line, on the kicking foot
    kick_y_tolerance: float = 0.05        # m
    kick_heading_tolerance: float = 0.25  # rad between the robot's heading and ball -> target
    align_gain: float = 1.2               # (m/s) per m of ball offset while aligning
    max_kick_heading_team: float = math.pi  # rad; the goalie: below pi/2 (never towards the own goal)
    ball_age: float = 1.0                 # s: an older own ball is not used to align
    # rad: the ball at most this far off the heading while approaching (skills/head.py: the
    # bottom camera sees a ball near the feet up to a bearing of near_yaw_max 0.7 rad plus
    # its half field of view 0.49 rad; beyond, the shoulder hides it)
    ball_view: float = 0.9


STRIKER = StrikerParams()


class StrikerAction(msgspec.Struct, frozen=True):
    motion: MotionRequest
    sub_state: str                        # "approach" | "align" | "kick" | "no_ball"


def striker(board: Blackboard, target_team: tuple[float, float], params: StrikerParams = STRIKER,
            walk: WalkToPointParams = WALK_TO_POINT) -> StrikerAction:
    p = params
    est = board.estimate
    pose = est.pose.pose_team
    ball = est.ball
    own = ball.valid and ball.rel is not None and ball.age < p.ball_age
    if pose is None:
        return StrikerAction(MotionRequest(kind="stand"), "no_ball")
    if own and ball.team is not None:
        ball_team = ball.team
    elif own:
        ball_team = rel_to_team(ball.rel, pose)
    else:
        ball_team = est.team_ball.team
    if ball_team is None:
        return StrikerAction(MotionRequest(kind="stand"), "no_ball")
    dx, dy = target_team[0] - ball_team[0], target_team[1] - ball_team[1]
    norm = math.hypot(dx, dy)
    ux, uy = (dx / norm, dy / norm) if norm > 1e-6 else (math.cos(pose[2]), math.sin(pose[2]))
    kick_heading = math.atan2(uy, ux)
    if not own:
        motion = walk_to_point(board, (ball_team[0] - ux * p.approach_distance,
                                       ball_team[1] - uy * p.approach_distance, kick_heading),
                               params=walk)
        return StrikerAction(motion, "approach")
    # the robot relative to the ball, along and across the kick line
    rx, ry = pose[0] - ball_team[0], pose[1] - ball_team[1]
    along = rx * ux + ry * uy
    across = -rx * uy + ry * ux
    heading_error = wrap_angle(kick_heading - pose[2])
    ax, ay = ball_team[0] - ux * p.approach_distance, ball_team[1] - uy * p.approach_distance
    if along > -p.behind_margin:
        side = 1.0 if across >= 0.0 else -1.0          # go round on the robot's side
        target = (ax - uy * side * p.circle_offset, ay + ux * side * p.circle_offset,
                  _keeping_ball(kick_heading, pose, ball_team, p.ball_view))
        return StrikerAction(walk_to_point(board, target, use_avoidance=False, params=walk), "approach")
    to_approach = math.hypot(pose[0] - ax, pose[1] - ay)
    close_line = abs(across) < p.approach_distance
    if not close_line or (to_approach > p.align_distance and -along > p.approach_distance + p.align_distance) \
            or abs(heading_error) > p.align_heading:
        return StrikerAction(walk_to_point(board, (ax, ay, _keeping_ball(kick_heading, pose, ball_team, p.ball_view)),
                                           params=walk), "approach")
    bx, by = ball.rel
    foot = "left" if by >= 0.0 else "right"
    foot_y = p.kick_y if foot == "left" else -p.kick_y
    ex, ey = bx - p.kick_x, by - foot_y
    in_window = abs(ex) < p.kick_x_tolerance and abs(ey) < p.kick_y_tolerance
    heading_ok = abs(heading_error) < p.kick_heading_tolerance and abs(wrap_angle(pose[2])) <= p.max_kick_heading_team
    if in_window and heading_ok:
        return StrikerAction(MotionRequest(kind="kick", kick_foot=foot), "kick")
    forward = clamp(ex * p.align_gain, walk.max_forward)
    left = clamp(ey * p.align_gain, walk.max_left)
    turn = clamp(heading_error * walk.turn_gain, walk.max_turn)
    return StrikerAction(MotionRequest(kind="walk", walk=(forward, left, turn), speed=0.6), "align")


def _keeping_ball(heading: float, pose, ball_team, limit: float) -> float:
    """`heading`, turned towards the ball just enough that the ball stays within `limit` of
    it. Going round the ball facing the kick line, the ball passed beside the robot beyond
    the bottom camera's reach: in scenarios/team/striker_scores_from_in_front_of_the_ball.toml
    (a robot between the ball and the goal, facing the ball) it was lost at the robot's feet
    0.25 m away and the striker searched for 8 s, three seeds of three (docs/team.md, "Going
    round the ball")."""
    bearing = math.atan2(ball_team[1] - pose[1], ball_team[0] - pose[0])
    off = wrap_angle(bearing - heading)
    return heading if abs(off) <= limit else wrap_angle(bearing - math.copysign(limit, off))
