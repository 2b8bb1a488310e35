"""`python -m match.bench compare --json --tree A --tree B`: source trees against each other
in real matches, interleaved (A B A B ...), because this machine's speed drifts by up to a
third within minutes and only interleaved runs compare.

Each tree is a checkout of this project (e.g. `git worktree add /tmp/base HEAD~3`); its match
runs in a fresh interpreter with the tree first on PYTHONPATH, as the lockstep benchmark's
match (match/bench/lockstep.py: the world, the GameController, one process per robot). Prints
one JSON object per match (tree, round, rtf, cpu_ms_per_tick) and one summary per tree with
the medians.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys

_MATCH = ("import json, sys\n"
          "from match.bench.lockstep import run_size\n"
          "r = run_size(int(sys.argv[1]), float(sys.argv[2]), True, int(sys.argv[3]))\n"
          "print('RESULT ' + json.dumps({'rtf': r['rtf'], 'cpu_ms_per_tick': r['cpu_ms_per_tick']}))\n")


def run_match(tree: str, players: int, seconds: float, seed: int) -> dict:
    env = {**os.environ, "PYTHONPATH": os.path.abspath(tree)}
    out = subprocess.run([sys.executable, "-c", _MATCH, str(players), str(seconds), str(seed)],
                         cwd=tree, env=env, capture_output=True, text=True)
    lines = [ln for ln in out.stdout.splitlines() if ln.startswith("RESULT ")]
    if out.returncode != 0 or not lines:
        raise RuntimeError(f"tree {tree}: the match failed: {out.stderr.strip()[-500:]}")
    return json.loads(lines[-1][len("RESULT "):])


def summary(tree: str, runs: list[dict]) -> dict:
    return {"tree": tree, "runs": len(runs),
            "rtf_median": round(statistics.median(r["rtf"] for r in runs), 3),
            "cpu_all_median": round(statistics.median(r["cpu_ms_per_tick"]["all"] for r in runs), 2),
            "robot_cpu_median": round(statistics.median(r["cpu_ms_per_tick"].get("robot_mean", 0.0)
                                                        for r in runs), 3)}


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m match.bench compare", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--json", action="store_true", help="JSON lines (the only output form)")
    p.add_argument("--tree", action="append", required=True, help="a source tree; repeat for each")
    p.add_argument("--players", type=int, default=5, help="players per team")
    p.add_argument("--seconds", type=float, default=15.0, help="simulated seconds per match")
    p.add_argument("--rounds", type=int, default=3, help="matches per tree, interleaved")
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args(argv)
    for tree in args.tree:
        if not os.path.isfile(os.path.join(tree, "match", "bench", "lockstep.py")):
            p.error(f"--tree: {tree!r}; allowed: a checkout of this project (has match/bench/lockstep.py)")
    runs: list[list[dict]] = [[] for _ in args.tree]   # by position: a tree may be given twice (A/A)
    for k in range(args.rounds):
        for i, tree in enumerate(args.tree):
            r = run_match(tree, args.players, args.seconds, args.seed)
            runs[i].append(r)
            print(json.dumps({"tree": tree, "round": k, **r}), flush=True)
    for tree, rows in zip(args.tree, runs):
        print(json.dumps(summary(tree, rows)), flush=True)
    return 0
