"""A sweep file: a base match config, axes to vary and team variants to compare, expanded
into every match to play and validated all at once.

    [sweep]
    name = "loss"                    # 1-40 of A-Z a-z 0-9 _ -
    base = "examples/match.toml"     # any `spl-match run` config; relative: to the current
                                     # folder, else to the sweep file's folder
    repeats = 10                     # matches per cell
    seed = 1                         # the sweep's seed: match seed = hash(seed, cell, repeat)
    cpus_per_match = 2               # optional: what a Ray task declares; local --jobs default
    [axes]                           # "section.key" or deeper -> the values to try
    "wifi.packet_loss" = [0.0, 0.3]
    [variants.home]                  # optional: named team configs, keys of one team
    seed_goalie = { "robots.behaviour" = "runswift2012" }

A cell is one combination of axis values and variants (their cartesian product); each cell
is played `repeats` times. A variant's keys apply to its team only and are mapped to the
team-level keys of the match config (see `team_key`). Every match's raw TOML dict is
resolved by `match.config.resolve` before anything runs, so a bad key is one error.
"""
from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
import os
import re
from dataclasses import dataclass, field
from typing import Any

from match.config import MatchConfigError, load_toml, resolve

SWEEP_KEYS = ("name", "base", "repeats", "seed", "cpus_per_match")
SIDES = ("home", "away")
SIDE_INDEX = {"home": 0, "away": 1}
NAME = re.compile(r"^[A-Za-z0-9_-]{1,40}$")
MAX_REPEATS = 100_000
NO_VARIANT = ""
# Where a team's own behaviour and its parameters live in the match config: the table
# teams.SIDE.behaviour holds the name (`name`) beside the parameter sections, so
# robots.behaviour of a variant becomes teams.SIDE.behaviour.name and
# behaviour.SECTION.KEY becomes teams.SIDE.behaviour.SECTION.KEY.
TEAM_BEHAVIOUR_NAME = "behaviour.name"
TEAM_BEHAVIOUR_PARAMS = "behaviour"


class SweepConfigError(ValueError):
    """A bad sweep file: names the key, the value and what is allowed."""


@dataclass(frozen=True)
class Cell:
    index: int
    values: dict[str, Any]              # axis key -> value
    variants: dict[str, str]            # side -> variant name ("" none)
    raw: dict                           # the base config with the cell's keys set

    @property
    def key(self) -> str:
        """Canonical identity (stable under reordering of the file's axes)."""
        return json.dumps({"axes": self.values, "variants": self.variants}, sort_keys=True)

    @property
    def label(self) -> str:
        parts = [f"{k}={v}" for k, v in self.values.items()]
        parts += [f"{side}={name}" for side, name in self.variants.items() if name]
        return ", ".join(parts) or "base"


@dataclass(frozen=True)
class MatchJob:
    sweep: str
    cell: Cell
    repeat: int
    seed: int

    @property
    def match_id(self) -> str:
        return f"{self.sweep}-c{self.cell.index:03d}-r{self.repeat:03d}"

    def raw_config(self) -> dict:
        """The match's raw config: the cell's with its seed and id set."""
        raw = copy.deepcopy(self.cell.raw)
        raw.setdefault("match", {})
        raw["match"]["seed"] = self.seed
        raw["match"]["id"] = self.match_id
        return raw


@dataclass(frozen=True)
class SweepSpec:
    name: str
    path: str
    base: str
    repeats: int
    seed: int
    cpus_per_match: int
    axes: dict[str, list]
    variants: dict[str, dict[str, dict[str, Any]]]
    cells: list[Cell] = field(default_factory=list)
    players: int = 0

    def jobs(self) -> list[MatchJob]:
        return [MatchJob(self.name, cell, r, match_seed(self.seed, cell.key, r))
                for cell in self.cells for r in range(self.repeats)]

    def identity(self) -> dict:
        """What a results folder must match to be resumed: the repeats may grow between
        sittings (a match's seed does not depend on them)."""
        return {"name": self.name, "seed": self.seed, "cells": [c.key for c in self.cells]}


def match_seed(sweep_seed: int, cell_key: str, repeat: int) -> int:
    """A stable 63-bit seed of (sweep seed, cell, repeat): sha256, not Python's hash()
    (salted per process)."""
    digest = hashlib.sha256(f"{sweep_seed}\x1f{cell_key}\x1f{repeat}".encode()).digest()
    return int.from_bytes(digest[:8], "big") & (2**63 - 1)


