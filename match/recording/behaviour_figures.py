"""Behaviour figures of a match, from its log alone: per team the goalie's time share per
state in PLAYING, its dives and saves, own goals, falls per robot-minute of PLAYING and the
share of robot time penalized.

Timelines come from the robots' debug stream: each RobotDebug carries every change of
role and state since the previous one with its time (robots/runtime.py), so state times
are exact, not 10 Hz samples. PLAYING intervals come from the GameController packets.

A dive is an entry into the goalie's "Dive" state. It counts as a save when, at the dive,
the ball (world truth) was rolling toward that team's goal line at SHOT_SPEED or more on a
path that crosses it between the posts (with the carpet's deceleration), and no goal
against the team followed within SAVE_WINDOW seconds; a dive at a ball that was not on
such a path is a false dive.
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import msgspec

from behaviours.team.metrics import RoleSample, team_play_metrics

SAVE_WINDOW = 4.0        # s after the dive without a goal against: saved
SHOT_SPEED = 0.3         # m/s toward the goal line: a shot, not a drifting ball
BALL_DECELERATION = 0.4  # m/s^2, the carpet (seed 5.7.1: a = 400 mm/s^2)
GOALIE_ROLE = "goalie"
DIVE_STATE = "Dive"


class TeamBehaviourFigures(msgspec.Struct, frozen=True):
    team: int
    goalie_state_share: dict[str, float]   # state -> share of the goalie's PLAYING time
    goalie_playing_s: float
    dives: int
    saves: int
    false_dives: int
    shots_on_goal_against: int             # dives at shots plus goals conceded (first touches)
    own_goals: int                         # goals this team scored into its own goal
    falls_per_robot_minute: float          # falls in PLAYING per robot-minute of PLAYING
    penalized_share: float                 # robot time penalized / robot time in the match
    no_striker_share: float = 0.0          # of PLAYING time (behaviours/team/metrics.py)
    multi_striker_share: float = 0.0       # two or more strikers at once
    handoffs: int = 0
    handoff_times_s: list[float] = []
    best_to_striker_median_s: float | None = None   # the best robot changing -> it striking


@dataclass
class _Timeline:
    """One robot's value (role or state) over time: change times and values."""
    times: list[float] = field(default_factory=list)
    values: list[str] = field(default_factory=list)

    def set(self, t: float, value: str) -> None:
        if self.values and self.values[-1] == value:
            return
        self.times.append(t)
        self.values.append(value)

    def at(self, t: float) -> str:
        i = bisect.bisect_right(self.times, t) - 1
        return self.values[i] if i >= 0 else ""


