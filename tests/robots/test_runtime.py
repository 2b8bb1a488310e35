"""RobotRuntime with the real stages: body sensing, the motion engine, the simple behaviour."""

import msgspec
import pytest

from behaviours.simple import SimpleBehaviour
from gamecontroller import wire
from robots.comm import team_message
from robots.comm.team_message import TeamMessage
from robots.interface import ActuatorFrame, SensorFrame
from robots.motion.engine import MotionEngine
from robots.nao.poses import STAND
from robots.comm.send_policy import FixedIntervalPolicy
from robots.runtime import RobotRuntime
from robots.stand_stack import StandMotion
from tests.helpers.body_sensing import BodySensing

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


def _runtime(motion=None, policy=None) -> RobotRuntime:
    policy = policy or FixedIntervalPolicy(0.1)
    return RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(),
                        behaviour=SimpleBehaviour(players=3), motion=motion or MotionEngine(),
                        send_policy=policy)


def test_without_a_gamecontroller_the_robot_plays_and_searches_for_the_ball():
    rt = _runtime()
    frame, team_out, gc_return = rt.step(_sensor(0), [], None)
    assert isinstance(frame, ActuatorFrame) and frame.tick == 0
    assert len(frame.joint_target) == len(frame.joint_stiffness) == 25
    assert rt.board.game.state == wire.GameState.PLAYING
    assert rt.output.motion.kind == "walk" and rt.output.motion.walk[2] > 0  # no ball: turn to look
    assert rt.output.intent.intention == "search"


@pytest.mark.parametrize("state, penalty", [(wire.GameState.INITIAL, wire.Penalty.NONE),
                                            (wire.GameState.SET, wire.Penalty.NONE),
                                            (wire.GameState.PLAYING, wire.Penalty.REQUEST_FOR_PICKUP)])
def test_initial_set_and_penalized_robots_stand(state, penalty):
    rt = _runtime(motion=StandMotion())
    for tick in range(3):
        frame, _, _ = rt.step(_sensor(tick), [], _packet(state, penalty) if tick == 0 else None)
    assert rt.board.game.state == state and rt.board.game.penalized == (penalty != wire.Penalty.NONE)
    assert rt.output.motion.kind == "stand"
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
    rt = _runtime(policy=FixedIntervalPolicy(0.1, phase=0.03))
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
    assert rt.board.game.state == wire.GameState.READY and rt.counters.gc_rejected == 1


def test_gravity_sensing_tells_standing_from_lying():
    from robots.stand_stack import GravitySensing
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

    class Recording(SimpleBehaviour):
        def decide(self, board):
            seen.append(board.tick)
            return super().decide(board)
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=Recording(players=3),
                      motion=StandMotion(), camera_phase=2)
    for k in range(10):
        rt.step(_sensor(k), [], None)
    assert seen == [0, 2, 5, 8]   # the first tick, then every camera frame of phase 2


def test_stage_timer_times_the_stages_a_runtime_has():
    from robots.stage_timer import StageTimer
    timer = StageTimer()
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(),
                      behaviour=SimpleBehaviour(players=3), motion=MotionEngine(),
                      send_policy=FixedIntervalPolicy(0.1), timer=timer)
    for k in range(9):
        rt.step(_sensor(k), [], None)
    table = timer.table(ticks=9)
    assert table["motion"]["calls"] == table["sensing_total"]["calls"] == 9 and table["behaviour"]["calls"] == 3
    assert "localisation.update" not in table            # body sensing has no localisation
    assert all(row["ms_per_tick"] >= 0.0 and row["ms_per_call"] >= row["ms_per_tick"] for row in table.values())


def test_the_motion_engine_answers_python_floats():
    """robots/motion/engine.py's output goes on the wire as it is: Python floats."""
    from robots.motion.request import MotionRequest
    motion = MotionEngine()
    walk = MotionRequest(kind="walk", walk=(0.2, 0.0, 0.3))
    for tick in range(60):     # the start-up interpolation to the stance, then walking
        out = motion.step(walk, _sensor(tick), None, 0.01)
        assert len(out.joint_target) == len(out.joint_stiffness) == 25
        assert all(type(v) is float for v in out.joint_target + out.joint_stiffness)
        assert len(out.odometry_delta) == 3 and all(type(v) is float for v in out.odometry_delta)
        assert isinstance(out.active_motion, str)
    assert out.active_motion == "walk"


