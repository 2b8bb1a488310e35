"""The role passes to `robot` within `within` s after `after` s (from `previous`, when
given: it held the role at `after`).

    kind = "handoff_within"; robot = "home/3"; previous = "home/2"; role = "striker"
    after = 2.0; within = 4.0"""
from __future__ import annotations

from match.scenario.checks import ROBOT, STRING, number
from match.scenario.expectations.base import Expectation, Verdict
from match.scenario.timeline import Timeline


class HandoffWithin(Expectation):
    kind = "handoff_within"
    keys = {"robot": ROBOT, "previous": ROBOT, "role": STRING, "after": number(0.0),
            "within": number(0.0, lo_open=True)}
    required = ("robot", "within")

    def judge(self, tl: Timeline) -> Verdict:
        role = self.get("role", "striker")
        after, within = float(self.get("after", 0.0)), float(self.table["within"])
        previous = self.get("previous")
        if previous is not None:
            held = tl.value_at(previous, "role", after)
            if held != role:
                return Verdict(False, after, f"{previous} held {held or 'nothing'}, not {role}, at {after} s")
        taker = self.table["robot"]
        for t, name in tl.sequence(taker, "role", after, after + within):
            if name == role:
                return Verdict(True, t, f"{taker} {role} at {t:.2f} s")
        return Verdict(False, after + within, f"{taker} held {tl.value_at(taker, 'role', after + within) or 'nothing'}")
