"""The world's link to the robots: each tick's inputs out on every live robot's prefix (the
team messages the WiFi delivers now, the GameController packet, the sensor frame), their
outputs in (hello, actuator frames, team messages, GameController returns; each checked, a
bad one rejected with its reason and counted as silence), and each robot's liveness: joined
on hello (a restarted robot: stiff again), dead when silent past the dead timeout (limp, an
event, the referee told through `alive`)."""
from __future__ import annotations

import functools
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import msgspec
import zenoh

from match.keys import Keys
from match.messages import RobotHello, decoder
from match.world.ids import RobotId
from match.world.inbox import Inbox
from match.world.observer_link import ObserverLink
from robots.interface import (CAMERA_EVERY_TICKS, FrameError, decode_actuator_frame, encode, is_camera_tick,
                              validate_actuator_frame)
from robots.nao.joints import NUM_JOINTS

MAX_REJECT_EVENTS = 10        # per robot; later rejections are only counted

_hello_decoder = decoder(RobotHello)


@functools.lru_cache(maxsize=1024)   # the same few keys arrive every tick
def _route(keys: Keys, key: str, robot_ids: frozenset[RobotId]) -> tuple[RobotId, str]:
    """(robot, kind) of a key `robot/<team>/<n>/out/<kind>`; ValueError otherwise. The robot
    is the very RobotId object of `robot_ids` when it is one of them: the world's tables
    then find it by identity, without RobotId's Python-level __eq__ (tens of lookups a tick)."""
    team, number, kind = keys.parse_robot_out(key)
    rid = RobotId(team, number)
    return next((known for known in robot_ids if known == rid), rid), kind


def _check_actuator_frame(frame, expected_tick: int) -> None:
    """validate_actuator_frame, with the usual valid frame passed by a few C builtins
    (min, max, sum) instead of a Python loop over its 50 values; anything else goes through
    validate_actuator_frame for its reason. NaN makes min/max meaningless but the sums NaN."""
    target, stiffness = frame.joint_target, frame.joint_stiffness
    if (frame.tick == expected_tick and len(target) == NUM_JOINTS and len(stiffness) == NUM_JOINTS
            and min(stiffness) >= 0.0 and max(stiffness) <= 1.0
            and min(target) >= -10.0 and max(target) <= 10.0):
        total = sum(stiffness) + sum(target)
        if total == total:
            return
    validate_actuator_frame(frame, expected_tick)


class FrameRejected(ValueError):
    """A robot output the world will not use, with the reason."""


class RobotOutput(msgspec.Struct, frozen=True):   # a Struct: ten and more of them a tick
    rid: RobotId
    kind: str         # actuators, team, gc, hello
    value: Any        # ActuatorFrame, bytes, bytes, RobotHello


def parse_robot_output(keys: Keys, key: str, payload: bytes, expected_tick: int,
                       robot_ids: frozenset[RobotId]) -> RobotOutput:
    """Decode one message a robot published under `robot/<team>/<n>/out/<kind>`;
    FrameRejected naming what is wrong (key, robot, frame field, tick, size)."""
    try:
        rid, kind = _route(keys, key, robot_ids)
    except ValueError as exc:
        raise FrameRejected(str(exc)) from None
    if rid not in robot_ids:
        raise FrameRejected(f"robot: {rid.key}; allowed: {', '.join(r.key for r in sorted(robot_ids))}")
    if kind == "actuators":
        try:
            frame = decode_actuator_frame(payload)
            _check_actuator_frame(frame, expected_tick)
        except FrameError as exc:
            raise FrameRejected(str(exc)) from None
        return RobotOutput(rid, kind, frame)
    if kind in ("team", "gc"):
        if len(payload) > 4096:
            raise FrameRejected(f"{kind}: {len(payload)} bytes; allowed: at most 4096")
        return RobotOutput(rid, kind, bytes(payload))
    if kind == "hello":
        try:
            hello = _hello_decoder.decode(payload)
        except (msgspec.DecodeError, msgspec.ValidationError) as exc:
            raise FrameRejected(f"hello: undecodable ({exc})") from None
        if (hello.team, hello.number) != (rid.team, rid.number):
            raise FrameRejected(f"hello: robot {hello.team}/{hello.number}; allowed: {rid.key} (its key)")
        return RobotOutput(rid, kind, hello)
    raise FrameRejected(f"kind: {kind!r}; allowed: actuators, team, gc, hello")


@dataclass
class RobotSlot:
    rid: RobotId
    alive: bool = False
    pid: int = 0
    fallen: bool = False
    rejected: int = 0
    deaths: int = 0
    hello_pid: int | None = None   # a hello waiting to be admitted at the next tick


