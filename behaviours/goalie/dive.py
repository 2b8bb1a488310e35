"""Dive (seed 5.7): detection (5.7.1) and what follows the dive motion (5.7.2).

ballTimeToPassGoalie (5.7.1 step 1) is the quadratic of a ball decelerating at `a` on the
carpet until it crosses the goalie's lateral line (robot frame x = 0), gated by the ball
filter's moving mode and the determinant. The dive decision (steps 2 and 4) adds destY,
the 1.1 x post and 3000 mm checks, and picks DiveCentre, DiveLeft or DiveRight.

One check the seed does not have (`dive_stop_check`, after step 2): a ball rolling towards
the goal (team-frame x velocity < 0) whose stopping point, decelerating at `a`, lies more
than `dive_stop_margin` in front of the goal line does not score, so the goalie does not
dive at it ("5.7.1.2:stops"). The seed's time to pass counts to the goalie's lateral line,
so a slow ball rolling up to a goalie walking out in Intercept gave a side dive (lying
still by design, then a get-up) in front of a ball that would have stopped 0.1-0.4 m short
of the line (5v5 matches, docs/sweeps/team_5v5_3min: 2 of the 5 dives). Balls rolling away
from the goal keep the seed's step 4 (DiveCentre).

After the dive (5.7.2): a side dive lies still after `dive_side_time`; then the arm flick
sweeps a ball lying within arm reach (when the motion engine has the `arm_flick` kind),
then the goalie asks to stand and the motion engine's safety skill gets it up. The
centre block is held while the ball still comes, at least `dive_centre_hold`.

The odometry heading update after a side dive ("adding a constant angle to the current
odometry"): the motion engine applies it itself (robots/motion/engine.py
DIVE_HEADING_CHANGE, added to the odometry delta when a side dive ends, so localisation
receives it through odometry). The behaviour reports the same constant as
`Decision.values["dive_heading_update"]` (rad, + left) on the tick its dive sequence ends
the dive motion, and as `Goalie.dive_heading_update` until the next dive; a runtime that
feeds localisation from it must not also keep the engine's odometry change.
"""
from __future__ import annotations

import math

import msgspec

from behaviours.goalie.params import GoalieParams
from behaviours.goalie.situation import Situation
from robots.motion import request as motion_request
from robots.motion.request import MotionRequest

DIVE_LEFT, DIVE_RIGHT, DIVE_CENTRE = "dive_left", "dive_right", "dive_centre"
SUB_STATE = {DIVE_LEFT: "DiveLeft", DIVE_RIGHT: "DiveRight", DIVE_CENTRE: "DiveCentre"}


def ball_time_to_pass_goalie(ball_rel: tuple[float, float], ball_vel_rel: tuple[float, float],
                             ball_moving: bool, deceleration: float = 0.4) -> float:
    """Seconds until the ball crosses the goalie's lateral line (robot frame x = 0),
    decelerating at `deceleration` (m/s^2); math.inf when the filter is not in its moving
    mode, when the determinant says the ball stops first, or when the crossing lies in the
    past (a ball rolling away, or already behind the goalie)."""
    a = deceleration
    ball_x, ball_vel_x = ball_rel[0], ball_vel_rel[0]
    if a <= 0.0:
        if ball_moving and ball_vel_x < 0.0:
            return -ball_x / ball_vel_x if ball_x >= 0.0 else math.inf
        return math.inf
    det = ball_vel_x * ball_vel_x - 2.0 * a * ball_x
    if ball_moving and det >= 0.0:
        t = (-ball_vel_x - math.sqrt(det)) / a
    else:
        t = math.inf
    if t < 0.0:
        t = math.inf
    return t


class DiveCheck(msgspec.Struct, frozen=True):
    time: float              # s; ballTimeToPassGoalie after the sanity checks (inf: no dive)
    raw_time: float          # s; ballTimeToPassGoalie itself
    dest_y: float            # m, robot frame; nan without a time
    label: str               # the step that decided


def dive_check(sit: Situation, params: GoalieParams) -> DiveCheck:
    """5.7.1 steps 1-2: the time to pass and destY with the two sanity checks."""
    if sit.ball_source != "own" or sit.ball_rel is None:
        return DiveCheck(math.inf, math.inf, math.nan, "5.7.1.1:no_ball")
    t = ball_time_to_pass_goalie(sit.ball_rel, sit.ball_vel_rel, sit.ball_moving, params.deceleration)
    if t == math.inf:
        return DiveCheck(t, t, math.nan, "5.7.1.1:inf")
    dest_y = sit.ball_rel[1] + sit.ball_vel_rel[1] * t
    if abs(dest_y) > sit.goal_post_y * params.dive_post_leniency:
        return DiveCheck(math.inf, t, dest_y, "5.7.1.2:wide")
    if sit.ball_rel[0] > params.dive_max_ball_x:
        return DiveCheck(math.inf, t, dest_y, "5.7.1.2:far")
    if params.dive_stop_check and stops_short_of_goal_line(sit, params):
        return DiveCheck(math.inf, t, dest_y, "5.7.1.2:stops")
    return DiveCheck(t, t, dest_y, "5.7.1.2:ok")


