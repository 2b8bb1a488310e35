"""Zones and predicates of the SPL rules, as pure functions of a FieldDims.

Rulebook conventions (RoboCup-SPL/Rules, current: rules/setup_environment.tex "Definition
of Inside and Outside", rules/game_process.tex "Goal", "Kick-in"; 2012: "Throw-in"):
- A line is part of the region it bounds: goal and touch lines are in the field, the goal
  and penalty area lines are in their areas, the centre circle line in the circle.
- The halfway line is part of neither half; the goal line is not part of the goal.
- The ball is out when no part of it is over the outside of the boundary line.
- A goal: the entire ball is over the goal-side edge of the goal line, inside the goal.

Points are (x, y) in the frame named by the argument (`_field` or `_team`); the own goal
is at negative x of the team frame (field/frames.py). `goal_sign` names a goal by the sign
of its x in the field frame.
"""
from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from field.markings import goal_back_x, penalty_box_dims
from field.presets import FieldDims

Point = tuple[float, float]


def _half_line(dims: FieldDims) -> float:
    return dims.line_width / 2.0


# ---- regions (robots or the ball's ground point) -----------------------------------

def in_field(dims: FieldDims, point: Point, margin: float = 0.0) -> bool:
    """Inside the field including its boundary lines (the carpet border is outside)."""
    lx = dims.half_length + _half_line(dims) + margin
    ly = dims.half_width + _half_line(dims) + margin
    return abs(point[0]) <= lx and abs(point[1]) <= ly


def on_carpet(dims: FieldDims, point: Point, margin: float = 0.0) -> bool:
    """On the carpet: the field plus its border strip, shrunk by `margin`."""
    return (abs(point[0]) <= dims.carpet_length / 2.0 - margin
            and abs(point[1]) <= dims.carpet_width / 2.0 - margin)


def _in_box(dims: FieldDims, point: Point, goal_sign: int, length: float, width: float) -> bool:
    hl, h = dims.half_length, _half_line(dims)
    x = goal_sign * point[0]   # measured towards that goal
    return hl - length - h <= x <= hl + h and abs(point[1]) <= width / 2.0 + h


def in_goal_area(dims: FieldDims, point_field: Point, goal_sign: int) -> bool:
    """In the goal area in front of the goal at `goal_sign`, its lines included."""
    return _in_box(dims, point_field, goal_sign, dims.goal_area_length, dims.goal_area_width)


def in_penalty_area(dims: FieldDims, point_field: Point, goal_sign: int) -> bool:
    """In the penalty area (2012 preset: the one 600 x 2200 box), its lines included."""
    length, width = penalty_box_dims(dims)
    return _in_box(dims, point_field, goal_sign, length, width)


def in_own_goal_area(dims: FieldDims, point_team: Point) -> bool:
    return in_goal_area(dims, point_team, -1)


def in_own_penalty_area(dims: FieldDims, point_team: Point) -> bool:
    return in_penalty_area(dims, point_team, -1)


def in_opponent_penalty_area(dims: FieldDims, point_team: Point) -> bool:
    return in_penalty_area(dims, point_team, 1)


def in_centre_circle(dims: FieldDims, point: Point) -> bool:
    return math.hypot(point[0], point[1]) <= dims.centre_circle_diameter / 2.0 + _half_line(dims)


def in_own_half(dims: FieldDims, point_team: Point) -> bool:
    """Strictly in the own half: touching the halfway line is in no half."""
    return point_team[0] < -_half_line(dims) and in_field(dims, point_team)


# ---- the ball ------------------------------------------------------------------------

def ball_path_at_goal_line(dims: FieldDims, ball_xy: Point, velocity_xy: Point,
                           goal_sign: int) -> tuple[float, float] | None:
    """Where a ball rolling straight on crosses the goal line at x = goal_sign * half_length:
    (y there, the path's length to it), or None when it does not move towards that line."""
    vx, vy = velocity_xy
    dx = goal_sign * dims.half_length - ball_xy[0]
    if vx == 0.0 or dx / vx <= 0.0:
        return None
    s = dx / vx
    return ball_xy[1] + vy * s, math.hypot(dx, vy * s)


