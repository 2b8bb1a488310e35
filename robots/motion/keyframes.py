"""Keyframe motions from `.pos` files, and the player that interpolates them.

File format (text, after rUNSWift's .pos):
  # comment (also after values)
  ! a1 ... a25 d     joint angles in degrees (LHand/RHand: open fraction 0..1), official
                     joint order of robots.nao.joints; reached by linear interpolation
                     from the previous frame over d milliseconds
  $ s1 ... s25 d     stiffnesses 0..1; ramped from the previous ones over d ms while the
                     angles hold
A motion starts from the robot's measured joint angles and current stiffnesses, so the
first frame is a smooth transition from whatever the robot was doing.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robots.nao.joints import JOINTS, JOINT_NAMES, NUM_JOINTS

POS_DIR = Path(__file__).parent / "pos"
_HANDS = ("LHand", "RHand")
_LIMIT_SLACK = math.radians(2.5)   # clamped: the Nao zero pose has ElbowRoll 2 deg past its limit


class PosFileError(ValueError):
    """A malformed .pos file: names the file, the line and the joint."""


@dataclass(frozen=True)
class Frame:
    kind: str                  # "angles" or "stiffness"
    values: np.ndarray         # 25 values, rad (hands 0..1) or stiffness 0..1
    duration: float            # s
    line: int


@dataclass(frozen=True)
class KeyframeMotion:
    name: str
    frames: tuple[Frame, ...]

    @property
    def duration(self) -> float:
        return sum(f.duration for f in self.frames)


def _parse_number(path: str, lineno: int, field: str, text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise PosFileError(f"{path} line {lineno} {field}: {text!r} is not a number") from None
    if not math.isfinite(v):
        raise PosFileError(f"{path} line {lineno} {field}: {text!r}; allowed: a finite number")
    return v


def parse_pos(text: str, path: str = "<string>") -> KeyframeMotion:
    frames: list[Frame] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        tag, rest = line[0], line[1:].split()
        if tag not in "!$":
            raise PosFileError(f"{path} line {lineno}: starts with {tag!r}; allowed: '!' (angles), '$' (stiffness), '#'")
        if len(rest) < NUM_JOINTS + 1:
            missing = JOINT_NAMES[len(rest)] if len(rest) < NUM_JOINTS else "duration"
            raise PosFileError(f"{path} line {lineno} joint {missing}: missing; allowed: "
                               f"{NUM_JOINTS} values and a duration in ms, found {len(rest)} fields")
        if len(rest) > NUM_JOINTS + 1:
            raise PosFileError(f"{path} line {lineno}: {len(rest)} fields; allowed: {NUM_JOINTS} values and a duration in ms")
        values = np.empty(NUM_JOINTS)
        for i, (joint, field) in enumerate(zip(JOINTS, rest)):
            v = _parse_number(path, lineno, f"joint {joint.name}", field)
            if tag == "$":
                if not 0.0 <= v <= 1.0:
                    raise PosFileError(f"{path} line {lineno} joint {joint.name}: stiffness {v}; allowed: 0..1")
            elif joint.name in _HANDS:
                if not 0.0 <= v <= 1.0:
                    raise PosFileError(f"{path} line {lineno} joint {joint.name}: {v}; allowed: 0..1 (open fraction)")
            else:
                v = math.radians(v)
                if not joint.lower - _LIMIT_SLACK <= v <= joint.upper + _LIMIT_SLACK:
                    raise PosFileError(
                        f"{path} line {lineno} joint {joint.name}: {math.degrees(v):.1f} deg; allowed: "
                        f"{math.degrees(joint.lower):.1f}..{math.degrees(joint.upper):.1f} deg")
                v = min(max(v, joint.lower), joint.upper)
            values[i] = v
        dur = _parse_number(path, lineno, "duration", rest[NUM_JOINTS])
        if dur < 0.0:
            raise PosFileError(f"{path} line {lineno} duration: {dur}; allowed: >= 0 ms")
        frames.append(Frame("angles" if tag == "!" else "stiffness", values, dur / 1000.0, lineno))
    if not any(f.kind == "angles" for f in frames):
        raise PosFileError(f"{path}: no angle frame ('!' line); allowed: at least one")
    return KeyframeMotion(Path(path).stem, tuple(frames))


def load_pos(path: str | Path) -> KeyframeMotion:
    path = Path(path)
    return parse_pos(path.read_text(), str(path))


def load_motion(name: str) -> KeyframeMotion:
    """A motion shipped in robots/motion/pos/, by file stem (e.g. "DiveLeft")."""
    return load_pos(POS_DIR / f"{name}.pos")


class KeyframePlayer:
    """Plays one motion from the robot's current joint angles and stiffnesses."""

    def __init__(self, motion: KeyframeMotion, start_angles, start_stiffness) -> None:
        self.motion = motion
        self._angles = np.array(start_angles, float)
        self._stiff = np.array(start_stiffness, float)
        self._index = 0
        self._t = 0.0
        self.elapsed = 0.0

    @property
    def done(self) -> bool:
        return self._index >= len(self.motion.frames)

    @property
    def frame_index(self) -> int:
        return self._index

    def step(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """Advance by dt; return (joint targets, stiffnesses) for this tick."""
        self.elapsed += dt
        remaining = dt
        frames = self.motion.frames
        while self._index < len(frames):
            f = frames[self._index]
            if self._t + remaining < f.duration:
                self._t += remaining
                break
            remaining -= f.duration - self._t
            self._commit(f)
            self._index += 1
            self._t = 0.0
        if self.done:
            return self._angles.copy(), self._stiff.copy()
        f = frames[self._index]
        a = self._t / f.duration if f.duration > 0 else 1.0
        if f.kind == "angles":
            return self._angles + a * (f.values - self._angles), self._stiff.copy()
        return self._angles.copy(), self._stiff + a * (f.values - self._stiff)

    def _commit(self, f: Frame) -> None:
        if f.kind == "angles":
            self._angles = f.values.copy()
        else:
            self._stiff = f.values.copy()


# joints whose angle changes sign in the left-right mirror image (their axis is along x or z)
_MIRROR_NEGATED = ("HeadYaw", "ShoulderRoll", "ElbowYaw", "ElbowRoll", "WristYaw", "HipRoll", "AnkleRoll")


def _mirror_index() -> tuple[list[int], np.ndarray]:
    """For each joint, the joint whose value it takes in the mirror image, and the sign."""
    index = {n: i for i, n in enumerate(JOINT_NAMES)}
    source, sign = [], np.ones(NUM_JOINTS)
    for i, name in enumerate(JOINT_NAMES):
        other = name
        if name[0] in "LR" and name != "LHipYawPitch":   # LHipYawPitch drives both hips
            other = ("R" if name[0] == "L" else "L") + name[1:]
        source.append(index[other])
        if any(name.endswith(k) for k in _MIRROR_NEGATED):
            sign[i] = -1.0
    return source, sign


def mirrored(motion: KeyframeMotion, name: str | None = None) -> KeyframeMotion:
    """The motion's left-right mirror image (the left arm does what the right arm did, roll
    and yaw angles change sign; stiffness frames swap sides). The Nao's left and right
    ranges are mirror images to within a degree (AnklePitch): angles are clamped to them."""
    source, sign = _mirror_index()
    lower = np.array([j.lower for j in JOINTS])
    upper = np.array([j.upper for j in JOINTS])
    frames = []
    for f in motion.frames:
        values = f.values[source] * (sign if f.kind == "angles" else 1.0)
        if f.kind == "angles":
            values = np.clip(values, lower, upper)
        frames.append(Frame(f.kind, values, f.duration, f.line))
    return KeyframeMotion(name or f"{motion.name}_mirrored", tuple(frames))
