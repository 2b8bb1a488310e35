"""Synthetic IMU trajectories with known truth, for tests and the bench: a torso that
leans, rocks with the gait and walks a circle (the seed's failure case, 3.4.4)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robots.sensing.orientation import GRAVITY, euler_rates_to_body_rates, rpy_to_matrix


@dataclass(frozen=True)
class Trajectory:
    dt: float
    roll: np.ndarray        # truth, rad
    pitch: np.ndarray
    roll_rate: np.ndarray   # Euler-angle rates, rad/s
    pitch_rate: np.ndarray
    gyro: np.ndarray        # (n, 3) measured (noise + bias)
    accel: np.ndarray       # (n, 3) measured specific force
    velocity_body: np.ndarray  # (n, 3) true torso velocity in the torso frame
    fsr_left: np.ndarray    # (n, 4)
    fsr_right: np.ndarray


def circle_walk(duration: float = 20.0, dt: float = 0.01, speed: float = 0.15,
                turn_rate: float = 0.8, lean_pitch: float = 0.10, rock_roll: float = 0.04,
                rock_pitch: float = 0.02, step_frequency: float = 2.0,
                gyro_std: float = 0.01, accel_std: float = 0.1,
                gyro_bias: tuple[float, float, float] = (0.0, 0.0, 0.0),
                rng: np.random.Generator | None = None) -> Trajectory:
    """Walk at `speed` along a circle at `turn_rate` (turn_rate 0: straight; speed 0:
    on the spot), torso leaning forward by lean_pitch and rocking with the gait."""
    rng = rng if rng is not None else np.random.default_rng(0)
    n = int(round(duration / dt))
    t = np.arange(n) * dt
    w_gait = 2.0 * math.pi * step_frequency / 2.0  # one rock period per two steps
    roll = rock_roll * np.sin(w_gait * t)
    roll_rate = rock_roll * w_gait * np.cos(w_gait * t)
    pitch = lean_pitch + rock_pitch * np.sin(2 * w_gait * t)
    pitch_rate = rock_pitch * 2 * w_gait * np.cos(2 * w_gait * t)
    yaw = turn_rate * t
    gyro = np.zeros((n, 3))
    accel = np.zeros((n, 3))
    vel_b = np.zeros((n, 3))
    for i in range(n):
        r = rpy_to_matrix(roll[i], pitch[i], yaw[i])
        gyro[i] = euler_rates_to_body_rates(roll[i], pitch[i], (roll_rate[i], pitch_rate[i], turn_rate))
        v_world = np.array([speed * math.cos(yaw[i]), speed * math.sin(yaw[i]), 0.0])
        # Acceleration of a point moving on the circle: turn_rate x v (centripetal).
        a_world = np.cross(np.array([0.0, 0.0, turn_rate]), v_world)
        accel[i] = r.T @ (a_world + np.array([0.0, 0.0, GRAVITY]))
        vel_b[i] = r.T @ v_world
    gyro += rng.normal(0.0, gyro_std, gyro.shape) + np.asarray(gyro_bias)
    accel += rng.normal(0.0, accel_std, accel.shape)
    # Alternating support: each foot carries most of the weight half a gait cycle.
    share = 0.5 + 0.45 * np.sin(w_gait * t)
    fsr_l = np.outer(share * 25.0, np.ones(4) * 0.25) * 2.0
    fsr_r = np.outer((1 - share) * 25.0, np.ones(4) * 0.25) * 2.0
    return Trajectory(dt, roll, pitch, roll_rate, pitch_rate, gyro, accel, vel_b, fsr_l, fsr_r)
