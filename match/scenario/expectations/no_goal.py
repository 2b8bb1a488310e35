"""No goal is scored (by `team` only, when given) between `from` and `until`.

    kind = "no_goal"; team = "away" (the scoring team; default: either)"""
from __future__ import annotations

from match.scenario.expectations.base import TEAM, WINDOW, Expectation, Verdict
from match.scenario.timeline import Timeline


def goals(tl: Timeline, team: int | None, start: float, stop: float):
    """(time, scoring team index, score) of each goal event in the window."""
    out = []
    for e in tl.events:
        if e.kind != "goal" or not start - 1e-9 <= e.sim_time <= stop + 1e-9:
            continue
        scorer = (e.data or {}).get("team")
        if team is None or scorer == team:
            out.append((e.sim_time, scorer, ((e.data or {}).get("score_home"), (e.data or {}).get("score_away"))))
    return out


class NoGoal(Expectation):
    kind = "no_goal"
    keys = {**TEAM, **WINDOW}

    def judge(self, tl: Timeline) -> Verdict:
        start, stop = self.window()
        found = goals(tl, self.team_index(), start, stop)
        if found:
            t, scorer, score = found[0]
            side = {0: "home", 1: "away"}.get(scorer, "?")
            return Verdict(False, t, f"goal by {side} (score {score[0]}:{score[1]})")
        return Verdict(True, None, "no goal")