def test_head_targets_never_change_a_motion_stages_own_lists():
    """A stage may hand over the same lists every tick: the frame gets copies with the
    behaviour's head angles, and every tick's frame its own lists."""
    from robots.representations import BehaviourOutput, HeadRequest
    from robots.motion.output import MotionOutput

    class Keeping:          # answers its own lists every tick
        def __init__(self):
            self.targets, self.stiffness = [0.5] * 25, [1.0] * 25

        def step(self, request, sensor, body, dt):
            return MotionOutput(self.targets, self.stiffness)

    class LookLeft(SimpleBehaviour):
        def decide(self, board):
            return BehaviourOutput(head=HeadRequest(0.7, 0.1, speed=1000.0))   # reached in a tick
    look_left = LookLeft(players=3)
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


def test_a_motion_that_owns_the_head_keeps_it_against_the_behaviours_head_request():
    """While a get-up, dive or fall runs (MotionOutput.head_free False) the frame carries the
    motion's own head angles; once it is over the request drives the head again, starting
    from the measured angles (a behaviour's 12 deg head pitch alone tips the get-ups over)."""
    from robots.representations import BehaviourOutput, HeadRequest
    from robots.motion.output import MotionOutput

    class GettingUp:
        def __init__(self):
            self.free = False

        def step(self, request, sensor, body, dt):
            return MotionOutput([0.0] * 25, [1.0] * 25, active_motion="getup_back" if not self.free else "stand",
                                head_free=self.free)

    class Scan(SimpleBehaviour):
        def decide(self, board):
            return BehaviourOutput(head=HeadRequest(0.7, 0.2, speed=1000.0))
    motion = GettingUp()
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=Scan(players=3), motion=motion)
    frames = [rt.step(_sensor(k), [], None)[0] for k in range(3)]
    assert all(f.joint_target[0:2] == [0.0, 0.0] for f in frames)
    motion.free = True
    frame, _, _ = rt.step(_sensor(3), [], None)
    assert frame.joint_target[0:2] == [0.7, 0.2]


class _Scripted:
    """A behaviour answering a list of outputs in turn, recording the events it sees."""

    def __init__(self, outputs):
        self.outputs, self.events, self.calls = list(outputs), [], 0

    def decide(self, board):
        out = self.outputs[min(self.calls, len(self.outputs) - 1)]
        self.calls += 1
        return out

    def on_event(self, event):
        self.events.append(event)


def test_game_events_reach_the_behaviour_once_each_with_their_tick():
    from robots.representations import BehaviourOutput
    b = _Scripted([BehaviourOutput()])
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=b, motion=StandMotion())
    rt.step(_sensor(0), [], _packet(wire.GameState.READY))
    rt.step(_sensor(1), [], _packet(wire.GameState.READY))               # no change: no event
    rt.step(_sensor(2), [], _packet(wire.GameState.PLAYING, wire.Penalty.PLAYER_PUSHING))
    rt.step(_sensor(3), [], _packet(wire.GameState.PLAYING))
    assert [(e.kind, e.tick, e.old, e.new) for e in b.events] == [
        ("state", 0, "PLAYING", "READY"), ("state", 2, "READY", "PLAYING"),
        ("penalized", 2, "NONE", "PLAYER_PUSHING"), ("unpenalized", 3, "PLAYER_PUSHING", "NONE")]
    lying = SensorFrame(**{**{f: getattr(_sensor(4), f) for f in _sensor(4).__struct_fields__},
                           "accelerometer": (9.81, 0.0, 0.3)})
    from robots.stand_stack import GravitySensing
    b2 = _Scripted([BehaviourOutput()])
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=GravitySensing(), behaviour=b2, motion=StandMotion())
    rt.step(_sensor(0), [], None)
    rt.step(lying, [], None)
    rt.step(_sensor(5), [], None)
    assert [(e.kind, e.tick) for e in b2.events] == [("fallen", 4), ("got_up", 5)]


def test_every_change_of_role_state_sub_state_and_head_action_is_kept_with_its_tick():
    from robots.representations import BehaviourOutput, Decision
    outs = [BehaviourOutput(decision=Decision(role="goalie", state="ReturnOrigin", head_action="track_ball")),
            BehaviourOutput(decision=Decision(role="goalie", state="ReturnOrigin", head_action="track_ball")),
            BehaviourOutput(decision=Decision(role="goalie", state="Dive", sub_state="DiveLeft",
                                              head_action="track_ball"))]
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=_Scripted(outs),
                      motion=StandMotion(), camera_phase=0)
    for k in range(7):                         # decisions at ticks 0, 3, 6
        rt.step(_sensor(k), [], None)
    changes = [(c.tick, c.what, c.old, c.new) for c in rt.take_changes()]
    assert changes == [(0, "role", "", "goalie"), (0, "state", "", "ReturnOrigin"),
                       (0, "head_action", "", "track_ball"),
                       (6, "state", "ReturnOrigin", "Dive"), (6, "sub_state", "", "DiveLeft")]
    assert rt.take_changes() == []


