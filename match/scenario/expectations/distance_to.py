"""A robot's true pose is within `tolerance` m of a point (and within `angle_tolerance`
rad of a pose's heading) at `by` s and at every world sample up to `until`.

    kind = "distance_to"; robot = "home/1"; point = [-4.2, 0.0] (or pose = [x, y, heading])
    tolerance = 0.25; angle_tolerance = 0.4; by = 8.0; until = 10.0"""
from __future__ import annotations

import math

from field.frames import wrap_angle
from match.scenario.checks import POINT, POSE, ROBOT, ScenarioError, number
from match.scenario.expectations.base import Expectation, Verdict, fmt_point, held_at_checks
from match.scenario.timeline import Timeline


class DistanceTo(Expectation):
    kind = "distance_to"
    keys = {"robot": ROBOT, "point": POINT, "pose": POSE, "tolerance": number(0.0, lo_open=True),
            "angle_tolerance": number(0.0, lo_open=True), "by": number(0.0), "until": number(0.0)}
    required = ("robot",)

    def setup(self) -> None:
        if ("point" in self.table) == ("pose" in self.table):
            raise ScenarioError(f"{self.ctx.file}: {self.ctx.where}.point: one of point or pose; "
                                "allowed: point = [x, y] or pose = [x, y, heading], not both")

    def judge(self, tl: Timeline) -> Verdict:
        by = float(self.get("by", self.ctx.duration))
        until = float(self.get("until", by))
        tol, atol = float(self.get("tolerance", 0.2)), float(self.get("angle_tolerance", 0.3))
        target = self.table.get("pose") or self.table["point"]
        name = self.table["robot"]

        def test(s):
            r = s.robots.get(name)
            if r is None:
                return False, None
            d = math.hypot(r.pose[0] - target[0], r.pose[1] - target[1])
            da = abs(wrap_angle(r.pose[2] - target[2])) if len(target) == 3 else 0.0
            return d <= tol and da <= atol, (r.pose, d, da)

        def describe(v):
            if v is None:
                return f"{name} not in the world state"
            pose, d, da = v
            text = f"{name} at {fmt_point(pose)}, {d:.2f} m from {fmt_point(target)} (tolerance {tol})"
            return text + (f", heading off by {da:.2f} rad (tolerance {atol})" if len(target) == 3 else "")
        return held_at_checks(tl, by, until, test, describe)
