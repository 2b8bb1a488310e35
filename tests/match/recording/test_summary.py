"""The summary is computed from the logged messages and agrees with them."""
from __future__ import annotations

import json

import pytest

from match.messages import Event, RobotState, WorldState
from match.recording.reader import read_log
from match.recording.sample import SampleParams, record_sample_match
from match.recording.schemas import (TOPIC_EVENTS, TOPIC_GC, TOPIC_TEAM_MESSAGES, MatchInfo,
                                     RobotEntry, TeamEntry)
from match.recording.summary import SummaryBuilder, decode_summary
from match.recording.writer import MatchLogWriter, summary_path_for
from match.wifi import LinkCounters, TeamCounters, WifiCounters


@pytest.fixture(scope="module")
def sample(tmp_path_factory):
    path = tmp_path_factory.mktemp("sample") / "match.mcap"
    summary = record_sample_match(path)
    return path, summary, read_log(path)


def test_the_summary_score_equals_the_goal_events_of_the_log(sample):
    path, summary, log = sample
    goals = [m.message for m in log.topic(TOPIC_EVENTS) if m.message.kind == "goal"]
    assert len(goals) == 3                       # the sample's three kicks all went in
    by_team = [sum(1 for g in goals if g.data["team"] == t) for t in (0, 1)]
    assert summary.score == by_team == [2, 1]
    assert [g.sim_time for g in summary.goals] == [g.sim_time for g in goals]
    assert summary.result == "Blue Bots win"
    # the GameController's last packet agrees with the goal events
    assert summary.gc_score == summary.score


def test_the_stored_summary_the_json_beside_the_log_and_a_recomputation_agree(sample):
    path, summary, log = sample
    assert log.stored_summary() == summary
    assert log.recompute_summary() == summary
    beside = summary_path_for(path)
    assert beside.name == "match.summary.json"
    assert decode_summary(beside.read_bytes()) == summary
    assert json.loads(log.metadata["summary"]["json"])["score"] == [2, 1]


def test_summary_counts_penalties_and_team_messages_from_the_log(sample):
    path, summary, log = sample
    assert [(p.team, p.number, p.penalty) for p in summary.penalties] == [(1, 2, "PLAYER_PUSHING")]
    robot = next(r for r in summary.robots if (r.team, r.number) == (1, 2))
    assert robot.time_penalized_s == pytest.approx(2.5, abs=0.01)   # penalty to unpenalize
    records = [m.message for m in log.topic(TOPIC_TEAM_MESSAGES)]
    for counts in summary.team_messages:
        mine = [r for r in records if r.team == counts.team]
        assert counts.sent == len(mine) > 0
        assert counts.delivered == sum(d.fate == "delivered" for r in mine for d in r.deliveries)
        assert counts.lost == sum(d.fate == "lost" for r in mine for d in r.deliveries) > 0
    assert summary.message_counts[TOPIC_GC] == len(log.topic(TOPIC_GC))


def _info() -> MatchInfo:
    return MatchInfo(match_id="m", teams=[TeamEntry(0, 3, "Home", "blue"), TeamEntry(1, 4, "Away", "red")],
                     robots=[RobotEntry(0, 1), RobotEntry(1, 1)])


def _state(t: float, x: float, wifi=None) -> WorldState:
    return WorldState(tick=int(t * 100), sim_time=t, qpos=[], ball_position=(0, 0, 0.05),
                      ball_velocity=(0, 0, 0), wifi=wifi,
                      robots=[RobotState(0, 1, (x, 0.0, 0.0), False, True, False)])


def test_distance_walked_leaves_out_the_referees_carrying():
    b = SummaryBuilder()
    b.add("/match/info", _info())
    t = 0.0
    for i in range(31):                 # walks 1 m in 3 s (0.33 m/s)
        b.add("/world/state", _state(t, i / 30))
        t += 0.1
    b.add("/world/state", _state(t, 4.0))   # carried 3 m to the touch line in one frame
    t += 0.1
    b.add("/world/state", _state(t, 4.2))   # walks on 0.2 m... at 2 m/s: no, also carried
    robot = next(r for r in b.summary().robots if (r.team, r.number) == (0, 1))
    assert robot.distance_walked_m == pytest.approx(1.0, abs=1e-6)


def test_message_counts_come_from_the_wifi_counters_when_the_world_sends_them():
    wifi = WifiCounters(
        teams=[TeamCounters(team=0, sent=10, counted=10, over_budget=2), TeamCounters(team=1, sent=4)],
        links=[LinkCounters(0, 1, 2, sent=10, delivered=7, lost=3, over_budget=2),
               LinkCounters(1, 1, 2, sent=4, delivered=4)])
    b = SummaryBuilder()
    b.add("/match/info", _info())
    b.add("/world/state", _state(1.0, 0.0, wifi))
    counts = {c.team: c for c in b.summary().team_messages}
    assert (counts[0].sent, counts[0].delivered, counts[0].lost, counts[0].over_budget) == (10, 7, 3, 2)
    assert (counts[1].sent, counts[1].delivered, counts[1].lost) == (4, 4, 0)


