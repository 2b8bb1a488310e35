"""The shot target: the goal centre when the path is clear, a post or a dodge past an
opponent on the line, the previous choice kept while clear."""
import math

from behaviours.team.field_player import FieldPlayer
from behaviours.team.params import TeamParams
from behaviours.team.shot_target import is_dribble, shot_target
from field.presets import preset
from gamecontroller.wire import GameState
from robots.representations import (BallModel, Blackboard, Estimate, GameInfo, PoseModel, RobotObstacle,
                                    TeamBallModel)

DIMS = preset("current").field
P = TeamParams()


def _clear(ball, target, opp):
    dx, dy = target[0] - ball[0], target[1] - ball[1]
    n = math.hypot(dx, dy)
    rx, ry = opp[0] - ball[0], opp[1] - ball[1]
    along = (rx * dx + ry * dy) / n
    return along <= 0.0 or abs(-rx * dy / n + ry * dx / n) >= P.shot_block_width


def test_goal_centre_when_nothing_is_in_the_way():
    # behind the ball, far beside the line, and beyond the blocking range on the line
    key, target = shot_target((1.5, 0.0), [(0.5, 0.0), (3.0, 2.0), (1.5 + P.shot_block_range + 0.2, 0.0)],
                              DIMS, None, P)
    assert key == "centre" and target == (DIMS.half_length, 0.0)


def test_a_post_when_the_goalie_stands_in_the_centre():
    key, target = shot_target((3.5, 0.2), [(4.3, 0.0)], DIMS, None, P)
    assert key in ("left_post", "right_post") and target[0] == DIMS.half_length
    assert key == "left_post"                          # the near post: the ball is at +y
    assert _clear((3.5, 0.2), target, (4.3, 0.0))


def test_past_the_opposing_striker_lined_up_on_the_other_side_of_the_ball():
    # coming to the ball, 0.6 m ahead, on the line; far enough back for the dodge kick's
    # 5 m roll to stay on the pitch
    ball, opp = (-1.5, 0.0), (-0.9, 0.0)
    key, target = shot_target(ball, [opp], DIMS, None, P)
    assert key.startswith("dodge") and not is_dribble(key)
    assert _clear(ball, target, opp)
    assert target[0] > ball[0] and abs(target[1]) <= DIMS.half_width - P.shot_dodge_margin


def test_the_previous_choice_is_kept_while_clear():
    first, _ = shot_target((3.5, -0.1), [(4.3, 0.05)], DIMS, None, P)
    assert first == "right_post"
    # the goalie moves a little: the centre is still blocked, the left post is clear too, but
    # the robot keeps lining up on the right post
    again, _ = shot_target((3.5, -0.1), [(4.3, 0.1)], DIMS, first, P)
    assert again == first
    freed, _ = shot_target((3.5, -0.1), [], DIMS, first, P)
    assert freed == first                              # still clear: no hop back to the centre


def test_everything_blocked_goes_for_the_centre():
    wall = [(1.0 + 0.6 * math.cos(a), 0.6 * math.sin(a)) for a in (-1.1, -0.5, -0.12, 0.0, 0.12, 0.5, 1.1)]
    key, _ = shot_target((1.0, 0.0), wall, DIMS, None, P)
    assert key == "centre"


def test_everything_blocked_by_an_opponent_at_the_ball_turns_farthest_from_it():
    """Near the touchline only the dodges towards the middle are candidates; an opponent
    face to face at the ball blocks them all: the one turned farthest from it, not the goal
    centre into its shins."""
    ball = (1.45, -2.24)
    goal_dir = math.atan2(-ball[1], DIMS.half_length - ball[0])
    opp_dir = goal_dir - 0.4                        # between the ball and the goal, 0.22 m on
    opp = (ball[0] + 0.22 * math.cos(opp_dir), ball[1] + 0.22 * math.sin(opp_dir))
    key, target = shot_target(ball, [opp], DIMS, None, P)
    h = math.atan2(target[1] - ball[1], target[0] - ball[0])
    assert key != "centre"
    assert abs(math.remainder(h - opp_dir, math.tau)) > 0.4 + 0.3     # turned well past the centre's line
    again, _ = shot_target(ball, [opp], DIMS, key, P)
    assert again == key                             # kept on the next frame


