"""Benchmark: the cost of one FieldPlayer.decide call in PLAYING with four teammates'
messages (claims in their extra), the local skills and head. Prints JSON (microseconds).
Indicative only: wall time on whatever machine runs it.

    python -m match.bench field_player [--calls 5000]
"""
from __future__ import annotations

import argparse
import json
import math
import statistics
import time

from behaviours.team.claim_codec import TeamClaim, encode_claim
from behaviours.team.field_player import FieldPlayer
from field.presets import preset
from gamecontroller.wire import GameState
from robots.comm.team_message import TeamMessage
from robots.representations import (BallModel, Blackboard, Estimate, GameInfo, PoseModel, RobotObstacle,
                                    TeamBallModel, Teammate)


def _board(now: float) -> Blackboard:
    b = Blackboard(3, 7)
    b.sim_time = now
    pose = (-1.0 + 0.01 * math.sin(now), 0.5, 0.2)
    b.estimate = Estimate(
        pose=PoseModel(pose_team=pose, std=(0.1, 0.1, 0.1), is_lost=False),
        ball=BallModel(valid=True, seen=True, rel=(1.0, -0.3), team=(0.0, 0.3), age=0.0),
        robots=(RobotObstacle(rel=(0.8, 0.4), side="opponent"), RobotObstacle(rel=(2.0, -1.0), side="team")),
        team_ball=TeamBallModel(team=(0.0, 0.3), balls_visible_to_team=2))
    b.game = GameInfo(state=GameState.PLAYING, secs_remaining=400, message_budget=800, have_packet=True)
    for n, (x, y, claims) in {1: (-4.2, 0.0, False), 2: (0.5, 0.0, True), 4: (-2.5, -1.0, False),
                              5: (-1.5, 1.8, False)}.items():
        extra = encode_claim(TeamClaim(claims_striker=claims, strength=2.0 + n, held=5.0))
        msg = TeamMessage(player_number=n, team_number=7, pose_team=(x, y, 0.0), time_to_ball=2.0 + n,
                          role="striker" if claims else "defender", extra=extra)
        b.teammates[n] = Teammate(msg, now - 0.5 * n)
    return b


def run(calls: int) -> dict:
    fp = FieldPlayer(3, rules=preset("current"))
    boards = [_board(10.0 + 0.03 * k) for k in range(50)]
    times = []
    for k in range(calls):
        b = boards[k % len(boards)]
        b.sim_time = now = 10.0 + 0.03 * k   # time moves on; the messages stay recent
        b.teammates = {n: Teammate(t.message, now - 0.5 * n) for n, t in b.teammates.items()}
        t0 = time.perf_counter_ns()
        fp.decide(b)
        times.append(time.perf_counter_ns() - t0)
    times = times[calls // 10:]            # warm-up dropped
    return {"calls": len(times), "median_us": statistics.median(times) / 1000.0,
            "p90_us": sorted(times)[int(0.9 * len(times))] / 1000.0, "budget_us": 100.0,
            "note": "indicative: wall time on a shared machine"}


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m match.bench field_player", description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=5000)
    print(json.dumps(run(ap.parse_args(argv).calls), indent=2))


if __name__ == "__main__":
    main()
