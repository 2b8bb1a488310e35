"""What a scenario costs beyond a match of its size: `python -m match.bench scenario
[--repeats 3] [--json] [FILE]` runs the scenario (default: the machinery stand scenario)
and a plain match with the same robots and simulated time, interleaved, through the
same conductor, and prints the wall time of each and its start-up share (wall minus the
world's own stepping time: process start, world build, GameController start state,
recorder, log reading and judging) as JSON. Indicative on a shared machine."""
from __future__ import annotations

import argparse
import io
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

from match.conductor import Conductor
from match.scenario import spec
from match.scenario.runner import run_seed
from match.zenoh_session import free_port

DEFAULT = Path(__file__).resolve().parents[2] / "scenarios" / "machinery" / "stand_stays_in_rectangle.toml"


def plain_match(scenario: spec.Scenario, seed: int) -> tuple[float, float]:
    """(wall s, world stepping s) of a match of the scenario's size: its robots where it puts
    them, recorded, the same simulated time; no director, nothing judged."""
    with tempfile.TemporaryDirectory(prefix="spl-bench-") as d:
        conf = scenario.match_config(seed, f"bench{os.getpid()}", record=os.path.join(d, "m.mcap"),
                                     port=free_port())
        os.makedirs(os.path.join(d, "logs"))
        t0 = time.monotonic()
        result = Conductor(conf, out=io.StringIO(), workdir=os.path.join(d, "logs")).run()
        wall = time.monotonic() - t0
        if result.error:
            raise RuntimeError(result.error)
        return wall, float(result.result["wall_time"])


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m match.bench scenario", description=__doc__.split("\n")[0])
    p.add_argument("file", nargs="?", default=str(DEFAULT))
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    scenario = spec.load(args.file)
    rows = []
    for i in range(args.repeats):
        t0 = time.monotonic()
        r = run_seed(scenario, seed=1 + i)
        scenario_wall = time.monotonic() - t0
        match_wall, match_stepping = plain_match(scenario, seed=1 + i)
        rows.append({"scenario_wall_s": scenario_wall, "scenario_start_up_s": r.start_up_s,
                     "scenario_passed": r.passed, "match_wall_s": match_wall,
                     "match_start_up_s": match_wall - match_stepping})
    med = {k: statistics.median(row[k] for row in rows) for k in rows[0] if k != "scenario_passed"}
    out = {"file": args.file, "robots": len(scenario.robots), "sim_time_s": scenario.duration,
           "repeats": args.repeats, "median": {k: round(v, 3) for k, v in med.items()},
           "scenario_extra_s": round(med["scenario_wall_s"] - med["match_wall_s"], 3), "runs": rows}
    print(json.dumps(out, indent=None if args.json else 2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
