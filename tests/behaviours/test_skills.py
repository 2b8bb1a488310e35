"""The skills the goalie calls: walkToPoint, searchForBall, lostScanSkill, the Striker
skill, and the shared ball-zone predicates."""
import math

import pytest

from behaviours import zones
from behaviours.skills.lost_scan import LOST_SCAN, lost_scan_skill
from behaviours.skills.search import search_for_ball
from behaviours.skills.striker import STRIKER, striker
from behaviours.skills.walk import walk_to_point
from boards import DIMS, GOAL_X, board
from robots.motion.walk_engine import WalkParameters

W = WalkParameters()


def test_walk_to_point_faces_the_target_when_far_and_respects_the_walk_limits():
    m = walk_to_point(board(pose=(0.0, 0.0, 0.0), ball=None), (3.0, 0.5, 0.0))
    f, l, t = m.walk
    assert m.kind == "walk" and 0.0 < f <= W.max_forward and abs(l) <= W.max_left and abs(t) <= W.max_turn
    assert t > 0.0                                          # turns towards the target's bearing
    behind = walk_to_point(board(pose=(0.0, 0.0, 0.0), ball=None), (-3.0, 0.0, 0.0))
    assert behind.walk[0] == 0.0 and behind.walk[2] != 0.0   # turn on the spot first


def test_walk_to_point_keep_facing_and_urgency():
    b = board(pose=(0.0, 0.0, 0.0), ball=(0.0, 2.0))         # ball to the left
    m = walk_to_point(b, (2.0, 0.0, 0.0), urgency=0.6, keep_facing=True)
    assert m.walk[2] > 0.0 and m.walk[0] > 0.0 and m.speed == pytest.approx(0.6)
    at = walk_to_point(board(pose=(1.0, 1.0, 0.2), ball=None), (1.01, 1.0, 0.2))
    assert at.kind == "stand"


def test_walk_to_point_avoids_a_robot_on_the_way():
    target = (2.0, 0.0, 0.0)
    blocked = board(pose=(0.0, 0.0, 0.0), ball=None, robots=[((0.4, 0.05), "opponent")])
    free = walk_to_point(board(pose=(0.0, 0.0, 0.0), ball=None), target, keep_facing=True, face_team=(5.0, 0.0))
    dodge = walk_to_point(blocked, target, keep_facing=True, face_team=(5.0, 0.0))
    assert free.walk[1] == pytest.approx(0.0, abs=1e-9)
    assert dodge.walk[1] < -0.02                              # the robot is left of the path: go right
    off = walk_to_point(blocked, target, keep_facing=True, face_team=(5.0, 0.0), use_avoidance=False)
    assert off.walk[1] == pytest.approx(0.0, abs=1e-9)
    post = walk_to_point(board(pose=(0.0, 0.0, 0.0), ball=None), target, keep_facing=True, face_team=(5.0, 0.0),
                         fixed_obstacles_team=((0.4, -0.05),))
    assert post.walk[1] > 0.02


def test_search_for_ball_turns_in_a_circle_or_towards_a_hint():
    assert search_for_ball(board(ball=None)).walk == (0.0, 0.0, pytest.approx(0.6))
    right = search_for_ball(board(pose=(0.0, 0.0, 0.0), ball=None), hint_team=(0.0, -2.0))
    assert right.walk[2] < 0.0 and right.walk[0] == 0.0
    ahead = search_for_ball(board(pose=(0.0, 0.0, 0.0), ball=None), hint_team=(2.0, 0.05))
    assert ahead.walk[0] > 0.0


def test_lost_scan_turns_slowly_both_ways_and_scans_low():
    turns = [lost_scan_skill(t * 0.1)[0].walk[2] for t in range(100)]
    assert max(turns) == pytest.approx(LOST_SCAN.turn) and min(turns) == pytest.approx(-LOST_SCAN.turn)
    assert LOST_SCAN.turn < W.max_turn / 2
    heads = [lost_scan_skill(t * 0.1)[1] for t in range(100)]
    assert all(h.pitch == pytest.approx(LOST_SCAN.head_pitch) for h in heads)
    assert max(h.yaw for h in heads) > 0.8 and min(h.yaw for h in heads) < -0.8


