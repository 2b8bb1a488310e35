"""Beyond shooting range the striker kicks the ball forward in the clear direction nearest
to the one it comes from, instead of first walking round the ball onto the line to the
goal. Pure function, team frame.

    least_turn_target(ball, robot, opponents, dims, previous, params) -> (key, target) | None

Why: in six 5v5 matches of 2 x 3 min (6723055; the world truth against the strikers' debug
stream) a striker spent 20 % of its striking time approaching within 0.5 m of the ball and
10 % more aligning there: walking round the ball and stepping onto the line from the
ball to its shot target, a point in the goal even from the middle third, where a kick does
not reach the goal (a kick rolls about 5 m) and precision buys nothing. A kick forward in
about the direction the robot already comes from starts sooner.

The candidates: the directions `free_kick_step` apart within `free_kick_span` either side
of the line from the ball to the opponent goal's centre (from the own half at most
kick_guard's `max_target_angle` off +x, the own-goal guard's limit), each with a roll of
`free_kick_roll` that stays inside the touchlines (`shot_dodge_margin`: no kick-in for the
opponent) and does not leave over the goal line beside the goal (no goal kick); the
median roll, not shot_target's longest (a ball kicked from the middle is next touched
within a few metres, mostly by an opponent), and clear of the known opponents (shot_target's block test:
the line and the opponent at the ball). The chosen one turns least from the direction from
the robot to the ball; the previous choice is kept while clear and within
`free_kick_turn_margin` of the best, so the approach does not swing between two.
The aim point is `free_kick_aim` on from the ball: near, so that the striker's heading
tolerance (striker_play.py: `kick_aim_margin` beside the target) is the skill's widest.

Only beyond `free_kick_distance` from the goal centre (within it the striker shoots:
shot_target.py); None when no candidate is clear (the caller keeps its shot target).
"""
from __future__ import annotations

import math
from collections.abc import Sequence

from behaviours.skills.kick_guard import KICK_GUARD
from behaviours.team.params import TeamParams
from behaviours.team.shot_target import _blocked
from field.presets import FieldDims

Point = tuple[float, float]
_KEYS: dict[int, str] = {}


def _key(i: int) -> str:
    key = _KEYS.get(i)
    if key is None:
        key = _KEYS[i] = f"free_{i:+d}"
    return key


def least_turn_target(ball: Point, robot: Point, opponents: Sequence[Point], dims: FieldDims,
                      previous: str | None, params: TeamParams) -> tuple[str, Point] | None:
    """(key, target) of the forward kick (module docstring), or None."""
    p = params
    bx, by = ball
    gx = dims.half_length
    if math.hypot(gx - bx, by) <= p.free_kick_distance:
        return None
    base = math.atan2(-by, gx - bx)
    come = math.atan2(by - robot[1], bx - robot[0])
    roll_limit = dims.half_width - p.shot_dodge_margin
    goal_half = dims.goal_inner_width / 2.0
    roll = p.free_kick_roll
    own_half_limit = KICK_GUARD.max_target_angle if bx < KICK_GUARD.own_half_x else math.pi
    n = int(p.free_kick_span / p.free_kick_step + 1e-9) if p.free_kick_step > 0.0 else 0
    best: tuple[str, Point] | None = None
    best_turn = math.inf
    kept: tuple[str, Point] | None = None
    kept_turn = math.inf
    for i in range(-n, n + 1):
        h = base + i * p.free_kick_step
        if abs(h) > own_half_limit:
            continue
        c, s = math.cos(h), math.sin(h)
        if c <= 0.0 or abs(by + roll * s) > roll_limit:
            continue
        if bx + roll * c > gx and abs(by + (gx - bx) * s / c) > goal_half:
            continue                   # out over the goal line beside the goal: a goal kick
        target = (bx + p.free_kick_aim * c, by + p.free_kick_aim * s)
        if _blocked(ball, target, opponents, p, p.shot_block_width, p.shot_contest_angle):
            continue
        turn = abs(math.remainder(h - come, math.tau))
        key = _key(i)
        if key == previous:
            kept, kept_turn = (key, target), turn
        if turn < best_turn:
            best, best_turn = (key, target), turn
    if kept is not None and kept_turn <= best_turn + p.free_kick_turn_margin:
        return kept
    return best
