"""The test director applies each planned action once, at its tick, through the world's
hands, the WiFi emulator or the operator interface, and logs each as an event."""
from __future__ import annotations

import pytest

from match.scenario.director import Director, DirectorError
from match.scenario.plan import PlannedAction, ScenarioPlan
from match.world.ids import RobotId


class FakeWorld:
    def __init__(self):
        self.calls = []

    def kick_ball(self, v):
        self.calls.append(("kick_ball", v))

    def place_ball(self, xy, v):
        self.calls.append(("place_ball", xy, v))
        return xy

    def place_robot(self, rid, pose):
        self.calls.append(("place_robot", rid, pose))
        return pose

    def push_robot(self, rid, v):
        self.calls.append(("push_robot", rid, v))


class FakeWifi:
    def __init__(self):
        self.set = []

    def set_link_params(self, params, team):
        self.set.append((params, team))


def director(actions, gc_start=(), operator=None, velocity=(0.0, 0.0)):
    world, wifi, events, killed = FakeWorld(), FakeWifi(), [], []
    sent = []

    def op(fields):
        sent.append(fields)
        return (operator or (lambda f: (True, "applied")))(fields)

    d = Director(ScenarioPlan(name="t", ball_velocity=velocity, gc_start=list(gc_start), actions=actions),
                 world, wifi, op, lambda kind, rid, data: events.append((kind, rid, data)),
                 lambda rid, reason: killed.append(rid))
    return d, world, wifi, events, killed, sent


def test_actions_apply_once_at_their_tick():
    actions = [PlannedAction(tick=200, at=2.0, kind="kick_ball", xy=(-1.5, 0.2)),
               PlannedAction(tick=100, at=1.0, kind="place_robot", robot=(0, 1), pose=(-4.0, 0.0, 0.0)),
               PlannedAction(tick=100, at=1.0, kind="push_robot", robot=(1, 2), xy=(0.5, 0.0))]
    d, world, _, events, _, _ = director(actions)
    d.start()
    for k in range(99):
        d.before_tick(k)
    assert world.calls == []
    d.before_tick(100)
    d.before_tick(100)
    assert world.calls == [("place_robot", RobotId(0, 1), (-4.0, 0.0, 0.0)), ("push_robot", RobotId(1, 2), (0.5, 0.0))]
    d.before_tick(250)   # a late tick still gets what was due
    assert world.calls[-1] == ("kick_ball", (-1.5, 0.2))
    assert [e[2]["action"] for e in events] == ["place_robot", "push_robot", "kick_ball"]
    assert all(e[0] == "director" and "reason" in e[2] for e in events)


def test_start_sets_the_ball_moving_and_the_gamecontroller_state():
    start = [{"action": "state", "state": "standby"}, {"action": "state", "state": "ready"}]
    d, world, _, events, _, sent = director([], gc_start=start, velocity=(1.0, 0.0))
    d.start()
    assert world.calls == [("kick_ball", (1.0, 0.0))]
    assert [f["state"] for f in sent] == ["standby", "ready"]
    assert all(f["reason"].startswith("scenario 't'") for f in sent)


def test_operator_actions_kill_and_wifi():
    actions = [PlannedAction(tick=1, at=0.01, kind="penalize", robot=(1, 2),
                             operator={"action": "penalize", "team": 1, "number": 2, "penalty": "manual"}),
               PlannedAction(tick=2, at=0.02, kind="kill_robot", robot=(0, 3)),
               PlannedAction(tick=3, at=0.03, kind="set_wifi", team=0,
                             wifi={"loss_model": "bernoulli", "loss": 0.5, "burst": 1.0,
                                   "latency_ticks": 0, "jitter_ticks": 0})]
    d, _, wifi, events, killed, sent = director(actions, operator=lambda f: (False, "not legal"))
    d.before_tick(5)
    assert sent[0]["action"] == "penalize" and sent[0]["number"] == 2
    assert killed == [RobotId(0, 3)]
    params, team = wifi.set[0]
    assert params.loss == 0.5 and team == 0
    kinds = [e[0] for e in events]
    assert "director_refused" in kinds   # the GameController's refusal is logged
    penalize = next(e for e in events if e[0] == "director" and e[2]["action"] == "penalize")
    assert penalize[2]["ok"] is False and penalize[2]["answer"] == "not legal"


def test_an_unanswered_operator_is_an_error_after_its_wait():
    def silent(fields):
        raise LookupError("nobody answered")
    actions = [PlannedAction(tick=0, at=0.0, kind="set_state", operator={"action": "state", "state": "set"})]
    d = Director(ScenarioPlan(name="t", actions=actions), FakeWorld(), FakeWifi(), silent,
                 lambda *a: None, lambda *a: None)
    with pytest.raises(DirectorError, match="nobody answered"):
        d._operate({"action": "state", "state": "set"}, "test", wait=0.0)
