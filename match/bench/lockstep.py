"""`python -m match.bench lockstep --json`: the whole process set in lockstep.

For each team size (1v1, 3v3, 5v5, 7v7 by default) one real match: the world process,
the GameController, one process per robot running the full pipeline (body sensing, the
simple behaviour, the motion engine), zenoh between them, WiFi emulation. Per size:
ticks/s and real-time factor of the match (world clock from the first tick to the last,
start-up excluded), the physics-only real-time factor of the world benchmark for the same
robots (match/bench/physics.py, standing), the overhead fraction (what processes and
messaging add to a tick, measured as the machinery run's tick beyond its physics, over
the full match's tick), the largest resident memory of a robot process and of all
processes together. Beside it the same match with
robots that only stand and a world without sensor noise or cameras (`machinery_*`): what
the processes, zenoh and the codecs cost on their own.
"""
from __future__ import annotations

import argparse
import io
import json
import os
import threading
import time

from match import config as mc
from match.conductor import Conductor
from match.zenoh_session import free_port

SIZES = (1, 3, 5, 7)


def rss_mb(pid: int) -> float:
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return 0.0


def cpu_seconds(pid: int) -> float | None:
    """User + system CPU time of a process (/proc/<pid>/stat), None once it is gone."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return None


def load_average() -> float:
    return os.getloadavg()[0]


def run_size(players: int, seconds: float, with_gc: bool, seed: int, machinery: bool = False) -> dict:
    """One match; `machinery`: robots that only stand and a world without noise or cameras,
    so what remains beside physics is the lockstep machinery (processes, zenoh, codecs)."""
    conf = mc.resolve({"match": {"id": f"bench{players}{'m' if machinery else ''}", "players": players,
                                 "max_sim_time": seconds, "seed": seed, "half_length": 600.0,
                                 "dead_timeout": 30.0},
                       "robots": {"stack": "stand" if machinery else "full"},
                       "world": {"senses": "truth" if machinery else "full"},
                       "network": {"port": free_port()}})
    conductor = Conductor(conf, out=io.StringIO(), gc=with_gc)
    box: dict = {}
    thread = threading.Thread(target=lambda: box.setdefault("res", conductor.run()), daemon=True)
    thread.start()
    robot_rss = total_rss = 0.0
    cpu: dict[str, list[tuple[float, float]]] = {}   # child -> (wall, CPU seconds) samples
    while thread.is_alive():
        live = {name: ch.proc.pid for name, ch in conductor.children.items()
                if ch.proc is not None and ch.proc.poll() is None}
        robots = [pid for name, pid in live.items() if name.startswith("robot")]
        if robots:
            robot_rss = max(robot_rss, max(rss_mb(p) for p in robots))
            total_rss = max(total_rss, sum(rss_mb(p) for p in live.values()))
        now = time.monotonic()
        for name, pid in live.items():
            used = cpu_seconds(pid)
            if used is not None:
                cpu.setdefault(name, []).append((now, used))
        time.sleep(0.25)
    res = box["res"]
    conductor.cleanup()
    if res.error or "ticks" not in res.result:
        raise RuntimeError(f"{players}v{players}: {res.error or 'no result'}")
    wall_per_tick = res.result["wall_time"] / max(1, res.result["ticks"])
    return res.result | {"robot_rss_mb": robot_rss, "total_rss_mb": total_rss,
                         "cpu_ms_per_tick": cpu_per_tick(cpu, wall_per_tick)}


def cpu_per_tick(samples: dict[str, list[tuple[float, float]]], wall_per_tick: float) -> dict:
    """CPU milliseconds per tick of the world, the GameController and the mean robot, from
    each process's CPU rate over the second half of its samples (start-up imports excluded)."""
    rate: dict[str, float] = {}
    for name, rows in samples.items():
        rows = rows[len(rows) // 2:]
        if len(rows) >= 2 and rows[-1][0] > rows[0][0]:
            rate[name] = (rows[-1][1] - rows[0][1]) / (rows[-1][0] - rows[0][0])
    robots = [v for k, v in rate.items() if k.startswith("robot")]
    out = {k: round(1000.0 * v * wall_per_tick, 3) for k, v in rate.items() if not k.startswith("robot")}
    if robots:
        out["robot_mean"] = round(1000.0 * sum(robots) / len(robots) * wall_per_tick, 3)
        out["robots_all"] = round(1000.0 * sum(robots) * wall_per_tick, 3)
    out["all"] = round(1000.0 * sum(rate.values()) * wall_per_tick, 3)
    return out


def physics_only_rtf(players: int, seconds: float) -> float:
    from match.bench.physics import run_case
    from match.world.config import DEFAULT_TIMESTEP
    from match.world.world import PhysicsParams
    return run_case(2 * players, "stand", seconds, warmup=0.2, timestep=DEFAULT_TIMESTEP,
                    physics=PhysicsParams(), repeat=1)["rtf"]


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m match.bench lockstep", description=__doc__)
    p.add_argument("--json", action="store_true", help="one JSON object per size")
    p.add_argument("--sizes", default=",".join(map(str, SIZES)), help="players per team, comma-separated")
    p.add_argument("--seconds", type=float, default=20.0,
                   help="simulated seconds per match (20: through READY and SET into PLAYING)")
    p.add_argument("--repeat", type=int, default=1,
                   help="matches per size; the fastest is reported (the machine's speed varies), "
                        "all real-time factors in rtf_runs")
    p.add_argument("--no-gc", action="store_true", help="without the GameController process")
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args(argv)
    for players in (int(x) for x in args.sizes.split(",")):
        load_before = load_average()
        runs = [run_size(players, args.seconds, not args.no_gc, args.seed) for _ in range(max(1, args.repeat))]
        r = max(runs, key=lambda x: x["rtf"])
        m = run_size(players, args.seconds, not args.no_gc, args.seed, machinery=True)
        physics = physics_only_rtf(players, min(args.seconds, 3.0))
        wall, timing = r["wall_time"], r["timing_s"]
        row = {
            "players_per_team": players,
            "ticks_per_s": round(r["ticks"] / wall, 1),
            "rtf": round(r["rtf"], 3),
            "rtf_runs": [round(x["rtf"], 3) for x in runs],
            "physics_only_rtf": physics,
            # what the processes and messaging add to a tick (the machinery run's tick beyond its
            # physics), as a share of the full match's tick wall time
            "overhead_fraction": round((m["wall_time"] - m["timing_s"]["physics"]) / m["ticks"]
                                       / (wall / r["ticks"]), 3),
            # the share of the full match's tick that is not the world's physics step
            # (robot stacks, cameras and sensor noise, messaging)
            "non_physics_fraction": round(1.0 - timing["physics"] / wall, 3),
            "robot_rss_mb": round(r["robot_rss_mb"], 1),
            "total_rss_mb": round(r["total_rss_mb"], 1),
            "tick_ms": {k: round(1000.0 * v / r["ticks"], 3) for k, v in timing.items()},
            # CPU per tick of each process kind: what the 2 cores must fit
            "cpu_ms_per_tick": r["cpu_ms_per_tick"],
            # the same match with standing robots and true sensor readings: the machinery alone
            "machinery_rtf": round(m["rtf"], 3),
            "machinery_non_physics_fraction": round(1.0 - m["timing_s"]["physics"] / m["wall_time"], 3),
            "machinery_tick_ms": {k: round(1000.0 * v / m["ticks"], 3) for k, v in m["timing_s"].items()},
            "machinery_cpu_ms_per_tick": m["cpu_ms_per_tick"],
            "sim_seconds": round(r["sim_time"], 2), "deaths": r["deaths"],
            "load_average": round(load_before, 2),
        }
        print(json.dumps(row) if args.json else row, flush=True)
    return 0
