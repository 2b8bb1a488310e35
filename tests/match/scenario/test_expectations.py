"""Every expectation kind judged on synthetic recordings (real MCAP logs written with
match/recording/writer.py): each passes where it should and fails, naming the time and
the value, where it should not."""
from __future__ import annotations

import math

import pytest

from match.scenario.expectations import EXPECTATIONS
from scenario_synthetic import Recording, expectation


@pytest.fixture
def rec(tmp_path):
    return Recording(tmp_path / "run.mcap")


def test_every_kind_is_listed():
    assert set(EXPECTATIONS) >= {"state_sequence", "never_state", "state_at", "role_count", "handoff_within",
                                 "ball_outside", "ball_inside", "no_goal", "goal_for", "robot_inside",
                                 "robot_never_outside", "no_penalty", "no_fall", "head_action_share",
                                 "distance_to"}


def goalie_states(rec):
    rec.debug(0.0, 0, 1, state="LostScan")
    rec.debug(1.0, 0, 1, state="CoverGoal",
              changes=[{"tick": 40, "sim_time": 0.4, "what": "state", "old": "LostScan", "new": "ReturnOrigin"},
                       {"tick": 90, "sim_time": 0.9, "what": "state", "old": "ReturnOrigin", "new": "CoverGoal"}])
    rec.debug(2.0, 0, 1, state="Dive", sub_state="DiveLeft",
              changes=[{"tick": 150, "sim_time": 1.5, "what": "state", "old": "CoverGoal", "new": "Dive"},
                       {"tick": 150, "sim_time": 1.5, "what": "sub_state", "old": "", "new": "DiveLeft"}])
    rec.debug(3.0, 0, 1, state="Dive", sub_state="DiveLeft")


def test_state_sequence_passes_and_fails(rec):
    goalie_states(rec)
    tl = rec.timeline()
    ok = expectation({"kind": "state_sequence", "robot": "home/1", "pattern": "^LostScan ReturnOrigin CoverGoal Dive$"})
    v = ok.judge(tl)
    assert v.ok and v.time == pytest.approx(1.5)
    bad = expectation({"kind": "state_sequence", "robot": "home/1", "pattern": "Intercept"}).judge(tl)
    assert not bad.ok
    assert bad.time == pytest.approx(10.0)
    assert "LostScan@0.00 ReturnOrigin@0.40 CoverGoal@0.90 Dive@1.50" == bad.value
    sub = expectation({"kind": "state_sequence", "robot": "home/1", "what": "sub_state", "pattern": "DiveLeft"})
    assert sub.judge(tl).ok
    late = expectation({"kind": "state_sequence", "robot": "home/1", "pattern": "LostScan", "from": 1.0})
    assert not late.judge(tl).ok   # from 1 s on it was CoverGoal, then Dive


def test_never_state_and_state_at(rec):
    goalie_states(rec)
    tl = rec.timeline()
    never = expectation({"kind": "never_state", "robot": "home/1", "state": "Dive"}).judge(tl)
    assert not never.ok and never.time == pytest.approx(1.5) and never.value == "Dive"
    assert expectation({"kind": "never_state", "robot": "home/1", "state": "Intercept"}).judge(tl).ok
    assert expectation({"kind": "never_state", "robot": "home/1", "state": "Dive", "until": 1.4}).judge(tl).ok
    at = expectation({"kind": "state_at", "robot": "home/1", "at": 1.0, "state": "CoverGoal|Anticipate"}).judge(tl)
    assert at.ok
    wrong = expectation({"kind": "state_at", "robot": "home/1", "at": 0.5, "state": "CoverGoal"}).judge(tl)
    assert not wrong.ok and wrong.value == "ReturnOrigin" and wrong.time == 0.5


def test_states_from_samples_without_change_lists(rec):
    for t, s in ((0.0, "A"), (0.1, "A"), (0.2, "B"), (0.3, "C")):
        rec.debug(t, 0, 2, state=s)
    tl = rec.timeline()
    assert expectation({"kind": "state_sequence", "robot": "home/2", "pattern": "^A B C$"}).judge(tl).ok


