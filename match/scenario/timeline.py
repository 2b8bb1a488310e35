"""A scenario run's recording as the expectations read it: the true poses and the ball
(world/state) in the scenario's frame, the events, and each robot's debug stream
(role, behaviour state, sub-state, head action, the state changes with their ticks)."""
from __future__ import annotations

import bisect
from dataclasses import dataclass, field
from typing import Any

from field import frames
from field.presets import RulePreset
from match.recording.reader import MatchLog
from match.recording.schemas import TOPIC_EVENTS, TOPIC_WORLD_STATE, is_debug_topic
from match.scenario.checks import robot_name

WHATS = ("state", "sub_state", "role", "head_action")   # what a robot's debug stream reports


@dataclass(frozen=True)
class RobotSample:
    pose: tuple[float, float, float]     # scenario frame, true
    fallen: bool
    alive: bool


@dataclass(frozen=True)
class WorldSample:
    t: float
    ball: tuple[float, float]            # scenario frame, true
    robots: dict[str, RobotSample]       # "home/1" -> its truth


@dataclass
class Timeline:
    rules: RulePreset
    frame_team: int                      # 0 home, 1 away: whose team frame the file uses
    samples: list[WorldSample] = field(default_factory=list)
    events: list[Any] = field(default_factory=list)          # match.messages.Event
    debug: dict[str, list[Any]] = field(default_factory=dict)  # "home/1" -> RobotDebug, by time
    end: float = 0.0                     # s, the last simulated time recorded

    # ---------------------------------------------------------------- world truth
    def times(self) -> list[float]:
        return [s.t for s in self.samples]

    def window(self, start: float = 0.0, stop: float | None = None) -> list[WorldSample]:
        stop = self.end if stop is None else stop
        return [s for s in self.samples if start - 1e-9 <= s.t <= stop + 1e-9]

    def sample_at(self, t: float) -> WorldSample | None:
        """The last world sample at or before `t` (the first one if `t` precedes it)."""
        if not self.samples:
            return None
        i = bisect.bisect_right(self.times(), t + 1e-9) - 1
        return self.samples[max(0, i)]

    # ---------------------------------------------------------------- behaviour
    def changes(self, robot: str, what: str = "state") -> list[tuple[float, str, str]]:
        """(time, old, new) of each change of `what` of the robot, in order: the debug
        stream's change lists where it sends them, else the changes between its samples."""
        out: list[tuple[float, str, str]] = []
        seen: set[tuple] = set()
        stream = self.debug.get(robot, [])
        for d in stream:
            for c in d.changes:
                if c.what != what:
                    continue
                key = (c.tick, c.old, c.new)
                if key in seen:
                    continue
                seen.add(key)
                out.append((c.sim_time, c.old, c.new))
        if out:
            return sorted(out, key=lambda c: c[0])
        last = None
        for d in stream:
            value = self.value(d, what)
            if last is not None and value != last:
                out.append((d.sim_time, last, value))
            last = value
        return out

    @staticmethod
    def value(debug: Any, what: str) -> str:
        return (debug.behaviour_state if what == "state" else getattr(debug, what, "")) or ""

    def sequence(self, robot: str, what: str = "state", start: float = 0.0,
                 stop: float | None = None) -> list[tuple[float, str]]:
        """(time, value) of what the robot held from `start` to `stop`: its value at
        `start` then each new value."""
        stop = self.end if stop is None else stop
        first = self.value_at(robot, what, start)
        seq = [(start, first)] if first else []
        for t, _, new in self.changes(robot, what):
            if start < t <= stop + 1e-9:
                if not seq or seq[-1][1] != new:
                    seq.append((t, new))
        return seq

    def value_at(self, robot: str, what: str, t: float) -> str:
        """What the robot held at `t`: the last change at or before it, else its first
        reported value (the state it started in)."""
        changes = self.changes(robot, what)
        value = ""
        for ct, old, new in changes:
            if ct <= t + 1e-9:
                value = new
            elif not value:
                value = old
                break
        if not value:
            stream = self.debug.get(robot, [])
            before = [d for d in stream if d.sim_time <= t + 1e-9]
            pick = before[-1] if before else (stream[0] if stream else None)
            value = self.value(pick, what) if pick is not None else ""
        return value

    def robots(self) -> list[str]:
        names = set(self.debug)
        for s in self.samples[:1]:
            names.update(s.robots)
        return sorted(names)


def timeline_of(log: MatchLog, rules: RulePreset, frame_team: int) -> Timeline:
    """The Timeline of a read MCAP log (first half: team 0 attacks +x)."""
    flip = not frames.attacks_positive_x(frame_team, True)
    tl = Timeline(rules=rules, frame_team=frame_team)

    def point(p) -> tuple[float, float]:
        return (-p[0], -p[1]) if flip else (p[0], p[1])

    def pose(p) -> tuple[float, float, float]:
        return frames.pose_field_to_team(tuple(p), not flip)

    for m in log.messages:
        if m.topic == TOPIC_WORLD_STATE:
            w = m.message
            robots = {robot_name(r.team, r.number): RobotSample(pose(r.pose_field), r.fallen, r.alive)
                      for r in w.robots}
            tl.samples.append(WorldSample(w.sim_time, point(w.ball_position), robots))
            tl.end = max(tl.end, w.sim_time)
        elif m.topic == TOPIC_EVENTS:
            tl.events.append(m.message)
            tl.end = max(tl.end, m.message.sim_time)
        elif is_debug_topic(m.topic):
            d = m.message
            tl.debug.setdefault(robot_name(d.team, d.number), []).append(d)
    tl.samples.sort(key=lambda s: s.t)
    tl.events.sort(key=lambda e: e.sim_time)
    for stream in tl.debug.values():
        stream.sort(key=lambda d: d.sim_time)
    return tl
