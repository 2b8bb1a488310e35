"""The world process: the one physics, the lockstep clock and the WiFi emulator on zenoh.

`python -m match.world.server --config FILE.json [--gc] [--event-log FILE.jsonl]`
(FILE.json: a resolved match.config.MatchConfig, written by the conductor).

Each tick k (docs/architecture.md, the tick):
 1. robots that said hello since the last tick join (a restarted robot: stiff again);
 2. with a GameController: `referee/view` for tick k out (the referee thinks while the
    robots do);
 3. to every live robot, in this order on its own prefix: the team messages the WiFi
    delivers now, the GameController packet of the last decision, the sensor frame of
    tick k;
 4. `clock` every tick, `world/state` at 30 Hz;
 5. the actuator frames of tick k awaited from every live robot; one silent past the
    dead timeout is declared dead (limp, an event, the referee told through `alive`);
    a frame that cannot be applied (undecodable, wrong tick, wrong joint count) is
    rejected with its reason recorded and counts as silence;
 6. the `referee/decision` for tick k awaited; its placements applied (the only
    teleports, between physics steps like a referee's hands), its packet kept for the
    next tick's streams (10 ms of network latency, as a real GameController has);
 7. the robots' team messages of tick k go to the WiFi emulator (sorted by sender, so the
    budget count and the loss draws do not depend on arrival order); the world steps.

Progress, deaths and the result go to stdout as JSON lines for the conductor.
"""
from __future__ import annotations

import argparse
import base64
import functools
import json
import math
import queue
import signal
import sys
import time
from dataclasses import dataclass, field
from typing import Any, TextIO

import msgspec
import zenoh

from gamecontroller import wire
from gamecontroller.referee_view import (DECISION_DECODER, VIEW_ENCODER, RefereeView, RobotView, TeamWifi,
                                         parse_robot_key)
from match.config import MatchConfig, from_json
from match.keys import Keys
from match.process_guard import batch_helper_threads
from match.messages import Clock, Event, RobotHello, RobotState, WorldState, decoder, encode as encode_msg
from match.world.wifi import WifiEmulator
from match.world.ids import RobotId
from match.world.inbox import Inbox
from match.zenoh_session import open_session
from robots.interface import (CAMERA_EVERY_TICKS, CONTROL_DT, FrameError, decode_actuator_frame, encode,
                              is_camera_tick, validate_actuator_frame)
from robots.nao.joints import NUM_JOINTS

STATE_RATE = 30.0             # Hz, world/state (docs/architecture.md, key space)
PROGRESS_EVERY = 0.5          # s of wall time between progress lines
MAX_REJECT_EVENTS = 10        # per robot; later rejections are only counted
GC_COUNTED_STATES = ("STANDBY", "READY", "SET", "PLAYING")  # rulebook: budget counted in these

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


@dataclass
class RobotSlot:
    rid: RobotId
    alive: bool = False
    pid: int = 0
    fallen: bool = False
    rejected: int = 0
    deaths: int = 0
    hello_pid: int | None = None   # a hello waiting to be admitted at the next tick


@dataclass
class GcLink:
    """The world's side of the GameController: last decision, state, score."""
    enabled: bool
    alive: bool = True
    state: str = "PLAYING"       # without a GameController robots play
    first_half: bool = True
    secs_remaining: int = 0
    score: tuple[int, int] = (0, 0)
    returns: list[bytes] = field(default_factory=list)


def build_world(conf: MatchConfig):
    """The World of a match config: both teams at their kick-off positions."""
    from field import frames
    from field.formations import kickoff_position_team
    from field.presets import preset as rule_preset
    from match.world.config import PlayerSpec, TeamSpec, WorldConfig
    from match.world.world import World
    rules = rule_preset(conf.preset)
    teams = []
    for index in (0, 1):
        tc = conf.team(index)
        if conf.lineup:   # a scenario: exactly these robots at these poses
            players = [PlayerSpec(number=s.number, start_pose_field=tuple(s.pose_field))
                       for s in conf.lineup if s.team == index]
        else:
            players = [PlayerSpec(number=n, start_pose_field=frames.pose_team_to_field(
                kickoff_position_team(n, conf.players, our_kick_off=index == 0, rules=rules),
                frames.attacks_positive_x(index, True)))
                for n in range(1, conf.players + 1)]
        teams.append(TeamSpec(team_number=tc.team_number, color=tc.color, players=players))
    return World(WorldConfig(preset=conf.preset, teams=tuple(teams), seed=conf.seed,
                             ball_start=tuple(conf.ball_start)))