def test_role_count_allows_short_overlaps_only(rec):
    rec.debug(0.0, 0, 2, role="striker")
    rec.debug(0.0, 0, 3, role="supporter")
    rec.debug(2.0, 0, 3, role="striker")     # overlap from 2.0 ...
    rec.debug(2.3, 0, 2, role="supporter")   # ... to 2.3: short
    rec.debug(5.0, 0, 2, role="striker")     # overlap from 5.0 to the end: long
    tl = rec.timeline()
    short = expectation({"kind": "role_count", "role": "striker", "max": 1, "overlap": 0.5, "until": 4.0}).judge(tl)
    assert short.ok
    long = expectation({"kind": "role_count", "role": "striker", "max": 1, "overlap": 0.5}).judge(tl)
    assert not long.ok and long.time == pytest.approx(5.0) and long.value.startswith("2 strikers")
    none = expectation({"kind": "role_count", "role": "goalie", "min": 1}).judge(tl)
    assert not none.ok and none.time == 0.0


def test_handoff_within(rec):
    rec.debug(0.0, 0, 2, role="striker")
    rec.debug(0.0, 0, 3, role="supporter")
    rec.debug(3.0, 0, 3, role="striker")
    tl = rec.timeline()
    assert expectation({"kind": "handoff_within", "robot": "home/3", "previous": "home/2", "after": 1.0,
                        "within": 2.5}).judge(tl).ok
    slow = expectation({"kind": "handoff_within", "robot": "home/3", "after": 1.0, "within": 1.5}).judge(tl)
    assert not slow.ok and slow.time == pytest.approx(2.5) and "supporter" in slow.value
    wrong_giver = expectation({"kind": "handoff_within", "robot": "home/3", "previous": "home/1",
                               "within": 5.0}).judge(tl)
    assert not wrong_giver.ok and "home/1" in wrong_giver.value


def rolling_ball(t):   # from the own goal area (x -4.2) out along +x at 0.3 m/s
    return (-4.2 + 0.3 * t, 0.0)


def test_ball_outside_and_inside(rec):
    rec.track(0.0, 10.0, rolling_ball)
    tl = rec.timeline()
    out = expectation({"kind": "ball_outside", "region": "own_goal_area", "by": 5.0, "until": 10.0}).judge(tl)
    assert out.ok
    early = expectation({"kind": "ball_outside", "region": "own_goal_area", "by": 0.5}).judge(tl)
    assert not early.ok and early.time == pytest.approx(0.5, abs=0.04) and "inside own_goal_area" in early.value
    inside = expectation({"kind": "ball_inside", "region": "own_penalty_area", "by": 1.0, "until": 10.0}).judge(tl)
    assert not inside.ok   # it leaves the penalty area (x -2.825) at 4.58 s
    assert 4.5 < inside.time < 4.65
    rect = expectation({"kind": "ball_inside", "region": "rectangle", "rect": [-4.0, -0.5, -1.0, 0.5], "by": 3.0})
    assert rect.judge(tl).ok


def test_away_frame_flips_the_regions(rec):
    rec.track(0.0, 1.0, lambda t: (4.2, 0.0))    # in the goal area at +x: away's own
    tl_home, = [rec.timeline(frame_team=0)]
    from match.recording.reader import read_log
    from match.scenario.timeline import timeline_of
    from field.presets import preset
    tl_away = timeline_of(read_log(rec.path), preset("current"), 1)
    e = expectation({"kind": "ball_inside", "region": "own_goal_area", "by": 1.0})
    assert not e.judge(tl_home).ok
    assert e.judge(tl_away).ok


def test_goals(rec):
    rec.event(4.0, "goal", team=0, score_home=1, score_away=0)
    tl = rec.timeline()
    no = expectation({"kind": "no_goal"}).judge(tl)
    assert not no.ok and no.time == 4.0 and "goal by home" in no.value
    assert expectation({"kind": "no_goal", "team": "away"}).judge(tl).ok
    assert expectation({"kind": "goal_for", "team": "home", "by": 5.0}).judge(tl).ok
    late = expectation({"kind": "goal_for", "team": "home", "by": 3.0}).judge(tl)
    assert not late.ok and late.time == 3.0 and late.value.startswith("0 goals")
    assert not expectation({"kind": "goal_for", "team": "home", "count": 2}).judge(tl).ok


def walker(t):
    return {(0, 1): (-4.3 + 0.1 * t, 0.0, 0.0)}


