"""Where the striker shoots: a point in the opponent goal, or past an opponent, with the
ball's path to it clear of the opponents this robot knows of. Pure function, team frame.

    shot_target(ball, opponents, dims, previous, params) -> (key, target)

Why: in two 5v5 matches of 2 x 60 s every kick gave the ball its clean 1.8-2.1 m/s, yet
half of them (7 of 14 in one) hit an opponent 0.5-1 m further on, at the opponent's feet:
the two strikers come to the ball from opposite sides, each lining up on the line from its
target through the ball, so the opponent's striker stands on this one's line to the goal
centre, and a kick at the goal centre is a kick at its shins.

The candidates, in order of preference: the goal centre, the two points `shot_post_inset`
inside the posts (the near one first), then kicks turned `shot_dodge_angle` (towards the
middle of the pitch first), then
`shot_dodge_angle_wide` away from the line to the goal centre (each side, a point 2 m
ahead, kept `shot_dodge_margin` inside the touchlines; one whose 5 m roll would leave
the pitch is dribbled, see below). A candidate
is blocked when an opponent is between `shot_block_near` and `shot_block_range` of the
ball along the candidate's line (but not beyond the target) and within a width of the line.
The opponents' tracks are noisy (0.1-0.2 m at 1-1.5 m), so the choice has hysteresis: the
previous choice (its key) is kept until blocked within `shot_block_width -
shot_switch_margin`; a new one is the first clear by `shot_block_width +
shot_switch_margin`, else the first clear by `shot_block_width`, the dodges to kick before
those to dribble; with every candidate blocked the one turned farthest from an opponent at
the ball (`_least_contested`), and with none at the ball the goal centre is the target. A dodge whose 5 m roll would leave over a touchline
or over the goal line beside the goal is dribbled instead of kicked (`is_dribble`), and a dribble ends as soon as
a shot at the goal is clear by the wider width. Tracks nearer than `shot_block_near` along the line
are left out of that test: the robot filter reports robots at the ball that are not there
(collision_guard.py), and they turned every candidate but the widest dodge into a block.

An opponent at the ball is a block of its own: its centre within `shot_contest_range` of
the ball (beyond `guard_ball_ghost`, nearer is no robot) blocks every candidate whose
direction from the ball is within `shot_contest_angle` of the direction to it (hysteresis
`shot_contest_margin`, as for the width). Why: in six 5v5 matches of 2 x 3 min (commits
3d2dfb9, 38495a5; `python -m match.sweep.shot_analysis`) 32 of 36 shots towards the goal
were blocked by an opponent, 27 of them within 0.35 m of the kick (0.03-0.2 s after it):
the opposing striker lined up face to face on the other side of the ball, its centre
0.19-0.40 m from it, its feet at the ball. The robot filter saw it there (0.45 m ahead of the
striker, 3078 of 3115 near-ball opponent tracks of strikers aligning, kicking or dribbling were a real
robot, the others ghosts), but along the line it is nearer than `shot_block_near`, so
every kick went into its shins. A kick turned more than ~50 deg off the direction to a robot whose centre is
0.22 m from the ball passes its feet (their reach about 0.12 m, the ball's radius 0.05 m).
"""
from __future__ import annotations

import math
from collections.abc import Sequence

from behaviours.team.params import TeamParams
from field.presets import FieldDims

Point = tuple[float, float]
DODGE_DISTANCE = 2.0   # m from the ball: a dodge kick's aim point
DODGE_ROLL = 5.0       # m a kick's ball rolls (2 m/s, 0.4 m/s^2 on the carpet: docs/performance.md)


def _blocked(ball: Point, target: Point, opponents: Sequence[Point], p: TeamParams, width: float,
             cone: float) -> bool:
    """Whether an opponent stands in the way of the kick from `ball` to `target`: one
    `shot_block_near`-`shot_block_range` ahead within `width` of the line, or one at the
    ball (its centre within `shot_contest_range`) within `cone` rad of the kick's direction."""
    dx, dy = target[0] - ball[0], target[1] - ball[1]
    n = math.hypot(dx, dy)
    if n < 1e-6:
        return False
    ux, uy = dx / n, dy / n
    reach = min(n, p.shot_block_range)
    cos_cone = math.cos(cone)
    ghost, contest = p.guard_ball_ghost, p.shot_contest_range
    for ox, oy in opponents:
        rx, ry = ox - ball[0], oy - ball[1]
        along = rx * ux + ry * uy
        if p.shot_block_near < along <= reach and abs(-rx * uy + ry * ux) < width:
            return True
        d = math.hypot(rx, ry)
        if ghost < d < contest and along > d * cos_cone:
            return True
    return False


