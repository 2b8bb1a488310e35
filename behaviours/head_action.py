"""getHeadAction (seed 5.8): whether the head tracks the ball or looks around to localise.

    meter = HeadActionMeter(HeadActionParams(...))
    action, step = meter.get_head_action(is_lost, my_ball_seen, balls_visible_to_team,
                                         enemy_distances_to_ball, ball_on_our_side, now)

returns "localise" or "track_ball" and the seed step that decided ("5.8.1", "5.8.2",
"5.8.3"). The seed's localiseMeter counts behaviour cycles at 30 fps; here it counts
seconds of sim time (60 of 600 cycles = 2 s of 20 s), so it keeps its meaning at the
behaviour's 100/3 Hz. "In every case above, the localiseMeter is reset to 0": each early
return (steps 1 and 2) resets it. Field players reuse the object with their own numbers.
"""
from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

LOCALISE = "localise"
TRACK_BALL = "track_ball"
LOCALISE_WINDOW = "5.8.3:window"      # the step label of step 3's localise window


@dataclass(frozen=True)
class HeadActionParams:
    min_balls_visible: int = 2            # 5.8 step 1: ballsVisibleToTeam < 2 -> track
    enemy_near_ball: float = 0.9          # m; step 2: an enemy within 900 mm of the ball -> track
    localise_interval: float = 2.0        # s; step 3: LOCALISE_INTERVAL = 60 cycles
    localise_interval_our_side: float = 1.0  # s; 30 cycles when the ball is on our side
    localise_start: float = 4.0           # s; the interval starts after the 120th cycle
    period: float = 20.0                  # s; localiseMeter > 600 cycles -> 0


class HeadActionMeter:
    """getHeadAction with its localiseMeter (seconds)."""
    __slots__ = ("params", "meter", "_last")

    def __init__(self, params: HeadActionParams = HeadActionParams()) -> None:
        self.params = params
        self.meter = 0.0
        self._last: float | None = None

    def reset(self) -> None:
        self.meter = 0.0
        self._last = None

    def get_head_action(self, is_lost: bool, my_ball_seen: bool, balls_visible_to_team: int,
                        enemy_distances_to_ball: Iterable[float], ball_on_our_side: bool,
                        now: float) -> tuple[str, str]:
        p = self.params
        dt = 0.0 if self._last is None else max(0.0, now - self._last)
        self._last = now
        # step 1: three quick terminations
        if is_lost:
            self.meter = 0.0
            return LOCALISE, "5.8.1:lost"
        if not my_ball_seen:
            self.meter = 0.0
            return TRACK_BALL, "5.8.1:not_seen"
        if balls_visible_to_team < p.min_balls_visible:
            self.meter = 0.0
            return TRACK_BALL, "5.8.1:team_sees_few"
        # step 2: an enemy near the ball
        for d in enemy_distances_to_ball:
            if d < p.enemy_near_ball:
                self.meter = 0.0
                return TRACK_BALL, "5.8.2:enemy_near"
        # step 3: the localise window
        self.meter += dt
        interval = p.localise_interval_our_side if ball_on_our_side else p.localise_interval
        if self.meter > p.period:
            self.meter = 0.0
        if p.localise_start < self.meter <= p.localise_start + interval:
            return LOCALISE, LOCALISE_WINDOW
        return TRACK_BALL, "5.8.3:track"
