"""Motion benchmark: the walk's, keyframes' and safety skill's figures measured in physics,
printed as JSON (docs/motion.md).

python -m match.bench motion --json [--quick]

Single robot on a plane (robots/motion/sim_harness.py), 2 ms implicitfast physics, 10 ms
control ticks, the robot's own body-state estimate in the loop. Truth (torso pose and
velocity) is read from the simulation only to measure. --quick shortens every trial
(for a smoke run; the figures in docs/motion.md come from the full run).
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
from robots.motion.sim_harness import EngineRunner, SimHarness, stance_harness
from robots.motion.walk_engine import WalkParameters
from match.bench.output import print_result

DT = CONTROL_DT
BALL_RADIUS = 0.05    # m, SPL ball (10 cm diameter)
BALL_MASS = 0.044     # kg


def _runner(params: WalkParameters | None = None, **kw):
    engine = MotionEngine(walk_params=params)
    return stance_harness(engine, **kw)


def _moving_speed(history: list[np.ndarray], window: int) -> float:
    if len(history) < window + 1:
        return 0.0
    d = history[-1] - history[-1 - window]
    return float(np.hypot(d[0], d[1]) / (window * DT))


def _stays_up(h, r, req, seconds: float) -> bool:
    """Whether the robot stays upright while `req` is held for `seconds` (stops at a fall)."""
    for _ in range(int(seconds / DT)):
        r.step(req)
        if not h.upright():
            return False
    return True


def forward_speed(seconds: float) -> dict:
    """Highest forward command held `seconds` without falling, and the speed it reached."""
    top = WalkParameters().max_forward
    for command in (top, 0.9 * top, 0.8 * top, 0.7 * top, 0.6 * top, 0.5 * top):
        h, r = _runner()
        req = MotionRequest("walk", walk=(command, 0.0, 0.0))
        r.run(req, 2.5)
        x0 = h.pose2d()[0]
        if _stays_up(h, r, req, seconds):
            return {"forward_speed_mps": (h.pose2d()[0] - x0) / seconds, "forward_command_mps": command,
                    "forward_held_s": seconds, "forward_odometry_error": abs(r.odometry[0] - h.pose2d()[0]) / max(h.pose2d()[0], 1e-6)}
    return {"forward_speed_mps": 0.0, "forward_command_mps": None, "forward_held_s": seconds}


def sideways_and_turn(seconds: float) -> dict:
    out = {}
    p = WalkParameters()
    for key, walk in (("sideways_speed_mps", (0.0, p.max_left, 0.0)), ("turn_rate_dps", (0.0, 0.0, p.max_turn))):
        vals = []
        for sign in (1, -1):
            h, r = _runner()
            req = MotionRequest("walk", walk=tuple(sign * v for v in walk))
            r.run(req, 2.5)
            x0, y0, th0 = h.pose2d()
            prev, turned = th0, 0.0
            for _ in range(int(seconds / DT)):
                r.step(req)
                th = h.pose2d()[2]
                turned += (th - prev + math.pi) % (2 * math.pi) - math.pi
                prev = th
            if key == "sideways_speed_mps":
                vals.append(sign * (h.pose2d()[1] - y0) / seconds)
            else:
                vals.append(sign * math.degrees(turned) / seconds)
            if not h.upright():
                vals[-1] = 0.0
        out[key] = float(np.mean(vals))
    return out


def acceleration(bend: bool, seconds_full: float = 6.0) -> dict:
    """Stand -> full forward speed -> stop: times to 90 % of the steady speed and to below
    10 % of it, on a half-period moving average of the torso's ground speed."""
    # the thesis's comparison: the 2010-2011 walk (slow ramp, no bend) against 2012's (fast
    # ramp with the bend); the four combinations are in match/bench/walk_ablations.py
    params = replace(WalkParameters(), acceleration_bend=bend, fast_ramp=bend)
    h, r = _runner(params)
    r.run(MotionRequest("stand"), 0.5)
    window = int(params.step_period / DT)
    hist = [h.torso_pos.copy()]
    speeds = []
    req = MotionRequest("walk", walk=(params.max_forward, 0.0, 0.0))
    for _ in range(int(seconds_full / DT)):
        r.step(req)
        hist.append(h.torso_pos.copy())
        speeds.append(_moving_speed(hist, window))
    steady = float(np.mean(speeds[-int(2.0 / DT):]))
    # the moving average lags by half a window: report the centre of the window
    t_full = next((i * DT for i, v in enumerate(speeds) if v >= 0.9 * steady), math.inf) - 0.5 * window * DT
    stop_speeds = []
    for _ in range(int(4.0 / DT)):
        r.step(MotionRequest("stand"))
        hist.append(h.torso_pos.copy())
        stop_speeds.append(_moving_speed(hist, window))
    t_stop = next((i * DT for i, v in enumerate(stop_speeds) if v <= 0.1 * steady), math.inf) - 0.5 * window * DT
    return {"steady": steady, "time_to_full": max(0.0, t_full), "time_to_stop": max(0.0, t_stop), "upright": h.upright()}


