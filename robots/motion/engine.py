"""MotionEngine: walk, keyframe motions and the safety skill behind one `step`
(robots/motion/request.py in, robots/motion/output.py out).

Each tick: the safety skill looks first (a fall overrides everything: go limp, settle,
get up); otherwise the request picks the walk engine (walk and stand), a keyframe motion
(squat, kick, dives, get-ups) or limp. Keyframe motions start from the measured joint
angles; a motion that ends upright hands over to the walk through a short interpolation
to the walk's stance, so transitions never jump. A kick asked for while walking waits
until the walk has stopped stepping and the body has stopped swaying (the kick is an open
loop on one leg: begun while the torso still rocks from the last step, its weight shift
is fought or helped by that sway, and the robot can tip back onto the kicking foot);
dives start at once.
"""
from __future__ import annotations

import math

import numpy as np

from field.units import DEG
from robots.interface import SensorFrame
from robots.motion.keyframes import Frame, KeyframeMotion, KeyframePlayer, load_motion, mirrored
from robots.motion.output import MotionOutput
from robots.motion.request import MotionRequest
from robots.motion.safety import SafetyDecision, SafetyParameters, SafetySkill
from robots.motion.walk_engine import WalkEngine, WalkParameters, WalkSensors
from robots.nao.joints import NUM_JOINTS

# .pos file of each keyframe request
MOTION_FILES = {
    "squat": "squat",
    "dive_left": "DiveLeft",
    "dive_right": "DiveRight",
    "dive_centre": "DiveCentre",
    "getup_front": "getup_front",
    "getup_back": "getup_back",
    ("kick", "left"): "kick_left",
    ("kick", "right"): "kick_right",
}
HOLDING = {"squat", "dive_centre"}         # held at their last frame while requested
DIVES = {"DiveLeft", "DiveRight"}
# seed 5.7.2: "odometry is updated after a dive ... adding a constant angle". The constant is
# measured here: after a side dive and the back get-up the robot faces about 15 deg
# towards the dive side.
DIVE_HEADING_CHANGE = {"DiveLeft": 15.0 * DEG, "DiveRight": -15.0 * DEG}
TO_STANCE_TIME = 0.4   # s, interpolation from a motion's last frame to the walk stance
KICKS = {"kick_left", "kick_right"}
# a kick starts from a settled body: the torso's roll and pitch rate (gyro x, y) below
# KICK_SETTLE_RATE for KICK_SETTLE_TIME; after KICK_MAX_WAIT of waiting it starts anyway.
# After the walk's last step the torso still rocks sideways at 0.6-0.9 rad/s, period about
# 0.4 s (measured in the world): the settle time is longer than half of it, so the lull at
# a turning point of the sway is no settled body (docs/motion.md, Starting a kick).
KICK_SETTLE_RATE = 0.3   # rad/s
KICK_SETTLE_TIME = 0.25  # s
KICK_MAX_WAIT = 1.0      # s
# A get-up that has fallen back takes another way at the next attempt (docs/motion.md,
# Get-ups against another robot). A robot lying against another one fails the same way
# every time: on its back the other robot blocks the hands pushing beside the hips or the
# feet (the hips cannot come up over them); on its front it blocks the roll onto the back,
# which goes over the right shoulder. After a failed back get-up the robot tips over its
# legs onto its front (`getup_back_over`, no get-up of its own: the front get-up follows,
# and its roll onto the back puts the robot elsewhere for the back part, from lying flat
# 0.3 m sideways and 0.3 m towards the head); after a failed front get-up the front get-up
# is mirrored (the roll goes over the left shoulder). The attempts alternate while they
# keep failing. Off by default (`MotionEngine(getup_other_way=False)`: the same get-up again):
# on the harness against a still robot it gets the robot up where the same get-up never
# does, but in the match stack, where the other robot gets up and leaves, the same get-up
# again did better (docs/motion.md, Get-ups against another robot).
GETUP_FRONT_MIRRORED = "getup_front_mirrored"
GETUP_BACK_OVER = "getup_back_over"
GETTING_UP = {"getup_front", "getup_back", GETUP_FRONT_MIRRORED}   # the safety skill stands aside
GETUP_SIDE = {"getup_front": "front", GETUP_FRONT_MIRRORED: "front", "getup_back": "back",
              GETUP_BACK_OVER: "back"}
