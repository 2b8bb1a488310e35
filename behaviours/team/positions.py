"""Where field players stand: pure functions of the ball, teammates and the pitch, in the
team frame (own goal at negative x), SI units.

Every target goes through `legal_target`: inside the field lines by `pitch_margin`, and
outside the own goal area by `goal_area_margin`. A field player therefore never enters its
own goal area, which keeps both the current rule (at most 3 defenders in the goal area) and
the 2012 illegal-defender rule (only the goalie in it) whatever the others do.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

from behaviours import zones as ball_zones
from behaviours.team.params import TeamParams
from field.markings import penalty_box_dims
from field.presets import FieldDims

Point = tuple[float, float]
Pose = tuple[float, float, float]


# ---------------------------------------------------------------- the pitch's limits

def clip_to_pitch(point: Point, dims: FieldDims, margin: float) -> Point:
    """The nearest point at least `margin` inside the field lines."""
    lx, ly = dims.half_length - margin, dims.half_width - margin
    return _clip(point, lx, ly)


def _clip(point: Point, lx: float, ly: float) -> Point:
    """(max(-lx, min(lx, x)), max(-ly, min(ly, y))) written out (the same values, NaN and
    -0.0 included: a builtin min/max keeps its first argument unless the other is beyond)."""
    x, y = point
    x = x if x < lx else lx
    y = y if y < ly else ly
    return (x if x > -lx else -lx, y if y > -ly else -ly)


def out_of_own_goal_area(point: Point, dims: FieldDims, margin: float) -> Point:
    """`point`, or the nearest point `margin` outside the own goal area (front or side)."""
    front = -dims.half_length + dims.goal_area_length + margin
    side = dims.goal_area_width / 2.0 + margin
    x, y = point
    if x >= front or abs(y) >= side:
        return point
    to_front = front - x
    to_side = side - abs(y)
    if to_front <= to_side:
        return (front, y)
    return (x, math.copysign(side, y if y != 0.0 else 1.0))


def near_own_goal_area(point: Point, dims: FieldDims, margin: float) -> bool:
    """Inside the own goal area grown by `margin`: a field player cannot reach a ball here
    without entering the area (the goalie's, seed 5.2: the striker holds off). The same
    function answers the goalie's 5.4.1 step 8 (behaviours/zones.py)."""
    return ball_zones.striker_stops_for(dims, point, margin)


def legal_target(point: Point, dims: FieldDims, params: TeamParams) -> Point:
    """On the pitch (inside its lines by the margin) and outside the own goal area:
    out_of_own_goal_area(clip_to_pitch(point, dims, params.pitch_margin), dims,
    params.goal_area_margin), with the limits worked out once for a (dims, params) pair
    and the clip written out (entered a few times on every frame of every field player).
    A legal point is its own legal target (the limits are inside one another)."""
    limits = _LEGAL_LIMITS
    if limits[0] is not dims or limits[1] is not params:
        margin, area = params.pitch_margin, params.goal_area_margin
        limits[:] = [dims, params, dims.half_length - margin, dims.half_width - margin,
                     -dims.half_length + dims.goal_area_length + area, dims.goal_area_width / 2.0 + area]
    _, _, lx, ly, front, side = limits
    x, y = point           # _clip(point, lx, ly), the same comparisons
    x = x if x < lx else lx
    y = y if y < ly else ly
    x = x if x > -lx else -lx
    y = y if y > -ly else -ly
    if x >= front or abs(y) >= side:
        return (x, y)
    if front - x <= side - abs(y):
        return (front, y)
    return (x, math.copysign(side, y if y != 0.0 else 1.0))


_LEGAL_LIMITS: list = [None, None, 0.0, 0.0, 0.0, 0.0]   # dims, params, then legal_target's limits


def facing(point: Point, look_at: Point) -> float:
    dx, dy = look_at[0] - point[0], look_at[1] - point[1]
    if dx == 0.0 and dy == 0.0:
        return 0.0
    return math.atan2(dy, dx)


def own_goal(dims: FieldDims) -> Point:
    return (-dims.half_length, 0.0)


def opponent_goal(dims: FieldDims) -> Point:
    return (dims.half_length, 0.0)


def _unit(dx: float, dy: float, fallback: Point = (-1.0, 0.0)) -> Point:
    n = math.hypot(dx, dy)
    if n < 1e-9:
        return fallback
    return (dx / n, dy / n)


# ---------------------------------------------------------------- playing positions

def goal_area_hold_spot(ball: Point, dims: FieldDims, params: TeamParams) -> Point:
    """Where a field player holds off a ball it may not fetch by the own goal area (seed
    5.2: the goalie's ball): the ball's legal target, then `goal_area_hold_back` farther
    out on the line from the own goal's centre, back on the pitch. The legal target itself
    is where the goalie coming out to clear (5.4.1 step 8) meets the ball: a striker held
    there stood in the goalie's way, and a goalie that fell there lay against it."""
    legal = legal_target(ball, dims, params)
    back = params.goal_area_hold_back
    if back <= 0.0:
        return legal          # the default: no second clip, no unit vector on every frame
    x, y = legal
    gx, gy = own_goal(dims)
    ux, uy = _unit(x - gx, y - gy, (1.0, 0.0))
    return legal_target((x + back * ux, y + back * uy), dims, params)


def supporter_position(ball: Point, striker: Point | None, dims: FieldDims, params: TeamParams,
                       side_hint: float = 0.0) -> Pose:
    """Behind the striker (towards the own goal) and beside it, for rebounds, facing the
    ball. The side is towards the field's centre line (y = 0) from the ball; a ball near
    y = 0 takes the side of `side_hint` (the supporter's own y, so it does not cross)."""
    p = supporter_point(ball, striker, dims, params, side_hint)
    return (p[0], p[1], facing(p, ball))


def supporter_point(ball: Point, striker: Point | None, dims: FieldDims, params: TeamParams,
                    side_hint: float = 0.0) -> Point:
    """supporter_position's point (the field player turns its post to face the ball
    after spreading it, field_post). own_goal and _unit are written out: this is entered
    on every frame of every supporter."""
    base = striker if striker is not None else ball
    dx, dy = -dims.length / 2.0 - ball[0], 0.0 - ball[1]   # to own_goal(dims); 0.0 - y: +0.0 for a y of 0
    n = math.hypot(dx, dy)
    ux, uy = (dx / n, dy / n) if n >= 1e-9 else (-1.0, 0.0)
    nx, ny = -uy, ux                          # perpendicular to the back direction
    want = -ball[1] if abs(ball[1]) > 0.5 else (side_hint if side_hint != 0.0 else 1.0)
    if ny * want < 0.0:
        nx, ny = -nx, -ny
    return legal_target((base[0] + ux * params.supporter_back + nx * params.supporter_side,
                         base[1] + uy * params.supporter_back + ny * params.supporter_side), dims, params)


def defender_position(ball: Point, dims: FieldDims, params: TeamParams, index: int = 0,
                      count: int = 1) -> Pose:
    """On the line from the own goal's centre to the ball, `defender_fraction` of the way
    (kept between the min and max distance and short of the ball), side by side when there
    are `count` defenders, outside the goal area, facing the ball."""
    p = defender_point(ball, dims, params, index, count)
    return (p[0], p[1], facing(p, ball))


def defender_point(ball: Point, dims: FieldDims, params: TeamParams, index: int = 0,
                   count: int = 1) -> Point:
    """defender_position's point (see supporter_point), own_goal and _unit written out."""
    gx = -dims.length / 2.0                   # own_goal(dims) is (gx, 0)
    dx, dy = ball[0] - gx, ball[1]
    dist = math.hypot(dx, dy)
    ux, uy = (dx / dist, dy / dist) if dist >= 1e-9 else (1.0, 0.0)
    d_min = params.defender_min_distance
    d = params.defender_fraction * dist
    d = max(d_min, min(params.defender_max_distance, d))
    d = min(d, max(d_min, dist - 0.5))
    offset = (index - (count - 1) / 2.0) * params.defender_spacing
    # 0.0 + ...: the goal's y, as in own_goal's arithmetic (it makes a -0.0 +0.0)
    return legal_target((gx + ux * d - uy * offset, 0.0 + uy * d + ux * offset), dims, params)


def field_post(point: Point, others: Sequence[Point], ball: Point | None, face: Point, dims: FieldDims,
               params: TeamParams) -> Pose:
    """A defender's or supporter's post in open play, facing `face`: `point` spread from
    the teammates (`others`) and made legal, then, with a ball, kept off it:
    off_the_ball(legal_target(spread_from(point, others, teammate_spacing))) and facing,
    entered on every frame of every defender and supporter. A post already
    `ball_clearance` from the ball stays as it is (off_the_ball would return its legal
    target: itself)."""
    x, y = legal_target(spread_from(point, others, params.teammate_spacing), dims, params)
    if ball is not None and math.hypot(x - ball[0], y - ball[1]) < params.ball_clearance:
        x, y = off_the_ball((x, y), ball, dims, params)
    dx, dy = face[0] - x, face[1] - y          # facing((x, y), face), written out
    return (x, y, math.atan2(dy, dx) if dx != 0.0 or dy != 0.0 else 0.0)


# ---------------------------------------------------------------- READY: kick-off

# (x as a fraction of the half length, y as a fraction of the half width) per role slot of
# roles.FIELD_ROLE_ORDER after the striker: defender, supporter, defender, supporter, ...
_READY_SLOTS = ((-0.62, 0.12), (-0.28, -0.50), (-0.62, -0.30), (-0.28, 0.50),
                (-0.45, 0.75), (-0.45, -0.75), (-0.80, 0.70), (-0.80, -0.70), (-0.15, 0.85))


def ready_pose(slot: int, our_kick_off: bool, dims: FieldDims) -> Pose:
    """A legal kick-off pose for the field player in role slot `slot` (0 the striker,
    then the slots of roles.FIELD_ROLE_ORDER): in the own half, outside the centre circle,
    except the kicking team's striker just behind the ball inside it; facing the
    opponent goal."""
    circle_r = dims.centre_circle_diameter / 2.0
    if slot == 0:
        x = -0.25 if our_kick_off else -(circle_r + 0.30)
        return (x, 0.0, 0.0)
    fx, fy = _READY_SLOTS[(slot - 1) % len(_READY_SLOTS)]
    x, y = fx * dims.half_length, fy * dims.half_width
    if math.hypot(x, y) < circle_r + 0.3:   # small pitches: keep out of the circle
        x = -math.sqrt(max(0.0, (circle_r + 0.3) ** 2 - y * y)) - 0.05
    return (x, y, 0.0)


def ready_slots(active_field_numbers: Sequence[int]) -> dict[int, int]:
    """Jersey -> READY slot: the field players in jersey order take the slots in order
    (the lowest jersey kicks off), the same in every robot that knows the same players."""
    return {n: i for i, n in enumerate(sorted(active_field_numbers))}


def goalie_ready_pose(dims: FieldDims) -> Pose:
    return (-dims.half_length + 0.25, 0.0, 0.0)


# ---------------------------------------------------------------- set plays

def keep_away_from_ball(target: Point, ball: Point, dims: FieldDims, params: TeamParams,
                        distance: float) -> Point:
    """`target`, or a legal point at least `distance` from the ball: pushed out along the
    line from the ball, else towards the own goal, else sideways (a ball in a corner)."""
    t = legal_target(target, dims, params)
    if math.hypot(t[0] - ball[0], t[1] - ball[1]) >= distance:
        return t
    gx, gy = own_goal(dims)
    directions = (_unit(target[0] - ball[0], target[1] - ball[1], _unit(gx - ball[0], gy - ball[1])),
                  _unit(gx - ball[0], gy - ball[1]), (0.0, -math.copysign(1.0, ball[1] or 1.0)),
                  (-1.0, 0.0), (1.0, 0.0))
    best, best_d = t, -1.0
    for ux, uy in directions:
        c = legal_target((ball[0] + ux * distance, ball[1] + uy * distance), dims, params)
        d = math.hypot(c[0] - ball[0], c[1] - ball[1])
        if d >= distance - 1e-9:
            return c
        if d > best_d:
            best, best_d = c, d
    return best


def off_the_ball(target: Point, ball: Point, dims: FieldDims, params: TeamParams) -> Point:
    """A defender's or supporter's `target` in open play, kept `ball_clearance` from the
    ball so it is not in the striker's way: pushed out along the line from the ball, but a
    target in front of the ball (towards the opponent goal, where the striker kicks) goes
    beside the ball instead. Near the own goal the defender's post (at least
    `defender_min_distance` from the goal) would otherwise be at the ball: in a 5v5 match
    two defenders stood in front of it for 40 s and the striker could not kick."""
    clearance = params.ball_clearance
    dx, dy = target[0] - ball[0], target[1] - ball[1]
    d = math.hypot(dx, dy)
    if d >= clearance:
        return legal_target(target, dims, params)
    if d < 1e-6 or dx > 0.3 * d:
        side = math.copysign(1.0, dy) if abs(dy) > 1e-6 else -math.copysign(1.0, ball[1] or 1.0)
        target = (ball[0] - 0.2 * clearance, ball[1] + side * clearance)
    return keep_away_from_ball(target, ball, dims, params, clearance)


def set_play_wall_position(ball: Point, dims: FieldDims, params: TeamParams,
                           distance: float) -> Pose:
    """The defending team's nearest player in an opponent's set play: between the ball and
    the own goal, `distance` plus the extra margin from the ball, facing it."""
    gx, gy = own_goal(dims)
    ux, uy = _unit(gx - ball[0], gy - ball[1])
    r = distance + params.set_play_extra_distance
    p = keep_away_from_ball((ball[0] + ux * r, ball[1] + uy * r), ball, dims, params, r)
    return (p[0], p[1], facing(p, ball))


# ---------------------------------------------------------------- penalty kick

def penalty_mark(dims: FieldDims, attacking: bool) -> Point:
    x = dims.half_length - dims.penalty_mark_distance
    return (x, 0.0) if attacking else (-x, 0.0)


def penalty_kick_pose(slot: int, attacking: bool, dims: FieldDims, params: TeamParams) -> Pose:
    """Field players at a penalty kick (not the goalie). Attacking: slot 0 (the striker)
    behind the mark facing the goal, the others `penalty_kick_clearance` behind it, side
    by side. Defending: outside the penalty area and at least the clearance behind the
    mark (towards the field's centre), side by side, facing the mark."""
    mark = penalty_mark(dims, attacking)
    if attacking and slot == 0:
        return (mark[0] - 0.35, 0.0, 0.0)
    area_length, _ = penalty_box_dims(dims)
    k = slot if attacking else slot + 1
    lane = ((k + 1) // 2) * (1 if k % 2 else -1) * 0.8
    if attacking:
        x = mark[0] - params.penalty_kick_clearance - 0.3
    else:
        x = max(mark[0] + params.penalty_kick_clearance,
                -dims.half_length + area_length + params.goal_area_margin)
    p = clip_to_pitch((x, lane), dims, params.pitch_margin)
    return (p[0], p[1], facing(p, mark))


# ---------------------------------------------------------------- obstacles

def obstacles_team(pose_team: Pose | None, robots_rel: Sequence[Point],
                   teammates_team: Sequence[Point] = ()) -> list[Point]:
    """The robots this one knows of, in the team frame: its robot filter's tracks (robot
    frame, turned through its pose) and its teammates' reported positions."""
    out = list(teammates_team)
    if pose_team is not None:
        x, y, th = pose_team
        c, s = math.cos(th), math.sin(th)
        out.extend((x + c * rx - s * ry, y + s * rx + c * ry) for rx, ry in robots_rel)
    return out


def path_waypoint(start: Point, target: Point, obstacles: Sequence[Point], clearance: float,
                  dims: FieldDims | None = None, params: TeamParams | None = None) -> Point:
    """Where to walk next from `start` towards `target` so as to pass the first obstacle on
    the straight path at `clearance` (beside it, on the side the path already leans to);
    the target itself when the path is clear. Obstacles at the start or beyond the target
    do not block."""
    sx, sy = start
    dx, dy = target[0] - sx, target[1] - sy
    length = math.hypot(dx, dy)
    if length < 1e-6:
        return target
    ux, uy = dx / length, dy / length
    first, first_t, first_side = None, math.inf, 0.0
    for ox, oy in obstacles:
        rx, ry = ox - sx, oy - sy
        t = rx * ux + ry * uy                 # along the path
        if t <= 0.05 or t >= length:
            continue
        side = rx * -uy + ry * ux             # left of the path (+)
        if abs(side) < clearance and t < first_t:
            first, first_t, first_side = (ox, oy), t, side
    if first is None:
        return target
    away = -1.0 if first_side > 0.0 else 1.0  # pass on the other side of the obstacle
    w = (first[0] - uy * away * clearance * 1.2, first[1] + ux * away * clearance * 1.2)
    if dims is not None and params is not None:
        w = legal_target(w, dims, params)
    return w


def spread_from(target: Point, others: Sequence[Point], spacing: float) -> Point:
    """`target` moved away from any of `others` nearer than `spacing` (one pass, each
    pushing it straight out to the spacing)."""
    x, y = target
    for ox, oy in others:
        dx, dy = x - ox, y - oy
        d = math.hypot(dx, dy)
        if d < spacing:
            ux, uy = _unit(dx, dy, (0.0, 1.0))
            x, y = ox + ux * spacing, oy + uy * spacing
    return (x, y)
