"""The field player's debug values (Decision.values), built when first read.

    FieldValues((finite_ttb, claims, alloc, claimants, strike, guard_known, extra_error))

The behaviour decides at 100/3 Hz; the debug stream reads the values at 10 Hz
(match/robot_process.py debug_message: `dict(decision.values)`), and most calls' values are
never read. On a robot every call runs with cold caches (the other processes evict them),
so the rounding, the texts and the dict cost several us a call: this Mapping keeps the
call's inputs (each immutable or made fresh by that call) and builds the dict the first
time anyone reads it. It reads like the dict (`[]`, `get`, `in`, `dict(...)`, `==` with a
dict) and pickles as the dict.
"""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import msgspec

from behaviours.team.decimal_round import format_places, round_places


def xy_text(points) -> str:
    """Points as "x,y x,y" with 2 decimals (the debug values), as "%.2f,%.2f" gives them."""
    return " ".join([format_places(pt[0], 2) + "," + format_places(pt[1], 2) for pt in points])


def claimants_text(claimants) -> str:
    """The claiming teammates as "number:time_to_ball" (2 decimals, as "%d:%.2f" gives
    them), space-separated."""
    if not claimants:
        return ""
    return " ".join([str(m.number) + ":" + format_places(m.time_to_ball, 2) for m in claimants])


class FieldValues(msgspec.Struct, eq=False):
    """One call's debug values: FieldValues((finite_ttb, claims, alloc, claimants, strike,
    guard_known, extra_error)). `alloc`: the Allocation (None outside PLAYING);
    `claimants`: the teammates claiming (MateViews); `strike`: None, or (skill sub-state,
    shot key, carrying, opponents team frame) on a strike; `guard_known`: the known robots when the
    collision guard changed the walk, else None; `extra_error`: the latest teammate extra
    error or "". A Struct (its constructor is C: no Python __init__ entered on each call),
    registered as a Mapping."""
    inputs: tuple
    built: dict | None = None

    def _built(self) -> dict[str, Any]:
        values = self.built
        if values is None:
            values = self.built = _build(*self.inputs)
        return values

    def __getitem__(self, key: str) -> Any:
        return self._built()[key]

    def __iter__(self):
        return iter(self._built())

    def __len__(self) -> int:
        return len(self._built())

    def __contains__(self, key: object) -> bool:
        return key in self._built()

    def keys(self):
        return self._built().keys()

    def items(self):
        return self._built().items()

    def values(self):
        return self._built().values()

    def get(self, key: str, default: Any = None) -> Any:
        return self._built().get(key, default)

    def __eq__(self, other: object) -> bool:
        if isinstance(other, FieldValues):
            other = other._built()
        return self._built() == other if isinstance(other, Mapping) else NotImplemented

    def __ne__(self, other: object) -> bool:
        equal = self.__eq__(other)
        return equal if equal is NotImplemented else not equal

    __hash__ = None

    def __repr__(self) -> str:
        return repr(self._built())

    def __reduce__(self):
        return (dict, (self._built(),))


Mapping.register(FieldValues)


def _build(finite_ttb: float, claims: bool, alloc, claimants, strike, guard_known,
           extra_error: str) -> dict[str, Any]:
    if alloc is None:
        values = {"time_to_ball": round_places(finite_ttb, 3), "claims": claims}
    else:
        striker, best, yielded_to = alloc.striker, alloc.best, alloc.yielded_to
        values = {"time_to_ball": round_places(finite_ttb, 3), "claims": claims,
                  "striker": striker if striker is not None else 0,
                  "best": best if best is not None else 0,
                  "yielded_to": yielded_to if yielded_to is not None else 0,
                  "reason": alloc.reason, "claim_held": round_places(alloc.claim_held, 2),
                  "claimants": claimants_text(claimants)}
    if strike is not None:
        values["skill"], values["shot"], values["carry"], opponents = strike
        values["opponents"] = xy_text(opponents)
    if guard_known is not None:                   # the collision guard changed the walk
        values["guard"] = xy_text(guard_known)
    if extra_error:
        values["extra_error"] = extra_error
    return values
