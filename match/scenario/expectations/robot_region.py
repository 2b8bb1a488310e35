"""A robot's true position in a region: `robot_inside` at `by` s (and every sample up to
`until`), `robot_never_outside` at every sample from `from` to `until`.

    kind = "robot_inside"; robot = "home/1"; region = "own_goal_area"; by = 5.0
    kind = "robot_never_outside"; robot = "home/1"; region = "rectangle"; rect = [...]"""
from __future__ import annotations

from match.scenario.checks import ROBOT, number
from match.scenario.expectations.base import REGION_KEYS, WINDOW, Expectation, Verdict, fmt_point, held_at_checks
from match.scenario.timeline import Timeline


class RobotInside(Expectation):
    kind = "robot_inside"
    keys = {"robot": ROBOT, **REGION_KEYS, "by": number(0.0), "until": number(0.0)}
    required = ("robot", "region")

    def setup(self) -> None:
        self.test = self.region()

    def _pose(self, s):
        r = s.robots.get(self.table["robot"])
        return None if r is None else r.pose

    def judge(self, tl: Timeline) -> Verdict:
        by = float(self.get("by", self.ctx.duration))
        until = float(self.get("until", by))
        name, where = self.table["robot"], self.region_name()

        def test(s):
            pose = self._pose(s)
            return pose is not None and self.test(pose[:2]), pose

        def describe(pose):
            if pose is None:
                return f"{name} not in the world state"
            return f"{name} at {fmt_point(pose[:2])} {'inside' if self.test(pose[:2]) else 'outside'} {where}"
        return held_at_checks(tl, by, until, test, describe)


class RobotNeverOutside(RobotInside):
    kind = "robot_never_outside"
    keys = {"robot": ROBOT, **REGION_KEYS, **WINDOW}

    def judge(self, tl: Timeline) -> Verdict:
        start, stop = self.window()
        name, where = self.table["robot"], self.region_name()
        samples = tl.window(start, stop)
        if not samples:
            return Verdict(False, start, "no world state recorded")
        for s in samples:
            pose = self._pose(s)
            if pose is None or not self.test(pose[:2]):
                shown = "not in the world state" if pose is None else f"at {fmt_point(pose[:2])}"
                return Verdict(False, s.t, f"{name} {shown}, outside {where}")
        return Verdict(True, None, f"{name} inside {where} at all {len(samples)} samples")
