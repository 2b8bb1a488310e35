"""Benchmark: the striker handoff end to end in the kinematic harness
(behaviours/team/kinematic_sim.py: FieldPlayers, their send policies, Bernoulli loss per
link; no physics), over seeds and loss rates. Prints JSON:

- rolling ball (two players, the ball rolls from one toward the other): the delay from
  the other becoming the best robot (true time to ball) to it claiming, to it being the
  only claimant, the time with two claimants, and the handoffs (1 is right);
- fallen striker (three players): the delay from the fall to another robot claiming;
- a team of four field players for `--team-seconds` s of PLAYING with the ball sent to a
  random spot every 6-12 s by the test director's hand (the harness has no opponents):
  behaviours.team.metrics over the roles sampled at 10 Hz (no / two strikers, handoffs,
  best-to-striker delay) and the messages sent.

    python -m match.bench handoff [--seeds 10] [--losses 0,0.3,0.5]
"""
from __future__ import annotations

import argparse
import json
import statistics

import random

from behaviours.team.kinematic_sim import KinematicTeam
from behaviours.team.metrics import team_play_metrics


def _stats(values: list[float | None]) -> dict:
    done = sorted(v for v in values if v is not None)
    return {"n": len(values), "missing": len(values) - len(done),
            "median_s": round(statistics.median(done), 3) if done else None,
            "max_s": round(done[-1], 3) if done else None}


def rolling(loss: float, seed: int) -> tuple[float | None, float | None, float, int]:
    sim = KinematicTeam({2: (0.0, -2.2, 1.57), 3: (0.0, 2.2, -1.57)}, (0.0, -1.9), loss=loss, seed=seed)
    sim.run(7.0)
    sim.kick_ball((0.0, 1.6))
    best = None
    for _ in range(800):
        sim.run(0.01)
        if best is None and sim.true_time_to_ball(3) < sim.true_time_to_ball(2):
            best = sim.now
    r = sim.result
    claimed = r.first_time(lambda w: 3 in w, after=best)
    alone = r.first_time(lambda w: w == (3,), after=best)
    two = sum(b[0] - a[0] for a, b in zip(r.claims, r.claims[1:]) if a[0] >= 7.0 and len(a[1]) >= 2)
    return (None if claimed is None else claimed - best, None if alone is None else alone - best, two,
            r.handoffs())


def fallen(loss: float, seed: int) -> float | None:
    sim = KinematicTeam({2: (-1.0, 0.0, 0.0), 3: (-1.0, 1.5, 0.0), 4: (-3.0, -1.0, 0.0)}, (-0.6, 0.0),
                        loss=loss, seed=seed)
    sim.run(8.0)
    sim.fall(2, 12.0)
    sim.run(8.0)
    t = sim.result.first_time(lambda w: len(w) >= 1 and 2 not in w, after=8.0)
    return None if t is None else t - 8.0


TEAM_POSES = {2: (-1.0, 0.5, 0.0), 3: (-2.0, -1.5, 0.0), 4: (-3.0, 1.0, 0.0), 5: (-0.5, -2.0, 0.0)}


def team_play(sim: KinematicTeam, seed: int, seconds: float):
    """`sim` played for `seconds` with a hand sending the ball to a random spot every
    6-12 s (seeded): its team-play metrics (behaviours/team/metrics.py)."""
    rng = random.Random(seed * 7919)
    samples = []
    start = sim.set_time
    next_move = start + rng.uniform(6.0, 12.0)
    while sim.now < start + seconds:
        sim.run(0.1)
        if sim.now >= next_move:      # a hand sends the ball somewhere else
            target = (rng.uniform(-3.5, 3.5), rng.uniform(-2.5, 2.5))
            dx, dy = target[0] - sim.ball[0], target[1] - sim.ball[1]
            d = max(1e-6, (dx * dx + dy * dy) ** 0.5)
            v = (2.0 * 0.4 * d) ** 0.5   # rolls to a stop at the target (deceleration 0.4 m/s^2)
            sim.kick_ball((v * dx / d, v * dy / d))
            next_move = sim.now + rng.uniform(6.0, 12.0)
        if sim.now >= start:
            for n, r in sim.robots.items():
                out = sim.outputs[n]
                samples.append((sim.now, 0, n, "striker" if r.claims else out.decision.role,
                                out.decision.sub_state, sim.true_time_to_ball(n)))
    return team_play_metrics(samples, [(start, sim.now)])[0]


def team(loss: float, seed: int, seconds: float) -> dict:
    sim = KinematicTeam(TEAM_POSES, (0.0, 0.0), loss=loss, seed=seed)
    m = team_play(sim, seed, seconds)
    return {"no_striker_share": m.no_striker_share, "multi_striker_share": m.multi_striker_share,
            "handoffs": m.handoffs, "best_changes": m.best_changes, "best_missed": m.best_missed,
            "best_to_striker_median_s": m.best_to_striker_median_s, "messages": sim.result.messages_sent}


def run(seeds: int, losses: list[float], team_seconds: float = 120.0) -> dict:
    out = {"seeds": seeds, "team_seconds": team_seconds, "losses": {}}
    for loss in losses:
        rows = [rolling(loss, s) for s in range(1, seeds + 1)]
        out["losses"][f"{loss:g}"] = {
            "rolling_claim_after_best": _stats([r[0] for r in rows]),
            "rolling_sole_striker_after_best": _stats([r[1] for r in rows]),
            "rolling_two_striker_s_mean": round(statistics.mean(r[2] for r in rows), 3),
            "rolling_handoffs": sorted({r[3] for r in rows}),
            "fallen_striker_replaced_after": _stats([fallen(loss, s) for s in range(1, seeds + 1)]),
        }
        teams = [team(loss, s, team_seconds) for s in range(1, min(seeds, 4) + 1)]
        out["losses"][f"{loss:g}"]["team_of_four"] = {
            key: round(statistics.mean(t[key] for t in teams), 4)
            for key in ("no_striker_share", "multi_striker_share", "handoffs", "best_changes", "best_missed",
                        "messages")} | {
            "best_to_striker_median_s": round(statistics.median(
                t["best_to_striker_median_s"] for t in teams if t["best_to_striker_median_s"] is not None), 3),
            "matches": len(teams)}
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m match.bench handoff", description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--losses", default="0,0.3,0.5")
    ap.add_argument("--team-seconds", type=float, default=120.0)
    a = ap.parse_args(argv)
    print(json.dumps(run(a.seeds, [float(x) for x in a.losses.split(",")], a.team_seconds), indent=2))


if __name__ == "__main__":
    main()
