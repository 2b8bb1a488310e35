"""Pushing: two robots of different teams in contact for the contact time, one moving
into the other. Near the ball it also gives a pushing free kick, or a penalty kick when
the pushed robot is in the pusher's own penalty area."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from field import zones
from gamecontroller.game import SetPlayKind
from gamecontroller.referee_view import RefereeView, RobotView
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, view: RefereeView, robots: dict[str, RobotView]) -> None:
    live: set[tuple[str, str]] = set()
    contact_since = ref.contact_since
    for a_key, b_key in view.contacts:
        if a_key not in robots or b_key not in robots:
            continue
        pair = tuple(sorted((a_key, b_key)))
        ra, rb = robots[pair[0]], robots[pair[1]]
        if ra.team == rb.team:
            continue   # pushing is only between players of different teams
        live.add(pair)  # type: ignore[arg-type]
        since = contact_since.setdefault(pair, ref.now)  # type: ignore[arg-type]
        if ref.now - since < ref.params.pushing_contact_time:
            continue
        pusher = _pusher(ref, ra, rb)
        if pusher is None:
            continue
        pushed = rb if pusher is ra else ra
        _call(ref, view, pusher, pushed)
        contact_since.pop(pair, None)  # type: ignore[arg-type]
    for pair in list(contact_since):
        if pair not in live:
            del contact_since[pair]


def _pusher(ref: Referee, ra: RobotView, rb: RobotView) -> RobotView | None:
    """The robot moving into the other (faster towards it than the other is towards it);
    stationary, fallen and getting-up robots, and a goalkeeper in its own penalty area,
    cannot push."""
    dx, dy = rb.pose_field[0] - ra.pose_field[0], rb.pose_field[1] - ra.pose_field[1]
    d = math.hypot(dx, dy) or 1.0
    ux, uy = dx / d, dy / d
    va = ra.velocity_field[0] * ux + ra.velocity_field[1] * uy
    vb = -(rb.velocity_field[0] * ux + rb.velocity_field[1] * uy)
    for robot, speed, other_speed in ((ra, va, vb), (rb, vb, va)):
        if speed >= ref.params.pushing_min_speed and speed > other_speed \
                and not robot.fallen and not _keeper_in_own_area(ref, robot) \
                and not ref.penalized(robot.key):
            return robot
    return None


def _keeper_in_own_area(ref: Referee, robot: RobotView) -> bool:
    keeper = ref.game.teams[robot.team].goalkeeper
    return robot.number == keeper and zones.in_penalty_area(
        ref.rules.field, robot.pose_field[:2], ref.own_sign(robot.team))


def _call(ref: Referee, view: RefereeView, pusher: RobotView, pushed: RobotView) -> None:
    near_ball = math.hypot(pusher.pose_field[0] - view.ball_position[0],
                           pusher.pose_field[1] - view.ball_position[1]) \
        <= ref.params.pushing_ball_radius
    then = SetPlayKind.NONE
    g = ref.game
    if near_ball and g.set_play == SetPlayKind.NONE and g.config.has_set_plays:
        in_area = zones.in_penalty_area(ref.rules.field, pushed.pose_field[:2],
                                        ref.own_sign(pusher.team))
        then = SetPlayKind.PENALTY_KICK if in_area else SetPlayKind.PUSHING_FREE_KICK
    reason = f"pushing {pushed.key}"
    if ref.penalize(pusher.key, Penalty.PLAYER_PUSHING, reason, then) and \
            then == SetPlayKind.PENALTY_KICK:
        sign = ref.own_sign(pusher.team)
        mark = sign * (ref.rules.field.half_length - ref.rules.field.penalty_mark_distance)
        ref.place_ball((mark, 0.0), "penalty kick: ball on the penalty mark")
