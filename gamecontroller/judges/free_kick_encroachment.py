"""A defender still within the set-play distance of the ball after the grace time of a
free kick (kick-in, goal kick, corner kick, pushing free kick): illegal position."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from gamecontroller.referee_view import RefereeView, RobotView, parse_robot_key
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, view: RefereeView, robots: dict[str, RobotView]) -> None:
    bx, by = view.ball_position[0], view.ball_position[1]
    radius = ref.config.set_play_defender_distance
    for key, robot in robots.items():
        team = parse_robot_key(key)[0]
        track = ref.track(key)
        near = math.hypot(robot.pose_field[0] - bx, robot.pose_field[1] - by) < radius
        if team == ref.game.kicking_team or ref.penalized(key) or not near:
            track.near_ball_since = None
            continue
        if track.near_ball_since is None:
            track.near_ball_since = ref.now
        elif ref.now - track.near_ball_since >= ref.params.encroachment_grace:
            ref.penalize(key, Penalty.ILLEGAL_POSITION,
                         f"defender within {radius} m of the ball during a free kick")
