"""The collision guard: a field player does not walk into a robot it knows of.

    known_robots_rel(board, params) -> [(x, y)]       robot frame
    mate_says_fallen(board) -> bool
    lying_known(board) -> bool
    guard_walk(motion, robots_rel, params, ball_rel) -> MotionRequest

Walking into a robot is both the team's main cause of falls (in six 5v5 matches of 2 x 3
min, 70 of the falls that did not happen during a get-up were within 0.4 m of another
robot, a third of them of a teammate) and PLAYER_PUSHING (13 penalties: the referee calls
the robot moving into the other at 0.1 m/s or more after 0.5 s of contact,
gamecontroller/judges/pushing.py). The walk's own avoidance (behaviours/skills/walk.py)
only pushes sideways and keeps the forward speed, so it still closes on a robot ahead.

The guard works on the walk command (robot frame, m/s): for every known robot nearer than
`guard_slow_distance`, the part of the command towards it is capped at the walk's top
speed scaled from 1 at `guard_slow_distance` down to 0 at `guard_stop_distance`, and a
robot held back steps sideways round it (`guard_sidestep`, to the side the command already
leans to). Motion away from or across a robot is left alone, so a robot can always back
off. A striker at the ball may come closer to a robot beyond the ball
(`guard_ball_stop_distance`): the ball lies between them, so it can still reach it.

Known robots: the robot filter's tracks younger than `guard_track_age` (but not one at the
ball: `guard_ball_ghost`; held back by it, a striker never reached the ball), and teammates'
reported positions younger than `guard_mate_age` that no track already explains (the
filter sees only what the camera sees; a teammate beside or behind is known from its
messages). A teammate whose message says it is fallen lies on the carpet and reaches
farther: its point (or the track that is it) carries `guard_lying_reach`, added to the
stop and slow distances; that message counts for `guard_lying_age` (its next one, when it
stands, is sent at once), and a robot inside a fallen teammate's stop distance steps back
out of it at `guard_lying_backoff`, from a walk or a stand, so the get-up has room.
A track the camera sees lying (within 2 m: RobotObstacle.fallen) of a teammate or of an
unknown side carries the reach too, where the camera puts it: a lying robot's own belief
was a median 0.9 m off (0.15-3 m, mostly goalies) in 12 get-ups that a standing teammate
knocked in the loss sweep's matches (docs/motion.md, "Lying robots seen by the camera"),
so a fallen teammate's report with a lying track within `_LYING_SAME` is that track.
A track seen lying of the opponents carries the reach too, unless the robot's own seen
ball lies within `guard_lying_ball` of it: backing out of its reach there would keep a
striker off a ball beside it for a whole get-up, so there the contest keeps the plain
guard. Elsewhere nothing is gained by standing over a lying opponent: in the loss sweep's
first 14 matches on 1b6eb5a an opponent stood in contact in 15 of the 47 get-up attempts
that fell back (15 of the 22 attempts it touched fell back; 6 of 50 untouched ones did),
one of them a striker walking to its READY position (docs/motion.md, "Lying opponents seen
by the camera").
Plain floats, no numpy.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

from behaviours.team.params import TeamParams
from robots.motion.request import MotionRequest
from robots.motion.walk_engine import WalkParameters
from robots.representations import Blackboard

Point = tuple[float, ...]     # (x, y) robot frame, m; (x, y, extra reach) for a lying robot
_WALK = WalkParameters()
_TOP_SPEED = _WALK.max_forward   # m/s: the walk engine's forward command limit (0.35)
_LEFT_SPEED = _WALK.max_left     # m/s: ... its sideways limit (0.15)
_ELLIPSOID = _WALK.command_clamp == "ellipsoid"   # ... and the shape of its command volume
_BACK_FRACTION = 0.6   # backwards: this share of the forward limit (walk_engine._clip_request)
_CLAMP_MARGIN = 0.9    # the step out fills this share of the walk's command volume
_SAME_ROBOT = 0.5      # m: a teammate's reported position this near a track is that track
_LYING_SAME = 1.2      # m: a fallen teammate's report this near a track seen lying is that track
_OPPONENT = "opponent"


def mate_says_fallen(board: Blackboard) -> bool:
    """Whether any teammate's latest message says it is fallen (known_robots_rel judges
    how fresh it is)."""
    for mate in board.teammates.values():
        if mate.message.fallen:
            return True
    return False


def lying_known(board: Blackboard) -> bool:
    """Whether a teammate's message says it is fallen or the camera sees a robot lying
    (a superset of the guard's lying points, known_robots_rel: it does not ask where the
    ball is)."""
    if mate_says_fallen(board):
        return True
    for t in board.estimate.robots:
        if t.fallen:
            return True
    return False


def known_robots_rel(board: Blackboard, params: TeamParams) -> list[Point]:
    """The robots this one knows of, robot frame (m). A track within `guard_ball_ghost`
    of the robot's own seen ball is not a robot (no robot's centre fits there)."""
    p = params
    est = board.estimate
    max_age = p.guard_track_age
    ball = est.ball.rel if est.ball.valid and est.ball.age <= max_age else None
    ghost = p.guard_ball_ghost
    contest = p.guard_lying_ball
    out = []           # a loop, not a comprehension: one code object less on every frame
    tracks = []        # the tracks' (x, y), in out's order
    lying_seen = []
    for t in est.robots:
        to_ball = math.inf if ball is None else math.dist(t.rel, ball)
        if t.age <= max_age and to_ball > ghost:
            tracks.append(t.rel)
            mate = t.side != _OPPONENT
            if t.fallen and (mate or to_ball > contest):
                out.append((t.rel[0], t.rel[1], p.guard_lying_reach))
                if mate:
                    lying_seen.append(t.rel)
            else:
                out.append(t.rel)
    pose = est.pose.pose_team
    if pose is None or not board.teammates:
        return out
    x, y, th = pose
    c, s = math.cos(th), math.sin(th)
    now, mate_age, lying_age = board.sim_time, p.guard_mate_age, p.guard_lying_age
    dist = math.dist
    for mate in board.teammates.values():
        msg = mate.message
        if now - mate.received_time > (lying_age if msg.fallen else mate_age) or msg.penalized:
            continue
        mx, my = msg.pose_team[0] - x, msg.pose_team[1] - y
        rel = (c * mx + s * my, -s * mx + c * my)
        if msg.fallen and lying_seen and min(dist(rel, t) for t in lying_seen) <= _LYING_SAME:
            continue                               # seen lying: the track is where it lies
        for i, t in enumerate(tracks):
            if not dist(rel, t) > _SAME_ROBOT:     # the same robot as a track
                if msg.fallen:
                    out[i] = (t[0], t[1], p.guard_lying_reach)
                break
        else:
            out.append((rel[0], rel[1], p.guard_lying_reach) if msg.fallen else rel)
    return out


def guard_walk(motion: MotionRequest, robots_rel: Sequence[Point], params: TeamParams,
               ball_rel: Point | None = None) -> MotionRequest:
    """`motion` with its walk towards nearby robots capped and a stand or walk inside a
    fallen teammate's stop distance turned into a step back out (see the module
    docstring); any other motion kind unchanged."""
    if not robots_rel:
        return motion
    p = params
    if motion.kind == "stand":
        back = _lying_backoff(robots_rel, p, 0.0, 0.0)
        if back is None:
            return motion
        return MotionRequest(kind="walk", walk=(back[0], back[1], 0.0), speed=1.0)
    if motion.kind != "walk" or motion.walk is None:
        return motion
    forward, left, turn = motion.walk
    want_f, want_l = forward, left
    ball_d = math.hypot(*ball_rel) if ball_rel is not None else math.inf
    held = False
    lying = False          # a fallen teammate among them: only then is _lying_backoff entered
    for robot in robots_rel:
        ox, oy = robot[0], robot[1]
        reach = robot[2] if len(robot) > 2 else 0.0
        if reach > 0.0:
            lying = True
        d = math.hypot(ox, oy)
        slow = p.guard_slow_distance + reach
        if d >= slow or d < 1e-6:
            continue
        ux, uy = ox / d, oy / d
        stop = p.guard_stop_distance
        if ball_d < p.guard_ball_reach and d > ball_d and \
                ux * ball_rel[0] + uy * ball_rel[1] > 0.7 * ball_d:   # the ball lies towards it
            stop = p.guard_ball_stop_distance
        stop += reach
        scale = max(0.0, min(1.0, (d - stop) / max(1e-6, slow - stop)))
        closing = forward * ux + left * uy
        allowed = _TOP_SPEED * scale
        if closing > allowed:
            forward -= (closing - allowed) * ux
            left -= (closing - allowed) * uy
            if d < slow and abs(math.atan2(oy, ox)) < math.radians(75.0):
                # round it, on the side the wanted walk leans to
                nx, ny = -uy, ux
                side = 1.0 if want_f * nx + want_l * ny >= 0.0 else -1.0
                forward += side * nx * p.guard_sidestep
                left += side * ny * p.guard_sidestep
                held = True
    back = _lying_backoff(robots_rel, p, forward, left) if lying else None
    if back is not None:
        if back != (forward, left):        # stepping out: the walk's whole speed, no turn
            return MotionRequest(kind="walk", walk=(back[0], back[1], 0.0), speed=1.0)
    elif not held and (forward, left) == (want_f, want_l):
        return motion
    return MotionRequest(kind="walk", walk=(forward, left, turn), speed=motion.speed)


def _lying_backoff(robots_rel: Sequence[Point], p: TeamParams, forward: float, left: float
                   ) -> tuple[float, float] | None:
    """(forward, left) out of every fallen teammate's stop distance it is inside, or None
    when it is inside none. A walk already leaving each of them at the escape speed is kept;
    otherwise the step goes straight away from them (the sum of the directions away), at
    `guard_lying_backoff` or the most the walk's command volume allows that way
    (`escape_speed`), and the caller drops the turn and walks at full urgency. Why: the step
    back was added to the wanted walk and scaled by its urgency and turn, so a robot walking
    round a fallen teammate left it at 0.05-0.08 m/s; with the lying robot's own belief
    0.15-0.35 m off, it stood 0.15-0.3 m from it for 8 s and knocked three get-ups in a row
    (docs/motion.md, "Stepping out of a get-up's way")."""
    ax = ay = 0.0
    leaving = True
    inside = False
    for robot in robots_rel:
        if len(robot) < 3 or robot[2] <= 0.0:
            continue
        ox, oy = robot[0], robot[1]
        d = math.hypot(ox, oy)
        if d >= p.guard_stop_distance + robot[2] or d < 1e-6:
            continue
        inside = True
        ux, uy = ox / d, oy / d
        ax -= ux
        ay -= uy
        if forward * ux + left * uy > -escape_speed(-ux, -uy, p) + 1e-9:
            leaving = False
    if not inside:
        return None
    if leaving:
        return forward, left
    norm = math.hypot(ax, ay)
    if norm < 1e-6:                      # between two: away from the nearest
        nearest = min((r for r in robots_rel if len(r) > 2 and r[2] > 0.0), key=lambda r: math.hypot(r[0], r[1]))
        ax, ay, norm = -nearest[0], -nearest[1], math.hypot(nearest[0], nearest[1])
    ux, uy = ax / norm, ay / norm
    v = escape_speed(ux, uy, p)
    return v * ux, v * uy


def escape_speed(ux: float, uy: float, p: TeamParams) -> float:
    """The speed (m/s) of the step out of a fallen teammate's way along the robot-frame unit
    direction (ux, uy): `guard_lying_backoff`, or less where the walk's command volume (the
    diamond |f|/F + |l|/L <= 1 or the ellipsoid (f/F)^2 + (l/L)^2 <= 1 of the default
    WalkParameters.command_clamp, backwards F at 0.6 of forwards: robots/motion/walk_engine.py
    _clip_request) allows less, with a 10 % margin so that the engine does not scale it."""
    f_limit = _TOP_SPEED if ux >= 0.0 else _BACK_FRACTION * _TOP_SPEED
    a, b = ux / f_limit, uy / _LEFT_SPEED
    size = math.hypot(a, b) if _ELLIPSOID else abs(a) + abs(b)
    return min(p.guard_lying_backoff, _CLAMP_MARGIN / size)
