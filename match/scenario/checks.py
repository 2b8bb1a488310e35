"""Value checks of a scenario file's keys: each a (test, allowed text) pair, so one error
names the file, the key, the value and what is allowed (ScenarioError)."""
from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

Check = tuple[Callable[[Any], bool], str]


class ScenarioError(ValueError):
    """A scenario file that cannot run: names the file, the key, the value, what is allowed."""


def _num(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def number(lo: float = -math.inf, hi: float = math.inf, lo_open: bool = False) -> Check:
    def ok(v: Any) -> bool:
        return _num(v) and (lo < v if lo_open else lo <= v) and v <= hi
    lo_text = f"> {lo}" if lo_open else f">= {lo}"
    text = "a number" if lo == -math.inf and hi == math.inf else \
        (f"a number {lo_text}" if hi == math.inf else f"a number {lo_text} and <= {hi}")
    return ok, text


def integer(lo: int, hi: int) -> Check:
    return (lambda v: isinstance(v, int) and not isinstance(v, bool) and lo <= v <= hi), f"an integer {lo}..{hi}"


def choice(options: tuple[str, ...]) -> Check:
    return (lambda v: isinstance(v, str) and v in options), ", ".join(options)


def vector(n: int, what: str) -> Check:
    return (lambda v: isinstance(v, list) and len(v) == n and all(_num(x) for x in v)), what


def vectors(n: int, what: str) -> Check:
    return (lambda v: isinstance(v, list) and len(v) >= 1
            and all(isinstance(p, list) and len(p) == n and all(_num(x) for x in p) for p in v)), what


POINT = vector(2, "[x, y] in metres")
VELOCITY = vector(2, "[vx, vy] in m/s")
POSE = vector(3, "[x, y, heading] in metres and radians")
RECT = vector(4, "[x_min, y_min, x_max, y_max] in metres")
BOOL: Check = ((lambda v: isinstance(v, bool)), "true or false")
STRING: Check = ((lambda v: isinstance(v, str) and v != ""), "a non-empty string")
ROBOT: Check = ((lambda v: isinstance(v, str) and robot_name_ok(v)),
                '"home/N" or "away/N" (a robot of this scenario)')


def robot_name_ok(name: str) -> bool:
    team, _, number_text = name.partition("/")
    return team in ("home", "away") and number_text.isdigit()


def parse_robot(name: str) -> tuple[int, int]:
    team, _, number_text = name.partition("/")
    return (0 if team == "home" else 1), int(number_text)


def robot_name(team: int, number: int) -> str:
    return f"{'home' if team == 0 else 'away'}/{number}"


def check_table(file: str, where: str, table: Any, schema: Mapping[str, Check],
                required: tuple[str, ...] = (), extra: tuple[str, ...] = ()) -> dict:
    """`table` with every key known to `schema` (or listed in `extra`, checked elsewhere),
    its value allowed, and every `required` key present; ScenarioError otherwise."""
    if not isinstance(table, dict):
        raise ScenarioError(f"{file}: {where}: {table!r}; allowed: a table")
    for key, value in table.items():
        if key in extra:
            continue
        if key not in schema:
            raise ScenarioError(f"{file}: {where}.{key}: unknown key (value {value!r}); allowed keys: "
                                f"{', '.join(sorted((*schema, *extra)))}")
        ok, allowed = schema[key]
        if not ok(value):
            raise ScenarioError(f"{file}: {where}.{key}: {value!r}; allowed: {allowed}")
    for key in required:
        if key not in table:
            allowed = schema[key][1] if key in schema else "see docs/scenarios.md"
            raise ScenarioError(f"{file}: {where}.{key}: missing; allowed: {allowed}")
    return table
