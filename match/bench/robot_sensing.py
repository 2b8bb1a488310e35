"""Sensing measurements against ground truth that need no world: `python -m
match.bench robot_sensing [--json] [--seconds S] [--seed N] [--trials N] [--parts A,B]
[--trace CSV]`.

- IMU (issue 18, `--parts imu,derivation,gyro,cost`), in physics (robots/motion/sim_harness.py:
  one Nao, the MotionEngine walk) with the world's sensor-noise model (WorldImuNoise):
  imu: roll, pitch and their rates against the truth for the raw readings (accelerometer
  tilt, calibrated gyro), the Kalman filter with its measured noise values and with the
  unmeasured ones, the seed's Kalman filter, the fixed and the seed's complementary filter;
  standing, walking on the spot with pushes (the seed's test, 3.4.2), forward, turning in
  a circle (3.4.4), and the second after each push; `--trials` runs each, mean and std.
  derivation: the Kalman filter's noise values measured (robots/sensing/imu_noise.py) and
  the steady-state gains. gyro: the calibration's offset error after standing and after
  walking against the simulated offset's drift, with and without the walking estimate, and
  the still detector's lean rate standing and walking. cost: the scalar filters' cost per
  tick against filterpy's, and the 5v5 RTF effect estimated from it.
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
from dataclasses import dataclass, fields

import numpy as np

from field.presets import preset
from robots.interface import CONTROL_DT
from robots.motion.request import MotionRequest
from robots.sensing.body_state import support_cop_offset
from robots.sensing.field_features import field_features
from robots.sensing.gyro_calibration import GyroCalibrationParams, GyroCalibrator
from robots.sensing.imu_complementary import ComplementaryFilter, ComplementaryParams
from robots.sensing.imu_kalman import UNMEASURED_PARAMS, KalmanImuParams, PendulumKalman
from robots.sensing.imu_noise import (ImuRecording, accelerometer_tilt, derive_noise,
                                      steady_state_gain)
from robots.sensing.imu_synthetic import circle_walk
from robots.sensing.localisation import Localisation
from robots.sensing.orientation import body_rates_to_euler_rates
from robots.sensing.percept_synthetic import visible_ground_percepts
from robots.sensing.projection import LineObservation
from robots.sensing.team_ball import BallReport, TeamBall

# The world's IMU noise model (match/world/sensor_noise.py, SensorNoiseConfig's defaults;
# robots/ may not import match/, tests/robots/sensing/test_imu_noise.py checks these are the
# world's values and that the world's own SensorNoise measures the same).
@dataclass(frozen=True)
class WorldImuNoiseConfig:
    gyro_std: float = 0.01               # rad/s per reading
    gyro_bias_std: float = 0.02          # rad/s, initial offset per axis
    gyro_drift_std: float = 0.01         # rad/s, size of the slow (thermal) offset change
    gyro_drift_time: float = 120.0       # s, time constant of that change
    gyro_random_walk: float = 2e-4       # rad/s per sqrt(s)
    accel_std: float = 0.05              # m/s^2
    accel_bias_std: float = 0.02         # m/s^2


class WorldImuNoise:
    """The world's gyro and accelerometer imperfections (the same process as
    match/world/sensor_noise.SensorNoise: an initial offset, a creep towards a drawn
    target, a random walk, white noise), one Generator per run."""

    def __init__(self, rng: np.random.Generator, config: WorldImuNoiseConfig = WorldImuNoiseConfig()) -> None:
        c = self.config = config
        self.rng = rng
        self._bias0 = rng.normal(0, c.gyro_bias_std, 3)
        self._target = rng.normal(0, c.gyro_drift_std, 3)
        self._drift = np.zeros(3)
        self._walk = np.zeros(3)
        self._accel_bias = rng.normal(0, c.accel_bias_std, 3)

    def apply(self, gyro, accel, dt: float) -> tuple[np.ndarray, np.ndarray]:
        c = self.config
        self._drift += (1.0 - math.exp(-dt / c.gyro_drift_time)) * (self._target - self._drift)
        self._walk += c.gyro_random_walk * math.sqrt(dt) * self.rng.standard_normal(3)
        z = self.rng.standard_normal(6)
        return (np.asarray(gyro, float) + self.gyro_bias + c.gyro_std * z[:3],
                np.asarray(accel, float) + self._accel_bias + c.accel_std * z[3:])

    @property
    def gyro_bias(self) -> np.ndarray:
        """The gyro offset now (truth: what the calibration should find)."""
        return self._bias0 + self._drift + self._walk


PUSH_FORCE = 12.0               # N on the torso ...
PUSH_TIME = 0.1                 # s, every ...
PUSH_EVERY = 3.0                # s, alternating forward / sideways
AFTER_PUSH = 1.0                # s after a push's start: the "after a push" errors
STAND_FIRST = 4.0               # s standing before each walk (INITIAL/SET): gyro calibration
SETTLE = 2.0                    # s into the walk before errors count
BLIND_SPELL = (20.0, 45.0)      # s of every minute in which the camera sees only spurious corners

# name: walk velocity (None: standing) and pushes. The thesis's test (3.4.2) is the first:
# walking on the spot, the torso rocked by pushes.
SCENARIOS = {
    "walk_on_spot_pushes": ((0.001, 0.0, 0.0), True),
    "standing": (None, False),
    "walk_forward": ((0.2, 0.0, 0.0), False),
    "turn_in_circle": ((0.12, 0.0, 0.7), False),
}
# The derivation's walks (kalman_noise_derivation): more gaits than the comparison's.
DERIVATION_WALKS = {
    "walk_on_spot_pushes": ((0.001, 0.0, 0.0), True),
    "walk_forward": ((0.2, 0.0, 0.0), False),
    "turn_in_circle": ((0.12, 0.0, 0.7), False),
    "walk_sideways": ((0.0, 0.1, 0.0), False),
    "walk_forward_turning": ((0.15, 0.0, 0.3), False),
}


def _rmse(e) -> float:
    e = np.asarray(e, dtype=float)
    return float(np.sqrt(np.mean(e ** 2))) if e.size else float("nan")


@dataclass(frozen=True)
class PhysicsRun:
    """One bench run in physics: the IMU recording (readings through the world's noise
    model) and what else the estimators and the error windows need."""
    imu: ImuRecording
    fsr_left: np.ndarray        # (n, 4) N
    fsr_right: np.ndarray
    upright: np.ndarray         # (n,) bool
    velocity_body: np.ndarray   # (n, 3) the walk's odometry velocity (the complementary filter's input)
    gyro_bias: np.ndarray       # (n, 3) the simulated offset, truth
    push_ticks: tuple[int, ...]
    motion_start: int           # first tick of the walk (after the standing)


def record_run(velocity, seconds: float, rng: np.random.Generator, pushes: bool,
               stand_first: float = STAND_FIRST, push_phase: float = 0.0) -> PhysicsRun:
    """stand_first s standing, then `seconds` walking at `velocity` (None: standing on);
    pushes of PUSH_FORCE for PUSH_TIME every PUSH_EVERY s from SETTLE s into the walk
    (+ push_phase), forward, left, back, right in turn. The walk is the robot's own
    (MotionEngine on the noise-free frames, robots/motion/sim_harness.py); the readings are
    the physics IMU through WorldImuNoise."""
    from robots.motion.sim_harness import stance_harness
    h, runner = stance_harness()
    noise = WorldImuNoise(rng)
    stand = int(round(stand_first / CONTROL_DT))
    n = stand + int(round(seconds / CONTROL_DT))
    first_push = stand + int(round((SETTLE + push_phase) / CONTROL_DT))
    every = int(round(PUSH_EVERY / CONTROL_DT))
    cols = {k: [] for k in ("roll", "pitch", "rr", "pr", "gt", "g", "a", "cop", "fl", "fr", "up", "v", "b")}
    push_ticks = []
    odo = (0.0, 0.0, 0.0)
    directions = [(PUSH_FORCE, 0, 0), (0, PUSH_FORCE, 0), (-PUSH_FORCE, 0, 0), (0, -PUSH_FORCE, 0)]
    for k in range(n):
        if pushes and k >= first_push and (k - first_push) % every == 0:
            h.push(directions[len(push_ticks) % 4], PUSH_TIME)
            push_ticks.append(k)
        sf = h.sensor_frame()
        roll, pitch, _ = h.torso_rpy()
        rr, pr, _ = body_rates_to_euler_rates(roll, pitch, sf.gyro)
        g, a = noise.apply(sf.gyro, sf.accelerometer, CONTROL_DT)
        c = cols
        c["roll"].append(roll), c["pitch"].append(pitch), c["rr"].append(rr), c["pr"].append(pr)
        c["gt"].append(sf.gyro), c["g"].append(g), c["a"].append(a)
        c["cop"].append(support_cop_offset({"left": list(sf.fsr_left), "right": list(sf.fsr_right)}))
        c["fl"].append(sf.fsr_left), c["fr"].append(sf.fsr_right), c["up"].append(h.upright())
        c["v"].append((odo[0] / CONTROL_DT, odo[1] / CONTROL_DT, 0.0)), c["b"].append(noise.gyro_bias.copy())
        walking = velocity is not None and k >= stand
        o = runner.step(MotionRequest("walk", velocity) if walking else MotionRequest("stand"))
        odo = o.odometry_delta
    arr = {k: np.array(v, dtype=float) for k, v in cols.items()}
    imu = ImuRecording(CONTROL_DT, arr["roll"], arr["pitch"], arr["rr"], arr["pr"], arr["gt"], arr["g"],
                       arr["a"], arr["cop"])
    return PhysicsRun(imu, arr["fl"], arr["fr"], arr["up"].astype(bool), arr["v"], arr["b"],
                      tuple(push_ticks), stand)


def _estimators() -> dict:
    """name -> a fresh estimator: (roll, pitch, roll rate, pitch rate) per tick from the
    calibrated gyro, the accelerometer, the CoP and the walk's velocity."""
    return {
        "kalman": PendulumKalman(KalmanImuParams()),
        "kalman_unmeasured": PendulumKalman(KalmanImuParams(**UNMEASURED_PARAMS)),
        "kalman_seed": PendulumKalman(KalmanImuParams(euler_rates=False, cop_highpass_time=None)),
        "complementary_fixed": ComplementaryFilter(ComplementaryParams(mode="fixed")),
        "complementary_seed": ComplementaryFilter(ComplementaryParams(mode="seed")),
    }


