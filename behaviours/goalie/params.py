"""Every constant of the seed's goalie (chapter 5), in SI units, in one frozen dataclass.

Each field names its seed section and the seed's value. Conversions: mm -> m, degrees ->
rad, and the behaviour's 30 fps cycles -> seconds (the goalie runs on camera frames at
100/3 Hz, so "60 of every 600 cycles" is 2 s of every 20 s).

Numbers the seed does not print are chosen here and say why:

- Figure 5.1's zones (ballNearGoalBox, ballInAggroZone) and isCloseToGoal. The text only
  says the first is "the area near the goal box", the second "much further away from the
  goal", and isCloseToGoal that "the condition requires the goalie to be close to the goal
  area". Rectangles in front of the own goal line (field/presets.py, both presets: goal
  area 0.6 m deep and 2.2 m wide; posts at |y| = 0.80 m current, 0.75 m 2012):
  * ballNearGoalBox: 1.0 m deep, |y| <= 1.4 m: the goal area grown by 0.4 m forward
    (about what the goalie walks in 1.5 s at the walk's 0.27 m/s, docs/motion.md) and
    0.3 m to each side (its corners stay inside the current penalty area, 1.65 x 4.0 m).
  * ballInAggroZone: 2.0 m deep, |y| <= 1.5 m: the goal mouth's width with 0.7 m either
    side, out to 2 m, a third of the 2012 field's length (which the seed played on) and
    short of the current penalty mark's 1.3 m + 0.7 m: far enough that the goalie leaves
    its goal only under 5.4.2's strict condition.
  * isCloseToGoal: the goalie stands in the goal area grown by 0.3 m on every side.
  * transitionOut (5.9.3) "adds an extra buffer to the ballNearGoalBox and ballInAggroZone
    areas as well as loosens the distance conditions": 0.3 m on the zones, 0.2 m on the
    distances (5.4.1 step 5's 700 mm becomes 900 mm, step 7's 500 mm margin 300 mm, 5.4.2
    step 2's 500 mm 300 mm and its comparison gives the goalie 200 mm).

- DIVE_THRESHOLD (5.9.1 step 1; not printed). A dive has to be commanded at least as long
  before the ball passes the goalie as the dive takes to put the body in the ball's way,
  plus the behaviour's latency:
  * dive motion, measured in physics from the squat (`python -m
    match.bench dive_timing`, the motion bench's harness and reach measure):
    DiveLeft/DiveRight put a ball-stopping part of the body 0.28 m to the side after
    0.20 s, 0.35 m after 0.33 s and 0.40 m (of 0.42 m at most) after 0.53-0.55 s;
    DiveCentre covers +-0.20 m after 0.25 s and reaches its full block after 0.37 s
    (docs/motion.md), +-0.27 m to both sides (with the ball's 0.05 m radius, the seed's
    280 mm DiveCentre band). The slowest useful case, a side dive reaching 0.40 m: 0.55 s.
  * the ball estimate is one camera frame old when the behaviour sees it: 0.03 s;
  * the motion request acts one control tick later (the lockstep's actuation latency):
    0.01 s;
  * the comparison is made once per camera frame, so the time first seen below the
    threshold can be up to one frame (0.033 s) below it.
  0.55 + 0.03 + 0.01 + 0.033 = 0.623 s, rounded up to 0.65 s (a side dive that lands early
  still lies across the ball's path; one that lands late concedes).
  The ball filter's moving-mode detection delay (robots/sensing/ball_filter.py: at least
  6 observations on a line within its 0.5 s window, then 4 consecutive camera frames of
  that evidence: 0.12-0.2 s after the ball starts rolling, longer while the window still
  holds the ball's rest position) is not added: it delays when ballTimeToPassGoalie first
  becomes finite, not how current that time is (the filter's moving state starts from the
  line fit's current position and velocity). It bounds the shortest shot the goalie can
  meet in time instead: one arriving within about 0.65 + 0.2 s of being struck (at 2 m/s,
  from closer than about 1.6 m) triggers the dive late.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from robots.sensing.robot_filter import RobotFilterParams

ROBOT_CONFIRM_WINDOW = RobotFilterParams().confirm_window   # s (0.5)

DEG = math.pi / 180.0


def _r(lo: float, hi: float) -> dict:
    return {"range": (lo, hi)}


@dataclass(frozen=True)
class GoalieParams:
    # ---- switches (a sweep compares variants) ------------------------------------
    should_clear: bool = True                  # 5.4.1 on/off
    should_be_aggressive: bool = True          # 5.4.2 on/off

    # ---- ball knowledge -------------------------------------------------------------
    my_ball_seen_age: float = field(default=1.0, metadata=_r(0.0, 10.0))        # s; seed 5.8: ball kept 30 cycles
    teammate_ball_age: float = field(default=1.0, metadata=_r(0.0, 10.0))       # s; 5.4.1 step 6: an older ball is NaN distance

    # ---- 5.3 ReturnOrigin ----------------------------------------------------------
    origin_offset: float = field(default=0.25, metadata=_r(0.0, 1.0))           # m in front of the goal centre; 5.5.1 step 1: GOAL_X + 250 mm
    keep_facing_distance: float = field(default=1.0, metadata=_r(0.0, 10.0))    # m; 5.3 step 1: 1000 mm
    post_avoid_margin: float = field(default=0.4, metadata=_r(0.0, 5.0))        # m; 5.3 step 2: |robotY| - 400 mm
    post_avoid_x: float = field(default=0.4, metadata=_r(0.0, 5.0))             # m; 5.3 step 2: targetX += 400 mm
    return_slow_distance: float = field(default=0.3, metadata=_r(0.0, 5.0))     # m; 5.3 step 3: 300 mm
    slow_urgency: float = field(default=0.6, metadata=_r(0.0, 1.0))             # 5.3 step 3, 5.5.1 step 5: urgency 0.6

    # ---- 5.4.1 shouldClear --------------------------------------------------------
    close_to_goal_margin: float = field(default=0.3, metadata=_r(0.0, 5.0))     # m around the goal area; isCloseToGoal (chosen)
    near_goal_box_depth: float = field(default=1.0, metadata=_r(0.0, 9.0))      # m from the goal line; Fig. 5.1 (chosen)
    near_goal_box_half_width: float = field(default=1.4, metadata=_r(0.0, 6.0))  # m; Fig. 5.1 (chosen)
    clear_enemy_my_distance: float = field(default=0.7, metadata=_r(0.0, 10.0))  # m; step 5: myDistToBall > 700 mm
    clear_enemy_ball_distance: float = field(default=0.3, metadata=_r(0.0, 10.0))  # m; step 5: enemy.distToBall < 300 mm
    striker_near_distance: float = field(default=0.3, metadata=_r(0.0, 10.0))   # m; step 7: myDistToBall > 300 mm
    striker_margin: float = field(default=0.5, metadata=_r(0.0, 10.0))          # m; step 7: 500 mm in favour of the striker

    # ---- 5.4.2 shouldBeAggressive ---------------------------------------------------
    aggro_zone_depth: float = field(default=2.0, metadata=_r(0.0, 9.0))         # m from the goal line; Fig. 5.1 (chosen)
    aggro_zone_half_width: float = field(default=1.5, metadata=_r(0.0, 6.0))    # m; Fig. 5.1 (chosen)
    aggressive_closest_distance: float = field(default=0.5, metadata=_r(0.0, 10.0))  # m; step 2: 500 mm
    # Not the seed's: the robot filter reports a robot after 4 detections, within its 0.5 s
    # confirm window (robots/sensing/robot_filter.py); a ball seen for less than that may
    # have a robot beside it that is not reported yet, so "nobody near the ball" (5.4.1
    # step 5, 5.4.2 step 2) is not concluded before.
    robots_confirm_time: float = field(default=ROBOT_CONFIRM_WINDOW, metadata=_r(0.0, 5.0))  # s

    # ---- 5.4 Intercept: the striker skill's goalie exceptions ----------------------
    clear_forward: float = field(default=1.5, metadata=_r(0.1, 9.0))           # m ahead of the ball the clearance aims
    clear_side_fraction: float = field(default=0.8, metadata=_r(0.0, 1.0))     # of the half width, on the ball's side

    # ---- 5.5.1 getGoalCoverPos and 5.5 CoverGoal ----------------------------------
    cover_near_line: float = field(default=0.1, metadata=_r(0.0, 1.0))          # m; step 1: ballx - GOAL_X < 100 mm
    cover_near_line_x: float = field(default=0.1, metadata=_r(0.0, 1.0))        # m; step 1: GOAL_X + 100 mm (step 4 raises it to 150 mm)
    cover_near_line_y: float = field(default=0.05, metadata=_r(0.0, 1.0))       # m; step 1: GOAL_POST_Y + 50 mm
    cover_axis_tolerance: float = field(default=0.001, metadata=_r(0.0, 1.0))   # m; step 1: |bally - GOAL_Y| < 1 mm
    cover_axis_x: float = field(default=0.25, metadata=_r(0.0, 1.0))            # m; step 1: GOAL_X + 250 mm
    cover_skew: float = field(default=10.0 * DEG, metadata=_r(0.0, 1.5))        # rad; step 2: 10 degrees
    cover_min_x: float = field(default=0.15, metadata=_r(0.0, 1.0))             # m; step 4: 150 mm before the goal line
    cover_slow_distance: float = field(default=0.3, metadata=_r(0.0, 5.0))      # m; step 5: myDistToTarget < 300 mm

    # ---- 5.7.1 Dive detection ----------------------------------------------------------
    deceleration: float = field(default=0.4, metadata=_r(0.0, 10.0))            # m/s^2; a = 400 mm/s^2
    dive_threshold: float = field(default=0.65, metadata=_r(0.0, 10.0))         # s; DIVE_THRESHOLD, derived in the docstring
    dive_post_leniency: float = field(default=1.1, metadata=_r(0.0, 10.0))      # step 2: GOAL_POST_Y * 1.1
    dive_max_ball_x: float = field(default=3.0, metadata=_r(0.0, 20.0))         # m; step 2: ballx > 3000 mm
    dive_centre_half_width: float = field(default=0.28, metadata=_r(0.0, 2.0))  # m; step 4: |destY| < 280 mm
    # not in the seed (dive.py): no dive for a ball rolling goalwards that stops short of the line
    dive_stop_check: bool = True
    dive_stop_margin: float = field(default=0.0, metadata=_r(-1.0, 2.0))        # m in front of the goal line the stop must lie

    # ---- 5.7.2 after the dive ---------------------------------------------------------
    dive_side_time: float = field(default=1.0, metadata=_r(0.0, 10.0))          # s a side dive takes to lie still (measured 0.55 s to full reach)
    dive_centre_hold: float = field(default=1.0, metadata=_r(0.0, 10.0))        # s the centre block is held at least
    arm_flick_reach: float = field(default=0.45, metadata=_r(0.0, 2.0))         # m of a ball from the lying robot (arm 0.22 m + torso)
    arm_flick_time: float = field(default=1.5, metadata=_r(0.0, 10.0))          # s the flick is asked for
    dive_heading_update: float = field(default=15.0 * DEG, metadata=_r(0.0, 1.6))  # rad; "adding a constant angle" (robots/motion/engine.py)

    # ---- 5.8 head action (behaviours.head_action.HeadActionParams) ------------------
    head_enemy_near_ball: float = field(default=0.9, metadata=_r(0.0, 10.0))    # m; step 2: 900 mm
    head_min_balls_visible: int = field(default=2, metadata=_r(0, 20))           # step 1: ballsVisibleToTeam < 2
    head_localise_interval: float = field(default=2.0, metadata=_r(0.0, 60.0))  # s; step 3: 60 cycles
    head_localise_interval_our_side: float = field(default=1.0, metadata=_r(0.0, 60.0))  # s; 30 cycles
    head_localise_start: float = field(default=4.0, metadata=_r(0.0, 60.0))     # s; after the 120th cycle
    head_localise_period: float = field(default=20.0, metadata=_r(0.1, 600.0))  # s; meter reset after 600 cycles

    # ---- 5.9 transitions ----------------------------------------------------------------
    cover_min_balls_visible: int = field(default=2, metadata=_r(0, 20))          # 5.9.1 step 4: ballsVisibleToTeam >= 2
    anticipate_enter_distance: float = field(default=0.15, metadata=_r(0.0, 5.0))  # m; 5.9.2: 150 mm
    anticipate_enter_heading: float = field(default=10.0 * DEG, metadata=_r(0.0, math.pi))  # rad; 10 degrees
    anticipate_exit_cover_distance: float = field(default=0.45, metadata=_r(0.0, 5.0))  # m; 450 mm
    anticipate_exit_origin_distance: float = field(default=0.25, metadata=_r(0.0, 5.0))  # m; 250 mm
    anticipate_exit_heading: float = field(default=20.0 * DEG, metadata=_r(0.0, math.pi))  # rad; 20 degrees
    anticipate_no_intercept_time: float = field(default=4.0, metadata=_r(0.0, 60.0))  # s; time to pass < 4 s
    transition_out_zone_buffer: float = field(default=0.3, metadata=_r(0.0, 5.0))  # m; 5.9.3 (chosen)
    transition_out_distance_buffer: float = field(default=0.2, metadata=_r(0.0, 5.0))  # m; 5.9.3 (chosen)

    # ---- non-PLAYING states -------------------------------------------------------------
    ready_offset: float = field(default=0.3, metadata=_r(0.0, 2.0))             # m in front of the goal centre in READY
