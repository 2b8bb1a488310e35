"""Benchmark: the striker handoff end to end in the kinematic harness
(behaviours/team/kinematic_sim.py: FieldPlayers, their send policies, Bernoulli loss per
link; no physics), over seeds and loss rates. Prints JSON:

- rolling ball (two players, the ball rolls from one toward the other): the delay from
  the other becoming the best robot (true time to ball) to it claiming, to it being the
  only claimant, the time with two claimants, and the handoffs (1 is right);
- fallen striker (three players): the delay from the fall to another robot claiming.

    python -m behaviours.team.handoff_bench [--seeds 10] [--losses 0,0.3,0.5]
"""
from __future__ import annotations

import argparse
import json
import statistics

from behaviours.team.kinematic_sim import KinematicTeam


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


def run(seeds: int, losses: list[float]) -> dict:
    out = {"seeds": seeds, "losses": {}}
    for loss in losses:
        rows = [rolling(loss, s) for s in range(1, seeds + 1)]
        out["losses"][f"{loss:g}"] = {
            "rolling_claim_after_best": _stats([r[0] for r in rows]),
            "rolling_sole_striker_after_best": _stats([r[1] for r in rows]),
            "rolling_two_striker_s_mean": round(statistics.mean(r[2] for r in rows), 3),
            "rolling_handoffs": sorted({r[3] for r in rows}),
            "fallen_striker_replaced_after": _stats([fallen(loss, s) for s in range(1, seeds + 1)]),
        }
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--losses", default="0,0.3,0.5")
    a = ap.parse_args(argv)
    print(json.dumps(run(a.seeds, [float(x) for x in a.losses.split(",")]), indent=2))


if __name__ == "__main__":
    main()
