"""What the behaviour asks the motion engine for (the body; the head is a separate
robots.representations.HeadRequest), one value per tick."""
from __future__ import annotations

import msgspec

KINDS = ("stand", "walk", "kick", "dive_left", "dive_right", "dive_centre", "squat",
         "getup_front", "getup_back", "limp")
KICK_FEET = ("left", "right")


class MotionRequestError(ValueError):
    """A request that cannot be executed: names the field, the value and what is allowed."""


class MotionRequest(msgspec.Struct, frozen=True):
    """Checked when made (__post_init__); a frozen Struct, made on every camera frame, is
    far cheaper than a frozen dataclass."""
    kind: str = "stand"
    walk: tuple[float, float, float] = (0.0, 0.0, 0.0)  # forward m/s, left m/s, turn rad/s (robot frame)
    speed: float = 1.0                                   # urgency 0..1, scales the walk limits
    kick_foot: str = "left"

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise MotionRequestError(f"kind: {self.kind!r}; allowed: {', '.join(KINDS)}")
        walk = self.walk       # each value within +-10 (NaN and infinities fail the comparison),
        #                        written out: a request is built on every camera frame of every robot
        if len(walk) != 3 or not (abs(walk[0]) <= 10.0 and abs(walk[1]) <= 10.0 and abs(walk[2]) <= 10.0):
            raise MotionRequestError(f"walk: {self.walk!r}; allowed: 3 finite values (m/s, m/s, rad/s)")
        if not (0.0 <= self.speed <= 1.0):
            raise MotionRequestError(f"speed: {self.speed!r}; allowed: 0..1")
        if self.kick_foot not in KICK_FEET:
            raise MotionRequestError(f"kick_foot: {self.kick_foot!r}; allowed: left, right")

