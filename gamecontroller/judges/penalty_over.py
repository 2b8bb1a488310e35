"""Penalty time over: the operator lifts the penalty (a picked-up robot comes back only
once its process is alive again)."""
from __future__ import annotations

from typing import TYPE_CHECKING

from gamecontroller import actions as a
from gamecontroller.game import EPS, State
from gamecontroller.referee_view import RobotView, robot_key
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee

# Tuples, not sets, of enum members: `in` on a tuple tests identity first, a set would call
# the enum's Python-level __hash__ (asked for every player every tick)
_NOT_SERVING = (Penalty.NONE, Penalty.SUBSTITUTE)
_RETURN_STATES = (State.READY, State.PLAYING, State.SET)


def judge(ref: Referee, robots: dict[str, RobotView]) -> None:
    for t, team in enumerate(ref.game.teams):
        for n, player in enumerate(team.players, start=1):
            if player.penalty in _NOT_SERVING or player.penalty_remaining > EPS:
                continue
            if ref.game.state not in _RETURN_STATES:
                continue
            key = robot_key(t, n)
            if player.penalty == Penalty.REQUEST_FOR_PICKUP and (
                    key not in robots or not robots[key].alive):
                continue
            ref.apply(a.UnpenalizePlayer(t, n), "penalty time over", key)
