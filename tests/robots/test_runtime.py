"""RobotRuntime with the real stages: body sensing, the motion engine, the simple behaviour."""

import pytest

from behaviours.simple import SimpleBehaviour
from gamecontroller import wire
from robots.comm import team_message
from robots.comm.team_message import TeamMessage
from robots.interface import ActuatorFrame, SensorFrame
from robots.motion.engine import MotionEngine
from robots.nao.poses import STAND
from robots.runtime import RobotRuntime, TeamSendPolicy
from robots.runtime_stages import BodySensing, EngineMotion, StandMotion

TEAM = 5


def _sensor(tick: int) -> SensorFrame:
    return SensorFrame(tick=tick, sim_time=tick * 0.01, joint_position=list(STAND), joint_stiffness=[1.0] * 25,
                       gyro=(0.0, 0.0, 0.0), accelerometer=(0.0, 0.0, 9.81),
                       fsr_left=(6.5,) * 4, fsr_right=(6.5,) * 4)


def _packet(state=wire.GameState.PLAYING, penalty=wire.Penalty.NONE, budget=1200, number=2) -> bytes:
    players = [wire.RobotInfo() for _ in range(wire.MAX_NUM_PLAYERS)]
    players[number - 1] = wire.RobotInfo(penalty=penalty)
    teams = (wire.TeamInfo(team_number=TEAM, message_budget=budget, players=tuple(players)),
             wire.TeamInfo(team_number=6))
    return wire.encode_game_control_data(wire.GameControlData(state=state, teams=teams))


def _runtime(motion=None, policy=TeamSendPolicy(interval_ticks=10, phase_ticks=0)) -> RobotRuntime:
    return RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(),
                        behaviour=SimpleBehaviour(players=3), motion=motion or EngineMotion(MotionEngine()),
                        send_policy=policy)


def test_without_a_gamecontroller_the_robot_plays_and_searches_for_the_ball():
    rt = _runtime()
    frame, team_out, gc_return = rt.step(_sensor(0), [], None)
    assert isinstance(frame, ActuatorFrame) and frame.tick == 0
    assert len(frame.joint_target) == len(frame.joint_stiffness) == 25
    assert rt.board.game.state == "PLAYING"
    assert rt.action.motion.kind == "walk" and rt.action.motion.walk[2] > 0  # no ball: turn to look
    assert rt.action.intention == "search"


@pytest.mark.parametrize("state, penalty", [(wire.GameState.INITIAL, wire.Penalty.NONE),
                                            (wire.GameState.SET, wire.Penalty.NONE),
                                            (wire.GameState.PLAYING, wire.Penalty.REQUEST_FOR_PICKUP)])
def test_initial_set_and_penalized_robots_stand(state, penalty):
    rt = _runtime(motion=StandMotion())
    for tick in range(3):
        frame, _, _ = rt.step(_sensor(tick), [], _packet(state, penalty) if tick == 0 else None)
    assert rt.board.game.state == state.name and rt.board.game.penalized == (penalty != wire.Penalty.NONE)
    assert rt.action.motion.kind == "stand"
    assert all(s == 1.0 for s in frame.joint_stiffness)


def test_teammate_messages_are_read_and_garbage_is_counted():
    rt = _runtime()
    mate = team_message.encode(TeamMessage(player_number=3, team_number=TEAM, fallen=True, role="goalie"))
    own = team_message.encode(TeamMessage(player_number=2, team_number=TEAM))
    other = team_message.encode(TeamMessage(player_number=3, team_number=6))
    rt.step(_sensor(1), [mate, own, other, b"garbage"], None)
    assert set(rt.board.teammates) == {3}
    assert rt.board.teammates[3].message.fallen and rt.board.teammates[3].message.role == "goalie"
    assert rt.counters.team_received == 1 and rt.counters.team_rejected == 3


def test_team_messages_follow_the_send_policy_and_stop_when_the_budget_is_spent():
    rt = _runtime(policy=TeamSendPolicy(interval_ticks=10, phase_ticks=3))
    sent_at = [t for t in range(40) if rt.step(_sensor(t), [], None)[1]]
    assert sent_at == [3, 13, 23, 33]
    _, out, _ = rt.step(_sensor(43), [], None)
    msg = team_message.decode(out[0])
    assert (msg.player_number, msg.team_number, msg.seq) == (2, TEAM, 4)
    _, out, _ = rt.step(_sensor(53), [], _packet(budget=0))
    assert out == []


def test_gamecontroller_return_at_2hz_decodes():
    rt = _runtime()
    returns = [(t, r) for t in range(120) for r in [rt.step(_sensor(t), [], None)[2]] if r is not None]
    assert [t for t, _ in returns] == [2, 52, 102]
    back = wire.decode_return_data(returns[0][1])
    assert (back.player_num, back.team_num) == (2, TEAM)