def sway(rock: bool, seconds: float) -> float:
    """Torso coronal sway amplitude (half the mean peak-to-peak of roll per walk period), deg."""
    params = replace(WalkParameters(), coronal_rock=rock)
    h, r = _runner(params)
    req = MotionRequest("walk", walk=(0.2, 0.0, 0.0))
    r.run(req, 2.5)
    rolls = []
    for _ in range(int(seconds / DT)):
        r.step(req)
        rolls.append(h.torso_rpy()[0])
    n = int(params.step_period / DT)
    p2p = [max(rolls[i:i + n]) - min(rolls[i:i + n]) for i in range(0, len(rolls) - n, n)]
    return math.degrees(float(np.mean(p2p)) / 2.0)


def _lateral_extent(h: SimHarness, heading: float, origin, below: float = 2 * BALL_RADIUS) -> tuple[float, float]:
    """Leftmost and rightmost reach (robot frame of the start pose, m) of the robot's
    collision geoms that come lower than `below` (what can stop a rolling ball)."""
    m, d = h.model, h.data
    lat = np.array([-math.sin(heading), math.cos(heading), 0.0])
    lo, hi = math.inf, -math.inf
    o = np.array([origin[0], origin[1], 0.0])
    for g in range(m.ngeom):
        if m.geom_bodyid[g] == 0 or m.geom_contype[g] == 0 or m.body_rootid[m.geom_bodyid[g]] != m.body_rootid[h.torso]:
            continue
        pos, rot, size = d.geom_xpos[g], d.geom_xmat[g].reshape(3, 3), m.geom_size[g]
        t = m.geom_type[g]
        if t == mujoco.mjtGeom.mjGEOM_BOX:
            corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * size
            pts, r = pos + corners @ rot.T, 0.0
        elif t == mujoco.mjtGeom.mjGEOM_CAPSULE:
            pts, r = np.array([pos + rot[:, 2] * size[1], pos - rot[:, 2] * size[1]]), size[0]
        elif t == mujoco.mjtGeom.mjGEOM_SPHERE:
            pts, r = pos[None, :], size[0]
        else:
            continue
        if float(pts[:, 2].min()) - r > below:
            continue
        y = (pts - o) @ lat
        lo, hi = min(lo, float(y.min()) - r), max(hi, float(y.max()) + r)
    return lo, hi


def dives() -> dict:
    out = {}
    for kind, key in (("dive_left", "dive_left"), ("dive_right", "dive_right")):
        h, r = _runner()
        r.run(MotionRequest("squat"), 1.5)
        x, y, th = h.pose2d()
        origin = np.array([x, y])
        t_ground = None
        reach = 0.0
        for i in range(200):
            r.step(MotionRequest(kind))
            if t_ground is None and h.torso_pos[2] < 0.12:
                t_ground = (i + 1) * DT
            lo, hi = _lateral_extent(h, th, origin)
            reach = max(reach, hi if kind == "dive_left" else -lo)
        out[f"{key}_time_to_ground_s"] = t_ground
        out[f"{key}_lateral_reach_m"] = reach
        out[f"{key}_on_back"] = bool(h.torso_rot[2, 0] > 0.7)
    # DiveCentre: time from squat to the block (width within 5 % of its final value) and width
    h, r = _runner()
    r.run(MotionRequest("squat"), 1.5)
    x, y, th = h.pose2d()
    widths, heights = [], []
    for i in range(150):
        r.step(MotionRequest("dive_centre"))
        lo, hi = _lateral_extent(h, th, np.array([x, y]))
        widths.append(hi - lo)
        heights.append(float(h.torso_pos[2]))
    final = widths[-1]
    # the block is in place when it is as wide as it ends and the torso has come down to within 1 cm
    out["dive_centre_time_to_block_s"] = next(((i + 1) * DT for i, (w, z) in enumerate(zip(widths, heights))
                                               if w >= 0.95 * final and z <= heights[-1] + 0.01), None)
    out["dive_centre_block_width_m"] = final
    out["dive_centre_stays_sitting"] = bool(h.tilt() < math.radians(60))
    return out


