"""Sweep benchmarks (print JSON; figures are indicative on a shared machine).

    python -m match.sweep.bench throughput [--players 2] [--half-length 10] [--matches 4]
        [--backend local --backend ray] [--jobs 1 --jobs 2]
  plays the same small sweep on each backend and --jobs value and reports matches per
  core-hour (matches / wall hours / this machine's cores), wall time and real-time
  factor per match.

    python -m match.sweep.bench logs [--players 5] [--half-length 20]
  records one match as the recorder does (zstd chunks) and reports the log's bytes per
  simulated second, compressed and uncompressed, and what a 2 x 10 min match would take.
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

from mcap.reader import make_reader

from match.sweep.backends import LocalBackend, RayBackend
from match.sweep.dataset import read_rows
from match.sweep.rows import STATUS_OK
from match.sweep.spec import load
from match.sweep.sweeper import run_sweep

FULL_MATCH_S = 2 * 600.0   # s: two 10 min halves


def _sweep(folder: Path, name: str, players: int, half: float, matches: int,
           record: bool = False) -> Path:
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
            spec = load(str(_sweep(folder, f"b{backend_name}{jobs}", args.players, args.half_length,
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


def log_size(args) -> dict:
    folder = Path(tempfile.mkdtemp(prefix="spl-sweep-logs-"))
    spec = load(str(_sweep(folder, "logs", args.players, args.half_length, 1)))
    run_sweep(spec, folder / "out", LocalBackend(1), keep_logs=True, progress=False, report=False)
    row = read_rows(folder / "out").to_pylist()[0]
    path = Path(row["log_path"] or "")
    if row["status"] != STATUS_OK or not path.exists():
        raise SystemExit(f"the match failed: {row['error']}")
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    compressed = sum(c.compressed_size for c in summary.chunk_indexes)
    uncompressed = sum(c.uncompressed_size for c in summary.chunk_indexes)
    size = path.stat().st_size
    fixed = size - compressed                       # the model attachment, indexes, summary
    full_sim = row["sim_time"] - 2 * args.half_length + FULL_MATCH_S   # same kick-off overhead
    per_s = compressed / row["sim_time"]
    result = {"bench": "sweep_log_size", "players": args.players, "half_length_s": args.half_length,
              "sim_time_s": round(row["sim_time"], 1), "file_bytes": size,
              "chunks": len(summary.chunk_indexes), "chunk_bytes_compressed": compressed,
              "chunk_bytes_uncompressed": uncompressed,
              "compression_ratio": round(uncompressed / compressed, 2) if compressed else None,
              "chunk_bytes_per_sim_s": round(per_s),
              "fixed_bytes": fixed,
              "full_match_sim_s": round(full_sim, 1),
              "full_match_mb_estimate": round((fixed + per_s * full_sim) / 1e6, 1),
              "full_match_mb_uncompressed_estimate": round(
                  (fixed + uncompressed / row["sim_time"] * full_sim) / 1e6, 1)}
    shutil.rmtree(folder, ignore_errors=True)
    return result


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m match.sweep.bench")
    sub = p.add_subparsers(dest="what", required=True)
    t = sub.add_parser("throughput")
    t.add_argument("--players", type=int, default=2)
    t.add_argument("--half-length", type=float, default=10.0)
    t.add_argument("--matches", type=int, default=4)
    t.add_argument("--backend", action="append", choices=("local", "ray"))
    t.add_argument("--jobs", action="append", type=int)
    lg = sub.add_parser("logs")
    lg.add_argument("--players", type=int, default=5)
    lg.add_argument("--half-length", type=float, default=20.0)
    args = p.parse_args(argv)
    result = throughput(args) if args.what == "throughput" else log_size(args)
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