def test_striker_approaches_from_behind_then_kicks_with_the_foot_on_the_balls_side():
    target = (4.5, 0.0)
    ball = (0.0, 0.0)
    # in front of the ball: go round it
    front = striker(board(pose=(0.5, 0.1, math.pi), ball=ball), target)
    assert front.sub_state == "approach"
    # behind, aligned, ball in the kick window on the left foot
    left = striker(board(pose=(-STRIKER.kick_x, -STRIKER.kick_y, 0.0), ball=ball), target)
    assert left.sub_state == "kick" and left.motion.kind == "kick" and left.motion.kick_foot == "left"
    right = striker(board(pose=(-STRIKER.kick_x, STRIKER.kick_y, 0.0), ball=ball), target)
    assert right.motion.kick_foot == "right"
    # behind but off the kick window: small steps
    align = striker(board(pose=(-0.25, -0.05, 0.0), ball=ball), target)
    assert align.sub_state == "align" and align.motion.kind == "walk" and align.motion.walk[0] > 0.0


def test_striker_going_round_the_ball_keeps_it_in_the_bottom_cameras_view():
    """A robot beside or in front of the ball turns its walk's heading towards the ball just
    enough that the ball stays within `ball_view` of it: facing the kick line, the ball
    passed beside the robot where the shoulder hides it, and it was lost at the feet."""
    target, ball = (4.5, 0.0), (0.0, 0.0)
    for pose in ((0.1, 0.3, -math.pi / 2), (0.3, 0.25, math.pi), (-0.05, 0.5, 0.0), (0.0, -0.35, 0.0)):
        action = striker(board(pose=pose, ball=ball), target)
        assert action.sub_state == "approach" and action.motion.kind == "walk"
        turn = action.motion.walk[2]
        # the heading the walk turns towards (it turns at a bounded rate, so test its sign)
        bearing = math.atan2(ball[1] - pose[1], ball[0] - pose[0])
        off = math.remainder(bearing - pose[2], math.tau)
        if abs(off) > STRIKER.ball_view:
            assert turn * off > 0.0, (pose, turn, off)      # turns towards the ball
    # behind the ball on the kick line the heading is the kick's, untouched
    behind = striker(board(pose=(-0.6, 0.0, 0.0), ball=ball), target)
    assert behind.sub_state == "approach" and abs(behind.motion.walk[2]) < 1e-6


def test_striker_honours_the_kick_heading_limit():
    import dataclasses
    target = (-4.5, 0.0)                                     # straight at the own goal
    pose = (STRIKER.kick_x, STRIKER.kick_y, math.pi)         # behind the ball, facing -x
    assert striker(board(pose=pose, ball=(0.0, 0.0)), target).motion.kind == "kick"
    limited = dataclasses.replace(STRIKER, max_kick_heading_team=math.radians(80))
    assert striker(board(pose=pose, ball=(0.0, 0.0)), target, limited).motion.kind != "kick"


def test_ball_zones():
    assert zones.is_ball_in_goal_box(DIMS, (GOAL_X + 0.3, 1.0))
    assert not zones.is_ball_in_goal_box(DIMS, (GOAL_X + 0.7, 0.0))
    assert not zones.is_ball_in_goal_box(DIMS, None)
    assert zones.ball_near_goal_box(DIMS, (GOAL_X + 0.9, 1.3), 1.0, 1.4)
    assert not zones.ball_near_goal_box(DIMS, (GOAL_X + 1.1, 0.0), 1.0, 1.4)
    assert zones.ball_in_aggro_zone(DIMS, (GOAL_X + 1.9, -1.4), 2.0, 1.5)
    assert not zones.ball_in_aggro_zone(DIMS, (GOAL_X + 1.9, -1.6), 2.0, 1.5)
    assert zones.is_ball_on_our_side((-0.1, 0.0)) and not zones.is_ball_on_our_side((0.1, 0.0))
