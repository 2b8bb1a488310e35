"""The robot never holds a state matching `state` (a regex, matched whole).

    kind = "never_state"; robot = "home/1"; state = "Dive"; what, from, until"""
from __future__ import annotations

from match.scenario.checks import ROBOT, STRING
from match.scenario.expectations.base import WHAT, WINDOW, Expectation, Verdict
from match.scenario.timeline import Timeline


class NeverState(Expectation):
    kind = "never_state"
    keys = {"robot": ROBOT, "state": STRING, **WHAT, **WINDOW}
    required = ("robot", "state")

    def setup(self) -> None:
        self.regex = self.pattern("state")

    def judge(self, tl: Timeline) -> Verdict:
        start, stop = self.window()
        for t, name in tl.sequence(self.table["robot"], self.get("what", "state"), start, stop):
            if self.regex.fullmatch(name):
                return Verdict(False, t, name)
        return Verdict(True, None, "never")
