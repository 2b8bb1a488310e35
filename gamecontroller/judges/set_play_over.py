"""Ball free: a set play is over once the kicking team has moved the ball clearly."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from gamecontroller import actions as a
from gamecontroller.game import SetPlayKind
from gamecontroller.referee_view import RefereeView, parse_robot_key

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, view: RefereeView) -> None:
    g = ref.game
    if g.set_play == SetPlayKind.NONE or g.kicking_team is None:
        ref.set_play_ball = None
        return
    if ref.set_play_ball is None:
        ref.set_play_ball = (view.ball_position[0], view.ball_position[1])
        return
    moved = math.hypot(view.ball_position[0] - ref.set_play_ball[0],
                       view.ball_position[1] - ref.set_play_ball[1])
    if moved >= ref.params.ball_free_distance and ref.last_touch is not None \
            and parse_robot_key(ref.last_touch)[0] == g.kicking_team:
        ref.apply(a.FinishSetPlay(), "ball free: the kicking team moved the ball")
        ref.set_play_ball = None
