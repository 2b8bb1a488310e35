"""Leaving the field: a robot off the carpet (beyond the margin), unless it is inside a
goal; not judged between the shots of a shoot-out."""
from __future__ import annotations

from typing import TYPE_CHECKING

from field import zones
from gamecontroller.game import Phase, State
from gamecontroller.referee_view import RobotView
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, key: str, robot: RobotView) -> None:
    if ref.penalized(key):
        return
    dims = ref.rules.field
    x, y = robot.pose_field[0], robot.pose_field[1]
    if zones.on_carpet(dims, (x, y), ref.params.leaving_field_margin):
        return   # every robot every tick: the goal test only for one off the carpet
    in_goal = (abs(x) > dims.half_length and abs(y) < dims.goal_inner_width / 2.0
               and abs(x) < dims.half_length + dims.goal_depth + dims.line_width)
    if not in_goal:
        if ref.game.phase == Phase.PENALTY_SHOOTOUT and ref.game.state != State.PLAYING:
            return
        ref.penalize(key, Penalty.LEAVING_THE_FIELD, f"left the carpet at ({x:.2f}, {y:.2f})")
