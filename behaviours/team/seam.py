"""What FieldPlayer needs from the shared skills and the head action, as protocols.

The shared skills (behaviours/skills/: walk_to_point, the striker skill) and the head
action (behaviours/head_action.py) are written in parallel; FieldPlayer is written against
these two protocols, and behaviours/team/local_skills.py implements both minimally for the
tests. To plug the shared ones in, pass objects with these methods to FieldPlayer(skills=...,
head=...); adapters of a few lines if their signatures differ.

Frames: `target_team` is in the team frame (own goal at negative x); poses (x, y, theta).
"""
from __future__ import annotations

from typing import Protocol

from robots.motion.request import MotionRequest
from robots.representations import Blackboard, HeadRequest


class Skills(Protocol):
    def walk_to_point(self, board: Blackboard, target_team: tuple[float, float, float], urgency: float,
                      keep_facing: bool, use_avoidance: bool) -> MotionRequest:
        """Walk to the pose `target_team`. `urgency` 0..1 scales the walk's limits;
        `keep_facing`: turn to the target's heading while walking (else walk facing the
        target point and turn at it); `use_avoidance`: pass the robots it knows of (its
        robot filter and its teammates' messages, behaviours.team.positions.obstacles_team)."""
        ...

    def strike(self, board: Blackboard, target_team: tuple[float, float], dribble: bool = False) -> MotionRequest:
        """Play the ball towards `target_team`: approach from behind on the line to the
        target, align, kick with the foot on the ball's side (or dribble; `dribble`: walk
        the ball there, no kick)."""
        ...

    def search(self, board: Blackboard) -> MotionRequest:
        """No ball known: look for it (turn on the spot)."""
        ...


class HeadPolicy(Protocol):
    def head(self, board: Blackboard, action: str) -> HeadRequest | None:
        """Head joint targets for the head action `action` (HEAD_ACTIONS: "track_ball",
        "localise", ...); None: the motion's own head angles."""
        ...
