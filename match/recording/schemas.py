"""The match log's messages: one msgspec Struct per channel, the single definition.

The same Structs travel over zenoh as msgpack (docs/architecture.md, key space) and land in the MCAP
log as JSON with a JSON Schema per channel generated from them, so Foxglove and other
tools can open the log. Units SI, world frame (origin at the centre spot, x towards the
goal team 0 attacks in the first half, y left, z up), times in simulated seconds.

| MCAP topic                 | zenoh key (under spl/<match-id>/)  | Struct                       |
|----------------------------|------------------------------------|------------------------------|
| /match/info                | match/info (queryable)             | MatchInfo                    |
| /world/state               | world/state (30 Hz)                | WorldState (match/messages)  |
| /gc/data                   | gc/data (official packet bytes)    | GcPacketRecord               |
| /robot/<team>/<n>/debug    | robot/<team>/<n>/debug (<=10 Hz)   | RobotDebug                   |
| /team/messages             | team/messages (optional)           | TeamMessageRecord            |
| /events                    | events                             | Event (match/messages)       |
The world model (MJB) is an attachment `world_model.mjb` (zenoh: the world/model queryable);
the summary an attachment `summary.json` and a metadata record `summary`.
"""
from __future__ import annotations

import json
from typing import Any, Literal

import msgspec

from match.messages import Event, RobotState, WorldState
from robots.representations import StateChange

SCHEMA_VERSION = 1

# --------------------------------------------------------------------------- match info


class TeamEntry(msgspec.Struct, frozen=True):
    index: int                 # 0 home, 1 away (RobotId.team)
    team_number: int           # the SPL team number in GameController packets
    name: str
    color: str                 # SPL jersey colour name: blue, red, yellow, black, ...


class RobotEntry(msgspec.Struct, frozen=True):
    team: int
    number: int


class MatchInfo(msgspec.Struct, frozen=True):
    match_id: str
    teams: list[TeamEntry]
    robots: list[RobotEntry]
    preset: str = "current"
    seed: int = 0
    half_duration_s: float = 600.0
    message_budget: int | None = None
    field_length_m: float = 9.0
    field_width_m: float = 6.0
    schema_version: int = SCHEMA_VERSION


# --------------------------------------------------------------------------- world state
# The world process's own Structs (match/messages.py) are the bus format of world/state and
# events; the log records them as they are, so log, bus and spectator share one definition.
# WorldState: tick, sim_time, qpos (the whole model's, for mj_kinematics on a copy of the
# model), ball_position, ball_velocity, robots (team, number, pose_field, fallen, alive,
# limp), wifi (per-team and per-link counters: sent, delivered, lost, over budget).
WorldStateFrame = WorldState
BusRobotState = RobotState

# --------------------------------------------------------------------------- GameController


class GcPacketRecord(msgspec.Struct, frozen=True):
    """A RoboCupGameControlData packet: the official bytes (base64) and, where it
    decoded, its fields as JSON (gamecontroller.wire names, enums by name)."""
    sim_time: float
    raw_b64: str
    decoded: dict[str, Any] | None = None
    decode_error: str | None = None


# --------------------------------------------------------------------------- robot debug


# One change of a robot's role, behaviour state, sub-state or head action, at the robot's
# control tick: the robot's own record (robots/representations.py), logged as it is.
BehaviourChange = StateChange


class RobotDebug(msgspec.Struct, frozen=True):
    """What a robot believes and decided, published by its process for the spectator and
    recorder (10 Hz). Beliefs are in the world frame (the robot's team frame converted by
    the sender). `changes` holds every behaviour change since the previous message, so a
    sequence of states is exact, not sampled."""
    sim_time: float
    team: int
    number: int
    role: str = ""
    behaviour_state: str = ""
    sub_state: str = ""
    head_action: str = ""
    intention: str = ""
    decision: dict[str, Any] = {}                 # the values that decided, e.g. shouldClear's step
    changes: list[BehaviourChange] = []
    time_to_ball: float | None = None             # s, what the robot tells its team
    fallen: bool = False
    penalized: bool = False
    pose_field_belief: tuple[float, float, float] | None = None  # x, y, theta
    pose_uncertainty_m: float | None = None
    ball_field_belief: tuple[float, float] | None = None
    ball_age_s: float | None = None
    team_ball_field: tuple[float, float] | None = None
    head_yaw: float | None = None     # rad, commanded, for the field-of-view overlay
    active_motion: str = ""
    # the robot filter's tracks: (x, y) robot frame (m), side (teammate / opponent /
    # unknown), age (s since last seen); robot-relative, so a log can place them through
    # the robot's true pose and judge the filter apart from the localisation
    robots_rel: list[tuple[float, float, str, float]] = []


# --------------------------------------------------------------------------- team messages

MessageFate = Literal["delivered", "lost", "over_budget", "oversize"]


class Delivery(msgspec.Struct, frozen=True):
    receiver: int              # jersey number of the teammate
    fate: MessageFate
    latency_s: float = 0.0