def estimate_run(run: PhysicsRun, calibration: GyroCalibrationParams = GyroCalibrationParams()) -> dict:
    """Every estimator along a recorded run: name -> (n, 4) array of roll, pitch, roll
    rate, pitch rate ("raw": the accelerometer tilt of eq. 3.2 and the calibrated gyro's
    x/y, as the seed read them; "raw_gyro_euler": the same gyro as Euler rates), and the
    calibration's offsets (n, 3)."""
    imu = run.imu
    cal = GyroCalibrator(calibration)
    est = _estimators()
    out = {name: np.empty((len(imu.roll), 4)) for name in ("raw", "raw_gyro_euler", *est)}
    offsets = np.empty((len(imu.roll), 3))
    tilt = None
    dt = imu.dt
    roll_a, pitch_a = accelerometer_tilt(imu.accel)
    for k in range(len(imu.roll)):
        acc = imu.accel[k]
        c = cal.step(imu.gyro[k], acc, run.fsr_left[k], run.fsr_right[k], dt, tilt)
        offsets[k] = c.offset
        g = c.calibrated_gyro
        cop = (float(imu.cop[k, 0]), float(imu.cop[k, 1]))
        out["raw"][k] = (roll_a[k], pitch_a[k], g[0], g[1])
        for name, f in est.items():
            if name.startswith("kalman"):
                e = f.step(g, acc, dt, cop)
            elif name == "complementary_fixed":
                e = f.step(g, acc, dt, tuple(run.velocity_body[k]))
            else:
                e = f.step(g, acc, dt)
            out[name][k] = (e.roll, e.pitch, e.roll_rate, e.pitch_rate)
        tilt = (out["kalman"][k, 0], out["kalman"][k, 1])      # as the body state feeds its calibration
        # the calibrated gyro as Euler rates (with the Kalman filter's angles): the raw rate
        # without the seed's missing transform (3.4.4), to tell noise filtering from it
        out["raw_gyro_euler"][k] = (roll_a[k], pitch_a[k], *body_rates_to_euler_rates(*tilt, g)[:2])
    return out, offsets


