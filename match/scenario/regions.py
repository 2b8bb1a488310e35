"""Regions of the pitch an expectation names, in the scenario's frame (the `frame` team's
team frame: own goal at -x). Geometry from field/zones.py."""
from __future__ import annotations

from collections.abc import Callable

from field import zones
from field.presets import FieldDims

REGIONS = ("own_goal_area", "own_penalty_area", "own_half", "own_goal",
           "opponent_goal_area", "opponent_penalty_area", "opponent_half", "field", "rectangle")

Point = tuple[float, float]


def region_test(dims: FieldDims, name: str, rect: list[float] | None = None) -> Callable[[Point], bool]:
    """Whether a point (scenario frame) is in the region `name` (`rect` for "rectangle":
    x_min, y_min, x_max, y_max)."""
    def flip(p: Point) -> Point:
        return (-p[0], -p[1])

    if name == "own_goal_area":
        return lambda p: zones.in_own_goal_area(dims, p)
    if name == "own_penalty_area":
        return lambda p: zones.in_own_penalty_area(dims, p)
    if name == "own_half":
        return lambda p: zones.in_own_half(dims, p)
    if name == "own_goal":   # behind the own goal line, between the posts (in the net)
        return lambda p: p[0] < -dims.half_length and abs(p[1]) < dims.goal_inner_width / 2.0
    if name == "opponent_goal_area":
        return lambda p: zones.in_own_goal_area(dims, flip(p))
    if name == "opponent_penalty_area":
        return lambda p: zones.in_opponent_penalty_area(dims, p)
    if name == "opponent_half":
        return lambda p: zones.in_own_half(dims, flip(p))
    if name == "field":
        return lambda p: zones.in_field(dims, p)
    if name == "rectangle":
        x0, y0, x1, y1 = rect  # type: ignore[misc]
        return lambda p: x0 <= p[0] <= x1 and y0 <= p[1] <= y1
    raise ValueError(f"region: {name!r}; allowed: {', '.join(REGIONS)}")