class RobotLink:
    def __init__(self, keys: Keys, session: zenoh.Session, world: Any, sensor_source: Any,
                 observers: ObserverLink, dead_timeout: float, stopped: Callable[[], bool]) -> None:
        """`sensor_source`: rid -> SensorFrame; `stopped`: whether the world is asked to stop
        (the wait for a tick's frames ends then)."""
        self.keys = keys
        self.world = world
        self.sensor_source = sensor_source
        self.observers = observers
        self.dead_timeout = dead_timeout
        self._stopped = stopped
        self.slots = {rid: RobotSlot(rid) for rid in world.robot_ids}
        self.robot_ids = frozenset(self.slots)
        self.sorted_ids = sorted(self.slots)
        self.sorted_slots = [(rid, self.slots[rid]) for rid in self.sorted_ids]
        # the order of the sensor frames on each tick of the camera cycle: robots without a
        # camera frame on the tick first. Their frames are ready at once, so the other core
        # starts on robots while the world renders the camera robots' percepts; camera
        # robots first left it idle for that time (7v7, interleaved: RTF 0.96 -> 1.11)
        self._input_order = [sorted(self.slots, key=lambda r: (is_camera_tick(k, r.team, r.number), r))
                             for k in range(CAMERA_EVERY_TICKS)]
        self.rejected_total = 0
        self.team_out: list[tuple[int, int, int, bytes]] = []   # this tick's: (team, number, arrival, data)
        self.gc_returns: list[bytes] = []                       # since the last referee view
        self._inbox = Inbox()
        block = zenoh.CongestionControl.BLOCK
        self._pub_in = {rid: {k: session.declare_publisher(keys.robot_in(rid.team, rid.number, k),
                                                           congestion_control=block, express=True)
                              for k in ("team", "gc", "sensors", "stop")} for rid in world.robot_ids}
        self._sub = session.declare_subscriber(
            keys.robots_out, lambda s: self._inbox.put(str(s.key_expr), s.payload.to_bytes()))

    def close(self) -> None:
        self._sub.undeclare()

    # ---- before the match -----------------------------------------------------------
    def all_said_hello(self) -> bool:
        return all(s.hello_pid is not None for s in self.slots.values())

    def missing(self) -> list[str]:
        """The robots that have not said hello."""
        return [s.rid.key for s in self.slots.values() if s.hello_pid is None]

    def receive_hellos(self, timeout: float) -> None:
        for key, payload in self._inbox.take(0, timeout=timeout):
            self.handle(key, payload, -1, {}, set())

    # ---- per tick -------------------------------------------------------------------
    def admit(self) -> None:
        """Robots that said hello since the last tick join (a restarted robot: stiff again)."""
        for slot in self.slots.values():
            if slot.hello_pid is not None and not slot.alive:
                revived = slot.deaths > 0
                slot.alive, slot.pid, slot.hello_pid = True, slot.hello_pid, None
                if revived:
                    self.world.set_limp(slot.rid, False)
                    self.observers.emit(self.observers.event("robot_revived", slot.rid, {"pid": slot.pid}))
            elif slot.hello_pid is not None:
                slot.hello_pid = None  # a repeated hello of a live robot

    def fall_events(self, truths: dict) -> None:
        for rid, truth in truths.items():
            slot = self.slots[rid]
            if truth.fallen != slot.fallen:
                slot.fallen = truth.fallen
                self.observers.emit(self.observers.event("fall" if truth.fallen else "getup", rid, {}))

    def publish_inputs(self, k: int, packet: bytes | None, deliveries: dict) -> None:
        """Tick k's inputs to every live robot: the team messages `deliveries` holds for it,
        the GameController packet, the sensor frame."""
        slots, source = self.slots, self.sensor_source
        for rid in self._input_order[k % CAMERA_EVERY_TICKS]:
            if not slots[rid].alive:
                continue
            pubs = self._pub_in[rid]
            if deliveries:
                for data in deliveries.get((rid.team, rid.number), ()):
                    pubs["team"].put(data)
            if packet is not None:
                pubs["gc"].put(packet)
            pubs["sensors"].put(encode(source(rid)))

    def collect(self, k: int) -> dict:
        """The actuator frames of tick k of every live robot; one silent past the dead
        timeout is declared dead."""
        frames: dict = {}
        pending = {rid for rid, s in self.slots.items() if s.alive}
        deadline = time.monotonic() + self.dead_timeout
        while pending:
            remaining = deadline - time.monotonic()
            if remaining <= 0 or self._stopped():
                break
            # one wake-up for the whole tick's frames (match/world/inbox.py); a late,
            # rejected or foreign frame among them means waiting again for the rest
            for key, payload in self._inbox.take(len(pending), timeout=remaining):
                self.handle(key, payload, k, frames, pending)
        if not self._stopped():
            for rid in sorted(pending):
                self.declare_dead(rid, f"no valid actuator frame for tick {k} within "
                                       f"{self.dead_timeout} s")
        return frames

    def handle(self, key: str, payload: bytes, k: int, frames: dict, pending: set) -> None:
        try:
            out = parse_robot_output(self.keys, key, payload, k, self.robot_ids)
        except FrameRejected as exc:
            self._reject(key, str(exc))
            return
        slot = self.slots[out.rid]
        if out.kind == "hello":
            slot.hello_pid = out.value.pid
        elif not slot.alive:
            return  # late output of a robot declared dead: it has been replaced
        elif out.kind == "actuators":
            frames[out.rid] = out.value
            pending.discard(out.rid)
        elif out.kind == "team":
            self.team_out.append((out.rid.team, out.rid.number, len(self.team_out), out.value))
        elif out.kind == "gc":
            self.gc_returns.append(out.value)

    def _reject(self, key: str, reason: str) -> None:
        self.rejected_total += 1
        rid = None
        try:
            team, number, _ = self.keys.parse_robot_out(key)
            rid = RobotId(team, number)
        except ValueError:
            pass
        slot = self.slots.get(rid) if rid is not None else None
        if slot is not None:
            slot.rejected += 1
            if slot.rejected > MAX_REJECT_EVENTS:
                return
        self.observers.emit(self.observers.event("frame_rejected", rid if slot else None,
                                                 {"key": key, "reason": reason}))

    def declare_dead(self, rid: RobotId, reason: str) -> None:
        slot = self.slots[rid]
        slot.alive = False
        slot.deaths += 1
        self.world.set_limp(rid, True)
        self.observers.emit(self.observers.event("robot_dead", rid, {"reason": reason, "pid": slot.pid}))
        self.observers.line({"dead": {"team": rid.team, "number": rid.number, "pid": slot.pid}})

    # ---- the end --------------------------------------------------------------------
    def stop_all(self) -> None:
        for rid in self.slots:
            self._pub_in[rid]["stop"].put(b"")