class WorldServer:
    def __init__(self, conf: MatchConfig, world: Any, session: zenoh.Session, gc: bool = False,
                 event_log: TextIO | None = None, progress: TextIO | None = None,
                 sensor_source: Any = None, director: Any = None):
        """`director`: a scenario's test director (match/scenario/director.py), or None."""
        self.conf = conf
        self.director = director
        self.world = world
        self.session = session
        self.keys = Keys(conf.match_id)
        self.event_log = event_log
        self.progress = progress
        self.sensor_source = sensor_source or world.sensor_frame
        self.slots = {rid: RobotSlot(rid) for rid in world.robot_ids}
        self.robot_ids = frozenset(self.slots)
        self._sorted_ids = sorted(self.slots)
        self._sorted_slots = [(rid, self.slots[rid]) for rid in self._sorted_ids]
        # the order of the sensor frames on each tick of the camera cycle: robots without a
        # camera frame on the tick first. Their frames are ready at once, so the other core
        # starts on robots while the world renders the camera robots' percepts; camera
        # robots first left it idle for that time (7v7, interleaved: RTF 0.96 -> 1.11)
        self._input_order = [sorted(self.slots, key=lambda r: (is_camera_tick(k, r.team, r.number), r))
                             for k in range(CAMERA_EVERY_TICKS)]
        members: dict[int, list[int]] = {0: [], 1: []}
        for rid in world.robot_ids:
            members[rid.team].append(rid.number)
        self.wifi = WifiEmulator(conf.wifi_params(), members, conf.seed)
        self.gc = GcLink(enabled=gc)
        self.stop_requested = False
        self.rejected_total = 0
        self.events: list[Event] = []
        self._inbox = Inbox()
        self._decisions: queue.SimpleQueue = queue.SimpleQueue()
        self._team_out: list[tuple[int, int, int, bytes]] = []
        self._team_seq: dict[tuple[int, int], int] = {}
        block = zenoh.CongestionControl.BLOCK
        pub = lambda key, cc=block: session.declare_publisher(key, congestion_control=cc, express=True)  # noqa: E731
        self._pub_in = {rid: {k: pub(self.keys.robot_in(rid.team, rid.number, k))
                              for k in ("team", "gc", "sensors", "stop")} for rid in world.robot_ids}
        self._pub_clock = pub(self.keys.clock, zenoh.CongestionControl.DROP)
        self._pub_state = pub(self.keys.world_state)
        self._pub_events = pub(self.keys.events)
        self._pub_view = pub(self.keys.referee_view)
        self._pub_team_messages = pub(self.keys.team_messages)
        self._interest = {name: Interest(p) for name, p in (
            ("clock", self._pub_clock), ("state", self._pub_state), ("team_messages", self._pub_team_messages))}
        self._ball_contacts = getattr(world, "ball_contacts", None)
        self._sub = session.declare_subscriber(
            self.keys.robots_out, lambda s: self._inbox.put(str(s.key_expr), s.payload.to_bytes()))
        self._sub_decision = session.declare_subscriber(
            self.keys.referee_decision, lambda s: self._decisions.put(s.payload.to_bytes()))
        self._last_state_slot = -1
        # wall seconds per stage of the tick, summed over the match (the lockstep benchmark)
        self.timing = {k: 0.0 for k in ("truth_view", "sensors_publish", "wait_robots", "wait_referee", "physics")}
        # without a GameController nothing ends the match but the clock: both halves
        self.sim_time_limit = conf.max_sim_time or (conf.sim_time_limit if gc else 2 * conf.half_length)

    # ------------------------------------------------------------------ lifecycle
    def wait_for_participants(self) -> bool:
        """Until every robot said hello (and the GameController subscribes); False on timeout."""
        deadline = time.monotonic() + self.conf.startup_timeout
        while not all(s.hello_pid is not None for s in self.slots.values()):
            remaining = deadline - time.monotonic()
            if remaining <= 0 or self.stop_requested:
                return False
            for key, payload in self._inbox.take(0, timeout=min(remaining, 0.2)):
                self._handle(key, payload, -1, {}, set())
        while self.gc.enabled and not self._pub_view.matching_status.matching:
            if time.monotonic() > deadline or self.stop_requested:
                return False
            time.sleep(0.01)
        # a recorder must see the match from its first tick
        while self.conf.record and not self._pub_state.matching_status.matching:
            if time.monotonic() > deadline or self.stop_requested:
                return False
            time.sleep(0.01)
        return True

    def run(self) -> dict:
        wall_start = time.monotonic()
        if not self.wait_for_participants():
            missing = [s.rid.key for s in self.slots.values() if s.hello_pid is None]
            self._emit(Event(tick=0, sim_time=0.0, kind="startup_failed",
                             data={"missing": missing, "gc": self.gc.enabled}))
            self._line({"error": f"startup: robots {missing} did not come up within "
                                 f"{self.conf.startup_timeout} s"})
            return {"error": "startup"}
        self._emit(Event(tick=self.world.tick, sim_time=self.world.sim_time, kind="match_start",
                         data={"seed": self.conf.seed, "robots": [r.key for r in sorted(self.slots)]}))
        if self.director is not None:   # the scenario's start state, before the first tick
            self.director.start()
        self._line({"started": {"tick": self.world.tick}})
        for interest in self._interest.values():
            interest.refresh()   # a recorder waited for above sees the first tick
        wall_start = time.monotonic()
        last_progress = 0.0
        finished = False
        packet: bytes | None = None   # the referee's packet of the last tick, forwarded now
        # Pipelined lockstep (docs/architecture.md, the tick): tick k is stepped with the robots' answers to
        # tick k-1's sensor frames, so the physics runs while the robots think about tick k.
        # One tick (10 ms) of actuation latency, as LoLA on a real Nao; still deterministic.
        answers: dict = {}
        while not (finished or self.stop_requested):
            k = self.world.tick
            t0 = time.perf_counter()
            self._admit()
            if self.director is not None:
                self.director.before_tick(k)
            truths = self.world.robot_truths()
            self._fall_events(truths)
            refereed = self.gc.enabled and self.gc.alive
            if refereed:
                self._referee_view(k, truths)
            t1 = time.perf_counter()
            self._publish_inputs(k, packet)
            self._publish_clock_and_state(k, truths)
            t2 = time.perf_counter()
            self.world.step({rid: f for rid, f in answers.items() if self.slots[rid].alive})
            t3 = time.perf_counter()
            answers = self._collect(k)
            t4 = time.perf_counter()
            packet = self._referee_decision(k) if refereed else None
            self._radio(k)
            t5 = time.perf_counter()
            timing = self.timing
            timing["truth_view"] += t1 - t0
            timing["sensors_publish"] += t2 - t1
            timing["physics"] += t3 - t2
            timing["wait_robots"] += t4 - t3
            timing["wait_referee"] += t5 - t4
            finished = self.world.sim_time >= self.sim_time_limit - 1e-9 or self._gc_finished()
            now = time.monotonic()
            if self.conf.pace > 0:
                ahead = self.world.sim_time / self.conf.pace - (now - wall_start)
                if ahead > 0:
                    time.sleep(ahead)
            if now - last_progress >= PROGRESS_EVERY:
                last_progress = now
                self._line({"progress": {"tick": self.world.tick, "sim_time": self.world.sim_time,
                                         "limit": self.sim_time_limit, "state": self.gc.state,
                                         "score": list(self.gc.score), **self._game_clock()}})
        return self._finish(time.monotonic() - wall_start)

    def _finish(self, wall: float) -> dict:
        truths = {rid: self.world.robot_truth(rid) for rid in self.slots}
        ball = self.world.ball_truth()
        final = {"ball": list(ball.position),
                 "robots": {rid.key: list(truths[rid].pose_field) for rid in sorted(self.slots)}}
        self._emit(Event(tick=self.world.tick, sim_time=self.world.sim_time, kind="match_end",
                         data={"score": list(self.gc.score), "state": self.gc.state, "final": final}))
        for rid in self.slots:
            self._pub_in[rid]["stop"].put(b"")
        counters = self.wifi.counters()
        result = {"ticks": self.world.tick, "sim_time": self.world.sim_time, "wall_time": wall,
                  "rtf": self.world.sim_time / wall if wall > 0 else 0.0,
                  "score": list(self.gc.score), "state": self.gc.state,
                  "deaths": sum(s.deaths for s in self.slots.values()),
                  "rejected": {rid.key: s.rejected for rid, s in self.slots.items()},
                  "rejected_total": self.rejected_total, "final": final,
                  "wifi": msgspec.to_builtins(counters), "timing_s": dict(self.timing)}
        self._line({"result": result})
        return result

    def close(self) -> None:
        self._sub.undeclare()
        self._sub_decision.undeclare()
        for interest in self._interest.values():
            interest.close()

    # ------------------------------------------------------------------ per tick
    def _admit(self) -> None:
        for slot in self.slots.values():
            if slot.hello_pid is not None and not slot.alive:
                revived = slot.deaths > 0
                slot.alive, slot.pid, slot.hello_pid = True, slot.hello_pid, None
                if revived:
                    self.world.set_limp(slot.rid, False)
                    self._emit(self._event("robot_revived", slot.rid, {"pid": slot.pid}))
            elif slot.hello_pid is not None:
                slot.hello_pid = None  # a repeated hello of a live robot

    def _fall_events(self, truths: dict) -> None:
        for rid, truth in truths.items():
            slot = self.slots[rid]
            if truth.fallen != slot.fallen:
                slot.fallen = truth.fallen
                self._emit(self._event("fall" if truth.fallen else "getup", rid, {}))

    def _referee_view(self, k: int, truths: dict) -> None:
        """Show the referee tick k (its decision is awaited before the world steps)."""
        ball = self.world.ball_truth()
        robots = []
        for rid, slot in self._sorted_slots:
            t = truths[rid]   # tuples of floats and a bool already (match/world/truth.py)
            robots.append(RobotView(rid.team, rid.number, t.pose_field, (t.torso_vel[0], t.torso_vel[1]),
                                    t.fallen, slot.alive))
        contacts = [(a.key, b.key) for a, b in self.world.robot_contacts()]
        ball_contacts = [r.key for r in self._ball_contacts()] if self._ball_contacts is not None else []
        wifi = [TeamWifi(team=c.team, messages_sent=c.counted, oversize_messages=c.oversize)
                for c in self.wifi.teams.values()]
        view = RefereeView(tick=k, sim_time=self.world.sim_time, ball_position=ball.position,
                           ball_velocity=ball.velocity, robots=robots, contacts=contacts,
                           ball_contacts=ball_contacts, wifi=wifi, gc_returns=self.gc.returns)
        self.gc.returns = []
        self._pub_view.put(VIEW_ENCODER.encode(view))

    def _referee_decision(self, k: int) -> bytes | None:
        """The referee's decision for tick k: placements applied now (between physics
        steps, as a referee's hands), events recorded; its packet is returned to ride
        the next tick's input streams."""
        deadline = time.monotonic() + max(self.conf.dead_timeout, 5.0)
        decision = None
        while decision is None:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                self.gc.alive = False
                self._emit(Event(tick=k, sim_time=self.world.sim_time, kind="gc_dead",
                                 data={"reason": "no referee/decision in time; the match goes on without"}))
                return None
            try:
                d = DECISION_DECODER.decode(self._decisions.get(timeout=remaining))
            except queue.Empty:
                continue
            except (msgspec.DecodeError, msgspec.ValidationError) as exc:
                self._emit(Event(tick=k, sim_time=self.world.sim_time, kind="decision_rejected",
                                 data={"reason": str(exc)}))
                continue
            if d.tick == k:
                decision = d
        for placement in decision.placements:
            try:
                if placement.robot == "":
                    self.world.place_ball(tuple(placement.pose_field[:2]))
                else:
                    team, number = parse_robot_key(placement.robot)
                    self.world.place_robot(RobotId(team, number), tuple(placement.pose_field))
            except ValueError as exc:  # the referee asked for the impossible: say so, go on
                self._emit(Event(tick=k, sim_time=self.world.sim_time, kind="placement_rejected",
                                 data={"robot": placement.robot, "reason": str(exc)}))
        for e in decision.events:
            self._emit(Event(tick=k, sim_time=self.world.sim_time, kind=e.kind,
                             data={"reason": e.reason, **dict(e.data)}))
        for p in decision.penalties:
            self._emit(Event(tick=k, sim_time=self.world.sim_time, kind="penalty_notice",
                             data={"robot": p.robot, "penalty": p.penalty, "seconds": p.seconds,
                                   "reason": p.reason}))
        if decision.state:
            self.gc.state = decision.state
        self.gc.score = tuple(decision.score)
        if decision.packet:
            try:
                data = wire.decode_game_control_data(decision.packet)
                self.gc.first_half, self.gc.secs_remaining = data.first_half, data.secs_remaining
            except ValueError:
                pass
        return decision.packet or None

    def _game_clock(self) -> dict:
        """Which half and how much of the game is played, from the GameController's clock."""
        if not self.gc.enabled:
            return {}
        half = 1 if self.gc.first_half else 2
        played = (half - 1) * self.conf.half_length + max(0.0, self.conf.half_length - self.gc.secs_remaining)
        if self.gc.state == "FINISHED":
            played = half * self.conf.half_length
        return {"half": half, "secs_remaining": self.gc.secs_remaining,
                "game_fraction": min(1.0, played / (2 * self.conf.half_length))}

    def _gc_finished(self) -> bool:
        return self.gc.enabled and self.gc.alive and self.gc.state == "FINISHED" and not self.gc.first_half

    def _publish_inputs(self, k: int, packet: bytes | None) -> None:
        deliveries = self.wifi.due(k)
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

    def _publish_clock_and_state(self, k: int, truths: dict) -> None:
        if self._interest["clock"].matching:
            self._pub_clock.put(encode_msg(Clock(tick=k, sim_time=self.world.sim_time)))
        slot = math.floor(self.world.sim_time * STATE_RATE + 1e-9)
        if slot == self._last_state_slot:
            return
        self._last_state_slot = slot
        if not self._interest["state"].matching:
            return   # the whole model's qpos, the robots and the WiFi counters: for nobody
        ball = self.world.ball_truth()
        robots = [RobotState(team=rid.team, number=rid.number, pose_field=tuple(truths[rid].pose_field),
                             fallen=bool(truths[rid].fallen), alive=self.slots[rid].alive,
                             limp=not self.slots[rid].alive)
                  for rid in self._sorted_ids]
        self._pub_state.put(encode_msg(WorldState(
            tick=k, sim_time=self.world.sim_time, qpos=self.world.data.qpos.tolist(),
            ball_position=tuple(ball.position), ball_velocity=tuple(ball.velocity), robots=robots,
            wifi=self.wifi.counters())))

    def _collect(self, k: int) -> dict:
        frames: dict = {}
        pending = {rid for rid, s in self.slots.items() if s.alive}
        deadline = time.monotonic() + self.conf.dead_timeout
        while pending:
            remaining = deadline - time.monotonic()
            if remaining <= 0 or self.stop_requested:
                break
            # one wake-up for the whole tick's frames (match/world/inbox.py); a late,
            # rejected or foreign frame among them means waiting again for the rest
            for key, payload in self._inbox.take(len(pending), timeout=remaining):
                self._handle(key, payload, k, frames, pending)
        if not self.stop_requested:
            for rid in sorted(pending):
                self._declare_dead(rid, f"no valid actuator frame for tick {k} within "
                                        f"{self.conf.dead_timeout} s")
        return frames

    def _handle(self, key: str, payload: bytes, k: int, frames: dict, pending: set) -> None:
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
            self._team_out.append((out.rid.team, out.rid.number, len(self._team_out), out.value))
        elif out.kind == "gc":
            self.gc.returns.append(out.value)

    def _radio(self, k: int) -> None:
        counted = self.gc.state in GC_COUNTED_STATES
        for team, number, _, data in sorted(self._team_out):
            fates = self.wifi.send(k, team, number, data, counted=counted)
            self._record_team_message(team, number, data, fates)
        self._team_out = []

    def _record_team_message(self, team: int, number: int, data: bytes, fates: list) -> None:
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
        self._emit(self._event("frame_rejected", rid if slot else None, {"key": key, "reason": reason}))

    def _declare_dead(self, rid: RobotId, reason: str) -> None:
        slot = self.slots[rid]
        slot.alive = False
        slot.deaths += 1
        self.world.set_limp(rid, True)
        self._emit(self._event("robot_dead", rid, {"reason": reason, "pid": slot.pid}))
        self._line({"dead": {"team": rid.team, "number": rid.number, "pid": slot.pid}})

    # ------------------------------------------------------------------ output
    def _event(self, kind: str, rid: RobotId | None, data: dict) -> Event:
        return Event(tick=self.world.tick, sim_time=self.world.sim_time, kind=kind,
                     team=rid.team if rid else None, number=rid.number if rid else None, data=data)

    def _emit(self, event: Event) -> None:
        self.events.append(event)
        self._pub_events.put(encode_msg(event))
        if self.event_log is not None:
            self.event_log.write(msgspec.json.encode(event).decode() + "\n")
            self.event_log.flush()

    def _line(self, obj: dict) -> None:
        if self.progress is not None:
            self.progress.write(json.dumps(obj) + "\n")
            self.progress.flush()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m match.world.server")
    p.add_argument("--config", required=True, help="resolved MatchConfig as JSON")
    p.add_argument("--gc", action="store_true", help="a GameController process takes part")
    p.add_argument("--event-log", default="", help="JSON lines file of every event")
    p.add_argument("--scenario", default="", help="a scenario's director plan as JSON (match/scenario/plan.py)")
    args = p.parse_args(argv)
    with open(args.config, "rb") as f:
        conf = from_json(f.read())
    world = build_world(conf)
    out = sys.stdout
    try:
        session = open_session(listen=[conf.loopback_endpoint, *conf.listen])
    except zenoh.ZError as exc:
        out.write(json.dumps({"error": f"port {conf.port}: cannot listen ({exc})"}) + "\n")
        out.flush()
        return 3
    log = open(args.event_log, "w") if args.event_log else None
    server = WorldServer(conf, world, session, gc=args.gc, event_log=log, progress=out,
                         sensor_source=_sensor_source(world, conf))
    if args.scenario:
        server.director = _director(args.scenario, server, session)
    queryables = _spectator_queryables(session, conf, world)  # kept alive while the match runs
    # zenoh's threads (one wake-up per arriving message) must not preempt a robot in the
    # middle of its tick; the main thread, the lockstep's critical path, still does
    batch_helper_threads()

    def stop(*_):
        server.stop_requested = True
    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    out.write(json.dumps({"ready": {"endpoint": conf.loopback_endpoint}}) + "\n")
    out.flush()
    try:
        result = server.run()
    finally:
        for q in queryables:
            q.undeclare()
        server.close()
        if log is not None:
            log.close()
        session.close()
    return 0 if "error" not in result else 4


