"""The robot's hardware interface: what the world sends a Nao and what it sends back.

Like LoLA on a real V6: one SensorFrame per 10 ms control tick in, one ActuatorFrame out.
On camera frames (every 3rd tick) the SensorFrame carries Percepts: detections as angles
in the camera frame, never positions (the robot turns them into positions itself).
Encoded as msgpack (msgspec) on the wire; these Structs are the one definition.

Units: SI. Joint vectors are 25 long in the official order of robots.nao.joints.
Torso frame: x forward, y left, z up.
"""
from __future__ import annotations

import msgspec

from robots.nao.joints import NUM_JOINTS

CONTROL_DT = 0.010          # s, 100 Hz motion cycle (docs/architecture.md, The tick)
CAMERA_EVERY_TICKS = 3      # camera frame every 3rd tick: 33.3 Hz ("30 fps" of the seed)



def camera_phase(team: int, number: int) -> int:
    """The tick phase (0..CAMERA_EVERY_TICKS-1) of a robot's camera frames. Robots are
    spread over the phases so that the world's cameras and the robots' localisation are
    not all due on one tick: in lockstep every tick waits for its slowest part."""
    return (number + team) % CAMERA_EVERY_TICKS


def is_camera_tick(tick: int, team: int, number: int) -> bool:
    return tick % CAMERA_EVERY_TICKS == camera_phase(team, number)


TOP_CAMERA = 0
BOTTOM_CAMERA = 1


class BallPercept(msgspec.Struct, frozen=True):
    camera: int          # TOP_CAMERA or BOTTOM_CAMERA
    yaw: float           # rad, left of the camera's optical axis (camera frame)
    pitch: float         # rad, below the optical axis is positive
    radius_angle: float  # rad, apparent angular radius (a distance cue)


class PostPercept(msgspec.Struct, frozen=True):
    camera: int
    yaw: float           # rad, of the post's foot point
    pitch: float
    side: int            # -1 unknown, 0 left post, 1 right post (as seen)


class LinePercept(msgspec.Struct, frozen=True):
    """A field line feature: a segment (two end points) or a point feature."""
    camera: int
    kind: str            # "segment", "L", "T", "X", "circle", "penalty_mark"
    yaw: float           # rad, point feature or first end point
    pitch: float
    # segment: the second end point. L/T/X: a second ground point 0.25 m from the corner
    # along its direction (L: the arms' bisector, between them; T: along the stem, away
    # from the bar; X: along the halfway line, 2-fold ambiguous), with the detection's
    # noise; yaw2 == yaw and pitch2 == pitch when that point is out of view (direction
    # unknown), and always for circle and penalty_mark (no direction). Never NaN.
    yaw2: float = 0.0
    pitch2: float = 0.0
    orientation: float = 0.0  # unused (0.0): robots.sensing.projection derives it from the two points


class RobotPercept(msgspec.Struct, frozen=True):
    camera: int
    yaw: float           # rad, of the robot's foot point
    pitch: float
    team: int            # -1 unknown, else team index (0 home, 1 away); seed 5.4.1: <2 m only
    # lying on the carpet (told within the team range, as B-Human's obstacle model tells
    # fallen robots apart); False beyond it
    fallen: bool = False


class Percepts(msgspec.Struct, frozen=True):
    balls: list[BallPercept] = []
    posts: list[PostPercept] = []
    lines: list[LinePercept] = []
    robots: list[RobotPercept] = []


class SensorFrame(msgspec.Struct, frozen=True):
    """What the Nao's hardware reports for one tick."""
    tick: int
    sim_time: float                 # s
    joint_position: list[float]     # rad (hands: 0..1), 25, encoders
    joint_stiffness: list[float]    # applied stiffness, 25, 0..1
    gyro: tuple[float, float, float]           # rad/s, torso frame
    accelerometer: tuple[float, float, float]  # m/s^2, torso frame (specific force: +9.81 z at rest)
    fsr_left: tuple[float, float, float, float]   # N: front-left, front-right, rear-left, rear-right
    fsr_right: tuple[float, float, float, float]
    camera_pose_valid: bool = False  # True on camera frames
    head_angles: tuple[float, float] = (0.0, 0.0)  # HeadYaw, HeadPitch the camera frame was taken at
    percepts: Percepts | None = None


class ActuatorFrame(msgspec.Struct, frozen=True):
    """The robot's command for one tick: targets and stiffnesses for the 25 joints."""
    tick: int                        # the SensorFrame tick this answers
    joint_target: list[float]        # rad (hands 0..1)
    joint_stiffness: list[float]     # 0..1; 0 is limp, 1 full motor torque


class FrameError(ValueError):
    """A frame that must be rejected: names the field, the value and what is allowed."""


def validate_actuator_frame(frame: ActuatorFrame, expected_tick: int | None = None) -> None:
    """Raise FrameError if the frame cannot be applied as it is."""
    if len(frame.joint_target) != NUM_JOINTS:
        raise FrameError(f"joint_target: {len(frame.joint_target)} values; allowed: {NUM_JOINTS}")
    if len(frame.joint_stiffness) != NUM_JOINTS:
        raise FrameError(f"joint_stiffness: {len(frame.joint_stiffness)} values; allowed: {NUM_JOINTS}")
    for i, s in enumerate(frame.joint_stiffness):
        if not (0.0 <= s <= 1.0):  # also rejects NaN
            raise FrameError(f"joint_stiffness[{i}]: {s!r}; allowed: 0..1")
    for i, t in enumerate(frame.joint_target):
        if t != t or abs(t) > 10.0:
            raise FrameError(f"joint_target[{i}]: {t!r}; allowed: finite, |value| <= 10 rad")
    if expected_tick is not None and frame.tick != expected_tick:
        raise FrameError(f"tick: {frame.tick}; allowed: {expected_tick}")


_sensor_encoder = msgspec.msgpack.Encoder()
_sensor_decoder = msgspec.msgpack.Decoder(SensorFrame)
_actuator_decoder = msgspec.msgpack.Decoder(ActuatorFrame)


def encode(frame: msgspec.Struct) -> bytes:
    return _sensor_encoder.encode(frame)


def decode_sensor_frame(data: bytes) -> SensorFrame:
    try:
        return _sensor_decoder.decode(data)
    except (msgspec.DecodeError, msgspec.ValidationError) as exc:
        raise FrameError(f"SensorFrame: undecodable ({exc})") from None


def decode_actuator_frame(data: bytes) -> ActuatorFrame:
    try:
        return _actuator_decoder.decode(data)
    except (msgspec.DecodeError, msgspec.ValidationError) as exc:
        raise FrameError(f"ActuatorFrame: undecodable ({exc})") from None
