"""An omnidirectional walk after the rUNSWift 2010-2012 engine (seed chapter 4).

Open-loop foot trajectories in the hip frame, solved by leg IK each 10 ms tick, with the
seed's 2012 changes layered on: walk parameters that ramp towards the request once per
step, the acceleration hip-pitch bend (4.2), the skewed-sinusoid foot lift L(x) (4.6.2),
coronal rock with filtered lateral-acceleration compliance (4.3), sagittal IMU feedback on
hip pitch (4.6.3), coronal stabilisation that waits for the centre of pressure to move
before switching support (4.6.4, with the stuck release and an FSR health check the seed
lacked), arm swing and arm stiffness control (4.4), and odometry.

Phase: a walk period T (seed: "the time it took to complete a step with both feet") has
two steps of T/2; during the left-support step the right foot swings and vice versa.
Robot frame: x forward, y left; angles in rad; lengths in m.
"""
from __future__ import annotations

import math
import operator
from collections.abc import Sequence
from dataclasses import dataclass, replace

import msgspec

from field.units import DEG, GRAVITY
from robots.motion.leg_ik import legs_ik_tuples
from robots.nao.joints import JOINT_INDEX, JOINTS, NUM_JOINTS
from robots.nao.kinematics import ROBOT_MASS, THIGH_LENGTH, TIBIA_LENGTH
from robots.sensing.fsr_faults import FootLoadCheck


# joint limits as Python floats: the tick clips 25 scalars (numpy's per-call cost is larger)
_LIMITS = tuple((float(j.lower), float(j.upper)) for j in JOINTS)
_LOWER, _UPPER = tuple(lo for lo, _ in _LIMITS), tuple(hi for _, hi in _LIMITS)
LEG_NAMES = ("LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
             "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll")
ARM_NAMES = ("LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw",
             "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw")
_I = JOINT_INDEX


COMMAND_CLAMPS = ("ellipsoid", "diamond")   # WalkParameters.command_clamp


