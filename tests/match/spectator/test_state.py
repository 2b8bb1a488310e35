"""The spectator's state: team messages from the WiFi counters, snapshots by time."""
from __future__ import annotations

from match.messages import RobotState, WorldState
from match.spectator.state import LiveMailbox, messages_from_wifi
from match.recording.schemas import encode_msgpack
from match.world.wifi import LinkCounters, TeamCounters, WifiCounters


def counters(delivered: int, lost: int, over: int = 0) -> WifiCounters:
    return WifiCounters(teams=[TeamCounters(team=0, sent=delivered + lost)],
                        links=[LinkCounters(0, 1, 2, sent=delivered + lost, delivered=delivered,
                                            lost=lost, over_budget=over),
                               LinkCounters(0, 2, 1, sent=3, delivered=3)])


def test_team_messages_are_read_from_counter_deltas():
    assert messages_from_wifi(None, counters(5, 1), 1.0) == []       # no news on the first frame
    records = messages_from_wifi(counters(5, 1), counters(6, 2, over=1), 1.1)
    assert len(records) == 1
    r = records[0]
    assert (r.team, r.sender, r.sim_time) == (0, 1, 1.1)
    assert sorted(d.fate for d in r.deliveries) == ["delivered", "lost", "over_budget"]
    assert {d.receiver for d in r.deliveries} == {2}
    assert messages_from_wifi(counters(6, 2), counters(6, 2), 1.2) == []


def test_live_mailbox_keeps_only_the_newest_world_state():
    box = LiveMailbox()
    for tick in range(10):
        box.put_world(encode_msgpack(WorldState(
            tick=tick, sim_time=tick * 0.01, qpos=[], ball_position=(0, 0, 0), ball_velocity=(0, 0, 0),
            robots=[RobotState(0, 1, (0, 0, 0), False, True, False)], wifi=counters(tick, 0))))
    snap = box.snapshot()
    assert snap.world.tick == 9 and box.dropped_world == 9 and box.received_world == 10
    box.put_world(encode_msgpack(WorldState(
        tick=10, sim_time=0.1, qpos=[], ball_position=(0, 0, 0), ball_velocity=(0, 0, 0),
        robots=[], wifi=counters(11, 0))))
    snap = box.snapshot()
    assert [d.fate for m in snap.messages for d in m.deliveries] == ["delivered"]
    box.put_world(b"\xc1")             # never a valid msgpack byte
    assert box.snapshot().world.tick == 10 and box.decode_errors == {"world/state": 1}
