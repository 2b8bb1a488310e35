"""The world's decoder of what robots publish: every input is a typed output or a
FrameRejected naming the reason, never a crash."""
import pytest
from hypothesis import given, settings, strategies as st

from match.keys import Keys
from match.messages import RobotHello, encode as encode_msg
from match.world.ids import RobotId
from match.world.robot_link import FrameRejected, RobotOutput, parse_robot_output
from robots.interface import ActuatorFrame, encode

KEYS = Keys("mx")
ROBOTS = frozenset({RobotId(0, 1), RobotId(0, 2), RobotId(1, 1)})
GOOD = encode(ActuatorFrame(tick=5, joint_target=[0.1] * 25, joint_stiffness=[0.8] * 25))


def test_a_valid_frame_decodes():
    out = parse_robot_output(KEYS, KEYS.robot_out(0, 2, "actuators"), GOOD, 5, ROBOTS)
    assert out.rid == RobotId(0, 2) and out.kind == "actuators" and out.value.joint_stiffness[0] == 0.8


@pytest.mark.parametrize("key, payload, tick, reason", [
    (KEYS.robot_out(0, 1, "actuators"), GOOD, 6, "tick: 5; allowed: 6"),
    (KEYS.robot_out(0, 1, "actuators"), encode(ActuatorFrame(tick=5, joint_target=[0.0] * 3,
                                                             joint_stiffness=[1.0] * 3)), 5,
     "joint_target: 3 values; allowed: 25"),
    (KEYS.robot_out(0, 1, "actuators"), encode(ActuatorFrame(tick=5, joint_target=[0.0] * 25,
                                                             joint_stiffness=[2.0] * 25)), 5,
     "joint_stiffness[0]: 2.0; allowed: 0..1"),
    (KEYS.robot_out(0, 1, "actuators"), b"\x00\x01", 5, "ActuatorFrame: undecodable"),
    (KEYS.robot_out(1, 7, "actuators"), GOOD, 5, "robot: 1/7; allowed: 0/1, 0/2, 1/1"),
    (KEYS.robot_out(0, 1, "video"), b"", 5, "kind: 'video'; allowed: actuators, team, gc, hello"),
    ("spl/mx/robot/a/1/out/team", b"", 5, "key: 'spl/mx/robot/a/1/out/team'; allowed"),
    (KEYS.robot_out(0, 1, "hello"), encode_msg(RobotHello(team=0, number=2, pid=1)), 5,
     "hello: robot 0/2; allowed: 0/1 (its key)"),
    (KEYS.robot_out(0, 1, "team"), b"x" * 5000, 5, "team: 5000 bytes; allowed: at most 4096"),
])
def test_bad_outputs_are_rejected_with_their_reason(key, payload, tick, reason):
    with pytest.raises(FrameRejected) as info:
        parse_robot_output(KEYS, key, payload, tick, ROBOTS)
    assert reason in str(info.value)


_keys = st.one_of(
    st.sampled_from([KEYS.robot_out(t, n, k) for t in (0, 1, 2) for n in (1, 2, 9)
                     for k in ("actuators", "team", "gc", "hello", "x")]),
    st.text(max_size=40).map(lambda s: f"spl/mx/robot/{s}"))


@settings(max_examples=500, deadline=None)
@given(_keys, st.one_of(st.binary(max_size=600), st.just(GOOD), st.binary(max_size=40).map(lambda b: GOOD[:-len(b) or None] + b)),
       st.integers(-5, 10))
def test_random_bytes_never_crash_the_frame_decoder(key, payload, tick):
    try:
        out = parse_robot_output(KEYS, key, payload, tick, ROBOTS)
    except FrameRejected as exc:
        assert str(exc)
    else:
        assert isinstance(out, RobotOutput) and out.rid in ROBOTS
