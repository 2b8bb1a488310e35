"""Sensing measurements against ground truth that need no world: `python -m
robots.sensing.bench [--json] [--seconds S] [--seed N]`.

- IMU: torso roll/pitch RMSE and angular-velocity RMSE of raw readings, the seed's and
  the fixed Kalman filter, the seed's and the fixed complementary filter, in physics
  (robots/motion/sim_harness.py: one Nao, the MotionEngine walk), walking on the spot
  with pushes, walking forward, turning in a circle (the seed's failure case, 3.4.4).
  The gyro gets noise, an offset and a slow drift; each run stands 4 s first (the gyro
  calibration's still periods), then walks; the offset error is measured at the end of
  each run (the calibration holds its offset while walking) and after standing.
- Team ball: error of the fused team ball against the true ball with 0, 30 and 60 %
  packet loss (synthetic teammates and ball, team messages at 1 Hz).
- Localisation on synthetic percepts from the field map (robots.sensing.percept_synthetic)
  along a walk around the pitch with 10 % odometry error: position and heading error
  median / 95th percentile, fraction of time lost; and the same walk with blind spells
  (solo_walk_blind_spells, issue 7): how often the estimate is the mirror pose.
The world-based measurements (simulated cameras: ball by distance, rolling balls,
localisation in the world) are in match/bench/sensing.py, which also runs these.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time

import numpy as np

from field.presets import preset
from robots.interface import CONTROL_DT
from robots.motion.request import MotionRequest
from robots.sensing.body_state import support_cop_offset
from robots.sensing.field_features import field_features
from robots.sensing.gyro_calibration import GyroCalibrator
from robots.sensing.imu_complementary import ComplementaryFilter, ComplementaryParams
from robots.sensing.imu_kalman import KalmanImuParams, PendulumKalman
from robots.sensing.localisation import Localisation
from robots.sensing.orientation import body_rates_to_euler_rates
from robots.sensing.percept_synthetic import visible_ground_percepts
from robots.sensing.projection import LineObservation
from robots.sensing.team_ball import BallReport, TeamBall

GYRO_STD = 0.01                 # rad/s
GYRO_BIAS = (0.02, -0.015, 0.01)  # rad/s
GYRO_DRIFT = (3e-4, 2e-4, -2e-4)  # rad/s per s: the seed's temperature drift (3.3), made linear
ACCEL_STD = 0.05                # m/s^2
PUSH_FORCE = 12.0               # N on the torso ...
PUSH_TIME = 0.1                 # s, every ...
PUSH_EVERY = 3.0                # s, alternating forward / sideways
STAND_FIRST = 4.0               # s standing before each walk (INITIAL/SET): gyro calibration
BLIND_SPELL = (20.0, 45.0)      # s of every minute in which the camera sees only spurious corners

SCENARIOS = {
    "walk_on_spot_pushes": (0.001, 0.0, 0.0),
    "walk_forward": (0.2, 0.0, 0.0),
    "turn_in_circle": (0.12, 0.0, 0.7),
}


def _rmse(e) -> float:
    e = np.asarray(e, dtype=float)
    return float(np.sqrt(np.mean(e ** 2))) if e.size else float("nan")


def imu_run(velocity, seconds: float, rng: np.random.Generator, pushes: bool) -> dict:
    from robots.motion.sim_harness import stance_harness
    h, runner = stance_harness()
    est = {
        "raw": None,
        "kalman_seed": PendulumKalman(KalmanImuParams(euler_rates=False, cop_highpass_time=None)),
        "kalman_fixed": PendulumKalman(KalmanImuParams(euler_rates=True)),
        "complementary_seed": ComplementaryFilter(ComplementaryParams(mode="seed")),
        "complementary_fixed": ComplementaryFilter(ComplementaryParams(mode="fixed")),
    }
    cal = GyroCalibrator()
    err = {k: ([], [], [], []) for k in est}
    bias = np.array(GYRO_BIAS)
    stand = int(STAND_FIRST / CONTROL_DT)         # calibrate the gyro while standing
    settle = stand + int(2.0 / CONTROL_DT)        # errors count from 2 s into the walk
    n = stand + int(seconds / CONTROL_DT)
    fell = False
    odo = (0.0, 0.0, 0.0)
    tilt = None
    for k in range(n):
        t = k * CONTROL_DT
        if pushes and k > settle and k % int(PUSH_EVERY / CONTROL_DT) == 0:
            d = (k // int(PUSH_EVERY / CONTROL_DT)) % 4
            f = [(PUSH_FORCE, 0, 0), (0, PUSH_FORCE, 0), (-PUSH_FORCE, 0, 0), (0, -PUSH_FORCE, 0)][d]
            h.push(f, PUSH_TIME)
        sf = h.sensor_frame()
        true_gyro = np.array(sf.gyro)
        b = bias + np.array(GYRO_DRIFT) * t
        gyro = true_gyro + b + rng.normal(0, GYRO_STD, 3)
        acc = np.array(sf.accelerometer) + rng.normal(0, ACCEL_STD, 3)
        c = cal.step(gyro, acc, sf.fsr_left, sf.fsr_right, CONTROL_DT, tilt)
        g = np.array(c.calibrated_gyro)
        roll_t, pitch_t, _ = h.torso_rpy()
        rr_t, pr_t, _ = body_rates_to_euler_rates(roll_t, pitch_t, true_gyro)
        v = (odo[0] / CONTROL_DT, odo[1] / CONTROL_DT, 0.0)
        out = {}
        out["raw"] = (math.atan2(acc[1], acc[2]), -math.atan2(acc[0], acc[2]), gyro[0], gyro[1])
        f = support_cop_offset({"left": list(sf.fsr_left), "right": list(sf.fsr_right)})
        for name in ("kalman_seed", "kalman_fixed"):
            e = est[name].step(g, acc, CONTROL_DT, f)
            out[name] = (e.roll, e.pitch, e.roll_rate, e.pitch_rate)
        tilt = out["kalman_fixed"][:2]          # as the body state feeds its calibration
        e = est["complementary_seed"].step(g, acc, CONTROL_DT)
        out["complementary_seed"] = (e.roll, e.pitch, e.roll_rate, e.pitch_rate)
        e = est["complementary_fixed"].step(g, acc, CONTROL_DT, v)
        out["complementary_fixed"] = (e.roll, e.pitch, e.roll_rate, e.pitch_rate)
        if k > settle and h.upright():
            for name, (r, p, rr, pr) in out.items():
                er = err[name]
                er[0].append(r - roll_t)
                er[1].append(p - pitch_t)
                er[2].append(rr - rr_t)
                er[3].append(pr - pr_t)
        fell = fell or not h.upright()
        o = runner.step(MotionRequest("walk", velocity) if k >= stand else MotionRequest("stand"))
        odo = o.odometry_delta
    b_end = bias + np.array(GYRO_DRIFT) * n * CONTROL_DT
    result = {name: {"roll_rmse": _rmse(e[0]), "pitch_rmse": _rmse(e[1]),
                     "roll_rate_rmse": _rmse(e[2]), "pitch_rate_rmse": _rmse(e[3])}
              for name, e in err.items()}
    result["gyro_offset_error_end"] = [float(v) for v in np.array(c.offset) - b_end]
    result["gyro_drift_while_walking"] = [float(v) for v in np.array(GYRO_DRIFT) * seconds]
    result["fell"] = fell
    result["samples"] = len(err["raw"][0])
    return result


def gyro_standing(seconds: float, rng: np.random.Generator) -> dict:
    from robots.motion.sim_harness import stance_harness
    h, runner = stance_harness()
    cal = GyroCalibrator()
    n = int(seconds / CONTROL_DT)
    for k in range(n):
        sf = h.sensor_frame()
        b = np.array(GYRO_BIAS) + np.array(GYRO_DRIFT) * k * CONTROL_DT
        c = cal.step(np.array(sf.gyro) + b + rng.normal(0, GYRO_STD, 3),
                     np.array(sf.accelerometer) + rng.normal(0, ACCEL_STD, 3), sf.fsr_left, sf.fsr_right, CONTROL_DT)
        runner.step(MotionRequest("stand"))
    b = np.array(GYRO_BIAS) + np.array(GYRO_DRIFT) * n * CONTROL_DT
    return {"seconds": seconds, "offset_error": [float(v) for v in np.array(c.offset) - b],
            "drift_over_run": [float(v) for v in np.array(GYRO_DRIFT) * seconds]}


def team_ball_run(loss: float, seconds: float, rng: np.random.Generator) -> dict:
    """Four teammates at fixed poses see a ball that is kicked around; a fifth robot that
    never sees it fuses their 1 Hz reports, some lost."""
    mates = [(-3.5, 0.0), (-1.5, 1.5), (-1.5, -1.5), (1.5, 0.0)]
    tb = TeamBall()
    ball = np.array([0.0, 0.0])
    vel = np.zeros(2)
    last_seen = {i: (-1e9, np.zeros(2), 1.0) for i in range(len(mates))}
    errs, valid = [], 0
    dt = 1.0 / 30.0
    n = int(seconds / dt)
    for k in range(n):
        t = k * dt
        if k % int(5.0 / dt) == 0:
            vel = rng.normal(0, 1.0, 2)
        speed = float(np.linalg.norm(vel))
        if speed > 0:
            vel = vel * max(0.0, speed - 0.4 * dt) / speed
        ball = np.clip(ball + vel * dt, [-4.5, -3.0], [4.5, 3.0])
        for i, m in enumerate(mates):
            d = math.dist(m, ball)
            if d < 4.0 and rng.random() < 0.8:
                std = 0.05 + 0.05 * d
                last_seen[i] = (t, ball + rng.normal(0, std, 2), std)
            if k % int(1.0 / dt) == (i * 7) % 30:   # 1 Hz, staggered
                seen_t, pos, std = last_seen[i]
                if seen_t > -1e8 and rng.random() >= loss:
                    tb.receive(BallReport(i + 1, (float(pos[0]), float(pos[1])), std, t - seen_t, t))
        est = tb.step(t)
        if est.valid:
            valid += 1
            errs.append(math.dist(est.ball_team, ball))
    return {"loss": loss, "median_error": float(np.median(errs)) if errs else None,
            "p95_error": float(np.percentile(errs, 95)) if errs else None,
            "valid_fraction": valid / n}


def localisation_synthetic(seconds: float, rng: np.random.Generator) -> dict:
    dims = preset("current").field
    feats = field_features(dims)
    waypoints = [(-3.5, -2.0), (3.5, -2.0), (3.5, 2.0), (-3.5, 2.0)]
    pose = np.array([-3.5, -2.0, 0.0])
    loc = Localisation(dims, np.random.default_rng(rng.integers(1 << 31)), initial_poses=[tuple(pose)])
    dt = 1.0 / 30.0
    pos_err, head_err, lost = [], [], 0
    wp = 1
    n = int(seconds / dt)
    for k in range(n):
        target = waypoints[wp]
        dx, dy = target[0] - pose[0], target[1] - pose[1]
        if math.hypot(dx, dy) < 0.3:
            wp = (wp + 1) % len(waypoints)
        bearing = math.remainder(math.atan2(dy, dx) - pose[2], 2 * math.pi)
        turn = max(-0.6, min(0.6, 1.5 * bearing))
        fwd = 0.2 if abs(bearing) < 0.5 else 0.05
        step = np.array([fwd * dt, 0.0, turn * dt])
        c, s = math.cos(pose[2]), math.sin(pose[2])
        pose = pose + np.array([c * step[0], s * step[0], step[2]])
        loc.predict(tuple(step * (1.0 + rng.normal(0, 0.1, 3))), dt)
        head = 1.0 * math.sin(2 * math.pi * k / 120)
        est = loc.update(visible_ground_percepts(feats, tuple(pose), head, rng))
        pos_err.append(math.dist(est.pose_field[:2], pose[:2]))
        head_err.append(abs(math.remainder(est.pose_field[2] - pose[2], 2 * math.pi)))
        lost += est.is_lost
    return {"seconds": seconds,
            "position_error_median": float(np.median(pos_err)),
            "position_error_p95": float(np.percentile(pos_err, 95)),
            "heading_error_median_deg": math.degrees(float(np.median(head_err))),
            "heading_error_p95_deg": math.degrees(float(np.percentile(head_err, 95))),
            "lost_fraction": lost / n}


def solo_walk_blind_spells(seconds: float, seed: int):
    """Issue 7's failure on synthetic percepts: a lone robot (no team ball) walks around
    the pitch (10 % odometry error, odometry every 10 ms tick, 30 camera frames a second);
    in BLIND_SPELL of every minute the camera sees only two spurious corners a frame, so
    the estimate explains nothing, new particles are drawn and the last sure pose grows
    old: before this issue the robot then often re-localised onto the mirror pose.
    Yields (t, true pose, LocalisationEstimate) per camera frame."""
    dims = preset("current").field
    feats = field_features(dims)
    dt = 1.0 / 30.0
    rng = np.random.default_rng(seed)
    waypoints = [(-3.5, -2.0), (3.5, -2.0), (3.5, 2.0), (-3.5, 2.0)]
    pose = np.array([-3.5, -2.0, 0.0])
    wp = 1
    loc = Localisation(dims, np.random.default_rng(seed + 100), initial_poses=[tuple(pose)])
    for k in range(int(seconds / dt)):
        t = k * dt
        dx, dy = waypoints[wp][0] - pose[0], waypoints[wp][1] - pose[1]
        if math.hypot(dx, dy) < 0.3:
            wp = (wp + 1) % len(waypoints)
        bearing = math.remainder(math.atan2(dy, dx) - pose[2], 2 * math.pi)
        step = np.array([(0.2 if abs(bearing) < 0.5 else 0.05) * dt, 0.0,
                         max(-0.6, min(0.6, 1.5 * bearing)) * dt])
        c, s = math.cos(pose[2]), math.sin(pose[2])
        pose = pose + np.array([c * step[0], s * step[0], step[2]])
        for _ in range(3):
            loc.predict(tuple(step / 3 * (1.0 + rng.normal(0, 0.1, 3))), dt / 3)
        gp = visible_ground_percepts(feats, tuple(pose), math.sin(2 * math.pi * k / 120), rng)
        if BLIND_SPELL[0] <= t % 60.0 < BLIND_SPELL[1]:
            gp.lines.clear()
            gp.posts.clear()
            for _ in range(2):
                gp.lines.append(LineObservation(str(rng.choice(["L", "T", "X"])),
                                                (float(rng.uniform(0.5, 3.0)), float(rng.uniform(-1.5, 1.5))),
                                                None, math.nan))
        yield t, pose.copy(), loc.update(gp)


def localisation_blind_spells(seconds: float, seed: int) -> dict:
    """solo_walk_blind_spells summarised: mirrored share of all frames; position error
    outside the spells and the 5 s after them."""
    mirrored, n, good = 0, 0, []
    for t, (x, y, _), est in solo_walk_blind_spells(seconds, seed):
        err = math.dist(est.pose_field[:2], (x, y))
        mirrored += math.dist(est.pose_field[:2], (-x, -y)) < 1.0 < err
        n += 1
        if t > 5.0 and not BLIND_SPELL[0] <= t % 60.0 < BLIND_SPELL[1] + 5.0:
            good.append(err)
    return {"seconds": seconds, "mirrored_fraction": mirrored / n,
            "position_error_median_outside_spells": float(np.median(good)),
            "position_error_p95_outside_spells": float(np.percentile(good, 95))}


def run(seconds: float, seed: int, loc_seconds: float, team_seconds: float) -> dict:
    rng = np.random.default_rng(seed)
    out: dict = {"seed": seed, "imu": {}, "noise": {"gyro_std": GYRO_STD, "gyro_bias": GYRO_BIAS,
                                                   "gyro_drift_per_s": GYRO_DRIFT, "accel_std": ACCEL_STD}}
    t0 = time.time()
    for name, vel in SCENARIOS.items():
        out["imu"][name] = imu_run(vel, seconds, rng, pushes=name.endswith("pushes"))
    out["gyro_calibration_standing"] = gyro_standing(seconds, rng)
    out["team_ball"] = [team_ball_run(loss, team_seconds, rng) for loss in (0.0, 0.3, 0.6)]
    out["localisation_synthetic"] = localisation_synthetic(loc_seconds, rng)
    out["localisation_blind_spells"] = localisation_blind_spells(loc_seconds, seed)
    out["wall_seconds"] = time.time() - t0
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m robots.sensing.bench", description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.add_argument("--seconds", type=float, default=20.0, help="s of each IMU run")
    ap.add_argument("--localisation-seconds", type=float, default=300.0)
    ap.add_argument("--team-ball-seconds", type=float, default=300.0)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args(argv)
    for name in ("seconds", "localisation_seconds", "team_ball_seconds"):
        if getattr(a, name) <= 0:
            ap.error(f"--{name.replace('_', '-')}: {getattr(a, name)}; allowed: > 0")
    res = run(a.seconds, a.seed, a.localisation_seconds, a.team_ball_seconds)
    if a.json:
        print(json.dumps(res))
    else:
        print(json.dumps(res, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
