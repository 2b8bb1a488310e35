"""Robot filter: tracks the robots around this one from robot percepts, with team
classification (seed 5.4.1: the robot filter gave accurate robot data up to 2 m; the
world's cameras report a robot's team only within that range, sometimes wrongly, so the
filter votes). Tracks live in the odometry frame and are reported robot-relative."""
from __future__ import annotations

import math
from dataclasses import dataclass

import msgspec
import numpy as np

from robots.sensing.odometry_frame import OdometryFrame
from robots.sensing.projection import RobotObservation

ROBOT_FILTER_RANGE = 2.0  # m; seed 5.4.1: accurate robot data up to 2 meters


@dataclass(frozen=True)
class RobotFilterParams:
    max_range: float = 4.0            # m, farther robot percepts are not tracked
    team_range: float = ROBOT_FILTER_RANGE
    obs_std_base: float = 0.08        # m
    obs_std_per_metre: float = 0.08
    motion_std: float = 0.4           # m/sqrt(s), robots walk
    gate: float = 3.0                 # sigmas for association
    forget_after: float = 2.0         # s unseen
    confirm_hits: int = 2
    vote_margin: int = 2              # team votes ahead by this many before a team is named


# A frozen Struct, not a frozen dataclass: made every camera frame, and built
# several times faster (no object.__setattr__ per field).
class RobotTrack(msgspec.Struct, frozen=True):
    robot_rel: tuple[float, float]
    uncertainty: float                # m
    team: int                         # -1 unknown, else team index
    is_teammate: bool | None          # None while the team is unknown
    age: float                        # s since last seen


class _Track:
    def __init__(self, pos, var, t):
        # odometry frame (x, y) as floats: the association below runs per observation
        # and track, where 2-vector numpy temporaries cost more than the maths
        self.pos = (float(pos[0]), float(pos[1]))
        self.var = var
        self.last = t
        self.hits = 1
        self.votes = {0: 0, 1: 0}


def _first(pair: tuple) -> float:
    return pair[0]


class RobotFilter:
    def __init__(self, own_team: int, params: RobotFilterParams = RobotFilterParams()) -> None:
        self.params = params
        self.own_team = own_team
        self.odom = OdometryFrame()
        self.time = 0.0
        self._tracks: list[_Track] = []

    def _std(self, d: float) -> float:
        return self.params.obs_std_base + self.params.obs_std_per_metre * d

    def step(self, observations: list[RobotObservation],
             odometry_delta: tuple[float, float, float], dt: float) -> list[RobotTrack]:
        p = self.params
        self.time += dt
        self.odom.apply(odometry_delta)
        for tr in self._tracks:
            tr.var += p.motion_std ** 2 * dt
        used: set[int] = set()
        # nearest first; each distance once (a stable sort on it, as sorting by it)
        ranked = sorted([(math.hypot(*ob.robot_rel), ob) for ob in observations], key=_first)
        odom: list = []
        if ranked:
            # OdometryFrame.to_odom of every observation in one stacked product (numpy
            # computes each the same way as one rotation @ vector)
            rel = np.array([ob.robot_rel for _, ob in ranked], dtype=float)
            odom = (np.matmul(self.odom.rotation(), rel[:, :, None])[:, :, 0]
                    + np.array([self.odom.x, self.odom.y])).tolist()
        for (d, ob), (zx, zy) in zip(ranked, odom):
            if d > p.max_range:
                continue
            r = self._std(d) ** 2
            best, best_cost = None, p.gate ** 2
            for i, tr in enumerate(self._tracks):
                if i in used:
                    continue
                dx, dy = zx - tr.pos[0], zy - tr.pos[1]
                cost = (dx * dx + dy * dy) / (tr.var + r)
                if cost < best_cost:
                    best, best_cost = i, cost
            if best is None:
                self._tracks.append(_Track((zx, zy), r, self.time))
                tr = self._tracks[-1]
                used.add(len(self._tracks) - 1)
            else:
                tr = self._tracks[best]
                k = tr.var / (tr.var + r)
                tr.pos = (tr.pos[0] + k * (zx - tr.pos[0]), tr.pos[1] + k * (zy - tr.pos[1]))
                tr.var = (1 - k) * tr.var
                tr.last = self.time
                tr.hits += 1
                used.add(best)
            if ob.team in (0, 1) and d <= p.team_range:
                tr.votes[ob.team] += 1
        self._tracks = [t for t in self._tracks if self.time - t.last < p.forget_after]
        return self.tracks()

    def tracks(self) -> list[RobotTrack]:
        p = self.params
        confirmed = [t for t in self._tracks if t.hits >= p.confirm_hits]
        if not confirmed:
            return []
        # OdometryFrame.to_rel of every track in one stacked product (numpy computes each
        # the same way as one rotation.T @ vector)
        offset = np.array([t.pos for t in confirmed]) - np.array([self.odom.x, self.odom.y])
        rel = np.matmul(self.odom.rotation().T, offset[:, :, None])[:, :, 0].tolist()
        out = []
        for t, (rx, ry) in zip(confirmed, rel):
            v0, v1 = t.votes[0], t.votes[1]
            team = 0 if v0 >= v1 + p.vote_margin else (1 if v1 >= v0 + p.vote_margin else -1)
            out.append(RobotTrack((rx, ry), math.sqrt(t.var), team,
                                  None if team < 0 else team == self.own_team, self.time - t.last))
        return out
