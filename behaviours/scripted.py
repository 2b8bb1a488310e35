"""Scripted behaviours for scenarios: robots that do one simple thing, run in their own
process like any behaviour (docs/architecture.md).

- `stand`: stands where it is (a wall, a bystander).
- `limp`: no stiffness (a dead-looking robot that still talks to its team).
- `walk_path`: walks through `waypoints` (team frame, m) in order at `speed` m/s, then
  stands (or starts again with `loop = true`).
- `shooter`: walks behind the ball on the line from `target` (team frame, m) through the
  ball, turns to the target and kicks with `strength` (0..1, the kick request's urgency).

Arguments come from BehaviourContext.script; SCRIPT_ARGS lists each behaviour's keys with
their kind (point: [x, y] team frame; points: a list of them; number; bool) and default,
so a scenario file is checked before any process starts. A fixed role comes from
BehaviourContext.role and is what the robot tells its team.
"""
from __future__ import annotations

import math
from typing import Any

from behaviours.registry import BehaviourContext, register
from robots.motion.request import MotionRequest
from robots.representations import Blackboard, BehaviourOutput, Decision, GameEvent, HeadRequest, TeamIntent

SCRIPT_ARGS: dict[str, dict[str, tuple[str, Any]]] = {
    "stand": {},
    "limp": {},
    "walk_path": {"waypoints": ("points", None), "speed": ("number", 0.2), "tolerance": ("number", 0.15),
                  "loop": ("bool", False)},
    "shooter": {"target": ("point", None), "strength": ("number", 1.0), "approach_distance": ("number", 0.25)},
}
SCRIPTED = tuple(SCRIPT_ARGS)

TURN_GAIN = 1.2          # rad/s per rad of heading error
MAX_TURN = 0.8           # rad/s
KICK_DISTANCE = 0.22     # m: the ball this close in front: kick
KICK_LATERAL = 0.08      # m: and this close to a foot's line
ALIGN_TOLERANCE = 0.15   # rad: facing the target this well before the last step in
BALL_AGE_LIMIT = 3.0     # s: an older ball is not known
STAND = MotionRequest(kind="stand")
_PLAYING = "PLAYING"


def _args(context: BehaviourContext, name: str) -> dict[str, Any]:
    spec = SCRIPT_ARGS[name]
    out = {k: default for k, (_, default) in spec.items()}
    out.update({k: v for k, v in context.script.items() if k in spec})
    return out


def _playing(board: Blackboard) -> bool:
    return board.game.state.name == _PLAYING and not board.game.penalized


class _Scripted:
    name = ""

    def __init__(self, context: BehaviourContext) -> None:
        self.context = context
        self.role = context.role or "none"
        self.args = _args(context, self.name)

    def output(self, motion: MotionRequest, state: str, head: HeadRequest | None = None,
               **values: Any) -> BehaviourOutput:
        return BehaviourOutput(motion=motion, head=head, intent=TeamIntent(role=self.role),
                               decision=Decision(role=self.role, state=state,
                                                 head_action="fixed" if head else "none", values=values))

    def on_event(self, event: GameEvent) -> None:
        pass


class Stand(_Scripted):
    name = "stand"

    def decide(self, board: Blackboard) -> BehaviourOutput:
        return self.output(STAND, "Stand")


class Limp(_Scripted):
    name = "limp"

    def decide(self, board: Blackboard) -> BehaviourOutput:
        return self.output(MotionRequest(kind="limp"), "Limp")


def walk_toward(pose: tuple[float, float, float], target: tuple[float, float], speed: float,
                heading: float | None = None) -> tuple[MotionRequest, float]:
    """A walk request from `pose` (team frame) toward `target`: turn first, then walk
    forward while correcting; (request, distance left)."""
    dx, dy = target[0] - pose[0], target[1] - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    fx, fy = c * dx + s * dy, -s * dx + c * dy
    distance = math.hypot(fx, fy)
    bearing = math.atan2(fy, fx) if heading is None else math.remainder(heading - pose[2], 2 * math.pi)
    turn = max(-MAX_TURN, min(MAX_TURN, TURN_GAIN * bearing))
    forward = speed * max(0.0, math.cos(bearing)) if abs(bearing) < 0.8 else 0.0
    return MotionRequest(kind="walk", walk=(forward, 0.0, turn)), distance


class WalkPath(_Scripted):
    name = "walk_path"

    def __init__(self, context: BehaviourContext) -> None:
        super().__init__(context)
        self.waypoints = [tuple(p) for p in self.args["waypoints"] or ()]
        self.index = 0

    def decide(self, board: Blackboard) -> BehaviourOutput:
        pose = board.estimate.pose.pose_team
        if not _playing(board) or pose is None or board.estimate.fallen:
            return self.output(STAND, "Wait")
        if self.index >= len(self.waypoints):
            if not self.args["loop"] or not self.waypoints:
                return self.output(STAND, "Done")
            self.index = 0
        target = self.waypoints[self.index]
        request, distance = walk_toward(pose, target, self.args["speed"])
        if distance < self.args["tolerance"]:
            self.index += 1
            return self.output(STAND, f"Waypoint{self.index}")
        return self.output(request, f"Waypoint{self.index + 1}", distance=distance)


class Shooter(_Scripted):
    name = "shooter"

    def decide(self, board: Blackboard) -> BehaviourOutput:
        est = board.estimate
        pose, ball = est.pose.pose_team, est.ball
        if not _playing(board) or pose is None or est.fallen:
            return self.output(STAND, "Wait")
        look = HeadRequest(yaw=math.atan2(ball.rel[1], ball.rel[0]) if ball.rel else 0.0, pitch=0.4)
        if not ball.valid or ball.team is None or ball.age > BALL_AGE_LIMIT:
            return self.output(MotionRequest(kind="walk", walk=(0.0, 0.0, 0.5)), "Search")
        target = tuple(self.args["target"])
        bx, by = ball.team
        aim = math.atan2(target[1] - by, target[0] - bx)
        back = self.args["approach_distance"]
        behind = (bx - back * math.cos(aim), by - back * math.sin(aim))
        rx, ry = ball.rel
        heading_error = math.remainder(aim - pose[2], 2 * math.pi)
        near_line = math.hypot(pose[0] - behind[0], pose[1] - behind[1]) < 0.12 or (
            0.0 < rx < back + 0.1 and abs(ry) < 0.15)
        if not near_line:
            request, _ = walk_toward(pose, behind, 0.2)
            return self.output(request, "Approach", look)
        if abs(heading_error) > ALIGN_TOLERANCE and rx > KICK_DISTANCE:
            request, _ = walk_toward(pose, behind, 0.0, heading=aim)
            return self.output(request, "Align", look, heading_error=heading_error)
        if rx < KICK_DISTANCE and abs(abs(ry) - 0.05) < KICK_LATERAL:
            foot = "left" if ry >= 0.0 else "right"
            return self.output(MotionRequest(kind="kick", kick_foot=foot, speed=self.args["strength"]),
                               "Kick", look)
        side = max(-0.05, min(0.05, ry - math.copysign(0.05, ry or 1.0)))
        return self.output(MotionRequest(kind="walk", walk=(0.1, side, TURN_GAIN * heading_error / 2)),
                           "Step", look)


@register("stand")
def _stand(context: BehaviourContext) -> Stand:
    return Stand(context)


@register("limp")
def _limp(context: BehaviourContext) -> Limp:
    return Limp(context)


@register("walk_path")
def _walk_path(context: BehaviourContext) -> WalkPath:
    return WalkPath(context)


@register("shooter")
def _shooter(context: BehaviourContext) -> Shooter:
    return Shooter(context)