def team_key(side: str, dotted: str) -> str:
    """A variant's key for one team, as a key of the match config:
    robots.behaviour -> teams.SIDE.behaviour.name; behaviour.SECTION.KEY ->
    teams.SIDE.behaviour.SECTION.KEY; wifi.KEY -> wifi.team.N.KEY (N 0 home, 1 away);
    teams.SIDE.KEY stays."""
    parts = dotted.split(".")
    if dotted == "robots.behaviour":
        return f"teams.{side}.{TEAM_BEHAVIOUR_NAME}"
    if parts[0] == "behaviour" and len(parts) >= 3:
        return f"teams.{side}.{TEAM_BEHAVIOUR_PARAMS}.{'.'.join(parts[1:])}"
    if parts[0] == "wifi" and len(parts) == 2 and parts[1] != "budget":
        return f"wifi.team.{SIDE_INDEX[side]}.{parts[1]}"
    if parts[:2] == ["teams", side] and len(parts) >= 3:
        return dotted
    raise SweepConfigError(
        f"variants.{side}: key {dotted!r} is not a key of one team; allowed: robots.behaviour, "
        f"behaviour.SECTION.KEY, wifi.KEY (but budget), teams.{side}.KEY")


def set_dotted(raw: dict, dotted: str, value: Any, where: str) -> None:
    parts = dotted.split(".")
    if len(parts) < 2 or any(not p for p in parts):
        raise SweepConfigError(f"{where}: key {dotted!r}; allowed: \"section.key\" or deeper")
    table = raw
    for i, part in enumerate(parts[:-1]):
        sub = table.setdefault(part, {})
        if not isinstance(sub, dict):
            raise SweepConfigError(f"{where}: key {dotted!r}: {'.'.join(parts[:i + 1])} is already "
                                   f"{sub!r}; allowed: a key under a table")
        table = sub
    table[parts[-1]] = value


def _int_key(table: dict, key: str, low: int, high: int, default: int | None = None) -> int:
    value = table.get(key, default)
    if value is None:
        raise SweepConfigError(f"sweep.{key}: missing; allowed: integer {low}..{high}")
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise SweepConfigError(f"sweep.{key}: {value!r}; allowed: integer {low}..{high}")
    return value


def _axis_values(key: str, values: Any) -> list:
    if not isinstance(values, list) or not values:
        raise SweepConfigError(f"axes.{key!r}: {values!r}; allowed: a non-empty array of values")
    for v in values:
        if isinstance(v, (dict, list)):
            raise SweepConfigError(f"axes.{key!r}: {v!r}; allowed: numbers, strings or booleans")
        if isinstance(v, float) and not math.isfinite(v):
            raise SweepConfigError(f"axes.{key!r}: {v!r}; allowed: finite numbers")
    if len({json.dumps(v) for v in values}) != len(values):
        raise SweepConfigError(f"axes.{key!r}: {values!r}; allowed: distinct values")
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values) and \
            any(isinstance(v, float) for v in values):
        values = [float(v) for v in values]   # one column type: 0 and 0.3 are both floats
    return values


def _base_path(base: Any, sweep_path: str) -> str:
    if not isinstance(base, str) or not base:
        raise SweepConfigError(f"sweep.base: {base!r}; allowed: the path of a match config TOML")
    if os.path.isabs(base) or os.path.exists(base):
        return base
    beside = os.path.join(os.path.dirname(os.path.abspath(sweep_path)), base)
    if os.path.exists(beside):
        return beside
    raise SweepConfigError(f"sweep.base: {base!r}: no such file (looked in the current folder "
                           f"and beside {sweep_path})")


