"""When each dive puts a ball-stopping part of the body at a lateral distance, measured in
physics from the goalie's squat: the figures DIVE_THRESHOLD is derived from
(behaviours/goalie/params.py).

    python -m match.bench dive_timing

Prints JSON: per dive, the seconds from the command until a collision geom lower than a
ball's diameter reaches 0.15 ... 0.40 m to the dive's side (DiveCentre: to both sides),
and the largest reach. Uses the motion bench's single-robot harness and reach measure
(match/bench/motion.py); deterministic.
"""
from __future__ import annotations

import argparse
import json

import numpy as np

from match.bench.motion import DT, _lateral_extent, _runner
from robots.motion.request import MotionRequest

MARKS = (0.15, 0.20, 0.28, 0.35, 0.40)


def measure(kind: str, ticks: int = 120) -> dict:
    h, r = _runner()
    r.run(MotionRequest("squat"), 1.5)
    x, y, th = h.pose2d()
    origin = np.array([x, y])
    times: dict[float, float | None] = {m: None for m in MARKS}
    best = 0.0
    for i in range(ticks):
        r.step(MotionRequest(kind))
        lo, hi = _lateral_extent(h, th, origin)
        reach = hi if kind == "dive_left" else (-lo if kind == "dive_right" else min(hi, -lo))
        best = max(best, reach)
        for m in MARKS:
            if times[m] is None and reach >= m:
                times[m] = round((i + 1) * DT, 3)
    return {"time_to_reach_s": {f"{m:.2f}": t for m, t in times.items()}, "max_reach_m": round(best, 3)}


def main(argv: list[str] | None = None) -> int:
    argparse.ArgumentParser(prog="python -m match.bench dive_timing", description=__doc__.splitlines()[0]).parse_args(argv)
    print(json.dumps({kind: measure(kind) for kind in ("dive_left", "dive_right", "dive_centre")}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
