"""A goal: the ball wholly over a goal line between the posts."""
from __future__ import annotations

from typing import TYPE_CHECKING

from field import zones
from gamecontroller import actions as a
from gamecontroller.referee_view import RefereeView, parse_robot_key

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, view: RefereeView) -> bool:
    """True when a goal was scored (nothing else is judged on that tick)."""
    goal_sign = zones.ball_in_goal(ref.rules.field, view.ball_position)
    if goal_sign == 0:
        return False
    scorer = 0 if ref.own_sign(1) == goal_sign else 1
    own_goal = ref.last_touch is not None and parse_robot_key(ref.last_touch)[0] != scorer
    reason = f"ball over the goal line at x {'+' if goal_sign > 0 else '-'}" + \
        (" (own goal)" if own_goal else "")
    ref.apply(a.ScoreGoal(scorer), reason)   # its "goal" event comes from Referee.apply
    return True
