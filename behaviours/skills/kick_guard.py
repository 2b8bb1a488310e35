"""The own-goal guard: no kick or dribble from the own half may send the ball towards the
own goal, even when the robot's heading estimate is off. Pure functions, team frame (own
goal at negative x), SI units.

    forward_target(ball_team, target_team, params) -> target_team
    push_safe(pose_team, heading_std, ball_team, params) -> bool

A kick (and a dribble) drives the ball along the robot's heading. The robot kicks when its
estimated heading is within the kick tolerance (0.25 rad) of the line from the ball to the
target, so with a target steep to the side (a wing clearance from near the halfway line aims
83 deg off +x) the ball may leave more than 90 deg off +x, towards the own goal; and the
estimate's own error (its 1-sigma `std[2]`, or worse) adds to that. From the own half:
- `forward_target` turns a target about the ball so that the line to it is at most
  `max_target_angle` off +x (the length kept);
- `push_safe` allows the kick or dribble only when the estimated heading, widened by
  `heading_sigmas` times its standard deviation (at least `min_heading_error`), stays within
  `max_push_heading` of +x: the ball then leaves with a component towards the opponent
  goal whatever the error within that band. A lost pose is never safe there.
The balls in the opponent half are left alone (a kick back from there rolls about 5 m: it
cannot reach the own goal from beyond the halfway line on the carpet, docs/performance.md).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

from field.frames import wrap_angle


@dataclass(frozen=True)
class KickGuardParams:
    own_half_x: float = 0.0                      # m, team frame: balls behind this are guarded
    max_target_angle: float = math.radians(60.0)  # rad off +x for a target from the own half
    max_push_heading: float = math.radians(80.0)  # rad off +x for the widened heading (the goalie's seed limit)
    heading_sigmas: float = 2.0                  # the heading's standard deviations added
    min_heading_error: float = math.radians(5.0)  # rad added at least (the kick's own spread)


KICK_GUARD = KickGuardParams()


def forward_target(ball_team: tuple[float, float], target_team: tuple[float, float],
                   params: KickGuardParams = KICK_GUARD) -> tuple[float, float]:
    """`target_team`, or (from the own half, with the line from the ball to it more than
    `max_target_angle` off +x) the point as far from the ball on the line `max_target_angle`
    off +x on the target's side."""
    bx, by = ball_team
    if bx >= params.own_half_x:
        return target_team
    dx, dy = target_team[0] - bx, target_team[1] - by
    limit = params.max_target_angle
    angle = math.atan2(dy, dx)
    if abs(angle) <= limit:
        return target_team
    r = math.hypot(dx, dy)
    a = math.copysign(limit, dy if dy != 0.0 else 1.0)
    return (bx + r * math.cos(a), by + r * math.sin(a))


def push_safe(pose_team: tuple[float, float, float] | None, heading_std: float, ball_team: tuple[float, float] | None,
              params: KickGuardParams = KICK_GUARD, lost: bool = False) -> bool:
    """Whether a kick or dribble along the robot's heading cannot send the ball towards the
    own goal (see the module docstring). Without a pose or a ball: not safe."""
    if pose_team is None or ball_team is None:
        return False
    if ball_team[0] >= params.own_half_x:
        return True
    if lost or heading_std != heading_std:
        return False
    error = max(params.min_heading_error, params.heading_sigmas * heading_std)
    return abs(wrap_angle(pose_team[2])) + error <= params.max_push_heading


def refused_kick_params(striker_params):
    """The Striker skill's parameters with every kick refused by its heading check
    (`max_kick_heading_team` below any heading): the skill then lines up on the target
    instead (its align step turns the robot towards it), for the frame the guard refused."""
    return _REFUSED.get(striker_params) or _REFUSED.setdefault(
        striker_params, replace(striker_params, max_kick_heading_team=-1.0))


_REFUSED: dict = {}