@dataclass(frozen=True)
class WalkParameters:
    # seed 4.6.1, 2012 "Walk": step period 0.5 s, knee bend 20 deg. The period is for both
    # feet (seed 4.3 footnote); knee bend is read as the stance knee angle.
    step_period: float = 0.5            # s, seed 4.6.1: 0.5 s
    knee_bend: float = 20.0 * DEG       # rad, seed 4.6.1: 20 deg
    step_height: float = 0.025          # m, peak of L(x); not in the seed (tuned here: 12 mm scuffed and spun)
    # seed 4.6.4: 26-30 cm/s forward, 13 cm/s sideways, 70 deg/s turn (the 2012 results)
    # command limits above the seed's 2012 results (seed 4.6.4: 26-30 cm/s, 13 cm/s, 70 deg/s)
    # because the feet slip on the carpet: these commands walk at about the seed's figures (bench)
    max_forward: float = 0.35           # m/s -> about 0.27 m/s walked
    max_left: float = 0.15              # m/s -> about 0.13 m/s walked
    max_turn: float = 100.0 * DEG       # rad/s -> about 70 deg/s turned
    # The combined request's limit: "diamond", |f|/F + |l|/L + |t|/T <= 1, or "ellipsoid",
    # (f/F)^2 + (l/L)^2 + (t/T)^2 <= 1, as the rUNSWift walks clamp it (their behaviour
    # adapter's and walk generators' ellipsoidClampWalk onto a walk volume; B-Human's walks
    # likewise). Along one axis the two are the same; the ellipsoid keeps up to 1/sqrt(2) of
    # each limit in a combined step instead of 1/2 (bench: 0.179 m/s diagonally against
    # 0.141, no fall either way), and in six 5v5 check matches the striker approached the
    # ball 27 % faster and shot 33 times against 24, but the robots fell 0.184 times a
    # robot-minute against 0.131, most of the new falls walking slowly while turning with no
    # robot near: the diamond stays the default (docs/motion.md, "The command's limit")
    command_clamp: str = "diamond"
    # Ramp towards the request, per step. Without the bend the 2010-2011 walk needed 2.2 s
    # to full speed (seed 4.2.1); the bend is what lets the 2012 walk ramp faster. The ramp
    # and the bend are switched separately, so that the bend's benefit is measured
    # (match/bench/walk_ablations.py accel: the fast ramp without the bend).
    fast_ramp: bool = True              # the 2012 ramp times below, else ramp_time_slow
    ramp_time_slow: float = 2.2         # s from 0 to full speed, seed 4.2.1: 2.2 s (2010-2011)
    ramp_time_fast_accel: float = 1.0   # s, tuned so the physical figure meets seed 4.2.1: 1.3 s
    ramp_time_fast_decel: float = 0.5   # s, tuned against seed 4.2.1: 0.7 s stop
    acceleration_bend: bool = True      # seed 4.2
    bend_angle: float = 10.0 * DEG      # rad, seed 4.2: DEG2RAD(10)
    bend_interpolation: float = 0.1     # per tick, seed 4.2: toFall += 0.1*(fall - toFall)
    # Coronal rock, seed 4.3: rock = rockMagnitude*sin(t/T*2pi); compliance = -filAccY*scale
    coronal_rock: bool = True
    rock_magnitude: float = 3.5 * DEG   # rad; "an arbitrary value" in the seed, tuned here
    rock_phase: float = 0.0             # rad, lead of the rock over the step phase (tuned)
    rock_compliance: float = 0.004      # rad per m/s^2 of filtered lateral acceleration
    acc_y_filter: float = 0.2           # per tick, first-order filter of accY (seed: getFilAccY)
    # Sagittal IMU feedback on hip pitch, seed 4.6.3:
    #   hipOffset = (-highAng + lowAng)/6 - filAccX + filGyro/400 - DEFAULT_LEAN
    sagittal_feedback: bool = True
    high_ang_keep: float = 0.8          # seed 4.6.3: highAng = 0.8*highAng + 0.2*angleY
    low_ang_keep: float = 0.95          # seed 4.6.3: lowAng = 0.95*lowAng + 0.05*angleY
    lean_gain: float = 1.0 / 6.0        # seed 4.6.3: /6.0
    acc_x_filter: float = 0.04          # seed 4.6.3: filAccX += 0.04*(...)
    acc_x_gain: float = 0.2 * DEG       # rad per m/s^2, seed 4.6.3: DEG2RAD(accX*0.2)
    gyro_gain: float = 0.03             # s; seed 4.6.3: filGyro/400 (0.0025 s with a rad/s gyro), tuned in SI
    gyro_filtered: bool = True          # seed 4.6.3 filGyro: the body state's filtered, calibrated rate
    default_lean: float = 3.0 * DEG     # rad, seed 4.6.3: "a slight default lean forward"
    # Coronal stabilisation, seed 4.6.4 (from 2010): wait in double support until the
    # centre of pressure has moved onto the next support foot.
    cop_wait: bool = True
    cop_switch_fraction: float = 0.45   # fraction of the load on the next support foot
    max_double_support: float = 0.15    # s, the stuck-in-double-support release (seed 4.6.4)
    # Stance
    ankle_x: float = -0.010             # m, ankles behind the hips: CoM over the sole centre
    foot_spread: float = 0.0            # m, extra sideways distance of each foot from its hip
    # Arms, seed 4.4: "alternating swings to counter balance" the gait; shoulders 10 %,
    # elbows 30 % stiffness. Each arm swings against its own leg (the left arm forward with
    # the right foot, as people and earlier rUNSWift walks): positive arm_swing; negative
    # swings each arm with its own leg (match/bench/walk_ablations.py arms: yaw torque).
    arm_swing: float = 1.2              # rad of shoulder pitch per m of the own foot's x
    shoulder_stiffness: float = 0.10    # seed 4.4: 10 %
    elbow_stiffness: float = 0.30       # seed 4.4: 30 %
    arm_collision_error: float = 0.35   # rad, filtered arm joint position error = collision
    arm_collision_filter: float = 0.1   # per tick
    arm_limp_time: float = 1.5          # s the arms stay limp after a detected collision
    leg_stiffness: float = 1.0
    head_stiffness: float = 0.6
    # measured slip at full speed (travelled / the support foot's motion: forward over the
    # motion bench's 22.5 s walk, sideways and turning over 12.5 s each way; docs/motion.md)
    odometry_scale: tuple[float, float, float] = (0.83, 0.87, 0.755)

    def __post_init__(self) -> None:
        if self.command_clamp not in COMMAND_CLAMPS:
            raise ValueError(f"WalkParameters.command_clamp: {self.command_clamp!r} is not allowed; "
                             f"allowed: {', '.join(COMMAND_CLAMPS)}")

    def with_set(self, name: str) -> "WalkParameters":
        return replace(self, **PARAMETER_SETS[name])


