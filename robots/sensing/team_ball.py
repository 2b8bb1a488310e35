"""Team ball: fuses the ball positions teammates report (team frame) by age and
uncertainty, and counts ballsVisibleToTeam.

A report's uncertainty grows with its age (the ball may have rolled since): sigma^2 =
sigma_reported^2 + (drift * age)^2. Reports older than max_age are dropped. Reports that
disagree (a teammate that is mislocalised, mirrored or seeing a false positive) are not
averaged: the largest consistent group, by total information, is fused by inverse-variance
weighting.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import msgspec

TEAM_BALL_SEEN_RECENTLY = 1.0  # s; as the ball filter's 30 cycles at 30 fps (seed 5.x)


@dataclass(frozen=True)
class TeamBallParams:
    drift_per_second: float = 0.5     # m/s of added uncertainty per second of age
    max_age: float = 4.0              # s
    consistency_sigmas: float = 3.0
    seen_recently: float = TEAM_BALL_SEEN_RECENTLY


# Reports and estimates are frozen Structs, not frozen dataclasses: made every camera frame,
# and built several times faster (no object.__setattr__ per field).
class BallReport(msgspec.Struct, frozen=True):
    player: int                        # jersey number (own reports included)
    ball_team: tuple[float, float]     # m, team frame
    std: float                         # m, 1-sigma, the sender's ball and pose uncertainty
    age: float                         # s since the sender last saw the ball, at sending
    received_at: float                 # s, receiver's clock


class TeamBallEstimate(msgspec.Struct, frozen=True):
    valid: bool
    ball_team: tuple[float, float]
    std: float
    balls_visible_to_team: int         # robots (incl. self) that see the ball now
    contributors: tuple[int, ...]


class TeamBall:
    def __init__(self, params: TeamBallParams = TeamBallParams()) -> None:
        self.params = params
        self._latest: dict[int, BallReport] = {}

    def receive(self, report: BallReport) -> None:
        old = self._latest.get(report.player)
        if old is None or report.received_at - report.age >= old.received_at - old.age:
            self._latest[report.player] = report

    def forget(self, player: int) -> None:
        """Drop a player's report (the own ball filter dropped its track)."""
        self._latest.pop(player, None)

    def step(self, now: float) -> TeamBallEstimate:
        p = self.params
        items = []
        visible = 0
        for r in self._latest.values():
            age = r.age + (now - r.received_at)
            if age > p.max_age:
                continue
            if age < p.seen_recently:
                visible += 1
            var = r.std ** 2 + (p.drift_per_second * age) ** 2
            items.append((r.player, r.ball_team, var))
        if not items:
            return TeamBallEstimate(False, (0.0, 0.0), math.inf, 0, ())
        best_group, best_info = None, -1.0
        gate2 = p.consistency_sigmas ** 2
        for _, anchor, avar in items:
            group = [it for it in items if math.dist(it[1], anchor) ** 2 <= gate2 * (it[2] + avar)]
            info = sum(1.0 / it[2] for it in group)
            if info > best_info:
                best_group, best_info = group, info
        wsum = sum(1.0 / it[2] for it in best_group)
        x = sum(it[1][0] / it[2] for it in best_group) / wsum
        y = sum(it[1][1] / it[2] for it in best_group) / wsum
        return TeamBallEstimate(True, (x, y), math.sqrt(1.0 / wsum), visible,
                                tuple(sorted(it[0] for it in best_group)))