def _errors(run: PhysicsRun, est: dict, mask: np.ndarray) -> dict:
    imu = run.imu
    truth = np.stack([imu.roll, imu.pitch, imu.roll_rate, imu.pitch_rate], 1)
    m = mask & run.upright
    return {name: dict(zip(("roll_rmse", "pitch_rmse", "roll_rate_rmse", "pitch_rate_rmse"),
                           (_rmse((e - truth)[m, i]) for i in range(4))))
            for name, e in est.items()}


def _spread(trials: list[dict]) -> dict:
    """Per estimator and metric: mean, std (over trials) and the trials' values."""
    out = {}
    for name in trials[0]:
        out[name] = {}
        for metric in trials[0][name]:
            v = np.array([t[name][metric] for t in trials])
            out[name][metric] = {"mean": float(np.mean(v)), "std": float(np.std(v)),
                                 "trials": [round(float(x), 5) for x in v]}
    return out


def imu_comparison(seconds: float, seed: int, trials: int) -> dict:
    """The filters against the truth, raw readings and each other: per scenario (standing,
    walking on the spot with pushes, forward, turning) and in the AFTER_PUSH s after each
    push; `trials` runs each (noise seed seed + trial, push phase shifted 0.37 s a trial)."""
    res = {}
    push_trials = []
    for name, (velocity, pushes) in SCENARIOS.items():
        per = []
        fell = []
        for trial in range(trials):
            run = record_run(velocity, seconds, np.random.default_rng([seed, trial]), pushes,
                             push_phase=0.37 * trial)
            est, _ = estimate_run(run)
            n = len(run.imu.roll)
            mask = np.arange(n) >= run.motion_start + int(round(SETTLE / CONTROL_DT))
            per.append(_errors(run, est, mask))
            fell.append(not run.upright[run.motion_start:].all())
            if run.push_ticks:
                after = np.zeros(n, dtype=bool)
                for k in run.push_ticks:
                    after[k:k + int(round(AFTER_PUSH / CONTROL_DT))] = True
                push_trials.append(_errors(run, est, after))
        res[name] = {**_spread(per), "fell": fell}
    res["after_push"] = _spread(push_trials)
    return res


