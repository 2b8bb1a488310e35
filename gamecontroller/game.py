"""The game as plain data, advanced by explicit time.

`Game` holds everything the GameController knows (states, phase, set play, timers,
teams, penalties); `Game.advance(dt)` lets time pass, splitting it where a timer expires
so that the action it releases (e.g. "set" when the ready time is over) happens at the
right instant; `Game.apply(action)` executes an action from `gamecontroller.actions` if
it is legal. No network, no threads, no wall clock: a rule test builds a Game, applies
actions, advances time and asserts.

Timers and their run conditions follow the official GameController's behaviour: the half
timer runs in PLAYING (and in READY/SET except before a half's first kick-off, unless the
game is "long"), penalty timers run in READY and PLAYING (frozen in SET), the secondary
timer always runs. The automatic operator makes the state changes a person at the
GameController would make, after the waits in GameConfig.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Protocol

from gamecontroller.config import GameConfig
from gamecontroller.wire import MAX_NUM_PLAYERS, Penalty

EPS = 1e-9  # s; timers within this of zero have expired (float time)


class Phase(Enum):
    FIRST_HALF = "first_half"
    SECOND_HALF = "second_half"
    PENALTY_SHOOTOUT = "penalty_shootout"


class State(Enum):
    INITIAL = "initial"
    STANDBY = "standby"
    READY = "ready"
    SET = "set"
    PLAYING = "playing"
    FINISHED = "finished"
    TIMEOUT = "timeout"


class SetPlayKind(Enum):
    NONE = "none"
    KICK_OFF = "kick_off"
    KICK_IN = "kick_in"
    GOAL_KICK = "goal_kick"
    CORNER_KICK = "corner_kick"
    PUSHING_FREE_KICK = "pushing_free_kick"
    PENALTY_KICK = "penalty_kick"


class Run(Enum):
    ALWAYS = "always"
    MAIN = "main"                        # the half timer's condition
    READY_OR_PLAYING = "ready_or_playing"


class AtZero(Enum):
    EXPIRE = "expire"      # stop and release its actions
    CLIP = "clip"          # stay at zero
    OVERFLOW = "overflow"  # run on into negative time


class Action(Protocol):
    def is_legal(self, game: "Game") -> bool: ...
    def execute(self, game: "Game") -> None: ...


@dataclass
class Timer:
    remaining: float
    run: Run = Run.ALWAYS
    at_zero: AtZero = AtZero.OVERFLOW
    on_expire: list = field(default_factory=list)   # actions released when it expires


@dataclass
class Player:
    penalty: Penalty = Penalty.NONE
    penalty_timer: Timer | None = None

    @property
    def penalty_remaining(self) -> float:
        return self.penalty_timer.remaining if self.penalty_timer else 0.0


@dataclass
class Team:
    number: int
    field_player_colour: int
    goalkeeper_colour: int
    goalkeeper: int | None = 1
    score: int = 0
    penalty_counter: int = 0              # incremental penalties so far
    timeouts_left: int = 1
    message_budget: int = 0
    illegal_communication: bool = False   # sanction: score 0, goals no longer count
    penalty_shot: int = 0
    single_shots: int = 0
    players: list[Player] = field(
        default_factory=lambda: [Player() for _ in range(MAX_NUM_PLAYERS)])

    def player(self, number: int) -> Player:
        if not 1 <= number <= MAX_NUM_PLAYERS:
            raise ValueError(f"player number {number!r}: not allowed; allowed: 1..{MAX_NUM_PLAYERS}")
        return self.players[number - 1]


@dataclass
class LogEntry:
    time: float
    action: str
    reason: str


@dataclass
class Game:
    config: GameConfig
    teams: list[Team]
    phase: Phase = Phase.FIRST_HALF
    state: State = State.INITIAL
    set_play: SetPlayKind = SetPlayKind.NONE
    kicking_team: int | None = 0            # 0 home, 1 away, None
    sides_swapped: bool = False             # False: home defends the -x goal (world frame)
    primary: Timer = field(default_factory=lambda: Timer(0.0))
    secondary: Timer | None = None
    timeout_rewind: Timer | None = None
    switch_half: Timer | None = None
    clock_paused: bool = False              # operator pause: time does not pass
    time: float = 0.0                       # s of game time advanced (not paused)
    state_time: float = 0.0                 # s since the state last changed
    revision: int = 0                       # bumped by every applied action
    log: list[LogEntry] = field(default_factory=list)
    messages_seen: list[int] = field(default_factory=lambda: [0, 0])
    oversize_seen: list[int] = field(default_factory=lambda: [0, 0])

    @classmethod
    def new(cls, config: GameConfig | None = None) -> "Game":
        config = config or GameConfig.from_preset("current")
        teams = []
        for i, setup in enumerate(config.teams):
            team = Team(number=setup.number, field_player_colour=int(setup.field_player_colour),
                        goalkeeper_colour=int(setup.goalkeeper_colour),
                        goalkeeper=setup.goalkeeper, timeouts_left=config.timeouts_per_team,
                        # no budget in the preset (2012): the packet shows the most it can
                        message_budget=0xFFFF if config.message_budget is None
                        else min(config.message_budget, 0xFFFF))
            playing = set(config.playing_jerseys(i))
            for n, player in enumerate(team.players, start=1):
                player.penalty = Penalty.NONE if n in playing else Penalty.SUBSTITUTE
            teams.append(team)
        return cls(config=config, teams=teams, kicking_team=config.kick_off_team,
                   primary=Timer(config.half_duration, Run.MAIN, AtZero.OVERFLOW))

    # ------------------------------------------------------------ queries

    def defends_negative_x(self, team: int) -> bool:
        """Whether `team` (0 home, 1 away) defends the goal at -x of the world frame now."""
        return (team == 0) != self.sides_swapped

    def team_of_number(self, team_number: int) -> int | None:
        for i, team in enumerate(self.teams):
            if team.number == team_number:
                return i
        return None

    def run_conditions(self) -> dict[Run, bool]:
        main = self.state == State.PLAYING or (
            self.state in (State.READY, State.SET) and self.phase != Phase.PENALTY_SHOOTOUT
            and not self.config.long_game
            and abs(self.primary.remaining - self.config.half_duration) > EPS)
        return {Run.ALWAYS: True, Run.MAIN: main,
                Run.READY_OR_PLAYING: self.state in (State.READY, State.PLAYING)}

    def timers(self) -> list[Timer]:
        out = [p.penalty_timer for t in self.teams for p in t.players if p.penalty_timer]
        out += [t for t in (self.primary, self.secondary, self.timeout_rewind, self.switch_half)
                if t is not None]
        return out

    # ------------------------------------------------------------ actions and time

    def apply(self, action: Action, reason: str = "") -> bool:
        """Execute `action` if legal; True if it was. Logged with its reason."""
        if not action.is_legal(self):
            return False
        before = self.state
        action.execute(self)
        self.revision += 1
        if self.state != before:
            self.state_time = 0.0
        self.log.append(LogEntry(self.time, type(action).__name__, reason))
        return True

    def advance(self, dt: float) -> None:
        """Let `dt` seconds pass; timers that expire on the way release their actions."""
        if dt < 0:
            raise ValueError(f"advance dt={dt!r}: not allowed; allowed: >= 0 s")
        if self.clock_paused:
            return
        while dt > EPS:
            # the conditions and timers the next expiry is found from are the ones that
            # run now (nothing changes in between): computed once
            conditions = self.run_conditions()
            timers = self.timers()
            step = min(dt, self._next_expiry(conditions, timers))
            released: list = []
            for timer in timers:
                if not conditions[timer.run]:
                    continue
                if timer.at_zero is AtZero.CLIP:
                    timer.remaining = max(0.0, timer.remaining - step)
                    if timer.remaining <= EPS:
                        timer.remaining = 0.0
                else:
                    timer.remaining -= step
                if timer.at_zero is AtZero.EXPIRE and timer.remaining <= EPS:
                    timer.remaining = 0.0
                    released.extend(timer.on_expire)
                    self._stop(timer)
            self.time += step
            self.state_time += step
            dt -= step
            for action in released:
                self.apply(action, "timer")
            auto = self._automatic_action()
            if auto is not None:
                self.apply(auto[1], auto[0])

    def _stop(self, timer: Timer) -> None:
        for team in self.teams:
            for player in team.players:
                if player.penalty_timer is timer:
                    player.penalty_timer = None
        for name in ("secondary", "timeout_rewind", "switch_half"):
            if getattr(self, name) is timer:
                setattr(self, name, None)

    def _next_expiry(self, conditions: dict[Run, bool], timers: list[Timer]) -> float:
        waits = [t.remaining for t in timers
                 if t.at_zero is AtZero.EXPIRE and conditions[t.run]]
        auto_wait = self._automatic_wait(conditions)
        if auto_wait is not None:
            waits.append(auto_wait)
        return max(min(waits), EPS) if waits else float("inf")

    # ------------------------------------------------------------ the automatic operator

    def _automatic(self, conditions: dict[Run, bool] | None = None) -> tuple[float, str, Action] | None:
        """(seconds until, reason, action) of the automatic operator's next click, if any."""
        if not self.config.auto_operator:
            return None
        from gamecontroller import actions as a
        c = self.config
        s, shootout = self.state, self.phase == Phase.PENALTY_SHOOTOUT
        main_running = (conditions if conditions is not None else self.run_conditions())[Run.MAIN]
        candidate: tuple[float, str, Action] | None = None
        if s == State.INITIAL and shootout:
            candidate = (c.shot_wait, "auto: first penalty shot", a.WaitForPenaltyShot())
        elif s == State.INITIAL:
            wait = c.initial_wait
            if self.phase == Phase.SECOND_HALF and self.secondary is not None:
                # the rest of the half-time break (a timer of its own, not state time)
                wait = max(wait, self.secondary.remaining + self.state_time)
            candidate = (wait, "auto: humans off the field", a.SetState(State.STANDBY)) \
                if c.has_standby else (wait, "auto: kick-off, ready",
                                       a.StartSetPlay(SetPlayKind.KICK_OFF, self.kicking_team))
        elif s == State.STANDBY:
            candidate = (c.standby_wait, "auto: ready signal",
                         a.StartSetPlay(SetPlayKind.KICK_OFF, self.kicking_team))
        elif s == State.SET and shootout:
            candidate = (c.set_wait, "auto: whistle", a.SetState(State.PLAYING))
        elif s == State.SET:
            candidate = (c.set_wait, "auto: whistle", a.FreeSetPlay())
        elif s == State.PLAYING and shootout:
            return (self.primary.remaining, "auto: shot time over", a.FinishPenaltyShot())
        elif s in (State.READY, State.PLAYING) and main_running:
            return (self.primary.remaining, "auto: half time over", a.FinishHalf())
        elif s == State.FINISHED and shootout:
            candidate = (c.shot_wait, "auto: next penalty shot", a.WaitForPenaltyShot())
        elif s == State.FINISHED and self.phase == Phase.SECOND_HALF:
            candidate = (c.shot_wait, "auto: draw, penalty shoot-out", a.StartPenaltyShootout())
        elif s == State.TIMEOUT and self.secondary is not None:
            after = a.SetState(State.STANDBY) if c.has_standby else \
                a.StartSetPlay(SetPlayKind.KICK_OFF, self.kicking_team)
            return (self.secondary.remaining, "auto: timeout over", after)
        if candidate is None or not candidate[2].is_legal(self):
            return None
        return (candidate[0] - self.state_time, candidate[1], candidate[2])

    def _automatic_wait(self, conditions: dict[Run, bool] | None = None) -> float | None:
        """`conditions`: the run conditions as they are now, if already known."""
        auto = self._automatic(conditions)
        return None if auto is None else auto[0]

    def _automatic_action(self) -> tuple[str, Action] | None:
        auto = self._automatic()
        if auto is None or auto[0] > EPS:
            return None
        return auto[1], auto[2]

    # ------------------------------------------------------------ penalties

    def penalty_seconds(self, team: int, penalty: Penalty) -> float:
        base, incremental = self.config.penalty_base(penalty)
        if incremental:
            base += self.config.penalty_increment * self.teams[team].penalty_counter
        return base

    def is_over(self) -> bool:
        """The whole game is over (no further automatic action will start play)."""
        if self.state != State.FINISHED:
            return False
        from gamecontroller import actions as a
        if self.phase == Phase.SECOND_HALF:
            return not a.StartPenaltyShootout().is_legal(self)
        if self.phase == Phase.PENALTY_SHOOTOUT:
            return not a.WaitForPenaltyShot().is_legal(self)
        return False