# seed 4.6.1: the 2011 fast and conservative modes beside the 2012 walk
PARAMETER_SETS: dict[str, dict] = {
    "walk2012": {},
    "fast2011": {"step_period": 0.38, "knee_bend": 40.0 * DEG},          # seed 4.6.1: 0.38 s, 40 deg
    "conservative2011": {"step_period": 0.5, "knee_bend": 20.0 * DEG},   # seed 4.6.1: 0.5 s, 20 deg
}


def lift_fraction(x: float) -> float:
    """seed 4.6.2: the skewed-sinusoid foot lift L(x), x the fraction of the step, 0..1.
    L(x) = cos((x - pi)*5)/2 + 0.5 for x <= 0.6, cos((x - pi/2.2)*7.6)/2 + 0.5 above."""
    if x <= 0.0 or x >= 1.0:
        return 0.0
    if x <= 0.6:
        v = math.cos((x - math.pi) * 5.0) / 2.0 + 0.5
    else:
        v = math.cos((x - math.pi / 2.2) * 7.6) / 2.0 + 0.5
    return min(1.0, max(0.0, v))


class WalkSensors(msgspec.Struct, frozen=True):
    """What the walk reads each tick (a frozen Struct: made every tick, it builds far faster
    than a frozen dataclass)."""
    gyro: tuple[float, float, float]            # rad/s, torso frame
    accelerometer: tuple[float, float, float]   # m/s^2
    fsr_left: tuple[float, float, float, float]  # N
    fsr_right: tuple[float, float, float, float]
    torso_pitch: float = 0.0                     # rad, forward positive (from the body state)
    torso_roll: float = 0.0
    joint_position: Sequence[float] | None = None     # 25 measured angles


@dataclass
class WalkOutput:
    targets: list[float]                   # 25, official joint order
    stiffness: list[float]                 # 25
    odometry: tuple[float, float, float]   # (dx, dy, dtheta) robot frame, this tick
    standing: bool
    support: str                           # "left", "right" or "double"
    arms_limp: bool


@dataclass
class _Feet:
    # per foot offsets relative to its hip (x forward, y left), yaw of the left foot
    # (the right foot's is its negative: one HipYawPitch motor), lift heights
    xl: float = 0.0
    yl: float = 0.0
    xr: float = 0.0
    yr: float = 0.0
    yaw: float = 0.0

    def copy(self) -> "_Feet":
        return _Feet(self.xl, self.yl, self.xr, self.yr, self.yaw)   # dataclasses.replace is slower


def _max_abs_change(now, last) -> float:
    """max |now[i] - last[i]| (the same max() of the same floats, without a generator)."""
    return max(map(abs, map(operator.sub, now, last)))