def _variants(raw: Any) -> dict[str, dict[str, dict[str, Any]]]:
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise SweepConfigError(f"variants: {raw!r}; allowed: tables [variants.home], [variants.away]")
    out: dict[str, dict[str, dict[str, Any]]] = {}
    for side, table in raw.items():
        if side not in SIDES:
            raise SweepConfigError(f"variants.{side}: unknown team; allowed: home, away")
        if not isinstance(table, dict) or not table:
            raise SweepConfigError(f"variants.{side}: {table!r}; allowed: a table of named variants")
        out[side] = {}
        for name, keys in table.items():
            if not NAME.match(name):
                raise SweepConfigError(f"variants.{side}.{name}: bad name; allowed: 1-40 of A-Z a-z 0-9 _ -")
            if not isinstance(keys, dict):
                raise SweepConfigError(f"variants.{side}.{name}: {keys!r}; allowed: an inline table "
                                       "of \"section.key\" = value")
            mapped = {}
            for dotted, value in keys.items():
                mapped[team_key(side, dotted)] = value
            out[side][name] = mapped
    return out


def parse(data: dict, path: str = "<sweep>") -> SweepSpec:
    """The validated sweep of the TOML tables `data`: every cell's match config resolved."""
    for section in data:
        if section not in ("sweep", "axes", "variants"):
            raise SweepConfigError(f"{section}: unknown section; allowed: sweep, axes, variants")
    table = data.get("sweep")
    if not isinstance(table, dict):
        raise SweepConfigError("sweep: missing; allowed: a [sweep] table with name, base, repeats, seed")
    for key in table:
        if key not in SWEEP_KEYS:
            raise SweepConfigError(f"sweep.{key}: unknown key; allowed keys: {', '.join(SWEEP_KEYS)}")
    name = table.get("name")
    if not isinstance(name, str) or not NAME.match(name):
        raise SweepConfigError(f"sweep.name: {name!r}; allowed: 1-40 of A-Z a-z 0-9 _ -")
    base = _base_path(table.get("base"), path)
    repeats = _int_key(table, "repeats", 1, MAX_REPEATS)
    seed = _int_key(table, "seed", 0, 2**63 - 1)
    try:
        base_raw = load_toml(base)
    except MatchConfigError as exc:
        raise SweepConfigError(f"sweep.base: {exc}") from None
    axes_raw = data.get("axes", {})
    if not isinstance(axes_raw, dict):
        raise SweepConfigError(f"axes: {axes_raw!r}; allowed: a table of \"section.key\" = [values]")
    axes = {}
    for key, values in axes_raw.items():
        if isinstance(values, dict):   # an unquoted dotted key became nested tables
            raise SweepConfigError(f"axes.{key}: a table; allowed: quoted keys, \"{key}.KEY\" = [values]")
        axes[key] = _axis_values(key, values)
    variants = _variants(data.get("variants"))

    side_choices = [list(variants[s]) if s in variants else [NO_VARIANT] for s in SIDES]
    cells: list[Cell] = []
    players = 0
    for combo in itertools.product(*axes.values(), *side_choices):
        values = dict(zip(axes, combo[:len(axes)]))
        chosen = dict(zip(SIDES, combo[len(axes):]))
        raw = copy.deepcopy(base_raw)
        for key, value in values.items():
            set_dotted(raw, key, value, f"axes.{key!r}")
        for side, vname in chosen.items():
            for key, value in (variants[side][vname].items() if vname else ()):
                set_dotted(raw, key, value, f"variants.{side}.{vname}")
        cell = Cell(len(cells), values, {s: v for s, v in chosen.items() if s in variants}, raw)
        probe = MatchJob(name, cell, 0, match_seed(seed, cell.key, 0)).raw_config()
        try:
            conf = resolve(probe)
        except MatchConfigError as exc:
            raise SweepConfigError(f"cell {cell.index} ({cell.label}): {exc}") from None
        if conf.view or conf.remote:
            raise SweepConfigError(f"cell {cell.index}: output.view / robots.remote: "
                                   "allowed: off in a sweep (every match runs unattended here)")
        players = max(players, conf.players)
        cells.append(cell)
    default_cpus = 1 if players <= 1 else 2
    cpus = _int_key(table, "cpus_per_match", 1, 1024, default=default_cpus)
    return SweepSpec(name=name, path=path, base=base, repeats=repeats, seed=seed,
                     cpus_per_match=cpus, axes=axes, variants=variants, cells=cells,
                     players=players)


def load(path: str) -> SweepSpec:
    try:
        data = load_toml(path)
    except MatchConfigError as exc:
        raise SweepConfigError(str(exc).replace("config:", "sweep file:", 1)) from None
    return parse(data, path)
