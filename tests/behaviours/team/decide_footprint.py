"""`python tests/behaviours/team/decide_footprint.py GOLDEN`: how much code a field player's
call enters, counted, not timed: the golden recording's (field_player_golden.py --write)
PLAYING calls replayed through fresh FieldPlayers of this checkout under sys.setprofile,
per call the distinct Python functions entered, the Python calls and the distinct C
functions called; medians over the defend/support calls (the median call of a match) and
over all. On a robot every call runs with caches evicted by the other processes, and its
cost follows the code and data it touches (docs/performance.md, "Where the field player's
in-match call goes"): this count does not depend on the machine's load. Prints one JSON
line. A benchmark, not a test."""
import json
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import field_player_golden as tool  # noqa: E402  (this checkout's, REPO first on sys.path)


def main() -> None:
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    golden = tool.load(sys.argv[1])
    variant = tool.variants()["playing"]
    rows = {"defend_support": [], "all": []}
    for stream in golden["streams"]:
        player = tool.make_player(stream["number"], variant[2])
        for kind, item in stream["items"]:
            if kind == "event":
                player.on_event(item)
                continue
            board = tool.apply_variant(item, variant)
            codes, c_funcs, calls = set(), set(), [0]

            def profile(frame, event, arg):
                if event == "call":
                    calls[0] += 1
                    codes.add(frame.f_code)
                elif event == "c_call":
                    c_funcs.add(arg)
            sys.setprofile(profile)
            out = player.decide(board)
            sys.setprofile(None)
            row = (len(codes), calls[0], len(c_funcs))
            rows["all"].append(row)
            if out.decision.sub_state in ("defend", "support"):
                rows["defend_support"].append(row)
    result = {"repo": tool.REPO, "calls": len(rows["all"])}
    for name, got in rows.items():
        result[name] = {"python_functions": statistics.median(r[0] for r in got),
                        "python_calls": statistics.median(r[1] for r in got),
                        "c_functions": statistics.median(r[2] for r in got), "calls": len(got)}
    print(json.dumps(result))


if __name__ == "__main__":
    main()