def test_a_bad_gamecontroller_packet_keeps_the_last_state():
    rt = _runtime()
    rt.step(_sensor(0), [], _packet(wire.GameState.READY))
    rt.step(_sensor(1), [], b"RGme" + b"\x00" * 10)
    assert rt.board.game.state == "READY" and rt.counters.gc_rejected == 1


def test_gravity_sensing_tells_standing_from_lying():
    from robots.runtime_stages import GravitySensing
    g = GravitySensing()
    assert not g.step(_sensor(0), (0.0, 0.0, 0.0), 0.01).fallen
    lying = SensorFrame(**{**{f: getattr(_sensor(0), f) for f in _sensor(0).__struct_fields__},
                           "accelerometer": (9.81, 0.0, 0.3)})
    assert g.step(lying, (0.0, 0.0, 0.0), 0.01).fallen


def test_camera_phases_spread_robots_and_the_behaviour_runs_on_its_own_camera_ticks():
    from collections import Counter

    from robots.interface import CAMERA_EVERY_TICKS, camera_phase, is_camera_tick
    phases = Counter(camera_phase(t, n) for t in (0, 1) for n in range(1, 6))   # 5v5
    assert set(phases) == set(range(CAMERA_EVERY_TICKS)) and max(phases.values()) - min(phases.values()) <= 1
    for team, number in ((0, 1), (1, 4), (0, 3)):
        ticks = [k for k in range(12) if is_camera_tick(k, team, number)]
        assert len(ticks) == 4 and all(b - a == CAMERA_EVERY_TICKS for a, b in zip(ticks, ticks[1:]))
    seen = []

    def behaviour(board):
        seen.append(board.tick)
        return SimpleBehaviour(players=3)(board)
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=behaviour,
                      motion=StandMotion(), camera_phase=2)
    for k in range(10):
        rt.step(_sensor(k), [], None)
    assert seen == [0, 2, 5, 8]   # the first tick, then every camera frame of phase 2


def test_stage_clock_times_the_stages_a_runtime_has():
    from robots.stage_clock import StageClock
    rt = _runtime()
    clock = StageClock()
    clock.wrap_runtime(rt)
    for k in range(9):
        rt.step(_sensor(k), [], None)
    table = clock.table(ticks=9)
    assert table["motion"]["calls"] == 9 and table["behaviour"]["calls"] == 3
    assert "localisation.update" not in table            # body sensing has no localisation
    assert all(row["ms_per_tick"] >= 0.0 and row["ms_per_call"] >= row["ms_per_tick"] for row in table.values())


def test_engine_motion_passes_the_engines_output_as_python_floats():
    """EngineMotion takes robots/motion/engine.py's output over as it is (it already holds
    Python floats); any other engine's output is converted."""
    from robots.motion.request import MotionRequest
    motion = EngineMotion(MotionEngine())
    walk = MotionRequest(kind="walk", walk=(0.2, 0.0, 0.3))
    for tick in range(60):     # the start-up interpolation to the stance, then walking
        out = motion.step(walk, _sensor(tick), None, 0.01)
        assert len(out.joint_target) == len(out.joint_stiffness) == 25
        assert all(type(v) is float for v in out.joint_target + out.joint_stiffness)
        assert len(out.odometry_delta) == 3 and all(type(v) is float for v in out.odometry_delta)
        assert isinstance(out.active_motion, str)
    assert out.active_motion == "walk"

    class TupleEngine:   # an engine answering (targets, stiffnesses) as numpy-like values
        odometry_delta = (1, 0, 0)
        active_motion = "custom"

        def step(self, request, sensor, body, dt):
            return [0, 1], (1, 1)
    out = EngineMotion(TupleEngine()).step(walk, _sensor(0), None, 0.01)
    assert out.joint_target == [0.0, 1.0] and type(out.joint_target[0]) is float
    assert out.odometry_delta == (1.0, 0.0, 0.0) and out.active_motion == "custom"


def test_head_targets_never_change_a_motion_stages_own_lists():
    """A stage may hand over the same lists every tick: the frame gets copies with the
    behaviour's head angles, and every tick's frame its own lists."""
    from robots.action_command import ActionCommand
    from robots.runtime import MotionOutput

    class Keeping:          # answers its own lists every tick
        def __init__(self):
            self.targets, self.stiffness = [0.5] * 25, [1.0] * 25

        def step(self, request, sensor, body, dt):
            return MotionOutput(self.targets, self.stiffness)

    def look_left(board):
        return ActionCommand(head=(0.7, 0.1))
    keeping = Keeping()
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=look_left, motion=keeping)
    frame, _, _ = rt.step(_sensor(0), [], None)
    assert frame.joint_target[0:2] == [0.7, 0.1] and keeping.targets == [0.5] * 25
    assert frame.joint_target is not keeping.targets and frame.joint_stiffness is not keeping.stiffness
    stand = StandMotion()
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=look_left, motion=stand)
    frames = [rt.step(_sensor(k), [], None)[0] for k in range(3)]
    assert all(f.joint_target[0:2] == [0.7, 0.1] for f in frames)
    assert frames[1].joint_target is not frames[2].joint_target
