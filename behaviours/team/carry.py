"""Whether the striker carries the ball on towards the goal (dribbles it) instead of
shooting from where it is. Pure function, team frame.

    carry(ball, opponents, target_key, target, carrying, open_play, params) -> bool

Why: a kick gives the ball about 2 m/s and the carpet stops it within about 5 m
(field.units.ROLLING_DECELERATION), so from the middle third a kick at the goal rarely
reaches it and hands the ball over: in three 5v5 matches of 2 x 3 min on c61680c
(out/s22/loss r000, r001 at 30 % and 60 % loss, out/s22/gilbert r000; `python -m
match.sweep.shot_analysis`-style reading of the world truth), 57 field-player kicks from the
middle third (|x| < 1.5 m), the next touch an opponent's after 39 of them, the ball 0.18 m
further on at that touch on average; of the 16 with no opponent within 1 m of the ball a
second before the kick, 12 were next touched by an opponent. A ball walked on while no
opponent is near keeps the ball and shoots from within `carry_shot_distance` of the goal.

The carry applies in open play only (the caller's `open_play`), when the shot target is a
point in the goal (centre or a post point: not a dodge past an opponent), the ball is at
least `carry_from_x` up the pitch (from the own third a kick clears it) and farther than
`carry_shot_distance` from the target, and no known opponent is within `carry_clear` of the
ball (hysteresis: a carry already under way goes on until one is within `carry_clear -
carry_clear_margin`). An opponent arriving ends it: the kick and the contest logic
(shot_target.py) take over.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

from behaviours.team.params import TeamParams

Point = tuple[float, float]
GOAL_KEYS = frozenset(("centre", "left_post", "right_post"))


def carry(ball: Point | None, opponents: Sequence[Point], target_key: str | None, target: Point,
          carrying: bool, open_play: bool, params: TeamParams) -> bool:
    """True: dribble the ball towards `target` instead of kicking it (module docstring)."""
    p = params
    if ball is None or not open_play or target_key not in GOAL_KEYS:
        return False
    bx, by = ball
    if bx < p.carry_from_x or math.hypot(target[0] - bx, target[1] - by) <= p.carry_shot_distance:
        return False
    clear = p.carry_clear - (p.carry_clear_margin if carrying else 0.0)
    return all(math.hypot(ox - bx, oy - by) >= clear for ox, oy in opponents)