def test_field_player_aims_past_an_opponent_in_front_of_the_ball():
    from behaviours.team.shared_skills import SharedSkills
    fp = FieldPlayer(2, P, preset("current"), skills=SharedSkills(P))
    b = Blackboard(2, 7)
    b.sim_time = 10.0
    # the opponent 1.0 m on (beyond the wing clearance's 0.9 m), the ball in the own half
    b.estimate = Estimate(pose=PoseModel(pose_team=(-2.0, 0.0, 0.0), std=(0.1, 0.1, 0.1), is_lost=False),
                          ball=BallModel(valid=True, seen=True, rel=(0.5, 0.0), team=(-1.5, 0.0), age=0.0),
                          team_ball=TeamBallModel(team=(-1.5, 0.0), balls_visible_to_team=1),
                          robots=(RobotObstacle(rel=(1.5, 0.0), side="opponent", age=0.1),))
    b.game = GameInfo(state=GameState.PLAYING)
    out = fp.decide(b)
    # beyond shooting range the direction is free (free_kick.py): one off the opponent's line
    shot = out.decision.values["shot"]
    assert shot.startswith(("dodge", "free_")) and shot != "free_+0"


def test_a_dodge_that_would_roll_out_over_the_goal_line_is_dribbled():
    # striker_scores_past_opponent_on_the_line: the ball 3 m out, an opponent 0.9 m on, on
    # the line; every clear dodge kick rolls over the goal line beside the goal
    ball, opp = (1.5, 0.0), (2.4, 0.0)
    key, target = shot_target(ball, [opp], DIMS, None, P)
    assert is_dribble(key) and _clear(ball, target, opp)
    # dribbled on: once a shot at the goal is clear, the dribble ends
    key2, target2 = shot_target((2.1, 0.35), [opp], DIMS, key, P)
    assert key2 in ("centre", "left_post", "right_post") and target2[0] == DIMS.half_length
    # while no shot is clear the dribble goes on
    key3, _ = shot_target((1.7, 0.1), [opp], DIMS, key, P)
    assert is_dribble(key3)


def test_the_field_player_dribbles_a_dodge_that_would_roll_out():
    from behaviours.team.shared_skills import SharedSkills
    fp = FieldPlayer(2, P, preset("current"), skills=SharedSkills(P))
    b = Blackboard(2, 7)
    b.sim_time = 10.0
    # lined up behind the ball on the dodge line, the ball in the kick window
    ball = (1.5, 0.0)
    _, target = shot_target(ball, [(2.4, 0.0)], DIMS, None, P)
    h = math.atan2(target[1] - ball[1], target[0] - ball[0])
    c, s = math.cos(h), math.sin(h)
    rel = (0.20, 0.05)
    pose = (ball[0] - (c * rel[0] - s * rel[1]), ball[1] - (s * rel[0] + c * rel[1]), h)
    ox, oy = 2.4 - pose[0], 0.0 - pose[1]
    opp_rel = (c * ox + s * oy, -s * ox + c * oy)
    b.estimate = Estimate(pose=PoseModel(pose_team=pose, std=(0.1, 0.1, 0.05), is_lost=False),
                          ball=BallModel(valid=True, seen=True, rel=rel, team=ball, age=0.0),
                          team_ball=TeamBallModel(team=ball, balls_visible_to_team=1),
                          robots=(RobotObstacle(rel=opp_rel, side="opponent", age=0.1),))
    b.game = GameInfo(state=GameState.PLAYING)
    out = fp.decide(b)
    assert is_dribble(out.decision.values["shot"])
    assert out.motion.kind == "walk" and out.decision.values["skill"] == "dribble"
    assert out.motion.walk[0] > 0.1                    # walks the ball on


