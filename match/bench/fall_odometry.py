"""Fall odometry against the truth: a robot pushed over forward, backward, left or right
and up again, with robots/sensing/fall_odometry.py's turn and shift beside the true ones.

    python -m match.bench fall_odometry --json [--trials N] [--seed S]

Single robot on a plane (robots/motion/sim_harness.py, the world's physics step), the
MotionEngine through the robot's own body-state estimate, as match/bench/getups.py. Each
trial stands 1 s at a random heading, is pushed at the torso (60 N for 0.1 s, the direction
within 0.2 rad of the named one), and is asked to stand until it stands in the walk's stance
(or 22 s have passed), then 1 s more. The truth is the feet midpoint and the torso heading
before the push and at the end; the estimate sums what FallOdometry returned (from the
calibrated gyro, as the sensing pipeline feeds it). `without` is the localisation before
the fall odometry: no turn, no shift. Figures per direction: the median and the largest
heading error (deg) and shift error (m), with and without, and the mean true shift in the
frame of the head's direction when the robot first lay (what `shift_front` and
`shift_back` are set from).
"""
from __future__ import annotations

import argparse
import json
import math
import statistics

import mujoco
import numpy as np

from match.bench.getups import WORLD_TIMESTEP
from robots.motion.request import MotionRequest
from robots.motion.sim_harness import stance_harness
from robots.sensing.fall_odometry import FallOdometry

DT = 0.01
PUSH_N, PUSH_S = 60.0, 0.1
DIRECTIONS = {"front": 0.0, "back": math.pi, "left": math.pi / 2, "right": -math.pi / 2}


def _feet(h) -> np.ndarray:
    m, d = h.model, h.data
    return np.mean([d.site_xpos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, n)][:2]
                    for n in ("LSole", "RSole")], axis=0)


def _heading(h) -> float:
    r = h.torso_rot
    return math.atan2(r[1, 0], r[0, 0])


def _in_frame(v, heading: float) -> tuple[float, float]:
    c, s = math.cos(heading), math.sin(heading)
    return (c * v[0] + s * v[1], -s * v[0] + c * v[1])


def trial(direction: str, rng: np.random.Generator) -> dict:
    h, r = stance_harness(yaw=float(rng.uniform(-math.pi, math.pi)), timestep=WORLD_TIMESTEP)
    fo = FallOdometry()
    stand = MotionRequest("stand")
    r.run(stand, 1.0)
    feet0, yaw0 = _feet(h), _heading(h)
    a = yaw0 + DIRECTIONS[direction] + float(rng.normal(0.0, 0.2))
    h.push(np.array([PUSH_N * math.cos(a), PUSH_N * math.sin(a), 0.0]), PUSH_S)
    dtheta, shift, first, lay = 0.0, np.zeros(2), None, False
    for _ in range(int(22.0 / DT)):
        sf = h.sensor_frame()
        body = r.estimator.step(sf, DT)
        m = fo.step(sf.gyro, body.gyro_offset, body.roll, body.pitch, body.fallen, DT)
        if fo.lying is not None and first is None:
            first = fo.lying
        if m is not None:   # composed in the frame before the fall (each span's own start)
            c, s = math.cos(dtheta), math.sin(dtheta)
            shift += (c * m.shift[0] - s * m.shift[1], s * m.shift[0] + c * m.shift[1])
            dtheta += m.dtheta
        out = r.engine.step(stand, sf, body, DT)
        h.step_tick(list(out.joint_target), out.joint_stiffness)
        lay |= h.tilt() > math.radians(70.0)
        if lay and h.upright() and r.engine.mode == "walk":
            break
    r.run(stand, 1.0)
    true_dth = math.remainder(_heading(h) - yaw0, 2 * math.pi)
    true_shift = _in_frame(_feet(h) - feet0, yaw0)
    res = {"stood": bool(h.upright()), "fell": lay, "true_dtheta_deg": math.degrees(true_dth),
           "est_dtheta_deg": math.degrees(dtheta), "true_shift": true_shift, "est_shift": tuple(shift),
           "heading_err_deg": abs(math.degrees(math.remainder(dtheta - true_dth, 2 * math.pi))),
           "heading_err_without_deg": abs(math.degrees(true_dth)),
           "shift_err": math.dist(shift, true_shift), "shift_err_without": math.hypot(*true_shift),
           "first_side": first[1] if first else None}
    if first is not None:   # the true shift in the frame of the head when it first lay
        res["true_shift_lying_frame"] = _in_frame(true_shift, first[0])
    return res


def _summary(rows: list[dict]) -> dict:
    def med_max(key):
        v = [r[key] for r in rows]
        return {"median": round(statistics.median(v), 3), "max": round(max(v), 3)}
    out = {"trials": len(rows), "fell": sum(r["fell"] for r in rows), "stood": sum(r["stood"] for r in rows),
           "heading_err_deg": med_max("heading_err_deg"), "heading_err_without_deg": med_max("heading_err_without_deg"),
           "shift_err_m": med_max("shift_err"), "shift_err_without_m": med_max("shift_err_without")}
    for side in ("front", "back"):
        lf = [r["true_shift_lying_frame"] for r in rows if r.get("first_side") == side]
        if lf:
            out[f"true_shift_lying_frame_{side}"] = [round(statistics.mean(v[i] for v in lf), 3) for i in (0, 1)]
    return out


def run(trials: int, seed: int = 1) -> dict:
    rng = np.random.default_rng(seed)
    out = {}
    for d in DIRECTIONS:
        rows = [trial(d, rng) for _ in range(trials)]
        out[d] = _summary(rows)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.bench fall_odometry", description=__doc__.split("\n\n")[0])
    ap.add_argument("--json", action="store_true", help="print JSON (the only output)")
    ap.add_argument("--trials", type=int, default=6, help="trials per push direction (default 6)")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args(argv)
    if a.trials < 1:
        ap.error(f"--trials: {a.trials}; allowed: 1 or more")
    print(json.dumps({"benchmark": "fall_odometry", "trials": a.trials, "seed": a.seed,
                      "directions": run(a.trials, a.seed)}, indent=None if a.json else 2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
