import math

import pytest

from behaviours.team.params import TeamParams
from behaviours.team.time_to_ball import time_to_ball

P = TeamParams()
GOAL = (4.5, 0.0)


def test_straight_walk_at_the_measured_speed():
    t = time_to_ball((0.0, 0.0, 0.0), (2.0, 0.0), GOAL, P)
    assert t == pytest.approx(2.0 / P.walk_speed + P.ramp_time)


def test_turning_and_the_wrong_side_of_the_ball_cost_time():
    ahead = time_to_ball((0.0, 0.0, 0.0), (1.0, 0.0), GOAL, P)
    facing_away = time_to_ball((0.0, 0.0, math.pi), (1.0, 0.0), GOAL, P)
    assert facing_away == pytest.approx(ahead + math.pi / P.turn_speed)
    behind = time_to_ball((2.0, 0.0, math.pi), (1.0, 0.0), GOAL, P)   # between ball and goal
    assert behind > ahead + 2.0


def test_penalties():
    base = time_to_ball((0.0, 0.0, 0.0), (1.0, 0.0), GOAL, P)
    assert time_to_ball((0.0, 0.0, 0.0), (1.0, 0.0), GOAL, P, fallen=True) == pytest.approx(base + P.fallen_penalty)
    assert time_to_ball((0.0, 0.0, 0.0), (1.0, 0.0), GOAL, P, ball_seen=False) == pytest.approx(
        base + P.ball_unseen_penalty)
    assert time_to_ball((0.0, 0.0, 0.0), (1.0, 0.0), GOAL, P, penalized=True) == math.inf
    assert time_to_ball(None, (1.0, 0.0), GOAL, P) == P.ball_unknown_time
    assert time_to_ball((0.0, 0.0, 0.0), None, GOAL, P) == P.ball_unknown_time


def test_capped():
    far = time_to_ball((-40.0, 0.0, math.pi), (40.0, 0.0), GOAL, P, fallen=True, ball_seen=False)
    assert far == P.time_to_ball_cap