def test_world_events_and_gamecontroller_events_both_count(tmp_path):
    path = tmp_path / "events.mcap"
    with MatchLogWriter(path, _info()) as w:
        w.event(Event(tick=100, sim_time=1.0, kind="fall", team=0, number=1))          # world
        w.event(Event(tick=150, sim_time=1.5, kind="robot_dead", team=1, number=1))
        w.event(Event(tick=200, sim_time=2.0, kind="penalty",                         # GC
                      data={"robot": "1/1", "penalty": "REQUEST_FOR_PICKUP", "seconds": 45, "reason": "dead"}))
        w.event(Event(tick=300, sim_time=3.0, kind="goal", data={"team": 1, "reason": "x"}))
        w.event(Event(tick=500, sim_time=5.0, kind="unpenalize", data={"robot": "1/1"}))
    summary = read_log(path).summary()
    robots = {(r.team, r.number): r for r in summary.robots}
    assert robots[(0, 1)].falls == 1
    assert robots[(1, 1)].process_deaths == 1
    assert robots[(1, 1)].time_penalized_s == pytest.approx(3.0)
    assert summary.score == [0, 1] and summary.result == "Away win"
    assert summary.penalties[0].duration_s == 45


def test_a_shorter_sample_still_agrees(tmp_path):
    summary = record_sample_match(tmp_path / "short.mcap", SampleParams(seconds=3.5))
    assert summary.score == [1, 1]      # the third kick comes at 4 s: not in a 3.5 s log
    assert read_log(tmp_path / "short.mcap").recompute_summary() == summary


def test_role_changes_in_the_debug_stream_become_events(tmp_path):
    from match.recording.schemas import RobotDebug
    path = tmp_path / "roles.mcap"
    with MatchLogWriter(path, _info()) as w:
        for t, role in ((0.0, "supporter"), (0.1, "supporter"), (0.2, "striker"), (0.3, "striker"),
                        (0.4, "supporter")):
            w.robot_debug(RobotDebug(sim_time=t, team=0, number=1, role=role))
    log = read_log(path)
    changes = [m.message for m in log.topic(TOPIC_EVENTS) if m.message.kind == "role_change"]
    assert [(e.sim_time, e.data["role_from"], e.data["role_to"]) for e in changes] == [
        (0.2, "supporter", "striker"), (0.4, "striker", "supporter")]
    robot = next(r for r in log.summary().robots if (r.team, r.number) == (0, 1))
    assert robot.role_changes == 2


def test_behaviour_changes_become_events_with_their_ticks_and_goalie_figures(tmp_path):
    """The debug stream's changes are exact: events at the robot's tick, goalie state
    shares over PLAYING time, a dive at a shot that no goal follows is a save."""
    from match.recording.schemas import BehaviourChange, RobotDebug
    from match.recording.writer import MatchLogWriter as Writer
    path = tmp_path / "goalie.mcap"
    playing = {"state": "PLAYING", "first_half": True, "teams": []}
    with Writer(path, _info()) as w:
        w.gc_packet(0.0, b"", decoded=playing)
        w.robot_debug(RobotDebug(sim_time=0.0, team=0, number=1, role="goalie", behaviour_state="CoverGoal",
                                 changes=[BehaviourChange(0, 0.0, "role", "", "goalie"),
                                          BehaviourChange(0, 0.0, "state", "", "CoverGoal")]))
        # the ball rolls at the home goal (own goal at -x in the first half) at 1.5 m/s
        w.world_state(WorldState(tick=390, sim_time=3.9, qpos=[], ball_position=(-3.0, 0.1, 0.05),
                                 ball_velocity=(-1.5, 0.0, 0.0), robots=[]))
        w.robot_debug(RobotDebug(sim_time=4.0, team=0, number=1, role="goalie", behaviour_state="Dive",
                                 sub_state="DiveLeft",
                                 changes=[BehaviourChange(397, 3.97, "state", "CoverGoal", "Dive"),
                                          BehaviourChange(397, 3.97, "sub_state", "", "DiveLeft")]))
        w.robot_debug(RobotDebug(sim_time=10.0, team=0, number=1, role="goalie", behaviour_state="Dive"))
        w.gc_packet(10.0, b"", decoded={**playing, "state": "FINISHED"})
    log = read_log(path)
    events = [m.message for m in log.topic(TOPIC_EVENTS) if m.message.kind == "behaviour_change"]
    assert [(e.tick, e.data["what"], e.data["to"]) for e in events] == [
        (0, "state", "CoverGoal"), (397, "state", "Dive"), (397, "sub_state", "DiveLeft")]
    home = log.summary().behaviour[0]
    assert home.goalie_state_share == {"CoverGoal": pytest.approx(0.397), "Dive": pytest.approx(0.603)}
    assert (home.dives, home.saves, home.false_dives) == (1, 1, 0)
