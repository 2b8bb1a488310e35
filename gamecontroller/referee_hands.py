"""Where the referee's hands put robots: the touch-line spot of a removed robot, the
robots of a penalty shot, and the teams' own placing before the second half."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from field.markings import penalty_box_dims
from gamecontroller.referee_view import parse_robot_key
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def place_for_second_half(ref: Referee) -> None:
    """Rulebook, Initial Kick-off: before each half the teams place their robots on the
    touch lines of their own half. The sides have switched: each robot goes to the mirror
    image (through the centre spot) of where it stood at the start."""
    for key in sorted(ref.start_poses):
        x, y, theta = ref.start_poses[key]
        ref.place_robot(key, (-x, -y, math.remainder(theta + math.pi, 2 * math.pi)),
                        "half-time: placed by its team in its new half")
    # a robot removed in the first half re-enters on the touch line of its new half: its
    # removal spot, taken in the old own half, goes through the centre spot too
    for key in sorted(ref.robots):
        track = ref.track(key)
        if track.removal_spot is not None:
            x, y, theta = track.removal_spot
            track.removal_spot = (-x, -y, math.remainder(theta + math.pi, 2 * math.pi))


def set_up_penalty_shot(ref: Referee, kicking: int) -> None:
    """Rulebook, Penalty Kick (shoot-out): the referees place the ball on the penalty mark,
    the striker on the edge of the penalty area facing the goal, the keeper on the middle
    of the goal line; robots not taking part wait off the field."""
    d, p = ref.rules.field, ref.params
    goal = -ref.own_sign(kicking)          # the goal the striker attacks
    ref.place_ball((goal * (d.half_length - d.penalty_mark_distance), 0.0),
                   "penalty shot: ball on the penalty mark")
    area_length = penalty_box_dims(d)[0]
    facing_goal = 0.0 if goal > 0 else math.pi
    waiting = 0
    for key in sorted(ref.robots):
        team, number = parse_robot_key(key)
        penalty = ref.game.teams[team].player(number).penalty
        if penalty == Penalty.NONE and team == kicking:
            ref.place_robot(key, (goal * (d.half_length - area_length), 0.0, facing_goal),
                            "penalty shot: striker on the edge of the penalty area")
        elif penalty == Penalty.NONE:
            ref.place_robot(key, (goal * d.half_length, 0.0, facing_goal + math.pi),
                            "penalty shot: keeper on the goal line")
        else:
            side = 1.0 if waiting % 2 == 0 else -1.0
            x = -goal * (0.5 + (waiting // 2) * p.removal_spacing)
            ref.place_robot(key, (x, side * (d.half_width + p.removal_distance),
                                  -side * math.pi / 2.0),
                            "penalty shot: not taking part, off the field")
            waiting += 1
    ref.shot_touched_at = None


def removal_spot(ref: Referee, key: str) -> tuple[float, float, float]:
    """Outside the nearest touch line, in line with the own penalty mark, facing the
    field; a free place along the line in the own half if that one is taken."""
    dims, p = ref.rules.field, ref.params
    team = parse_robot_key(key)[0]
    sign = ref.own_sign(team)
    robot = ref.robots.get(key)
    y_robot = robot.pose_field[1] if robot is not None else 1.0
    side = 1.0 if y_robot >= 0 else -1.0
    x0 = sign * (dims.half_length - dims.penalty_mark_distance)
    y = side * (dims.half_width + p.removal_distance)
    taken = [t.removal_spot for k, t in ref.tracks.items()
             if k != key and t.removal_spot is not None]
    for i in range(2 * int(dims.half_length / p.removal_spacing) + 1):
        offset = ((i + 1) // 2) * p.removal_spacing * (1 if i % 2 else -1)
        x = x0 + offset
        if not 0.2 <= sign * x <= dims.half_length:
            continue
        if all(math.hypot(x - s[0], y - s[1]) >= p.removal_spacing - 1e-6 for s in taken):
            return (x, y, -side * math.pi / 2.0)
    return (x0, y, -side * math.pi / 2.0)