class WalkEngine:
    def __init__(self, params: WalkParameters | None = None) -> None:
        self.p = params or WalkParameters()
        self.fsr_health = FootLoadCheck()
        self._stance_z_for: WalkParameters | None = None   # the parameters _stance_z_value is for
        self._stance_z_value = 0.0
        self.reset()

    # ----- state -----
    def reset(self) -> None:
        self.feet = _Feet()
        self.forward = 0.0          # current (ramped) walk parameters, m/s, m/s, rad/s
        self.left = 0.0
        self.turn = 0.0
        self.prev_forward = 0.0
        self.walking = False        # stepping
        self.support = "double"     # "left": right foot swings
        self.t = 0.0                # time in the current step
        self.waiting = 0.0          # time spent waiting for the CoP at the step end
        self._start = _Feet()
        self._target = _Feet()
        self.fall = 0.0             # seed 4.2
        self.to_fall = 0.0
        self.high_ang = 0.0
        self.low_ang = 0.0
        self.fil_acc_x = 0.0
        self.fil_acc_y = 0.0
        self.arm_error = 0.0
        self.arm_limp_left = 0.0
        self._last_targets: list[float] | None = None
        self.steps_taken = 0

    @property
    def half_period(self) -> float:
        return self.p.step_period / 2.0

    def leg_length(self) -> float:
        """Hip to ankle distance with the stance knee bend."""
        k = self.p.knee_bend
        return math.sqrt(THIGH_LENGTH ** 2 + TIBIA_LENGTH ** 2 + 2 * THIGH_LENGTH * TIBIA_LENGTH * math.cos(k))

    # ----- request handling -----
    def _clip_request(self, walk, speed: float) -> tuple[float, float, float]:
        f, l, t = walk
        p = self.p
        f = min(max(f, -0.6 * p.max_forward), p.max_forward) * speed
        l = min(max(l, -p.max_left), p.max_left) * speed
        t = min(max(t, -p.max_turn), p.max_turn) * speed
        # the combined request inside the walk volume (WalkParameters.command_clamp)
        if p.command_clamp == "diamond":
            s = abs(f) / p.max_forward + abs(l) / p.max_left + abs(t) / p.max_turn
        else:
            s = math.sqrt((f / p.max_forward) ** 2 + (l / p.max_left) ** 2 + (t / p.max_turn) ** 2)
        if s > 1.0:
            f, l, t = f / s, l / s, t / s
        return f, l, t

    def _ramp(self, cur: float, want: float, limit: float) -> float:
        p = self.p
        ts = self.half_period
        accelerating = abs(want) > abs(cur) and want * cur >= 0
        if p.fast_ramp:
            ramp_time = p.ramp_time_fast_accel if accelerating else p.ramp_time_fast_decel
        else:
            ramp_time = p.ramp_time_slow
        max_change = limit * ts / ramp_time
        return cur + min(max(want - cur, -max_change), max_change)

    def _begin_step(self, want: tuple[float, float, float]) -> None:
        """New step: ramp the parameters once, choose the swing foot's end pose."""
        p = self.p
        self.prev_forward = self.forward
        self.forward = self._ramp(self.forward, want[0], p.max_forward)
        self.left = self._ramp(self.left, want[1], p.max_left)
        self.turn = self._ramp(self.turn, want[2], p.max_turn)
        # seed 4.2: changePercent = (curForward - prevForward)/limForward; fall = -cP*10deg
        change_percent = (self.forward - self.prev_forward) / p.max_forward
        self.fall = -change_percent * p.bend_angle if p.acceleration_bend else 0.0
        ts = self.half_period
        s = self.forward * ts            # body progress this step
        lat = self.left * ts * 2.0       # sideways: one opening step carries a whole period's travel
        ang = self.turn * ts             # each foot's yaw opening
        f = self.feet
        self._start = f.copy()
        tgt = _Feet()
        swing_left = self.support == "right"
        # forward: swing foot to +s/2, support foot to -s/2 (relative to its hip)
        if swing_left:
            tgt.xl, tgt.xr = s / 2, -s / 2
        else:
            tgt.xr, tgt.xl = s / 2, -s / 2
        # sideways: open with the foot on the side of travel, close with the other
        opening = (self.left > 0) == swing_left and abs(self.left) > 1e-6
        if opening:
            if swing_left:
                tgt.yl, tgt.yr = lat / 2, -lat / 2
            else:
                tgt.yr, tgt.yl = lat / 2, -lat / 2
        # turning: open the yaw with the foot on the side of the turn, close with the other
        if (self.turn > 0) == swing_left and abs(self.turn) > 1e-6:
            tgt.yaw = ang if swing_left else -ang
        self._target = tgt
        self.t = 0.0
        self.waiting = 0.0
        self.steps_taken += 1

    # ----- the tick -----
    def step(self, walk: tuple[float, float, float], speed: float, sensors: WalkSensors, dt: float,
             head: tuple[float, float] = (0.0, 0.0)) -> WalkOutput:
        p = self.p
        want = self._clip_request(walk, speed)
        wants_motion = abs(want[0]) > 1e-4 or abs(want[1]) > 1e-4 or abs(want[2]) > 1e-4
        moving = abs(self.forward) > 1e-4 or abs(self.left) > 1e-4 or abs(self.turn) > 1e-4
        f = self.feet
        feet_home = (abs(f.xl) < 1e-4 and abs(f.xr) < 1e-4 and abs(f.yl) < 1e-4 and abs(f.yr) < 1e-4
                     and abs(f.yaw) < 1e-4)
        self._filter_sensors(sensors)
        ok_l, ok_r = self.fsr_health.step(sensors.fsr_left, sensors.fsr_right, self.walking, dt)
        before = f.copy()
        prev_support = self.support

        if not self.walking:
            if wants_motion:
                self.walking = True
                self.support = "left" if want[1] <= 0 and want[2] <= 0 else "right"
                self._begin_step(want)
        else:
            self.t += dt
            ts = self.half_period
            if self.t >= ts:
                self.t = ts
                if self._ready_to_switch(sensors, ok_l, ok_r, dt):
                    if not wants_motion and not moving and feet_home:
                        self.walking = False
                        self.support = "double"
                        # the step that ramped down to a stop set a bend for its change;
                        # no step follows to clear it: standing, the bend returns to zero
                        self.fall = 0.0
                    else:
                        self.support = "right" if self.support == "left" else "left"
                        self._begin_step(want)

        lift_l = lift_r = 0.0
        if self.walking:
            x = min(self.t / self.half_period, 1.0)
            self._interpolate(x)
            h = p.step_height * lift_fraction(x) * (1.0 if (moving or wants_motion or not feet_home) else 0.0)
            if self.support == "left":
                lift_r = h
            else:
                lift_l = h
        odometry = self._odometry(before, self.feet, prev_support)
        targets = self._joint_targets(lift_l, lift_r, sensors)
        targets[_HEAD_YAW], targets[_HEAD_PITCH] = float(head[0]), float(head[1])
        stiffness = [float(p.leg_stiffness)] * NUM_JOINTS
        stiffness[_HEAD_YAW] = stiffness[_HEAD_PITCH] = float(p.head_stiffness)
        arms_limp = self._arm_control(targets, stiffness, sensors, dt)
        targets = _clipped(targets)
        self._last_targets = targets.copy()
        return WalkOutput(targets, stiffness, odometry, not self.walking,
                          self.support if self.walking else "double", arms_limp)

    def _ready_to_switch(self, sensors: WalkSensors, ok_l: bool, ok_r: bool, dt: float) -> bool:
        """seed 4.6.4: switch support only once the CoP has moved onto the next support foot,
        or after max_double_support (stuck release). With a faulty FSR foot the other foot's
        load alone tells where the weight is; with both faulty the walk runs open loop."""
        p = self.p
        if not p.cop_wait:
            return True
        self.waiting += dt
        if self.waiting > p.max_double_support:
            return True
        next_support_left = self.support == "right"
        fl, fr = sum(sensors.fsr_left), sum(sensors.fsr_right)
        weight = ROBOT_MASS * GRAVITY
        if ok_l and ok_r:
            total = fl + fr
            if total < 0.2 * weight:
                return True      # airborne or lifted: nothing to wait for
            frac_next = (fl if next_support_left else fr) / total
        elif ok_l:
            frac_next = fl / weight if next_support_left else 1.0 - fl / weight
        elif ok_r:
            frac_next = 1.0 - fr / weight if next_support_left else fr / weight
        else:
            return True
        return frac_next >= p.cop_switch_fraction

    def _interpolate(self, x: float) -> None:
        """Support foot moves linearly (constant body speed); the swing foot follows a
        smooth profile, finishing with the lift (L(x) lands at the end of the step)."""
        s, g = self._start, self._target
        swing = 0.5 - 0.5 * math.cos(math.pi * min(1.0, x / 0.9))
        lin = x
        f = self.feet
        if self.support == "left":
            f.xl = s.xl + (g.xl - s.xl) * lin
            f.yl = s.yl + (g.yl - s.yl) * lin
            f.xr = s.xr + (g.xr - s.xr) * swing
            f.yr = s.yr + (g.yr - s.yr) * swing
        else:
            f.xr = s.xr + (g.xr - s.xr) * lin
            f.yr = s.yr + (g.yr - s.yr) * lin
            f.xl = s.xl + (g.xl - s.xl) * swing
            f.yl = s.yl + (g.yl - s.yl) * swing
        f.yaw = s.yaw + (g.yaw - s.yaw) * lin

    def _odometry(self, before: _Feet, after: _Feet, support: str) -> tuple[float, float, float]:
        """The body moves opposite to its support foot (relative to the hip)."""
        kx, ky, kt = self.p.odometry_scale
        if support == "left":
            dx, dy = before.xl - after.xl, before.yl - after.yl
            dth = -(after.yaw - before.yaw)       # the left foot's yaw turns against the body
        elif support == "right":
            dx, dy = before.xr - after.xr, before.yr - after.yr
            dth = after.yaw - before.yaw          # the right foot's yaw is -yaw
        else:
            return (0.0, 0.0, 0.0)
        return (kx * dx, ky * dy, kt * dth)

    def _filter_sensors(self, s: WalkSensors) -> None:
        p = self.p
        # seed 4.6.3
        self.high_ang = p.high_ang_keep * self.high_ang + (1 - p.high_ang_keep) * s.torso_pitch
        self.low_ang = p.low_ang_keep * self.low_ang + (1 - p.low_ang_keep) * s.torso_pitch
        self.fil_acc_x += p.acc_x_filter * (s.accelerometer[0] * p.acc_x_gain - self.fil_acc_x)
        # seed 4.3: bodyModel.getFilAccY()
        self.fil_acc_y += p.acc_y_filter * (s.accelerometer[1] - self.fil_acc_y)

    def hip_pitch_offset(self, gyro_y: float) -> float:
        p = self.p
        off = -p.default_lean
        if p.sagittal_feedback:
            # seed 4.6.3: (-highAng + lowAng)/6.0 - filAccX + filGyro/400.0 - DEFAULT_LEAN
            off += (-self.high_ang + self.low_ang) * p.lean_gain - self.fil_acc_x + gyro_y * p.gyro_gain
        # seed 4.2: toFall += 0.1*(fall - toFall); hip pitch += toFall
        self.to_fall += p.bend_interpolation * (self.fall - self.to_fall)
        return off + self.to_fall

    def rock(self) -> float:
        """seed 4.3: rock = rockMagnitude*sin(t/T*2pi), t within the period: positive
        moves the torso right. Left support is the first half of the period."""
        if not (self.p.coronal_rock and self.walking):
            return 0.0
        t_period = self.t + (0.0 if self.support == "left" else self.half_period)
        return -self.p.rock_magnitude * math.sin(t_period / self.p.step_period * 2 * math.pi + self.p.rock_phase)

    def _stance_z(self) -> float:
        """The ankles' height below the hips in the stance (from the parameters, once)."""
        p = self.p
        if self._stance_z_for is not p:
            self._stance_z_value = -math.sqrt(self.leg_length() ** 2 - p.ankle_x ** 2)
            self._stance_z_for = p
        return self._stance_z_value

    def _joint_targets(self, lift_l: float, lift_r: float, sensors: WalkSensors) -> list[float]:
        p = self.p
        f = self.feet
        z = self._stance_z()
        yaw_l, yaw_r = f.yaw, -f.yaw
        left_ankle = (p.ankle_x + f.xl, p.foot_spread + f.yl, z + lift_l)
        right_ankle = (p.ankle_x + f.xr, -p.foot_spread + f.yr, z + lift_r)
        la, ra = legs_ik_tuples(left_ankle, _yaw_rotation(yaw_l), right_ankle, _yaw_rotation(yaw_r))
        q = [0.0] * NUM_JOINTS
        for i, v in zip(_LEFT_LEG, la):
            q[i] = v
        for i, v in zip(_RIGHT_LEG, ra[1:]):
            q[i] = v
        hip = self.hip_pitch_offset(sensors.gyro[1])
        q[_L_HIP_PITCH] += hip
        q[_R_HIP_PITCH] += hip
        # seed 4.3: hip roll += rock + compliance, ankle roll -= (rock + compliance)
        compliance = -self.fil_acc_y * p.rock_compliance if (p.coronal_rock and self.walking) else 0.0
        r = self.rock() + compliance
        for hip_roll, ankle_roll in _ROLL_PAIRS:
            q[hip_roll] += r
            q[ankle_roll] -= r
        # arms: each swings against its own leg (seed 4.4: counter-balance the gait); shoulder
        # pitch grows backwards, so the left arm comes forward as the left foot goes back
        q[_L_SHOULDER_PITCH] = ARM_POSE["LShoulderPitch"] + p.arm_swing * f.xl
        q[_R_SHOULDER_PITCH] = ARM_POSE["RShoulderPitch"] + p.arm_swing * f.xr
        for i, v in _ARM_HOLD:
            q[i] = v
        return q

    def _arm_control(self, targets: list[float], stiffness: list[float], sensors: WalkSensors, dt: float) -> bool:
        """seed 4.4: shoulders 10 %, elbows 30 %; limp on a collision. The collision signal
        is the arm's joint position error (the seed used visual odometry and saw false
        positives): an arm held back by an obstacle lags its target far more than swing does."""
        p = self.p
        if sensors.joint_position is not None and self._last_targets is not None:
            err = _max_abs_change(_shoulders(sensors.joint_position), _shoulders(self._last_targets))
            if self.arm_limp_left <= 0.0:
                self.arm_error += p.arm_collision_filter * (err - self.arm_error)
            if self.arm_error > p.arm_collision_error:
                self.arm_limp_left = p.arm_limp_time
                self.arm_error = 0.0
        limp = self.arm_limp_left > 0.0
        self.arm_limp_left = max(0.0, self.arm_limp_left - dt)
        shoulder = 0.0 if limp else float(p.shoulder_stiffness)
        elbow = 0.0 if limp else float(p.elbow_stiffness)
        for i in _SHOULDERS:
            stiffness[i] = shoulder
        for i in _ELBOWS_AND_HANDS:
            stiffness[i] = elbow
        return limp


