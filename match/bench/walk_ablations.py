"""Walk ablations: each seed-chapter-4 mechanism switched on and off in physics, with
repeated trials and their spread, printed as JSON (docs/motion.md, Walk ablations).

python -m match.bench walk_ablations --json [--only accel,arms,gyro,rock,clamp,residual] [--trials N]

Single robot on a plane (robots/motion/sim_harness.py, the world's 2.5 ms physics step), the
MotionEngine through the robot's own body-state estimate; truth is read only to measure.
Trials differ by the start heading and a small random joint offset at the start. Entries:

- `accel` (seed 4.2): the fast ramp and the acceleration bend switched separately, four
  combinations; repeated starts to full forward speed and stops: falls, peak torso pitch
  (true, deg) while speeding up and stopping, time to 90 % of full speed and to a stop.
- `residual` (seed 4.2): the bend left in the hip pitch after a slow walk stops (deg).
- `arms` (seed 4.4): arm swing against the own leg, with it, and none, at full forward
  speed: the yaw torque the feet must give the robot (rate of change of its angular
  momentum about the vertical through its centre of mass, RMS, N m), the torso's yaw-rate
  RMS and the walked speed.
- `gyro` (seed 4.6.3): the sagittal gyro term's gain, 0.0025 s (the thesis's filGyro/400
  with a rad/s gyro), the tuned 0.03 s and 0 (off), on the filtered calibrated rate: the
  largest forward and backward push survived (N s, 0.1 s at the torso, bisection) and the
  sagittal sway (SD of true torso pitch, deg) walking at 0.2 m/s.
- `rock` (seed 4.3): coronal rock on and off: falls over random requests, and the highest
  forward command (the command limit raised) walked for 8 s without falling, with its speed.
- `clamp` (not in the seed): the combined request's limit, the ellipsoid of the rUNSWift
  walks against this walk's diamond (the default): the ground speed and turn
  rate walked for 5 s (after 3 s of start) at four combined commands, falls over them and
  over random requests.
- `knee` (seed 4.6.1): the 20 deg knee bend read as the stance knee angle (the default) or
  as the thigh's tilt (a knee of 40 deg): forward speed at the full command, falls over
  random requests, the stance's hip height.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from dataclasses import replace

import mujoco
import numpy as np

from robots.interface import CONTROL_DT
from robots.motion.engine import MotionEngine
from robots.motion.request import MotionRequest
from robots.motion.sim_harness import EngineRunner, SimHarness
from robots.motion.walk_engine import WalkParameters
from match.bench.cli_args import at_least_one, comma_choices
from match.bench.output import print_result

DT = CONTROL_DT
WORLD_TIMESTEP = 0.0025      # s, the world's physics step
ENTRIES = ("accel", "residual", "arms", "gyro", "rock", "clamp", "knee")
# the clamp entry's combined commands (forward m/s, left m/s, turn rad/s), each outside both
# clamps' volumes once clipped per axis, so that each clamp scales it its own way
CLAMP_COMMANDS = {"diagonal": (0.25, -0.25, 0.0), "diagonal_turning": (0.2, 0.15, 0.6),
                  "sideways_turning": (0.0, 0.15, 0.8), "forward_turning": (0.35, 0.0, 1.0)}


def _runner(params: WalkParameters, rng: np.random.Generator):
    engine = MotionEngine(walk_params=params)
    stance = engine.stance()
    h = SimHarness(pose=stance, yaw=float(rng.uniform(-math.pi, math.pi)), timestep=WORLD_TIMESTEP)
    r = EngineRunner(h, engine)
    pose = stance + rng.normal(0.0, 0.01, len(stance))
    for _ in range(30):
        h.step_tick(pose, np.ones(len(pose)))
    r.run(MotionRequest("stand"), 0.7)
    return h, r


def _heading_speed(h: SimHarness, prev, window_s: float) -> float:
    return float(np.hypot(*(h.torso_pos[:2] - prev[:2])) / window_s)


def _pitch_deg(h: SimHarness) -> float:
    return math.degrees(h.torso_rpy()[1])


def _stats(values) -> dict:
    v = [x for x in values if x is not None and math.isfinite(x)]
    return {"mean": float(np.mean(v)) if v else None, "sd": float(np.std(v)) if len(v) > 1 else None, "n": len(v)}


# ----------------------------------------------------------------------------- accel
def accel(trials: int, rng: np.random.Generator, cycles: int = 3) -> dict:
    out = {}
    for fast in (True, False):
        for bend in (True, False):
            tag = f"{'fast' if fast else 'slow'}_ramp_{'with' if bend else 'without'}_bend"
            p = replace(WalkParameters(), fast_ramp=fast, acceleration_bend=bend)
            falls, t_full, t_stop, pitch_peak = 0, [], [], []
            for _ in range(trials):
                h, r = _runner(p, rng)
                for _ in range(cycles):
                    hist = [h.torso_pos.copy()]
                    speeds, peak = [], 0.0
                    window = int(p.step_period / DT)
                    fell = False
                    for i in range(int(4.0 / DT)):
                        r.step(MotionRequest("walk", walk=(p.max_forward, 0.0, 0.0)))
                        hist.append(h.torso_pos.copy())
                        if len(hist) > window:
                            speeds.append(float(np.hypot(*(hist[-1][:2] - hist[-1 - window][:2]))) / (window * DT))
                        peak = max(peak, abs(_pitch_deg(h)))
                        if not h.upright():
                            fell = True
                            break
                    if not fell:
                        steady = float(np.mean(speeds[-int(1.0 / DT):]))
                        t = next((i * DT for i, v in enumerate(speeds) if v >= 0.9 * steady), None)
                        t_full.append(None if t is None else t + 0.5 * window * DT)
                        stop = []
                        for i in range(int(2.5 / DT)):
                            r.step(MotionRequest("stand"))
                            hist.append(h.torso_pos.copy())
                            stop.append(float(np.hypot(*(hist[-1][:2] - hist[-1 - window][:2]))) / (window * DT))
                            peak = max(peak, abs(_pitch_deg(h)))
                            if not h.upright():
                                fell = True
                                break
                        if not fell:
                            t = next((i * DT for i, v in enumerate(stop) if v <= 0.1 * steady), None)
                            t_stop.append(None if t is None else max(0.0, t - 0.5 * window * DT))
                    pitch_peak.append(peak)
                    if fell:
                        falls += 1
                        h, r = _runner(p, rng)
            out[f"accel_{tag}_falls"] = falls
            out[f"accel_{tag}_starts"] = trials * cycles
            for name, vals in (("time_to_full_s", t_full), ("time_to_stop_s", t_stop), ("peak_pitch_deg", pitch_peak)):
                s = _stats(vals)
                out[f"accel_{tag}_{name}_mean"], out[f"accel_{tag}_{name}_sd"] = s["mean"], s["sd"]
    return out


# ----------------------------------------------------------------------------- residual
def residual(trials: int, rng: np.random.Generator) -> dict:
    """The hip-pitch bend left 3 s after stopping from a slow forward walk (the engine's own
    state: to_fall, deg), for slow speeds where the ramp-down takes one step."""
    vals = []
    for v in (0.01, 0.02, 0.03, 0.04):
        h, r = _runner(WalkParameters(), rng)
        r.run(MotionRequest("walk", walk=(v, 0.0, 0.0)), 2.0)
        r.run(MotionRequest("stand"), 3.0)
        vals.append(abs(math.degrees(r.engine.walk.to_fall)))
    return {"residual_bend_after_stop_deg_max": max(vals), "residual_bend_after_stop_deg_mean": float(np.mean(vals))}


# ----------------------------------------------------------------------------- arms
def _yaw_momentum(h: SimHarness) -> float:
    mujoco.mj_subtreeVel(h.model, h.data)
    return float(h.data.subtree_angmom[h.torso][2])


def arms(trials: int, rng: np.random.Generator, seconds: float = 6.0) -> dict:
    out = {}
    for tag, swing in (("against_own_leg", 1.2), ("with_own_leg", -1.2), ("none", 0.0)):
        p = replace(WalkParameters(), arm_swing=swing)
        torque, yaw_rate, speed, falls = [], [], [], 0
        for _ in range(trials):
            h, r = _runner(p, rng)
            r.run(MotionRequest("walk", walk=(p.max_forward, 0.0, 0.0)), 2.0)   # up to speed
            start = h.torso_pos.copy()
            lz, wz = [], []
            for _ in range(int(seconds / DT)):
                r.step(MotionRequest("walk", walk=(p.max_forward, 0.0, 0.0)))
                lz.append(_yaw_momentum(h))
                wz.append(float(h.data.qvel[h.root_d + 5]))
                if not h.upright():
                    break
            if not h.upright():
                falls += 1
                continue
            tau = np.diff(np.asarray(lz)) / DT
            torque.append(float(np.sqrt(np.mean(tau ** 2))))
            w = np.asarray(wz)
            yaw_rate.append(float(np.sqrt(np.mean((w - w.mean()) ** 2))))
            speed.append(_heading_speed(h, start, seconds))
        for name, vals in (("yaw_torque_rms_nm", torque), ("yaw_rate_rms_radps", yaw_rate), ("speed_mps", speed)):
            s = _stats(vals)
            out[f"arms_{tag}_{name}_mean"], out[f"arms_{tag}_{name}_sd"] = s["mean"], s["sd"]
        out[f"arms_{tag}_falls"] = falls
    return out


# ----------------------------------------------------------------------------- gyro
def _survives(p: WalkParameters, rng, direction: float, impulse: float, trial_s: float = 3.0) -> bool:
    h, r = _runner(p, rng)
    req = MotionRequest("walk", walk=(0.2, 0.0, 0.0))
    r.run(req, 2.0)
    th = h.pose2d()[2]
    h.push((direction * math.cos(th) * impulse / 0.1, direction * math.sin(th) * impulse / 0.1, 0.0), 0.1)
    for _ in range(int(trial_s / DT)):
        r.step(req)
        if not h.upright():
            return False
    return True


def gyro(trials: int, rng: np.random.Generator) -> dict:
    out = {}
    for tag, gain in (("thesis_0p0025", 0.0025), ("tuned_0p03", 0.03), ("off", 0.0)):
        p = replace(WalkParameters(), gyro_gain=gain)
        for dname, direction in (("forward", 1.0), ("backward", -1.0)):
            found = []
            for _ in range(max(1, trials // 2)):
                lo, hi = 0.0, 8.0
                for _ in range(5):
                    mid = 0.5 * (lo + hi)
                    lo, hi = (mid, hi) if _survives(p, rng, direction, mid) else (lo, mid)
                found.append(lo)
            s = _stats(found)
            out[f"gyro_{tag}_push_{dname}_ns_mean"], out[f"gyro_{tag}_push_{dname}_ns_sd"] = s["mean"], s["sd"]
        sway = []
        for _ in range(trials):
            h, r = _runner(p, rng)
            req = MotionRequest("walk", walk=(0.2, 0.0, 0.0))
            r.run(req, 2.0)
            pitch = []
            for _ in range(int(6.0 / DT)):
                r.step(req)
                pitch.append(_pitch_deg(h))
            sway.append(float(np.std(pitch)))
        s = _stats(sway)
        out[f"gyro_{tag}_sagittal_sway_deg_mean"], out[f"gyro_{tag}_sagittal_sway_deg_sd"] = s["mean"], s["sd"]
    return out


# ----------------------------------------------------------------------------- rock
def rock(trials: int, rng: np.random.Generator, random_s: float = 60.0) -> dict:
    out = {}
    for tag, on in (("with_rock", True), ("without_rock", False)):
        base = replace(WalkParameters(), coronal_rock=on)
        falls = sum(_random_falls(base, rng, random_s) for _ in range(trials))
        out[f"rock_{tag}_random_falls"] = falls
        out[f"rock_{tag}_random_s"] = trials * random_s
        best_cmd, best_speed = [], []
        for _ in range(max(1, trials // 2)):
            top, top_speed = None, None
            for cmd in (0.35, 0.40, 0.45, 0.50, 0.55):
                p = replace(base, max_forward=cmd)
                h, r = _runner(p, rng)
                r.run(MotionRequest("walk", walk=(cmd, 0.0, 0.0)), 2.0)
                start = h.torso_pos.copy()
                ok = True
                for _ in range(int(8.0 / DT)):
                    r.step(MotionRequest("walk", walk=(cmd, 0.0, 0.0)))
                    if not h.upright():
                        ok = False
                        break
                if not ok:
                    break
                top, top_speed = cmd, _heading_speed(h, start, 8.0)
            best_cmd.append(top)
            best_speed.append(top_speed)
        s, v = _stats(best_cmd), _stats(best_speed)
        out[f"rock_{tag}_max_command_mps_mean"], out[f"rock_{tag}_max_command_mps_sd"] = s["mean"], s["sd"]
        out[f"rock_{tag}_max_speed_mps_mean"], out[f"rock_{tag}_max_speed_mps_sd"] = v["mean"], v["sd"]
    return out


# ----------------------------------------------------------------------------- clamp
def clamp(trials: int, rng: np.random.Generator, random_s: float = 60.0) -> dict:
    out = {}
    for tag in ("ellipsoid", "diamond"):
        p = replace(WalkParameters(), command_clamp=tag)
        falls = 0
        for name, walk in CLAMP_COMMANDS.items():
            speeds, turns = [], []
            for _ in range(trials):
                h, r = _runner(p, rng)
                req = MotionRequest("walk", walk=walk)
                r.run(req, 3.0)
                start, yaw, turned, ok = h.torso_pos.copy(), h.torso_rpy()[2], 0.0, True
                for _ in range(int(5.0 / DT)):
                    r.step(req)
                    now = h.torso_rpy()[2]
                    turned += (now - yaw + math.pi) % (2.0 * math.pi) - math.pi   # unwrapped
                    yaw = now
                    if not h.upright():
                        ok = False
                        break
                falls += not ok
                speeds.append(_heading_speed(h, start, 5.0) if ok else None)
                turns.append(math.degrees(abs(turned)) / 5.0 if ok else None)
            s, t = _stats(speeds), _stats(turns)
            out[f"clamp_{tag}_{name}_speed_mps_mean"], out[f"clamp_{tag}_{name}_speed_mps_sd"] = s["mean"], s["sd"]
            out[f"clamp_{tag}_{name}_turn_dps_mean"] = t["mean"]
        out[f"clamp_{tag}_command_falls"] = falls
        out[f"clamp_{tag}_random_falls"] = sum(_random_falls(p, rng, random_s) for _ in range(trials))
        out[f"clamp_{tag}_random_s"] = trials * random_s
    return out


# ----------------------------------------------------------------------------- knee
def _random_falls(p: WalkParameters, rng, seconds: float) -> int:
    h, r = _runner(p, rng)
    t, req, falls = 0.0, MotionRequest("stand"), 0
    while t < seconds:
        if int(round(t / DT)) % 200 == 0:
            walk = (float(rng.uniform(-0.6, 1.0) * p.max_forward), float(rng.uniform(-1, 1) * p.max_left),
                    float(rng.uniform(-1, 1) * p.max_turn))
            req = MotionRequest("walk", walk=walk, speed=float(rng.uniform(0.3, 1.0)))
        r.step(req)
        t += DT
        if not h.upright():
            falls += 1
            h, r = _runner(p, rng)
    return falls


def knee(trials: int, rng: np.random.Generator, random_s: float = 60.0) -> dict:
    out = {}
    for tag, bend in (("knee_angle_20deg", 20.0), ("thigh_tilt_20deg_knee_40deg", 40.0)):
        p = replace(WalkParameters(), knee_bend=math.radians(bend))
        speeds, falls = [], 0
        for _ in range(trials):
            h, r = _runner(p, rng)
            r.run(MotionRequest("walk", walk=(p.max_forward, 0.0, 0.0)), 2.5)
            start = h.torso_pos.copy()
            ok = True
            for _ in range(int(8.0 / DT)):
                r.step(MotionRequest("walk", walk=(p.max_forward, 0.0, 0.0)))
                if not h.upright():
                    ok = False
                    break
            speeds.append(_heading_speed(h, start, 8.0) if ok else None)
            falls += (not ok) + _random_falls(p, rng, random_s)
        s = _stats(speeds)
        out[f"knee_{tag}_forward_speed_mps_mean"], out[f"knee_{tag}_forward_speed_mps_sd"] = s["mean"], s["sd"]
        out[f"knee_{tag}_falls"] = falls
        out[f"knee_{tag}_random_s"] = trials * random_s
        h, _ = _runner(p, rng)
        out[f"knee_{tag}_torso_height_m"] = float(h.torso_pos[2])
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.bench walk_ablations", description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    ap.add_argument("--only", default=",".join(ENTRIES), help=f"comma-separated, of {', '.join(ENTRIES)}")
    ap.add_argument("--trials", type=int, default=4, help="trials per variant (default 4)")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)
    only = comma_choices(ap, "--only", args.only, ENTRIES)
    at_least_one(ap, "--trials", args.trials)
    rng = np.random.default_rng(args.seed)
    fns = {"accel": accel, "residual": residual, "arms": arms, "gyro": gyro, "rock": rock, "clamp": clamp, "knee": knee}
    res: dict = {"trials": args.trials}
    t0 = time.time()
    for e in only:
        res.update(fns[e](args.trials, rng))
    res["bench_wall_s"] = round(time.time() - t0, 1)
    print_result(res, args.json, 55, digits=4)
    return 0


if __name__ == "__main__":
    sys.exit(main())
