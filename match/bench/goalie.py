"""Time one goalie decide() call on typical blackboards (no processes), printed as JSON.

    python -m match.bench goalie [--calls N]

Boards: the ball in the opponent half (CoverGoal/Anticipate), near the goal box with a
striker and an opponent about (shouldClear's later steps), in the goal box (Intercept with
the striker skill), and a shot at the goal (Dive). Four teammates and three robot-filter
tracks each. Each board is decided `calls` times, by a fresh goalie per board, the sim
time advancing one camera frame per call. The budget in a match is a median below 100 us
(issue 13); timings depend on the machine, so only same-run ratios compare.
"""
from __future__ import annotations

import argparse
import json
import math
import statistics
import time

from behaviours.goalie import Goalie, GoalieParams
from field import frames
from field.presets import preset
from robots.comm.team_message import TeamMessage
from robots.representations import (BallModel, Blackboard, Estimate, PoseModel, RobotObstacle, TeamBallModel,
                                    Teammate)

DIMS = preset("current").field
GOAL_X = -DIMS.half_length
FRAME = 0.03


def _board(ball_team, velocity_team=(0.0, 0.0), moving=False, pose=(GOAL_X + 0.3, 0.1, 0.0)) -> Blackboard:
    b = Blackboard(player_number=1, team_number=1)
    rel = frames.point_field_to_rel(ball_team, pose)
    c, s = math.cos(pose[2]), math.sin(pose[2])
    vel_rel = (c * velocity_team[0] + s * velocity_team[1], -s * velocity_team[0] + c * velocity_team[1])
    tracks = tuple(RobotObstacle(rel=frames.point_field_to_rel(p, pose), side=side)
                   for p, side in (((ball_team[0] + 0.6, ball_team[1]), "opponent"),
                                   ((-2.0, 1.5), "team"), ((-3.0, -1.0), "unknown")))
    b.estimate = Estimate(pose=PoseModel(pose_team=pose, std=(0.05, 0.05, 0.05), is_lost=False),
                          ball=BallModel(valid=True, seen=True, rel=rel, team=ball_team, velocity_rel=vel_rel,
                                         velocity_team=velocity_team, moving=moving, age=0.0, uncertainty=0.05),
                          robots=tracks,
                          team_ball=TeamBallModel(team=ball_team, std=0.1, balls_visible_to_team=3))
    for n, p in ((2, (ball_team[0] + 1.0, 0.0)), (3, (-2.0, 1.5)), (4, (-2.5, -1.5)), (5, (0.0, 0.0))):
        msg = TeamMessage(player_number=n, team_number=1, pose_team=(p[0], p[1], 0.0), ball_team=ball_team,
                          ball_age=0.1, ball_valid=True,
                          distance_to_ball=math.hypot(p[0] - ball_team[0], p[1] - ball_team[1]))
        b.teammates[n] = Teammate(msg, 0.0)
    return b


BOARDS = {
    "cover": _board((1.0, 1.0)),
    "near_box": _board((GOAL_X + 0.9, 0.6)),
    "in_box": _board((GOAL_X + 0.5, 0.4)),
    "shot": _board((GOAL_X + 1.3, 0.2), velocity_team=(-2.0, 0.0), moving=True),
}


def time_board(board: Blackboard, calls: int) -> list[float]:
    goalie = Goalie(GoalieParams(), DIMS)
    times = []
    for i in range(calls):
        board.sim_time = 10.0 + i * FRAME
        board.teammate_timeout = 1.0e9
        t0 = time.perf_counter_ns()
        goalie.decide(board)
        times.append((time.perf_counter_ns() - t0) / 1000.0)
    return times


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.bench goalie", description=__doc__.split("\n")[0])
    ap.add_argument("--calls", type=int, default=2000, help="decide() calls per board (default 2000)")
    args = ap.parse_args(argv)
    if args.calls < 1:
        ap.error(f"--calls: {args.calls}; allowed: an integer >= 1")
    out, every = {}, []
    for name, board in BOARDS.items():
        times = time_board(board, args.calls)
        every.extend(times)
        out[name] = {"median_us": round(statistics.median(times), 2),
                     "p90_us": round(sorted(times)[int(0.9 * len(times))], 2)}
    out["all_median_us"] = round(statistics.median(every), 2)
    out["calls_per_board"] = args.calls
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
