"""carry(): from the middle third with no opponent near, the shot is dribbled on."""
import pytest

from behaviours.team.carry import carry
from behaviours.team.params import TeamParams

P = TeamParams()
GOAL = (4.5, 0.0)


def test_a_free_ball_in_the_middle_is_carried_on():
    assert carry((0.0, 0.5), [], "centre", GOAL, False, True, P)
    assert carry((-1.0, 0.5), [(3.0, 0.0)], "left_post", (4.5, 0.5), False, True, P)


@pytest.mark.parametrize("ball", [(1.4, 0.0), (-2.0, 0.0)])
def test_near_enough_to_shoot_or_in_the_own_third_it_kicks(ball):
    assert not carry(ball, [], "centre", GOAL, False, True, P)


def test_an_opponent_near_the_ball_ends_it_with_hysteresis():
    ball = (0.0, 0.0)
    assert not carry(ball, [(1.1, 0.0)], "centre", GOAL, False, True, P)     # 1.1 < 1.2: no start
    assert carry(ball, [(1.1, 0.0)], "centre", GOAL, True, True, P)          # under way: goes on to 1.0
    assert not carry(ball, [(0.0, 0.95)], "centre", GOAL, True, True, P)     # within 1.0: ends


@pytest.mark.parametrize("key", ["dodge_left_0.50", "dribble_right_1.10", None])
def test_only_a_shot_at_the_goal_is_carried(key):
    assert not carry((0.0, 0.0), [], key, GOAL, False, True, P)


def test_not_in_a_set_play():
    assert not carry((0.0, 0.0), [], "centre", GOAL, False, False, P)
    assert not carry(None, [], "centre", GOAL, False, True, P)
