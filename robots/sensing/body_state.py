"""BodyState: what the robot knows about its own body each tick (docs/architecture.md, the robot pipeline step 1):
torso roll, pitch and rates (gyro calibrated, fixed complementary filter; the seed's
Kalman filter alongside), fallen and to which side, support foot, centre of pressure
from the FSRs (faulty ones excluded)."""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import msgspec
import numpy as np

from robots.interface import SensorFrame
from robots.nao import kinematics
from robots.sensing.fsr_faults import FSR_NAMES, FsrFaultDetector, FsrFaultParams
from robots.sensing.gyro_calibration import GyroCalibrationParams, GyroCalibrator
from robots.sensing.imu_complementary import ComplementaryFilter, ComplementaryParams
from robots.sensing.imu_kalman import KalmanImuParams, PendulumKalman
from robots.sensing.projection import robot_to_torso, torso_to_sole

FALL_SIDES = ("front", "back", "left", "right")


@dataclass(frozen=True)
class BodyStateParams:
    fallen_angle: float = math.radians(50.0)    # torso tilt beyond this is fallen
    upright_angle: float = math.radians(30.0)   # and back below this is upright again (hysteresis)
    foot_contact_force: float = 5.0             # N total on a foot: it is on the ground
    single_support_ratio: float = 0.75          # one foot carries this share: it is the support foot
    # Which filter gives roll/pitch: measured (match/bench/robot_sensing.py, docs/sensing.md) the
    # fixed pendulum Kalman filter beats the complementary one while walking (the gait's
    # sideways sway acceleration leaks through alpha = 0.02); beyond kalman_max_tilt
    # (falls) the linearised pendulum is wrong and the complementary filter takes over.
    # The Kalman filter's measured noise values give it a slow accelerometer blend
    # (time constant 6-14 s): where it leaves the complementary filter by more than
    # kalman_max_disagreement, or beyond kalman_max_tilt, it is restarted from the
    # complementary filter's state (after a fall its linearised model had diverged).
    primary: str = "kalman"
    kalman_max_tilt: float = math.radians(30.0)
    kalman_max_disagreement: float = 0.2        # rad; walking and pushed they differ by <= 0.08 (bench --trace)
    complementary: ComplementaryParams = field(default_factory=ComplementaryParams)
    kalman: KalmanImuParams = field(default_factory=KalmanImuParams)
    gyro: GyroCalibrationParams = field(default_factory=GyroCalibrationParams)
    fsr: FsrFaultParams = field(default_factory=FsrFaultParams)


# A frozen Struct, not a frozen dataclass: made every tick, and built
# several times faster (no object.__setattr__ per field).
class BodyState(msgspec.Struct, frozen=True):
    roll: float                 # rad, torso (BodyStateParams.primary, see there)
    pitch: float
    roll_rate: float            # rad/s
    pitch_rate: float
    yaw_rate: float             # rad/s, calibrated gyro z
    complementary_roll: float   # the fixed complementary filter, always
    complementary_pitch: float
    fallen: bool
    fall_side: str | None       # "front", "back", "left", "right" while fallen
    support_foot: str           # "left", "right", "both", "none"
    # The centre of pressure (property cop_rel) needs both legs' kinematics, and nothing in
    # the per-tick pipeline reads it: it is computed on first read, from this tick's values
    # (cop_source keeps what it computed).
    cop_source: Callable[[], tuple[float, float] | None]
    gyro_offset: tuple[float, float, float]
    faulty_fsrs: tuple[str, ...]

    @property
    def cop_rel(self) -> tuple[float, float] | None:
        """Robot frame, m; None without ground contact."""
        return self.cop_source()


def _fsr_positions(side: str) -> list[np.ndarray]:
    prefix = "L" if side == "left" else "R"
    return [np.array([*kinematics.FSR_POSITIONS[f"{prefix}Fsr{c}"], kinematics.FSR_Z])
            for c in ("FL", "FR", "RL", "RR")]


_FSR_POS = {"left": _fsr_positions("left"), "right": _fsr_positions("right")}
_FSR_XYZ = {side: [tuple(float(v) for v in p) for p in pos] for side, pos in _FSR_POS.items()}
# (4, 4): column i is FSR i in homogeneous ankle-frame coordinates
_FSR_HOMOGENEOUS = {side: np.array([[*p, 1.0] for p in pos]).T for side, pos in _FSR_POS.items()}
_SOLE_TO_ANKLE = kinematics.transform(None, (0.0, 0.0, kinematics.FOOT_HEIGHT))


def support_cop_offset(fsr: dict[str, list[float]],
                       totals: dict[str, float] | None = None) -> tuple[float, float]:
    """The more loaded foot's centre of pressure relative to its ankle (x forward, y
    left), m: the pendulum pivot offset f of seed 3.4.1. fsr: side -> four forces;
    totals: side -> their sum, if already known."""
    if totals is None:
        totals = {side: sum(v) for side, v in fsr.items()}
    main = "left" if totals["left"] >= totals["right"] else "right"
    if totals[main] <= 0.0:
        return 0.0, 0.0
    (f0, f1, f2, f3), (p0, p1, p2, p3) = fsr[main], _FSR_XYZ[main]
    # sum() of the four products written out (every tick): the same additions in the same
    # order, from sum()'s start 0 (which also keeps the sign of a zero the same)
    x = (0.0 + f0 * p0[0] + f1 * p1[0] + f2 * p2[0] + f3 * p3[0]) / totals[main]
    y = (0.0 + f0 * p0[1] + f1 * p1[1] + f2 * p2[1] + f3 * p3[1]) / totals[main]
    return float(x), float(y)


