"""Detects malfunctioning FSRs so that the centre of pressure and the support foot ignore
them. A healthy FSR is never perfectly constant (it has noise) and stays in its range.

FsrFaultDetector judges each sensor (the body state runs it; the motion engine zeroes the
sensors it flags). Flagged (and latched) when, over a window:
- out of range: reads below -1 N or above 1.5x its 25 N range, or not a number;
- stuck (or dead, stuck at 0): reads exactly the same value for 3 s while the same foot's
  other FSRs change (a lifted foot, where all four rest, is not evidence);
- erratic: jumps between ticks far more than the foot's other FSRs do.

FootLoadCheck judges each foot as a whole, tick by tick, for the walk's support switch
(seed 4.6.4 left the malfunctioning-FSR case unsolved): a foot is not trusted while a
reading is out of the same range, while none of its four FSRs has changed for a second
of walking (what the per-sensor test cannot see: it needs a sibling that moves), or while
it reads nothing although the other foot reads far less than the robot's weight (the load
must go somewhere).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from operator import add, sub

from field.units import GRAVITY
from robots.nao.kinematics import FSR_MAX_FORCE, ROBOT_MASS

FSR_NAMES = ("LFsrFL", "LFsrFR", "LFsrRL", "LFsrRR", "RFsrFL", "RFsrFR", "RFsrRL", "RFsrRR")


@dataclass(frozen=True)
class FsrFaultParams:
    window: int = 100                 # ticks (1 s at 100 Hz)
    min_force: float = -1.0           # N
    max_force: float = 1.5 * FSR_MAX_FORCE
    siblings_moving_span: float = 0.2  # N: the other FSRs of the foot changed this much
    stuck_persist: int = 200          # ticks the stuck condition must hold (window + 2 s):
                                      # a healthy corner can rest at 0 for a moment
    erratic_ratio: float = 8.0        # mean |jump| over the siblings' mean |jump|
    erratic_min_jump: float = 2.0     # N, mean |jump| needed before calling a sensor erratic


class FsrFaultDetector:
    def __init__(self, params: FsrFaultParams = FsrFaultParams()) -> None:
        self.params = params
        # The last `window` readings, as a ring of rows (Python lists: a row a tick costs
        # less than a numpy row write); only the rare stuck test reads them.
        self._rows = [[0.0] * 8 for _ in range(params.window)]
        self._next = 0
        self._count = 0
        self.faulty = [False] * 8
        self._stuck_for = [0] * 8
        # Running statistics of the window, O(1) a tick: this runs at 100 Hz in every robot,
        # where a pass over the whole window would cost tens of us. |jump| of the window's window-1 steps, as a
        # ring and its sum (re-summed exactly once a window against rounding drift); the
        # number of unchanged steps in a row (span 0 <=> the whole window unchanged).
        self._jumps = [[0.0] * 8 for _ in range(params.window - 1)]
        self._jump_next = 0
        self._jump_sum = [0.0] * 8
        self._unchanged = [0] * 8
        self._last: list[float] | None = None

    def step(self, fsr_left, fsr_right) -> tuple[bool, ...]:
        p = self.params
        v = [*map(float, fsr_left), *map(float, fsr_right)]
        # All eight finite and in range (a NaN or an infinity makes the sum non-finite):
        # the usual tick, where the loop below would change nothing.
        if not (p.min_force <= min(v) and max(v) <= p.max_force and math.isfinite(sum(v))):
            for i, x in enumerate(v):
                if not math.isfinite(x) or x < p.min_force or x > p.max_force:
                    self.faulty[i] = True
                    if not math.isfinite(x):
                        v[i] = 0.0
        w, i0 = p.window, self._next
        self._rows[i0] = v
        self._next = (i0 + 1) % w
        self._count = min(self._count + 1, w)
        self._track_jumps(v)
        if self._count < w:
            return tuple(self.faulty)
        # The usual tick: nothing constant and nothing jumping, so nothing is flagged and
        # only the stuck counters reset (as the loop below would do). (max of the sums /
        # (w - 1) is the max of the mean jumps: dividing by a constant keeps the order.)
        quiet = max(self._unchanged) < w - 1 and max(self._jump_sum) / (w - 1) <= p.erratic_min_jump
        if quiet and not any(self.faulty):
            # ... and with every FSR healthy each has siblings: the loop below would only
            # reset every stuck counter.
            self._stuck_for = [0] * 8
            return tuple(self.faulty)
        jump = [s / (w - 1) for s in self._jump_sum]
        constant = [u >= w - 1 for u in self._unchanged]
        span = None
        if not quiet:   # rare: the window's spans, for the stuck test
            span = [max(col) - min(col) for col in zip(*self._rows)]
        for foot in (0, 4):
            for i in range(foot, foot + 4):
                others = [j for j in range(foot, foot + 4) if j != i and not self.faulty[j]]
                if not others:
                    continue
                if quiet:
                    self._stuck_for[i] = 0
                    continue
                if constant[i] and max(span[j] for j in others) > p.siblings_moving_span:
                    self._stuck_for[i] += 1
                    if self._stuck_for[i] >= p.stuck_persist:
                        self.faulty[i] = True
                else:
                    self._stuck_for[i] = 0
                sib_jump = sum(jump[j] for j in others) / len(others)
                if jump[i] > p.erratic_min_jump and jump[i] > p.erratic_ratio * max(sib_jump, 1e-3):
                    self.faulty[i] = True
        return tuple(self.faulty)

    def _track_jumps(self, v: list[float]) -> None:
        last, self._last = self._last, v
        if last is None:
            return
        # element-wise over the eight FSRs with map (the loops run in C, every tick):
        # d = |v - last|
        d = list(map(abs, map(sub, v, last)))
        k = self._jump_next
        old = self._jumps[k]
        self._jumps[k] = d
        self._jump_next = (k + 1) % len(self._jumps)
        if self._jump_next == 0:
            # the exact re-sum, row after row in ring order (as numpy's axis-0 sum)
            total = [0.0] * 8
            for row in self._jumps:
                total = list(map(add, total, row))
            self._jump_sum = total
        else:
            # (sum + new) - old
            self._jump_sum = list(map(sub, map(add, self._jump_sum, d), old))
        self._unchanged = [u + 1 if a == 0.0 else 0 for u, a in zip(self._unchanged, d)]


@dataclass(frozen=True)
class FootLoadParams:
    min_force: float = FsrFaultParams.min_force   # N: the per-sensor detector's range
    max_force: float = FsrFaultParams.max_force
    stuck_time: float = 1.0           # s of walking with no FSR of the foot changing
    stuck_change: float = 1e-6        # N: a smaller change of every FSR counts as none
    empty_fraction: float = 0.05      # of the robot's weight: a foot reading less carries nothing
    other_fraction: float = 0.7       # ... and, the other foot reading less, the load is missing
    missing_time: float = 0.3         # s the load may be missing before the foot is distrusted
    robot_mass: float = ROBOT_MASS    # kg


class FootLoadCheck:
    """Whether each foot's FSRs can be trusted this tick (`ok`: left, right)."""

    def __init__(self, params: FootLoadParams = FootLoadParams()) -> None:
        self.params = params
        self._last = [None, None]
        self._unchanged = [0.0, 0.0]
        self._missing = [0.0, 0.0]
        self.ok = [True, True]

    def step(self, fsr_left, fsr_right, walking: bool, dt: float) -> tuple[bool, bool]:
        p = self.params
        weight = p.robot_mass * GRAVITY
        totals = (sum(fsr_left), sum(fsr_right))
        for i, fsr in enumerate((fsr_left, fsr_right)):
            bad_range = False
            for f in fsr:
                if not (p.min_force <= f <= p.max_force) or f != f:
                    bad_range = True
                    break
            last = self._last[i]
            if last is not None and walking and _max_abs_change(fsr, last) < p.stuck_change:
                self._unchanged[i] += dt
            else:
                self._unchanged[i] = 0.0
            self._last[i] = tuple(fsr)
            other = totals[1 - i]
            if totals[i] < p.empty_fraction * weight and other < p.other_fraction * weight:
                self._missing[i] += dt
            else:
                self._missing[i] = 0.0
            self.ok[i] = not bad_range and self._unchanged[i] < p.stuck_time and self._missing[i] < p.missing_time
        return self.ok[0], self.ok[1]


def _max_abs_change(now, last) -> float:
    """max |now[i] - last[i]| (the same max() of the same floats, without a generator)."""
    return max(map(abs, map(sub, now, last)))
