"""The ball (its true position) is outside / inside a region at `by` s and at every world
sample after it up to `until` s (default: `by` only).

    kind = "ball_outside"; region = "own_goal_area"; by = 15.0; until = 20.0
    region: own_goal_area, own_penalty_area, own_half, own_goal, opponent_goal_area,
    opponent_penalty_area, opponent_half, field, rectangle (rect = [x0, y0, x1, y1])"""
from __future__ import annotations

from match.scenario.checks import number
from match.scenario.expectations.base import REGION_KEYS, Expectation, Verdict, fmt_point, held_at_checks
from match.scenario.timeline import Timeline


class BallOutside(Expectation):
    kind = "ball_outside"
    inside = False
    keys = {**REGION_KEYS, "by": number(0.0), "until": number(0.0)}
    required = ("region",)

    def setup(self) -> None:
        self.test = self.region()

    def judge(self, tl: Timeline) -> Verdict:
        by = float(self.get("by", self.ctx.duration))
        until = float(self.get("until", by))
        where = self.region_name()

        def test(s):
            return self.test(s.ball) == self.inside, s.ball

        def describe(ball):
            return f"ball at {fmt_point(ball)} {'inside' if self.test(ball) else 'outside'} {where}"
        return held_at_checks(tl, by, until, test, describe)


class BallInside(BallOutside):
    kind = "ball_inside"
    inside = True
