"""The behaviour registry: `[robots] behaviour = "NAME"` (or per team) picks a behaviour by
name, and `[behaviour.SECTION]` tables set its parameters.

A behaviour module registers a factory under its name (`@register("runswift2012")`) and
each parameter dataclass under its section (`register_params("goalie", GoalieParams)`).
The match config validates every key of a `[behaviour.SECTION]` table against the
dataclass's fields before any process starts; the robot process builds the behaviour from
its name and the resolved parameters.
"""
from __future__ import annotations

import dataclasses
import importlib
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from field.presets import RulePreset, preset as rule_preset

# modules whose import registers behaviours and parameter sections
BEHAVIOUR_MODULES = ("behaviours.simple", "behaviours.runswift2012", "behaviours.scripted")


class BehaviourConfigError(ValueError):
    """A behaviour name or parameter that is not allowed: names it, its value, what is."""


@dataclass(frozen=True)
class BehaviourContext:
    """What a behaviour is built from: who the robot is and its team's parameters."""
    player_number: int
    team: int = 0                     # 0 home, 1 away
    team_number: int = 1              # GameController team number
    players: int = 5                  # per team
    rules: RulePreset = field(default_factory=lambda: rule_preset("current"))
    params: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)  # section -> key -> value
    role: str = ""                    # a fixed role (scenarios); "" lets the team allocate
    script: Mapping[str, Any] = field(default_factory=dict)  # a scripted behaviour's arguments
    seed: int = 0                     # the robot's own random stream (match/robot_process.robot_seed)

    def section(self, name: str):
        """The parameter dataclass of section `name` with this team's values applied."""
        return make_params(name, self.params.get(name, {}))


_FACTORIES: dict[str, Callable[[BehaviourContext], Any]] = {}
_PARAMS: dict[str, type] = {}
_loaded = False


def register(name: str):
    def wrap(factory):
        _FACTORIES[name] = factory
        return factory
    return wrap


def register_params(section: str, cls: type) -> type:
    if not dataclasses.is_dataclass(cls):
        raise TypeError(f"{cls!r} is not a dataclass")
    _PARAMS[section] = cls
    return cls


def _load() -> None:
    global _loaded
    if not _loaded:
        _loaded = True
        for module in BEHAVIOUR_MODULES:
            importlib.import_module(module)


def names() -> tuple[str, ...]:
    _load()
    return tuple(sorted(_FACTORIES))


def param_sections() -> dict[str, type]:
    _load()
    return dict(_PARAMS)


def build(name: str, context: BehaviourContext):
    _load()
    if name not in _FACTORIES:
        raise BehaviourConfigError(f"behaviour: {name!r}; allowed: {', '.join(names())}")
    return _FACTORIES[name](context)


def check_params(where: str, section: str, table: Any) -> dict[str, Any]:
    """The table of `[behaviour.SECTION]`, every key checked against the section's
    dataclass: the key exists, the value has the default's type (an int where a float is
    expected is accepted) and is finite; BehaviourConfigError naming `where.key` otherwise."""
    sections = param_sections()
    if section not in sections:
        raise BehaviourConfigError(f"{where}: unknown section; allowed: {', '.join(sorted(sections))}")
    if not isinstance(table, Mapping):
        raise BehaviourConfigError(f"{where}: {table!r}; allowed: a table")
    fields = {f.name: f for f in dataclasses.fields(sections[section])}
    out: dict[str, Any] = {}
    for key, value in table.items():
        if key not in fields:
            raise BehaviourConfigError(f"{where}.{key}: unknown key (value {value!r}); allowed keys: "
                                       f"{', '.join(sorted(fields))}")
        default = _default(fields[key])
        out[key] = _checked(f"{where}.{key}", value, default, fields[key].metadata)
    return out


def make_params(section: str, values: Mapping[str, Any]):
    cls = param_sections()[section]
    return cls(**values)


def _default(f: dataclasses.Field) -> Any:
    if f.default is not dataclasses.MISSING:
        return f.default
    if f.default_factory is not dataclasses.MISSING:  # type: ignore[misc]
        return f.default_factory()  # type: ignore[misc]
    return None


def _checked(where: str, value: Any, default: Any, meta: Mapping[str, Any]) -> Any:
    lo, hi = meta.get("range", (-math.inf, math.inf))
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise BehaviourConfigError(f"{where}: {value!r}; allowed: true or false")
        return value
    if isinstance(default, (int, float)):
        wants_int = isinstance(default, int)
        ok = (isinstance(value, (int, float)) and not isinstance(value, bool)
              and (not wants_int or isinstance(value, int)) and math.isfinite(value) and lo <= value <= hi)
        if not ok:
            kind = "integer" if wants_int else "number"
            raise BehaviourConfigError(f"{where}: {value!r}; allowed: a finite {kind} in {lo}..{hi}")
        return value if wants_int else float(value)
    if isinstance(default, str):
        choices = meta.get("choices")
        if not isinstance(value, str) or (choices and value not in choices):
            allowed = ", ".join(choices) if choices else "a string"
            raise BehaviourConfigError(f"{where}: {value!r}; allowed: {allowed}")
        return value
    raise BehaviourConfigError(f"{where}: {value!r}; this key cannot be set from a config")
