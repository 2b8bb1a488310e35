"""The own-goal guard (behaviours/skills/kick_guard.py): targets from the own half are
turned forward, and a kick or dribble whose heading (widened by its uncertainty) could
send the ball towards the own goal is refused."""
import math

from behaviours.skills.kick_guard import KICK_GUARD, forward_target, push_safe

DEG = math.pi / 180.0


def _angle(ball, target):
    return math.atan2(target[1] - ball[1], target[0] - ball[0])


def test_a_steep_target_from_the_own_half_is_turned_forward_keeping_its_distance():
    ball = (-0.3, 0.1)
    wing = (0.0, 2.5)                                  # 83 deg off +x
    t = forward_target(ball, wing)
    assert abs(_angle(ball, t) - KICK_GUARD.max_target_angle) < 1e-9
    assert math.isclose(math.dist(ball, t), math.dist(ball, wing))
    right = forward_target((-2.0, 0.0), (-2.5, -1.0))  # backwards, to the right
    assert abs(_angle((-2.0, 0.0), right) + KICK_GUARD.max_target_angle) < 1e-9
    assert right[0] > -2.0


def test_targets_already_forward_or_from_the_opponent_half_are_kept():
    assert forward_target((-2.0, 0.0), (4.5, 0.0)) == (4.5, 0.0)
    assert forward_target((1.0, 0.0), (0.0, 2.5)) == (0.0, 2.5)


def test_a_push_in_the_own_half_needs_the_widened_heading_within_the_limit():
    ball = (-1.0, 0.0)
    assert push_safe((-1.2, 0.0, 0.0), 0.05, ball)
    assert push_safe((-1.2, 0.0, 70 * DEG), 0.02, ball)
    # 70 deg with a 0.1 rad heading sigma: 70 + 11.5 deg > 80
    assert not push_safe((-1.2, 0.0, 70 * DEG), 0.1, ball)
    assert not push_safe((-1.2, 0.0, 100 * DEG), 0.0, ball)     # sideways-back
    assert not push_safe((-1.2, 0.0, math.pi), 0.0, ball)       # straight at the own goal
    assert not push_safe((-1.2, 0.0, -78 * DEG), 0.0, ball)     # the kick's own spread
    assert not push_safe((-1.2, 0.0, 0.0), 0.05, ball, lost=True)
    assert not push_safe((-1.2, 0.0, 0.0), float("nan"), ball)
    assert not push_safe(None, 0.05, ball) and not push_safe((-1.2, 0.0, 0.0), 0.05, None)


def test_a_push_in_the_opponent_half_is_always_allowed():
    assert push_safe((1.2, 0.0, math.pi), 1.0, (1.0, 0.0))
