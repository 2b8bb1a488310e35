"""The shape every expectation has: one small type a file, its keys declared, built from
its [[expect]] table (checked before any process starts) and judged from a Timeline."""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, ClassVar

from field.presets import FieldDims
from match.scenario.checks import ROBOT, Check, ScenarioError, check_table, choice, number, parse_robot, robot_name
from match.scenario.regions import REGIONS, region_test
from match.scenario.timeline import WHATS, Timeline
from robots.comm.team_message import ROLES


@dataclass(frozen=True)
class Verdict:
    ok: bool
    time: float | None     # s: the moment that decided (the failing one, or when it was met)
    value: str             # the value found there


@dataclass(frozen=True)
class ExpectContext:
    file: str
    where: str             # "expect[2]"
    robots: frozenset[str]  # "home/1", ... of the scenario
    duration: float        # s
    dims: FieldDims


WINDOW: dict[str, Check] = {"from": number(0.0), "until": number(0.0)}
WHAT: dict[str, Check] = {"what": choice(WHATS)}
REGION_KEYS: dict[str, Check] = {"region": choice(REGIONS),
                                 "rect": ((lambda v: isinstance(v, list) and len(v) == 4
                                           and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                   for x in v) and v[0] < v[2] and v[1] < v[3]),
                                          "[x_min, y_min, x_max, y_max] in metres, min < max")}
TEAM: dict[str, Check] = {"team": choice(("home", "away"))}
TEAM_ROLES = tuple(r for r in ROLES if r != "none")   # the roles a robot reports


class Expectation:
    kind: ClassVar[str] = ""
    keys: ClassVar[dict[str, Check]] = {}
    required: ClassVar[tuple[str, ...]] = ()

    def __init__(self, table: dict, ctx: ExpectContext) -> None:
        self.table, self.ctx = table, ctx
        for key in ("robot", "previous"):
            if key in table and table[key] not in ctx.robots:
                raise ScenarioError(f"{ctx.file}: {ctx.where}.{key}: {table[key]!r}; allowed: "
                                    f"{', '.join(sorted(ctx.robots))} (the scenario's robots)")
        for key in ("from", "until", "by", "at", "after"):
            if key in table and table[key] > ctx.duration + 1e-9:
                raise ScenarioError(f"{ctx.file}: {ctx.where}.{key}: {table[key]!r}; allowed: "
                                    f"0..{ctx.duration} (the scenario's duration)")
        # a window that ends before it starts would judge nothing and pass
        for first in ("from", "by"):
            if first in table and "until" in table and table["until"] < table[first]:
                raise ScenarioError(f"{ctx.file}: {ctx.where}.until: {table['until']!r}; allowed: "
                                    f">= {first} ({table[first]!r})")
        if "role" in table and table["role"] not in TEAM_ROLES:
            raise ScenarioError(f"{ctx.file}: {ctx.where}.role: {table['role']!r}; allowed: "
                                f"{', '.join(TEAM_ROLES)}")
        self.setup()

    # ------------------------------------------------------------------ helpers
    def setup(self) -> None:
        """Check what the keys alone cannot (combinations); build what judging needs."""

    def pattern(self, key: str) -> "re.Pattern":
        """The table's regular expression under `key`, or one ScenarioError naming it."""
        try:
            return re.compile(self.table[key])
        except re.error as exc:
            raise ScenarioError(f"{self.ctx.file}: {self.ctx.where}.{key}: {self.table[key]!r}; "
                                f"allowed: a regular expression ({exc})") from None

    def get(self, key: str, default: Any = None) -> Any:
        return self.table.get(key, default)

    def window(self) -> tuple[float, float]:
        return float(self.get("from", 0.0)), float(self.get("until", self.ctx.duration))

    def region(self):
        """The region test of `region` (+ `rect`), after checking the pair."""
        name = self.table.get("region")
        if name is None:
            raise ScenarioError(f"{self.ctx.file}: {self.ctx.where}.region: missing; allowed: "
                                f"{', '.join(REGIONS)}")
        rect = self.table.get("rect")
        if (name == "rectangle") != (rect is not None):
            raise ScenarioError(f"{self.ctx.file}: {self.ctx.where}.rect: {rect!r}; allowed: "
                                "exactly when region = \"rectangle\" ([x_min, y_min, x_max, y_max])")
        return region_test(self.ctx.dims, name, rect)

    def region_name(self) -> str:
        name = self.table.get("region", "")
        return f"rectangle {self.table['rect']}" if name == "rectangle" else name

    def team_index(self, key: str = "team") -> int | None:
        team = self.table.get(key)
        return None if team is None else (0 if team == "home" else 1)

    def judge(self, tl: Timeline) -> Verdict:  # pragma: no cover - every kind has its own
        raise NotImplementedError

    def describe(self) -> str:
        parts = [f"{k}={v}" for k, v in self.table.items() if k != "kind"]
        return f"{self.kind}({', '.join(parts)})"


def event_robot(event: Any) -> str | None:
    """The robot an event is about ("home/1"), from its team/number or data["robot"]."""
    if event.team is not None and event.number is not None:
        return robot_name(event.team, event.number)
    key = (event.data or {}).get("robot")
    if isinstance(key, str) and "/" in key:
        team, _, number_text = key.partition("/")
        if team in ("0", "1") and number_text.isdigit():
            return robot_name(int(team), int(number_text))
        if ROBOT[0](key):
            return robot_name(*parse_robot(key))
    return None


def fmt_point(p) -> str:
    return "(" + ", ".join(f"{v:.2f}" for v in p) + ")"


def held_at_checks(tl: Timeline, by: float, until: float, test, describe) -> Verdict:
    """A condition on world samples that must hold at `by` (the last sample at or before
    it) and at every sample after it up to `until`; the first one that fails decides."""
    first = tl.sample_at(by)
    if first is None:
        return Verdict(False, by, "no world state recorded")
    checks = [first] + [s for s in tl.window(by, until) if s.t > first.t]
    for s in checks:
        ok, value = test(s)
        if not ok:
            return Verdict(False, s.t, describe(value))
    return Verdict(True, first.t, describe(test(first)[1]))


def check_keys(file: str, where: str, cls: type, table: dict) -> None:
    check_table(file, where, table, {"kind": ((lambda v: True), ""), **cls.keys}, cls.required)
