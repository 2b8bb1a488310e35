"""At time `at` the robot holds a state matching `state` (a regex, matched whole).

    kind = "state_at"; robot = "home/1"; at = 3.0; state = "CoverGoal|Anticipate"; what"""
from __future__ import annotations

from match.scenario.checks import ROBOT, STRING, number
from match.scenario.expectations.base import WHAT, Expectation, Verdict
from match.scenario.timeline import Timeline


class StateAt(Expectation):
    kind = "state_at"
    keys = {"robot": ROBOT, "at": number(0.0), "state": STRING, **WHAT}
    required = ("robot", "at", "state")

    def setup(self) -> None:
        self.regex = self.pattern("state")

    def judge(self, tl: Timeline) -> Verdict:
        at = float(self.table["at"])
        value = tl.value_at(self.table["robot"], self.get("what", "state"), at)
        return Verdict(bool(self.regex.fullmatch(value)), at, value or "(nothing reported)")