def getups(trials: int, seed: int = 1) -> dict:
    """Two kinds of start: lying still on the front or back (placed, limp, random heading
    and joint noise), and a collapse: the robot walks, goes limp for 2 s and ends however
    it falls. Success: standing in the walk's stance within 25 s (retries included) and
    still standing 1 s later; first-attempt success counts runs with a single get-up."""
    rng = np.random.default_rng(seed)
    out = {}
    stance = MotionEngine().stance()

    def attempt(h: SimHarness, r: EngineRunner):
        getups_started, t_up = 0, None
        prev = None
        for i in range(int(25.0 / DT)):
            o = r.step(MotionRequest("stand"))
            if o.active_motion.startswith("getup") and o.active_motion != prev:
                getups_started += 1
            prev = o.active_motion
            if h.upright() and o.active_motion == "stand" and getups_started:
                t_up = (i + 1) * DT
                break
        ok = t_up is not None
        if ok:
            r.run(MotionRequest("stand"), 1.0)
            ok = h.upright()
        return ok, getups_started, t_up

    for side in ("front", "back"):
        ok_n, first_n, durations = 0, 0, []
        for _ in range(trials):
            pose = stance + rng.normal(0.0, 0.05, len(stance))
            h = SimHarness(pose=stance, lying=side, yaw=float(rng.uniform(-math.pi, math.pi)))
            for _ in range(100):
                h.step_tick(pose, np.zeros(len(pose)))    # limp: settle as it fell
            ok, n, t_up = attempt(h, EngineRunner(h))
            ok_n += ok
            first_n += ok and n == 1
            if ok and n == 1:
                durations.append(t_up)
        out[f"getup_{side}_success"] = ok_n / trials
        out[f"getup_{side}_first_attempt_success"] = first_n / trials
        out[f"getup_{side}_duration_s"] = float(np.mean(durations)) if durations else None
    ok_n, first_n = 0, 0
    for k in range(trials):
        h, r = _runner()
        r.run(MotionRequest("walk", walk=(float(rng.uniform(-0.1, 0.25)), float(rng.uniform(-0.1, 0.1)), 0.0)),
              float(rng.uniform(1.5, 3.0)))
        r.run(MotionRequest("limp"), 2.0)
        ok, n, _ = attempt(h, r)
        ok_n += ok
        first_n += ok and n == 1
    out["getup_after_collapse_success"] = ok_n / trials
    out["getup_after_collapse_first_attempt_success"] = first_n / trials
    out["getup_trials"] = trials
    return out


def _add_ball(world: mujoco.MjSpec, pos) -> None:
    b = world.worldbody.add_body(name="ball", pos=pos)
    b.add_freejoint(name="ball_root")
    g = b.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=(BALL_RADIUS, 0, 0), mass=BALL_MASS)
    g.condim = 6
    g.friction = (0.5, 0.005, 0.0006)


def kicks() -> dict:
    out = {}
    for foot, sign in (("left", 1), ("right", -1)):
        ball_pos = (0.16, sign * 0.05, BALL_RADIUS)
        h, r = _runner(extra_bodies=lambda w: _add_ball(w, ball_pos))
        ball = h.model.body("ball").id
        jid = h.model.joint("ball_root").id
        dadr = h.model.jnt_dofadr[jid]
        best = np.zeros(3)
        r.run(MotionRequest("stand"), 0.3)
        t_motion = t_contact = None
        for i in range(400):
            out_ = r.step(MotionRequest("kick", kick_foot=foot))
            v = h.data.qvel[dadr:dadr + 3]
            if t_motion is None and out_.active_motion == f"kick_{foot}":
                t_motion = i * DT
            if t_contact is None and t_motion is not None and np.linalg.norm(v[:2]) > 0.1:
                t_contact = (i + 1) * DT
            if np.linalg.norm(v[:2]) > np.linalg.norm(best[:2]):
                best = v.copy()
        speed = float(np.linalg.norm(best[:2]))
        out[f"kick_{foot}_ball_speed_mps"] = speed
        out[f"kick_{foot}_direction_error_deg"] = math.degrees(math.atan2(best[1], best[0])) if speed > 0.05 else None
        out[f"kick_{foot}_robot_upright"] = h.upright()
        # from the kick motion's first tick to the ball's first movement (match/bench/kick_timing.py)
        out[f"kick_{foot}_motion_to_contact_s"] = (t_contact - t_motion) if t_contact is not None else None
    return out


