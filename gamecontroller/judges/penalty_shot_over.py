"""Shoot-out: the shot is over once the ball stops after the striker's contact."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from gamecontroller import actions as a
from gamecontroller.referee_view import RefereeView, parse_robot_key

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, view: RefereeView) -> None:
    g = ref.game
    if ref.last_touch is not None and parse_robot_key(ref.last_touch)[0] == g.kicking_team \
            and ref.shot_touched_at is None:
        ref.shot_touched_at = ref.now
    if ref.shot_touched_at is None:
        return
    speed = math.hypot(view.ball_velocity[0], view.ball_velocity[1])
    if speed >= ref.params.still_speed:
        ref.ball_still_since = None
        return
    if ref.ball_still_since is None:
        ref.ball_still_since = ref.now
    if ref.now - ref.ball_still_since >= ref.params.early_set_still_time and \
            ref.now - ref.shot_touched_at > ref.params.early_set_still_time:
        ref.apply(a.FinishPenaltyShot(), "penalty shot: the ball stopped after the kick")
