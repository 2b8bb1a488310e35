"""searchForBall (seed 5.4.1 step 2: "the behaviour makes the robot turn in a circle to
search for ball"): turn on the spot, towards a hint (the team ball) when there is one,
walking to the hint once facing it."""
from __future__ import annotations

import math
from dataclasses import dataclass

from behaviours.skills.geometry import clamp, team_to_rel
from robots.motion.request import MotionRequest
from robots.representations import Blackboard


@dataclass(frozen=True)
class SearchParams:
    turn: float = 0.6                 # rad/s, the circle's turn rate (+left)
    turn_gain: float = 1.5            # (rad/s) per rad towards a hint
    facing: float = 0.3               # rad: facing the hint: walk towards it
    walk: float = 0.15                # m/s towards the hint
    near: float = 0.4                 # m: closer to the hint: only turn


SEARCH = SearchParams()


def search_for_ball(board: Blackboard, hint_team: tuple[float, float] | None = None,
                    params: SearchParams = SEARCH) -> MotionRequest:
    pose = board.estimate.pose.pose_team
    if hint_team is None or pose is None:
        return MotionRequest(kind="walk", walk=(0.0, 0.0, params.turn))
    hx, hy = team_to_rel(hint_team, pose)
    bearing = math.atan2(hy, hx)
    turn = clamp(bearing * params.turn_gain, abs(params.turn))
    forward = params.walk if abs(bearing) < params.facing and math.hypot(hx, hy) > params.near else 0.0
    return MotionRequest(kind="walk", walk=(forward, 0.0, turn))