_DODGE_KEYS: dict[float, tuple[str, str, str, str]] = {}    # angle -> the dodges' keys (kick, dribble)
DRIBBLE_PREFIX = "dribble_"


def _dodge_keys(angle: float) -> tuple[str, str, str, str]:
    keys = _DODGE_KEYS.get(angle)
    if keys is None:
        keys = _DODGE_KEYS[angle] = (f"dodge_left_{angle:.2f}", f"dodge_right_{angle:.2f}",
                                     f"{DRIBBLE_PREFIX}left_{angle:.2f}", f"{DRIBBLE_PREFIX}right_{angle:.2f}")
    return keys


def is_dribble(key: str | None) -> bool:
    """Whether the shot target `key` is a dodge to dribble, not to kick."""
    return key is not None and key.startswith(DRIBBLE_PREFIX)


def _goal_candidates(ball: Point, dims: FieldDims, p: TeamParams) -> list[tuple[str, Point]]:
    """The goal centre and the two points inside the posts, the near post first (the
    shorter turn from the line to the goal centre)."""
    gx = dims.half_length
    inner = max(0.0, dims.goal_inner_width / 2.0 - p.shot_post_inset)
    if ball[1] < 0.0:
        return [("centre", (gx, 0.0)), ("right_post", (gx, -inner)), ("left_post", (gx, inner))]
    return [("centre", (gx, 0.0)), ("left_post", (gx, inner)), ("right_post", (gx, -inner))]


def _dodge_candidates(ball: Point, dims: FieldDims, p: TeamParams) -> list[tuple[str, Point]]:
    """The dodges: narrow then wide, towards the middle of the pitch first (more room; and
    two strikers face to face at a ball off the middle both turn it the same way, side by
    side, not along one line into each other as with a fixed left first: the team frames
    are turned by half a turn), those whose aim point (2 m on) is
    inside the touchlines. A dodge whose kick would roll out over a touchline (a kick-in
    for the opponent) or over the goal line beside the goal (a goal kick) is a dodge to
    dribble (its key `is_dribble`): the ball walked past the opponent until a shot at the
    goal is clear. (From the middle of the pitch every wide dodge is one: the opposing
    striker face to face at the ball leaves no kick at the goal and no kick past it that
    stays on the pitch.)"""
    bx, by = ball
    out: list[tuple[str, Point]] = []
    gx = dims.half_length
    base = math.atan2(-by, gx - bx)
    roll_limit = dims.half_width - p.shot_dodge_margin
    goal_half = dims.goal_inner_width / 2.0
    for angle in (p.shot_dodge_angle, p.shot_dodge_angle_wide):
        keys = _dodge_keys(angle)
        sides = ((1.0, keys[0], keys[2]), (-1.0, keys[1], keys[3]))
        for sign, key, dribble_key in (sides if by <= 0.0 else sides[::-1]):
            h = base + sign * angle
            c, s = math.cos(h), math.sin(h)
            if c <= 0.0 or abs(by + DODGE_DISTANCE * s) > roll_limit:
                continue
            if abs(by + DODGE_ROLL * s) > roll_limit:
                key = dribble_key              # a kick would roll out over the touchline
            elif bx + DODGE_ROLL * c > gx and abs(by + (gx - bx) * s / c) > goal_half:
                key = dribble_key              # out over the goal line
            out.append((key, (bx + DODGE_DISTANCE * c, by + DODGE_DISTANCE * s)))
    return out


def candidates(ball: Point, dims: FieldDims, p: TeamParams) -> list[tuple[str, Point]]:
    """Every candidate in order of preference."""
    return _goal_candidates(ball, dims, p) + _dodge_candidates(ball, dims, p)