def write_trace(path: str, seconds: float, seed: int) -> int:
    """The seed's Figures 3.2 and 3.3 as data: one walk-on-the-spot run with pushes, per
    tick the true, raw, Kalman and complementary roll/pitch and rates, as CSV; returns the
    rows written."""
    velocity, pushes = SCENARIOS["walk_on_spot_pushes"]
    run = record_run(velocity, seconds, np.random.default_rng([seed, 0]), pushes)
    est, _ = estimate_run(run)
    imu = run.imu
    names = ("raw", "raw_gyro_euler", "kalman", "kalman_unmeasured", "complementary_fixed")
    cols = ["t", "pushed", "true_roll", "true_pitch", "true_roll_rate", "true_pitch_rate"]
    cols += [f"{n}_{q}" for n in names for q in ("roll", "pitch", "roll_rate", "pitch_rate")]
    pushed = np.zeros(len(imu.roll), dtype=int)
    for k in run.push_ticks:
        pushed[k:k + int(round(PUSH_TIME / CONTROL_DT))] = 1
    with open(path, "w") as f:
        f.write(",".join(cols) + "\n")
        for k in range(len(imu.roll)):
            row = [k * imu.dt, pushed[k], imu.roll[k], imu.pitch[k], imu.roll_rate[k], imu.pitch_rate[k]]
            row += [v for n in names for v in est[n][k]]
            f.write(",".join(f"{v:.6g}" for v in row) + "\n")
    return len(imu.roll)


