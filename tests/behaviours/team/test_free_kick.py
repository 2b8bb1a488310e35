"""The free kick direction beyond shooting range: forward, the clear direction nearest to
the one the striker comes from, kept while clear and not much worse than the best."""
import math
from dataclasses import replace

from behaviours.team.field_player import FieldPlayer
from behaviours.team.free_kick import least_turn_target
from behaviours.team.params import TeamParams
from behaviours.team.shared_skills import SharedSkills
from field.presets import preset
from gamecontroller.wire import GameState
from robots.representations import (BallModel, Blackboard, Estimate, GameInfo, PoseModel, RobotObstacle,
                                    TeamBallModel)

DIMS = preset("current").field
P = replace(TeamParams(), free_kick_distance=3.2)     # on (off by default: params.py)


def _heading(ball, target):
    return math.atan2(target[1] - ball[1], target[0] - ball[0])


def test_a_striker_coming_from_the_side_kicks_the_way_it_comes():
    ball = (0.0, 0.0)
    robot = (-0.5, -0.7)                      # behind and to the right: it comes at 54 deg
    key, target = least_turn_target(ball, robot, [], DIMS, None, P)
    come = math.atan2(0.7, 0.5)
    turn = abs(math.remainder(_heading(ball, target) - come, math.tau))
    assert key == "free_+2" and turn < abs(come)      # turned less than towards the goal centre
    assert math.isclose(math.dist(ball, target), P.free_kick_aim)


def test_within_shooting_range_the_shot_decides():
    assert least_turn_target((DIMS.half_length - P.free_kick_distance + 0.1, 0.0), (0.0, -1.0), [],
                             DIMS, None, P) is None


def test_an_opponent_on_the_nearest_line_sends_it_to_the_next():
    ball, robot = (0.0, 0.0), (-0.5, -0.7)
    h = 2 * P.free_kick_step
    opp = (0.9 * math.cos(h), 0.9 * math.sin(h))      # on the line the robot would take
    assert least_turn_target(ball, robot, [], DIMS, None, P)[0] == "free_+2"
    key, target = least_turn_target(ball, robot, [opp], DIMS, None, P)
    assert key == "free_+1"                           # the next clear one (+3 would roll out)


def test_no_direction_rolls_out_over_a_touchline_or_the_goal_line_beside_the_goal():
    ball = (0.0, DIMS.half_width - 0.6)               # near the left touchline
    key, target = least_turn_target(ball, (-0.3, ball[1] + 0.6), [], DIMS, None, P)
    h = _heading(ball, target)
    assert abs(ball[1] + P.free_kick_roll * math.sin(h)) <= DIMS.half_width - P.shot_dodge_margin
    ball = (0.5, 0.0)                                 # 4 m from the goal: a roll reaches the goal line
    key, target = least_turn_target(ball, (0.2, -0.9), [], DIMS, None, P)
    h = _heading(ball, target)
    y_at_line = ball[1] + (DIMS.half_length - ball[0]) * math.tan(h)
    assert ball[0] + P.free_kick_roll * math.cos(h) <= DIMS.half_length or abs(y_at_line) <= DIMS.goal_inner_width / 2


def test_from_the_own_half_never_more_than_the_guards_angle_off_forward():
    from behaviours.skills.kick_guard import KICK_GUARD
    ball = (-2.0, 0.0)
    for robot in ((-2.0, -1.0), (-2.0, 1.0), (-1.5, -0.9)):
        key, target = least_turn_target(ball, robot, [], DIMS, None, P)
        assert abs(_heading(ball, target)) <= KICK_GUARD.max_target_angle + 1e-9


def test_the_previous_direction_is_kept_while_it_is_nearly_as_good():
    ball = (0.0, 0.0)
    first, _ = least_turn_target(ball, (-0.5, -0.7), [], DIMS, None, P)
    # the robot walks a little: the best would now be the next direction, within the margin
    robot = (-0.7, -0.283)                    # it comes at 22 deg: the 20 deg one is best
    best, _ = least_turn_target(ball, robot, [], DIMS, None, P)
    kept, _ = least_turn_target(ball, robot, [], DIMS, first, P)
    assert best != first and kept == first
    # ... but not once it is far worse
    far, _ = least_turn_target(ball, (-0.7, 0.5), [], DIMS, first, P)
    assert far != first


def _board(pose, ball_team, robots=()):
    b = Blackboard(2, 7)
    b.sim_time = 10.0
    rel_x, rel_y = ball_team[0] - pose[0], ball_team[1] - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    b.estimate = Estimate(pose=PoseModel(pose_team=pose, std=(0.1, 0.1, 0.1), is_lost=False),
                          ball=BallModel(valid=True, seen=True, rel=(c * rel_x + s * rel_y, -s * rel_x + c * rel_y),
                                         team=ball_team, age=0.0),
                          team_ball=TeamBallModel(team=ball_team, balls_visible_to_team=1), robots=robots)
    b.game = GameInfo(state=GameState.PLAYING)
    return b


def test_the_field_player_strikes_the_free_direction_beyond_range_and_shoots_within():
    fp = FieldPlayer(2, P, preset("current"), skills=SharedSkills(P))
    # an opponent 1 m from the ball (so the ball is not carried on: carry_clear)
    opp = RobotObstacle(rel=(1.672, 0.305), side="opponent", age=0.1)   # at (0.3, 0.8)
    out = fp.decide(_board((-0.5, -0.7, 0.9), (0.0, 0.0), (opp,)))
    assert out.decision.sub_state == "strike" and out.decision.values["shot"].startswith("free_")
    fp = FieldPlayer(2, P, preset("current"), skills=SharedSkills(P))
    out = fp.decide(_board((2.0, -0.7, 0.9), (2.5, 0.0), (opp,)))
    assert out.decision.values["shot"] in ("centre", "left_post", "right_post")


def test_off_by_default():
    assert least_turn_target((-4.0, 2.5), (-4.5, 2.0), [], DIMS, None, TeamParams()) is None
