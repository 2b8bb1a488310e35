"""The two head skills seed 5.8's getHeadAction selects ("The behaviour that controls the
head is external"): trackBall and localise.

- `track_ball`: a HeadRequest that centres the ball: yaw at the ball's bearing; pitch so
  the ball sits at the centre of the top camera, or of the bottom camera once it is too
  close for the top one (the bottom camera looks 39.7 deg lower, robots/nao/kinematics,
  docs/reference.md), within the HeadYaw/HeadPitch limits (robots/nao/joints.py).
  Without the own ball it looks at the team ball; without any ball it sweeps for one.
  A ball near enough for the bottom camera is looked at with |yaw| at most `near_yaw_max`
  (0.7 rad): turned further, the own shoulder hides the bottom camera's view of the
  ground beside the feet (measured in physics, standing, a ball 0.4 m away at 60 deg:
  seen on 0 of 26 frames with the head at the ball's bearing or at yaw 0.9, on 26 of 26
  at yaw 0.7); the ball then lies off the image centre, inside the image up to a bearing
  of 0.7 rad + the half field of view (0.49 rad).
- `localise`: a yaw sweep at a pitch that keeps the horizon (goal posts) in the top
  camera's upper half and the lines 0.7-3 m ahead in its lower half.

Speed: the sensing pipeline (robots/sensing/pipeline.py) adds
`blur_std_per_rad_s` = 0.01 rad of angle error per rad/s of camera rotation to every
percept, against a base angle error of 0.01 rad (robots/sensing/ball_filter.py
`angle_std`). At 1 rad/s the blur equals the base error (the angle's 1-sigma grows by
sqrt 2): the head turns no faster than that while tracking, slightly faster while
scanning for the larger line and post features.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from behaviours.skills.geometry import team_to_rel
from robots.nao.joints import JOINT_INDEX, JOINTS
from robots.representations import Blackboard, HeadRequest

DEG = math.pi / 180.0
_YAW = JOINTS[JOINT_INDEX["HeadYaw"]]
_PITCH = JOINTS[JOINT_INDEX["HeadPitch"]]


@dataclass(frozen=True)
class HeadSkillParams:
    yaw_min: float = _YAW.lower               # rad, HeadYaw limits
    yaw_max: float = _YAW.upper
    pitch_min: float = _PITCH.lower           # rad, HeadPitch limits (positive: down)
    pitch_max: float = _PITCH.upper
    camera_height: float = 0.50               # m, the cameras above the ground standing (0.41 squatting)
    top_camera_pitch: float = 1.2 * DEG       # rad, nao.md: top camera pitched 1.2 deg
    bottom_camera_pitch: float = 39.7 * DEG   # rad, nao.md: bottom camera pitched 39.7 deg
    bottom_camera_below: float = 0.45         # rad: a ball lower than this below the horizon: bottom camera
    track_speed: float = 1.0                  # rad/s: blur = the base angle error (module docstring)
    ball_age: float = 1.0                     # s: an older own ball is not tracked (seed 5.8: 30 cycles)
    search_yaw: float = 1.5                   # rad: the sweep for a ball nobody knows
    search_pitch: float = 0.30                # rad
    localise_yaw: float = 1.3                 # rad, the sweep's half range
    localise_pitch: float = 0.20              # rad: horizon and lines in view
    scan_speed: float = 1.2                   # rad/s, sweeps (search, localise)
    near_yaw_max: float = 0.7                 # rad: |yaw| for a ball in the bottom camera (module docstring)


HEAD = HeadSkillParams()


def _clip(value: float, lo: float, hi: float) -> float:
    return lo if value < lo else (hi if value > hi else value)


def look_at_rel(point_rel: tuple[float, float], params: HeadSkillParams = HEAD,
                speed: float | None = None) -> HeadRequest:
    """Head angles that centre a ground point (robot frame) in the camera that sees it."""
    p = params
    x, y = point_rel
    # _clip written out (on every camera frame of every robot that tracks the ball)
    yaw, lo, hi = math.atan2(y, x), p.yaw_min, p.yaw_max
    yaw = lo if yaw < lo else (hi if yaw > hi else yaw)
    below = math.atan2(p.camera_height, max(math.hypot(x, y), 1e-3))
    near = below > p.bottom_camera_below
    camera = p.bottom_camera_pitch if near else p.top_camera_pitch
    if near:
        hi = p.near_yaw_max
        yaw = -hi if yaw < -hi else (hi if yaw > hi else yaw)
    pitch, lo, hi = below - camera, p.pitch_min, p.pitch_max
    pitch = lo if pitch < lo else (hi if pitch > hi else pitch)
    return HeadRequest(yaw, pitch, p.track_speed if speed is None else speed)   # yaw, pitch, speed


def triangle(elapsed: float, amplitude: float, speed: float) -> float:
    """A sweep 0 -> +amplitude -> -amplitude -> 0 at constant `speed` (rad/s)."""
    if amplitude <= 0.0 or speed <= 0.0:
        return 0.0
    s = (elapsed * speed) % (4.0 * amplitude)
    if s < amplitude:
        return s
    if s < 3.0 * amplitude:
        return 2.0 * amplitude - s
    return s - 4.0 * amplitude


def sweep(elapsed: float, amplitude: float, pitch: float, speed: float,
          params: HeadSkillParams = HEAD) -> HeadRequest:
    """The head a little ahead (0.1 s) on a yaw sweep, at the sweep's speed."""
    yaw = _clip(triangle(elapsed + 0.1, amplitude, speed), params.yaw_min, params.yaw_max)
    return HeadRequest(yaw=yaw, pitch=_clip(pitch, params.pitch_min, params.pitch_max), speed=speed)


def track_ball(board: Blackboard, params: HeadSkillParams = HEAD,
               ball_age: float | None = None) -> HeadRequest:
    """trackBall: centre the own ball; else the team ball; else sweep for a ball.
    `ball_age`: the own ball's age as the caller counts it (the goalie's does not count
    its localise window, behaviours.goalie.ball_memory); None: the ball filter's."""
    ball = board.estimate.ball
    age = ball.age if ball_age is None else ball_age
    if ball.valid and ball.rel is not None and age < params.ball_age:
        return look_at_rel(ball.rel, params)
    pose, team_ball = board.estimate.pose.pose_team, board.estimate.team_ball.team
    if pose is not None and team_ball is not None:
        return look_at_rel(team_to_rel(team_ball, pose), params)
    return sweep(board.sim_time, params.search_yaw, params.search_pitch, params.scan_speed, params)


def localise(elapsed: float, params: HeadSkillParams = HEAD) -> HeadRequest:
    """localise: a yaw sweep that brings posts and lines into view; `elapsed` s since the
    sweep began (it starts straight ahead, turns left first)."""
    return sweep(elapsed, params.localise_yaw, params.localise_pitch, params.scan_speed, params)