def kalman_noise_derivation(seed: int, trials: int, standing_seconds: float = 120.0,
                            walk_seconds: float = 20.0) -> dict:
    """The Kalman filter's noise values measured from the simulated IMU (imu_noise.derive_noise)
    per trial, their spread, the parameters in use, and the steady-state gains with the
    derived values and with the unmeasured ones."""
    per = []
    for trial in range(trials):
        rng = np.random.default_rng([seed, 100 + trial])
        standing = record_run(None, standing_seconds, rng, False, stand_first=0.0).imu
        walks = [record_run(v, walk_seconds, rng, p, push_phase=0.37 * trial).imu
                 for v, p in DERIVATION_WALKS.values()]
        d = derive_noise(standing, walks)
        per.append({f.name: getattr(d, f.name) for f in fields(d)})
    spread = {k: {"mean": float(np.mean([p[k] for p in per])), "std": float(np.std([p[k] for p in per])),
                  "trials": [round(p[k], 6) for p in per]} for k in per[0]}
    p = KalmanImuParams()
    unmeasured = KalmanImuParams(**UNMEASURED_PARAMS)
    gains = {}
    for label, params in (("in_use", p), ("unmeasured", unmeasured)):
        for axis in ("roll", "pitch"):
            k = steady_state_gain(*params.axis_noise(axis), CONTROL_DT, params.torso_height)
            gains[f"{label}_{axis}"] = {"angle_from_accelerometer": float(k[0, 0]),
                                       "rate_from_gyro": float(k[1, 1])}
    return {"derived": spread,
            "params_in_use": {f.name: getattr(p, f.name) for f in fields(p)
                              if f.name in ("gyro_std", "accel_roll_std", "accel_pitch_std",
                                            "roll_disturbance_std", "pitch_disturbance_std")},
            "params_unmeasured": UNMEASURED_PARAMS, "steady_state_gain": gains,
            "world_noise_model": {f.name: getattr(WorldImuNoiseConfig(), f.name) for f in fields(WorldImuNoiseConfig)},
            "how": "robots/sensing/imu_noise.py"}


def gyro_calibration_bench(seconds: float, seed: int, trials: int) -> dict:
    """The calibration's offset error (calibrated - simulated offset, rad/s, x y z) at the
    end of standing `seconds` and after STAND_FIRST s standing and `seconds` walking,
    with and without the walking estimate, against the simulated offset's change over the
    run; and the still detector's inputs measured standing and walking (the thresholds'
    check)."""
    cases = {"standing": (None, False), "walk_on_spot_pushes": SCENARIOS["walk_on_spot_pushes"][0:2],
             "walk_forward": SCENARIOS["walk_forward"][0:2], "turn_in_circle": SCENARIOS["turn_in_circle"][0:2]}
    res = {}
    lean_rate = {"standing": [], "walking": []}
    for name, (velocity, pushes) in cases.items():
        rows = {"with_walking_estimate": [], "without_walking_estimate": [], "drift_over_run": []}
        for trial in range(trials):
            run = record_run(velocity, seconds, np.random.default_rng([seed, 200 + trial]), pushes,
                             push_phase=0.37 * trial)
            for label, params in (("with_walking_estimate", GyroCalibrationParams()),
                                  ("without_walking_estimate", GyroCalibrationParams(walk=False))):
                _, off = estimate_run(run, params)    # fed the Kalman tilt, as in the body state
                rows[label].append((off[-1] - run.gyro_bias[-1]).tolist())
            rows["drift_over_run"].append((run.gyro_bias[-1] - run.gyro_bias[0]).tolist())
            lr = _lean_rate(run.imu, GyroCalibrationParams())    # lr[i]: tick i + difference_ticks
            lag = GyroCalibrationParams().difference_ticks
            settle, s = int(SETTLE / CONTROL_DT), run.motion_start
            lean_rate["standing"].append(lr[settle - lag:(s if velocity is not None else len(lr) + lag) - lag])
            if velocity is not None:
                lean_rate["walking"].append(lr[s + settle - lag:])
        res[name] = {k: {"abs_mean": np.abs(np.array(v)).mean(axis=0).round(5).tolist(),
                         "abs_max": np.abs(np.array(v)).max(axis=0).round(5).tolist(),
                         "trials": np.array(v).round(5).tolist()} for k, v in rows.items()}
        if velocity is None:
            del res[name]["without_walking_estimate"]     # the same calibration while standing
    st, wk = np.concatenate(lean_rate["standing"]), np.concatenate(lean_rate["walking"])
    res["still_detector"] = {
        "still_rate_threshold": GyroCalibrationParams().still_rate,
        "lean_rate_standing_p50": float(np.percentile(st, 50)), "lean_rate_standing_p99": float(np.percentile(st, 99)),
        "lean_rate_standing_max": float(np.max(st)),
        "lean_rate_standing_share_below_threshold": float(np.mean(st < GyroCalibrationParams().still_rate)),
        "lean_rate_walking_p50": float(np.percentile(wk, 50)),
        "lean_rate_walking_share_below_threshold": float(np.mean(np.abs(wk) < GyroCalibrationParams().still_rate))}
    return res


