"""A registered behaviour (`decide(Blackboard) -> BehaviourOutput`, robots/representations.py)
run by the robot runtime of this tree, which still calls `behaviour(board) -> ActionCommand`
with its own blackboard: the scripted behaviours of a scenario run in their robot process
through this until the runtime takes the registry's behaviours itself (the behaviour seam)."""
from __future__ import annotations

import json

from behaviours import registry
from gamecontroller.wire import GameState, Penalty, SetPlay
from robots.action_command import ActionCommand
from robots.representations import BallModel, Blackboard, Estimate, GameInfo, PoseModel, TeamBallModel

BALL_VALID_AGE = 3.0   # s: an older ball is no confirmed track


class BridgedBehaviour:
    def __init__(self, name: str, context: registry.BehaviourContext) -> None:
        from match.scenario.spec import available_behaviours
        available_behaviours()   # the registry's modules that are installed in this tree
        self.behaviour = registry.build(name, context)
        self.board = Blackboard(context.player_number, context.team_number)

    def __call__(self, old) -> ActionCommand:
        b, g, e = self.board, old.game, old.estimate
        b.tick, b.sim_time, b.sensor, b.active_motion = old.tick, old.sim_time, old.sensor, old.active_motion
        b.game = GameInfo(state=GameState[g.state], set_play=SetPlay[g.set_play], first_half=g.first_half,
                          our_kick_off=g.our_kick_off, penalized=g.penalized, penalty=Penalty[g.penalty],
                          secs_remaining=g.secs_remaining, secondary_time=g.secondary_time,
                          own_score=g.own_score, opponent_score=g.opponent_score, left_team=g.left_team,
                          message_budget=g.message_budget, have_packet=g.have_packet,
                          packet_number=g.packet_number)
        b.estimate = Estimate(
            body=e.body, fallen=e.fallen,
            pose=PoseModel(pose_team=e.pose_team, std=e.pose_std, is_lost=e.pose_team is None),
            ball=BallModel(valid=e.ball_rel is not None and e.ball_age < BALL_VALID_AGE, seen=e.ball_age == 0.0,
                           rel=e.ball_rel, team=e.ball_team, velocity_team=e.ball_velocity_team, age=e.ball_age),
            team_ball=TeamBallModel(team=e.team_ball_team, balls_visible_to_team=e.balls_visible_to_team))
        out = self.behaviour.decide(b)
        head = (out.head.yaw, out.head.pitch) if out.head is not None else None
        return ActionCommand(out.motion, head=head, role=out.intent.role, intention=out.intent.intention,
                             time_to_ball=out.intent.time_to_ball)


def bridged(name: str, player_number: int, team: int, team_number: int, players: int, rules, role: str,
            script: str) -> BridgedBehaviour:
    context = registry.BehaviourContext(player_number=player_number, team=team, team_number=team_number,
                                        players=players, rules=rules, role=role,
                                        script=json.loads(script) if script else {})
    return BridgedBehaviour(name, context)
