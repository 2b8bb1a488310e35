"""The team's goalie: the seed's goalie (behaviours/goalie/, chapter 5) that also steps
out of a fallen teammate's way.

The seed's goalie knows nothing of a teammate lying beside it, and it stands still for
long spells (covering the goal, squatting). In four check matches on fresh seeds
(docs/motion.md, "Standing teammates by a fallen robot"), two of the three robots removed
for lying 20 s were field players that fell in the goal area by the goalie: each get-up reached
into the standing goalie and fell back, three times each. So the team wraps the seed's
goalie with the field players' lying-teammate guard (collision_guard.py), and only that
part of it: in PLAYING and READY, the goalie's walk or stand is capped towards a
teammate whose message says it is fallen or a robot the camera sees lying (an opponent
only away from the ball: known_robots_rel), and inside that robot's stop distance
(`guard_stop_distance` + `guard_lying_reach`, TeamParams) it steps back out; so does its
squat (Anticipate, 5.6), which it otherwise holds for seconds beside the lying robot. Every
other motion (a dive, a kick) and every decision of the seed's goalie is unchanged.
"""
from __future__ import annotations

import msgspec

from behaviours.goalie import Goalie
from behaviours.team.collision_guard import guard_walk, known_robots_rel, lying_known
from behaviours.team.params import TeamParams
from gamecontroller.wire import GameState
from robots.motion.request import MotionRequest
from robots.representations import BehaviourOutput, Blackboard

_GUARDED_STATES = (GameState.PLAYING, GameState.READY)
_GUARDED_MOTIONS = ("walk", "stand", "squat")
_STAND = MotionRequest(kind="stand")


class TeamGoalie(Goalie):
    """Goalie(...) with `team` (TeamParams) for the lying-teammate guard."""

    def __init__(self, *args, team: TeamParams = TeamParams(), **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.team = team

    def decide(self, board: Blackboard) -> BehaviourOutput:
        out = super().decide(board)
        motion = out.motion
        if motion.kind not in _GUARDED_MOTIONS or board.estimate.fallen or board.game.penalized \
                or board.game.state not in _GUARDED_STATES or not lying_known(board):
            return out
        lying = [r for r in known_robots_rel(board, self.team) if len(r) > 2]
        if not lying:
            return out
        squat = motion.kind == "squat"
        asked = _STAND if squat else motion
        guarded = guard_walk(asked, lying, self.team)
        if guarded is asked:
            return out
        values = dict(out.decision.values)
        values["lying_guard"] = " ".join(f"{r[0]:.2f},{r[1]:.2f}" for r in lying)
        return msgspec.structs.replace(out, motion=guarded,
                                       decision=msgspec.structs.replace(out.decision, values=values))
