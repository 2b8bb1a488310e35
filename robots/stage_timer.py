"""Thread CPU time per stage of a robot's tick, timed where the stages are called
(robots/runtime.py, robots/sensing/pipeline.py): where a tick goes, measured in the process
that runs it (`[robots] stage_times`, `spl-match robot --stage-times`, `python -m match.bench
stack`). Thread CPU time, so other work on the machine inflates it less than wall time would.

A stage's owner keeps `timer: StageTimer | None`; None (stage times off) costs one test of
None per stage and no clock read:

    t = timer.start() if timer is not None else 0.0
    ball = self.ball_filter.step(...)
    if timer is not None:
        timer.stop("ball_filter", t)
"""
from __future__ import annotations

import collections
import time


class StageTimer:
    """Thread CPU seconds and calls per stage label."""

    __slots__ = ("seconds", "calls")

    def __init__(self) -> None:
        self.seconds: collections.Counter = collections.Counter()
        self.calls: collections.Counter = collections.Counter()

    @staticmethod
    def start() -> float:
        """The thread CPU time now: the token `stop` takes."""
        return time.thread_time()

    def stop(self, label: str, started: float) -> None:
        """One call of `label`, from `started` (a `start()` token) to now."""
        self.seconds[label] += time.thread_time() - started
        self.calls[label] += 1

    def table(self, ticks: int) -> dict:
        """Per label: ms per tick (over `ticks`), ms per call and calls, costliest first."""
        ticks = max(1, ticks)
        return {label: {"ms_per_tick": round(1000.0 * self.seconds[label] / ticks, 4),
                        "ms_per_call": round(1000.0 * self.seconds[label] / max(1, self.calls[label]), 4),
                        "calls": self.calls[label]}
                for label in sorted(self.seconds, key=lambda k: -self.seconds[k])}
