"""Team-play metrics on synthetic role samples."""
import pytest

from behaviours.team.metrics import RoleSample, team_play_metrics


def samples_10hz(team, number, start, end, role, state="playing", ttb=None):
    out, t = [], start
    while t < end - 1e-9:
        out.append((round(t, 3), team, number, role, state) + ((ttb(t) if callable(ttb) else ttb,)
                                                               if ttb is not None else ()))
        t += 0.1
    return out


def test_shares_of_no_and_two_strikers_over_playing_time_only():
    s = []
    s += samples_10hz(0, 2, 0.0, 10.0, "striker")
    s += samples_10hz(0, 2, 10.0, 20.0, "supporter")     # 10..15: none; 15..20: robot 3
    s += samples_10hz(0, 3, 0.0, 15.0, "supporter")
    s += samples_10hz(0, 3, 15.0, 20.0, "striker")
    s += samples_10hz(0, 4, 0.0, 5.0, "striker")         # 0..5: two strikers
    s += samples_10hz(0, 4, 5.0, 20.0, "defender")
    m = team_play_metrics(s, [(0.0, 20.0)])[0]
    assert m.playing_time_s == pytest.approx(20.0)
    assert m.multi_striker_share == pytest.approx(5.0 / 20.0, abs=0.01)
    assert m.no_striker_share == pytest.approx(5.0 / 20.0, abs=0.01)
    assert m.handoffs == 1 and m.handoff_events[0].from_number == 2 and m.handoff_events[0].to_number == 3
    assert m.handoff_events[0].sim_time == pytest.approx(15.0, abs=0.1)
    outside = team_play_metrics(s, [(0.0, 5.0)])[0]     # only the first 5 s count
    assert outside.multi_striker_share == pytest.approx(1.0) and outside.no_striker_share == 0.0


def test_a_robot_that_stops_publishing_has_no_role_after_the_timeout():
    s = samples_10hz(1, 2, 0.0, 5.0, "striker")
    m = team_play_metrics(s, [(0.0, 10.0)], sample_timeout=1.0)[1]
    assert m.no_striker_share == pytest.approx(4.0 / 10.0, abs=0.02)


def test_handoffs_through_stretches_of_none_or_two_count_once_and_teams_apart():
    s = []
    s += samples_10hz(0, 2, 0.0, 4.0, "striker") + samples_10hz(0, 2, 4.0, 12.0, "supporter")
    s += samples_10hz(0, 3, 0.0, 5.0, "supporter") + samples_10hz(0, 3, 5.0, 8.0, "supporter")
    s += samples_10hz(0, 3, 8.0, 12.0, "striker")
    s += samples_10hz(1, 2, 0.0, 12.0, "striker")
    m = team_play_metrics(s, [(0.0, 12.0)])
    assert m[0].handoffs == 1 and m[1].handoffs == 0
    assert m[1].no_striker_share == 0.0 and m[1].multi_striker_share == 0.0


def test_delay_from_the_best_robot_changing_to_it_striking():
    # robot 3 becomes best at t = 10 (its time to ball drops below robot 2's); it strikes at 11.5
    s = []
    s += samples_10hz(0, 2, 0.0, 11.5, "striker", ttb=lambda t: 3.0)
    s += samples_10hz(0, 2, 11.5, 20.0, "supporter", ttb=lambda t: 3.0)
    s += samples_10hz(0, 3, 0.0, 11.5, "supporter", ttb=lambda t: 5.0 if t < 10.0 else 1.0)
    s += samples_10hz(0, 3, 11.5, 20.0, "striker", ttb=lambda t: 1.0)
    s += samples_10hz(0, 1, 0.0, 20.0, "goalie", ttb=lambda t: 0.1)      # the goalie is never "best"
    m = team_play_metrics(s, [(0.0, 20.0)])[0]
    assert m.best_changes == 1 and m.best_missed == 0
    assert m.best_to_striker_delays_s == [pytest.approx(1.5, abs=0.11)]
    assert m.best_to_striker_median_s == pytest.approx(1.5, abs=0.11)


def test_a_best_robot_that_never_strikes_is_missed_and_flickers_are_ignored():
    s = []
    s += samples_10hz(0, 2, 0.0, 20.0, "striker", ttb=lambda t: 3.0)
    # robot 3 best for 0.2 s (a flicker), then best from 10 to 14 without ever striking
    s += samples_10hz(0, 3, 0.0, 20.0, "supporter",
                      ttb=lambda t: 1.0 if (5.0 <= t < 5.2 or 10.0 <= t < 14.0) else 5.0)
    m = team_play_metrics(s, [(0.0, 20.0)])[0]
    assert m.best_missed == 1 and m.best_to_striker_delays_s == [pytest.approx(0.0)]
    assert m.best_changes == 2      # to 3 at 10 s (missed) and back to 2 at 14 s (striking: 0 s)


def test_penalized_robots_are_not_candidates_and_samples_as_structs():
    s = [RoleSample(t / 10, 0, 2, "striker", "playing", 3.0) for t in range(100)]
    s += [RoleSample(t / 10, 0, 3, "none", "penalized", 0.5) for t in range(100)]
    m = team_play_metrics(s, [(0.0, 10.0)])[0]
    assert m.best_changes == 0 and m.best_missed == 0
    with pytest.raises(ValueError, match="resolution"):
        team_play_metrics(s, [(0.0, 1.0)], resolution=0.0)
