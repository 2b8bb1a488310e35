"""The match summary, computed only from the logged messages (so it always agrees with
them): the writer feeds every message it writes into a SummaryBuilder, and a log read
back (also a truncated one) gives the same summary through `summarize(log)`."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import msgspec

from match.recording.behaviour_figures import BehaviourTally, TeamBehaviourFigures
from match.recording.event_view import view_event
from match.recording.schemas import (
    Event,
    GcPacketRecord,
    MatchInfo,
    RobotDebug,
    TeamMessageRecord,
    WorldStateFrame,
)

# A robot's torso moving faster than this between two world states was carried by the
# referee (removal to the sideline, return), not walked: a Nao walks well under 0.5 m/s.
MAX_WALK_SPEED = 1.5  # m/s
# Jitter of a standing robot's torso is not walking.
MIN_STEP = 0.002      # m per world-state frame


class GoalEntry(msgspec.Struct, frozen=True):
    sim_time: float
    team: int                # the team credited with the goal
    scorer: int | None
    team_name: str = ""
    own_goal: bool = False   # the other team put the ball into its own goal
    deflected: bool = False  # a defender's touch deflected this shot on target in (no own goal)


class PenaltyEntry(msgspec.Struct, frozen=True):
    sim_time: float
    team: int
    number: int | None
    penalty: str
    duration_s: float | None = None
    reason: str = ""


class RobotFigures(msgspec.Struct, frozen=True):
    team: int
    number: int
    falls: int
    time_penalized_s: float
    distance_walked_m: float
    penalties: int
    process_deaths: int
    role_changes: int


class TeamMessageCounts(msgspec.Struct, frozen=True):
    team: int
    sent: int            # messages the team's robots sent
    delivered: int       # per teammate link
    lost: int            # per teammate link
    over_budget: int     # messages
    oversize: int        # messages
    bytes_sent: int


class MatchSummary(msgspec.Struct, frozen=True):
    match_id: str
    team_names: list[str]
    score: list[int]                 # by team index (0 home, 1 away), from goal events
    result: str                      # "<name> win", "draw"
    duration_s: float                # simulated time covered by the log
    goals: list[GoalEntry]
    penalties: list[PenaltyEntry]
    robots: list[RobotFigures]
    team_messages: list[TeamMessageCounts]
    gc_score: list[int] | None       # the last GameController packet's score, by team index
    gc_state: str | None
    message_counts: dict[str, int]   # per MCAP topic
    complete: bool                   # False: recomputed from a log that was cut off
    behaviour: list[TeamBehaviourFigures] = []   # per team: goalie states, dives, saves, falls


@dataclass
class _RobotTally:
    falls: int = 0
    distance: float = 0.0
    penalties: int = 0
    deaths: int = 0
    role_changes: int = 0
    penalized_since: float | None = None
    penalized_total: float = 0.0
    last_xy: tuple[float, float] | None = None
    last_time: float | None = None


@dataclass
class SummaryBuilder:
    info: MatchInfo | None = None
    goals: list[GoalEntry] = field(default_factory=list)
    penalties: list[PenaltyEntry] = field(default_factory=list)
    robots: dict[tuple[int, int], _RobotTally] = field(default_factory=dict)
    messages: dict[int, dict[str, int]] = field(default_factory=dict)
    counts: dict[str, int] = field(default_factory=dict)
    last_gc: GcPacketRecord | None = None
    last_wifi: object | None = None     # match.world.wifi.WifiCounters of the last world state
    start_time: float | None = None
    end_time: float = 0.0
    behaviour: BehaviourTally = field(default_factory=BehaviourTally)

    def _robot(self, team: int, number: int) -> _RobotTally:
        return self.robots.setdefault((team, number), _RobotTally())

    def _time(self, t: float) -> None:
        if self.start_time is None or t < self.start_time:
            self.start_time = t
        self.end_time = max(self.end_time, t)

    def add(self, topic: str, message: msgspec.Struct) -> None:
        self.counts[topic] = self.counts.get(topic, 0) + 1
        if isinstance(message, MatchInfo):
            self.info = message
            for r in message.robots:
                self._robot(r.team, r.number)
            self.behaviour.field_half_length = message.field_length_m / 2.0
        elif isinstance(message, WorldStateFrame):
            self._time(message.sim_time)
            self._world(message)
            if message.wifi is not None:
                self.last_wifi = message.wifi
            self.behaviour.ball(message.sim_time, message.ball_position, message.ball_velocity)
        elif isinstance(message, Event):
            self._time(message.sim_time)
            self._event(message)
        elif isinstance(message, TeamMessageRecord):
            self._time(message.sim_time)
            self._team_message(message)
        elif isinstance(message, GcPacketRecord):
            self._time(message.sim_time)
            if message.decoded is not None:
                self.last_gc = message
                self.behaviour.gc_state(message.sim_time, message.decoded.get("state"),
                                        message.decoded.get("first_half"))
        elif isinstance(message, RobotDebug):
            self._time(message.sim_time)
            inactive = "penalized" if message.penalized else "fallen" if message.fallen else ""
            self.behaviour.debug(message.team, message.number, message.sim_time, message.role,
                                 message.behaviour_state, message.changes, message.time_to_ball, inactive)

    def _world(self, frame: WorldStateFrame) -> None:
        for state in frame.robots:
            tally = self._robot(state.team, state.number)
            xy = (state.pose_field[0], state.pose_field[1])
            if tally.last_xy is not None and tally.last_time is not None:
                step = math.dist(xy, tally.last_xy)
                dt = frame.sim_time - tally.last_time
                if step >= MIN_STEP and dt > 0 and step / dt <= MAX_WALK_SPEED:
                    tally.distance += step
            tally.last_xy, tally.last_time = xy, frame.sim_time

    def _event(self, event: Event) -> None:
        e = view_event(event)
        robot = (self._robot(e.team, e.number)
                 if e.team is not None and e.number is not None else None)
        if e.kind == "goal" and e.team is not None:
            own_goal = "own goal" in e.reason
            self.goals.append(GoalEntry(e.sim_time, e.team, e.number, self._team_name(e.team), own_goal,
                                        "deflected shot" in e.reason))
            self.behaviour.goal(e.sim_time, e.team, own_goal)
        elif e.kind == "penalty" and e.team is not None:
            self.penalties.append(PenaltyEntry(e.sim_time, e.team, e.number, e.penalty,
                                               e.seconds, e.reason))
            if robot is not None:
                robot.penalties += 1
                if robot.penalized_since is None:
                    robot.penalized_since = e.sim_time
        elif e.kind == "unpenalized" and robot is not None:
            if robot.penalized_since is not None:
                robot.penalized_total += e.sim_time - robot.penalized_since
                robot.penalized_since = None
        elif e.kind == "fall" and robot is not None:
            robot.falls += 1
            self.behaviour.fall(e.sim_time, e.team)
        elif e.kind == "process_death" and robot is not None:
            robot.deaths += 1
        elif e.kind == "role_change" and robot is not None:
            robot.role_changes += 1

    def _team_message(self, record: TeamMessageRecord) -> None:
        c = self.messages.setdefault(record.team, dict(
            sent=0, delivered=0, lost=0, over_budget=0, oversize=0, bytes_sent=0))
        c["sent"] += 1
        c["bytes_sent"] += record.size_bytes
        fates = {d.fate for d in record.deliveries}
        if "over_budget" in fates:
            c["over_budget"] += 1
        if "oversize" in fates:
            c["oversize"] += 1
        for d in record.deliveries:
            if d.fate in ("delivered", "lost"):
                c[d.fate] += 1

    def _message_counts(self) -> list[TeamMessageCounts]:
        """From the WiFi emulator's counters in the last world state when the world sent
        them (they count every message), else from the logged team message records."""
        if self.last_wifi is not None:
            out = []
            for t in sorted(self.last_wifi.teams, key=lambda t: t.team):
                links = [l for l in self.last_wifi.links if l.team == t.team]
                out.append(TeamMessageCounts(
                    team=t.team, sent=t.sent, delivered=sum(l.delivered for l in links),
                    lost=sum(l.lost for l in links), over_budget=t.over_budget,
                    oversize=t.oversize,
                    bytes_sent=self.messages.get(t.team, {}).get("bytes_sent", 0)))  # from records
            return out
        return [TeamMessageCounts(team=team, **c) for team, c in sorted(self.messages.items())]

    def _team_name(self, team: int) -> str:
        if self.info is not None:
            for t in self.info.teams:
                if t.index == team:
                    return t.name
        return ("home", "away")[team] if team in (0, 1) else f"team {team}"

    def _gc_score(self) -> tuple[list[int] | None, str | None]:
        if self.last_gc is None or self.last_gc.decoded is None:
            return None, None
        decoded = self.last_gc.decoded
        teams = decoded.get("teams") or []
        by_number = {t.get("team_number"): t.get("score", 0) for t in teams}
        if self.info is not None and self.info.teams:
            score = [int(by_number.get(t.team_number, 0))
                     for t in sorted(self.info.teams, key=lambda t: t.index)]
        else:
            score = [int(t.get("score", 0)) for t in teams]
        return score, decoded.get("state")

    def summary(self, complete: bool = True) -> MatchSummary:
        names = [self._team_name(0), self._team_name(1)]
        score = [0, 0]
        for g in self.goals:
            if g.team in (0, 1):
                score[g.team] += 1
        if score[0] == score[1]:
            result = "draw"
        else:
            result = f"{names[0] if score[0] > score[1] else names[1]} win"
        robots = []
        penalized_s = {}
        for (team, number), t in sorted(self.robots.items()):
            penalized = t.penalized_total
            if t.penalized_since is not None:  # still penalized when the log ends
                penalized += self.end_time - t.penalized_since
            penalized_s[(team, number)] = penalized
            robots.append(RobotFigures(team, number, t.falls, round(penalized, 3),
                                       round(t.distance, 3), t.penalties, t.deaths,
                                       t.role_changes))
        messages = self._message_counts()
        gc_score, gc_state = self._gc_score()
        start = self.start_time if self.start_time is not None else 0.0
        behaviour = self.behaviour.figures(penalized_s, self.end_time - start)
        return MatchSummary(
            match_id=self.info.match_id if self.info else "",
            team_names=names, score=score, result=result,
            duration_s=round(self.end_time - start, 6),
            goals=sorted(self.goals, key=lambda g: g.sim_time),
            penalties=sorted(self.penalties, key=lambda p: p.sim_time),
            robots=robots, team_messages=messages, gc_score=gc_score, gc_state=gc_state,
            message_counts=dict(sorted(self.counts.items())), complete=complete, behaviour=behaviour)


def summary_json(summary: MatchSummary) -> bytes:
    return msgspec.json.format(msgspec.json.encode(summary), indent=2)


def decode_summary(data: bytes) -> MatchSummary:
    return msgspec.json.decode(data, type=MatchSummary)
