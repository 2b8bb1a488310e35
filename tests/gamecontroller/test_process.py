"""The zenoh shell with real sessions on a free loopback port, and the UDP bridge."""
from __future__ import annotations

import queue
import socket
import threading
import time

import msgspec
import pytest
import zenoh

from gamecontroller.config import GameConfig
from gamecontroller.operator import OperatorCommand, OperatorResult
from gamecontroller.process import GcProcess, config_from_match, keys, session_config
from gamecontroller.referee import Referee
from gamecontroller.referee_view import (DECISION_DECODER, VIEW_ENCODER, RefereeView,
                                         RobotView)
from gamecontroller.udp_bridge import UdpBridge, UdpBridgeParams
from gamecontroller.wire import (GameControlReturnData, GameState, TeamColour,
                                 decode_game_control_data, encode_return_data)


def free_port(kind=socket.SOCK_STREAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def sessions():
    port = free_port()
    world = zenoh.open(session_config(listen=[f"tcp/127.0.0.1:{port}"]))
    gc = zenoh.open(session_config(connect=[f"tcp/127.0.0.1:{port}"]))
    yield world, gc, port
    gc.close()
    world.close()


def view(tick: int) -> bytes:
    robots = [RobotView(0, 1, (-4.3, 0.0, 0.0)), RobotView(1, 1, (4.3, 0.0, 3.14))]
    return VIEW_ENCODER.encode(RefereeView(tick=tick, sim_time=tick * 0.01,
                                           ball_position=(0.0, 0.0, 0.05), robots=robots))


def wait_for(predicate, timeout=5.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.01)
    return False


def test_lockstep_views_in_decisions_out_and_operator_commands(sessions):
    world, gc_session, _ = sessions
    k = keys("m1")
    shell = GcProcess(gc_session, "m1", Referee(config=GameConfig.from_preset(
        "current", half_duration=30.0, half_time_break=2.0)))
    stop = threading.Event()
    runner = threading.Thread(target=shell.run, args=(stop,), daemon=True)
    runner.start()
    decisions: queue.Queue = queue.Queue()
    gc_data: queue.Queue = queue.Queue()
    sub_d = world.declare_subscriber(k["decision"], lambda s: decisions.put(s.payload.to_bytes()))
    sub_g = world.declare_subscriber(k["gc_data"], lambda s: gc_data.put(s.payload.to_bytes()))
    pub = world.declare_publisher(k["view"], congestion_control=zenoh.CongestionControl.BLOCK)
    try:
        assert wait_for(lambda: pub.matching_status.matching)
        ticks = []
        for tick in range(150):                    # 1.5 s: INITIAL -> STANDBY at 1 s
            pub.put(view(tick))
            d = DECISION_DECODER.decode(decisions.get(timeout=5.0))
            ticks.append(d.tick)
        assert ticks == list(range(150))           # one decision per view, in order
        packets = []
        while not gc_data.empty():
            packets.append(decode_game_control_data(gc_data.get()))
        states = [p.state for p in packets]
        assert states[0] == GameState.INITIAL and GameState.STANDBY in states
        # the operator: penalize a robot, then ask for the status
        command = OperatorCommand(action="penalize", team=1, number=1, penalty="manual")
        replies = list(world.get(k["operator"], payload=msgspec.json.encode(command),
                                 timeout=5.0))
        result = msgspec.json.decode(replies[0].ok.payload.to_bytes(), type=OperatorResult)
        assert result.ok, result.message
        pub.put(view(150))
        d = DECISION_DECODER.decode(decisions.get(timeout=5.0))
        assert [(p.robot, p.penalty) for p in d.penalties] == [("1/1", 15)]
        assert any(e.kind == "penalty" and "operator" in e.reason for e in d.events)
        bad = OperatorCommand(action="state", state="halftime")
        replies = list(world.get(k["operator"], payload=msgspec.json.encode(bad), timeout=5.0))
        result = msgspec.json.decode(replies[0].ok.payload.to_bytes(), type=OperatorResult)
        assert not result.ok and "allowed" in result.message
        pub.put(b"\x93garbage")                   # a bad view is counted, never a crash
        assert wait_for(lambda: shell.views_rejected == 1)
    finally:
        stop.set()
        runner.join(timeout=2.0)
        sub_d.undeclare()
        sub_g.undeclare()
        pub.undeclare()
        shell.close()


def test_udp_bridge_sends_packets_and_reads_returns():
    listener = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    listener.bind(("127.0.0.1", 0))
    listener.settimeout(2.0)
    bridge = UdpBridge(UdpBridgeParams(data_port=listener.getsockname()[1], return_port=0))
    try:
        referee = Referee()
        bridge.send(referee.current_packet())
        data, _ = listener.recvfrom(4096)
        assert decode_game_control_data(data).state == GameState.INITIAL
        robot = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        ret = encode_return_data(GameControlReturnData(player_num=1, team_num=1))
        robot.sendto(ret, bridge.return_address)
        robot.sendto(b"RGrt short", bridge.return_address)
        robot.close()
        got: list[bytes] = []
        assert wait_for(lambda: got.extend(bridge.poll()) or len(got) == 2)
        assert got[0] == ret and bridge.received == 2
    finally:
        bridge.close()
        listener.close()


def test_match_config_file_becomes_the_game_config():
    conf = config_from_match({"preset": "current", "players": 3, "half_length": 60.0,
                              "half_time_break": 5.0, "budget": 300,
                              "home": {"team_number": 5, "color": "blue"},
                              "away": {"team_number": 9, "color": "red"}})
    assert conf.players_per_team == 3 and conf.half_duration == 60.0
    assert conf.half_time_break == 5.0 and conf.message_budget == 300
    assert conf.teams[0].number == 5 and conf.teams[1].field_player_colour == TeamColour.RED
    with pytest.raises(ValueError, match="allowed"):
        config_from_match({"home": {"team_number": 1, "color": "tartan"},
                           "away": {"team_number": 2, "color": "red"}})
    with pytest.raises(ValueError, match="match_id"):
        keys("bad id")


def test_shell_with_udp_bridge_forwards_packets_and_reads_real_return_packets(sessions):
    _, gc_session, _ = sessions
    tool = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)   # a real SPL tool's sockets
    tool.bind(("127.0.0.1", 0))
    tool.settimeout(2.0)
    bridge = UdpBridge(UdpBridgeParams(data_port=tool.getsockname()[1], return_port=0))
    shell = GcProcess(gc_session, "m3", Referee(), bridge)
    try:
        shell.handle_view(view(0))
        data, _ = tool.recvfrom(4096)
        assert decode_game_control_data(data).packet_number == 0
        tool.sendto(encode_return_data(GameControlReturnData(player_num=1, team_num=2)),
                    bridge.return_address)
        tool.sendto(b"RGme" + bytes(114), bridge.return_address)     # not a return packet
        assert wait_for(lambda: (shell.handle_view(view(1)) is not None
                                 and shell.referee.returns_rejected.rejected >= 1
                                 and shell.referee.returns_rejected.accepted >= 1))
        assert shell.referee.returns_rejected.by_field["length"] == 1
    finally:
        shell.close()
        tool.close()


def test_a_referee_crash_ends_run_with_that_error(sessions):
    world, gc_session, _ = sessions
    shell = GcProcess(gc_session, "m4", Referee())

    def broken(_view):
        raise RuntimeError("referee bug")
    shell.referee.step = broken
    pub = world.declare_publisher(keys("m4")["view"], congestion_control=zenoh.CongestionControl.BLOCK)
    box: dict = {}

    def runner():
        try:
            shell.run(threading.Event())
        except RuntimeError as exc:
            box["error"] = exc
    t = threading.Thread(target=runner, daemon=True)
    t.start()
    try:
        assert wait_for(lambda: pub.matching_status.matching)
        pub.put(view(0))
        t.join(timeout=5.0)
        assert not t.is_alive()
        assert str(box["error"]) == "referee bug"
        assert shell.decisions_sent == 0
    finally:
        pub.undeclare()
        shell.close()
