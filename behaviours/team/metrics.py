"""Team-play metrics from a recording's robot debug stream (roles over time), per team:

- the share of PLAYING time with no striker and with two or more;
- the handoffs: the one striker changes from a robot to another (a stretch with none or
  two between them is part of the same handoff), each with its time;
- the delay from the best robot changing (the lowest time to ball among the team's field
  players, when the samples carry it) to that robot striking; a best robot that stops being
  best before it strikes is counted as missed, not as a delay.

A pure function over samples (sim_time, team, number, role, state[, time_to_ball]) and the
PLAYING intervals; the match summary calls it with the robots' debug records. Time is
walked on a grid of `resolution` s: a robot's role is its latest sample's, for at most
`sample_timeout` s (a robot that stops publishing has no role after that).
"""
from __future__ import annotations

import bisect
import math
from collections.abc import Iterable, Sequence

import msgspec

STRIKER = "striker"
INACTIVE_STATES = ("penalized", "fallen")   # not a candidate for the best robot


class RoleSample(msgspec.Struct, frozen=True, array_like=True):
    sim_time: float
    team: int
    number: int
    role: str
    state: str = ""
    time_to_ball: float | None = None


class Handoff(msgspec.Struct, frozen=True):
    sim_time: float
    team: int
    from_number: int
    to_number: int


class TeamPlayMetrics(msgspec.Struct, frozen=True):
    team: int
    playing_time_s: float
    no_striker_share: float
    multi_striker_share: float
    handoffs: int
    handoff_events: list[Handoff]
    best_changes: int                  # the best robot changed (with time to ball in the samples)
    best_to_striker_delays_s: list[float]
    best_missed: int                   # best changes after which it never struck while best
    best_to_striker_median_s: float | None = None
    best_to_striker_mean_s: float | None = None
    best_to_striker_max_s: float | None = None


def team_play_metrics(samples: Iterable[Sequence | RoleSample], playing: Sequence[tuple[float, float]],
                      resolution: float = 0.1, sample_timeout: float = 1.0,
                      best_min_duration: float = 0.5) -> dict[int, TeamPlayMetrics]:
    """Per team index, its metrics. `playing`: (start, end) s of PLAYING (the game's, both
    teams). `best_min_duration`: a best robot that stays best for less is noise, not a change."""
    if resolution <= 0.0:
        raise ValueError(f"resolution: {resolution!r}; allowed: > 0 s")
    by_robot: dict[tuple[int, int], list[RoleSample]] = {}
    for s in samples:
        r = s if isinstance(s, RoleSample) else RoleSample(*s)
        by_robot.setdefault((r.team, r.number), []).append(r)
    for rows in by_robot.values():
        rows.sort(key=lambda r: r.sim_time)
    teams = sorted({team for team, _ in by_robot})
    grid = [t for a, b in playing for t in _frange(a, b, resolution)]
    return {team: _team(team, {n: rows for (tm, n), rows in by_robot.items() if tm == team}, grid,
                        resolution, sample_timeout, best_min_duration) for team in teams}


def _frange(a: float, b: float, step: float) -> list[float]:
    n = int(math.floor((b - a) / step + 1e-9))
    return [a + (k + 0.5) * step for k in range(n)]


def _team(team: int, robots: dict[int, list[RoleSample]], grid: list[float], dt: float,
          timeout: float, best_min: float) -> TeamPlayMetrics:
    times = {n: [r.sim_time for r in rows] for n, rows in robots.items()}
    none = multi = 0
    handoffs: list[Handoff] = []
    current = None
    strikers_at: list[set[int]] = []
    best_at: list[int | None] = []
    for t in grid:
        strikers: set[int] = set()
        best, best_key = None, None
        for n, rows in robots.items():
            i = bisect.bisect_right(times[n], t) - 1
            if i < 0 or t - rows[i].sim_time > timeout:
                continue
            r = rows[i]
            if r.role == STRIKER:
                strikers.add(n)
            if r.time_to_ball is not None and r.state not in INACTIVE_STATES and r.role != "goalie" \
                    and math.isfinite(r.time_to_ball):
                key = (r.time_to_ball, n)
                if best_key is None or key < best_key:
                    best, best_key = n, key
        none += not strikers
        multi += len(strikers) >= 2
        if len(strikers) == 1:
            (only,) = strikers
            if current is not None and only != current:
                handoffs.append(Handoff(round(t, 3), team, current, only))
            current = only
        strikers_at.append(strikers)
        best_at.append(best)
    delays, missed, changes = _best_delays(grid, strikers_at, best_at, dt, best_min)
    total = len(grid)
    dsorted = sorted(delays)
    return TeamPlayMetrics(
        team=team, playing_time_s=total * dt, no_striker_share=none / total if total else 0.0,
        multi_striker_share=multi / total if total else 0.0, handoffs=len(handoffs), handoff_events=handoffs,
        best_changes=changes, best_to_striker_delays_s=delays, best_missed=missed,
        best_to_striker_median_s=dsorted[len(dsorted) // 2] if dsorted else None,
        best_to_striker_mean_s=sum(delays) / len(delays) if delays else None,
        best_to_striker_max_s=dsorted[-1] if dsorted else None)


def _best_delays(grid, strikers_at, best_at, dt, best_min):
    """Runs of the same best robot lasting at least `best_min`: from the run's start, the
    delay to the first grid point in the run where that robot strikes."""
    delays: list[float] = []
    missed = changes = 0
    previous = None
    k, n = 0, len(grid)
    while k < n:
        b = best_at[k]
        j = k
        while j + 1 < n and best_at[j + 1] == b and grid[j + 1] - grid[j] < 1.5 * dt:
            j += 1
        if b is not None and (grid[j] - grid[k] + dt) >= best_min and b != previous:
            if previous is not None:
                changes += 1
                hit = next((i for i in range(k, j + 1) if b in strikers_at[i]), None)
                if hit is None:
                    missed += 1
                else:
                    delays.append(round(grid[hit] - grid[k], 6))
            previous = b
        k = j + 1
    return delays, missed, changes
