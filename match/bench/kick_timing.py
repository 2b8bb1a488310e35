"""Kick timing: repeated kick trials of two or more kick variants on the motion harness, from
standing and from a walk stopped just before, printed as JSON (docs/motion.md, Kick timing).

python -m match.bench kick_timing --json [--trials N] [--variants old,new] [--quick]

Each trial: the robot stands or walks (forward 0.2 m/s, sideways 0.1 m/s, turning 0.5 rad/s,
or a mix) at one of several headings, is asked for a kick with one foot, and the walk stops.
The ball is put down in front of the kicking foot (robot frame of that moment: 0.15-0.19 m
ahead, 3-7 cm out on the foot's side, seeded) on the first tick the walk has stopped
stepping, as a behaviour that has lined up with the ball asks for a kick there. Measured:
falls (not upright at any tick from the request to 1 s after the motion), time from the
request to the kick motion (the engine's settle wait), from the motion's start to the
ball's first movement (contact: ground speed above 0.1 m/s), the ball's peak ground speed,
its direction error against the robot's heading at the motion's start, the torso's peak
|pitch| and |roll| during the motion, and how far the robot turned.

Variants: `old` plays the kick frames frozen in match/bench/data/kick_frames_2026_12_20/
with the settle wait of that time (0.3 rad/s for 0.25 s, at most 1.0 s); `new` plays
robots/motion/pos/kick_*.pos with robots/motion/engine.py's settle constants.
Single robot on a plane (robots/motion/sim_harness.py), deterministic.
"""
from __future__ import annotations

import argparse
import contextlib
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from match.bench.cli_args import at_least_one, comma_choices
from match.bench.motion import BALL_RADIUS, DT, _add_ball, _plain
from match.bench.output import print_result
from robots.motion import engine as motion_engine
from robots.motion.engine import MotionEngine
from robots.motion.keyframes import load_motion, load_pos
from robots.motion.request import MotionRequest
from robots.motion.sim_harness import stance_harness

FROZEN_DIR = Path(__file__).parent / "data" / "kick_frames_2026_12_20"
CONTACT_SPEED = 0.1     # m/s: the ball has been touched
AFTER_MOTION = 1.0      # s standing after the kick motion (still upright?)
MAX_TRIAL = 6.0         # s from the request at most

# start conditions: walk command (forward m/s, left m/s, turn rad/s) held before the request
# (None: standing)
CONDITIONS = {
    "stand": None,
    "forward": (0.2, 0.0, 0.0),
    "sideways": (0.0, 0.1, 0.0),
    "turn": (0.0, 0.0, 0.5),
    "mixed": (0.15, -0.05, -0.4),
}
HEADINGS = (0.0, 2.1, -2.1)   # rad, world heading at the start of a trial


@dataclass(frozen=True)
class Variant:
    name: str
    motions: dict | None            # motion name -> KeyframeMotion (None: the shipped files)
    settle: tuple[float, float, float] | None   # KICK_SETTLE_RATE, KICK_SETTLE_TIME, KICK_MAX_WAIT


def variants() -> dict[str, Variant]:
    frozen = {n: load_pos(FROZEN_DIR / f"{n}.pos") for n in ("kick_left", "kick_right")}
    shipped = {n: load_motion(n) for n in ("kick_left", "kick_right")}
    return {
        "old": Variant("old", frozen, (0.3, 0.25, 1.0)),
        "new": Variant("new", shipped, None),
        "new_frames_old_settle": Variant("new_frames_old_settle", shipped, (0.3, 0.25, 1.0)),
    }


@contextlib.contextmanager
def _settle(values):
    """The engine's kick settle constants set to `values` for the block (bench only)."""
    if values is None:
        yield
        return
    names = ("KICK_SETTLE_RATE", "KICK_SETTLE_TIME", "KICK_MAX_WAIT")
    saved = [getattr(motion_engine, n) for n in names]
    for n, v in zip(names, values):
        setattr(motion_engine, n, v)
    try:
        yield
    finally:
        for n, v in zip(names, saved):
            setattr(motion_engine, n, v)