def _lean_rate(imu: ImuRecording, p: GyroCalibrationParams) -> np.ndarray:
    """The still detector's lean rate (gyro_calibration: the low-passed accelerometer lean's
    backward difference over difference_ticks), the larger of roll and pitch, per tick."""
    roll, pitch = accelerometer_tilt(imu.accel)
    k = 1.0 - math.exp(-imu.dt / p.lean_filter_time)
    lean = np.empty((len(roll), 2))
    cur = np.array([roll[0], pitch[0]])
    for i in range(len(roll)):
        cur = cur + k * (np.array([roll[i], pitch[i]]) - cur)
        lean[i] = cur
    lag = p.difference_ticks
    rate = np.full(len(roll), np.inf)
    rate[lag:] = np.abs((lean[lag:] - lean[:-lag]) / (lag * imu.dt)).max(axis=1)
    return rate[lag:]


def filter_cost(ticks: int = 3000, robot_tick_ms: float = 0.42, robots: int = 10,
                cpu_per_tick_ms: float = 7.6) -> dict:
    """Per-tick cost of the scalar filters against filterpy (the same filter on filterpy's
    KalmanFilter): the tilt Kalman filter (both axes) and the gyro calibration (its three
    1-D filters); the share of a robot's tick and the 5v5 RTF effect estimated from it (5v5:
    robots x robot_tick_ms of a cpu_per_tick_ms tick, docs/performance.md; the 2 cores are
    CPU-bound, so RTF falls by the added CPU's share). Thread CPU time, the least of three
    runs; indicative: this machine is shared."""
    tr = circle_walk(duration=ticks * 0.01, rng=np.random.default_rng(0))
    cop = np.random.default_rng(1).normal(0.0, 0.02, (len(tr.roll), 2))
    res = {}

    def kalman(backend):
        kf = PendulumKalman(KalmanImuParams(backend=backend))
        t0 = time.thread_time()
        for i in range(len(tr.roll)):
            kf.step(tr.gyro[i], tr.accel[i], tr.dt, (cop[i, 0], cop[i, 1]))
        return (time.thread_time() - t0) / len(tr.roll)

    def calibration(backend, standing):
        # standing: every tick updates all three filters; walking: predictions, and an
        # update per gait cycle
        cal = GyroCalibrator(GyroCalibrationParams(backend=backend))
        still = (12.5,) * 4
        t0 = time.thread_time()
        for i in range(len(tr.roll)):
            if standing:
                cal.step(tr.gyro[i] * 0.0, (0.0, 0.0, 9.81), still, still, tr.dt, (0.0, 0.0))
            else:
                cal.step(tr.gyro[i], tr.accel[i], tr.fsr_left[i], tr.fsr_right[i], tr.dt, (tr.roll[i], tr.pitch[i]))
        return (time.thread_time() - t0) / len(tr.roll)

    for name, fn in (("kalman", kalman), ("gyro_calibration_standing", lambda b: calibration(b, True)),
                     ("gyro_calibration_walking", lambda b: calibration(b, False))):
        fn("filterpy")    # warm up (imports)
        times = {b: min(fn(b) for _ in range(3)) * 1e6 for b in ("scalar", "filterpy")}
        extra = times["filterpy"] - times["scalar"]
        res[name] = {"scalar_us_per_tick": times["scalar"], "filterpy_us_per_tick": times["filterpy"],
                     "filterpy_extra_us_per_tick": extra,
                     "filterpy_extra_share_of_robot_tick": extra / (robot_tick_ms * 1e3),
                     "estimated_5v5_rtf_loss": robots * extra / (cpu_per_tick_ms * 1e3)}
    res["assumed"] = {"robot_tick_ms": robot_tick_ms, "robots": robots, "cpu_per_tick_ms_5v5": cpu_per_tick_ms}
    return res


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


