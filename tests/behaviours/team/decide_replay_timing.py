"""`python tests/behaviours/team/decide_replay_timing.py REPO GOLDEN [--profile [SORT]]`: the
golden recording's (field_player_golden.py --write) PLAYING calls replayed through fresh
FieldPlayers of the checkout REPO, each decide timed with time.thread_time; prints one JSON
line with the median and mean us per call (the best of 5 passes by median). No physics, so
two checkouts can be compared on the same boards (run them alternately, A B A B, on a loaded
machine). `--profile`: a cProfile of one pass (thread time), sorted by SORT (tottime). A
benchmark, not a test."""
import cProfile
import gc
import json
import os
import pstats
import statistics
import sys
import time

repo, path = os.path.abspath(sys.argv[1]), sys.argv[2]
os.chdir(repo)
sys.path.insert(0, repo)
sys.path.insert(0, os.path.join(repo, "tests", "behaviours", "team"))
import field_player_golden as golden_tool  # noqa: E402

golden = golden_tool.load(path)
gc.collect()
gc.freeze()            # the recording's objects out of the collector's way
variant = golden_tool.variants()["playing"]


def run(times: list[float]) -> None:
    for stream in golden["streams"]:
        player = golden_tool.make_player(stream["number"], variant[2])
        for kind, item in stream["items"]:
            if kind == "event":
                player.on_event(item)
            else:
                board = golden_tool.apply_variant(item, variant)
                t = time.thread_time()
                player.decide(board)
                times.append(time.thread_time() - t)


if "--profile" in sys.argv:
    i = sys.argv.index("--profile")
    sort = sys.argv[i + 1] if len(sys.argv) > i + 1 else "tottime"
    profile = cProfile.Profile(time.thread_time)
    profile.enable()
    run([])
    profile.disable()
    pstats.Stats(profile).sort_stats(sort).print_stats(45)
else:
    best = None
    for _ in range(5):
        times: list[float] = []
        run(times)
        row = (statistics.median(times), statistics.mean(times), len(times))
        best = row if best is None or row[0] < best[0] else best
    print(json.dumps({"repo": repo, "calls": best[2], "median_us": round(best[0] * 1e6, 2),
                      "mean_us": round(best[1] * 1e6, 2)}))
