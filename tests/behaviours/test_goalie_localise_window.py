"""Seed 5.8 step 3 in the goalie: the 60-cycle localise window (2 s of every 20 s) is not
cut by step 1's 30-cycle ball memory (1 s), because the window's look-away does not age
the own ball (behaviours/goalie/ball_memory.py); a moving ball ages as usual."""
import pytest

from behaviours.goalie import Goalie, GoalieParams
from behaviours.goalie.ball_memory import BallMemory
from boards import DIMS, board

P = GoalieParams()
FRAME = 0.03
BALL = (1.5, 0.5)          # on the opponent side: the full 60-cycle window
BALL_OUR_SIDE = (-1.5, 0.5)
TURN_BACK = 0.5            # s after a window before the head sees the ball again


def test_the_seeds_numbers():
    assert P.my_ball_seen_age == pytest.approx(30 / 30)       # 5.8: ball kept 30 cycles
    assert P.head_localise_interval == pytest.approx(60 / 30)  # 5.8 step 3: 60 cycles


def test_memory_does_not_count_window_time():
    m = BallMemory()
    t = 0.0
    while t < 4.0:                      # tracking: seen every frame
        m.update(t, 0.0)
        t += FRAME
    seen_at = t - FRAME
    m.localising = True
    while t < 6.0:                      # the window: unseen
        m.update(t, t - seen_at)
        t += FRAME
    m.update(t, t - seen_at)
    m.localising = False
    assert m.look_away == pytest.approx(t - seen_at, abs=1e-9)
    assert m.effective_age(t - seen_at, moving=False) == pytest.approx(0.0, abs=1e-9)
    later = t + 0.8
    m.update(later, later - seen_at)    # tracking again, not yet seen: ages from the window's end
    assert m.effective_age(later - seen_at, moving=False) == pytest.approx(0.8)
    assert m.effective_age(later - seen_at, moving=True) == pytest.approx(later - seen_at)
    m.update(later + FRAME, 0.0)        # seen again: nothing to discount
    assert m.look_away == 0.0


def test_a_sighting_inside_the_window_restarts_the_discount():
    m = BallMemory()
    m.update(0.0, 0.0)
    m.localising = True
    m.update(1.0, 1.0)
    assert m.look_away == pytest.approx(1.0)
    m.update(2.0, 0.4)                  # seen at 1.6 s, during the window
    assert m.look_away == pytest.approx(0.4)


def _run(goalie, seconds, ball, moving=False):
    """The goalie at camera frames; its ball is unseen while its head localises and for
    TURN_BACK s after; the (time, head action) of every frame."""
    out, t, last_seen, away_until = [], 0.0, 0.0, -1.0
    while t <= seconds + 1e-9:
        seen = t >= away_until
        if seen:
            last_seen = t
        # a teammate sees the ball; the goalie counts in ballsVisibleToTeam while its
        # filter's ball is younger than 1 s (robots/sensing/team_ball.py)
        visible = 1 + (1 if t - last_seen < 1.0 else 0)
        b = board(ball=ball, now=t, visible=visible, ball_age=t - last_seen, ball_moving=moving)
        action = goalie.decide(b).decision.head_action
        if action == "localise":
            away_until = t + FRAME + TURN_BACK
        out.append((t, action))
        t += FRAME
    return out


def _windows(actions):
    spans, start, prev = [], None, None
    for t, a in actions:
        if a == "localise" and start is None:
            start = t
        if a != "localise" and start is not None:
            spans.append((start, prev))
            start = None
        prev = t
    return spans


def test_the_goalie_localises_2_s_of_every_20_s():
    spans = _windows(_run(Goalie(P, DIMS), 45.0, BALL))
    assert len(spans) == 2
    (a0, a1), (b0, b1) = spans
    assert a0 == pytest.approx(4.0, abs=2 * FRAME) and a1 - a0 == pytest.approx(2.0, abs=2 * FRAME)
    assert b0 == pytest.approx(24.0, abs=3 * FRAME) and b1 - b0 == pytest.approx(2.0, abs=2 * FRAME)


def test_half_the_window_with_the_ball_on_our_side():
    spans = _windows(_run(Goalie(P, DIMS), 25.0, BALL_OUR_SIDE))
    assert len(spans) == 1
    assert spans[0][1] - spans[0][0] == pytest.approx(1.0, abs=2 * FRAME)


def test_a_moving_ball_cuts_the_window_after_30_cycles():
    # "unless the ball was moved": a ball in the filter's moving mode ages as usual, so
    # step 1 (not seen: trackBall) ends the window 1 s after the last sighting
    spans = _windows(_run(Goalie(P, DIMS), 12.0, BALL, moving=True))
    assert spans
    assert spans[0][1] - spans[0][0] == pytest.approx(P.my_ball_seen_age, abs=2 * FRAME)
