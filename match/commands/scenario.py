"""`spl-match scenario FILE_OR_DIR... [--seeds 1,2,3] [--view] [--record DIR] [--jobs N]
[--report FILE]`: run scenario files (docs/scenarios.md) through the real match processes,
judge them from their recordings, print one line per scenario and a summary table, write
a JSON report; exit 1 when a scenario misses its pass rate."""
from __future__ import annotations

import argparse
import signal
import sys
import threading
import time


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "scenario", help="run scenario files (situations judged from the recording)",
        description="Run scenario TOML files (or folders of them): each seed one real match "
                    "(world with the test director, GameController, one process per robot), "
                    "expectations judged from its MCAP log.")
    p.add_argument("paths", nargs="+", metavar="FILE_OR_DIR")
    p.add_argument("--seeds", metavar="1,2,3", help="these seeds for every scenario (default: each file's)")
    p.add_argument("--view", action="store_true", help="show each run live in the spectator")
    p.add_argument("--record", metavar="DIR", help="keep every run's MCAP log here (spl-match replay)")
    p.add_argument("--jobs", type=int, default=1, metavar="N", help="matches at a time (default 1)")
    p.add_argument("--report", default="scenario-report.json", metavar="FILE", help="the JSON report")
    p.set_defaults(func=run)


def parse_seeds(text: str | None) -> list[int] | None:
    if text is None:
        return None
    try:
        seeds = [int(s) for s in text.split(",") if s.strip() != ""]
    except ValueError:
        seeds = []
    if not seeds or any(s < 0 for s in seeds) or len(set(seeds)) != len(seeds):
        raise ValueError(f"--seeds: {text!r}; allowed: distinct integers >= 0, comma separated (1,2,3)")
    return seeds


def run(args: argparse.Namespace) -> int:
    from match.scenario import spec
    from match.scenario.report import report_json, scenario_line, summary_table
    from match.scenario.runner import run_all
    seeds = parse_seeds(args.seeds)
    if not 1 <= args.jobs <= 64:
        raise ValueError(f"--jobs: {args.jobs}; allowed: 1..64")
    files = spec.find(args.paths)
    if not files:
        raise ValueError(f"{' '.join(args.paths)}: no .toml scenario files; allowed: files or folders of them")
    scenarios = [spec.load(f) for f in files]   # every file checked before any process starts
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
    started = time.monotonic()

    def done(result) -> None:
        print(scenario_line(result), flush=True)

    results = run_all(scenarios, seeds, args.jobs, args.record, args.view, on_done=done,
                      echo=lambda line: print(line, flush=True))
    wall = time.monotonic() - started
    print(summary_table(results, wall, args.jobs))
    with open(args.report, "w") as f:
        f.write(report_json(results, wall, args.jobs))
    print(f"report: {args.report}")
    return 0 if all(r.ok for r in results) else 1


if __name__ == "__main__":
    sys.exit(run(argparse.Namespace()))
