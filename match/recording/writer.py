"""The MCAP match log writer.

Written as the match runs, so that a match killed at any moment (even SIGKILL) leaves a
log readable up to its last complete message: chunking is off (a chunk is only written
when it is full, so an open chunk would die with the process) and the file is flushed to
the OS after every record (the OS keeps what it was given when the process dies; only a
power cut needs fsync). The price is no compression: about 3.5 KB per world state of 14
robots as JSON. A clean `close()` appends the summary (an attachment, a metadata record
and `<log>.summary.json` beside the log) and MCAP's summary section with indexes.

Messages are JSON with a JSON Schema per channel (schemas.py), so Foxglove opens the log.
Log time is simulated time in nanoseconds; publish time is the wall clock.
"""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass
from pathlib import Path

import msgspec
import mujoco
from mcap.writer import CompressionType, Writer

from match.recording.gc_packets import gc_record
from match.recording.model_layout import round_world_state
from match.recording.model_blob import MODEL_ATTACHMENT, MODEL_MEDIA_TYPE, model_to_bytes
from match.recording.schemas import (
    SCHEMA_NAMES,
    TOPIC_EVENTS,
    TOPIC_GC,
    TOPIC_INFO,
    TOPIC_TEAM_MESSAGES,
    TOPIC_WORLD_STATE,
    Event,
    GcPacketRecord,
    MatchInfo,
    RobotDebug,
    TeamMessageRecord,
    WorldStateFrame,
    debug_topic,
    encode_json,
    json_schema,
    struct_for_topic,
)
from match.recording.summary import MatchSummary, SummaryBuilder, summary_json

PROFILE = ""                        # no ROS profile: plain JSON channels
SUMMARY_ATTACHMENT = "summary.json"
SUMMARY_METADATA = "summary"
MATCH_METADATA = "match"


def summary_path_for(log_path: str | Path) -> Path:
    """`match.mcap` -> `match.summary.json`, beside the log."""
    p = Path(log_path)
    return p.with_name(p.stem + ".summary.json")


def _ns(seconds: float) -> int:
    return max(0, int(round(seconds * 1e9)))


class LogClosedError(RuntimeError):
    pass


@dataclass
class WriterParams:
    flush_every_message: bool = True    # False: caller flushes (e.g. once per tick)
    write_summary_json: bool = True


