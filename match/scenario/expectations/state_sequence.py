"""The robot's behaviour states, in the order it went through them, match a regex.

    kind = "state_sequence"; robot = "home/1"; pattern = "CoverGoal( Anticipate)? Dive"
    what = "state" (or sub_state, role, head_action); from, until (s)

The sequence is the names joined by single spaces (the value at `from`, then each new
one); the pattern is searched in it (anchor it with ^ and $ for the whole sequence)."""
from __future__ import annotations

from match.scenario.checks import ROBOT, STRING
from match.scenario.expectations.base import WHAT, WINDOW, Expectation, Verdict
from match.scenario.timeline import Timeline


class StateSequence(Expectation):
    kind = "state_sequence"
    keys = {"robot": ROBOT, "pattern": STRING, **WHAT, **WINDOW}
    required = ("robot", "pattern")

    def setup(self) -> None:
        self.regex = self.pattern("pattern")

    def judge(self, tl: Timeline) -> Verdict:
        start, stop = self.window()
        seq = tl.sequence(self.table["robot"], self.get("what", "state"), start, stop)
        text = " ".join(name for _, name in seq)
        m = self.regex.search(text)
        shown = " ".join(f"{name}@{t:.2f}" for t, name in seq) or "(no states reported)"
        if m is None:
            return Verdict(False, stop, shown)
        # when the match was complete: the time of the last state the match covers
        upto = len(text[:m.end()].split()) if m.end() > 0 else 0
        return Verdict(True, seq[upto - 1][0] if upto else start, shown)
