"""The world's link to those who watch the match: events (zenoh `events` and the JSON-lines
event log), progress lines for the conductor (stdout), and the streams only a spectator or
a recorder reads (`clock` every tick, `world/state` at 30 Hz, `team/messages` with each
message's fate), built and put only while someone subscribes (docs/architecture.md)."""
from __future__ import annotations

import base64
import json
import math
from typing import Any, TextIO

import msgspec
import zenoh

from match.keys import Keys
from match.messages import Clock, Event, RobotState, WorldState, encode as encode_msg
from match.world.ids import RobotId
from robots.interface import CONTROL_DT

STATE_RATE = 30.0             # Hz, world/state (docs/architecture.md, key space)


class Interest:
    """Whether anyone subscribes to a publisher's key, kept current by a zenoh matching
    listener (a spectator may attach at any time): what only a spectator or a recorder
    reads (clock, world/state, team/messages) is neither built nor put while nobody does."""

    def __init__(self, pub: Any) -> None:
        self._pub = pub
        self.matching = False
        self._listener = pub.declare_matching_listener(self._changed)
        self.refresh()   # after the listener: a change from here on is reported

    def _changed(self, status: Any) -> None:
        self.matching = bool(status.matching)

    def refresh(self) -> None:
        self.matching = bool(self._pub.matching_status.matching)

    def close(self) -> None:
        self._listener.undeclare()


class ObserverLink:
    def __init__(self, keys: Keys, session: zenoh.Session, world: Any, wifi: Any,
                 event_log: TextIO | None = None, progress: TextIO | None = None) -> None:
        self.world = world
        self.wifi = wifi
        self.event_log = event_log
        self.progress = progress
        self.events: list[Event] = []
        self._team_seq: dict[tuple[int, int], int] = {}
        self._last_state_slot = -1
        block = zenoh.CongestionControl.BLOCK
        pub = lambda key, cc=block: session.declare_publisher(key, congestion_control=cc, express=True)  # noqa: E731
        self._pub_clock = pub(keys.clock, zenoh.CongestionControl.DROP)
        self._pub_state = pub(keys.world_state)
        self._pub_events = pub(keys.events)
        self._pub_team_messages = pub(keys.team_messages)
        self._interest = {name: Interest(p) for name, p in (
            ("clock", self._pub_clock), ("state", self._pub_state), ("team_messages", self._pub_team_messages))}

    def state_subscribed(self) -> bool:
        """Someone (a recorder) subscribes to `world/state` now."""
        return bool(self._pub_state.matching_status.matching)

    def refresh(self) -> None:
        for interest in self._interest.values():
            interest.refresh()

    def close(self) -> None:
        for interest in self._interest.values():
            interest.close()

    # ---- events and progress --------------------------------------------------------
    def event(self, kind: str, rid: RobotId | None, data: dict) -> Event:
        return Event(tick=self.world.tick, sim_time=self.world.sim_time, kind=kind,
                     team=rid.team if rid else None, number=rid.number if rid else None, data=data)

    def emit(self, event: Event) -> None:
        self.events.append(event)
        self._pub_events.put(encode_msg(event))
        if self.event_log is not None:
            self.event_log.write(msgspec.json.encode(event).decode() + "\n")
            self.event_log.flush()

    def line(self, obj: dict) -> None:
        if self.progress is not None:
            self.progress.write(json.dumps(obj) + "\n")
            self.progress.flush()

    # ---- the streams built only while subscribed ------------------------------------
    def publish_clock_and_state(self, k: int, truths: dict, robots: Any) -> None:
        """`clock` for tick k; `world/state` on the first tick of each 1/30 s slot, with
        each robot's liveness from `robots` (match/world/robot_link.py RobotLink)."""
        if self._interest["clock"].matching:
            self._pub_clock.put(encode_msg(Clock(tick=k, sim_time=self.world.sim_time)))
        slot = math.floor(self.world.sim_time * STATE_RATE + 1e-9)
        if slot == self._last_state_slot:
            return
        self._last_state_slot = slot
        if not self._interest["state"].matching:
            return   # the whole model's qpos, the robots and the WiFi counters: for nobody
        ball = self.world.ball_truth()
        slots = robots.slots
        states = [RobotState(team=rid.team, number=rid.number, pose_field=tuple(truths[rid].pose_field),
                             fallen=bool(truths[rid].fallen), alive=slots[rid].alive,
                             limp=not slots[rid].alive)
                  for rid in robots.sorted_ids]
        self._pub_state.put(encode_msg(WorldState(
            tick=k, sim_time=self.world.sim_time, qpos=self.world.data.qpos.tolist(),
            ball_position=tuple(ball.position), ball_velocity=tuple(ball.velocity), robots=states,
            wifi=self.wifi.counters())))

    def record_team_message(self, team: int, number: int, data: bytes, fates: list) -> None:
        """The recorder's view of one message: its fate at each teammate."""
        from match.recording.schemas import Delivery, TeamMessageRecord
        seq = self._team_seq.get((team, number), 0)
        self._team_seq[(team, number)] = seq + 1
        if not self._interest["team_messages"].matching:
            return   # numbered all the same: a recorder that attaches later sees the true ids
        record = TeamMessageRecord(
            sim_time=self.world.sim_time, team=team, sender=number, msg_id=seq, size_bytes=len(data),
            deliveries=[Delivery(receiver=r, fate=f, latency_s=d * CONTROL_DT) for r, f, d in fates],
            payload_b64=base64.b64encode(data).decode())
        self._pub_team_messages.put(encode_msg(record))
