"""A plain behaviour kept for benchmarks: go to the ball and kick it.

- PLAYING (not penalized): turn to the ball, walk to it, kick it with the foot on its side;
  no ball known: turn on the spot to look for it.
- READY: walk to this player's legal kick-off position (needs a pose estimate).
- INITIAL, SET, FINISHED, STANDBY or penalized: stand.
Everything a behaviour needs that the robot does not know yet (no pose, no ball, no walk)
degrades to standing.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from field import frames
from field.formations import kickoff_position_team
from field.presets import RulePreset, preset as rule_preset
from gamecontroller.wire import GameState
from robots.motion.request import MotionRequest
from robots.representations import BehaviourOutput, Blackboard, Decision, GameEvent, TeamIntent
from behaviours.registry import BehaviourContext, register, register_params


@dataclass(frozen=True)
class SimpleParams:
    kick_distance: float = 0.20       # m: ball this close in front: kick
    kick_alignment: float = 0.25      # rad: and this close to straight ahead
    walk_speed: float = 0.20          # m/s forward when far
    turn_gain: float = 1.2            # rad/s per rad of heading error
    max_turn: float = 0.8             # rad/s
    search_turn: float = 0.5          # rad/s while no ball is known
    position_tolerance: float = 0.15  # m: at the kick-off position
    ball_age_limit: float = 3.0       # s: an older ball is not known


register_params("simple", SimpleParams)

STAND = MotionRequest(kind="stand")
_STANDING_STATES = (GameState.INITIAL, GameState.SET, GameState.FINISHED, GameState.STANDBY)


class SimpleBehaviour:
    def __init__(self, players: int, params: SimpleParams = SimpleParams(), rules: RulePreset | None = None):
        self.players = players
        self.params = params
        self.rules = rules or rule_preset("current")

    def on_event(self, event: GameEvent) -> None:
        pass

    def decide(self, board: Blackboard) -> BehaviourOutput:
        game = board.game
        role = "goalie" if board.player_number == 1 else "striker"
        if game.penalized or game.state in _STANDING_STATES:
            return _out(STAND, role, "none", game.state.name)
        if game.state == GameState.READY:
            target = kickoff_position_team(board.player_number, self.players, game.our_kick_off, self.rules)
            return _out(self._walk_to(board, target), role, "walk", "READY")
        return self._play(board, role)

    def _play(self, board: Blackboard, role: str) -> BehaviourOutput:
        p, est = self.params, board.estimate
        ball = est.ball
        if est.fallen:
            return _out(STAND, role, "none", "fallen")
        if ball.rel is None or ball.age > p.ball_age_limit:
            return _out(MotionRequest(kind="walk", walk=(0.0, 0.0, p.search_turn)), role, "search", "search")
        bx, by = ball.rel
        distance = math.hypot(bx, by)
        bearing = math.atan2(by, bx)
        time_to_ball = distance / p.walk_speed + abs(bearing) / p.max_turn
        if distance < p.kick_distance and abs(bearing) < p.kick_alignment:
            foot = "left" if by >= 0.0 else "right"
            return _out(MotionRequest(kind="kick", kick_foot=foot), role, "kick", "kick")
        turn = max(-p.max_turn, min(p.max_turn, p.turn_gain * bearing))
        forward = p.walk_speed * max(0.0, math.cos(bearing)) if abs(bearing) < 0.8 else 0.0
        return _out(MotionRequest(kind="walk", walk=(forward, 0.0, turn)), role, "kick", "approach",
                    time_to_ball)

    def _walk_to(self, board: Blackboard, target: tuple[float, float, float]) -> MotionRequest:
        p, pose = self.params, board.estimate.pose.pose_team
        if pose is None:
            return STAND
        fx, fy = frames.point_field_to_rel((target[0], target[1]), pose)  # team frame in, robot frame out
        distance = math.hypot(fx, fy)
        if distance < p.position_tolerance:
            error = math.remainder(target[2] - pose[2], math.tau)
            if abs(error) < 0.2:
                return STAND
            return MotionRequest(kind="walk", walk=(0.0, 0.0, max(-p.max_turn, min(p.max_turn, error))))
        bearing = math.atan2(fy, fx)
        turn = max(-p.max_turn, min(p.max_turn, p.turn_gain * bearing))
        forward = p.walk_speed * max(0.0, math.cos(bearing)) if abs(bearing) < 0.8 else 0.0
        return MotionRequest(kind="walk", walk=(forward, 0.0, turn))


def _out(motion: MotionRequest, role: str, intention: str, state: str,
         time_to_ball: float = 0.0) -> BehaviourOutput:
    return BehaviourOutput(motion=motion, intent=TeamIntent(role=role, intention=intention,
                                                            time_to_ball=time_to_ball),
                           decision=Decision(role=role, state=state))


@register("simple")
def build(context: BehaviourContext) -> SimpleBehaviour:
    return SimpleBehaviour(context.players, context.section("simple"), context.rules)