def ball_in_goal(dims: FieldDims, ball_field: tuple[float, float, float]) -> int:
    """+1 or -1: the ball (centre x, y, z) is entirely over the goal line of the goal at
    that x sign, between the posts and under the crossbar; 0: no goal."""
    x, y, z = ball_field
    r = dims.ball_radius
    over = abs(x) - r > dims.half_length + _half_line(dims)
    inside = (abs(x) <= goal_back_x(dims) + r
              and abs(y) < dims.goal_inner_width / 2.0
              and z < dims.goal_height)
    if over and inside:
        return 1 if x > 0 else -1
    return 0


class BoundaryLine(enum.Enum):
    TOUCH_LEFT = "touch_left"            # y = +half_width
    TOUCH_RIGHT = "touch_right"          # y = -half_width
    GOAL_LINE_POS = "goal_line_pos"      # x = +half_length
    GOAL_LINE_NEG = "goal_line_neg"      # x = -half_length

    @property
    def is_touch_line(self) -> bool:
        return self in (BoundaryLine.TOUCH_LEFT, BoundaryLine.TOUCH_RIGHT)


@dataclass(frozen=True)
class BallOut:
    """The ball left the field over `line`; `crossing_field` is where its centre crossed
    the line's outer edge (the point of the line where it went out)."""
    line: BoundaryLine
    crossing_field: Point

    @property
    def goal_sign(self) -> int:
        """For goal lines: which end (+1/-1); 0 for touch lines."""
        return {BoundaryLine.GOAL_LINE_POS: 1, BoundaryLine.GOAL_LINE_NEG: -1}.get(self.line, 0)

    @property
    def side_sign(self) -> int:
        """Which side of the field (+1 left, y > 0; -1 right) the ball went out on."""
        if self.line is BoundaryLine.TOUCH_LEFT:
            return 1
        if self.line is BoundaryLine.TOUCH_RIGHT:
            return -1
        return 1 if self.crossing_field[1] >= 0.0 else -1


def _fully_out(dims: FieldDims, x: float, y: float) -> tuple[float, float]:
    """How far the ball centre is beyond 'fully out' over the goal lines and touch lines."""
    r, h = dims.ball_radius, _half_line(dims)
    return abs(x) - (dims.half_length + h + r), abs(y) - (dims.half_width + h + r)


def ball_out(dims: FieldDims, ball_field: tuple[float, ...],
             previous_ball_field: tuple[float, ...] | None = None) -> BallOut | None:
    """The ball is out (not a goal) over a touch line or a goal line: which line, where.

    With the previous position (last tick), the crossing point is where the path of the
    ball's centre crossed the outer edge of the line first; without it, the ball's current
    position projected onto the line."""
    x, y = float(ball_field[0]), float(ball_field[1])
    z = float(ball_field[2]) if len(ball_field) > 2 else dims.ball_radius
    if ball_in_goal(dims, (x, y, z)):
        return None
    over_x, over_y = _fully_out(dims, x, y)
    if over_x <= 0.0 and over_y <= 0.0:
        return None
    edge_x = dims.half_length + _half_line(dims)
    edge_y = dims.half_width + _half_line(dims)
    crossing = None
    if previous_ball_field is not None:
        crossing = _first_crossing((float(previous_ball_field[0]), float(previous_ball_field[1])),
                                   (x, y), edge_x, edge_y)
    if crossing is None:
        if over_x > over_y:
            crossing = ("x", (math.copysign(edge_x, x), max(-edge_y, min(edge_y, y))))
        else:
            crossing = ("y", (max(-edge_x, min(edge_x, x)), math.copysign(edge_y, y)))
    axis, point = crossing
    if axis == "x":
        line = BoundaryLine.GOAL_LINE_POS if point[0] > 0 else BoundaryLine.GOAL_LINE_NEG
    else:
        line = BoundaryLine.TOUCH_LEFT if point[1] > 0 else BoundaryLine.TOUCH_RIGHT
    return BallOut(line, point)


def _first_crossing(a: Point, b: Point, edge_x: float, edge_y: float):
    """First exit of segment a->b from the rectangle |x| <= edge_x, |y| <= edge_y."""
    best = None
    for axis, idx, edge in (("x", 0, edge_x), ("y", 1, edge_y)):
        d = b[idx] - a[idx]
        if d == 0.0:
            continue
        for bound in (edge, -edge):
            t = (bound - a[idx]) / d
            if 0.0 <= t <= 1.0 and abs(a[idx]) <= edge:
                p = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
                other = p[1 - idx]
                other_edge = edge_y if idx == 0 else edge_x
                if abs(other) <= other_edge + 1e-12 and (best is None or t < best[0]):
                    best = (t, axis, p)
    if best is None:
        return None
    return best[1], best[2]


