"""Kick-off positions at SET: every robot on the field (or in its own goal) and in its own
half, outside the centre circle unless it is the kicking team's one kick-off player. A robot
whose penalty ended on this tick still stands at its removal spot, off the field: the
referee returns it to its re-entry point on the touch line at the end of the tick, so it is
judged there (the rules' own place for it), not where it waited."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from field import zones
from field.frames import point_field_to_team
from gamecontroller.referee_view import RobotView, parse_robot_key
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, robots: dict[str, RobotView]) -> None:
    dims = ref.rules.field
    half_line = dims.line_width / 2.0
    kicking = ref.game.kicking_team
    outside_own: dict[int, list[str]] = {0: [], 1: []}
    for key, robot in robots.items():
        team = parse_robot_key(key)[0]
        if ref.penalized(key):
            continue
        xy = robot.pose_field[:2]
        spot = ref.track(key).removal_spot
        if spot is not None:     # unpenalized this tick: judged at its re-entry point
            xy = (spot[0], math.copysign(dims.half_width, spot[1]))
        p_team = point_field_to_team(xy, ref.own_sign(team) < 0)
        in_own_goal = (p_team[0] < -dims.half_length
                       and abs(p_team[1]) < dims.goal_inner_width / 2.0)
        if not (zones.in_field(dims, p_team) or in_own_goal):
            ref.penalize(key, Penalty.ILLEGAL_POSITION, "not on the field at SET (kick-off)")
            continue
        if p_team[0] > half_line or (team != kicking and zones.in_centre_circle(dims, p_team)):
            outside_own[team].append(key)
    for team, keys in outside_own.items():
        if team == kicking:   # one kick-off player inside the centre circle is legal
            keys.sort(key=lambda k: math.hypot(*robots[k].pose_field[:2]))   # (never a returning robot)
            if keys and zones.in_centre_circle(dims, robots[keys[0]].pose_field[:2]):
                keys = keys[1:]
        for key in keys:
            ref.penalize(key, Penalty.ILLEGAL_POSITION, "not in a legal kick-off position at SET")
