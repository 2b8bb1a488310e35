"""`spl-match sweep SWEEP.toml`: many matches over a grid of config values, rows into a
Parquet dataset, a report at the end (match/sweep/)."""
from __future__ import annotations

import argparse
import os
import signal
import threading

from match.sweep import spec as sweep_spec
from match.sweep.backends import LocalBackend, RayBackend, default_jobs
from match.sweep.sweeper import run_sweep


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "sweep", help="play a grid of matches (axes x variants x repeats) and report win/goal rates",
        description="Play every cell x repeat of a sweep file as a full match (as `spl-match run` "
                    "plays it), one Parquet row per match, then write report.md and plots.")
    p.add_argument("sweep_file", metavar="SWEEP.toml")
    p.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="local: worker processes here; ray: one Ray task per match")
    p.add_argument("--address", metavar="ADDR",
                   help="ray: a running cluster (auto, HOST:6379, ray://HOST:10001); default a local Ray")
    p.add_argument("--jobs", type=int, metavar="N",
                   help="local: matches at once (default: cores / cpus_per_match); ray without "
                        "--address: the CPUs of the local Ray")
    p.add_argument("--out", metavar="DIR", help="results folder (default out/sweeps/NAME)")
    p.add_argument("--resume", action="store_true", help="play only the matches missing from --out")
    p.add_argument("--keep-logs", action="store_true", help="keep every match's MCAP log in DIR/logs")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def run(args: argparse.Namespace) -> int:
    spec = sweep_spec.load(args.sweep_file)            # every cell validated before any match
    if args.jobs is not None and args.jobs < 1:
        raise ValueError(f"--jobs: {args.jobs!r}; allowed: 1 or more")
    if args.address and args.backend != "ray":
        raise ValueError(f"--address: {args.address!r} with --backend {args.backend}; allowed: only with --backend ray")
    out = args.out or os.path.join("out", "sweeps", spec.name)
    if args.backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise ValueError("--backend ray: the ray package is not installed (pip install ray)") from None
        backend = RayBackend(spec.cpus_per_match, address=args.address,
                             num_cpus=None if args.address else args.jobs)
    else:
        backend = LocalBackend(args.jobs or default_jobs(spec.cpus_per_match))
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _interrupt)
    outcome = run_sweep(spec, out, backend, resume=args.resume, keep_logs=args.keep_logs,
                        progress=False if args.no_progress else None)
    print(f"sweep {spec.name}: {outcome.played} matches played ({outcome.failed} failed), "
          f"{outcome.skipped} already there, {outcome.total} in all; results {out}, "
          f"report {os.path.join(out, 'report.md')}")
    return 1 if outcome.failed else 0