class TeamMessageRecord(msgspec.Struct, frozen=True):
    """One team message as the WiFi emulator handled it: one fate per teammate
    (over-budget and oversize messages carry that fate for every receiver)."""
    sim_time: float            # when it was sent
    team: int
    sender: int
    msg_id: int                # per-sender sequence number
    size_bytes: int
    deliveries: list[Delivery]
    payload_b64: str = ""


# --------------------------------------------------------------------------- events
# Event (match/messages.py): tick, sim_time, kind, team, number, data. The world emits its
# own kinds and forwards the GameController's (their reason in data["reason"]). The kinds
# the summary and the spectator understand, with the synonyms in use:
EVENT_KINDS: tuple[str, ...] = (
    "state",            # game state changed (GameController)
    "set_play",
    "goal",             # data {team: scoring team index}, number = scorer if known
    "penalty",          # data {robot: "<team>/<n>", penalty: name, seconds}
    "unpenalized",      # data {robot}
    "fall", "getup",    # team, number
    "process_death",    # team, number
    "process_restart",
    "role_change",      # team, number; data {role_from, role_to}; tick: the robot's
    "behaviour_change",  # team, number; data {what: state|sub_state|head_action, from, to}
)
EVENT_SYNONYMS = {"unpenalize": "unpenalized", "robot_dead": "process_death",
                  "robot_revived": "process_restart"}

# --------------------------------------------------------------------------- channels

TOPIC_INFO = "/match/info"
TOPIC_WORLD_STATE = "/world/state"
TOPIC_GC = "/gc/data"
TOPIC_TEAM_MESSAGES = "/team/messages"
TOPIC_EVENTS = "/events"
DEBUG_TOPIC_PREFIX = "/robot/"


def debug_topic(team: int, number: int) -> str:
    return f"/robot/{team}/{number}/debug"


def is_debug_topic(topic: str) -> bool:
    parts = topic.split("/")
    return len(parts) == 5 and parts[1] == "robot" and parts[4] == "debug"


SCHEMA_NAMES: dict[type, str] = {
    MatchInfo: "spl.MatchInfo",
    WorldStateFrame: "spl.WorldStateFrame",
    GcPacketRecord: "spl.GcPacket",
    RobotDebug: "spl.RobotDebug",
    TeamMessageRecord: "spl.TeamMessage",
    Event: "spl.Event",
}

_FIXED_TOPICS: dict[str, type] = {
    TOPIC_INFO: MatchInfo,
    TOPIC_WORLD_STATE: WorldStateFrame,
    TOPIC_GC: GcPacketRecord,
    TOPIC_TEAM_MESSAGES: TeamMessageRecord,
    TOPIC_EVENTS: Event,
}


class UnknownTopicError(ValueError):
    pass


def struct_for_topic(topic: str) -> type:
    """The message Struct of an MCAP topic, or an error naming the allowed topics."""
    if topic in _FIXED_TOPICS:
        return _FIXED_TOPICS[topic]
    if is_debug_topic(topic):
        return RobotDebug
    raise UnknownTopicError(
        f"topic {topic!r}: unknown; allowed: {sorted(_FIXED_TOPICS)} and /robot/<team>/<n>/debug")


def json_schema(struct_type: type) -> bytes:
    """The JSON Schema (draft 2020-12) of a channel's Struct, as the MCAP schema record."""
    schema = msgspec.json.schema(struct_type)
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = SCHEMA_NAMES[struct_type]
    return json.dumps(schema, sort_keys=True).encode()


# msgpack over zenoh, JSON in the log: one encoder/decoder per type, built once.
_MSGPACK_ENCODER = msgspec.msgpack.Encoder()
_JSON_ENCODER = msgspec.json.Encoder()
_MSGPACK_DECODERS: dict[type, msgspec.msgpack.Decoder] = {}
_JSON_DECODERS: dict[type, msgspec.json.Decoder] = {}


class FrameDecodeError(ValueError):
    """A frame that does not decode as its Struct (names the type and why)."""


def encode_msgpack(message: msgspec.Struct) -> bytes:
    return _MSGPACK_ENCODER.encode(message)


def _decode(data: bytes, struct_type: type, cache: dict, make_decoder, what: str):
    decoder = cache.get(struct_type)
    if decoder is None:
        decoder = cache[struct_type] = make_decoder(struct_type)
    try:
        return decoder.decode(data)
    except (msgspec.DecodeError, msgspec.ValidationError) as exc:
        raise FrameDecodeError(f"{struct_type.__name__} {what} of {len(data)} bytes: {exc}") from None


def decode_msgpack(data: bytes, struct_type: type):
    return _decode(data, struct_type, _MSGPACK_DECODERS, msgspec.msgpack.Decoder, "frame")


def encode_json(message: msgspec.Struct) -> bytes:
    return _JSON_ENCODER.encode(message)


def decode_json(data: bytes, struct_type: type):
    return _decode(data, struct_type, _JSON_DECODERS, msgspec.json.Decoder, "JSON")