def trial(variant: Variant, condition: str, foot: str, heading: float, walk_s: float,
          ball_ahead: float, ball_out: float) -> dict:
    """One kick; the figures of the module docstring."""
    sign = 1.0 if foot == "left" else -1.0
    engine = MotionEngine(motions=dict(variant.motions) if variant.motions else None)
    with _settle(variant.settle):
        h, r = stance_harness(engine, yaw=heading, extra_bodies=lambda w: _add_ball(w, (0.0, 0.0, -5.0)))
        jid = h.model.joint("ball_root").id
        qadr, dadr = h.model.jnt_qposadr[jid], h.model.jnt_dofadr[jid]
        h.data.qpos[qadr:qadr + 3] = (20.0, 20.0, BALL_RADIUS)   # out of the way until placed
        walk = CONDITIONS[condition]
        r.run(MotionRequest("stand"), 1.0)   # past the start-up ease into the stance: walk mode
        if walk is not None:
            r.run(MotionRequest("walk", walk=walk), walk_s)
        req = MotionRequest("kick", kick_foot=foot)
        placed = t_motion = t_contact = None
        heading0 = None
        best = np.zeros(2)
        peak_pitch = peak_roll = 0.0
        fell = False
        t_end = None
        for i in range(int(MAX_TRIAL / DT)):
            t = i * DT
            out = r.step(req)
            if placed is None and out.active_motion != "walk":
                x, y, th = h.pose2d()
                c, s = math.cos(th), math.sin(th)
                h.data.qpos[qadr:qadr + 3] = (x + c * ball_ahead - s * sign * ball_out,
                                              y + s * ball_ahead + c * sign * ball_out, BALL_RADIUS)
                h.data.qpos[qadr + 3:qadr + 7] = (1.0, 0.0, 0.0, 0.0)
                h.data.qvel[dadr:dadr + 6] = 0.0
                placed = t
                continue
            if t_motion is None and out.active_motion.startswith("kick"):
                t_motion = t
                heading0 = h.pose2d()[2]
            v = h.data.qvel[dadr:dadr + 2]
            if placed is not None and t_contact is None and np.hypot(*v) > CONTACT_SPEED:
                t_contact = t + DT
            if np.hypot(*v) > np.hypot(*best):
                best = v.copy()
            if t_motion is not None and t_end is None:
                roll, pitch, _ = h.torso_rpy()
                peak_pitch, peak_roll = max(peak_pitch, abs(pitch)), max(peak_roll, abs(roll))
                if not out.active_motion.startswith("kick"):
                    t_end = t
            if not h.upright():
                fell = True
                break
            if t_end is not None and t >= t_end + AFTER_MOTION:
                break
    speed = float(np.hypot(*best))
    direction = None
    if speed > CONTACT_SPEED and heading0 is not None:
        direction = math.degrees((math.atan2(best[1], best[0]) - heading0 + math.pi) % (2 * math.pi) - math.pi)
    turned = None
    if heading0 is not None:
        turned = math.degrees((h.pose2d()[2] - heading0 + math.pi) % (2 * math.pi) - math.pi)
    return {
        "fell": fell or not h.upright(),
        "request_to_stopped_s": placed,
        "request_to_motion_s": t_motion,
        "motion_to_contact_s": (t_contact - t_motion) if (t_contact is not None and t_motion is not None) else None,
        "request_to_contact_s": t_contact,
        "touched_before_motion": t_contact is not None and (t_motion is None or t_contact <= t_motion),
        "ball_speed_mps": speed,
        "direction_error_deg": direction,
        "torso_peak_pitch_deg": math.degrees(peak_pitch),
        "torso_peak_roll_deg": math.degrees(peak_roll),
        "turned_deg": turned,
    }


def _spread(values) -> dict:
    v = [x for x in values if x is not None]
    if not v:
        return {"n": 0}
    return {"n": len(v), "median": float(np.median(v)), "min": float(min(v)), "max": float(max(v))}


def summarise(trials: list[dict]) -> dict:
    out = {"trials": len(trials), "falls": sum(t["fell"] for t in trials),
           "touched_before_motion": sum(t["touched_before_motion"] for t in trials),
           "no_contact": sum(t["motion_to_contact_s"] is None for t in trials)}
    for key in ("request_to_stopped_s", "request_to_motion_s", "motion_to_contact_s", "request_to_contact_s", "ball_speed_mps",
                "torso_peak_pitch_deg", "torso_peak_roll_deg", "turned_deg"):
        out[key] = _spread(t[key] for t in trials)
    out["abs_direction_error_deg"] = _spread(abs(t["direction_error_deg"]) if t["direction_error_deg"] is not None
                                             else None for t in trials)
    return out


def run(names, conditions, trials_each: int, seed: int = 3) -> dict:
    all_variants = variants()
    res: dict = {"trials_per_condition_and_foot": trials_each, "seed": seed}
    for name in names:
        rng = np.random.default_rng(seed)     # the same starts for every variant
        v = all_variants[name]
        per_cond = {}
        everything = []
        for cond in conditions:
            rows = []
            for foot in ("left", "right"):
                for k in range(trials_each):
                    heading = HEADINGS[k % len(HEADINGS)]
                    walk_s = float(rng.uniform(1.5, 2.5))
                    ahead, out = float(rng.uniform(0.15, 0.19)), float(rng.uniform(0.03, 0.07))
                    rows.append(trial(v, cond, foot, heading, walk_s, ahead, out) | {"foot": foot})
            per_cond[cond] = summarise(rows)
            per_cond[cond]["by_foot"] = {f: summarise([t for t in rows if t["foot"] == f]) for f in ("left", "right")}
            everything += rows
        res[name] = {"all": summarise(everything), "by_condition": per_cond}
    return res


def _round(obj):
    if isinstance(obj, dict):
        return {k: _round(v) for k, v in obj.items()}
    return _plain(obj)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.bench kick_timing", description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    ap.add_argument("--trials", type=int, default=6, help="trials per start condition and foot (default 6)")
    ap.add_argument("--variants", default="old,new", help="comma-separated: old, new, new_frames_old_settle")
    ap.add_argument("--conditions", default=",".join(CONDITIONS), help=f"comma-separated: {', '.join(CONDITIONS)}")
    ap.add_argument("--quick", action="store_true", help="one trial per condition and foot (smoke run)")
    args = ap.parse_args(argv)
    names = comma_choices(ap, "--variants", args.variants, tuple(variants()))
    conds = comma_choices(ap, "--conditions", args.conditions, tuple(CONDITIONS))
    n = 1 if args.quick else at_least_one(ap, "--trials", args.trials)
    t0 = time.time()
    res = run(names, conds, n)
    res["bench_wall_s"] = time.time() - t0
    res = _round(res)
    if args.json:
        print_result(res, True)
    else:
        import json
        print(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
