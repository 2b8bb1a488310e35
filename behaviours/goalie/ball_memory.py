"""isMyBallSeen across getHeadAction's localise window (seed 5.8 step 3).

5.8 step 3 gives the localise window 60 of every 600 cycles ("2 seconds localising out of
every 20 seconds") and notes: "the ball information is kept for 30 cycles in the ball
filter such that the goalie does not lose track of the ball position when localising
unless the ball was moved". Read literally against step 1 ("not isMyBallSeen: trackBall",
resetting the localiseMeter), a 30-cycle memory ends every 60-cycle window after 30
cycles and restarts the meter, so the goalie would localise 1 s of every 5 s, not 2 s of
every 20 s. The reading taken here keeps both of the seed's numbers and its stated
purpose: the 30 cycles of ball memory count the cycles the head is meant to see the ball.
The cycles of the localise window, when the head looks away on purpose, do not age the
own ball for isMyBallSeen: after the window the goalie tracks the ball where it left it
and has the 30 cycles to see it again. "Unless the ball was moved": a ball the filter
holds in its moving mode ages as usual (its kept position is no longer where the ball
is), and a ball the filter drops (seen moved, or missing where it was expected) is
unseen at once.

    memory = BallMemory()
    memory.update(now, ball_age)                # once per decide(), before the conditions
    age = memory.effective_age(ball_age, moving)
    memory.localising = in_window               # getHeadAction's answer, for the next interval
"""
from __future__ import annotations


class BallMemory:
    """The localise-window time (s) since the own ball was last seen: `effective_age` is
    the ball's age without it."""
    __slots__ = ("look_away", "localising", "_last_now", "_last_seen")

    def __init__(self) -> None:
        self.look_away = 0.0
        self.localising = False       # the head is in the localise window until the next update
        self._last_now: float | None = None
        self._last_seen: float | None = None

    def reset(self) -> None:
        self.look_away = 0.0
        self.localising = False
        self._last_now = None
        self._last_seen = None

    def update(self, now: float, ball_age: float) -> None:
        """Advance to `now`. `ball_age`: s since the own ball was last seen (the ball
        filter's); the interval since the previous call counts as window time if
        `localising` was set for it."""
        seen_at = now - ball_age
        prev = self._last_now
        if prev is not None and self.localising:
            if self._last_seen is not None and seen_at > self._last_seen + 1e-9:
                # a sighting since the previous call: only the window time after it counts
                self.look_away = max(0.0, now - max(seen_at, prev))
            else:
                self.look_away += max(0.0, now - prev)
        elif self._last_seen is not None and seen_at > self._last_seen + 1e-9:
            self.look_away = 0.0
        self._last_seen = seen_at
        self._last_now = now

    def effective_age(self, ball_age: float, moving: bool) -> float:
        """The own ball's age for isMyBallSeen: without the window time, unless the filter
        holds the ball as moving."""
        if moving:
            return ball_age
        return max(0.0, ball_age - self.look_away)
