"""Time to ball: how long a robot needs to reach the ball and be lined up to kick it to the
target, from its pose and the ball, with the walk's measured speeds (docs/motion.md:
0.27 m/s forward, 70 deg/s turning) and penalties for what slows it or makes it unsure.

    walking   distance to the ball / walk speed (+ the ramp from standing when far)
    turning   |bearing of the ball| + half of the turn from the approach line onto the
              line to the target (the omnidirectional walk turns while it walks), / turn speed
    detour    a robot on the target's side of the ball must walk round it:
              detour * (1 - cos(angle between approach and kick line)) / 2, / walk speed
    penalties fallen (a get-up), ball only from the team (not seen itself), penalized (inf)

One plain function of floats: called on every camera frame by every robot (no numpy).
"""
from __future__ import annotations

import math

from behaviours.team.params import TeamParams

Point = tuple[float, float]
Pose = tuple[float, float, float]


def time_to_ball(pose_team: Pose | None, ball_team: Point | None, target_team: Point,
                 params: TeamParams, *, fallen: bool = False, penalized: bool = False,
                 ball_seen: bool = True) -> float:
    """Seconds to reach the ball lined up to kick it towards `target_team`; inf for a
    penalized robot, `ball_unknown_time` without a pose or a ball; at most `time_to_ball_cap`
    (finite values only: the message field is finite)."""
    if penalized:
        return math.inf
    if pose_team is None or ball_team is None:
        return params.ball_unknown_time
    return time_to_ball_along(pose_team, ball_team,
                              math.atan2(target_team[1] - ball_team[1], target_team[0] - ball_team[0]),
                              params, fallen, ball_seen)


def time_to_ball_along(pose_team: Pose, ball_team: Point, kick: float, params: TeamParams,
                       fallen: bool = False, ball_seen: bool = True) -> float:
    """time_to_ball of a robot that is not penalized, with a pose and a ball, and the kick
    line's direction `kick` (rad, team frame: ball to target) given: the same kick line
    for every teammate of one frame is worked out once."""
    p = params
    x, y, theta = pose_team
    bx, by = ball_team
    dx, dy = bx - x, by - y
    distance = math.hypot(dx, dy)
    approach = math.atan2(dy, dx)
    # _wrap written out (called on every frame for every teammate)
    bearing = abs((approach - theta + math.pi) % _TWO_PI - math.pi)
    alpha = abs((kick - approach + math.pi) % _TWO_PI - math.pi)
    t = distance / p.walk_speed
    if distance > 0.3:
        t += p.ramp_time
    t += (bearing + 0.5 * alpha) / p.turn_speed
    t += p.behind_ball_detour * (1.0 - math.cos(alpha)) * 0.5 / p.walk_speed
    t += p.kick_align_time * (alpha / math.pi)
    if fallen:
        t += p.fallen_penalty
    if not ball_seen:
        t += p.ball_unseen_penalty
    cap = p.time_to_ball_cap
    return cap if cap < t else t


_TWO_PI = 2.0 * math.pi


def _wrap(a: float) -> float:
    return (a + math.pi) % _TWO_PI - math.pi
