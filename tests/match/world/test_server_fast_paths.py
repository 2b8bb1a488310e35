"""The world server's per-tick shortcuts: the same answers as the plain forms, and what only
a spectator or recorder reads is made only while one listens."""
from __future__ import annotations

import time

import pytest
from hypothesis import given, settings, strategies as st

from match.world.observer_link import Interest
from match.world.robot_link import _check_actuator_frame
from match.zenoh_session import free_port, open_session
from robots.interface import ActuatorFrame, FrameError, validate_actuator_frame

_value = st.one_of(st.floats(-12.0, 12.0), st.floats(0.0, 1.0), st.sampled_from(
    [float("nan"), float("inf"), -float("inf"), -0.0, 1.0, 0.0, 10.0, -10.0, 1.0000001, -1e-300]))


def _outcome(check, frame, tick):
    try:
        check(frame, tick)
    except FrameError as exc:
        return str(exc)
    return None


@settings(max_examples=500, deadline=None)
@given(st.lists(_value, min_size=23, max_size=26), st.lists(_value, min_size=23, max_size=26),
       st.integers(0, 3), st.integers(0, 3))
def test_actuator_check_accepts_and_rejects_as_the_full_validation(target, stiffness, tick, expected):
    frame = ActuatorFrame(tick=tick, joint_target=target, joint_stiffness=stiffness)
    assert _outcome(_check_actuator_frame, frame, expected) == _outcome(validate_actuator_frame, frame, expected)


def _wait_for(predicate, timeout: float = 5.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.01)
    return predicate()


def test_interest_follows_a_subscriber_coming_and_going():
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    world, spectator = open_session(listen=[endpoint]), open_session(connect=[endpoint])
    try:
        interest = Interest(world.declare_publisher("spl/fast/world/state"))
        assert not interest.matching
        sub = spectator.declare_subscriber("spl/fast/**", lambda s: None)
        assert _wait_for(lambda: interest.matching)
        sub.undeclare()
        assert _wait_for(lambda: not interest.matching)
        interest.close()
    finally:
        spectator.close()
        world.close()