_LEFT_LEG = [_I[n] for n in ("LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll")]
_RIGHT_LEG = [_I[n] for n in ("RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll")]


_HEAD_YAW, _HEAD_PITCH = _I["HeadYaw"], _I["HeadPitch"]
_L_HIP_PITCH, _R_HIP_PITCH = _I["LHipPitch"], _I["RHipPitch"]
_L_SHOULDER_PITCH, _R_SHOULDER_PITCH = _I["LShoulderPitch"], _I["RShoulderPitch"]
_ROLL_PAIRS = ((_I["LHipRoll"], _I["LAnkleRoll"]), (_I["RHipRoll"], _I["RAnkleRoll"]))
_SHOULDERS = tuple(_I[n] for n in ("LShoulderPitch", "LShoulderRoll", "RShoulderPitch", "RShoulderRoll"))
_shoulders = operator.itemgetter(*_SHOULDERS)
_ELBOWS_AND_HANDS = tuple(_I[side + n] for side in "LR" for n in ("ElbowYaw", "ElbowRoll", "WristYaw", "Hand"))


def _clipped(q: list[float]) -> list[float]:
    """q within the joint limits (lower < upper), element by element as numpy.clip with
    array bounds decides: the same floats, signed zeros included (a value equal to a bound
    gives the bound); NaN stays NaN."""
    return [hi if v >= hi else (lo if v <= lo else v) for v, lo, hi in zip(q, _LOWER, _UPPER)]


def _yaw_rotation(a: float) -> tuple:
    c, s = math.cos(a), math.sin(a)
    return ((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0))


# Arms hanging beside the body, elbows slightly bent (the walk's arm pose; left/right mirrored)
ARM_POSE: dict[str, float] = {
    "LShoulderPitch": 90.0 * DEG, "LShoulderRoll": 8.0 * DEG, "LElbowYaw": -80.0 * DEG,
    "LElbowRoll": -25.0 * DEG, "LWristYaw": 0.0,
    "RShoulderPitch": 90.0 * DEG, "RShoulderRoll": -8.0 * DEG, "RElbowYaw": 80.0 * DEG,
    "RElbowRoll": 25.0 * DEG, "RWristYaw": 0.0,
}
# the arm joints the walk holds at ARM_POSE (the shoulder pitches swing)
_ARM_HOLD = tuple((_I[n], ARM_POSE[n]) for n in ("LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw",
                                                 "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw"))
