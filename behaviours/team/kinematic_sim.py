"""A kinematic team harness: FieldPlayers and their send policies on an ideal pitch, no
physics and no processes, to check the handoff logic end to end through lossy messages
before the physics scenarios do (issue 14: a ball rolling from one player toward another
hands the striker role over once; with loss the handoff still comes within seconds; a
fallen striker is replaced).

Each robot walks what its MotionRequest asks at the walk's measured speeds (docs/motion.md:
command 0.35 m/s walks 0.27), sees the ball within `view_range` (its pose and the ball
exact: the harness tests the team logic, not sensing), kicks a ball within reach in front
of it, and sends its team message when its TeamSendPolicy says so, each copy lost on each
link with probability `loss` (seeded). The ball rolls with a constant deceleration.
Control ticks of 10 ms; behaviours on every third tick, phased per robot. The game starts
with `set_time` s of SET, then PLAYING.
"""
from __future__ import annotations

import math
import random
from dataclasses import dataclass, field

from behaviours.team.field_player import FieldPlayer
from behaviours.team.params import TeamParams
from behaviours.team.time_to_ball import time_to_ball
from field.presets import preset as rule_preset
from gamecontroller.wire import GameState
from robots.comm.send_policy import SendPolicyParams, TeamSendPolicy, snapshot
from robots.comm.team_message import TeamMessage
from robots.representations import (BallModel, Blackboard, Estimate, GameInfo, PoseModel, TeamBallModel,
                                    Teammate)

DT = 0.01
WALK_SLIP = 0.78          # docs/motion.md: walked / commanded at full speed
TURN_SLIP = 0.70
BALL_DECELERATION = 0.4   # m/s^2
KICK_SPEED = 2.0          # m/s, docs/motion.md: the kick's ball speed
KICK_REACH = 0.25         # m


@dataclass
class SimRobot:
    number: int
    pose: list[float]
    player: FieldPlayer
    policy: TeamSendPolicy
    board: Blackboard
    fallen_until: float = -1.0
    role: str = "none"
    claims: bool = False


@dataclass
class KinematicResult:
    claims: list[tuple[float, tuple[int, ...]]] = field(default_factory=list)  # (time, claimants) on change
    messages_sent: int = 0
    messages_lost: int = 0

    def claimants_at(self, t: float) -> tuple[int, ...]:
        cur: tuple[int, ...] = ()
        for time, who in self.claims:
            if time > t:
                break
            cur = who
        return cur

    def first_time(self, predicate, after: float = 0.0) -> float | None:
        for time, who in self.claims:
            if time >= after and predicate(who):
                return time
        return None

    def handoffs(self) -> int:
        """Changes of the single claimant (through stretches with none or two)."""
        n, last = 0, None
        for _, who in self.claims:
            if len(who) == 1:
                if last is not None and who[0] != last:
                    n += 1
                last = who[0]
        return n


