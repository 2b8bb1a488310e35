"""`python tests/behaviours/team/decide_replay_ab.py REPO_A REPO_B GOLDEN [--warm] [--passes N]`:
the golden recording's (field_player_golden.py --write) PLAYING calls replayed through fresh
FieldPlayers of two checkouts loaded side by side in this process, call by call A then B on
the same board, each decide timed with time.thread_time. By default the caches are evicted
before every call (match.bench.stack.CacheEvictor: what the other processes of a match do
between two camera frames of a robot), so a call costs about what it costs in a match; the
one-process replay (decide_replay_timing.py) keeps everything warm and is 4-5 times cheaper.
Pairing the calls cancels the loaded machine's drift, which swamps a difference of 10-20 %
between two runs minutes apart. Prints one JSON line: the median us per call of A and of B
and the median of the per-call ratios B/A. A benchmark, not a test."""
import argparse
import gc
import importlib
import json
import os
import statistics
import sys
import time

PACKAGES = ("behaviours", "robots", "field", "gamecontroller", "match", "field_player_golden")


def load_tree(repo: str):
    """This checkout's golden tool, cache evictor and FieldPlayer factory (as
    field_player_golden.make_player), its modules loaded under their own names (the other
    checkout's are taken out of sys.modules first, and kept alive by their objects)."""
    for name in list(sys.modules):
        if name.split(".")[0] in PACKAGES:
            del sys.modules[name]
    sys.path[:0] = [repo, os.path.join(repo, "tests", "behaviours", "team")]
    try:
        golden_tool = importlib.import_module("field_player_golden")
        evictor = importlib.import_module("match.bench.stack").CacheEvictor
        field_player = importlib.import_module("behaviours.team.field_player")
        team_params = importlib.import_module("behaviours.team.params").TeamParams
        shared = importlib.import_module("behaviours.team.shared_skills")
        rules = importlib.import_module("field.presets").preset("current")
    finally:
        del sys.path[:2]
    assert field_player.__file__.startswith(repo), field_player.__file__

    def make_player(number: int, fixed_role: str):
        params = team_params()
        return field_player.FieldPlayer(number, params, rules, skills=shared.SharedSkills(params),
                                        head=shared.SharedHead(), fixed_role=fixed_role)
    return golden_tool, evictor, make_player


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("repo_a")
    ap.add_argument("repo_b")
    ap.add_argument("golden")
    ap.add_argument("--warm", action="store_true", help="no cache eviction between calls")
    ap.add_argument("--passes", type=int, default=1)
    args = ap.parse_args()
    tool_a, evictor_cls, make_a = load_tree(os.path.abspath(args.repo_a))
    golden = tool_a.load(args.golden)        # the recording's objects: A's classes
    _, _, make_b = load_tree(os.path.abspath(args.repo_b))
    variant = tool_a.variants()["playing"]
    gc.collect()
    gc.freeze()
    evict = None if args.warm else evictor_cls(1)
    times_a: list[float] = []
    times_b: list[float] = []
    for _ in range(args.passes):
        for stream in golden["streams"]:
            players = (make_a(stream["number"], variant[2]), make_b(stream["number"], variant[2]))
            for i, (kind, item) in enumerate(stream["items"]):
                if kind == "event":
                    for player in players:
                        player.on_event(item)
                    continue
                board = tool_a.apply_variant(item, variant)
                pairs = ((players[0], times_a), (players[1], times_b))
                for player, times in (pairs if i % 2 == 0 else pairs[::-1]):   # A first, then B first
                    if evict is not None:
                        evict()
                    t = time.thread_time()
                    player.decide(board)
                    times.append(time.thread_time() - t)
    ratios = [b / a for a, b in zip(times_a, times_b) if a > 0.0]
    print(json.dumps({"repo_a": os.path.abspath(args.repo_a), "repo_b": os.path.abspath(args.repo_b),
                      "cold": evict is not None, "calls": len(times_a),
                      "a_median_us": round(statistics.median(times_a) * 1e6, 2),
                      "b_median_us": round(statistics.median(times_b) * 1e6, 2),
                      "median_ratio_b_over_a": round(statistics.median(ratios), 4),
                      "load_average": os.getloadavg()[0]}))


if __name__ == "__main__":
    main()
