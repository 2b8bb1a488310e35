"""Request for pick-up: a robot whose process is dead is taken off the field."""
from __future__ import annotations

from typing import TYPE_CHECKING

from gamecontroller.referee_view import RobotView, parse_robot_key
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, key: str, robot: RobotView) -> None:
    track = ref.track(key)
    track.alive = robot.alive
    if robot.alive:
        return
    team, number = parse_robot_key(key)
    if ref.game.teams[team].player(number).penalty not in (
            Penalty.REQUEST_FOR_PICKUP, Penalty.SUBSTITUTE):
        ref.penalize(key, Penalty.REQUEST_FOR_PICKUP, "robot process dead: picked up")
