"""Gyro offset calibration (seed 3.3).

The gyro offset drifts (the seed blamed temperature). When the torso is believed still,
the raw gyro reading is the offset. Belief of stillness, as in the seed: at least one foot
on the ground (FSRs) and the torso lean's backward difference (eq. 3.1) close to 0. Still
readings update a sample average, which a one-dimensional Kalman filter per axis smooths
into the current offset O_t. The lean is low-passed before differencing: the raw
accelerometer tilt at 100 Hz is too noisy for a backward difference.
The yaw axis has no lean to difference; it is updated only while both feet carry load
(standing), since a robot turning on one foot is not still about z.

While walking (issue 7) there is no still moment, but the gait is periodic: over a whole
gait cycle the torso returns to the same roll and pitch, so the true Euler rates average
to the change of the mean lean, which the accelerometer sees. Per cycle (support foot
changing to the left foot and back, from the FSRs) the mean of D = (integrated raw gyro,
as Euler rates) - (accelerometer tilt) is taken; the cycle mean removes the gait's sway,
which dominates the accelerometer tilt (0.2 rad), and the slope of D over a few cycles is
the x and y offset. Those slopes update the same 1-D Kalman filters. The yaw offset has no
reference while walking (the accelerometer does not see yaw) and is held.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import msgspec
import numpy as np

from robots.sensing.orientation import body_rates_to_euler_rates, tilt_from_gravity


@dataclass(frozen=True)
class GyroCalibrationParams:
    """The seed (3.3) gives the method, no numbers. Where each value comes from: "measured"
    = `python -m match.bench robot_sensing --json --parts gyro,derivation` (the simulated IMU:
    physics + the world's sensor-noise model, match/world/sensor_noise.py), docs/sensing.md."""
    # FSR noise is 0.1 N (world); a standing foot carries ~25 N, a swing foot < 1 N.
    foot_contact_force: float = 5.0     # N, a foot with this total load is on the ground
    # Measured (bench "still_detector"): standing, the lean rate below has median 0.012
    # rad/s, 99th percentile 0.032, maximum 0.047 (the accelerometer's 0.05 m/s^2 noise
    # through the 0.05 s low-pass and the 0.2 s difference); walking, its median is 2.2
    # rad/s (the sway) and it is below 0.05 on 0.02 % of the ticks. 0.05 passes every
    # standing tick and stops all but 1 in 5000 walking ones.
    still_rate: float = 0.05            # rad/s, |backward-difference lean rate| below this is still
    lean_filter_time: float = 0.05      # s, low-pass of the accelerometer lean before differencing
    difference_ticks: int = 20          # backward difference over this many ticks (eq. 3.1 at lag n)
    still_ticks: int = 10               # consecutive still ticks before samples are used
    average_window: int = 100           # samples in the running average (1 s at 100 Hz)
    # The 1-D Kalman filter's noise, from the noise model measured: the offset's random walk
    # (Allan variance at 10 s: 2e-4 rad/s per sqrt(s), the world's gyro_random_walk) and
    # one reading's white noise (Allan deviation at one tick: 0.010 rad/s).
    offset_drift_std: float = 2e-4      # rad/s per sqrt(s): random walk of the true offset
    sample_std: float = 0.010           # rad/s, gyro noise of one sample
    initial_std: float = 0.1            # rad/s (the world's offsets: 0.02 rad/s std per axis)
    # walking (gait-cycle) estimate of the x/y offset (issue 7; tuned on the bench's walks)
    walk: bool = True
    cycle_min: float = 0.25             # s, shorter or longer "cycles" are not a walk
    cycle_max: float = 2.0
    support_hysteresis: float = 0.2     # left-foot load share 0.5 +- this switches support
    walk_span_cycles: int = 4           # slope of D over this many cycles
    walk_mean_std: float = 0.004        # rad, error of one cycle's mean of D (gait irregularity)
    walk_drift_std: float = 1e-3        # rad/s per sqrt(s): the offset random walk while walking
    # Turning at yaw rate wz couples the lean into the Euler rates (wz * tilt): a lean
    # error of 0.01 rad is 0.007 rad/s at 0.7 rad/s, more than the drift it would correct.
    walk_max_turn_rate: float = 0.25    # rad/s, mean over the span; faster: the offset is held
    # "scalar" (the 100 Hz default: three scalar 1-D filters) or "filterpy" (the same
    # filters on filterpy's KalmanFilter: the reference the scalar one is tested against)
    backend: str = "scalar"

    def __post_init__(self) -> None:
        if self.walk_span_cycles < 1:
            raise ValueError(f"GyroCalibrationParams.walk_span_cycles: {self.walk_span_cycles!r}; allowed: >= 1")
        if self.backend not in _BACKENDS:
            raise ValueError(f"GyroCalibrationParams.backend: {self.backend!r}; allowed: {', '.join(_BACKENDS)}")
        if not 0.0 < self.cycle_min < self.cycle_max:
            raise ValueError(f"GyroCalibrationParams.cycle_min, cycle_max: {self.cycle_min!r}, {self.cycle_max!r}; "
                             "allowed: 0 < cycle_min < cycle_max")


class _ScalarOffsets:
    """Three 1-D Kalman filters (state: the offset, F = H = 1) in plain floats."""

    def __init__(self, initial_std: float) -> None:
        self.x = [0.0, 0.0, 0.0]
        self.p = [initial_std ** 2] * 3

    def predict(self, q0: float, q1: float, q2: float) -> None:
        v = self.p
        self.p = [v[0] + q0, v[1] + q1, v[2] + q2]

    def update(self, i: int, z: float, r: float) -> None:
        gain = self.p[i] / (self.p[i] + r)
        self.x[i] += gain * (z - self.x[i])
        self.p[i] *= (1.0 - gain)


class _FilterpyOffsets:
    """The same three filters on filterpy's KalmanFilter (Joseph-form update)."""

    def __init__(self, initial_std: float) -> None:
        from filterpy.kalman import KalmanFilter   # 0.6 s import: only when asked for
        self.kf = []
        for _ in range(3):
            kf = KalmanFilter(dim_x=1, dim_z=1)
            kf.x = np.zeros((1, 1))
            kf.P = np.eye(1) * initial_std ** 2
            kf.F = np.eye(1)
            kf.H = np.eye(1)
            self.kf.append(kf)

    @property
    def x(self) -> list[float]:
        return [float(kf.x[0, 0]) for kf in self.kf]

    @property
    def p(self) -> list[float]:
        return [float(kf.P[0, 0]) for kf in self.kf]

    def predict(self, q0: float, q1: float, q2: float) -> None:
        for kf, q in zip(self.kf, (q0, q1, q2)):
            kf.predict(Q=np.array([[q]]))

    def update(self, i: int, z: float, r: float) -> None:
        self.kf[i].update(np.array([[z]]), R=np.array([[r]]))


_BACKENDS = {"scalar": _ScalarOffsets, "filterpy": _FilterpyOffsets}


# A frozen Struct, not a frozen dataclass: made every tick, and built
# several times faster (no object.__setattr__ per field).
class GyroCalibration(msgspec.Struct, frozen=True):
    offset: tuple[float, float, float]   # rad/s, subtract from the raw gyro
    offset_std: tuple[float, float, float]
    still: bool
    calibrated_gyro: tuple[float, float, float]


class GyroCalibrator:
    def __init__(self, params: GyroCalibrationParams = GyroCalibrationParams()) -> None:
        self.params = params
        self._lean: tuple[float, float] | None = None
        self._history: deque = deque(maxlen=params.difference_ticks + 1)
        self._still_count = 0
        self._samples = [deque(maxlen=params.average_window) for _ in range(3)]
        # 1-D Kalman state and variance per axis (scalars: this runs every tick)
        self._kf = _BACKENDS[params.backend](params.initial_std)
        self._walk = _GaitCycleOffset(params)
        self._dt_cache = (None,)   # _dt_terms(dt) of the last step: dt rarely changes

    def _dt_terms(self, dt: float) -> tuple[float, float, float, float]:
        """(dt, the lean low-pass gain, the offset's random-walk variance over dt and the
        walking estimate's extra variance): what depends on dt alone."""
        if self._dt_cache[0] != dt:
            p = self.params
            self._dt_cache = (dt, 1.0 - math.exp(-dt / p.lean_filter_time), p.offset_drift_std ** 2 * dt,
                              (p.walk_drift_std ** 2 - p.offset_drift_std ** 2) * dt)
        return self._dt_cache

    def step(self, gyro, accelerometer, fsr_left, fsr_right, dt: float,
             tilt: tuple[float, float] | None = None) -> GyroCalibration:
        """tilt: the body's current roll and pitch estimate (for the walking estimate's
        body-to-Euler rate transform; the accelerometer's smoothed lean without it)."""
        p = self.params
        if dt <= 0.0:
            raise ValueError(f"dt: {dt!r}; allowed: > 0")
        g = (float(gyro[0]), float(gyro[1]), float(gyro[2]))
        roll, pitch = tilt_from_gravity(accelerometer)
        _, k, drift, extra = self._dt_terms(dt)
        if self._lean is None:
            self._lean = (roll, pitch)
        else:
            self._lean = (self._lean[0] + k * (roll - self._lean[0]),
                          self._lean[1] + k * (pitch - self._lean[1]))
        self._history.append(self._lean)
        if len(self._history) == self._history.maxlen:
            lag = (len(self._history) - 1) * dt
            old = self._history[0]
            rate = ((self._lean[0] - old[0]) / lag, (self._lean[1] - old[1]) / lag)  # eq. 3.1
        else:
            rate = (math.inf, math.inf)
        load_left, load_right = sum(fsr_left), sum(fsr_right)
        left_on = load_left > p.foot_contact_force
        right_on = load_right > p.foot_contact_force
        still_now = (left_on or right_on) and abs(rate[0]) < p.still_rate and abs(rate[1]) < p.still_rate
        self._still_count = self._still_count + 1 if still_now else 0
        still = self._still_count >= p.still_ticks
        # Random walk of the true offset between ticks (while walking, faster for x/y).
        kf = self._kf
        if still or not p.walk:
            kf.predict(drift, drift, drift)
        else:
            kf.predict(drift + extra, drift + extra, drift)
        if still:
            axes = (0, 1, 2) if (left_on and right_on) else (0, 1)
            for i in axes:
                self._samples[i].append(float(g[i]))
                n = len(self._samples[i])
                avg = sum(self._samples[i]) / n
                r = p.sample_std ** 2 / n + p.offset_drift_std ** 2 * n * dt / 2.0
                kf.update(i, avg, r)
            self._walk.reset()
        elif p.walk:
            slope = self._walk.step(g, roll, pitch, tilt or self._lean, float(kf.x[2]),
                                    load_left, load_right, dt)
            if slope is not None:
                (b_roll, b_pitch), r = slope
                kf.update(0, b_roll, r)
                kf.update(1, b_pitch, r)
        x = kf.x
        v = kf.p
        return GyroCalibration((x[0], x[1], x[2]), (math.sqrt(v[0]), math.sqrt(v[1]), math.sqrt(v[2])), still,
                               (g[0] - x[0], g[1] - x[1], g[2] - x[2]))


class _GaitCycleOffset:
    """The walking estimate: per gait cycle the mean of D = integral of the raw gyro's
    Euler roll/pitch rates - accelerometer roll/pitch; the slope of D across cycles is the
    x/y offset (small tilts: Euler roll/pitch rate offsets = body x/y offsets)."""

    def __init__(self, params: GyroCalibrationParams) -> None:
        self.params = params
        self._means: deque = deque(maxlen=params.walk_span_cycles + 1)
        self.reset()

    def reset(self) -> None:
        self._integral = [0.0, 0.0]
        self._t = 0.0
        self._left = None           # support: True left, False right, None unknown
        self._armed = False         # the right foot has carried the robot since the last boundary
        self._sum = [0.0, 0.0, 0.0, 0, 0.0]   # sum of D roll, D pitch, t; ticks; yaw rate
        self._cycle_start = None
        self._means.clear()

    def step(self, g: np.ndarray, acc_roll: float, acc_pitch: float, tilt, offset_z: float,
             load_left: float, load_right: float, dt: float):
        """One walking tick; returns ((b_roll, b_pitch), variance) at the end of a cycle
        once enough cycles are in, else None."""
        p = self.params
        total = load_left + load_right
        if total < p.foot_contact_force:
            self.reset()                # lifted or fallen: not a gait
            return None
        rr, pr, _ = body_rates_to_euler_rates(tilt[0], tilt[1], (g[0], g[1], g[2] - offset_z))
        self._t += dt
        self._integral[0] += rr * dt
        self._integral[1] += pr * dt
        s = self._sum
        s[0] += self._integral[0] - acc_roll
        s[1] += self._integral[1] - acc_pitch
        s[2] += self._t
        s[3] += 1
        s[4] += g[2] - offset_z
        share = load_left / total
        if share < 0.5 - p.support_hysteresis:
            self._armed = True
        if not (self._armed and share > 0.5 + p.support_hysteresis):
            return None
        # A cycle boundary: the left foot takes the load again.
        self._armed = False
        start, self._cycle_start = self._cycle_start, self._t
        n = s[3]
        mean = (s[0] / n, s[1] / n, s[2] / n, s[4] / n)
        self._sum = [0.0, 0.0, 0.0, 0, 0.0]
        if start is None or not p.cycle_min <= self._t - start <= p.cycle_max:
            self._means.clear()         # the first boundary, or not a steady gait
            return None
        self._means.append(mean)
        if len(self._means) < self._means.maxlen:
            return None
        first, last = self._means[0], self._means[-1]
        span = last[2] - first[2]
        if abs(sum(m[3] for m in self._means) / len(self._means)) > p.walk_max_turn_rate:
            return None
        # Consecutive slopes share most of their cycles: each counts as one cycle's worth.
        r = 2.0 * p.walk_mean_std ** 2 / (span * span) * (len(self._means) - 1)
        return ((last[0] - first[0]) / span, (last[1] - first[1]) / span), r
