"""No penalty is given (to `robot`, or a robot of `team`; of kind `penalty` only, when
given) between `from` and `until`.

    kind = "no_penalty"; robot = "home/1"; penalty = "illegal_position" (optional)"""
from __future__ import annotations

from gamecontroller.operator import PENALTIES
from match.scenario.checks import ROBOT, choice
from match.scenario.expectations.base import TEAM, WINDOW, Expectation, Verdict, event_robot
from match.scenario.timeline import Timeline


class NoPenalty(Expectation):
    kind = "no_penalty"
    keys = {"robot": ROBOT, **TEAM, "penalty": choice(PENALTIES), **WINDOW}

    def judge(self, tl: Timeline) -> Verdict:
        start, stop = self.window()
        robot, team, penalty = self.get("robot"), self.get("team"), self.get("penalty")
        for e in tl.events:
            if e.kind != "penalty" or not start - 1e-9 <= e.sim_time <= stop + 1e-9:
                continue
            who = event_robot(e) or "?"
            name = str((e.data or {}).get("penalty", "")).lower()
            if robot is not None and who != robot:
                continue
            if team is not None and not who.startswith(team + "/"):
                continue
            if penalty is not None and name != penalty:
                continue
            return Verdict(False, e.sim_time, f"{who} penalized: {name} ({(e.data or {}).get('reason', '')})")
        return Verdict(True, None, "no penalty")