def random_walk_falls(seconds: float, seed: int = 7) -> dict:
    rng = np.random.default_rng(seed)
    p = WalkParameters()
    h, r = _runner()
    falls = 0
    t = 0.0
    req = MotionRequest("stand")
    while t < seconds:
        if int(t / DT) % 200 == 0:
            kind = "stand" if rng.random() < 0.15 else "walk"
            walk = (float(rng.uniform(-0.6, 1.0) * p.max_forward), float(rng.uniform(-1, 1) * p.max_left),
                    float(rng.uniform(-1, 1) * p.max_turn))
            req = MotionRequest(kind, walk=walk, speed=float(rng.uniform(0.3, 1.0)))
        r.step(req)
        t += DT
        if not h.upright():
            falls += 1
            # bench-only reset so the count goes on (the get-up is measured separately)
            h.set_pose(r.engine.stance(), h.pose2d()[:2], h.pose2d()[2])
            r = EngineRunner(h, MotionEngine())
    return {"random_walk_falls": falls, "random_walk_s": seconds}


def pushes(trial_s: float = 3.0) -> dict:
    """Largest impulse (N s, a 0.1 s push at the torso) survived while walking at 0.2 m/s."""
    out = {}
    for key, direction in (("push_sagittal_forward_ns", (1, 0)), ("push_sagittal_backward_ns", (-1, 0)),
                           ("push_lateral_ns", (0, 1))):
        lo, hi = 0.0, 8.0
        for _ in range(6):
            mid = 0.5 * (lo + hi)
            h, r = _runner()
            req = MotionRequest("walk", walk=(0.2, 0.0, 0.0))
            r.run(req, 2.0)
            th = h.pose2d()[2]
            fx = direction[0] * math.cos(th) - direction[1] * math.sin(th)
            fy = direction[0] * math.sin(th) + direction[1] * math.cos(th)
            h.push((fx * mid / 0.1, fy * mid / 0.1, 0.0), 0.1)
            lo, hi = (mid, hi) if _stays_up(h, r, req, trial_s) else (lo, mid)
        out[key] = lo
    return out


def _plain(v):
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (float, np.floating)):
        return round(float(v), 4) if math.isfinite(v) else None
    if isinstance(v, (int, np.integer)):
        return int(v)
    return v


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.bench motion", description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    ap.add_argument("--quick", action="store_true", help="short trials (smoke run)")
    args = ap.parse_args(argv)
    q = args.quick
    t0 = time.time()
    res: dict = {}
    res.update(forward_speed(4.0 if q else 20.0))
    res.update(sideways_and_turn(2.0 if q else 5.0))
    for bend in (True, False):
        a = acceleration(bend)
        tag = "with_bend" if bend else "without_bend"
        res[f"time_to_full_speed_{tag}_s"] = a["time_to_full"]
        res[f"time_to_stop_{tag}_s"] = a["time_to_stop"]
        res[f"steady_speed_{tag}_mps"] = a["steady"]
    res["sway_with_rock_deg"] = sway(True, 3.0 if q else 8.0)
    res["sway_without_rock_deg"] = sway(False, 3.0 if q else 8.0)
    res.update(dives())
    res.update(kicks())
    res.update(getups(2 if q else 20))
    res.update(random_walk_falls(20.0 if q else 300.0))
    if not q:
        res.update(pushes())
    res["bench_wall_s"] = time.time() - t0
    res = {k: _plain(v) for k, v in res.items()}
    print_result(res, args.json, 40)
    return 0


if __name__ == "__main__":
    sys.exit(main())