def run(seconds: float, seed: int, loc_seconds: float, team_seconds: float, trials: int = 3,
        parts: tuple[str, ...] = ("imu", "derivation", "gyro", "cost", "team_ball", "localisation")) -> dict:
    rng = np.random.default_rng(seed)
    out: dict = {"seed": seed, "trials": trials,
                 "noise": {f.name: getattr(WorldImuNoiseConfig(), f.name) for f in fields(WorldImuNoiseConfig)}}
    t0 = time.time()
    if "imu" in parts:
        out["imu"] = imu_comparison(seconds, seed, trials)
    if "derivation" in parts:
        out["kalman_noise_derivation"] = kalman_noise_derivation(seed, trials)
    if "gyro" in parts:
        out["gyro_calibration"] = gyro_calibration_bench(seconds, seed, trials)
    if "cost" in parts:
        out["filter_cost"] = filter_cost()
    if "team_ball" in parts:
        out["team_ball"] = [team_ball_run(loss, team_seconds, rng) for loss in (0.0, 0.3, 0.6)]
    if "localisation" in parts:
        out["localisation_synthetic"] = localisation_synthetic(loc_seconds, rng)
        out["localisation_blind_spells"] = localisation_blind_spells(loc_seconds, seed)
    out["wall_seconds"] = time.time() - t0
    return out


PARTS = ("imu", "derivation", "gyro", "cost", "team_ball", "localisation")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.bench robot_sensing", description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.add_argument("--seconds", type=float, default=20.0, help="s of each IMU run")
    ap.add_argument("--localisation-seconds", type=float, default=300.0)
    ap.add_argument("--team-ball-seconds", type=float, default=300.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--trials", type=int, default=3, help="repeated IMU runs per scenario")
    ap.add_argument("--parts", default=",".join(PARTS), help=f"comma-separated, of {', '.join(PARTS)}")
    ap.add_argument("--trace", metavar="CSV", help="also write one walk-on-the-spot run with pushes, per tick "
                    "(truth, raw, Kalman, complementary: the seed's Figures 3.2 and 3.3 as data)")
    a = ap.parse_args(argv)
    for name in ("seconds", "localisation_seconds", "team_ball_seconds", "trials"):
        if getattr(a, name) <= 0:
            ap.error(f"--{name.replace('_', '-')}: {getattr(a, name)}; allowed: > 0")
    parts = tuple(p for p in a.parts.split(",") if p)
    bad = [p for p in parts if p not in PARTS]
    if bad or not parts:
        ap.error(f"--parts: {a.parts!r}; allowed: a comma-separated list of {', '.join(PARTS)}")
    res = run(a.seconds, a.seed, a.localisation_seconds, a.team_ball_seconds, a.trials, parts)
    if a.trace:
        res["trace"] = {"path": a.trace, "rows": write_trace(a.trace, a.seconds, a.seed)}
    if a.json:
        print(json.dumps(res))
    else:
        print(json.dumps(res, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
