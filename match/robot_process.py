"""One robot's process: `python -m match.robot_process --match-id ID --team T --number N
--connect tcp/HOST:PORT --seed S`.

It wires robots/ (runtime, sensing, motion) with a behaviour from behaviours/ and talks to
the world through one zenoh subscriber on its own prefix `robot/<team>/<n>/in/**` (team
messages, GameController packet, sensor frame, in that order each tick) and publishers
under `robot/<team>/<n>/out/**` (team messages first, then the GameController return,
then the actuator frame), so one subscriber on the world's side sees them in order.
"""
from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import threading
import time

import msgspec
import zenoh

from field import frames
from field.presets import preset as rule_preset
from match.keys import Keys
from match.messages import RobotHello, encode as encode_message
from match.recording.schemas import RobotDebug, encode_msgpack
from match.zenoh_session import config as session_config
from robots.interface import CONTROL_DT, FrameError, camera_phase, decode_sensor_frame
from robots.comm.send_policy import FixedIntervalPolicy, SendPolicyParams, TeamSendPolicy
from robots.runtime import RobotRuntime
from robots.stage_timer import StageTimer

DEBUG_EVERY_TICKS = 10       # robot/<team>/<n>/debug at 10 Hz (docs/architecture.md, key space)
DEFAULT_IDLE_TIMEOUT = 60.0  # s without input after the first frame: the match is gone
INPUT_KINDS = ("team", "gc", "sensors", "stop")   # robot/<team>/<n>/in/<kind>


def team_send_policy(number: int, players: int, interval: float, budget: int | None, game_time: float):
    """With `interval` > 0, every `interval` s (players of a team staggered across it);
    with 0, robots/comm/send_policy.py: changes a teammate acts on at once, the rest paced
    by the team's budget left over the game time left, a reserve kept for the end."""
    if interval > 0.0:
        return FixedIntervalPolicy(interval, phase=(number - 1) * interval / max(1, players))
    return TeamSendPolicy(SendPolicyParams(players=players, budget_total=budget,
                                           half_duration=max(1.0, game_time / 2.0)))


def build_behaviour(args: argparse.Namespace):
    """The behaviour named by `--behaviour`, with the team's parameters (`--behaviour-params`)."""
    from behaviours import registry
    context = registry.BehaviourContext(
        player_number=args.number, team=args.team, team_number=args.team_number, players=args.players,
        rules=rule_preset(args.preset), params=args.behaviour_params, role=args.role, script=args.script,
        seed=robot_seed(args.seed, args.team, args.number))
    return registry.build(args.behaviour, context)


def build_runtime(args: argparse.Namespace, timer: StageTimer | None = None) -> RobotRuntime:
    """The robot's stages: the sensing pipeline, the behaviour, the motion engine
    (`--stack stand`: a fall flag and standing only, to measure the machinery); `timer`
    times them (robots/stage_timer.py), None: not timed."""
    policy = team_send_policy(args.number, args.players, args.team_message_interval,
                              None if args.budget < 0 else args.budget, args.game_time)
    behaviour = build_behaviour(args)
    if args.stack == "stand":
        from robots.stand_stack import GravitySensing, StandMotion
        return RobotRuntime(player_number=args.number, team_number=args.team_number,
                            sensing=GravitySensing(), behaviour=behaviour, motion=StandMotion(),
                            send_policy=policy, teammate_timeout=args.teammate_timeout, timer=timer)
    from field.formations import kickoff_position_team
    from robots.motion.engine import MotionEngine
    from robots.sensing.pipeline import SensingPipeline
    rules = rule_preset(args.preset)
    # the team knows where it put its robots: the kick-off formation (team frame)
    start = kickoff_position_team(args.number, args.players, our_kick_off=args.team == 0, rules=rules)
    if args.start_pose:
        start = tuple(float(v) for v in args.start_pose.split(","))
    sensing = SensingPipeline(rules.field, own_team=args.team, seed=robot_seed(args.seed, args.team, args.number),
                              initial_poses=[start], timer=timer)
    return RobotRuntime(player_number=args.number, team_number=args.team_number, sensing=sensing,
                        behaviour=behaviour, motion=MotionEngine(), send_policy=policy,
                        camera_phase=camera_phase(args.team, args.number),
                        teammate_timeout=args.teammate_timeout, timer=timer)