# ---- where the ball goes back in -----------------------------------------------------

class SetPlay(enum.Enum):
    KICK_IN = "kick_in"          # current rules: over a touch line
    GOAL_KICK = "goal_kick"      # over a goal line, last touched by the attacking team
    CORNER_KICK = "corner_kick"  # over a goal line, last touched by the defending team
    THROW_IN = "throw_in"        # 2012 rules: the referee replaces the ball, no stoppage


@dataclass(frozen=True)
class Restart:
    set_play: SetPlay
    ball_field: Point


def kick_in_point(dims: FieldDims, crossing_field: Point, side_sign: int) -> Point:
    """Current rules: the point of the touch line (its centre line) where the ball went out."""
    x = max(-dims.half_length, min(dims.half_length, crossing_field[0]))
    return (x, side_sign * dims.half_width)


def corner_kick_point(dims: FieldDims, goal_sign: int, side_sign: int) -> Point:
    """Current rules: the field corner on the side where the ball went out."""
    return (goal_sign * dims.half_length, side_sign * dims.half_width)


def goal_kick_point(dims: FieldDims, goal_sign: int, side_sign: int) -> Point:
    """Current rules: the goal area's corner inside the field (not its T-junction with the
    goal line) on the side where the ball went out."""
    return (goal_sign * (dims.half_length - dims.goal_area_length),
            side_sign * dims.goal_area_width / 2.0)


THROW_IN_BACK_DISTANCE = 1.0  # 2012 rules, Throw-in: "one meter back"


def ball_restart(dims: FieldDims, out: BallOut, last_touch_own_goal_sign: int,
                 last_kicker_field: Point | None = None) -> Restart:
    """Where the referee puts the ball after it went out, and which set play follows.

    `last_touch_own_goal_sign`: field-frame x sign of the goal defended by the team whose
    robot touched the ball last ("back" for that team is towards it). `last_kicker_field`:
    that robot's position (2012 rules measure "one meter back" from it too)."""
    if last_touch_own_goal_sign not in (1, -1):
        raise ValueError(f"last_touch_own_goal_sign: {last_touch_own_goal_sign!r}; allowed: 1 or -1")
    if dims.throw_in_line_inset is not None:
        return Restart(SetPlay.THROW_IN,
                       _throw_in_point(dims, out, last_touch_own_goal_sign, last_kicker_field))
    side = out.side_sign
    if out.line.is_touch_line:
        return Restart(SetPlay.KICK_IN, kick_in_point(dims, out.crossing_field, side))
    if last_touch_own_goal_sign == out.goal_sign:   # the defenders put it over their line
        return Restart(SetPlay.CORNER_KICK, corner_kick_point(dims, out.goal_sign, side))
    return Restart(SetPlay.GOAL_KICK, goal_kick_point(dims, out.goal_sign, side))


def _throw_in_point(dims: FieldDims, out: BallOut, back_sign: int,
                    kicker: Point | None) -> Point:
    """2012 rules: on the throw-in line of that side, at the farthest back of the listed
    candidates, never beyond the line's ends."""
    assert dims.throw_in_line_inset is not None and dims.throw_in_line_length is not None
    y = out.side_sign * (dims.half_width - dims.throw_in_line_inset)
    end = dims.throw_in_line_length / 2.0
    back = THROW_IN_BACK_DISTANCE * back_sign
    if out.line.is_touch_line:
        candidates = [out.crossing_field[0] + back]
    elif back_sign == out.goal_sign:   # defenders: closest end point of the throw-in line
        candidates = [out.goal_sign * end]
    else:                              # attackers: the halfway line at the least
        candidates = [0.0]
    if kicker is not None and not (not out.line.is_touch_line and back_sign == out.goal_sign):
        candidates.append(kicker[0] + back)
    x = max(candidates, key=lambda c: c * back_sign)
    return (max(-end, min(end, x)), y)
