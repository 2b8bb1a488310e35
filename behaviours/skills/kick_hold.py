"""Holding a kick once asked for, until its motion has run.

A kick asked for while walking starts only after the walk has stopped and the torso has
settled (robots/motion/engine.py: about 1.3 s from the request). Meanwhile the last steps
move the robot and the ball estimate, and a ball at the edge of the Striker skill's kick
window hops out of it; the skill then asks to align again, the motion restarts its wait at
the next kick request, and the kick never comes (a goalie clearing a still ball in its
goal area dithered 12 s this way). Once asked for, the kick is held while the ball stays
in the reach where the kick still drives it (`KICK_HOLD`, robot frame: in the world the
kick gives 1.85-2.0 m/s for the ball 0.15-0.22 m ahead and 0-9 cm out on the foot's side,
1.4-1.5 m/s at 0.24 m, 0.2-0.35 m/s at 0.10-0.14 m) and the robot faces the target within
`heading_tolerance`.

    hold = KickHold(heading_tolerance, max_kick_heading_team)
    action = hold.apply(board, action, target_team, allowed)
"""
from __future__ import annotations

import math

from behaviours.skills.geometry import wrap_angle
from behaviours.skills.striker import StrikerAction
from robots.motion.request import MotionRequest
from robots.representations import Blackboard

# (x_min, x_max, y_out_min, y_out_max) m, robot frame: a requested kick is held while the
# ball is x ahead and y_out towards the kicking foot's side (left foot: +y)
KICK_HOLD = (0.155, 0.245, -0.02, 0.11)


class KickHold:
    def __init__(self, heading_tolerance: float = 0.35, max_kick_heading_team: float = math.pi,
                 ball_age: float = 1.0, window: tuple[float, float, float, float] = KICK_HOLD) -> None:
        self.heading_tolerance = heading_tolerance
        self.max_kick_heading_team = max_kick_heading_team
        self.ball_age = ball_age
        self.window = window
        self._foot: str | None = None        # the kick asked for last frame
        self._kicked = False                 # ... and its kick motion has run

    @property
    def idle(self) -> bool:
        """No kick was asked for last frame (a kick asked for now would be a new one)."""
        return self._foot is None

    def apply(self, board: Blackboard, action: StrikerAction, target_team, allowed: bool = True,
              safe=None) -> StrikerAction:
        """`action`: the skill's this frame; `allowed`: whether a kick may be held at all
        (e.g. not while dribbling); `safe`: a check asked last, only when everything else
        holds (the own-goal guard, whose cost the common frame need not pay)."""
        if board.active_motion.startswith("kick"):
            self._kicked = True              # this request's kick has run: no holding after it
        if action.sub_state != "kick" and self._foot is not None and not self._kicked and allowed \
                and self.holds(board, target_team) and (safe is None or safe()):
            action = StrikerAction(MotionRequest(kind="kick", kick_foot=self._foot), "kick")
        self._foot = action.motion.kick_foot if action.sub_state == "kick" else None
        if self._foot is None:
            self._kicked = False
        return action

    def holds(self, board: Blackboard, target_team) -> bool:
        """Whether the kick asked for last frame still reaches the ball towards the target."""
        est = board.estimate
        pose, ball = est.pose.pose_team, est.ball
        if pose is None or not ball.valid or ball.rel is None or ball.team is None or ball.age > self.ball_age:
            return False
        bx, by = ball.rel
        out = by if self._foot == "left" else -by
        x_min, x_max, out_min, out_max = self.window
        kick_heading = math.atan2(target_team[1] - ball.team[1], target_team[0] - ball.team[0])
        return (x_min <= bx <= x_max and out_min <= out <= out_max
                and abs(wrap_angle(kick_heading - pose[2])) < self.heading_tolerance
                and abs(wrap_angle(pose[2])) <= self.max_kick_heading_team)
