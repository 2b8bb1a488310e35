"""Robot filter: tracks the robots around this one from robot percepts, with team
classification (seed 5.4.1: the robot filter gave accurate robot data up to 2 m; the
world's cameras report a robot's team only within that range, sometimes wrongly, so the
filter votes). Tracks live in the odometry frame and are reported robot-relative.

A track is reported once confirmed: `confirm_hits` detections within `confirm_window` of
its first; a tentative track that is not confirmed by then is dropped. The world's false
robot detections (0.5 % of images per camera, docs/sensing.md) fall at random angles in the
image, so with the head on the ball they land in the bottom camera's small footprint around
it and one track's gate (which grows 0.4 m/sqrt(s) unseen) takes any two of them within
`forget_after`, so two hits would confirm phantoms near the ball. Four within 0.5 s: a real
robot in view gives ~14 (0.9 per image, 30 images/s), false detections (0.3/s for both
cameras) a chance of 5e-4 per false detection. Observations are associated by cost, the
cheapest pair first, so a false detection does not take a real robot's track from the real
robot's own detection; a track takes one observation per camera image, so a robot seen by
both cameras in one frame updates its one track twice instead of starting a second track
(which, no longer fed once the robot left one camera's image, would grow its gate and move onto
false detections near the ball: an "opponent" ahead of the ball).

The gate grows while a track is unseen (a robot out of view may walk), but never past
`gate_max` (or two observation sigmas): a real robot's track unseen for a second, with a gate
of ~1.3 m, would take one false detection near the ball and jump there (gain ~1). A robot that
reappears farther off starts a new track, confirmed within a few frames.

Negative information: a confirmed track's gate grows while it is unseen, so later false
detections near it keep a phantom alive. The pipeline passes `in_view`, a test of a
robot-frame ground point against the cameras of this frame (None when the frame cannot
tell: the camera unstable, the head turned far); a track within `view_miss_range` that lies
in view and is not detected `view_miss_frames` frames in a row is dropped (a real robot
there is detected 0.9 of the time per image).
"""
from __future__ import annotations

import math
from collections.abc import Callable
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
    gate: float = 3.0                 # sigmas for association ...
    gate_max: float = 0.4             # m, ... and no farther than this, or 2 observation sigmas
    forget_after: float = 2.0         # s unseen
    confirm_hits: int = 4             # detections ...
    confirm_window: float = 0.5       # s, ... within this of the first, else the track is dropped
    view_miss_range: float = 2.0      # m (world: robot detection 0.9 out to 2 m)
    view_miss_frames: int = 8         # camera frames in view and unseen, in a row, that drop a track
    vote_margin: int = 2              # team votes ahead by this many before a team is named


# A frozen Struct, not a frozen dataclass: made every camera frame, and built
# several times faster (no object.__setattr__ per field).
class RobotTrack(msgspec.Struct, frozen=True):
    robot_rel: tuple[float, float]
    uncertainty: float                # m
    team: int                         # -1 unknown, else team index
    is_teammate: bool | None          # None while the team is unknown
    age: float                        # s since last seen
    fallen: bool = False              # lying, as its last observation within the team range said


