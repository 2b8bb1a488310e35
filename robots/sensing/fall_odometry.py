"""Fall odometry: how far a fall and the get-up after it turned and moved the robot, from
the gyro (issue 18, docs/sensing.md "Fall odometry").

    FallOdometry(params).step(gyro, gyro_offset, roll, pitch, fallen, dt, odometry_dtheta)
        -> FallMotion | None

The walk's odometry says nothing while the robot falls, lies and gets up, and the
localisation used to treat a fall as an unknown turn of zero mean. But the get-ups turn the
robot: pushed over forward and up again on the bench, it stood a median 94 deg to the right
of where it had faced and 0.72 m away (match/bench/fall_odometry.py); after front get-ups in
the loss sweep's matches the belief was 60-100 deg off in 7 of 13, and still 2.6-4.9 m off
8 s later in 4.

The gyro measures the whole turn. While the torso is nearly upright (`anchor_tilt`) the core
only keeps the last roll and pitch. Once it tilts further, it integrates the torso's
orientation from the gyro (body rates, torso frame), starting from that roll and pitch and a
heading of zero. When the body state reports the robot upright again after a fall, it
returns the heading change (the torso x axis on the ground) and, for the translation, the
head's direction on the ground at the first lying tick (`lying_tilt`) with the side it lay
on. The shift of the feet from before the fall to standing, in that lying frame, is a
constant of the get-up, measured on the bench (`shift_front`, `shift_back`), as the seed's
5.7.2 adds a constant angle after a dive. A get-up that sits up and then leans over its
feet ends two such spans; the second, with no lying tick in it, turns but does not shift.
A tilt that comes back without a fall (a stumble) returns nothing: the walk's odometry
covers it. A turn the motion's own odometry reported inside the span (the seed's constant
after a side dive, 5.7.2: robots/motion/engine.py DIVE_HEADING_CHANGE) is taken off the
gyro's, so it is not counted twice. A robot the referee lifts off while it lies turns
without the gyro seeing it: its span ends with a meaningless turn when it is set down
upright, and the penalty return resets the localisation after it (Localisation.
penalty_return). Pure: stepped with explicit time, no I/O.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robots.sensing.orientation import rpy_to_matrix


@dataclass(frozen=True)
class FallOdometryParams:
    anchor_tilt: float = math.radians(15.0)   # rad: below it the torso is upright, its heading the walk's
    lying_tilt: float = math.radians(70.0)    # rad: beyond it the robot lies (its lying frame)
    # the feet midpoint's shift from before the fall to standing, (along the head's direction
    # at the first lying tick, to its left) m, per side first lain on: measured on the bench
    # (match/bench/fall_odometry.py)
    shift_front: tuple[float, float] = (0.55, -0.50)
    shift_back: tuple[float, float] = (0.12, 0.0)


@dataclass(frozen=True)
class FallMotion:
    """What one fall and get-up did, in the robot frame it stood in before the fall."""
    dtheta: float                      # rad, heading change (left positive)
    shift: tuple[float, float]         # m, (forward, left) of the feet midpoint
    side: str | None                   # "front" / "back": the side it first lay on; None: it did not lie


def _skew_exp(w: np.ndarray, dt: float) -> np.ndarray:
    """The rotation of body rates `w` (rad/s) held for dt (Rodrigues)."""
    v = w * dt
    a = float(np.linalg.norm(v))
    if a < 1e-12:
        return np.eye(3)
    k = v / a
    kx = np.array(((0.0, -k[2], k[1]), (k[2], 0.0, -k[0]), (-k[1], k[0], 0.0)))
    return np.eye(3) + math.sin(a) * kx + (1.0 - math.cos(a)) * (kx @ kx)


class FallOdometry:
    def __init__(self, params: FallOdometryParams = FallOdometryParams()) -> None:
        self.params = params
        self._anchor = (0.0, 0.0)          # roll, pitch at the last upright tick
        self._rot: np.ndarray | None = None  # torso -> level frame since the anchor; None while upright
        self._fell = False
        self._lying: tuple[float, str] | None = None   # head direction (rad), side at the first lying tick
        self._odometry_turn = 0.0          # rad the motion's odometry turned inside the span

    @property
    def lying(self) -> tuple[float, str] | None:
        """The span's first lying tick so far: the head's direction on the ground (rad, the
        frame before the fall) and the side; None before it (or while upright)."""
        return self._lying

    def step(self, gyro, gyro_offset, roll: float, pitch: float, fallen: bool, dt: float,
             odometry_dtheta: float = 0.0) -> FallMotion | None:
        """One tick: the gyro (rad/s, torso frame) and the calibration's offset (subtracted
        only while a span is integrated: an upright tick costs one comparison), the body
        state's roll, pitch and fallen flag, and the turn (rad) the motion's odometry gave
        this tick. Returns the fall's motion on the tick it ends, else None."""
        p = self.params
        if self._rot is None:
            if max(abs(roll), abs(pitch)) < p.anchor_tilt and not fallen:
                self._anchor = (roll, pitch)
                return None
            self._rot = rpy_to_matrix(self._anchor[0], self._anchor[1], 0.0)
            self._fell, self._lying, self._odometry_turn = False, None, 0.0
        self._odometry_turn += odometry_dtheta
        r = self._rot = self._rot @ _skew_exp(np.subtract(gyro, gyro_offset, dtype=float), dt)
        up = r[2]                              # the level frame's z in the torso frame: row 2
        tilt = math.acos(max(-1.0, min(1.0, float(up[2]))))
        if fallen:
            self._fell = True
        if tilt > p.lying_tilt and self._lying is None:
            side = "front" if up[0] < 0.0 else "back"     # the chest (torso x) points down: front
            self._lying = (math.atan2(float(r[1, 2]), float(r[0, 2])), side)
        if fallen or max(abs(roll), abs(pitch)) >= p.anchor_tilt:
            if not (self._fell and not fallen):
                return None
        self._rot = None
        if not self._fell:
            return None                        # a stumble: the walk's odometry has it
        self._anchor = (roll, pitch)
        dtheta = math.remainder(math.atan2(float(r[1, 0]), float(r[0, 0])) - self._odometry_turn, 2 * math.pi)
        if self._lying is None:
            return FallMotion(dtheta, (0.0, 0.0), None)
        head, side = self._lying
        f, l = p.shift_front if side == "front" else p.shift_back
        c, s = math.cos(head), math.sin(head)
        return FallMotion(dtheta, (c * f - s * l, s * f + c * l), side)
