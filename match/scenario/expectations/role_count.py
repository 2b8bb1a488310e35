"""How many robots of a team hold a role at once stays within [min, max], except for
overlaps shorter than `overlap` s (a handoff is seen by the two robots at different times).

    kind = "role_count"; role = "striker"; team = "home"; max = 1; min = 0; overlap = 0.5
    from, until (s)"""
from __future__ import annotations

from match.scenario.checks import STRING, integer, number
from match.scenario.expectations.base import TEAM, WINDOW, Expectation, Verdict
from match.scenario.timeline import Timeline


class RoleCount(Expectation):
    kind = "role_count"
    keys = {"role": STRING, **TEAM, "max": integer(0, 20), "min": integer(0, 20),
            "overlap": number(0.0), **WINDOW}
    required = ("role",)

    def judge(self, tl: Timeline) -> Verdict:
        role, lo, hi = self.table["role"], int(self.get("min", 0)), int(self.get("max", 1))
        overlap = float(self.get("overlap", 0.5))
        team = self.get("team", "home")
        start, stop = self.window()
        robots = [r for r in tl.debug if r.startswith(team + "/")]
        times = {start}
        for r in robots:
            times.update(t for t, _, _ in tl.changes(r, "role") if start < t <= stop)
        times = sorted(times)
        bad_since, bad_count = None, 0
        for i, t in enumerate(times):
            count = sum(tl.value_at(r, "role", t) == role for r in robots)
            if lo <= count <= hi:
                bad_since = None
                continue
            if bad_since is None:
                bad_since, bad_count = t, count
            end = times[i + 1] if i + 1 < len(times) else stop
            if end - bad_since > overlap + 1e-9:
                return Verdict(False, bad_since, f"{bad_count} {role}s of {team} for "
                                                 f"{end - bad_since:.2f} s (allowed {lo}..{hi}, "
                                                 f"overlaps up to {overlap} s)")
        return Verdict(True, None, f"{lo}..{hi} {role}s throughout")
