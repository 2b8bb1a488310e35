"""Thread CPU time per stage of a robot's tick, timed where the stages are called
(robots/runtime.py, robots/sensing/pipeline.py): where a tick goes, measured in the process
that runs it (`[robots] stage_times`, `spl-match robot --stage-times`, `python -m match.bench
stack`). Thread CPU time, so other work on the machine inflates it less than wall time would.
Besides the mean, each label keeps a histogram of its calls in bins 10 % wide (from 1 us), so
that a call's median and 90th percentile can be read, and merged over runs and robots: a
stage that is cheap on most calls and dear on a few has a mean far above its median.

A stage's owner keeps `timer: StageTimer | None`; None (stage times off) costs one test of
None per stage and no clock read:

    t = timer.start() if timer is not None else 0.0
    ball = self.ball_filter.step(...)
    if timer is not None:
        timer.stop("ball_filter", t)
"""
from __future__ import annotations

import collections
import math
import time

BIN_RATIO = 1.1          # a histogram bin's upper edge over its lower edge
BIN_FLOOR_S = 1e-6       # calls under 1 us share bin 0
_LOG_RATIO = math.log(BIN_RATIO)


def bin_of(seconds: float) -> int:
    """The histogram bin of a call that took `seconds`."""
    if seconds <= BIN_FLOOR_S:
        return 0
    return 1 + int(math.log(seconds / BIN_FLOOR_S) / _LOG_RATIO)


def bin_ms(index: int) -> float:
    """A bin's representative call time in ms: its geometric middle (bin 0: the floor)."""
    if index <= 0:
        return 1000.0 * BIN_FLOOR_S
    return 1000.0 * BIN_FLOOR_S * BIN_RATIO ** (index - 0.5)


def percentile_ms(hist: dict, q: float) -> float:
    """The q-quantile (0..1) call time in ms of a histogram {bin: calls}; 0.0 when empty.
    Bin keys may be ints or their strings (as read back from JSON)."""
    items = sorted((int(k), n) for k, n in hist.items() if n > 0)
    total = sum(n for _, n in items)
    if total == 0:
        return 0.0
    rank = q * total
    seen = 0
    for index, n in items:
        seen += n
        if seen >= rank:
            return bin_ms(index)
    return bin_ms(items[-1][0])


def merge_hist(hists) -> dict:
    """Histograms {bin: calls} summed (keys as ints)."""
    out: collections.Counter = collections.Counter()
    for hist in hists:
        for k, n in hist.items():
            out[int(k)] += n
    return dict(out)


class StageTimer:
    """Thread CPU seconds and calls per stage label."""

    __slots__ = ("seconds", "calls", "hist")

    def __init__(self) -> None:
        self.seconds: collections.Counter = collections.Counter()
        self.calls: collections.Counter = collections.Counter()
        self.hist: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)

    @staticmethod
    def start() -> float:
        """The thread CPU time now: the token `stop` takes."""
        return time.thread_time()

    def stop(self, label: str, started: float) -> None:
        """One call of `label`, from `started` (a `start()` token) to now."""
        took = time.thread_time() - started
        self.seconds[label] += took
        self.calls[label] += 1
        self.hist[label][bin_of(took)] += 1

    def table(self, ticks: int) -> dict:
        """Per label: ms per tick (over `ticks`), ms per call (the mean), the median and 90th
        percentile call, calls and the call histogram {bin: calls}, costliest first."""
        ticks = max(1, ticks)
        return {label: {"ms_per_tick": round(1000.0 * self.seconds[label] / ticks, 4),
                        "ms_per_call": round(1000.0 * self.seconds[label] / max(1, self.calls[label]), 4),
                        "ms_per_call_p50": round(percentile_ms(self.hist[label], 0.5), 4),
                        "ms_per_call_p90": round(percentile_ms(self.hist[label], 0.9), 4),
                        "calls": self.calls[label],
                        "hist": dict(sorted(self.hist[label].items()))}
                for label in sorted(self.seconds, key=lambda k: -self.seconds[k])}