# A get-up that has failed is given up at once instead of played to its end: from
# GETUP_COMMITTED s into the motion (the back get-up has sat up by 2.5 s, the front one has
# rolled onto its back and sat up by 3.5 s) a successful get-up never leans more than
# about 64 deg (measured on robots/motion/sim_harness.py, docs/motion.md, Get-ups in
# matches); a torso back beyond GETUP_ABORT_TILT for GETUP_ABORT_TIME has fallen back, and
# the safety skill settles and starts the next attempt (above). Played to its end a failed
# back get-up costs 5 s more, so the retry no longer fits the referee's 20 s.
GETUP_COMMITTED = {"getup_back": 2.5, "getup_front": 3.5, GETUP_FRONT_MIRRORED: 3.5}   # s into the motion
GETUP_ABORT_TILT = 70.0 * DEG
GETUP_ABORT_TIME = 0.2   # s
# Put on its feet: the referee's hands take a penalized robot off and back on the field
# standing in the standing pose (match/world/hands.py place_robot), velocities zero. A
# get-up or a fall played on after that folds the standing robot back onto the carpet
# (legs crossed under it: 15 of 17 get-ups at the touch line fell back in nine matches),
# so the robot's runtime calls `placed()` when the GameController's packet says it was
# taken off or put back, and whatever was playing ends in the stance. The packet rides
# the inputs of the tick after the placement, so one tick of the get-up is played on the
# standing robot (docs/architecture.md, Pipelining). Its sensors alone do not tell it
# soon enough: from the first tick the get-up's servos move the legs and the landing
# shakes the torso (the harness: legs 0.03 rad off the pose after one tick, 0.08 after
# two, gyros at 1.4 then 2.6 rad/s). Until the body state's tilt is upright again (at most
# PLACED_HOLD) no fall is judged: its filters integrated no turn for the teleport and
# need a while to agree, and the landing shakes the accelerometer (2.2 g on the harness).
PLACED_HOLD = 2.0               # s at most
PLACED_MIN_HOLD = 0.5           # s at least (the harness: 0.0 lets a landing's tipping count as a fall)
PLACED_DECISION = SafetyDecision("ok", None, None)

# a held motion that does not end on the feet is left through a motion that ends lying (on
# the front), from where the get-up takes over
EXIT = {"DiveCentre": "DiveCentre_exit"}
ENDS_LYING = DIVES | set(EXIT.values()) | {GETUP_BACK_OVER}
# active motions that leave the head to a behaviour's head request: the walk, the stance and
# the kicks (which track the ball). Every other motion (get-ups, dives, falling, fallen, limp)
# owns the head joints: the get-ups are balanced with the head at their own angles, and a
# behaviour's 12 deg head pitch or +-70 deg scan makes both of them fall back (measured on
# robots/motion/sim_harness.py, docs/motion.md, Get-ups in matches).
HEAD_FREE = frozenset({"walk", "stand", "to_stance", "squat"}) | KICKS


class BodyLike:
    """What the engine reads of robots.sensing.body_state.BodyState."""
    roll: float
    pitch: float


