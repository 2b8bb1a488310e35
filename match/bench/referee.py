"""`python -m match.bench referee --json [--robots-per-team N] [--ticks T]`: the cost of one
referee tick (decode the view, judge, encode the decision), as the GameController process
pays it every 10 ms control tick."""
from __future__ import annotations

import argparse
import json
import time


def main(argv: list[str]) -> int:
    import msgspec

    from gamecontroller.referee import Referee
    from gamecontroller.referee_view import VIEW_DECODER, VIEW_ENCODER, RefereeView, RobotView

    p = argparse.ArgumentParser(prog="python -m match.bench referee")
    p.add_argument("--json", action="store_true")
    p.add_argument("--robots-per-team", type=int, default=7)
    p.add_argument("--ticks", type=int, default=3000)
    args = p.parse_args(argv)
    if not 0 <= args.robots_per_team <= 20 or args.ticks < 1:
        raise SystemExit("--robots-per-team: 0..20; --ticks: >= 1")
    referee = Referee()
    robots = [RobotView(t, n, ((2 * t - 1) * 0.5 * n, 0.3 * n, 0.0), head_yaw=0.0)
              for t in (0, 1) for n in range(1, args.robots_per_team + 1)]
    encoder = msgspec.msgpack.Encoder()
    views = [VIEW_ENCODER.encode(RefereeView(tick=i, sim_time=i * 0.01,
                                             ball_position=(0.0, 0.0, 0.05), robots=robots))
             for i in range(args.ticks)]
    t0 = time.perf_counter()
    for data in views:
        encoder.encode(referee.step(VIEW_DECODER.decode(data)))
    elapsed = time.perf_counter() - t0
    result = {"bench": "referee", "robots": 2 * args.robots_per_team, "ticks": args.ticks,
              "us_per_tick": elapsed / args.ticks * 1e6, "final_state": referee.game.state.name}
    print(json.dumps(result) if args.json else
          f"{result['us_per_tick']:.0f} us per referee tick, {result['robots']} robots")
    return 0
