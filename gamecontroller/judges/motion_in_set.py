"""Motion in SET: a robot that moves from where it stood when SET began is penalized in
place and put back. A fallen robot getting up is not walking (as in STANDBY,
motion_in_standby.py): while it is down its reference pose follows it, and what counts is
how far it moves once it stands. On the first tick of a kick-off's SET the kick-off
positions are judged (kick_off_position.py)."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from gamecontroller.game import Phase, SetPlayKind
from gamecontroller.judges import kick_off_position
from gamecontroller.referee_view import RobotView
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, robots: dict[str, RobotView]) -> None:
    g = ref.game
    first = all(ref.track(k).set_pose is None for k in robots)
    for key, robot in robots.items():
        track = ref.track(key)
        if track.set_pose is None:
            track.set_pose = robot.pose_field
            continue
        if robot.fallen:
            track.set_pose = robot.pose_field
            continue
        if ref.penalized(key):
            continue
        moved = math.hypot(robot.pose_field[0] - track.set_pose[0],
                           robot.pose_field[1] - track.set_pose[1])
        if moved > ref.params.motion_in_set_translation:
            if ref.penalize(key, Penalty.ILLEGAL_MOTION_IN_SET, f"moved {moved:.2f} m in SET"):
                ref.place_robot(key, track.set_pose, "motion in set: moved back")
    if first and g.set_play == SetPlayKind.KICK_OFF and g.phase != Phase.PENALTY_SHOOTOUT:
        kick_off_position.judge(ref, robots)