def _centre_of_pressure(joint_position, roll: float, pitch: float, fsr: dict[str, list[float]],
                        total: float) -> tuple[float, float]:
    """The centre of pressure of both feet, robot frame (torso tilted by roll and pitch)."""
    q = np.asarray(joint_position, dtype=float)
    soles = {side: torso_to_sole(q, side) for side in ("left", "right")}
    to_torso = robot_to_torso(q, roll, pitch, lambda _q, side: soles[side])
    acc = np.zeros(3)
    for side in ("left", "right"):
        ankle = soles[side] @ _SOLE_TO_ANKLE   # FSRs are in the ankle frame
        # sum of force x FSR position, all four at once (an unloaded FSR weighs 0)
        acc += (to_torso @ ankle @ (_FSR_HOMOGENEOUS[side] @ np.array(fsr[side])))[:3]
    c = acc / total
    return (float(c[0]), float(c[1]))


class BodyStateEstimator:
    def __init__(self, params: BodyStateParams = BodyStateParams()) -> None:
        if params.primary not in ("kalman", "complementary"):
            raise ValueError(f"BodyStateParams.primary: {params.primary!r}; allowed: kalman, complementary")
        self.params = params
        self.gyro_calibration = GyroCalibrator(params.gyro)
        self.complementary = ComplementaryFilter(params.complementary)
        self.kalman = PendulumKalman(params.kalman)
        self.fsr_faults = FsrFaultDetector(params.fsr)
        self._fallen = False
        self._tilt: tuple[float, float] | None = None   # last tick's roll, pitch (gyro calibration)

    def step(self, sensor: SensorFrame, dt: float,
             velocity_body: tuple[float, float, float] | None = None) -> BodyState:
        p = self.params
        faulty = self.fsr_faults.step(sensor.fsr_left, sensor.fsr_right)
        any_faulty = any(faulty)
        if any_faulty:
            fsr = {"left": [0.0 if faulty[i] else max(0.0, sensor.fsr_left[i]) for i in range(4)],
                   "right": [0.0 if faulty[4 + i] else max(0.0, sensor.fsr_right[i]) for i in range(4)]}
        else:   # the usual tick (v if v > 0 else 0.0 is max(0.0, v), NaN and -0.0 included)
            fsr = {"left": [v if v > 0.0 else 0.0 for v in sensor.fsr_left],
                   "right": [v if v > 0.0 else 0.0 for v in sensor.fsr_right]}
        cal = self.gyro_calibration.step(sensor.gyro, sensor.accelerometer,
                                         fsr["left"], fsr["right"], dt, self._tilt)
        tilt = self.complementary.step(cal.calibrated_gyro, sensor.accelerometer, dt, velocity_body)
        totals = {"left": sum(fsr["left"]), "right": sum(fsr["right"])}
        total = totals["left"] + totals["right"]
        if total < p.foot_contact_force:
            support = "none"
        elif totals["left"] >= p.single_support_ratio * total:
            support = "left"
        elif totals["right"] >= p.single_support_ratio * total:
            support = "right"
        else:
            support = "both"
        f = support_cop_offset(fsr, totals)
        k = self.kalman.step(cal.calibrated_gyro, sensor.accelerometer, dt, f)
        tilt_max = max(abs(tilt.roll), abs(tilt.pitch))
        kalman_ok = (tilt_max < p.kalman_max_tilt and abs(k.roll - tilt.roll) < p.kalman_max_disagreement
                     and abs(k.pitch - tilt.pitch) < p.kalman_max_disagreement)
        if not kalman_ok:
            self.kalman.reset(tilt.roll, tilt.pitch, tilt.roll_rate, tilt.pitch_rate)
        if p.primary == "kalman" and kalman_ok:
            roll, pitch, roll_rate, pitch_rate = k.roll, k.pitch, k.roll_rate, k.pitch_rate
        else:
            roll, pitch, roll_rate, pitch_rate = tilt.roll, tilt.pitch, tilt.roll_rate, tilt.pitch_rate
        contact = total >= p.foot_contact_force
        # the CoP's torso tilt: the Kalman filter's while it is in its range
        joint_position, cop_roll, cop_pitch = (sensor.joint_position, *((k.roll, k.pitch) if kalman_ok
                                                                         else (tilt.roll, tilt.pitch)))
        computed: list = []   # cop_rel's value, once computed

        def cop_rel() -> tuple[float, float] | None:
            if not computed:
                computed.append(_centre_of_pressure(joint_position, cop_roll, cop_pitch, fsr, total)
                                if contact else None)
            return computed[0]
        self._tilt = (roll, pitch)
        if self._fallen:
            self._fallen = tilt_max > p.upright_angle
        else:
            self._fallen = tilt_max > p.fallen_angle
        side = None
        if self._fallen:
            if abs(tilt.pitch) >= abs(tilt.roll):
                side = "front" if tilt.pitch > 0 else "back"
            else:
                side = "right" if tilt.roll > 0 else "left"
        return BodyState(roll, pitch, roll_rate, pitch_rate,
                         cal.calibrated_gyro[2], tilt.roll, tilt.pitch, self._fallen, side, support,
                         cop_rel, cal.offset,
                         tuple(n for n, bad in zip(FSR_NAMES, faulty) if bad) if any_faulty else ())
