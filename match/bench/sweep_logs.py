"""`python -m match.bench sweep_logs [--players 5] [--half-length 20]`: records one match as
the recorder does (zstd chunks) and reports the log's bytes per simulated second, compressed
and uncompressed, and what a 2 x 10 min match would take. Prints JSON; figures are
indicative on a shared machine.
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
from pathlib import Path

from mcap.reader import make_reader

from match.bench.sweep_throughput import write_sweep
from match.sweep.backends import LocalBackend
from match.sweep.dataset import read_rows
from match.sweep.rows import STATUS_OK
from match.sweep.spec import load
from match.sweep.sweeper import run_sweep

FULL_MATCH_S = 2 * 600.0   # s: two 10 min halves


def log_size(args) -> dict:
    folder = Path(tempfile.mkdtemp(prefix="spl-sweep-logs-"))
    spec = load(str(write_sweep(folder, "logs", args.players, args.half_length, 1)))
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
    p = argparse.ArgumentParser(prog="python -m match.bench sweep_logs", description=__doc__.split("\n")[0])
    p.add_argument("--players", type=int, default=5)
    p.add_argument("--half-length", type=float, default=20.0)
    print(json.dumps(log_size(p.parse_args(argv)), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
