"""`python tests/behaviours/team/decide_timing.py REPO [TICKS]`: the stack bench
(match.bench.stack.run: 5v5 in one process, PLAYING, seed 1) run from the checkout REPO,
every behaviour's decide timed with time.thread_time; prints one JSON line with the median
and mean ms per call for the field players and the goalie. Run two checkouts alternately
(A B A B) to compare them on a loaded machine. A benchmark, not a test."""
import json
import os
import statistics
import sys
import time

repo, ticks = os.path.abspath(sys.argv[1]), int(sys.argv[2]) if len(sys.argv) > 2 else 1500
os.chdir(repo)
sys.path.insert(0, repo)
import match.bench.stack as stack  # noqa: E402
import match.robot_process as rp  # noqa: E402

times: dict[str, list[float]] = {"goalie": [], "field": []}
_build = rp.build_runtime


def build(args, timer=None):
    rt = _build(args, timer)
    acc = times["field" if type(rt.behaviour).__name__ == "FieldPlayer" else "goalie"]
    decide = rt.behaviour.decide

    def timed(board):
        t = time.thread_time()
        out = decide(board)
        acc.append(time.thread_time() - t)
        return out
    rt.behaviour.decide = timed
    return rt


rp.build_runtime = build
row = stack.run(5, ticks, 1, "playing")
print(json.dumps({"repo": repo, "ticks": ticks,
                  "field_median_ms": round(1e3 * statistics.median(times["field"]), 4),
                  "field_mean_ms": round(1e3 * statistics.mean(times["field"]), 4),
                  "field_calls": len(times["field"]),
                  "goalie_median_ms": round(1e3 * statistics.median(times["goalie"]), 4),
                  "goalie_calls": len(times["goalie"]),
                  "behaviour_stage_ms_per_call": row["stages"]["behaviour"]["ms_per_call"]}), flush=True)
