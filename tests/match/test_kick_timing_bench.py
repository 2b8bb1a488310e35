"""`python -m match.bench kick_timing`: kick trials of the frozen and the shipped kick frames
on the motion harness, from standing and from a stopped walk."""
import pytest

from match.bench import kick_timing
from robots.motion import engine as motion_engine


def test_the_shipped_kick_reaches_the_ball_sooner_than_the_frozen_one_and_as_hard():
    variants = kick_timing.variants()
    old = kick_timing.trial(variants["old"], "stand", "right", 0.0, 0.0, 0.17, 0.05)
    new = kick_timing.trial(variants["new"], "stand", "right", 0.0, 0.0, 0.17, 0.05)
    for t in (old, new):
        assert not t["fell"] and not t["touched_before_motion"]
        assert t["ball_speed_mps"] > 1.8
        assert abs(t["direction_error_deg"]) < 5.0
    assert old["motion_to_contact_s"] > 1.0
    assert new["motion_to_contact_s"] <= 0.8
    assert new["ball_speed_mps"] >= old["ball_speed_mps"] - 0.05


def test_a_kick_after_a_walk_waits_for_the_walk_to_stop_and_the_ball_is_put_down_then():
    t = kick_timing.trial(kick_timing.variants()["new"], "forward", "left", 2.1, 1.7, 0.17, 0.05)
    assert not t["fell"]
    assert t["request_to_stopped_s"] > 0.2                  # the walk took steps to stop
    assert t["request_to_motion_s"] >= t["request_to_stopped_s"] + 0.2   # then the settle wait
    assert t["request_to_contact_s"] == pytest.approx(t["request_to_motion_s"] + t["motion_to_contact_s"])
    assert t["ball_speed_mps"] > 1.5


def test_the_old_variant_sets_the_settle_constants_only_while_it_runs():
    saved = (motion_engine.KICK_SETTLE_RATE, motion_engine.KICK_SETTLE_TIME, motion_engine.KICK_MAX_WAIT)
    with kick_timing._settle((9.0, 8.0, 7.0)):
        assert (motion_engine.KICK_SETTLE_RATE, motion_engine.KICK_SETTLE_TIME, motion_engine.KICK_MAX_WAIT) == (9.0, 8.0, 7.0)
    assert (motion_engine.KICK_SETTLE_RATE, motion_engine.KICK_SETTLE_TIME, motion_engine.KICK_MAX_WAIT) == saved


def test_summary_counts_falls_and_spreads_only_the_measured_values():
    rows = [{"fell": True, "touched_before_motion": False, "request_to_stopped_s": 0.0, "request_to_motion_s": 0.3,
             "motion_to_contact_s": None, "request_to_contact_s": None, "ball_speed_mps": 0.0,
             "direction_error_deg": None, "torso_peak_pitch_deg": 30.0, "torso_peak_roll_deg": 40.0, "turned_deg": 20.0},
            {"fell": False, "touched_before_motion": False, "request_to_stopped_s": 0.5, "request_to_motion_s": 1.0,
             "motion_to_contact_s": 0.7, "request_to_contact_s": 1.7, "ball_speed_mps": 2.0,
             "direction_error_deg": -3.0, "torso_peak_pitch_deg": 6.0, "torso_peak_roll_deg": 4.0, "turned_deg": -5.0}]
    s = kick_timing.summarise(rows)
    assert s["trials"] == 2 and s["falls"] == 1 and s["no_contact"] == 1
    assert s["motion_to_contact_s"] == {"n": 1, "median": 0.7, "min": 0.7, "max": 0.7}
    assert s["abs_direction_error_deg"]["max"] == 3.0
    assert s["torso_peak_roll_deg"]["max"] == 40.0


def test_an_unknown_variant_is_refused(capsys):
    with pytest.raises(SystemExit):
        kick_timing.main(["--variants", "old,fast"])
    assert "--variants: 'fast'; allowed: old, new, new_frames_old_settle" in capsys.readouterr().err
