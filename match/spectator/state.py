"""What the spectator shows at one moment (a Snapshot), and where snapshots come from:
a Timeline over a match log (replay: any time, by bisection) or a LiveMailbox fed by
zenoh callbacks (live: the latest of everything; older world states are dropped)."""
from __future__ import annotations

import bisect
import threading
from collections import deque
from dataclasses import dataclass, field

import msgspec

from match.recording.event_view import view_event
from match.recording.gc_packets import gc_record
from match.recording.reader import MatchLog, read_log
from match.recording.schemas import (
    TOPIC_EVENTS,
    TOPIC_GC,
    TOPIC_TEAM_MESSAGES,
    TOPIC_WORLD_STATE,
    Delivery,
    Event,
    FrameDecodeError,
    GcPacketRecord,
    MatchInfo,
    RobotDebug,
    TeamMessageRecord,
    WorldStateFrame,
    decode_msgpack,
    is_debug_topic,
)
from match.world.wifi import WifiCounters

MESSAGE_SHOW_S = 0.6     # a team message stays drawn this long after it was sent
DEBUG_STALE_S = 2.0      # a robot's debug state older than this is not drawn
RECENT_EVENTS = 6


@dataclass
class Snapshot:
    sim_time: float
    world: WorldStateFrame | None = None
    gc: GcPacketRecord | None = None
    debug: dict[tuple[int, int], RobotDebug] = field(default_factory=dict)
    messages: list[TeamMessageRecord] = field(default_factory=list)
    events: list[Event] = field(default_factory=list)
    goals: tuple[int, int] = (0, 0)     # from goal events up to sim_time


class _WifiOnly(msgspec.Struct):
    wifi: WifiCounters | None = None


def messages_from_wifi(previous, current, sim_time: float) -> list[TeamMessageRecord]:
    """Team messages as the WiFi emulator's per-link counters show them between two world
    states (the world publishes counters, not each message): one record per sender with
    the receivers whose link delivered or lost something since `previous`."""
    if current is None:
        return []
    before = {(l.team, l.sender, l.receiver): l for l in previous.links} if previous else {}
    by_sender: dict[tuple[int, int], list[Delivery]] = {}
    for link in current.links:
        old = before.get((link.team, link.sender, link.receiver))
        delivered = link.delivered - (old.delivered if old else 0)
        lost = link.lost - (old.lost if old else 0)
        over = link.over_budget - (old.over_budget if old else 0)
        if previous is None:     # the first frame: counts since the start are not news
            continue
        fates = (["over_budget"] if over > 0 else []) + \
            (["delivered"] if delivered > 0 else []) + (["lost"] if lost > 0 else [])
        for fate in fates:
            by_sender.setdefault((link.team, link.sender), []).append(Delivery(link.receiver, fate))
    return [TeamMessageRecord(sim_time=sim_time, team=team, sender=sender, msg_id=-1,
                              size_bytes=0, deliveries=deliveries)
            for (team, sender), deliveries in sorted(by_sender.items())]


class _Series:
    """Messages of one topic sorted by time, for bisection."""

    def __init__(self) -> None:
        self.times: list[float] = []
        self.items: list = []

    def add(self, t: float, item) -> None:
        self.times.append(t)
        self.items.append(item)

    def sort(self) -> None:
        order = sorted(range(len(self.times)), key=lambda i: self.times[i])
        self.times = [self.times[i] for i in order]
        self.items = [self.items[i] for i in order]

    def index_at(self, t: float) -> int:
        """Index of the last item at or before t, -1 if none."""
        return bisect.bisect_right(self.times, t + 1e-9) - 1

    def at(self, t: float):
        i = self.index_at(t)
        return self.items[i] if i >= 0 else None


class Timeline:
    """Random access into a match log by simulated time."""

    def __init__(self, log: MatchLog) -> None:
        self.log = log
        self.info: MatchInfo | None = log.info
        self.world = _Series()
        self.gc = _Series()
        self.debug: dict[tuple[int, int], _Series] = {}
        self.messages = _Series()
        self.events = _Series()
        for m in log.messages:
            t = m.log_time
            if m.topic == TOPIC_WORLD_STATE:
                self.world.add(t, m.raw)
            elif m.topic == TOPIC_GC:
                self.gc.add(t, m.message)
            elif m.topic == TOPIC_TEAM_MESSAGES:
                self.messages.add(t, m.message)
            elif m.topic == TOPIC_EVENTS:
                self.events.add(t, m.message)
            elif is_debug_topic(m.topic):
                d: RobotDebug = m.message  # type: ignore[assignment]
                self.debug.setdefault((d.team, d.number), _Series()).add(t, d)
        for s in (self.world, self.gc, self.messages, self.events, *self.debug.values()):
            s.sort()
        if not self.messages.times:
            self._messages_from_wifi()
        views = [view_event(e) for e in self.events.items]
        self._goal_times = [(v.sim_time, v.team) for v in views
                            if v.kind == "goal" and v.team in (0, 1)]

    def _messages_from_wifi(self) -> None:
        """No message records in the log: the world's WiFi counters tell the same story."""
        previous = None
        wifi_only = msgspec.json.Decoder(_WifiOnly)
        for t, raw in zip(self.world.times, self.world.items):
            # decode only the counters, and keep nothing: frames stay lazy
            wifi = wifi_only.decode(raw.data).wifi if hasattr(raw, "data") else raw.wifi
            if wifi is None:
                continue
            for record in messages_from_wifi(previous, wifi, t):
                self.messages.add(t, record)
            previous = wifi

    @staticmethod
    def from_path(path) -> "Timeline":
        return Timeline(read_log(path, lazy_topics=frozenset({TOPIC_WORLD_STATE})))

    @property
    def start(self) -> float:
        return self.world.times[0] if self.world.times else 0.0

    @property
    def end(self) -> float:
        ends = [s.times[-1] for s in (self.world, self.gc, self.events) if s.times]
        return max(ends) if ends else 0.0

    def world_at(self, t: float) -> WorldStateFrame | None:
        raw = self.world.at(t)
        if raw is None:
            return None
        return raw.get() if hasattr(raw, "get") else raw

    def snapshot_at(self, t: float) -> Snapshot:
        debug = {}
        for key, series in self.debug.items():
            i = series.index_at(t)
            if i >= 0 and t - series.times[i] <= DEBUG_STALE_S:
                debug[key] = series.items[i]
        lo = bisect.bisect_right(self.messages.times, t - MESSAGE_SHOW_S)
        hi = self.messages.index_at(t) + 1
        ev_hi = self.events.index_at(t) + 1
        goals = [0, 0]
        for gt, team in self._goal_times:
            if gt <= t + 1e-9:
                goals[team] += 1
        return Snapshot(sim_time=t, world=self.world_at(t), gc=self.gc.at(t), debug=debug,
                        messages=self.messages.items[lo:hi],
                        events=self.events.items[max(0, ev_hi - RECENT_EVENTS):ev_hi],
                        goals=(goals[0], goals[1]))


