"""Noise on a robot's hardware readings (the world's true SensorFrame in, a Nao's out):
IMU noise, gyro bias with its slow drift (seed 3.3 found the offset drifting, most likely
with temperature), accelerometer bias, FSR noise and faulty FSRs, encoder noise. Every
robot has its own numpy Generator seeded from the match seed; level "perfect" passes
readings through untouched."""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from match.world.ids import RobotId
from robots.interface import SensorFrame
from robots.sensing.fsr_faults import FSR_NAMES

FSR_FAULT_KINDS = ("dead", "stuck", "noisy")


class SensorNoiseConfigError(ValueError):
    """A sensor noise field with a bad value: names the field, the value and what is allowed."""


@dataclass(frozen=True)
class SensorNoiseConfig:
    level: str = "simulated"             # or "perfect"
    gyro_std: float = 0.01               # rad/s per reading
    gyro_bias_std: float = 0.02          # rad/s, initial offset per axis
    gyro_drift_std: float = 0.01         # rad/s, size of the slow (thermal) offset change
    gyro_drift_time: float = 120.0       # s, time constant of that change
    gyro_random_walk: float = 2e-4       # rad/s per sqrt(s)
    accel_std: float = 0.05              # m/s^2
    accel_bias_std: float = 0.02         # m/s^2, left after the team calibrated the offset (seed 3.3)
    fsr_std: float = 0.1                 # N
    fsr_noisy_std: float = 6.0           # N, a "noisy" faulty FSR
    encoder_std: float = 0.0005          # rad (the Nao's magnetic encoders: 12 bit)
    faulty_fsrs: Mapping[str, Mapping[str, str]] = field(default_factory=dict)
    # robot key ("0/1") -> {FSR name -> "dead" | "stuck" | "noisy"}

    def __post_init__(self) -> None:
        if self.level not in ("simulated", "perfect"):
            raise SensorNoiseConfigError(f"sensor noise level: {self.level!r}; allowed: simulated, perfect")
        for robot, faults in self.faulty_fsrs.items():
            for name, kind in faults.items():
                if name not in FSR_NAMES:
                    raise SensorNoiseConfigError(
                        f"faulty_fsrs[{robot!r}]: FSR {name!r}; allowed: {', '.join(FSR_NAMES)}")
                if kind not in FSR_FAULT_KINDS:
                    raise SensorNoiseConfigError(
                        f"faulty_fsrs[{robot!r}][{name!r}]: {kind!r}; allowed: {', '.join(FSR_FAULT_KINDS)}")


class SensorNoise:
    """One robot's sensor imperfections; `apply` once per tick, in tick order.

    The arithmetic is on Python floats (3- to 25-element vectors: numpy's per-call cost
    would be most of the time), element by element in the order the vector form reads:
    reading + offset + std * z."""

    def __init__(self, rid: RobotId, seed: int, config: SensorNoiseConfig = SensorNoiseConfig()) -> None:
        self.config = config
        self.rng = np.random.default_rng([seed, 7002, rid.team, rid.number])
        c = config
        self._bias0 = self.rng.normal(0, c.gyro_bias_std, 3).tolist()
        self._drift_target = self.rng.normal(0, c.gyro_drift_std, 3).tolist()
        self._drift = [0.0, 0.0, 0.0]
        self._walk = [0.0, 0.0, 0.0]
        self.accel_bias = self.rng.normal(0, c.accel_bias_std, 3)
        self._accel_bias = self.accel_bias.tolist()
        self.faults = dict(config.faulty_fsrs.get(rid.key, {}))
        self._stuck_value: dict[str, float] = {}
        self._last_time: float | None = None

    def apply(self, frame: SensorFrame) -> SensorFrame:
        c = self.config
        if c.level == "perfect":
            return frame
        dt = 0.0 if self._last_time is None else max(0.0, frame.sim_time - self._last_time)
        self._last_time = frame.sim_time
        r = self.rng
        n = len(frame.joint_position)
        # one draw for every noise of the tick (a generator call costs more than its numbers)
        z = r.standard_normal(17 + n).tolist()
        drift, walk = self._drift, self._walk
        if dt > 0.0:
            # The offset creeps towards a drawn target (a warming motor board) and random-walks.
            k = 1.0 - math.exp(-dt / c.gyro_drift_time)
            step = c.gyro_random_walk * math.sqrt(dt)
            for i, target in enumerate(self._drift_target):
                drift[i] += k * (target - drift[i])
                walk[i] += step * z[14 + i]
        bias0, acc_bias = self._bias0, self._accel_bias
        gs, acs, fs = c.gyro_std, c.accel_std, c.fsr_std
        gx, gy, gz = frame.gyro
        gyro = (gx + (bias0[0] + drift[0] + walk[0]) + gs * z[0],
                gy + (bias0[1] + drift[1] + walk[1]) + gs * z[1],
                gz + (bias0[2] + drift[2] + walk[2]) + gs * z[2])
        ax, ay, az = frame.accelerometer
        acc = (ax + acc_bias[0] + acs * z[3], ay + acc_bias[1] + acs * z[4], az + acc_bias[2] + acs * z[5])
        fsr = [float(v) + fs * zi for v, zi in zip(frame.fsr_left + frame.fsr_right, z[6:14])]
        if self.faults:
            self._faulty(fsr)
        es = c.encoder_std
        q = [float(v) + es * zi for v, zi in zip(frame.joint_position, z[17:])]
        return SensorFrame(
            tick=frame.tick, sim_time=frame.sim_time, joint_position=q,
            joint_stiffness=frame.joint_stiffness, gyro=gyro,
            accelerometer=acc, fsr_left=tuple(fsr[:4]),
            fsr_right=tuple(fsr[4:]), camera_pose_valid=frame.camera_pose_valid,
            head_angles=frame.head_angles, percepts=frame.percepts)

    def _faulty(self, fsr: list[float]) -> None:
        """The faulty FSRs' readings (a noisy one draws from the generator, in FSR order)."""
        for i, name in enumerate(FSR_NAMES):
            kind = self.faults.get(name)
            if kind == "dead":
                fsr[i] = 0.0
            elif kind == "stuck":
                fsr[i] = self._stuck_value.setdefault(name, fsr[i])
            elif kind == "noisy":
                fsr[i] += self.rng.normal(0, self.config.fsr_noisy_std)

    @property
    def gyro_bias(self) -> np.ndarray:
        """The gyro offset now (truth for the bench: what the calibration should find)."""
        return np.array(self._bias0) + np.array(self._drift) + np.array(self._walk)