def test_no_dodge_that_rolls_the_ball_over_the_touchline():
    ball = (0.5, 2.3)                                  # near the left touchline
    key, target = shot_target(ball, [(0.8, 2.3)], DIMS, None, P)
    if key.startswith("dodge"):
        h = math.atan2(target[1] - ball[1], target[0] - ball[0])
        assert abs(ball[1] + 5.0 * math.sin(h)) <= DIMS.half_width - P.shot_dodge_margin


def test_a_noisy_opponent_beside_the_line_does_not_flip_the_choice():
    ball = (1.8, 0.0)
    chosen, _ = shot_target(ball, [(2.7, 0.25 + P.shot_switch_margin / 2)], DIMS, None, P)
    assert chosen != "centre"                          # too near the centre line for a new choice
    # the track jitters towards and away from the line: the choice stays
    for y in (0.20, 0.30, 0.24, 0.31):
        again, _ = shot_target(ball, [(2.7, y)], DIMS, chosen, P)
        assert again == chosen


def test_a_track_at_the_ball_blocks_nothing():
    # the robot filter's ghost tracks at the ball, nearer than any robot's centre can be
    # (guard_ball_ghost, collision_guard.py): no dodge for them
    key, _ = shot_target((1.5, 0.0), [(1.58, -0.05), (1.55, 0.08)], DIMS, None, P)
    assert key == "centre"


def _angle_off(ball, target, opp) -> float:
    a = math.atan2(target[1] - ball[1], target[0] - ball[0])
    b = math.atan2(opp[1] - ball[1], opp[0] - ball[0])
    return abs(math.atan2(math.sin(a - b), math.cos(a - b)))


def test_an_opponent_lined_up_at_the_ball_blocks_the_kicks_pointing_at_it():
    # the opposing striker face to face: its centre 0.22 m beyond the ball on the line to
    # the goal centre, nearer than shot_block_near, its feet at the ball
    # in mid-pitch: no kick past it stays on the pitch, so the ball is dribbled past it
    ball, opp = (-1.5, 0.0), (-1.28, 0.0)
    key, target = shot_target(ball, [opp], DIMS, None, P)
    assert is_dribble(key)
    assert _angle_off(ball, target, opp) >= P.shot_contest_angle
    assert abs(target[1]) <= DIMS.half_width - P.shot_dodge_margin
    # nearer a touchline, with it towards the touchline, a kick past it towards the middle
    # stays on the pitch
    ball, opp = (-1.5, 1.8), (-1.5 + 0.22 * math.cos(0.3), 1.8 + 0.22 * math.sin(0.3))
    key, target = shot_target(ball, [opp], DIMS, None, P)
    assert key.startswith("dodge") and not is_dribble(key)
    assert _angle_off(ball, target, opp) >= P.shot_contest_angle
    # off to one side of the line: the dodge away from it
    opp_left = (ball[0] + 0.25 * math.cos(0.3), 0.25 * math.sin(0.3))
    key, target = shot_target(ball, [opp_left], DIMS, None, P)
    assert target[1] < ball[1] and _angle_off(ball, target, opp_left) >= P.shot_contest_angle


def test_an_opponent_at_the_ball_but_behind_the_kick_or_a_ghost_on_it_does_not_block():
    ball = (1.5, 0.0)
    assert shot_target(ball, [(1.3, 0.05)], DIMS, None, P)[0] == "centre"                    # behind
    assert shot_target(ball, [(1.5 + P.guard_ball_ghost * 0.5, 0.0)], DIMS, None, P)[0] == "centre"  # a ghost
    assert shot_target(ball, [(1.5 + 0.15, 0.45)], DIMS, None, P)[0] == "centre"              # well aside