class LiveMailbox:
    """Latest state of a running match. Zenoh callbacks only store bytes (cheap, so the
    match is never held up); decoding happens when the spectator draws. A world state
    that arrives before the last one was drawn replaces it: that is the frame dropping."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._world: bytes | None = None
        self._gc: bytes | None = None
        self._gc_time = 0.0
        self._debug: dict[str, bytes] = {}
        self._events: deque[bytes] = deque(maxlen=256)
        self._messages: deque[bytes] = deque(maxlen=512)
        self.received_world = 0
        self.dropped_world = 0
        self.decode_errors: dict[str, int] = {}
        self.last_decode_error = ""
        self.info: MatchInfo | None = None
        self._snapshot = Snapshot(sim_time=0.0)
        self._goal_events: list = []
        self._recent_messages: list[TeamMessageRecord] = []
        self._recent_events: list[Event] = []
        self._last_wifi = None

    # ---- called from zenoh threads: store and return
    def put_world(self, payload: bytes) -> None:
        with self._lock:
            if self._world is not None:
                self.dropped_world += 1
            self._world = payload
            self.received_world += 1

    def put_gc(self, payload: bytes) -> None:
        with self._lock:
            self._gc = payload

    def put_debug(self, key: str, payload: bytes) -> None:
        with self._lock:
            self._debug[key] = payload

    def put_event(self, payload: bytes) -> None:
        with self._lock:
            self._events.append(payload)

    def put_team_message(self, payload: bytes) -> None:
        with self._lock:
            self._messages.append(payload)

    # ---- called from the drawing thread
    def _decode(self, kind: str, payload: bytes, struct_type: type):
        try:
            return decode_msgpack(payload, struct_type)
        except FrameDecodeError as exc:
            self.decode_errors[kind] = self.decode_errors.get(kind, 0) + 1
            self.last_decode_error = str(exc)
            return None

    def snapshot(self) -> Snapshot:
        with self._lock:
            world, self._world = self._world, None
            gc, self._gc = self._gc, None
            debug, self._debug = self._debug, {}
            events = list(self._events)
            self._events.clear()
            messages = list(self._messages)
            self._messages.clear()
        snap = self._snapshot
        if world is not None:
            frame = self._decode("world/state", world, WorldStateFrame)
            if frame is not None:
                snap.world = frame
                snap.sim_time = frame.sim_time
                if frame.wifi is not None:
                    self._recent_messages += messages_from_wifi(self._last_wifi, frame.wifi,
                                                                frame.sim_time)
                    self._last_wifi = frame.wifi
        if gc is not None:
            snap.gc = gc_record(snap.sim_time, gc)
        for payload in debug.values():
            d = self._decode("debug", payload, RobotDebug)
            if d is not None:
                snap.debug[(d.team, d.number)] = d
        for payload in events:
            e = self._decode("events", payload, Event)
            if e is not None:
                self._recent_events = (self._recent_events + [e])[-RECENT_EVENTS:]
                v = view_event(e)
                if v.kind == "goal" and v.team in (0, 1):
                    self._goal_events.append(v)
        for payload in messages:
            m = self._decode("team/messages", payload, TeamMessageRecord)
            if m is not None:
                self._recent_messages.append(m)
        t = snap.sim_time
        self._recent_messages = [m for m in self._recent_messages if t - m.sim_time <= MESSAGE_SHOW_S]
        snap.messages = list(self._recent_messages)
        snap.events = list(self._recent_events)
        snap.debug = {k: d for k, d in snap.debug.items() if t - d.sim_time <= DEBUG_STALE_S}
        goals = [0, 0]
        for e in self._goal_events:
            goals[e.team] += 1  # type: ignore[index]
        snap.goals = (goals[0], goals[1])
        return snap
