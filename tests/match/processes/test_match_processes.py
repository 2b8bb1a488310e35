"""Whole matches with real processes and real zenoh sessions."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import msgspec
import pytest

from match.conductor import Conductor, PortInUse
from match_harness import (MatchThread, Observer, alive, descendants, make_config, read_events,
                           start_cli_match)
from robots.comm import team_message
from robots.interface import ActuatorFrame, encode

TICK = 0.01


@pytest.mark.long
def test_2v2_match_runs_to_its_end_and_stops_every_process(tmp_path, long_factor):
    sim = round(30.0 * long_factor, 2)
    conf = make_config(tmp_path, "m2v2", match={"players": 2, "half_length": sim / 2, "max_sim_time": sim})
    match = MatchThread(conf, gc=True).start()
    res = match.join(timeout=60 + 20 * sim)
    r = res.result
    assert not res.error and not res.interrupted
    assert r["ticks"] == round(sim / TICK) and r["sim_time"] == pytest.approx(sim)
    assert r["deaths"] == 0 and r["rejected_total"] == 0
    assert match.all_children_exited()
    assert [p for p in descendants(os.getpid()) if alive(p)] == []
    assert "result: home (team 1, blue) 0 : 0 away (team 2, red)" in match.out.getvalue()
    kinds = [e["kind"] for e in read_events(res.event_log)]
    assert kinds[0] == "match_start" and kinds[-1] == "match_end"
    assert "state" in kinds  # the GameController took part: its state changes are in the log
    assert r["state"] in ("STANDBY", "READY", "SET", "PLAYING", "FINISHED")


def test_wifi_loss_and_budget_through_real_processes(tmp_path):
    """3v3, every robot sends a team message every tick. Team 0: Bernoulli 0.3 on every
    link; team 1: player 1's links lose everything, the others lose nothing. Garbage
    frames injected on the bus are rejected and the match goes on."""
    ticks = 340  # team 0: 6 links x 340 messages > 2000
    conf = make_config(tmp_path, "mwifi", match={"players": 3, "max_sim_time": ticks * TICK},
                       robots={"team_message_interval": TICK},
                       wifi={"loss_model": "bernoulli", "packet_loss": 0.3, "budget": 100000,
                             "team": {"1": {"packet_loss": 0.0}},
                             "link": [{"team": 1, "sender": 1, "receiver": 2, "packet_loss": 1.0},
                                      {"team": 1, "sender": 1, "receiver": 3, "packet_loss": 1.0}]})
    match = MatchThread(conf).start()
    obs = Observer(conf, extra_keys=("robot/*/*/in/team", "robot/*/*/out/team"))
    try:
        obs.wait_event("match_start", timeout=120)
        bad = obs.session.declare_publisher(obs.keys.robot_out(0, 1, "actuators"))
        bad.put(b"\xc1garbage")
        bad.put(encode(ActuatorFrame(tick=10**6, joint_target=[0.0] * 25, joint_stiffness=[1.0] * 25)))
        bad.put(encode(ActuatorFrame(tick=0, joint_target=[0.0] * 24, joint_stiffness=[1.0] * 24)))
        res = match.join(timeout=240)
        time.sleep(0.2)
    finally:
        obs.close()
    r = res.result
    assert r["ticks"] == ticks
    # what the test saw on the wire
    received: dict[tuple[int, int, int], int] = {}   # (team, sender, receiver) -> count
    for key, payload in obs.samples["robot/*/*/in/team"]:
        team, receiver = (int(x) for x in key.split("/robot/")[1].split("/")[:2])
        sender = team_message.decode(payload).player_number
        received[(team, sender, receiver)] = received.get((team, sender, receiver), 0) + 1
    sent_by: dict[tuple[int, int], int] = {}
    for key, _ in obs.samples["robot/*/*/out/team"]:
        team, number = (int(x) for x in key.split("/robot/")[1].split("/")[:2])
        sent_by[(team, number)] = sent_by.get((team, number), 0) + 1
    links = {(l["team"], l["sender"], l["receiver"]): l for l in r["wifi"]["links"]}
    teams = {t["team"]: t for t in r["wifi"]["teams"]}
    # loss 1.0: nothing arrives; loss 0.0: everything
    assert received.get((1, 1, 2), 0) == 0 and received.get((1, 1, 3), 0) == 0
    assert links[(1, 1, 2)]["sent"] == sent_by[(1, 1)] > 300 and links[(1, 1, 2)]["delivered"] == 0
    for s, rcv in ((2, 1), (2, 3), (3, 1), (3, 2)):
        assert links[(1, s, rcv)]["lost"] == 0
        assert received[(1, s, rcv)] == links[(1, s, rcv)]["delivered"]
        assert sent_by[(1, s)] - received[(1, s, rcv)] <= 2  # the last tick's messages are still in flight
    # loss 0.3 over more than 2000 messages: 70 % arrive
    team0 = [links[k] for k in links if k[0] == 0]
    sent0 = sum(l["sent"] for l in team0)
    seen0 = sum(v for k, v in received.items() if k[0] == 0)
    assert sent0 >= 2000
    assert abs(seen0 / sent0 - 0.7) <= 0.03
    # the budget count is the number of messages the robots sent
    for team in (0, 1):
        assert teams[team]["counted"] == teams[team]["sent"] == sum(v for k, v in sent_by.items() if k[0] == team)
    # garbage was rejected with its reason, and the match went on
    reasons = [e["data"]["reason"] for e in read_events(res.event_log) if e["kind"] == "frame_rejected"]
    assert any("undecodable" in x for x in reasons)
    assert any(x.startswith("tick: 1000000; allowed:") for x in reasons)
    assert any("joint_target: 24 values; allowed: 25" in x for x in reasons)
    assert r["deaths"] == 0


def test_killed_robot_goes_limp_the_others_play_on_and_it_is_restarted(tmp_path):
    conf = make_config(tmp_path, "mkill", match={"players": 2, "max_sim_time": 300.0,
                                                 "dead_timeout": 0.5, "restart": True})
    match = MatchThread(conf, gc=True).start()
    obs = Observer(conf)
    try:
        # world states, not the match_start event: the robots can be up (and the match
        # started) before this observer's subscription has reached the world
        deadline = time.monotonic() + 120.0
        while not obs.states or obs.states[-1].sim_time < 0.5:
            assert time.monotonic() < deadline, "no world state past 0.5 s of the match within 120 s"
            time.sleep(0.05)
        victim = match.conductor.children["robot-t0p2"]
        old_pid = victim.proc.pid
        os.killpg(old_pid, signal.SIGKILL)
        dead = obs.wait_event("robot_dead", timeout=30, team=0, number=2)
        revived = obs.wait_event("robot_revived", timeout=240, team=0, number=2)  # a busy machine restarts slowly
        tick_revived = revived.tick
        while obs.states[-1].tick < tick_revived + 100:
            time.sleep(0.05)
        match.conductor.request_stop()
        res = match.join(timeout=60)
    finally:
        obs.close()
    assert victim.restarts == 1 and victim.proc.pid != old_pid
    while_dead = [s for s in obs.states if dead.tick < s.tick < tick_revived]
    # the match went on while the robot was dead: the world stepped on, and was seen doing
    # so (how many states fall in the gap depends on how fast the conductor restarts it)
    assert tick_revived - dead.tick >= 2 and while_dead
    mine = [next(x for x in s.robots if (x.team, x.number) == (0, 2)) for s in while_dead]
    others = [[x for x in s.robots if (x.team, x.number) != (0, 2)] for s in while_dead]
    assert all(m.limp and not m.alive for m in mine)
    assert all(x.alive for row in others for x in row)
    # limp joints: the robot sags under its own weight (torso height from the world's qpos)
    from match.world.server import build_world
    model = build_world(conf).model
    z = model.jnt_qposadr[model.body("t0p2/torso").jntadr[0]] + 2
    # from the last state before it died to the first after it was revived (whose motion
    # has not lifted it yet), the torso sank: how far depends on how long it lay dead, which
    # is how fast the conductor restarted it (wall time; 0.23 s of simulated time on a
    # quiet 2-core machine, 0.023 m); a second dead is enough to collapse. The lowest state
    # counts: the referee takes a dead robot off (REQUEST_FOR_PICKUP) and its hands put it
    # down standing at the touch line, where it sags again
    before = [s for s in obs.states if s.tick <= dead.tick][-1]
    revived_state = next(s for s in obs.states if s.tick >= tick_revived)
    heights = [s.qpos[z] for s in [before, *while_dead, revived_state]]
    assert min(heights[1:]) < heights[0] - 0.001, heights
    dead_for = revived_state.sim_time - before.sim_time
    if dead_for >= 1.0:
        assert heights[0] - min(heights[1:]) > 0.05 and min(heights[1:]) < 0.28, (dead_for, heights)
    after = [s for s in obs.states if s.tick > tick_revived]
    assert after and next(x for x in after[-1].robots if (x.team, x.number) == (0, 2)).alive
    assert res.result["deaths"] == 1
    assert match.all_children_exited()
    # the GameController was told: it penalized the dead robot (request for pickup)
    log = read_events(res.event_log)
    told = [e for e in log if e["tick"] >= dead.tick and "robot process dead" in str(e["data"].get("reason", ""))]
    assert told


def test_two_runs_with_one_seed_give_identical_event_logs(tmp_path):
    logs = []
    for run in range(2):
        conf = make_config(tmp_path, f"mdet{run}", match={"players": 2, "max_sim_time": 1.5, "seed": 42},
                           robots={"team_message_interval": 0.05},
                           wifi={"loss_model": "bernoulli", "packet_loss": 0.3})
        res = MatchThread(conf, gc=True).start().join(timeout=180)
        assert res.result["ticks"] == 150
        with open(res.event_log) as f:
            logs.append(f.read())
        wifi = res.result["wifi"]
        logs.append(msgspec.json.encode(wifi).decode())
    assert logs[0] == logs[2] and logs[1] == logs[3]
    events = read_events(str(tmp_path / "mdet0.events.jsonl"))
    assert events[-1]["kind"] == "match_end" and len(events[-1]["data"]["final"]["robots"]) == 4
    assert any(e["kind"] == "state" for e in events)  # the GameController's decisions are in it


def test_no_child_survives_a_killed_conductor(tmp_path):
    proc, _ = start_cli_match(tmp_path, "morphan", stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        kids = descendants(proc.pid)
        assert len(kids) >= 3  # world and two robots
        proc.kill()
        proc.wait()
        deadline = time.monotonic() + 15
        while any(alive(p) for p in kids) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert [p for p in kids if alive(p)] == []
    finally:
        if proc.poll() is None:
            proc.kill()


def test_a_port_in_use_is_a_clear_error_or_replaced(tmp_path):
    import socket
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        busy = s.getsockname()[1]
        given = make_config(tmp_path, "mport", network={"port": busy})
        with pytest.raises(PortInUse, match=f"port: {busy} is in use on 127.0.0.1; allowed: a free port"):
            Conductor(given)
        default = msgspec.structs.replace(given, port_given=False)
        assert Conductor(default, workdir=str(tmp_path)).conf.port != busy


def test_a_robot_that_cannot_start_fails_the_match_with_its_reason(tmp_path):
    conf = make_config(tmp_path, "mfail", match={"players": 1, "max_sim_time": 5.0})

    class Broken(Conductor):
        def robot_argv(self, team, number):
            if (team, number) == (1, 1):
                return [sys.executable, "-c", "import sys; print('no motors found', file=sys.stderr); sys.exit(3)"]
            return super().robot_argv(team, number)

    import io
    out = io.StringIO()
    conductor = Broken(conf, out=out, gc=False, workdir=str(tmp_path))
    res = conductor.run()
    assert "robot-t1p1: exited with 3 during start-up (no motors found)" in res.error
    assert "match failed: robot-t1p1" in out.getvalue()
    assert [p for p in descendants(os.getpid()) if alive(p)] == []


def test_ctrl_c_stops_the_match_cleanly_and_prints_the_result(tmp_path):
    proc, log = start_cli_match(tmp_path, "mctrlc", stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        kids = descendants(proc.pid)
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, out
    assert "interrupted: stopping the match" in out and "result: home (team 1, blue)" in out, out
    assert read_events(str(log))[-1]["kind"] == "match_end"
    assert [p for p in kids if alive(p)] == []
