"""The IMU Kalman filter's noise values measured from a recording of the simulated IMU
(the world's sensor-noise model on physics readings) against the truth.

- gyro white noise: the Allan deviation of (gyro reading - true rate) at one tick, from a
  standing recording (white rate noise of std s has Allan deviation s at tau = dt);
- gyro bias random walk: from the Allan variance at a long tau (10 s), with the white part
  taken out: AVAR(tau) = s^2 dt / tau + K^2 tau / 3 for white noise s and random walk K;
- accelerometer angle noise, per axis, while walking: the error of eq. 3.2's tilt against
  the true tilt is the walk's body acceleration (sway, steps), not white: it is
  correlated over a gait cycle and periodic. A Kalman filter blending it over seconds sees
  its slow part only, so R is the per-tick variance of a white noise whose window means
  (`window`, several gait cycles) vary as the error's do: white_equivalent_std;
- process noise: the torso's true angular acceleration (per tick, as the filter's
  piecewise-constant model) minus the pendulum model's (imu_kalman: theta'' = k (theta -
  alpha) from the CoP), while walking and pushed; its standard deviation per axis.
Pure functions: the bench (match/bench/robot_sensing.py) records and prints them, the tests
check the filter's defaults against them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robots.sensing.orientation import GRAVITY


@dataclass(frozen=True)
class ImuRecording:
    """One run, per control tick: truth (Euler angles and Euler rates from the physics) and
    the readings a robot gets."""
    dt: float
    roll: np.ndarray            # rad, truth
    pitch: np.ndarray
    roll_rate: np.ndarray       # rad/s, Euler rates, truth
    pitch_rate: np.ndarray
    gyro_true: np.ndarray       # (n, 3) body rates, truth
    gyro: np.ndarray            # (n, 3) readings (noise, offset)
    accel: np.ndarray           # (n, 3) readings
    cop: np.ndarray             # (n, 2) support foot's CoP relative to its ankle (x, y), m


@dataclass(frozen=True)
class DerivedImuNoise:
    gyro_white_std: float           # rad/s per reading
    gyro_random_walk: float         # rad/s per sqrt(s), nan without a long standing recording
    accel_roll_std: float           # rad, white equivalent per reading
    accel_pitch_std: float
    roll_disturbance_std: float     # rad/s^2, unmodelled angular acceleration
    pitch_disturbance_std: float


def allan_variance(x: np.ndarray, dt: float, tau: float) -> float:
    """Overlapping Allan variance of a rate signal x (one sample per dt) at averaging time tau."""
    x = np.asarray(x, dtype=float)
    m = int(round(tau / dt))
    if m < 1 or 2 * m >= len(x):
        raise ValueError(f"tau: {tau!r}; allowed: dt <= tau < half the recording ({len(x) * dt / 2:.1f} s)")
    c = np.concatenate(([0.0], np.cumsum(x)))
    means = (c[m:] - c[:-m]) / m
    d = means[m:] - means[:-m]
    return float(0.5 * np.mean(d * d))


def white_equivalent_std(err: np.ndarray, dt: float, window: float) -> float:
    """Per-sample std of the white noise whose `window`-long means (overlapping) have the
    variance err's have; err's own mean (a bias, not noise) is removed first."""
    e = np.asarray(err, dtype=float)
    e = e - e.mean()
    m = int(round(window / dt))
    if m < 1 or m >= len(e):
        raise ValueError(f"window: {window!r}; allowed: dt <= window < the recording ({len(e) * dt:.1f} s)")
    c = np.concatenate(([0.0], np.cumsum(e)))
    means = (c[m:] - c[:-m]) / m
    return float(math.sqrt(np.var(means) * m))


def accelerometer_tilt(accel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Roll and pitch of eq. 3.2 (orientation.tilt_from_gravity) for every reading."""
    a = np.asarray(accel, dtype=float)
    return np.arctan2(a[:, 1], a[:, 2]), np.arctan2(-a[:, 0], np.hypot(a[:, 1], a[:, 2]))


