import numpy as np
import pytest

from match.world.wifi import LinkParams, WifiConfigError, WifiEmulator, WifiParams, message_budget

TEAMS = {0: [1, 2, 3], 1: [1, 2, 3]}


def _run(params: WifiParams, ticks: int, seed: int = 7, members=TEAMS, counted=True):
    wifi = WifiEmulator(params, members, seed)
    received: dict = {}
    for k in range(ticks):
        for (team, receiver), msgs in wifi.due(k).items():
            received.setdefault((team, receiver), []).extend(msgs)
        for team, numbers in members.items():
            for n in numbers:
                wifi.send(k, team, n, bytes([team, n]) + k.to_bytes(4, "little"), counted=counted)
    return wifi, received


def _fraction(wifi, team=None):
    links = [c for (t, _, _), c in ((k, l.counters) for k, l in wifi.links.items()) if team is None or t == team]
    sent = sum(c.sent for c in links)
    return sum(c.delivered for c in links) / sent, sent


def test_no_loss_delivers_every_message_to_every_teammate_next_tick():
    wifi, received = _run(WifiParams(), 10)
    assert len(received[(0, 1)]) == 2 * 9  # from 2 teammates, ticks 0..8 due by tick 9
    assert received[(0, 1)][0] == bytes([0, 2]) + (0).to_bytes(4, "little")
    assert all(c.lost == 0 for c in (l.counters for l in wifi.links.values()))


def test_loss_one_delivers_nothing():
    wifi, received = _run(WifiParams(default=LinkParams("bernoulli", 1.0)), 50)
    assert received == {}
    assert _fraction(wifi)[0] == 0.0


def test_bernoulli_point_three_delivers_seventy_percent_over_2000_messages():
    wifi, _ = _run(WifiParams(default=LinkParams("bernoulli", 0.3)), 334)
    fraction, sent = _fraction(wifi, team=0)
    assert sent >= 2000
    assert abs(fraction - 0.7) <= 0.03


def test_gilbert_elliott_loses_in_bursts_of_the_asked_mean_length():
    wifi = WifiEmulator(WifiParams(default=LinkParams("gilbert", 0.3, burst=4.0)), {0: [1, 2]}, seed=3)
    link = wifi.links[(0, 1, 2)]
    lost = [link.lost() for _ in range(40000)]
    runs, current = [], 0
    for x in lost:
        if x:
            current += 1
        elif current:
            runs.append(current)
            current = 0
    assert abs(np.mean(lost) - 0.3) < 0.02
    assert abs(np.mean(runs) - 4.0) < 0.3


def test_per_team_and_per_link_models_override_the_default():
    params = WifiParams(default=LinkParams("bernoulli", 1.0), per_team={1: LinkParams()},
                        per_link={(0, 1, 2): LinkParams()})
    wifi, received = _run(params, 20)
    assert len(received[(1, 1)]) == 2 * 19          # team 1: no loss
    assert received[(0, 2)] and all(m[1] == 1 for m in received[(0, 2)])  # only 1 -> 2 gets through
    assert (0, 3) not in received


def test_latency_and_jitter_delay_messages_by_that_many_ticks():
    wifi = WifiEmulator(WifiParams(default=LinkParams(latency_ticks=3, jitter_ticks=2)), {0: [1, 2]}, seed=1)
    wifi.send(10, 0, 1, b"a")
    arrivals = [k for k in range(10, 20) if wifi.due(k)]
    assert len(arrivals) == 1 and 14 <= arrivals[0] <= 16


def test_links_are_seeded_from_the_match_seed():
    a, ra = _run(WifiParams(default=LinkParams("bernoulli", 0.5)), 100, seed=11)
    b, rb = _run(WifiParams(default=LinkParams("bernoulli", 0.5)), 100, seed=11)
    c, rc = _run(WifiParams(default=LinkParams("bernoulli", 0.5)), 100, seed=12)
    assert ra == rb and ra != rc


def test_budget_counts_every_sent_message_and_flags_the_excess():
    wifi, _ = _run(WifiParams(budget=100), 40)
    team = wifi.teams[0]
    assert team.sent == team.counted == 3 * 40
    assert team.over_budget == 3 * 40 - 100 and team.remaining == -20
    assert sum(l.counters.over_budget for k, l in wifi.links.items() if k[0] == 0) == 2 * 20
    idle, _ = _run(WifiParams(budget=100), 40, counted=False)
    assert idle.teams[0].counted == 0 and idle.teams[0].over_budget == 0


def test_oversize_messages_are_counted_and_not_delivered():
    wifi = WifiEmulator(WifiParams(), {0: [1, 2]}, seed=1)
    wifi.send(0, 0, 1, b"x" * 129)
    assert wifi.teams[0].oversize == 1 and wifi.due(5) == {}


def test_budget_grows_sixty_a_extra_minute():
    assert message_budget(1200, 60, extra_minutes=5) == 1500
    assert message_budget(None, 0) is None


@pytest.mark.parametrize("kw, message", [
    (dict(loss_model="lossy"), "loss_model: 'lossy'; allowed: none, bernoulli, gilbert"),
    (dict(loss_model="bernoulli", loss=1.5), "packet_loss: 1.5; allowed: 0..1"),
    (dict(loss_model="none", loss=0.2), "with loss_model 'none'; allowed: 0"),
    (dict(loss_model="gilbert", loss=0.9, burst=2.0), "burst: 2.0 with packet_loss 0.9; allowed: >= 9"),
    (dict(latency_ticks=-1), "latency_ticks: -1; allowed: integer 0..1000"),
])
def test_bad_link_parameters_name_field_value_and_allowed(kw, message):
    with pytest.raises(WifiConfigError, match=message.replace("(", "\\(")):
        LinkParams(**kw)