_GOAL_KEYS = ("centre", "left_post", "right_post")


def shot_target(ball: Point, opponents: Sequence[Point], dims: FieldDims, previous: str | None,
                params: TeamParams) -> tuple[str, Point]:
    """(key, target) of the shot from `ball` (see the module docstring). The dodges are
    worked out only when the choice gets to them (the order stays `candidates`')."""
    p = params
    goal = _goal_candidates(ball, dims, p)
    dodges = None
    if previous is not None:       # the previous choice while clearly not blocked
        if previous.startswith(DRIBBLE_PREFIX):   # ... but a clear shot ends a dribble past an opponent
            wide = p.shot_block_width + p.shot_switch_margin
            wide_cone = p.shot_contest_angle + p.shot_contest_margin
            for k, t in goal:
                if not _blocked(ball, t, opponents, p, wide, wide_cone):
                    return k, t
        if previous in _GOAL_KEYS:
            among = goal
        else:
            among = dodges = _dodge_candidates(ball, dims, p)
        keep_width = p.shot_block_width - p.shot_switch_margin
        keep_cone = p.shot_contest_angle - p.shot_contest_margin
        for k, t in among:
            if k == previous:
                if not _blocked(ball, t, opponents, p, keep_width, keep_cone):
                    return k, t
                break
    # clear by the wider width and cone first, else by the plain ones
    levels = ((p.shot_block_width + p.shot_switch_margin, p.shot_contest_angle + p.shot_contest_margin),
              (p.shot_block_width, p.shot_contest_angle))
    for width, cone in levels:
        for k, t in goal:
            if not _blocked(ball, t, opponents, p, width, cone):
                return k, t
        if dodges is None:
            dodges = _dodge_candidates(ball, dims, p)
        for k, t in dodges:
            if not k.startswith(DRIBBLE_PREFIX) and not _blocked(ball, t, opponents, p, width, cone):
                return k, t
    for width, cone in levels:
        for k, t in dodges:            # a kick past the opponent before a dribble past it
            if k.startswith(DRIBBLE_PREFIX) and not _blocked(ball, t, opponents, p, width, cone):
                return k, t
    least = _least_contested(ball, goal + dodges, opponents, previous, p)
    return least if least is not None else goal[0]


def _least_contested(ball: Point, among: list[tuple[str, Point]], opponents: Sequence[Point],
                     previous: str | None, p: TeamParams) -> tuple[str, Point] | None:
    """With every candidate blocked and an opponent at the ball (its centre within
    `shot_contest_range`): the candidate turned farthest from the opponents there (the
    previous one while within `shot_contest_margin` of the best), else None.

    Why: near a touchline the dodges turned away from the goal leave the pitch and are no
    candidates, so an opponent face to face at the ball blocks all that remain (within its
    1 rad cone); the goal centre then was the target, a kick into its shins. In three 5v5
    recordings of c61680c (out/s22/loss r000, r001, out/s22/gilbert r000) that held for 75 s
    of striking in the attacking half (33 episodes, the opponent's centre 0.16-0.44 m from
    the ball): the goal centre 5-31 deg (median 18) off the opponent's direction, the
    candidate chosen here 33-89 deg (median 54). A kick turned more than about 50 deg off a
    robot 0.22 m away passes its feet."""
    ghost, contest = p.guard_ball_ghost, p.shot_contest_range
    at_ball = []
    for ox, oy in opponents:
        rx, ry = ox - ball[0], oy - ball[1]
        if ghost < math.hypot(rx, ry) < contest:
            at_ball.append(math.atan2(ry, rx))
    if not at_ball:
        return None
    best: tuple[str, Point] | None = None
    best_clear = kept_clear = -1.0
    kept: tuple[str, Point] | None = None
    for k, t in among:
        h = math.atan2(t[1] - ball[1], t[0] - ball[0])
        clear = min(abs(math.remainder(h - a, math.tau)) for a in at_ball)
        if clear > best_clear:
            best, best_clear = (k, t), clear
        if k == previous:
            kept, kept_clear = (k, t), clear
    if kept is not None and kept_clear >= best_clear - p.shot_contest_margin:
        return kept
    return best