def ball_stop_x(ball_team: tuple[float, float], vel_team: tuple[float, float], deceleration: float) -> float:
    """Team-frame x where a ball rolling at `vel_team` stops, decelerating at `deceleration`
    along its path (distance v^2 / 2a; -inf without deceleration for a goalward ball)."""
    speed = math.hypot(vel_team[0], vel_team[1])
    if deceleration <= 0.0:
        return -math.inf if vel_team[0] < 0.0 else math.inf
    return ball_team[0] + vel_team[0] * speed / (2.0 * deceleration)


def stops_short_of_goal_line(sit: Situation, params: GoalieParams) -> bool:
    """A ball rolling towards the own goal that stops more than `dive_stop_margin` in front
    of the goal line (team frame, own goal line at x = GOAL_X)."""
    if sit.pose is None or sit.is_lost or sit.ball_team is None or sit.ball_vel_team[0] >= 0.0:
        return False         # without a pose the dive stays robot-relative (5.7.1 step 3)
    stop_x = ball_stop_x(sit.ball_team, sit.ball_vel_team, params.deceleration)
    return stop_x > sit.goal_x + params.dive_stop_margin


def choose_dive(dest_y: float, abs_ball_vel_x: float, params: GoalieParams) -> str:
    """5.7.1 step 4: DiveCentre within 280 mm or for a ball rolling away from the goal
    (team-frame x velocity > 0), else the side of destY."""
    if abs(dest_y) < params.dive_centre_half_width or abs_ball_vel_x > 0.0:
        return DIVE_CENTRE
    if dest_y < 0.0:
        return DIVE_RIGHT
    return DIVE_LEFT


def arm_flick_available() -> bool:
    return "arm_flick" in motion_request.KINDS


def ball_within_arm_reach(sit: Situation, params: GoalieParams) -> bool:
    return sit.ball_rel is not None and sit.ball_source == "own" and \
        math.hypot(sit.ball_rel[0], sit.ball_rel[1]) <= params.arm_flick_reach


class DiveStep(msgspec.Struct, frozen=True):
    motion: MotionRequest
    sub_state: str           # DiveLeft | DiveRight | DiveCentre | flick | getup
    done: bool               # the robot is up again: the state machine moves on


STAND = MotionRequest(kind="stand")
UP_MOTIONS = ("stand", "walk")


class DiveSequence:
    """One dive from its command to the robot standing again; stepped with explicit time."""
    __slots__ = ("kind", "start", "flick_start", "getup_start", "heading_reported")

    def __init__(self, kind: str, start: float) -> None:
        self.kind = kind
        self.start = start
        self.flick_start: float | None = None
        self.getup_start: float | None = None
        self.heading_reported = False

    def step(self, now: float, sit: Situation, active_motion: str, params: GoalieParams,
             still_threatened: bool) -> DiveStep:
        p = params
        elapsed = now - self.start
        if self.getup_start is None:
            if self.kind == DIVE_CENTRE:
                if elapsed < p.dive_centre_hold or still_threatened:
                    return DiveStep(MotionRequest(kind=DIVE_CENTRE), SUB_STATE[DIVE_CENTRE], False)
            else:
                if elapsed < p.dive_side_time:
                    return DiveStep(MotionRequest(kind=self.kind), SUB_STATE[self.kind], False)
                if self.flick_start is None and arm_flick_available() and ball_within_arm_reach(sit, p):
                    self.flick_start = now
                if self.flick_start is not None and now - self.flick_start < p.arm_flick_time:
                    return DiveStep(MotionRequest(kind="arm_flick"), "flick", False)
            self.getup_start = now
        up = active_motion in UP_MOTIONS and not sit.fallen and now - self.getup_start > 0.1
        return DiveStep(STAND, "getup", up)

    def heading_update(self, params: GoalieParams) -> float:
        """The seed's constant heading change after a side dive (rad, + left); 0 for the
        centre block, which does not turn the robot."""
        if self.kind == DIVE_LEFT:
            return params.dive_heading_update
        if self.kind == DIVE_RIGHT:
            return -params.dive_heading_update
        return 0.0