class KinematicTeam:
    def __init__(self, poses: dict[int, tuple[float, float, float]], ball: tuple[float, float],
                 ball_velocity: tuple[float, float] = (0.0, 0.0), loss: float = 0.0, seed: int = 1,
                 params: TeamParams = TeamParams(), view_range: float = 6.0, budget: int = 1200,
                 set_time: float = 3.0) -> None:
        """`set_time` s of SET before PLAYING: the robots stand and hear each other first,
        as after a kick-off's READY and SET."""
        rules = rule_preset("current")
        self.rng = random.Random(seed)
        self.loss, self.view_range, self.params = loss, view_range, params
        self.budget_left = budget
        self.ball = list(ball)
        self.ball_v = list(ball_velocity)
        self.now = 0.0
        self.set_time = set_time
        self.tick = 0
        self.robots = {n: SimRobot(n, list(p), FieldPlayer(n, params, rules),
                                   TeamSendPolicy(SendPolicyParams(players=len(poses) + 1)), Blackboard(n, 7))
                       for n, p in poses.items()}
        self.inbox: dict[int, list[TeamMessage]] = {n: [] for n in poses}
        self.result = KinematicResult()
        self._last_claims: tuple[int, ...] | None = None
        self.outputs: dict[int, object] = {}

    def kick_ball(self, velocity: tuple[float, float]) -> None:
        """The test director's hand: the ball rolls off at `velocity` (m/s, team frame)."""
        self.ball_v = list(velocity)

    def fall(self, number: int, duration: float) -> None:
        self.robots[number].fallen_until = self.now + duration

    def true_time_to_ball(self, number: int) -> float:
        r = self.robots[number]
        return time_to_ball(tuple(r.pose), tuple(self.ball), (4.5, 0.0), self.params,
                            fallen=self.now < r.fallen_until)

    def run(self, seconds: float) -> KinematicResult:
        for _ in range(int(round(seconds / DT))):
            self._tick()
        return self.result

    def _tick(self) -> None:
        self.now += DT
        self.tick += 1
        self._roll_ball()
        state = GameState.SET if self.now < self.set_time else GameState.PLAYING
        game = GameInfo(state=state, secs_remaining=500, message_budget=self.budget_left, have_packet=True)
        for n, r in self.robots.items():
            for msg in self.inbox[n]:
                r.board.teammates[msg.player_number] = Teammate(msg, self.now)
            self.inbox[n] = []
        for n, r in self.robots.items():
            b = r.board
            b.sim_time, b.tick, b.game = self.now, self.tick, game
            b.estimate = self._estimate(r)
            if self.tick % 3 == n % 3 or n not in self.outputs:
                self.outputs[n] = r.player.decide(b)
            out = self.outputs[n]
            r.claims = bool(out.decision.values.get("claims"))
            self._move(r, out.motion)
            if r.policy.step(self.now, game, snapshot(out.intent, b.estimate, game), out.intent.urgent):
                self._send(r, out)
        claims = tuple(sorted(n for n, r in self.robots.items() if r.claims))
        if claims != self._last_claims:
            self.result.claims.append((round(self.now, 3), claims))
            self._last_claims = claims

    def _estimate(self, r: SimRobot) -> Estimate:
        x, y, th = r.pose
        dx, dy = self.ball[0] - x, self.ball[1] - y
        c, s = math.cos(th), math.sin(th)
        rel = (c * dx + s * dy, -s * dx + c * dy)
        seen = math.hypot(dx, dy) <= self.view_range
        ball = BallModel(valid=seen, seen=seen, rel=rel if seen else None,
                         team=(self.ball[0], self.ball[1]) if seen else None,
                         velocity_team=(self.ball_v[0], self.ball_v[1]), age=0.0 if seen else 10.0)
        return Estimate(fallen=self.now < r.fallen_until,
                        pose=PoseModel(pose_team=(x, y, th), std=(0.05, 0.05, 0.05), is_lost=False), ball=ball,
                        team_ball=TeamBallModel(team=(self.ball[0], self.ball[1]), balls_visible_to_team=2))

    def _move(self, r: SimRobot, motion) -> None:
        if self.now < r.fallen_until:
            return
        x, y, th = r.pose
        if motion.kind == "walk":
            f, l, t = motion.walk
            f = max(-0.2, min(0.35, f)) * motion.speed * WALK_SLIP
            l = max(-0.15, min(0.15, l)) * motion.speed * WALK_SLIP
            t = max(-1.75, min(1.75, t)) * motion.speed * TURN_SLIP
            c, s = math.cos(th), math.sin(th)
            r.pose = [x + (c * f - s * l) * DT, y + (s * f + c * l) * DT, th + t * DT]
        elif motion.kind == "kick":
            dx, dy = self.ball[0] - x, self.ball[1] - y
            if math.hypot(dx, dy) < KICK_REACH:
                self.ball_v = [KICK_SPEED * math.cos(th), KICK_SPEED * math.sin(th)]

    def _roll_ball(self) -> None:
        v = math.hypot(*self.ball_v)
        if v <= 0.0:
            return
        nv = max(0.0, v - BALL_DECELERATION * DT)
        self.ball_v = [self.ball_v[0] * nv / v, self.ball_v[1] * nv / v]
        self.ball = [self.ball[0] + self.ball_v[0] * DT, self.ball[1] + self.ball_v[1] * DT]

    def _send(self, r: SimRobot, out) -> None:
        est, b = r.board.estimate, r.board
        ball = est.ball
        msg = TeamMessage(player_number=r.number, team_number=7, pose_team=tuple(r.pose),
                          ball_team=ball.team if ball.team is not None else (0.0, 0.0),
                          ball_age=ball.age, ball_valid=ball.valid, fallen=est.fallen, penalized=False,
                          role=out.intent.role, intention=out.intent.intention,
                          time_to_ball=out.intent.time_to_ball, extra=bytes(out.intent.extra), sim_time=self.now)
        self.budget_left -= 1
        self.result.messages_sent += 1
        for m in self.robots:
            if m == r.number:
                continue
            if self.rng.random() < self.loss:
                self.result.messages_lost += 1
            else:
                self.inbox[m].append(msg)
