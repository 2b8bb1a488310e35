"""Inactive player: fallen without getting up for the fallen timeout, or (in READY and
PLAYING) no walking, turning or head motion for the inactive timeout."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from gamecontroller.game import State
from gamecontroller.referee_view import RobotView
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, key: str, robot: RobotView) -> None:
    track = ref.track(key)
    pose, now, p = robot.pose_field, ref.now, ref.params
    if ref.penalized(key) or not robot.alive:
        track.fallen_since = track.still_since = None
        track.last_pose = pose
        return
    if robot.fallen:
        track.fallen_since = now if track.fallen_since is None else track.fallen_since
        if now - track.fallen_since >= p.fallen_timeout:
            ref.penalize(key, Penalty.INACTIVE_PLAYER,
                         f"fallen for {now - track.fallen_since:.0f} s without getting up")
            track.fallen_since = None
    else:
        track.fallen_since = None
    if robot.head_yaw is None:
        return   # without the head's motion a looking-around robot seems inactive
    last = track.last_pose
    active = last is None or robot.fallen or \
        math.hypot(pose[0] - last[0], pose[1] - last[1]) > p.activity_translation or \
        abs(math.remainder(pose[2] - last[2], 2 * math.pi)) > p.activity_rotation or \
        abs(robot.head_yaw - track.last_head_yaw) > p.activity_rotation
    if active:
        track.last_pose, track.last_head_yaw, track.still_since = pose, robot.head_yaw, now
    elif ref.game.state in (State.READY, State.PLAYING) and \
            now - (track.still_since if track.still_since is not None else now) \
            >= p.inactive_timeout:
        ref.penalize(key, Penalty.INACTIVE_PLAYER,
                     f"inactive for {p.inactive_timeout:.0f} s (no walking, turning or "
                     "head motion)")
        track.still_since = now