class MatchLogWriter:
    """Thread-safe: zenoh callbacks of a recorder may call it from several threads."""

    def __init__(self, path: str | Path, info: MatchInfo, model: mujoco.MjModel | None = None,
                 params: WriterParams | None = None) -> None:
        self.path = Path(path)
        self.params = params or WriterParams()
        self._file = open(self.path, "wb")
        self._mcap = Writer(self._file, use_chunking=False, compression=CompressionType.NONE)
        self._mcap.start(profile=PROFILE, library="spl-match recording")
        self._schemas: dict[type, int] = {}
        self._channels: dict[str, int] = {}
        self._lock = threading.Lock()
        self._closed = False
        self._summary = SummaryBuilder()
        self._roles: dict[tuple[int, int], str] = {}
        self.summary: MatchSummary | None = None
        self.info = info
        self.has_model = False
        if model is not None:
            self.attach_model(model)
        self._mcap.add_metadata(MATCH_METADATA, {"match_id": info.match_id,
                                                 "info_json": encode_json(info).decode()})
        self._write(TOPIC_INFO, info, 0.0)

    def attach_model(self, model: mujoco.MjModel) -> None:
        """The world model, for replay (an attachment: it may come after the first messages)."""
        blob = model_to_bytes(model)
        with self._lock:
            if self._closed:
                raise LogClosedError(f"match log {self.path}: already closed")
            self._mcap.add_attachment(create_time=time.time_ns(), log_time=0,
                                      name=MODEL_ATTACHMENT, media_type=MODEL_MEDIA_TYPE, data=blob)
            self._file.flush()
            self.has_model = True

    # ------------------------------------------------------------------ channels
    def _channel(self, topic: str, struct_type: type) -> int:
        channel = self._channels.get(topic)
        if channel is None:
            schema = self._schemas.get(struct_type)
            if schema is None:
                schema = self._schemas[struct_type] = self._mcap.register_schema(
                    name=SCHEMA_NAMES[struct_type], encoding="jsonschema",
                    data=json_schema(struct_type))
            channel = self._channels[topic] = self._mcap.register_channel(
                topic=topic, message_encoding="json", schema_id=schema)
        return channel

    def _write(self, topic: str, message: msgspec.Struct, sim_time: float) -> None:
        expected = struct_for_topic(topic)
        if not isinstance(message, expected):
            raise TypeError(f"topic {topic}: got {type(message).__name__}, "
                            f"expected {expected.__name__}")
        data = encode_json(message)
        with self._lock:
            if self._closed:
                raise LogClosedError(f"match log {self.path}: already closed")
            channel = self._channel(topic, expected)
            self._mcap.add_message(channel_id=channel, log_time=_ns(sim_time), data=data,
                                   publish_time=time.time_ns())
            self._summary.add(topic, message)
            if self.params.flush_every_message:
                self._file.flush()

    # ------------------------------------------------------------------ per channel
    def world_state(self, frame: WorldStateFrame, round_qpos: bool = True) -> None:
        if round_qpos:
            frame = round_world_state(frame)
        self._write(TOPIC_WORLD_STATE, frame, frame.sim_time)

    def gc_packet(self, sim_time: float, raw: bytes, decoded: dict | None = None) -> GcPacketRecord:
        record = gc_record(sim_time, raw, decoded)
        self._write(TOPIC_GC, record, sim_time)
        return record

    def gc_record(self, record: GcPacketRecord) -> None:
        self._write(TOPIC_GC, record, record.sim_time)

    def robot_debug(self, debug: RobotDebug) -> None:
        """Also logs an event for each behaviour change the message carries (role_change,
        behaviour_change, with the robot's tick), so handoffs and state sequences are
        findable in the log; a robot that reports no changes gets a role_change event
        when its role differs from its last one."""
        self._write(debug_topic(debug.team, debug.number), debug, debug.sim_time)
        key = (debug.team, debug.number)
        previous = self._roles.get(key)
        self._roles[key] = debug.role
        for c in debug.changes:
            if c.what == "role" and not c.old:
                continue                  # the first role a robot reports is no change
            kind = "role_change" if c.what == "role" else "behaviour_change"
            data = ({"role_from": c.old, "role_to": c.new} if c.what == "role"
                    else {"what": c.what, "from": c.old, "to": c.new})
            self.event(Event(tick=c.tick, sim_time=c.sim_time, kind=kind, team=debug.team,
                             number=debug.number, data={**data, "reason": "robot decision"}))
        if not debug.changes and previous is not None and debug.role != previous:
            self.event(Event(tick=-1, sim_time=debug.sim_time, kind="role_change", team=debug.team,
                             number=debug.number,
                             data={"role_from": previous, "role_to": debug.role,
                                   "reason": "robot debug state"}))

    def team_message(self, record: TeamMessageRecord) -> None:
        self._write(TOPIC_TEAM_MESSAGES, record, record.sim_time)

    def event(self, event: Event) -> None:
        self._write(TOPIC_EVENTS, event, event.sim_time)

    def flush(self) -> None:
        with self._lock:
            if not self._closed:
                self._file.flush()

    # ------------------------------------------------------------------ end
    def close(self) -> MatchSummary:
        """Append the summary and MCAP's summary section; idempotent."""
        with self._lock:
            if self._closed:
                assert self.summary is not None
                return self.summary
            self._closed = True
            summary = self._summary.summary(complete=True)
            blob = summary_json(summary)
            self._mcap.add_attachment(create_time=time.time_ns(),
                                      log_time=_ns(self._summary.end_time),
                                      name=SUMMARY_ATTACHMENT, media_type="application/json",
                                      data=blob)
            self._mcap.add_metadata(SUMMARY_METADATA, {"json": blob.decode()})
            self._mcap.finish()
            self._file.flush()
            self._file.close()
            if self.params.write_summary_json:
                summary_path_for(self.path).write_bytes(blob)
            self.summary = summary
            return summary

    def __enter__(self) -> "MatchLogWriter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
