"""No robot falls (`robot` only, or a robot of `team`) between `from` and `until`, as the
world judges a fall (its "fall" events).

    kind = "no_fall"; robot = "home/1" (optional); team = "home" (optional)"""
from __future__ import annotations

from match.scenario.checks import ROBOT
from match.scenario.expectations.base import TEAM, WINDOW, Expectation, Verdict, event_robot
from match.scenario.timeline import Timeline


class NoFall(Expectation):
    kind = "no_fall"
    keys = {"robot": ROBOT, **TEAM, **WINDOW}

    def judge(self, tl: Timeline) -> Verdict:
        start, stop = self.window()
        robot, team = self.get("robot"), self.get("team")
        for e in tl.events:
            if e.kind != "fall" or not start - 1e-9 <= e.sim_time <= stop + 1e-9:
                continue
            who = event_robot(e) or "?"
            if (robot is None or who == robot) and (team is None or who.startswith(team + "/")):
                return Verdict(False, e.sim_time, f"{who} fell")
        return Verdict(True, None, "no fall")