def robot_seed(match_seed: int, team: int, number: int) -> int:
    """This robot's own seed, derived from the match seed (one stream per robot)."""
    import numpy as np
    return int(np.random.SeedSequence([match_seed, 0x524F424F, team, number]).generate_state(1)[0])


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The robot process's options (also `spl-match robot`)."""
    p.add_argument("--match-id", required=True)
    p.add_argument("--team", type=int, choices=(0, 1), required=True, help="0 home, 1 away")
    p.add_argument("--number", type=int, required=True, help="jersey 1..20")
    p.add_argument("--connect", required=True, help="zenoh endpoint, tcp/HOST:PORT")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--team-number", type=int, default=None, help="GameController team number")
    p.add_argument("--players", type=int, default=2, help="players per team")
    p.add_argument("--preset", default="current")
    p.add_argument("--team-message-interval", type=float, default=0.0, help="s; 0: from the budget")
    p.add_argument("--budget", type=int, default=1200, help="team messages per game; -1 none")
    p.add_argument("--game-time", type=float, default=1200.0, help="s of playing time the budget covers")
    p.add_argument("--stack", choices=("full", "stand"), default="full",
                   help="full pipeline, or a fall flag and standing only (benchmarks)")
    p.add_argument("--behaviour", default="runswift2012", help="a registered behaviour (behaviours/registry.py)")
    p.add_argument("--behaviour-params", type=_json_table, default={},
                   help='JSON: parameter sections, e.g. \'{"goalie": {"should_clear": false}}\'')
    p.add_argument("--role", default="", help="a fixed role instead of the team's allocation")
    p.add_argument("--script", type=_json_table, default={}, help="JSON: a scripted behaviour's arguments")
    p.add_argument("--teammate-timeout", type=float, default=5.0,
                   help="s without a message after which a teammate counts as absent")
    p.add_argument("--idle-timeout", type=float, default=DEFAULT_IDLE_TIMEOUT)
    p.add_argument("--stage-times", action="store_true",
                   help="measure each pipeline stage's CPU time; printed in the summary line at the end")
    p.add_argument("--start-pose", default="", metavar="X,Y,THETA",
                   help="where the robot believes it starts (team frame); default its kick-off spot")


def _json_table(text: str) -> dict:
    try:
        value = json.loads(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"{text!r}: not JSON ({exc})") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError(f"{text!r}; allowed: a JSON object")
    return value


def check_args(p: argparse.ArgumentParser, args: argparse.Namespace) -> argparse.Namespace:
    from behaviours import registry
    if not 1 <= args.number <= 20:
        p.error(f"--number: {args.number}; allowed: 1..20")
    if args.behaviour not in registry.names():
        p.error(f"--behaviour: {args.behaviour!r}; allowed: {', '.join(registry.names())}")
    try:
        args.behaviour_params = {section: registry.check_params(f"--behaviour-params.{section}", section, values)
                                 for section, values in args.behaviour_params.items()}
    except registry.BehaviourConfigError as exc:
        p.error(str(exc))
    if args.team_number is None:
        args.team_number = args.team + 1
    return args


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="python -m match.robot_process", description=__doc__.split("\n")[0])
    add_arguments(p)
    return check_args(p, p.parse_args(argv))


def run(args: argparse.Namespace) -> int:
    timer = StageTimer() if args.stage_times else None
    runtime = build_runtime(args, timer)
    keys = Keys(args.match_id)
    session = zenoh.open(session_config(connect=[args.connect]))
    prefix = keys.robot(args.team, args.number)
    block = zenoh.CongestionControl.BLOCK
    pubs = {kind: session.declare_publisher(keys.robot_out(args.team, args.number, kind),
                                            congestion_control=block, express=True)
            for kind in ("team", "gc", "actuators", "hello")}
    debug = session.declare_publisher(f"{prefix}/debug", congestion_control=block)  # state changes are not to be lost
    loop = RobotLoop(runtime, pubs, debug, args, f"{prefix}/in/")
    # The input keys declared to the session: zenoh then keeps each one's route instead of
    # matching every sample's key against the subscriptions again (measured: 16 000 of the
    # 130 000 instructions a tick of a stand-only robot). Kept referenced until the end.
    input_keys = [session.declare_keyexpr(f"{prefix}/in/{kind}") for kind in INPUT_KINDS]
    # The robot's tick runs in the subscriber's callback, in arrival order (one subscriber:
    # zenoh keeps the order). No hand-over to a thread of ours: every wake-up of a process
    # costs the CPU caches more than the hand-over itself (docs/performance.md). zenoh-python
    # calls it on its own callback thread; calling it on zenoh's receive thread instead
    # (Callback(indirect=False)) was measured: no less CPU, the receive work then spreads
    # over more tokio threads.
    sub = session.declare_subscriber(f"{prefix}/in/**", loop.on_sample)
    hello = encode_message(RobotHello(team=args.team, number=args.number, pid=os.getpid()))
    _wait_for_subscriber(pubs["hello"], 30.0)
    pubs["hello"].put(hello)
    try:
        while not loop.done.wait(1.0 if loop.started else 5.0):
            if not loop.started:
                # the world may have missed the hello (it started listening later): repeat it
                pubs["hello"].put(hello)
            elif time.monotonic() - loop.last_input > args.idle_timeout:
                break  # the world is gone
        if loop.error is not None:
            raise loop.error
        return 0
    finally:
        sub.undeclare()
        del input_keys
        session.close()
        _summary(args, runtime.counters.ticks, loop.step_cpu, timer)


