"""`team` scores at least `count` goals by `by` s.

    kind = "goal_for"; team = "home"; count = 1; by = 20.0"""
from __future__ import annotations

from match.scenario.checks import integer, number
from match.scenario.expectations.base import TEAM, Expectation, Verdict
from match.scenario.expectations.no_goal import goals
from match.scenario.timeline import Timeline


class GoalFor(Expectation):
    kind = "goal_for"
    keys = {**TEAM, "count": integer(1, 100), "by": number(0.0)}
    required = ("team",)

    def judge(self, tl: Timeline) -> Verdict:
        by, count = float(self.get("by", self.ctx.duration)), int(self.get("count", 1))
        found = goals(tl, self.team_index(), 0.0, by)
        if len(found) >= count:
            return Verdict(True, found[count - 1][0], f"{len(found)} goals by {self.table['team']}")
        return Verdict(False, by, f"{len(found)} goals by {self.table['team']} (wanted {count})")