class MotionEngine:
    def __init__(self, walk_params: WalkParameters | None = None,
                 safety_params: SafetyParameters | None = None, motions: dict[str, KeyframeMotion] | None = None,
                 getup_other_way: bool = False) -> None:
        self.getup_other_way = getup_other_way   # a failed get-up takes another way next (above)
        self.walk = WalkEngine(walk_params)
        self.safety = SafetySkill(safety_params)
        self._motions = motions or {}
        self.player: KeyframePlayer | None = None
        self.mode = "start"           # "start", "walk", "keyframe", "to_stance", "limp", "safety"
        self._last_kind = None
        self._last_targets: np.ndarray | list[float] | None = None   # a list after a walk tick
        self._last_stiffness = np.ones(NUM_JOINTS)
        self._finished: str | None = None   # last motion that ended (holding it)
        self._completed_kind: str | None = None   # request kind whose motion has run: not repeated
        self._kick_wait = 0.0      # s a kick has waited for the body to settle
        self._kick_quiet = 0.0     # s of that the torso has been still
        self._getup_lying = 0.0    # s a committed get-up has lain beyond GETUP_ABORT_TILT
        self._getups_failed = {"front": 0, "back": 0}   # failed attempts since last standing
        self.getups_aborted = 0
        self.dives = 0
        self.placements = 0        # times put on its feet by the referee (placed())
        self._placed_hold = 0.0    # s left with no fall judged (PLACED_HOLD)
        self._placed_pending = False

    def motion(self, name: str) -> KeyframeMotion:
        if name not in self._motions:
            if name == GETUP_FRONT_MIRRORED:
                self._motions[name] = mirrored(self.motion("getup_front"), name)
            else:
                self._motions[name] = load_motion(name)
        return self._motions[name]

    def _getup(self, name: str) -> KeyframeMotion:
        """The get-up to play for the safety skill's `name` (getup_front / getup_back): the
        next way after a failed one (GETUP_FRONT_MIRRORED, GETUP_BACK_OVER)."""
        side = GETUP_SIDE[name]
        if self.getup_other_way and self._getups_failed[side] % 2 == 1:
            name = GETUP_FRONT_MIRRORED if side == "front" else GETUP_BACK_OVER
        return self.motion(name)

    def _getup_failed_once(self, name: str) -> None:
        if name in GETUP_SIDE:
            self._getups_failed[GETUP_SIDE[name]] += 1

    def stance(self) -> np.ndarray:
        """The walk engine's standing pose (where every upright motion hands over)."""
        probe = WalkEngine(self.walk.p)
        return np.asarray(probe.step((0.0, 0.0, 0.0), 1.0, WalkSensors((0, 0, 0), (0, 0, 9.81), (0,) * 4, (0,) * 4),
                                     0.01).targets, float)

    def _start(self, motion: KeyframeMotion, sensor: SensorFrame, mode: str = "keyframe") -> None:
        start = self._last_targets if self._last_targets is not None else np.asarray(sensor.joint_position)
        # start from where the joints are (a limp robot's targets mean nothing)
        meas = np.asarray(sensor.joint_position, float)
        if self.mode in ("limp", "safety"):
            start = meas
        self.player = KeyframePlayer(motion, start, self._last_stiffness)
        self.mode = mode
        self._finished = None

    def placed(self) -> None:
        """The referee's hands stood the robot on its feet (PLACED_HOLD above): the next
        step ends whatever is playing and goes to the stance."""
        self._placed_pending = True

    def _placed(self, sensor: SensorFrame) -> None:
        """Whatever was played ends, the stance from the measured angles."""
        self.placements += 1
        self.safety.set_upright()
        self._getups_failed = {"front": 0, "back": 0}
        self._getup_lying = 0.0
        self._finished = None
        self.mode = "safety"      # _start then begins from the measured angles
        self.player = None
        self._to_stance(sensor)
        self._placed_hold = PLACED_HOLD

    def _to_stance(self, sensor: SensorFrame) -> None:
        stance = self.stance()
        m = KeyframeMotion("to_stance", (Frame("stiffness", np.ones(NUM_JOINTS), 0.1, 0),
                                         Frame("angles", stance, TO_STANCE_TIME, 0)))
        self._start(m, sensor, "to_stance")

    def step(self, request: MotionRequest, sensor: SensorFrame, body: BodyLike | None, dt: float) -> MotionOutput:
        playing = self.player.motion.name if (self.player is not None and self.mode in ("keyframe", "to_stance")) else None
        if self._placed_pending:
            self._placed_pending = False
            self._placed(sensor)
            playing = "to_stance"
        roll, pitch = (body.roll, body.pitch) if body is not None else _tilt_from_accelerometer(sensor.accelerometer)
        intended = (playing in ENDS_LYING or playing == "DiveCentre" or self._finished in ENDS_LYING
                    or request.kind == "limp" or request.kind.startswith("dive"))
        if self._placed_hold > 0.0:
            # just put on its feet: no fall judged until the body state agrees it stands
            self._placed_hold -= dt
            if (self._placed_hold <= PLACED_HOLD - PLACED_MIN_HOLD
                    and self.safety.tilt(roll, pitch) < self.safety.p.upright_angle):
                self._placed_hold = 0.0
            decision = PLACED_DECISION
        else:
            decision = self.safety.step(roll, pitch, sensor.gyro, dt,
                                        getup_running=playing in GETTING_UP or playing == GETUP_BACK_OVER,
                                        intended_fall=intended)
        odo = (0.0, 0.0, 0.0)
        support = "double"
        if decision.state in ("falling", "fallen") and not intended:
            # drop stiffness to soften the impact; hold the current angles
            self.mode = "safety"
            self.player = None
            targets = np.asarray(sensor.joint_position, float)
            stiff = np.zeros(NUM_JOINTS)
            active = decision.state
            if decision.getup is not None:
                self._start(self._getup(decision.getup), sensor)
                targets, stiff = self.player.step(dt)
                active = self.player.motion.name
            return self._out(targets, stiff, odo, active, support)
        if decision.getup is not None:   # after an intended fall (dive) the robot gets up too, once asked to move
            if request.kind not in ("dive_left", "dive_right", "limp"):
                self._start(self._getup(decision.getup), sensor)

        kind = request.kind
        if self.mode == "start":
            # whatever pose the robot was switched on in: ease into the walk's stance first
            self._to_stance(sensor)
        if kind == "limp":
            self.mode = "limp"
            self.player = None
            self._last_kind = kind
            return self._out(np.asarray(sensor.joint_position, float), np.zeros(NUM_JOINTS), odo, "limp", support)

        wanted = None
        if kind == "kick":
            wanted = MOTION_FILES[("kick", request.kick_foot)]
        elif kind in MOTION_FILES:
            wanted = MOTION_FILES[kind]
        new_request = kind != self._last_kind
        self._last_kind = kind
        if new_request:
            self._completed_kind = None
            self._kick_wait = self._kick_quiet = 0.0

        if self.mode == "safety" or self.mode == "limp":
            # recovering from limp: get up if lying (safety decides), else back to stance
            if self.safety.tilt(roll, pitch) < self.safety.p.upright_angle:
                self._to_stance(sensor)
            elif decision.getup is None and self.player is None:
                return self._out(np.asarray(sensor.joint_position, float), np.zeros(NUM_JOINTS), odo, "fallen", support)

        if self.mode in ("keyframe", "to_stance"):
            name = self.player.motion.name
            busy = not self.player.done
            if busy and name in GETTING_UP and self._getup_failed(name, roll, pitch, dt):
                self.getups_aborted += 1
                self._getup_failed_once(name)
                self.mode = "safety"    # fallen back: settle and start again
                self.player = None
                self.safety.state = "fallen"
                return self._out(np.asarray(sensor.joint_position, float), np.zeros(NUM_JOINTS), odo, "fallen", support)
            # a dive or get-up is never interrupted; a held pose ends when something else is asked
            if busy or (name in HOLDING_NAMES and wanted == name):
                targets, stiff = self.player.step(dt)
                if self.player.done:
                    self._finished = name
                    if name == wanted:
                        self._completed_kind = kind
                    if name in DIVE_HEADING_CHANGE:
                        odo = (0.0, 0.0, DIVE_HEADING_CHANGE[name])
                        self.dives += 1
                return self._out(targets, stiff, odo, name, support)
            # finished
            if name in DIVES and wanted in ("DiveLeft", "DiveRight"):
                return self._out(self._last_targets, self._last_stiffness, odo, name, support)
            if name in EXIT and wanted != name:
                self._start(self.motion(EXIT[name]), sensor)
                targets, stiff = self.player.step(dt)
                return self._out(targets, stiff, odo, EXIT[name], support)
            if name in ENDS_LYING or (name in GETTING_UP and self.safety.tilt(roll, pitch) > self.safety.p.lying_angle):
                if name in GETTING_UP or (name == GETUP_BACK_OVER and self.safety.side(roll, pitch) != "front"):
                    self._getup_failed_once(name)   # still lying (GETUP_BACK_OVER: not on the front)
                self.mode = "safety"    # lying: the safety skill settles and gets up
                self.player = None
                self.safety.state = "fallen"
                return self._out(np.asarray(sensor.joint_position, float), np.zeros(NUM_JOINTS), odo, "fallen", support)
            if (wanted is not None and wanted != name and self._completed_kind != kind
                    and (wanted not in ("kick_left", "kick_right") or name == "to_stance")):
                self._start(self.motion(wanted), sensor)
                targets, stiff = self.player.step(dt)
                return self._out(targets, stiff, odo, wanted, support)
            if name != "to_stance":
                self._to_stance(sensor)
                targets, stiff = self.player.step(dt)
                return self._out(targets, stiff, odo, "to_stance", support)
            # stance reached: the walk takes over
            self._getups_failed = {"front": 0, "back": 0}
            self.mode = "walk"
            self.walk.reset()
            self.player = None

        # walk mode
        if wanted is not None:
            urgent = wanted in ("DiveLeft", "DiveRight", "DiveCentre")
            if urgent or self.walk.walking is False:
                if self._completed_kind != kind and (wanted not in KICKS or self._settled_for_kick(sensor, dt)):
                    self._start(self.motion(wanted), sensor)
                    targets, stiff = self.player.step(dt)
                    return self._out(targets, stiff, odo, wanted, support)
            else:   # still stepping: the settling starts once the walk has stopped
                self._kick_wait = self._kick_quiet = 0.0
        walk_cmd = request.walk if kind == "walk" else (0.0, 0.0, 0.0)
        gyro = sensor.gyro
        if self.walk.p.gyro_filtered and body is not None and hasattr(body, "pitch_rate"):
            gyro = (body.roll_rate, body.pitch_rate, body.yaw_rate)   # filtered, calibrated (seed 4.6.3 filGyro)
        ws = WalkSensors(gyro, sensor.accelerometer, _good(sensor.fsr_left, body, "L"),
                         _good(sensor.fsr_right, body, "R"), pitch, roll, sensor.joint_position)
        out = self.walk.step(walk_cmd, request.speed, ws, dt)
        active = "walk" if out.standing is False else "stand"
        return self._out(out.targets, out.stiffness, out.odometry, active, out.support)

    def _getup_failed(self, name: str, roll: float, pitch: float, dt: float) -> bool:
        """Whether the get-up being played has fallen back (see GETUP_COMMITTED)."""
        if self.player.elapsed < GETUP_COMMITTED[name] or self.safety.tilt(roll, pitch) <= GETUP_ABORT_TILT:
            self._getup_lying = 0.0
            return False
        self._getup_lying += dt
        if self._getup_lying >= GETUP_ABORT_TIME - 1e-9:
            self._getup_lying = 0.0
            return True
        return False

    def _settled_for_kick(self, sensor: SensorFrame, dt: float) -> bool:
        """Whether a kick may start this tick: the torso still long enough, or waited
        KICK_MAX_WAIT; the wait starts again after each kick."""
        still = math.hypot(sensor.gyro[0], sensor.gyro[1]) < KICK_SETTLE_RATE
        self._kick_quiet = self._kick_quiet + dt if still else 0.0
        self._kick_wait += dt
        if self._kick_quiet >= KICK_SETTLE_TIME - 1e-9 or self._kick_wait >= KICK_MAX_WAIT - 1e-9:
            self._kick_wait = self._kick_quiet = 0.0
            return True
        return False

    def _out(self, targets, stiff, odo, active, support) -> MotionOutput:
        odo = (float(odo[0]), float(odo[1]), float(odo[2]))
        if type(targets) is list and type(stiff) is list:
            # the walk's Python floats (its own fresh lists): no numpy round trip
            self._last_targets = targets.copy()
            self._last_stiffness = stiff.copy()
            return MotionOutput(targets, _unit_clipped(stiff), odo, active, support, active in HEAD_FREE)
        targets = np.asarray(targets, float)
        stiff = np.asarray(stiff, float)
        self._last_targets = targets.copy()
        self._last_stiffness = stiff.copy()
        return MotionOutput(targets.tolist(), np.clip(stiff, 0.0, 1.0).tolist(),   # Python floats
                            odo, active, support, active in HEAD_FREE)


def _unit_clipped(values: list[float]) -> list[float]:
    """values within 0..1, each as numpy.clip(values, 0.0, 1.0) decides: the same floats,
    signed zeros included (a value equal to a scalar bound is kept); NaN stays NaN."""
    return [1.0 if v > 1.0 else (0.0 if v < 0.0 else v) for v in values]


HOLDING_NAMES = {MOTION_FILES[k] for k in HOLDING}


def _good(fsr, body, prefix: str):
    """FSR readings with the body state's faulty sensors zeroed (robots.sensing.fsr_faults)."""
    faulty = getattr(body, "faulty_fsrs", ()) if body is not None else ()
    if not faulty:
        return tuple(fsr)
    names = [f"{prefix}Fsr{c}" for c in ("FL", "FR", "RL", "RR")]
    return tuple(0.0 if n in faulty else v for n, v in zip(names, fsr))


def _tilt_from_accelerometer(acc) -> tuple[float, float]:
    ax, ay, az = acc
    return math.atan2(ay, az), math.atan2(-ax, math.hypot(ay, az))
