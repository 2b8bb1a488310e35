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

Progress, deaths and the result go to stdout as JSON lines for the conductor. The links:
match/world/robot_link.py (steps 1, 3, 5), referee_link.py (2, 6), observer_link.py (events,
progress, `clock`, `world/state`, `team/messages`); this module runs the tick over them.
"""
from __future__ import annotations

import argparse
import json
import signal
import sys
import time
from typing import Any, TextIO

import msgspec
import zenoh

from match.config import MatchConfig, from_json
from match.keys import Keys
from match.messages import Event
from match.process_guard import batch_helper_threads
from match.world.observer_link import ObserverLink
from match.world.referee_link import RefereeLink
from match.world.robot_link import RobotLink
from match.world.wifi import WifiEmulator
from match.zenoh_session import open_session

PROGRESS_EVERY = 0.5          # s of wall time between progress lines
GC_COUNTED_STATES = ("STANDBY", "READY", "SET", "PLAYING")  # rulebook: budget counted in these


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
        members: dict[int, list[int]] = {0: [], 1: []}
        for rid in world.robot_ids:
            members[rid.team].append(rid.number)
        self.wifi = WifiEmulator(conf.wifi_params(), members, conf.seed)
        self.stop_requested = False
        self.observers = ObserverLink(self.keys, session, world, self.wifi, event_log, progress)
        self.robots = RobotLink(self.keys, session, world, sensor_source or world.sensor_frame, self.observers,
                                conf.dead_timeout, lambda: self.stop_requested)
        self.referee = RefereeLink(gc, self.keys, session, world, self.wifi, self.observers,
                                   conf.dead_timeout, conf.half_length)
        # wall seconds per stage of the tick, summed over the match (the lockstep benchmark)
        self.timing = {k: 0.0 for k in ("truth_view", "sensors_publish", "wait_robots", "wait_referee", "physics")}
        # without a GameController nothing ends the match but the clock: both halves
        self.sim_time_limit = conf.max_sim_time or (conf.sim_time_limit if gc else 2 * conf.half_length)

    # ------------------------------------------------------------------ lifecycle
    def wait_for_participants(self) -> bool:
        """Until every robot said hello (and the GameController subscribes); False on timeout."""
        deadline = time.monotonic() + self.conf.startup_timeout
        while not self.robots.all_said_hello():
            remaining = deadline - time.monotonic()
            if remaining <= 0 or self.stop_requested:
                return False
            self.robots.receive_hellos(timeout=min(remaining, 0.2))
        while self.referee.enabled and not self.referee.subscribed():
            if time.monotonic() > deadline or self.stop_requested:
                return False
            time.sleep(0.01)
        # a recorder must see the match from its first tick
        while self.conf.record and not self.observers.state_subscribed():
            if time.monotonic() > deadline or self.stop_requested:
                return False
            time.sleep(0.01)
        return True

    def run(self) -> dict:
        wall_start = time.monotonic()
        robots, referee, observers = self.robots, self.referee, self.observers
        if not self.wait_for_participants():
            missing = robots.missing()
            observers.emit(Event(tick=0, sim_time=0.0, kind="startup_failed",
                                 data={"missing": missing, "gc": referee.enabled}))
            observers.line({"error": f"startup: robots {missing} did not come up within "
                                     f"{self.conf.startup_timeout} s"})
            return {"error": "startup"}
        observers.emit(Event(tick=self.world.tick, sim_time=self.world.sim_time, kind="match_start",
                             data={"seed": self.conf.seed, "robots": [r.key for r in robots.sorted_ids]}))
        if self.director is not None:   # the scenario's start state, before the first tick
            self.director.start()
        observers.line({"started": {"tick": self.world.tick}})
        observers.refresh()   # a recorder waited for above sees the first tick
        wall_start = time.monotonic()
        last_progress = 0.0
        finished = False
        packet: bytes | None = None   # the referee's packet of the last tick, forwarded now
        # Pipelined lockstep (docs/architecture.md, the tick): tick k is stepped with the robots' answers to
        # tick k-1's sensor frames, so the physics runs while the robots think about tick k.
        # One tick (10 ms) of actuation latency, as LoLA on a real Nao; still deterministic.
        answers: dict = {}
        slots = robots.slots
        while not (finished or self.stop_requested):
            k = self.world.tick
            t0 = time.perf_counter()
            robots.admit()
            if self.director is not None:
                self.director.before_tick(k)
            truths = self.world.robot_truths()
            robots.fall_events(truths)
            refereed = referee.enabled and referee.alive
            if refereed:
                referee.view(k, truths, robots)
            t1 = time.perf_counter()
            robots.publish_inputs(k, packet, self.wifi.due(k))
            observers.publish_clock_and_state(k, truths, robots)
            t2 = time.perf_counter()
            self.world.step({rid: f for rid, f in answers.items() if slots[rid].alive})
            t3 = time.perf_counter()
            answers = robots.collect(k)
            t4 = time.perf_counter()
            packet = referee.decision(k) if refereed else None
            self._radio(k)
            t5 = time.perf_counter()
            timing = self.timing
            timing["truth_view"] += t1 - t0
            timing["sensors_publish"] += t2 - t1
            timing["physics"] += t3 - t2
            timing["wait_robots"] += t4 - t3
            timing["wait_referee"] += t5 - t4
            finished = self.world.sim_time >= self.sim_time_limit - 1e-9 or referee.finished()
            now = time.monotonic()
            if self.conf.pace > 0:
                ahead = self.world.sim_time / self.conf.pace - (now - wall_start)
                if ahead > 0:
                    time.sleep(ahead)
            if now - last_progress >= PROGRESS_EVERY:
                last_progress = now
                observers.line({"progress": {"tick": self.world.tick, "sim_time": self.world.sim_time,
                                             "limit": self.sim_time_limit, "state": referee.state,
                                             "score": list(referee.score), **referee.game_clock()}})
        return self._finish(time.monotonic() - wall_start)

    def _radio(self, k: int) -> None:
        """The robots' team messages of tick k to the WiFi emulator, sorted by sender (the
        budget count and the loss draws do not depend on arrival order)."""
        counted = self.referee.state in GC_COUNTED_STATES
        for team, number, _, data in sorted(self.robots.team_out):
            fates = self.wifi.send(k, team, number, data, counted=counted)
            self.observers.record_team_message(team, number, data, fates)
        self.robots.team_out = []

    def _finish(self, wall: float) -> dict:
        slots, referee = self.robots.slots, self.referee
        truths = {rid: self.world.robot_truth(rid) for rid in slots}
        ball = self.world.ball_truth()
        final = {"ball": list(ball.position),
                 "robots": {rid.key: list(truths[rid].pose_field) for rid in sorted(slots)}}
        self.observers.emit(Event(tick=self.world.tick, sim_time=self.world.sim_time, kind="match_end",
                                  data={"score": list(referee.score), "state": referee.state, "final": final}))
        self.robots.stop_all()
        counters = self.wifi.counters()
        result = {"ticks": self.world.tick, "sim_time": self.world.sim_time, "wall_time": wall,
                  "rtf": self.world.sim_time / wall if wall > 0 else 0.0,
                  "score": list(referee.score), "state": referee.state,
                  "deaths": sum(s.deaths for s in slots.values()),
                  "rejected": {rid.key: s.rejected for rid, s in slots.items()},
                  "rejected_total": self.robots.rejected_total, "final": final,
                  "wifi": msgspec.to_builtins(counters), "timing_s": dict(self.timing)}
        self.observers.line({"result": result})
        return result

    def close(self) -> None:
        self.robots.close()
        self.referee.close()
        self.observers.close()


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
    from match.world.perception_config import PerceptionConfig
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
    client = OperatorClient(session, server.conf.match_id, timeout=2.0) if server.referee.enabled else None

    def operator(fields: dict) -> tuple[bool, str]:
        try:
            result = client.send(OperatorCommand(**fields))
        except NoAnswer as exc:
            raise LookupError(str(exc)) from None
        return result.ok, result.message

    def emit(kind: str, rid, data: dict) -> None:
        server.observers.emit(server.observers.event(kind, rid, data))

    return Director(plan, server.world, server.wifi, operator if client is not None else None, emit,
                    server.robots.declare_dead)


def _spectator_queryables(session: zenoh.Session, conf: MatchConfig, world: Any) -> list:
    """Answer the recorder's and spectator's questions for the model and the match info."""
    from match.recording.bus import declare_spectator_queryables, info_from_config
    return declare_spectator_queryables(session, conf.match_id, world.model, info_from_config(conf))


if __name__ == "__main__":
    sys.exit(main())