def test_the_head_turns_toward_its_request_at_most_at_the_requested_speed_within_the_limits():
    from robots.nao.joints import JOINTS
    from robots.representations import BehaviourOutput, HeadRequest
    b = _Scripted([BehaviourOutput(head=HeadRequest(yaw=3.0, pitch=0.0, speed=1.0))])
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=b, motion=StandMotion())
    yaws = [rt.step(_sensor(k), [], None)[0].joint_target[0] for k in range(400)]
    steps = [b - a for a, b in zip(yaws, yaws[1:])]
    assert max(steps) <= 1.0 * 0.01 + 1e-12                   # 1 rad/s at 10 ms ticks
    assert yaws[-1] == pytest.approx(JOINTS[0].upper)          # HeadYaw's limit, not 3 rad


def test_teammates_not_heard_from_within_the_timeout_count_as_absent():
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=SimpleBehaviour(3),
                      motion=StandMotion(), teammate_timeout=0.5)
    mate = team_message.encode(TeamMessage(player_number=3, team_number=TEAM))
    rt.step(_sensor(0), [mate], None)
    assert [t.message.player_number for t in rt.board.present_teammates()] == [3]
    for k in range(1, 60):
        rt.step(_sensor(k), [], None)
    assert rt.board.present_teammates() == [] and 3 in rt.board.teammates


def test_the_behaviours_intent_and_extra_bytes_go_into_the_team_message():
    from robots.representations import BehaviourOutput, TeamIntent
    b = _Scripted([BehaviourOutput(intent=TeamIntent(role="striker", intention="kick", time_to_ball=2.5,
                                                     extra=b"\x01claim"))])
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=b, motion=StandMotion(),
                      send_policy=FixedIntervalPolicy(0.01))
    _, out, _ = rt.step(_sensor(0), [], None)
    msg = team_message.decode(out[0])
    assert (msg.role, msg.intention, msg.extra) == ("striker", "kick", b"\x01claim")
    assert msg.time_to_ball == pytest.approx(2.5)


def test_an_extra_given_as_an_object_goes_out_as_its_bytes():
    """A behaviour may hand an object whose bytes() is the extra (encoded when sent)."""
    from robots.representations import BehaviourOutput, TeamIntent

    class Later:
        def __bytes__(self):
            return b"\x02later"
    b = _Scripted([BehaviourOutput(intent=TeamIntent(role="striker", extra=Later()))])
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=b, motion=StandMotion(),
                      send_policy=FixedIntervalPolicy(0.01))
    _, out, _ = rt.step(_sensor(0), [], None)
    assert team_message.decode(out[0]).extra == b"\x02later"


def test_the_motion_hears_of_the_referee_taking_the_robot_off_and_putting_it_back():
    class Placing(StandMotion):
        def __init__(self):
            super().__init__()
            self.placed_at: list[int] = []
            self.tick = 0

        def step(self, request, sensor, body, dt):
            self.tick = sensor.tick
            return super().step(request, sensor, body, dt)

        def placed(self):
            self.placed_at.append(self.tick + 1)   # told before the tick's motion step

    motion = Placing()
    rt = _runtime(motion=motion)
    packets = {0: _packet(), 1: _packet(penalty=wire.Penalty.INACTIVE_PLAYER), 2: _packet(),
               3: _packet(penalty=wire.Penalty.ILLEGAL_MOTION_IN_SET), 4: _packet(),   # stays where it is
               5: _packet(penalty=wire.Penalty.PLAYER_PUSHING)}
    for tick in range(6):
        rt.step(_sensor(tick), [], packets[tick])
    assert motion.placed_at == [1, 2, 5]


def test_the_team_message_says_fallen_until_the_getup_has_ended():
    """The SPL message's `fallen` is "cannot play": a get-up still running counts, though
    the torso is upright again early in it."""
    class GettingUp(StandMotion):
        def __init__(self):
            super().__init__()
            self.name = "getup_back"

        def step(self, request, sensor, body, dt):
            return msgspec.structs.replace(super().step(request, sensor, body, dt), active_motion=self.name)
    motion = GettingUp()
    rt = RobotRuntime(player_number=2, team_number=TEAM, sensing=BodySensing(), behaviour=SimpleBehaviour(players=3),
                      motion=motion, send_policy=FixedIntervalPolicy(0.01))
    rt.step(_sensor(0), [], None)                  # the get-up runs from this tick on
    _, out, _ = rt.step(_sensor(1), [], None)
    assert not rt.board.estimate.fallen            # upright (the sensor frame stands)
    assert team_message.decode(out[0]).fallen
    motion.name = "stand"                          # ended
    rt.step(_sensor(2), [], None)
    _, out, _ = rt.step(_sensor(3), [], None)
    assert not team_message.decode(out[0]).fallen