class _Track:
    def __init__(self, pos, var, t):
        # odometry frame (x, y) as floats: the association below runs per observation
        # and track, where 2-vector numpy temporaries cost more than the maths
        self.pos = (float(pos[0]), float(pos[1]))
        self.var = var
        self.last = t
        self.born = t
        self.hits = 1
        self.confirmed = False
        self.view_misses = 0
        self.votes = {0: 0, 1: 0}
        self.fallen = False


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
             odometry_delta: tuple[float, float, float], dt: float,
             in_view: Callable[[tuple[float, float]], bool] | None = None) -> list[RobotTrack]:
        """One camera frame. `in_view(robot_rel)`: is that ground point well inside a camera's
        view this frame (None: unknown, no track counts a miss)."""
        p = self.params
        self.time += dt
        self.odom.apply(odometry_delta)
        for tr in self._tracks:
            tr.var += p.motion_std ** 2 * dt
        # nearest first (new tracks are made in this order); each distance once (a
        # stable sort on it, as sorting by it)
        ranked = sorted([(math.hypot(*ob.robot_rel), ob) for ob in observations], key=_first)
        ranked = [(d, ob) for d, ob in ranked if d <= p.max_range]
        odom: list = []
        if ranked:
            # OdometryFrame.to_odom of every observation in one stacked product (numpy
            # computes each the same way as one rotation @ vector)
            rel = np.array([ob.robot_rel for _, ob in ranked], dtype=float)
            odom = (np.matmul(self.odom.rotation(), rel[:, :, None])[:, :, 0]
                    + np.array([self.odom.x, self.odom.y])).tolist()
        noise = [self._std(d) ** 2 for d, _ in ranked]
        # every (observation, track) pair inside the gate, the cheapest first
        pairs = []
        gate2 = p.gate ** 2
        for j, ((zx, zy), r) in enumerate(zip(odom, noise)):
            far2 = max(p.gate_max ** 2, 4.0 * r)
            for i, tr in enumerate(self._tracks):
                dx, dy = zx - tr.pos[0], zy - tr.pos[1]
                d2 = dx * dx + dy * dy
                cost = d2 / (tr.var + r)
                if cost < gate2 and d2 < far2:
                    pairs.append((cost, j, i))
        pairs.sort()
        track_of: dict[int, int] = {}
        taken: set[tuple[int, int]] = set()     # (track, camera)
        for _, j, i in pairs:
            key = (i, ranked[j][1].camera)
            if j not in track_of and key not in taken:
                track_of[j] = i
                taken.add(key)
        n_old = len(self._tracks)
        for j, ((d, ob), (zx, zy), r) in enumerate(zip(ranked, odom, noise)):
            i = track_of.get(j)
            if i is None:
                # a track started this frame from the other camera's image, else a new one
                i = self._new_track_for(zx, zy, r, ob.camera, n_old, taken)
            if i is None:
                tr = _Track((zx, zy), r, self.time)
                self._tracks.append(tr)
                taken.add((len(self._tracks) - 1, ob.camera))
            else:
                taken.add((i, ob.camera))
                tr = self._tracks[i]
                k = tr.var / (tr.var + r)
                tr.pos = (tr.pos[0] + k * (zx - tr.pos[0]), tr.pos[1] + k * (zy - tr.pos[1]))
                tr.var = (1 - k) * tr.var
                tr.last = self.time
                tr.hits += 1
                tr.view_misses = 0
            if tr.hits >= p.confirm_hits:
                tr.confirmed = True
            if d <= p.team_range:     # team and lying are told within it only
                tr.fallen = ob.fallen
                if ob.team in (0, 1):
                    tr.votes[ob.team] += 1
        if in_view is not None:
            self._count_view_misses(in_view)
        self._tracks = [t for t in self._tracks if self.time - t.last < p.forget_after
                        and (t.confirmed or self.time - t.born <= p.confirm_window)
                        and t.view_misses < p.view_miss_frames]
        return self.tracks()

    def _new_track_for(self, zx: float, zy: float, r: float, camera: int, n_old: int,
                       taken: set[tuple[int, int]]) -> int | None:
        best, best_cost = None, self.params.gate ** 2
        far2 = max(self.params.gate_max ** 2, 4.0 * r)
        for i in range(n_old, len(self._tracks)):
            if (i, camera) in taken:
                continue
            tr = self._tracks[i]
            dx, dy = zx - tr.pos[0], zy - tr.pos[1]
            cost = (dx * dx + dy * dy) / (tr.var + r)
            if cost < best_cost and dx * dx + dy * dy < far2:
                best, best_cost = i, cost
        return best

    def _count_view_misses(self, in_view) -> None:
        p = self.params
        for t in self._tracks:
            if not t.confirmed or t.last == self.time:
                continue
            rel = self.odom.to_rel(t.pos)
            rx, ry = float(rel[0]), float(rel[1])
            if math.hypot(rx, ry) <= p.view_miss_range and in_view((rx, ry)):
                t.view_misses += 1
            else:
                t.view_misses = 0

    def tracks(self) -> list[RobotTrack]:
        p = self.params
        confirmed = [t for t in self._tracks if t.confirmed]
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
                                  None if team < 0 else team == self.own_team, self.time - t.last, t.fallen))
        return out
