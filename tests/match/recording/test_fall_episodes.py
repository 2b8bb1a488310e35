"""Fall episodes from a match's world states and penalties (match/recording/fall_episodes.py)."""
import pytest

from match.recording.fall_episodes import episodes, figures


def states(down_spans, end, dt=0.1, robot="0/2"):
    """World states every dt with `robot` fallen inside the (start, stop) spans."""
    out = []
    for i in range(round(end / dt) + 1):
        t = round(i * dt, 6)
        out.append((t, {robot: any(a <= t < b for a, b in down_spans)}))
    return out


def test_a_refall_inside_two_seconds_is_the_same_episode():
    eps = episodes(states([(1.0, 4.0), (5.0, 8.0)], 20.0), [])
    assert len(eps) == 1 and eps[0].outcome == "up"
    assert eps[0].start == pytest.approx(1.0) and eps[0].duration == pytest.approx(7.0)
    two = episodes(states([(1.0, 4.0), (6.5, 8.0)], 20.0), [])     # up 2.5 s between: two
    assert [e.outcome for e in two] == ["up", "up"]


def test_the_twenty_second_rule_and_other_penalties_end_an_episode():
    eps = episodes(states([(1.0, 30.0)], 40.0), [(21.0, "0/2", "INACTIVE_PLAYER")])
    assert [(e.outcome, round(e.duration, 1)) for e in eps] == [("removed", 20.0)]
    eps = episodes(states([(1.0, 30.0)], 40.0), [(5.0, "0/2", "PLAYER_PUSHING")])
    assert [e.outcome for e in eps] == ["penalized"]


def test_falls_while_penalized_do_not_count_until_the_robot_returns():
    # removed at 5 s, lying at the touch line until 30 s; back in play at 25 s, still down
    eps = episodes(states([(10.0, 30.0)], 40.0), [(5.0, "0/2", "INACTIVE_PLAYER"), (25.0, "0/2", "NONE")])
    assert len(eps) == 1 and eps[0].start == pytest.approx(25.0) and eps[0].duration == pytest.approx(5.0)


def test_share_leaves_out_an_open_episode_too_short_to_judge():
    eps = episodes(states([(1.0, 3.0), (30.0, 70.0)], 60.0), [])
    f = figures(eps, 60.0)
    assert f["episodes"] == 2 and f["open"] == 1 and f["judged"] == 2    # open 30 s: judged
    assert f["up_within_20s"] == 1 and f["share_up_within_20s"] == pytest.approx(0.5)
    short = figures(episodes(states([(1.0, 3.0), (50.0, 70.0)], 60.0), []), 60.0)
    assert short["judged"] == 1 and short["share_up_within_20s"] == pytest.approx(1.0)
