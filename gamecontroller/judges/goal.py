"""A goal: the ball wholly over a goal line between the posts. Its reason says "own goal"
when a robot of the conceding team touched the ball last, unless that touch deflected a
shot on target shortly before (Referee._touched): then "a deflected shot"."""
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
    defended = ref.last_touch is not None and parse_robot_key(ref.last_touch)[0] != scorer
    deflected = defended and ref.deflected_at is not None \
        and ref.now - ref.deflected_at <= ref.params.deflection_window
    reason = f"ball over the goal line at x {'+' if goal_sign > 0 else '-'}" + \
        (" (a deflected shot)" if deflected else " (own goal)" if defended else "")
    ref.apply(a.ScoreGoal(scorer), reason)   # its "goal" event comes from Referee.apply
    return True
