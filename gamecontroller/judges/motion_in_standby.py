"""Rulebook, Motion in Standby: a robot that walks before the ready signal gets its whole
team penalized (in place) until the ready phase is over. A fallen robot getting up is not
walking: while it is down its reference pose follows it, and what counts is how far it
moves once it stands."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from gamecontroller.referee_view import RobotView, robot_key
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, robots: dict[str, RobotView]) -> None:
    for key, robot in robots.items():
        if robot.fallen:
            ref.standby_poses[key] = robot.pose_field
            continue
        start = ref.standby_poses.setdefault(key, robot.pose_field)
        moved = math.hypot(robot.pose_field[0] - start[0], robot.pose_field[1] - start[1])
        if moved <= ref.params.motion_in_set_translation or ref.penalized(key):
            continue
        team = robot.team
        for number in ref.config.playing_jerseys(team):
            ref.penalize(robot_key(team, number), Penalty.ILLEGAL_MOTION_IN_STANDBY,
                         f"team {team}: {key} moved {moved:.2f} m in STANDBY")
