"""How many events of `event` kind (about `robot`, when given) happen between `from` and
`until`: at least `min`, at most `max`.

    kind = "event_count"; event = "penalty"; robot = "away/2"; min = 1"""
from __future__ import annotations

from match.scenario.checks import ROBOT, STRING, integer
from match.scenario.expectations.base import WINDOW, Expectation, Verdict, event_robot
from match.scenario.timeline import Timeline


class EventCount(Expectation):
    kind = "event_count"
    keys = {"event": STRING, "robot": ROBOT, "min": integer(0, 10**6), "max": integer(0, 10**6), **WINDOW}
    required = ("event",)

    def judge(self, tl: Timeline) -> Verdict:
        start, stop = self.window()
        kind, robot = self.table["event"], self.get("robot")
        lo, hi = int(self.get("min", 1)), int(self.get("max", 10**6))
        times = [e.sim_time for e in tl.events if e.kind == kind
                 and start - 1e-9 <= e.sim_time <= stop + 1e-9
                 and (robot is None or event_robot(e) == robot)]
        ok = lo <= len(times) <= hi
        when = times[hi] if len(times) > hi else stop
        value = f"{len(times)} {kind} events (allowed {lo}..{'' if hi == 10**6 else hi})"
        if not times:   # a misspelt kind reads as none: say which kinds the log holds
            seen = sorted({e.kind for e in tl.events})
            value += f"; the log's event kinds: {', '.join(seen) or 'none'}"
        return Verdict(ok, when, value)