def pendulum_residual(rec: ImuRecording, torso_height: float,
                      cop_highpass_time: float | None) -> tuple[np.ndarray, np.ndarray]:
    """(roll, pitch) true angular acceleration over each tick minus the filter's pendulum
    model's (imu_kalman.PendulumKalman._predict, with the same CoP high-pass)."""
    cx, cy = rec.cop[:, 0].astype(float), rec.cop[:, 1].astype(float)
    if cop_highpass_time is not None:
        g = 1.0 - math.exp(-rec.dt / cop_highpass_time)
        mx, my = cx[0], cy[0]
        hx, hy = np.empty_like(cx), np.empty_like(cy)
        for i in range(len(cx)):
            mx += g * (cx[i] - mx)
            my += g * (cy[i] - my)
            hx[i], hy[i] = cx[i] - mx, cy[i] - my
        cx, cy = hx, hy
    out = []
    for theta, rate, f in ((rec.roll, rec.roll_rate, -cy), (rec.pitch, rec.pitch_rate, cx)):
        k = GRAVITY / np.hypot(f, torso_height)
        model = k * (theta - np.arctan2(f, torso_height))
        true = np.diff(rate) / rec.dt
        out.append(true - model[:-1])
    return out[0], out[1]


def derive_noise(standing: ImuRecording, moving: list[ImuRecording], window: float = 2.0,
                 skip: float = 2.0, torso_height: float = 0.33,
                 cop_highpass_time: float | None = 2.0, random_walk_tau: float = 10.0) -> DerivedImuNoise:
    """The filter's noise values from a standing recording (gyro) and walking ones
    (accelerometer angle, process noise); the first `skip` seconds of each are left out
    (the walk starting). Variances of several recordings are pooled (mean variance)."""
    dt = standing.dt
    s0 = int(round(skip / dt))
    err = (standing.gyro - standing.gyro_true)[s0:]
    white = math.sqrt(np.mean([allan_variance(err[:, i], dt, dt) for i in range(2)]))
    if 2 * random_walk_tau < len(err) * dt:
        avar = np.mean([allan_variance(err[:, i], dt, random_walk_tau) for i in range(2)])
        rw = math.sqrt(max(0.0, 3.0 * (avar - white ** 2 * dt / random_walk_tau) / random_walk_tau))
    else:
        rw = math.nan
    acc_r, acc_p, q_r, q_p = [], [], [], []
    for rec in moving:
        s = int(round(skip / rec.dt))
        roll_a, pitch_a = accelerometer_tilt(rec.accel)
        acc_r.append(white_equivalent_std((roll_a - rec.roll)[s:], rec.dt, window) ** 2)
        acc_p.append(white_equivalent_std((pitch_a - rec.pitch)[s:], rec.dt, window) ** 2)
        rr, rp = pendulum_residual(rec, torso_height, cop_highpass_time)
        q_r.append(float(np.var(rr[s:])))
        q_p.append(float(np.var(rp[s:])))
    return DerivedImuNoise(white, rw, *(math.sqrt(float(np.mean(v))) for v in (acc_r, acc_p, q_r, q_p)))


def steady_state_gain(accel_std: float, gyro_std: float, disturbance_std: float, dt: float,
                      torso_height: float = 0.33, iterations: int = 100000) -> np.ndarray:
    """The 2x2 Kalman gain K (rows: angle, rate; columns: accelerometer angle, gyro) the
    pendulum filter settles to with the pivot under the ankle (f = 0): the discrete Riccati
    recursion iterated to its fixed point."""
    k_pend = GRAVITY / torso_height
    F = np.array([[1.0 + k_pend * dt * dt / 2.0, dt], [k_pend * dt, 1.0]])
    q = disturbance_std ** 2
    Q = q * np.array([[dt ** 4 / 4.0, dt ** 3 / 2.0], [dt ** 3 / 2.0, dt * dt]])
    R = np.diag([accel_std ** 2, gyro_std ** 2])
    P = np.eye(2)
    K = np.zeros((2, 2))
    for _ in range(iterations):
        P = F @ P @ F.T + Q
        K_new = P @ np.linalg.inv(P + R)
        P = (np.eye(2) - K_new) @ P
        if np.allclose(K_new, K, rtol=1e-12, atol=1e-15):
            return K_new
        K = K_new
    raise ArithmeticError(f"steady_state_gain: no fixed point in {iterations} iterations")
