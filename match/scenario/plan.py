"""What the world process needs of a scenario beyond the match config: the test
director's plan, in the world frame and in ticks (JSON, `--scenario PLAN.json`).

The robots' start poses and the ball's start position travel in the match config
(MatchConfig.lineup, ball_start) so every process builds the same world; this plan holds
what happens once the match runs: the ball's start velocity, the GameController commands
that bring it to the scenario's start state, and the timed actions."""
from __future__ import annotations

from typing import Any

import msgspec


class PlannedAction(msgspec.Struct, frozen=True):
    tick: int                                      # applied before this tick is stepped
    at: float                                      # s, as the file gave it
    kind: str                                      # match.scenario.actions.ACTIONS
    robot: tuple[int, int] | None = None           # (team, number)
    xy: tuple[float, float] | None = None          # m or m/s, world frame
    velocity: tuple[float, float] | None = None    # m/s, world frame (place_ball)
    pose: tuple[float, float, float] | None = None  # world frame
    operator: dict[str, Any] | None = None         # gamecontroller.operator.OperatorCommand fields
    wifi: dict[str, Any] | None = None             # match.wifi.LinkParams fields
    team: int | None = None                        # set_wifi: only this team's links


class ScenarioPlan(msgspec.Struct, frozen=True):
    name: str
    ball_velocity: tuple[float, float] = (0.0, 0.0)       # m/s, world frame, at tick 0
    gc_start: list[dict[str, Any]] = []                   # operator commands before tick 0
    actions: list[PlannedAction] = []                     # sorted by tick


def plan_to_json(plan: ScenarioPlan) -> bytes:
    return msgspec.json.encode(plan)


def plan_from_json(data: bytes) -> ScenarioPlan:
    return msgspec.json.decode(data, type=ScenarioPlan)
