"""The share of time (0..1) a robot's head action is `action`, between `from` and
`until`, lies in [min, max].

    kind = "head_action_share"; robot = "home/1"; action = "track_ball"; min = 0.6"""
from __future__ import annotations

from match.scenario.checks import ROBOT, STRING, number
from match.scenario.expectations.base import WINDOW, Expectation, Verdict
from match.scenario.timeline import Timeline


class HeadActionShare(Expectation):
    kind = "head_action_share"
    keys = {"robot": ROBOT, "action": STRING, "min": number(0.0, 1.0), "max": number(0.0, 1.0), **WINDOW}
    required = ("robot", "action")

    def judge(self, tl: Timeline) -> Verdict:
        start, stop = self.window()
        action = self.table["action"]
        lo, hi = float(self.get("min", 0.0)), float(self.get("max", 1.0))
        seq = tl.sequence(self.table["robot"], "head_action", start, stop)
        if stop <= start or not seq:
            return Verdict(False, start, "no head action reported")
        held = 0.0
        for i, (t, name) in enumerate(seq):
            end = seq[i + 1][0] if i + 1 < len(seq) else stop
            if name == action:
                held += max(0.0, end - t)
        share = held / (stop - start)
        return Verdict(lo - 1e-9 <= share <= hi + 1e-9, stop,
                       f"{action} {share:.2f} of {start:g}..{stop:g} s (allowed {lo}..{hi})")
