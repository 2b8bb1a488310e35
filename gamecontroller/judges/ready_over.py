"""The head referee calls "set" when there is no more progress in READY: every robot on
the field has stood still for a while (the ready time limit still applies)."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

from gamecontroller import actions as a
from gamecontroller.referee_view import RobotView

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, robots: dict[str, RobotView]) -> None:
    p = ref.params
    moving = [k for k, r in robots.items() if not ref.penalized(k) and r.alive
              and math.hypot(*r.velocity_field) >= p.still_speed]
    if moving or not robots:
        ref.still_since = None
        return
    if ref.still_since is None:
        ref.still_since = ref.now
    if ref.game.state_time >= p.early_set_after and \
            ref.now - ref.still_since >= p.early_set_still_time:
        ref.apply(a.WaitForSetPlay(), "referee: every robot in position, no more progress")
        ref.still_since = None
