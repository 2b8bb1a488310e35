"""A scripted stand-in for the world: robot poses and the ball set by the test, the
referee's placements applied the way the world's referee hands would apply them."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from gamecontroller.config import GameConfig
from gamecontroller.game import State
from gamecontroller.referee import Referee, RefereeParams
from gamecontroller.referee_view import RefereeDecision, RefereeView, RobotView, TeamWifi

DT = 0.01


@dataclass
class ScriptedRobot:
    team: int
    number: int
    pose: tuple[float, float, float]
    velocity: tuple[float, float] = (0.0, 0.0)
    fallen: bool = False
    alive: bool = True
    head_frozen: bool = False   # True: the head does not move either (an inactive robot)


@dataclass
class ScriptedMatch:
    preset: str = "current"
    overrides: dict = field(default_factory=dict)
    params: RefereeParams = field(default_factory=RefereeParams)
    robots: dict[str, ScriptedRobot] = field(default_factory=dict)
    ball: tuple[float, float, float] = (0.0, 0.0, 0.05)
    ball_velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)   # m/s, of the scripted roll
    ball_contacts: list[str] = field(default_factory=list)
    contacts: list[tuple[str, str]] = field(default_factory=list)
    wifi: list[TeamWifi] = field(default_factory=list)
    gc_returns: list[bytes] = field(default_factory=list)
    tick_count: int = 0
    decisions: list[RefereeDecision] = field(default_factory=list)

    def __post_init__(self) -> None:
        config = GameConfig.from_preset(self.preset, **{
            "half_duration": 600.0, "half_time_break": 4.0, "ready_duration": 3.0,
            **self.overrides})
        self.referee = Referee(config=config, params=self.params)
        self.dims = self.referee.rules.field

    @property
    def game(self):
        return self.referee.game

    def add(self, team: int, number: int, x: float, y: float, theta: float = 0.0) -> str:
        key = f"{team}/{number}"
        self.robots[key] = ScriptedRobot(team, number, (x, y, theta))
        return key

    def view(self) -> RefereeView:
        t = self.tick_count * DT
        head = 0.3 * math.sin(t)   # robots look around: active
        return RefereeView(
            tick=self.tick_count, sim_time=t, ball_position=self.ball, ball_velocity=self.ball_velocity,
            robots=[RobotView(r.team, r.number, r.pose, r.velocity, r.fallen, r.alive,
                              0.0 if r.head_frozen else head)
                    for r in self.robots.values()],
            contacts=list(self.contacts), ball_contacts=list(self.ball_contacts),
            wifi=list(self.wifi), gc_returns=list(self.gc_returns))

    def tick(self) -> RefereeDecision:
        decision = self.referee.step(self.view())
        self.gc_returns = []
        for placement in decision.placements:
            if placement.robot == "":
                self.ball = (placement.pose_field[0], placement.pose_field[1], self.dims.ball_radius)
            else:
                self.robots[placement.robot].pose = placement.pose_field
        self.tick_count += 1
        self.decisions.append(decision)
        return decision

    def run(self, seconds: float) -> list[RefereeDecision]:
        return [self.tick() for _ in range(round(seconds / DT))]

    def run_until(self, predicate, limit: float = 120.0) -> None:
        for _ in range(round(limit / DT)):
            if predicate():
                return
            self.tick()
        raise AssertionError("condition not reached in time")

    def to_playing(self) -> None:
        self.run_until(lambda: self.game.state == State.PLAYING)

    def move_ball(self, path: list[tuple[float, float]], touch: str | None = None) -> None:
        """Roll the ball through `path` one point a tick; `touch` touches it first."""
        if touch is not None:
            self.ball_contacts = [touch]
            self.tick()
            self.ball_contacts = []
        for x, y in path:
            self.ball_velocity = ((x - self.ball[0]) / DT, (y - self.ball[1]) / DT, 0.0)
            self.ball = (x, y, self.dims.ball_radius)
            if any(p.robot == "" for p in self.tick().placements):
                self.ball_velocity = (0.0, 0.0, 0.0)
                return   # the referee picked the ball up: the roll is over
        self.ball_velocity = (0.0, 0.0, 0.0)

    def events(self, kind: str) -> list:
        return [e for d in self.decisions for e in d.events if e.kind == kind]

    def placements_of(self, robot: str) -> list:
        return [p for d in self.decisions for p in d.placements if p.robot == robot]


def line(a: tuple[float, float], b: tuple[float, float], steps: int = 20) -> list[tuple[float, float]]:
    return [(a[0] + (b[0] - a[0]) * i / steps, a[1] + (b[1] - a[1]) * i / steps)
            for i in range(1, steps + 1)]
