"""When each dive puts a ball-stopping part of the body at a lateral distance, measured in
physics from the goalie's squat: the figures DIVE_THRESHOLD is derived from
(behaviours/goalie/params.py).

    python -m behaviours.goalie.dive_timing

Prints JSON: per dive, the seconds from the command until a collision geom lower than a
ball's diameter reaches 0.15 ... 0.40 m to the dive's side (DiveCentre: to both sides),
and the largest reach. Uses the motion bench's single-robot harness and reach measure
(robots/motion/bench.py); deterministic.
"""
from __future__ import annotations

import json

import numpy as np

from robots.motion.bench import DT, _lateral_extent, _runner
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


def main() -> int:
    print(json.dumps({kind: measure(kind) for kind in ("dive_left", "dive_right", "dive_centre")}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