@dataclass
class BehaviourTally:
    goal_x_sign: dict[int, int] = field(default_factory=dict)   # team -> sign of its own goal's x, first half
    field_half_length: float = 4.5
    goal_post_y: float = 0.8
    half_time: float | None = None          # sim time the second half began (goals swap)
    roles: dict[tuple[int, int], _Timeline] = field(default_factory=dict)
    states: dict[tuple[int, int], _Timeline] = field(default_factory=dict)
    playing: list[tuple[float, float]] = field(default_factory=list)
    _playing_since: float | None = None
    _first_half: bool | None = True
    balls: list[tuple[float, tuple[float, float], tuple[float, float]]] = field(default_factory=list)
    goals: list[tuple[float, int, bool]] = field(default_factory=list)   # time, scoring team, own goal
    falls: list[tuple[float, int]] = field(default_factory=list)         # time, team
    end_time: float = 0.0
    role_samples: list[RoleSample] = field(default_factory=list)

    def debug(self, team: int, number: int, sim_time: float, role: str, state: str, changes,
              time_to_ball: float | None = None, inactive: str = "") -> None:
        key = (team, number)
        self.role_samples.append(RoleSample(sim_time, team, number, role, inactive or state, time_to_ball))
        roles = self.roles.setdefault(key, _Timeline())
        states = self.states.setdefault(key, _Timeline())
        for c in changes:
            if c.what == "role":
                roles.set(c.sim_time, c.new)
            elif c.what == "state":
                states.set(c.sim_time, c.new)
        roles.set(sim_time, role)      # the latest word (also covers a lost change)
        states.set(sim_time, state)
        self.end_time = max(self.end_time, sim_time)

    def gc_state(self, sim_time: float, state: str | None, first_half: bool | None) -> None:
        if first_half is not None and self._first_half and not first_half and self.half_time is None:
            self.half_time = sim_time
        self._first_half = first_half if first_half is not None else self._first_half
        if state == "PLAYING" and self._playing_since is None:
            self._playing_since = sim_time
        elif state != "PLAYING" and self._playing_since is not None:
            self.playing.append((self._playing_since, sim_time))
            self._playing_since = None
        self.end_time = max(self.end_time, sim_time)

    def ball(self, sim_time: float, position, velocity) -> None:
        if not self.balls or sim_time - self.balls[-1][0] >= 0.05:   # 20 Hz is plenty
            self.balls.append((sim_time, (position[0], position[1]), (velocity[0], velocity[1])))
        self.end_time = max(self.end_time, sim_time)

    def goal(self, sim_time: float, team: int, own_goal: bool) -> None:
        self.goals.append((sim_time, team, own_goal))

    def fall(self, sim_time: float, team: int) -> None:
        self.falls.append((sim_time, team))

    # ---- figures ---------------------------------------------------------------
    def _intervals(self) -> list[tuple[float, float]]:
        out = list(self.playing)
        if self._playing_since is not None:
            out.append((self._playing_since, self.end_time))
        return out

    def _in_playing(self, t: float) -> bool:
        return any(a <= t < b for a, b in self._intervals())

    def _own_goal_sign(self, team: int, t: float) -> int:
        sign = self.goal_x_sign.get(team, -1 if team == 0 else 1)
        return -sign if self.half_time is not None and t >= self.half_time else sign

    def _shot_at(self, team: int, t: float) -> bool:
        """The ball at time t rolls toward `team`'s goal and would cross its line between
        the posts before stopping."""
        i = bisect.bisect_left([b[0] for b in self.balls], t)
        if not self.balls:
            return False
        (bt, (x, y), (vx, vy)) = self.balls[min(i, len(self.balls) - 1)]
        sign = self._own_goal_sign(team, t)
        toward = vx * sign                    # speed toward the goal line
        if toward < SHOT_SPEED:
            return False
        distance = sign * self.field_half_length - x
        distance = abs(distance)
        speed = math.hypot(vx, vy)
        if speed * speed / (2 * BALL_DECELERATION) * (toward / speed) < distance:
            return False                     # stops before the line
        y_at_line = y + vy * distance / toward
        return abs(y_at_line) <= self.goal_post_y

    def figures(self, robot_penalized_s: dict[tuple[int, int], float], match_duration: float
                ) -> list[TeamBehaviourFigures]:
        intervals = self._intervals()
        playing_total = sum(b - a for a, b in intervals)
        team_play = team_play_metrics(sorted(self.role_samples, key=lambda r: r.sim_time), intervals)
        out = []
        for team in (0, 1):
            robots = sorted(k for k in set(self.roles) | set(self.states) | set(robot_penalized_s) if k[0] == team)
            share: dict[str, float] = {}
            goalie_time = 0.0
            dives = saves = false_dives = 0
            for key in robots:
                roles, states = self.roles.get(key, _Timeline()), self.states.get(key, _Timeline())
                for a, b in intervals:
                    cuts = sorted({a, b, *[t for t in roles.times + states.times if a < t < b]})
                    for s, e in zip(cuts, cuts[1:]):
                        if roles.at(s) == GOALIE_ROLE:
                            st = states.at(s) or "?"
                            share[st] = share.get(st, 0.0) + (e - s)
                            goalie_time += e - s
                for t, value, i in zip(states.times, states.values, range(len(states.values))):
                    if value != DIVE_STATE or roles.at(t) != GOALIE_ROLE or not self._in_playing(t):
                        continue
                    dives += 1
                    if not self._shot_at(team, t):
                        false_dives += 1
                    elif not any(t <= gt <= t + SAVE_WINDOW and gteam != team for gt, gteam, _ in self.goals):
                        saves += 1
            conceded = sum(1 for _, gteam, _ in self.goals if gteam != team)
            own = sum(1 for _, gteam, og in self.goals if og and gteam != team)
            falls = sum(1 for t, fteam in self.falls if fteam == team and self._in_playing(t))
            robot_minutes = playing_total * max(1, len(robots)) / 60.0
            penalized = sum(v for k, v in robot_penalized_s.items() if k[0] == team)
            out.append(TeamBehaviourFigures(
                team=team,
                goalie_state_share={k: round(v / goalie_time, 4) for k, v in sorted(share.items())} if goalie_time else {},
                goalie_playing_s=round(goalie_time, 3), dives=dives, saves=saves, false_dives=false_dives,
                shots_on_goal_against=(dives - false_dives) + conceded, own_goals=own,
                falls_per_robot_minute=round(falls / robot_minutes, 4) if robot_minutes > 0 else 0.0,
                penalized_share=round(penalized / (match_duration * max(1, len(robots))), 4)
                if match_duration > 0 else 0.0,
                **_team_play_fields(team_play.get(team))))
        return out


def _team_play_fields(m) -> dict:
    if m is None:
        return {}
    return dict(no_striker_share=round(m.no_striker_share, 4), multi_striker_share=round(m.multi_striker_share, 4),
                handoffs=m.handoffs, handoff_times_s=[round(h.sim_time, 3) for h in m.handoff_events],
                best_to_striker_median_s=m.best_to_striker_median_s)
