"""A small pure simulation of one team's messages over a game: the send policy of every
robot, the GameController counting the budget (its packets at 2 Hz showing the messages
left), per-link Bernoulli loss, and changes a teammate acts on (striker claims handing
over, balls seen and lost, the ball moving). No processes, no physics: it measures the
delay from a change in one robot to its teammates knowing it (the first message sent after
the change that arrives), and the budget used, for a policy against another.

    simulate_team(make_policy, SimConfig(...)) -> SimResult

Seeded: the same config gives the same result.
"""
from __future__ import annotations

import math
import random
from collections.abc import Callable
from dataclasses import dataclass, field

from gamecontroller.wire import GameState
from robots.comm.send_policy import GameView, SendSnapshot

GC_PACKET_INTERVAL = 0.5   # s, GameController packets at 2 Hz


@dataclass(frozen=True)
class SimConfig:
    players: int = 5
    half_duration: float = 600.0
    goals_per_half: int = 2            # each followed by READY + SET (counted, clock stopped)
    ready_time: float = 30.0           # s
    set_time: float = 5.0              # s
    half_time_break: float = 60.0      # s, FINISHED between the halves (not counted)
    budget: int = 1200
    loss: float = 0.0                  # Bernoulli loss per link and message
    dt: float = 0.05                   # s per simulation step
    striker_change_every: float = 20.0  # s, mean time between striker handoffs
    ball_toggle_every: float = 8.0     # s, mean time between a robot's ball seen / lost
    ball_speed: float = 0.3            # m/s, the ball's random walk
    seed: int = 1


@dataclass
class DelayStats:
    count: int = 0
    unresolved: int = 0
    mean: float = 0.0
    p50: float = 0.0
    p95: float = 0.0
    max: float = 0.0

    @staticmethod
    def of(values: list[float], unresolved: int) -> "DelayStats":
        if not values:
            return DelayStats(0, unresolved)
        v = sorted(values)
        return DelayStats(len(v), unresolved, sum(v) / len(v), v[len(v) // 2],
                          v[min(len(v) - 1, int(0.95 * len(v)))], v[-1])


@dataclass
class SimResult:
    sent: int = 0
    counted: int = 0
    budget: int = 0
    over_budget: int = 0
    min_budget_left: int = 0
    urgent_per_teammate: DelayStats = field(default_factory=DelayStats)
    urgent_whole_team: DelayStats = field(default_factory=DelayStats)
    any_per_teammate: DelayStats = field(default_factory=DelayStats)
    any_whole_team: DelayStats = field(default_factory=DelayStats)


def timeline(cfg: SimConfig) -> list[tuple[GameState, float, bool]]:
    """(state, duration s, clock runs) segments of the game."""
    seg: list[tuple[GameState, float, bool]] = []
    for half in range(2):
        playing = cfg.half_duration / (cfg.goals_per_half + 1)
        for k in range(cfg.goals_per_half + 1):
            seg += [(GameState.READY, cfg.ready_time, False), (GameState.SET, cfg.set_time, False),
                    (GameState.PLAYING, playing, True)]
        if half == 0:
            seg.append((GameState.FINISHED, cfg.half_time_break, False))
    return seg


def simulate_team(make_policy: Callable[[int], object], cfg: SimConfig = SimConfig()) -> SimResult:
    """Run the team's policies (`make_policy(number)`, jerseys 1..players) over a game."""
    rng = random.Random(cfg.seed)
    numbers = list(range(1, cfg.players + 1))
    policies = {n: make_policy(n) for n in numbers}
    seen = {n: rng.random() < 0.5 for n in numbers}
    striker = 2 if cfg.players > 1 else 1
    ball = [0.0, 0.0]
    counted = sent = over = 0
    budget_left_packet = cfg.budget
    next_packet = 0.0
    min_left = cfg.budget
    # pending[(sender)] = list of [change_time, urgent, set of receivers not yet told, per-receiver delays]
    pending: dict[int, list[list]] = {n: [] for n in numbers}
    urgent_pt, urgent_team, any_pt, any_team = [], [], [], []
    now, secs_total = 0.0, 0.0
    segments = timeline(cfg)
    clock_left_half = cfg.half_duration
    first_half = True
    for state, duration, runs in segments:
        if state == GameState.READY and clock_left_half <= 0.0:
            clock_left_half, first_half = cfg.half_duration, False
        if state == GameState.FINISHED:
            clock_left_half = 0.0
        steps = int(round(duration / cfg.dt))
        for _ in range(steps):
            now += cfg.dt
            if runs:
                clock_left_half = max(0.0, clock_left_half - cfg.dt)
            if now >= next_packet:
                budget_left_packet = cfg.budget - counted
                next_packet = now + GC_PACKET_INTERVAL
            game = GameView(state=state, first_half=first_half, secs_remaining=int(math.ceil(clock_left_half)),
                            message_budget=budget_left_packet, have_packet=True)
            changed: dict[int, bool] = {}
            if state == GameState.PLAYING:
                if rng.random() < cfg.dt / cfg.striker_change_every and cfg.players > 2:
                    new = rng.choice([n for n in numbers if n not in (1, striker)])
                    changed[striker] = changed[new] = True
                    striker = new
                for n in numbers:
                    if rng.random() < cfg.dt / cfg.ball_toggle_every:
                        seen[n] = not seen[n]
                        changed.setdefault(n, False)
                a = rng.uniform(-math.pi, math.pi)
                ball[0] = max(-4.5, min(4.5, ball[0] + math.cos(a) * cfg.ball_speed * cfg.dt * 3))
                ball[1] = max(-3.0, min(3.0, ball[1] + math.sin(a) * cfg.ball_speed * cfg.dt * 3))
            for n, urgent in changed.items():
                pending[n].append([now, urgent, set(m for m in numbers if m != n)])
            for n in numbers:
                snap = SendSnapshot(role="goalie" if n == 1 else ("striker" if n == striker else "supporter"),
                                    claims_striker=(n == striker and state == GameState.PLAYING),
                                    ball_valid=seen[n], ball_team=(ball[0], ball[1]) if seen[n] else None)
                if not policies[n].step(now, game, snap, False):
                    continue
                sent += 1
                if state in (GameState.STANDBY, GameState.READY, GameState.SET, GameState.PLAYING):
                    counted += 1
                    if counted > cfg.budget:
                        over += 1
                arrive = now + cfg.dt          # rides the next tick
                receivers = {m for m in numbers if m != n and rng.random() >= cfg.loss}
                still = []
                for entry in pending[n]:
                    t0, urgent, left = entry[0], entry[1], entry[2]
                    told = left & receivers
                    for _ in told:
                        (urgent_pt if urgent else any_pt).append(arrive - t0)
                        if urgent:
                            any_pt.append(arrive - t0)
                    left -= told
                    if not left:
                        (urgent_team if urgent else any_team).append(arrive - t0)
                        if urgent:
                            any_team.append(arrive - t0)
                    else:
                        still.append(entry)
                pending[n] = still
            min_left = min(min_left, cfg.budget - counted)
    unresolved_u = sum(1 for n in numbers for e in pending[n] if e[1])
    unresolved_a = sum(1 for n in numbers for e in pending[n])
    return SimResult(sent=sent, counted=counted, budget=cfg.budget, over_budget=over, min_budget_left=min_left,
                     urgent_per_teammate=DelayStats.of(urgent_pt, unresolved_u),
                     urgent_whole_team=DelayStats.of(urgent_team, unresolved_u),
                     any_per_teammate=DelayStats.of(any_pt, unresolved_a),
                     any_whole_team=DelayStats.of(any_team, unresolved_a))
