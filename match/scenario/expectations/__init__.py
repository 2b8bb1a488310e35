"""Expectations: one small type a kind, listed here by kind (as gamecontroller/actions/).
Each is built from its [[expect]] table and judged from the run's Timeline."""
from __future__ import annotations

from match.scenario.checks import ScenarioError
from match.scenario.expectations.base import ExpectContext, Expectation, Verdict, check_keys
from match.scenario.expectations.ball_region import BallInside, BallOutside
from match.scenario.expectations.distance_to import DistanceTo
from match.scenario.expectations.event_count import EventCount
from match.scenario.expectations.goal_for import GoalFor
from match.scenario.expectations.handoff_within import HandoffWithin
from match.scenario.expectations.head_action_share import HeadActionShare
from match.scenario.expectations.never_state import NeverState
from match.scenario.expectations.no_fall import NoFall
from match.scenario.expectations.no_goal import NoGoal
from match.scenario.expectations.no_penalty import NoPenalty
from match.scenario.expectations.robot_region import RobotInside, RobotNeverOutside
from match.scenario.expectations.role_count import RoleCount
from match.scenario.expectations.state_at import StateAt
from match.scenario.expectations.state_sequence import StateSequence

EXPECTATIONS: dict[str, type[Expectation]] = {cls.kind: cls for cls in (
    StateSequence, NeverState, StateAt, RoleCount, HandoffWithin, BallOutside, BallInside,
    NoGoal, GoalFor, RobotInside, RobotNeverOutside, NoPenalty, NoFall, HeadActionShare,
    DistanceTo, EventCount)}


def build(table: dict, ctx: ExpectContext) -> Expectation:
    """The expectation of one [[expect]] table; ScenarioError naming the key otherwise."""
    if not isinstance(table, dict):
        raise ScenarioError(f"{ctx.file}: {ctx.where}: {table!r}; allowed: a table")
    kind = table.get("kind")
    if kind not in EXPECTATIONS:
        raise ScenarioError(f"{ctx.file}: {ctx.where}.kind: {kind!r}; allowed: "
                            f"{', '.join(sorted(EXPECTATIONS))}")
    cls = EXPECTATIONS[kind]
    check_keys(ctx.file, ctx.where, cls, table)
    return cls(table, ctx)


__all__ = ["EXPECTATIONS", "ExpectContext", "Expectation", "Verdict", "build"]
