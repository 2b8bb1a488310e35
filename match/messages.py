"""World-side message schemas on the zenoh bus (msgspec Structs as msgpack; docs/architecture.md).

Robot-side frames (SensorFrame, ActuatorFrame) live in robots/interface.py; team messages
are robots/comm/team_message.py bytes; GameController packets are the official layout.
"""
from __future__ import annotations

from typing import Any

import msgspec

from match.world.wifi import WifiCounters


class Clock(msgspec.Struct, frozen=True):
    tick: int
    sim_time: float


class RobotHello(msgspec.Struct, frozen=True):
    """A robot process announces itself once its input subscriber is declared."""
    team: int
    number: int
    pid: int


class Event(msgspec.Struct, frozen=True):
    tick: int
    sim_time: float
    kind: str                      # match_start, robot_dead, robot_revived, frame_rejected, fall, ...
    team: int | None = None
    number: int | None = None
    data: dict[str, Any] = {}


class RobotState(msgspec.Struct, frozen=True):
    team: int
    number: int
    pose_field: tuple[float, float, float]
    fallen: bool
    alive: bool
    limp: bool


class WorldState(msgspec.Struct, frozen=True):
    """At 30 Hz for the spectator and recorder: `qpos` of the whole model (replay it on a
    copy of the model with mj_kinematics) plus a per-robot summary and the ball."""
    tick: int
    sim_time: float
    qpos: list[float]
    ball_position: tuple[float, float, float]
    ball_velocity: tuple[float, float, float]
    robots: list[RobotState]
    wifi: WifiCounters | None = None


_encoder = msgspec.msgpack.Encoder()


def encode(msg: msgspec.Struct) -> bytes:
    return _encoder.encode(msg)


def decoder(kind: type) -> msgspec.msgpack.Decoder:
    return msgspec.msgpack.Decoder(kind)
