"""`python -m match.bench sweep_throughput [--players 2] [--half-length 10] [--matches 4]
[--backend local --backend ray] [--jobs 1 --jobs 2]`: plays the same small sweep on each
backend and --jobs value and reports matches per core-hour (matches / wall hours / this
machine's cores), wall time and real-time factor per match. Prints JSON; figures are
indicative on a shared machine.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

from match.sweep.backends import LocalBackend, RayBackend
from match.sweep.dataset import read_rows
from match.sweep.rows import STATUS_OK
from match.sweep.spec import load
from match.sweep.sweeper import run_sweep


def write_sweep(folder: Path, name: str, players: int, half: float, matches: int,
                record: bool = False) -> Path:
    """A sweep file (and its base match file) in `folder`: `matches` repeats of one small match."""
    (folder / "base.toml").write_text(
        f"[match]\nplayers = {players}\nhalf_length = {half}\nhalf_time_break = 1.0\n")
    path = folder / f"{name}.toml"
    path.write_text(f'[sweep]\nname = "{name}"\nbase = "base.toml"\nrepeats = {matches}\nseed = 99\n'
                    f'cpus_per_match = 1\n')
    return path


def throughput(args) -> dict:
    cores = os.cpu_count() or 1
    runs = []
    for backend_name in args.backend or ["local", "ray"]:
        for jobs in args.jobs or [1, 2]:
            folder = Path(tempfile.mkdtemp(prefix="spl-sweep-bench-"))
            spec = load(str(write_sweep(folder, f"b{backend_name}{jobs}", args.players, args.half_length,
                                   args.matches)))
            backend = (LocalBackend(jobs) if backend_name == "local"
                       else RayBackend(cpus_per_match=max(1, cores // jobs), num_cpus=cores))
            start = time.monotonic()
            run_sweep(spec, folder / "out", backend, progress=False, report=False)
            wall = time.monotonic() - start
            rows = [r for r in read_rows(folder / "out").to_pylist()]
            ok = [r for r in rows if r["status"] == STATUS_OK]
            runs.append({
                "backend": backend_name, "jobs": jobs, "matches": len(rows), "ok": len(ok),
                "wall_s": round(wall, 1),
                "matches_per_core_hour": round(len(ok) / (wall / 3600.0) / cores, 2),
                "matches_per_hour": round(len(ok) / (wall / 3600.0), 2),
                "match_wall_s_mean": round(statistics.mean(r["wall_time"] for r in ok), 1) if ok else None,
                "rtf_mean": round(statistics.mean(r["rtf"] for r in ok), 3) if ok else None,
            })
            shutil.rmtree(folder, ignore_errors=True)
    return {"bench": "sweep_throughput", "players": args.players, "half_length_s": args.half_length,
            "cores": cores, "load_avg_1min_at_end": os.getloadavg()[0],
            "note": "shared machine: indicative only", "runs": runs}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m match.bench sweep_throughput", description=__doc__.split("\n")[0])
    p.add_argument("--players", type=int, default=2)
    p.add_argument("--half-length", type=float, default=10.0)
    p.add_argument("--matches", type=int, default=4)
    p.add_argument("--backend", action="append", choices=("local", "ray"))
    p.add_argument("--jobs", action="append", type=int)
    print(json.dumps(throughput(p.parse_args(argv)), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