def _sensor_source(world: Any, conf: MatchConfig):
    """The world's true sensor readings with sensor noise and, on camera frames, the
    cameras' percepts (match/world/robot_senses.py), seeded from the match seed."""
    if conf.senses == "truth":
        return world.sensor_frame
    from match.world.cameras import PerceptionConfig
    from match.world.robot_senses import RobotSenses
    return RobotSenses(world, conf.seed, PerceptionConfig(level=conf.perception))


def _director(plan_path: str, server: WorldServer, session: zenoh.Session):
    """The test director of a scenario: the world's hands, the WiFi emulator, and the
    GameController's operator interface on this session."""
    from gamecontroller.operator import OperatorCommand
    from gamecontroller.operator_client import NoAnswer, OperatorClient
    from match.scenario.director import Director
    from match.scenario.plan import plan_from_json
    with open(plan_path, "rb") as f:
        plan = plan_from_json(f.read())
    client = OperatorClient(session, server.conf.match_id, timeout=2.0) if server.gc.enabled else None

    def operator(fields: dict) -> tuple[bool, str]:
        try:
            result = client.send(OperatorCommand(**fields))
        except NoAnswer as exc:
            raise LookupError(str(exc)) from None
        return result.ok, result.message

    def emit(kind: str, rid, data: dict) -> None:
        server._emit(server._event(kind, rid, data))

    return Director(plan, server.world, server.wifi, operator if client is not None else None, emit,
                    server._declare_dead)


def _spectator_queryables(session: zenoh.Session, conf: MatchConfig, world: Any) -> list:
    """Answer the recorder's and spectator's questions for the model and the match info."""
    from match.recording.bus import declare_spectator_queryables, info_from_config
    return declare_spectator_queryables(session, conf.match_id, world.model, info_from_config(conf))


if __name__ == "__main__":
    sys.exit(main())
