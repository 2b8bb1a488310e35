"""What a behaviour decides on a camera frame: body motion, head, and what it tells the team."""
from __future__ import annotations

import msgspec

from robots.motion.request import MotionRequest


class ActionCommand(msgspec.Struct, frozen=True):
    """A frozen Struct (made on every camera frame: far cheaper than a frozen dataclass)."""
    motion: MotionRequest = msgspec.field(default_factory=MotionRequest)
    head: tuple[float, float] | None = None   # HeadYaw, HeadPitch targets (rad); None: motion's own
    role: str = "none"                        # robots.comm.team_message.ROLES
    intention: str = "none"                   # robots.comm.team_message.INTENTIONS
    time_to_ball: float = 0.0                 # s, the behaviour's estimate, shared with the team
