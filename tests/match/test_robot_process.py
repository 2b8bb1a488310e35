"""RobotLoop: how the robot process dispatches its zenoh inputs and what it sends back
(fake publishers; the stand-only stack, no zenoh session)."""
from __future__ import annotations

import msgspec

from gamecontroller import wire
from match.robot_process import RobotLoop, build_runtime, parse_args
from match.zenoh_session import RX_BUFFER_BYTES, config as session_config
from robots.comm import team_message
from robots.comm.team_message import TeamMessage
from robots.interface import SensorFrame, decode_actuator_frame, encode
from robots.nao.poses import STAND

PREFIX = "spl/t/robot/0/2"


class Pub:
    def __init__(self) -> None:
        self.sent: list[bytes] = []

    def put(self, data: bytes) -> None:
        self.sent.append(bytes(data))


def _loop() -> tuple[RobotLoop, dict, Pub]:
    args = parse_args(["--match-id", "t", "--team", "0", "--number", "2", "--connect", "tcp/127.0.0.1:1",
                       "--seed", "1", "--players", "3", "--stack", "stand"])
    pubs = {k: Pub() for k in ("team", "gc", "actuators", "hello")}
    debug = Pub()
    return RobotLoop(build_runtime(args), pubs, debug, args, f"{PREFIX}/in/"), pubs, debug


def _sensor(tick: int) -> bytes:
    return encode(SensorFrame(tick=tick, sim_time=tick * 0.01, joint_position=list(STAND),
                              joint_stiffness=[1.0] * 25, gyro=(0.0, 0.0, 0.0), accelerometer=(0.0, 0.0, 9.81),
                              fsr_left=(6.5,) * 4, fsr_right=(6.5,) * 4))


def _packet(state: wire.GameState) -> bytes:
    return wire.encode_game_control_data(wire.GameControlData(
        state=state, teams=(wire.TeamInfo(team_number=1, message_budget=1200), wire.TeamInfo(team_number=2))))


def test_each_sensor_frame_is_answered_by_one_actuator_frame_of_its_tick():
    loop, pubs, debug = _loop()
    for tick in range(12):
        loop.handle(f"{PREFIX}/in/sensors", _sensor(tick))
    frames = [decode_actuator_frame(d) for d in pubs["actuators"].sent]
    assert [f.tick for f in frames] == list(range(12))
    assert all(len(f.joint_target) == len(f.joint_stiffness) == 25 for f in frames)
    assert loop.started and loop.error is None and loop.runtime.counters.ticks == 12
    assert len(debug.sent) == 2          # ticks 0 and 10: 10 Hz
    # the bytes are those of the module's own encoder (the wire format is unchanged)
    assert pubs["actuators"].sent[0] == msgspec.msgpack.encode(frames[0])


def test_gamecontroller_packets_and_team_messages_are_kept_for_the_next_frame():
    loop, pubs, _ = _loop()
    loop.handle(f"{PREFIX}/in/gc", _packet(wire.GameState.READY))
    mate = team_message.encode(TeamMessage(player_number=3, team_number=1, role="goalie"))
    loop.handle(f"{PREFIX}/in/team", mate)
    assert loop.gc_packet is not None and loop.team_in == [mate]
    assert loop.runtime.board.game.state == wire.GameState.PLAYING   # nothing is read before the frame
    loop.handle(f"{PREFIX}/in/sensors", _sensor(0))
    assert loop.runtime.board.game.state == wire.GameState.READY
    assert set(loop.runtime.board.teammates) == {3}
    assert loop.gc_packet is None and loop.team_in == []
    loop.handle(f"{PREFIX}/in/sensors", _sensor(1))
    assert loop.runtime.counters.gc_received == 1 and loop.runtime.counters.team_received == 1


def test_unknown_keys_and_a_bad_frame_are_ignored_and_stop_ends_the_loop(capsys):
    loop, pubs, _ = _loop()
    loop.handle(f"{PREFIX}/in/other", b"x")
    loop.handle(f"{PREFIX}/in/sensors/extra", _sensor(0))
    loop.handle("spl/t/robot/0/3/in/sensors", _sensor(0))     # another robot's key
    loop.handle(f"{PREFIX}/in/sensors", b"\x01garbage")
    assert pubs["actuators"].sent == [] and not loop.started and loop.error is None
    assert "SensorFrame: undecodable" in capsys.readouterr().err
    loop.handle(f"{PREFIX}/in/stop", b"")
    assert loop.done.is_set()
    loop.handle(f"{PREFIX}/in/sensors", _sensor(0))
    assert pubs["actuators"].sent == []


def test_a_crash_of_the_robot_software_ends_the_loop_with_its_error():
    loop, pubs, _ = _loop()

    def broken(*_):
        raise RuntimeError("motion broke")
    loop.runtime.motion.step = broken
    loop.handle(f"{PREFIX}/in/sensors", _sensor(0))
    assert loop.done.is_set() and isinstance(loop.error, RuntimeError)
    assert pubs["actuators"].sent == []


def test_the_session_reuses_several_receive_buffers():
    conf = session_config(connect=["tcp/127.0.0.1:7447"])
    assert int(conf.get_json("transport/link/rx/buffer_size")) == RX_BUFFER_BYTES
    assert int(conf.get_json("transport/link/tx/batch_size")) * 4 <= RX_BUFFER_BYTES
    assert conf.get_json("mode") == '"client"'


def test_stage_times_time_every_stage_of_the_full_stack_and_the_summary_prints_them(capsys):
    """`--stage-times`: the full stack's stages (sensing steps, behaviour, motion) in the
    summary line the robot prints at the end of a match."""
    import json

    from match.robot_process import _summary
    from robots.interface import decode_sensor_frame
    from robots.stage_timer import StageTimer
    args = parse_args(["--match-id", "t", "--team", "0", "--number", "2", "--connect", "tcp/127.0.0.1:1",
                       "--seed", "1", "--players", "3", "--stage-times"])
    timer = StageTimer()
    runtime = build_runtime(args, timer)
    for tick in range(6):
        runtime.step(decode_sensor_frame(_sensor(tick)), [], None)
    _summary(args, runtime.counters.ticks, 0.0, timer)
    stages = json.loads(capsys.readouterr().out)["stages"]
    for label in ("body_state", "localisation.predict", "sensing_total", "motion"):
        assert stages[label]["calls"] == 6
    assert stages["behaviour"]["calls"] >= 1