def test_robot_inside_and_never_outside(rec):
    rec.track(0.0, 10.0, lambda t: (0.0, 0.0), walker)
    tl = rec.timeline()
    assert expectation({"kind": "robot_inside", "robot": "home/1", "region": "own_goal_area", "by": 2.0}).judge(tl).ok
    out = expectation({"kind": "robot_never_outside", "robot": "home/1", "region": "own_goal_area"}).judge(tl)
    assert not out.ok and 4.2 < out.time < 4.3 and "outside own_goal_area" in out.value
    assert expectation({"kind": "robot_never_outside", "robot": "home/1", "region": "own_goal_area",
                        "until": 4.0}).judge(tl).ok
    gone = expectation({"kind": "robot_inside", "robot": "home/2", "region": "field", "by": 1.0}).judge(tl)
    assert not gone.ok and "not in the world state" in gone.value


def test_no_penalty_and_no_fall(rec):
    rec.event(2.0, "penalty", robot="1/2", penalty="ILLEGAL_POSITION", reason="illegal defender")
    rec.event(3.0, "fall", robot_team=0, robot_number=1)
    tl = rec.timeline()
    pen = expectation({"kind": "no_penalty"}).judge(tl)
    assert not pen.ok and pen.time == 2.0 and pen.value.startswith("away/2 penalized: illegal_position")
    assert expectation({"kind": "no_penalty", "team": "home"}).judge(tl).ok
    assert expectation({"kind": "no_penalty", "robot": "away/2", "penalty": "player_pushing"}).judge(tl).ok
    fall = expectation({"kind": "no_fall", "team": "home"}).judge(tl)
    assert not fall.ok and fall.time == 3.0 and fall.value == "home/1 fell"
    assert expectation({"kind": "no_fall", "robot": "home/2"}).judge(tl).ok
    assert expectation({"kind": "no_fall", "until": 2.5}).judge(tl).ok


def test_head_action_share(rec):
    rec.debug(0.0, 0, 1, head_action="track_ball")
    rec.debug(6.0, 0, 1, head_action="scan")
    tl = rec.timeline()
    share = expectation({"kind": "head_action_share", "robot": "home/1", "action": "track_ball", "min": 0.5})
    v = share.judge(tl)
    assert v.ok and "0.60" in v.value
    more = expectation({"kind": "head_action_share", "robot": "home/1", "action": "track_ball", "min": 0.7}).judge(tl)
    assert not more.ok and more.time == 10.0
    assert not expectation({"kind": "head_action_share", "robot": "home/1", "action": "scan",
                            "max": 0.3}).judge(tl).ok


def test_distance_to_point_and_pose(rec):
    rec.track(0.0, 10.0, lambda t: (0.0, 0.0), walker)
    tl = rec.timeline()
    assert expectation({"kind": "distance_to", "robot": "home/1", "point": [-4.0, 0.0], "tolerance": 0.05,
                        "by": 3.0}).judge(tl).ok
    far = expectation({"kind": "distance_to", "robot": "home/1", "point": [-4.0, 0.0], "tolerance": 0.2,
                       "by": 3.0, "until": 6.0}).judge(tl)
    assert not far.ok and far.time > 4.9 and "m from (-4.00, 0.00)" in far.value
    turned = expectation({"kind": "distance_to", "robot": "home/1", "pose": [-4.0, 0.0, math.pi / 2],
                          "tolerance": 0.1, "by": 3.0}).judge(tl)
    assert not turned.ok and "heading off by 1.57" in turned.value


def test_event_count(rec):
    rec.event(1.0, "director", action="kick_ball")
    rec.event(2.0, "director", action="kick_ball")
    tl = rec.timeline()
    assert expectation({"kind": "event_count", "event": "director", "min": 2, "max": 2}).judge(tl).ok
    over = expectation({"kind": "event_count", "event": "director", "max": 1}).judge(tl)
    assert not over.ok and over.time == 2.0


def test_event_count_of_a_kind_not_in_the_log_names_the_kinds_it_holds(rec):
    rec.event(1.0, "director", action="kick_ball")
    rec.event(2.0, "fall")
    verdict = expectation({"kind": "event_count", "event": "falls"}).judge(rec.timeline())
    assert not verdict.ok and "0 falls events" in verdict.value and "director, fall" in verdict.value