class RobotLoop:
    """What the robot does with each input: team messages and GameController packets are
    kept for the next sensor frame, which runs the pipeline and sends the answers."""

    def __init__(self, runtime: RobotRuntime, pubs: dict, debug, args: argparse.Namespace,
                 in_prefix: str) -> None:
        self.runtime, self.pubs, self.debug, self.args, self.in_prefix = runtime, pubs, debug, args, in_prefix
        self.team_in: list[bytes] = []
        self.gc_packet: bytes | None = None
        self.started = False
        self.step_cpu = 0.0   # thread CPU seconds in runtime.step: the summary line at the end
        self.last_input = time.monotonic()
        self.done = threading.Event()
        self.error: BaseException | None = None
        # per tick: one dict look-up names the input, bound methods send (no string slicing,
        # no attribute chains); an Encoder of our own, reused for every actuator frame
        self._kinds = {in_prefix + kind: kind for kind in INPUT_KINDS}
        self._put_team, self._put_gc = pubs["team"].put, pubs["gc"].put
        self._put_actuators = pubs["actuators"].put
        self._encode = msgspec.msgpack.Encoder().encode

    def on_sample(self, sample) -> None:
        """The subscriber's callback (zenoh's thread, in arrival order)."""
        self.handle(str(sample.key_expr), sample.payload.to_bytes())

    def handle(self, key: str, payload: bytes) -> None:
        if self.done.is_set():
            return
        try:
            self.last_input = time.monotonic()
            kind = self._kinds.get(key)
            if kind == "sensors":
                self._tick(payload)
            elif kind == "team":
                self.team_in.append(payload)
            elif kind == "gc":
                self.gc_packet = payload
            elif kind == "stop":
                self.done.set()
        except BaseException as exc:   # a crash of the robot software: the process ends with it
            self.error = exc
            self.done.set()

    def _tick(self, payload: bytes) -> None:
        try:
            sensor = decode_sensor_frame(payload)
        except FrameError as exc:
            print(f"robot {self.args.team}/{self.args.number}: {exc}", file=sys.stderr)
            return
        self.started = True
        c0 = time.thread_time()
        frame, team_out, gc_return = self.runtime.step(sensor, self.team_in, self.gc_packet)
        self.step_cpu += time.thread_time() - c0
        if self.team_in:
            self.team_in = []
        self.gc_packet = None
        for data in team_out:
            self._put_team(data)
        if gc_return is not None:
            self._put_gc(gc_return)
        self._put_actuators(self._encode(frame))
        if sensor.tick % DEBUG_EVERY_TICKS == 0:
            self.debug.put(debug_message(self.runtime, self.args.team, sensor.sim_time))


def _summary(args: argparse.Namespace, ticks: int, step_cpu: float, timer: StageTimer | None = None) -> None:
    """One JSON line on how much CPU this robot used: the pipeline against the process."""
    import json
    import resource
    usage = resource.getrusage(resource.RUSAGE_SELF)
    per_tick = 1000.0 / max(1, ticks)
    print(json.dumps({"robot": f"{args.team}/{args.number}", "ticks": ticks,
                      "step_cpu_ms_per_tick": round(step_cpu * per_tick, 4),
                      "process_cpu_ms_per_tick": round((usage.ru_utime + usage.ru_stime) * per_tick, 4),
                      **({"stages": timer.table(ticks)} if timer is not None else {})}),
          flush=True)


def debug_message(runtime: RobotRuntime, team: int, sim_time: float) -> bytes:
    """What the robot believes, in the world frame, and what it decided (with every
    behaviour change since the last message), for the spectator and the recorder."""
    board, est = runtime.board, runtime.board.estimate
    attacks_plus_x = frames.attacks_positive_x(team, board.game.first_half)

    def point(p_team):
        return frames.point_team_to_field(p_team, attacks_plus_x) if p_team is not None else None

    pose_team = est.pose.pose_team
    pose = frames.pose_team_to_field(pose_team, attacks_plus_x) if pose_team is not None else None
    ball, team_ball = point(est.ball.team), point(est.team_ball.team)
    out = runtime.output
    decision = out.decision
    head = runtime.head.angles
    changes = runtime.take_changes()
    return encode_msgpack(RobotDebug(
        sim_time=sim_time, team=team, number=board.player_number, role=decision.role or out.intent.role,
        behaviour_state=decision.state, sub_state=decision.sub_state, head_action=decision.head_action,
        intention=out.intent.intention, decision=dict(decision.values), changes=changes,
        time_to_ball=out.intent.time_to_ball, fallen=est.fallen, penalized=board.game.penalized,
        pose_field_belief=pose,
        pose_uncertainty_m=max(est.pose.std[0], est.pose.std[1]) if pose is not None else None,
        ball_field_belief=ball, ball_age_s=est.ball.age if ball is not None else None,
        team_ball_field=team_ball,
        head_yaw=head[0] if head is not None else None, active_motion=board.active_motion,
        robots_rel=[(r.rel[0], r.rel[1], r.side, r.age) for r in est.robots]))


def _wait_for_subscriber(pub: zenoh.Publisher, timeout: float) -> None:
    """Until the world's subscriber has reached this session (declarations travel
    asynchronously; a put before that is lost)."""
    deadline = time.monotonic() + timeout
    while not pub.matching_status.matching and time.monotonic() < deadline:
        time.sleep(0.01)


def main(argv: list[str] | None = None) -> int:
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    return run(parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
