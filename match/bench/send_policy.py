"""Benchmark: the budget-paced, change-driven send policy against today's fixed interval
(one message a robot every players * game time / (0.9 * budget) s, 5.6 s for 5 players),
over simulated 2 x 10 min games of a 5-player team (robots/comm/send_sim.py), at 0 % and
30 % Bernoulli loss, several seeds. Prints JSON: messages counted against the budget, the
fewest left, and the delay (s) from a change in one robot to a teammate knowing it (per
teammate) and to the whole team knowing it, for urgent changes (striker claims handing
over) and for all changes.

    python -m match.bench send_policy [--seeds 4] [--losses 0,0.3]
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import statistics

from robots.comm.send_policy import FixedIntervalPolicy, SendPolicyParams, TeamSendPolicy
from robots.comm.send_sim import SimConfig, simulate_team


def fixed_interval(players: int, budget: int, game_time: float) -> float:
    """Today's interval (match/robot_process.py team_send_policy, interval 0)."""
    return max(0.5, players * game_time / (0.9 * max(1, budget)))


def run(seeds: int, losses: list[float], players: int = 5) -> dict:
    out: dict = {"players": players, "seeds": seeds, "half_duration_s": 600.0, "policies": {}}
    interval = fixed_interval(players, 1200, 1200.0)
    makers = {
        "budget_paced": lambda n: TeamSendPolicy(SendPolicyParams(players=players)),
        f"fixed_{interval:.2f}s": lambda n: FixedIntervalPolicy(interval, (n - 1) * interval / players),
    }
    for name, make in makers.items():
        per_loss = {}
        for loss in losses:
            rows = [simulate_team(make, SimConfig(players=players, loss=loss, seed=s)) for s in range(1, seeds + 1)]
            per_loss[f"{loss:g}"] = {
                "counted_max": max(r.counted for r in rows), "budget": rows[0].budget,
                "over_budget_max": max(r.over_budget for r in rows),
                "min_budget_left": min(r.min_budget_left for r in rows),
                **{f"{kind}_{stat}_s": round(statistics.mean(getattr(getattr(r, kind), stat) for r in rows), 3)
                   for kind in ("urgent_per_teammate", "urgent_whole_team", "any_per_teammate", "any_whole_team")
                   for stat in ("mean", "p50", "p95")},
                "urgent_whole_team_max_s": round(max(r.urgent_whole_team.max for r in rows), 3),
                "unresolved_changes": sum(r.any_whole_team.unresolved for r in rows),
            }
        out["policies"][name] = per_loss
    out["params"] = dataclasses.asdict(SendPolicyParams(players=players))
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m match.bench send_policy", description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--losses", default="0,0.3")
    ap.add_argument("--players", type=int, default=5)
    a = ap.parse_args(argv)
    losses = [float(x) for x in a.losses.split(",")]
    print(json.dumps(run(a.seeds, losses, a.players), indent=2))


if __name__ == "__main__":
    main()
