"""`python -m match.bench stack --json`: the CPU cost of one robot's stack and of the world's
simulated senses, stage by stage, in one process (no zenoh, no process boundaries).

A match of `--players` per team runs in lockstep in this process: the world (physics, sensor
noise, simulated cameras) and every robot's RobotRuntime as match/robot_process.py wires it
(sensing pipeline, the behaviour, motion engine), each SensorFrame through the msgpack
codec as on the wire. Times are thread CPU time (time.thread_time), so other work on the
machine inflates them less than wall time. Per stage: ms per tick (averaged over robots and
ticks) and ms per call (the camera-frame stages run on every CAMERA_EVERY_TICKS-th tick).
"""
from __future__ import annotations

import argparse
import json
import time

from robots.stage_timer import StageTimer

def _playing_packet(players: int) -> bytes:
    """A GameController packet for PLAYING, as the robots get it in a match after kick-off."""
    from gamecontroller import wire
    return wire.encode_game_control_data(wire.GameControlData(
        players_per_team=players, state=wire.GameState.PLAYING, kicking_team=1, secs_remaining=600,
        teams=(wire.TeamInfo(team_number=1), wire.TeamInfo(team_number=2))))


class CacheEvictor:
    """What the other processes of a match do to a robot's caches between two of its ticks:
    touch 12 MB of memory and run unrelated Python over scattered objects. With it before
    every robot step, the in-process step costs what it costs in a real match (measured
    14 December: 0.85 ms against 0.87 in a 5v5 match, 0.43 without it)."""

    def __init__(self, seed: int) -> None:
        import numpy as np
        self._rng = np.random.default_rng(seed)
        self._memory = np.zeros(12 * 1024 * 1024 // 8)
        self._objects = [{"k": i, "v": [i, str(i)], "f": float(i)} for i in range(60000)]

    def __call__(self) -> float:
        self._memory += 1.0
        total = 0.0
        for i in self._rng.integers(0, len(self._objects), 4000).tolist():
            o = self._objects[i]
            total += o["f"] + len(o["v"][1])
        return total


def run(players: int, ticks: int, seed: int, state: str = "initial", cold: bool = False,
        behaviour: str = "runswift2012") -> dict:
    from match import config as mc
    from match.robot_process import build_runtime, parse_args
    from match.world.robot_senses import RobotSenses
    from match.world.server import build_world
    from robots.interface import decode_sensor_frame, encode
    conf = mc.resolve({"match": {"id": "stack", "players": players, "seed": seed}})
    world = build_world(conf)
    timer = StageTimer()
    senses = RobotSenses(world, conf.seed, timer=timer)   # as the world server's full senses
    runtimes = {}
    for rid in world.robot_ids:
        args = parse_args(["--match-id", "stack", "--team", str(rid.team), "--number", str(rid.number),
                           "--connect", "tcp/127.0.0.1:0", "--seed", str(seed), "--players", str(players),
                           "--behaviour", behaviour])
        runtimes[rid] = build_runtime(args, timer)
    robot_total = world_senses = physics = 0.0
    packet = _playing_packet(players) if state == "playing" else None
    evict = CacheEvictor(seed) if cold else None
    for k in range(ticks):
        gc = packet if packet is not None and k % 50 == 0 else None   # 2 Hz, as the GameController
        actuators = {}
        for rid, rt in runtimes.items():
            t0 = time.thread_time()
            data = encode(senses(rid))
            world_senses += time.thread_time() - t0
            if evict is not None:
                evict()
            t1 = time.thread_time()
            frame, _, _ = rt.step(decode_sensor_frame(data), [], gc)
            t2 = time.thread_time()
            actuators[rid] = frame
            robot_total += t2 - t1
        t0 = time.thread_time()
        world.step(actuators)
        physics += time.thread_time() - t0
    robot_ticks = ticks * len(runtimes)
    stages = {label: {k: v for k, v in row.items() if k != "hist"}     # the bench prints p50/p90
              for label, row in timer.table(robot_ticks).items()}
    return {"players_per_team": players, "ticks": ticks, "state": state, "cold": cold,
            "robot_ms_per_tick": round(1000.0 * robot_total / robot_ticks, 4),
            "world_senses_ms_per_robot_tick": round(1000.0 * world_senses / robot_ticks, 4),
            "physics_ms_per_tick": round(1000.0 * physics / ticks, 4),
            "cpu_ms_per_tick_all": round(1000.0 * (robot_total + world_senses + physics) / ticks, 3),
            "stages": stages}


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m match.bench stack", description=__doc__)
    p.add_argument("--json", action="store_true", help="one JSON object per size")
    p.add_argument("--sizes", default="1", help="players per team, comma-separated")
    p.add_argument("--ticks", type=int, default=600, help="control ticks (10 ms each)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--state", choices=("initial", "playing"), default="initial",
                   help="the game state the robots are told: initial (they stand) or playing "
                        "(they walk to the ball and kick, as in a match)")
    p.add_argument("--cold", action="store_true",
                   help="evict the caches before every robot step (CacheEvictor), as the other "
                        "processes of a match do: the robot's CPU as in a match")
    p.add_argument("--behaviour", default="runswift2012", help="the robots' behaviour (behaviours/registry.py)")
    args = p.parse_args(argv)
    for players in (int(x) for x in args.sizes.split(",")):
        row = run(players, args.ticks, args.seed, args.state, args.cold, args.behaviour)
        print(json.dumps(row) if args.json else row, flush=True)
    return 0
