"""The collision guard: no walking into a robot the field player knows of (robot filter,
teammates' messages); backing off, passing beside and reaching a ball stay possible."""
import math

import pytest

from behaviours.team.collision_guard import escape_speed, guard_walk, known_robots_rel, lying_known
from behaviours.team.field_player import FieldPlayer
from behaviours.team.params import TeamParams
from field.presets import preset
from gamecontroller.wire import GameState
from robots.comm.team_message import TeamMessage
from robots.motion.request import MotionRequest
from robots.motion.walk_engine import WalkEngine
from robots.representations import (BallModel, Blackboard, Estimate, PoseModel, RobotObstacle,
                                    TeamBallModel, Teammate, GameInfo)

P = TeamParams()


def walk(f, l=0.0, t=0.0):
    return MotionRequest(kind="walk", walk=(f, l, t), speed=1.0)


def closing(motion, rel):
    d = math.hypot(*rel)
    return (motion.walk[0] * rel[0] + motion.walk[1] * rel[1]) / d


def test_no_walking_into_a_robot_at_the_stop_distance():
    out = guard_walk(walk(0.35), [(P.guard_stop_distance - 0.02, 0.0)], P)
    assert closing(out, (1.0, 0.0)) <= 1e-9
    assert abs(out.walk[1]) > 0.05                 # steps round it


def test_slows_in_between_and_leaves_far_robots_alone():
    mid = (P.guard_stop_distance + P.guard_slow_distance) / 2.0
    slowed = guard_walk(walk(0.35), [(mid, 0.0)], P)
    assert 0.0 < closing(slowed, (1.0, 0.0)) < 0.35 * 0.6
    far = walk(0.35)
    assert guard_walk(far, [(P.guard_slow_distance + 0.1, 0.0)], P) is far


def test_backing_off_and_passing_beside_are_left_alone():
    back = walk(-0.2)
    assert guard_walk(back, [(0.3, 0.0)], P) is back
    beside = walk(0.3)
    out = guard_walk(beside, [(0.0, 0.35)], P)       # a robot level with it, to the left
    assert out.walk[0] == pytest.approx(0.3) and out.walk[1] <= 1e-9


def test_steps_round_on_the_side_the_walk_leans_to():
    out = guard_walk(walk(0.3, -0.1), [(0.4, 0.02)], P)
    assert out.walk[1] < 0.0


def test_other_motions_pass_through():
    kick = MotionRequest(kind="kick", kick_foot="left")
    assert guard_walk(kick, [(0.2, 0.0)], P) is kick


def test_a_striker_at_the_ball_may_close_in_on_a_robot_beyond_it():
    robot, ball = (0.40, 0.0), (0.18, 0.0)
    at_ball = guard_walk(walk(0.2), [robot], P, ball_rel=ball)
    assert closing(at_ball, robot) > 0.0
    no_ball = guard_walk(walk(0.2), [robot], P)
    assert closing(no_ball, robot) <= 1e-9


def _board(pose, tracks=(), mates=(), now=10.0, fallen=()):
    b = Blackboard(2, 7)
    b.sim_time = now
    b.estimate = Estimate(pose=PoseModel(pose_team=pose, std=(0.1, 0.1, 0.1), is_lost=False),
                          robots=tuple(tracks), ball=BallModel(), team_ball=TeamBallModel())
    b.game = GameInfo(state=GameState.PLAYING)
    for number, xy, received in mates:
        msg = TeamMessage(player_number=number, team_number=7, pose_team=(xy[0], xy[1], 0.0),
                          ball_team=(0.0, 0.0), sim_time=received, fallen=number in fallen)
        b.teammates[number] = Teammate(msg, received)
    return b


def test_known_robots_are_tracks_and_fresh_teammates_no_track_explains():
    b = _board((1.0, 0.0, math.pi / 2),
               tracks=[RobotObstacle(rel=(0.5, 0.0), side="team", age=0.1),
                       RobotObstacle(rel=(2.0, 0.0), side="opponent", age=3.0)],      # too old
               mates=[(3, (1.0, 0.55), 9.5),      # the track at 0.5 m ahead: the same robot
                      (4, (0.0, 0.0), 9.8),       # 1 m to its left, not seen
                      (5, (3.0, 3.0), 5.0)])      # message too old
    rel = known_robots_rel(b, P)
    assert len(rel) == 2
    assert rel[0] == (0.5, 0.0)
    assert rel[1] == pytest.approx((0.0, 1.0), abs=1e-9)


def test_a_fallen_teammate_is_kept_farther_off():
    # the teammate seen 0.55 m ahead (beyond the stop distance of a standing robot) and
    # heard from, reporting itself fallen: the track carries the lying reach
    track = RobotObstacle(rel=(0.55, 0.0), side="team", age=0.1)
    standing = known_robots_rel(_board((0.0, 0.0, 0.0), tracks=[track], mates=[(3, (0.6, 0.0), 9.8)]), P)
    lying = known_robots_rel(_board((0.0, 0.0, 0.0), tracks=[track], mates=[(3, (0.6, 0.0), 9.8)],
                                    fallen=(3,)), P)
    assert standing == [(0.55, 0.0)] and lying == [(0.55, 0.0, P.guard_lying_reach)]
    assert closing(guard_walk(walk(0.3), standing, P), standing[0][:2]) > 0.0
    assert closing(guard_walk(walk(0.3), lying, P), lying[0][:2]) <= 1e-9
    # unseen, known from its message only: the same
    unseen = known_robots_rel(_board((0.0, 0.0, 0.0), mates=[(3, (0.6, 0.0), 9.8)], fallen=(3,)), P)
    assert unseen == [pytest.approx((0.6, 0.0, P.guard_lying_reach))]


def test_a_fallen_report_is_believed_until_the_referee_would_have_removed_the_robot():
    # the last message (the urgent one sent at the fall) is 8 s old: long past guard_mate_age
    old = 10.0 - 8.0
    lying = known_robots_rel(_board((0.0, 0.0, 0.0), mates=[(3, (0.6, 0.0), old)], fallen=(3,)), P)
    standing = known_robots_rel(_board((0.0, 0.0, 0.0), mates=[(3, (0.6, 0.0), old)]), P)
    assert lying == [pytest.approx((0.6, 0.0, P.guard_lying_reach))] and standing == []
    stale = 10.0 - P.guard_lying_age - 0.1
    assert known_robots_rel(_board((0.0, 0.0, 0.0), mates=[(3, (0.6, 0.0), stale)], fallen=(3,)), P) == []


def test_a_robot_the_camera_sees_lying_is_kept_off_where_it_lies_not_where_it_reports():
    # the teammate lies 0.5 m ahead (seen lying); its own report puts it 0.9 m off, where it
    # believed it stood before the fall
    seen = RobotObstacle(rel=(0.5, 0.0), side="team", age=0.1, fallen=True)
    b = _board((0.0, 0.0, 0.0), tracks=[seen], mates=[(3, (0.5, 0.9), 9.8)], fallen=(3,))
    assert known_robots_rel(b, P) == [(0.5, 0.0, P.guard_lying_reach)]    # no phantom at the report
    assert lying_known(b)
    # unknown side: the same; heard from as standing: still the lying track
    unknown = RobotObstacle(rel=(0.5, 0.0), side="unknown", age=0.1, fallen=True)
    assert known_robots_rel(_board((0.0, 0.0, 0.0), tracks=[unknown]), P) == [(0.5, 0.0, P.guard_lying_reach)]
    assert known_robots_rel(_board((0.0, 0.0, 0.0), tracks=[seen], mates=[(3, (0.5, 0.1), 9.8)]), P) == \
        [(0.5, 0.0, P.guard_lying_reach)]
    # a fallen report far from any lying track is kept, as before
    far = known_robots_rel(_board((0.0, 0.0, 0.0), tracks=[seen], mates=[(4, (0.0, 2.0), 9.8)], fallen=(4,)), P)
    assert far == [(0.5, 0.0, P.guard_lying_reach), pytest.approx((0.0, 2.0, P.guard_lying_reach))]


def test_a_lying_opponent_is_kept_off_unless_the_ball_is_beside_it():
    opp = RobotObstacle(rel=(0.5, 0.0), side="opponent", age=0.1, fallen=True)
    # no ball seen (or far from it): kept off like a lying teammate, and the stand is guarded
    b = _board((0.0, 0.0, 0.0), tracks=[opp])
    assert known_robots_rel(b, P) == [(0.5, 0.0, P.guard_lying_reach)] and lying_known(b)
    far = _board((0.0, 0.0, 0.0), tracks=[opp])
    far.estimate = Estimate(pose=far.estimate.pose, robots=(opp,), team_ball=TeamBallModel(),
                            ball=BallModel(valid=True, rel=(1.5, 1.0), age=0.0))
    assert known_robots_rel(far, P) == [(0.5, 0.0, P.guard_lying_reach)]
    # the ball beside it: the contest for it keeps the plain guard
    near = _board((0.0, 0.0, 0.0), tracks=[opp])
    near.estimate = Estimate(pose=near.estimate.pose, robots=(opp,), team_ball=TeamBallModel(),
                             ball=BallModel(valid=True, rel=(0.5, P.guard_lying_ball - 0.05), age=0.0))
    assert known_robots_rel(near, P) == [(0.5, 0.0)]
    # a teammate's fallen report beside a lying opponent is not taken for that opponent
    heard = known_robots_rel(_board((0.0, 0.0, 0.0), tracks=[opp], mates=[(3, (0.5, 0.8), 9.8)],
                                    fallen=(3,)), P)
    assert heard == [(0.5, 0.0, P.guard_lying_reach), pytest.approx((0.5, 0.8, P.guard_lying_reach))]


def test_inside_a_fallen_teammates_stop_distance_a_robot_steps_back_out():
    lying = [(0.45, 0.0, P.guard_lying_reach)]          # inside 0.42 + 0.25 m
    stand = MotionRequest(kind="stand")
    out = guard_walk(stand, lying, P)
    back = escape_speed(-1.0, 0.0, P)                    # straight back, inside the walk's volume
    assert out.kind == "walk" and closing(out, lying[0][:2]) == pytest.approx(-back)
    assert closing(guard_walk(walk(0.0, 0.2), lying, P), lying[0][:2]) == pytest.approx(-back)
    leaving = walk(-0.3)                                 # already leaving faster: left alone
    assert guard_walk(leaving, lying, P).walk == leaving.walk
    # a standing robot there, or a fallen one beyond its stop distance: no step back
    assert guard_walk(stand, [(0.45, 0.0)], P) is stand
    assert guard_walk(stand, [(0.70, 0.0, P.guard_lying_reach)], P) is stand


def test_the_step_out_of_a_fallen_teammates_way_is_the_walks_whole_speed_with_no_turn():
    # walking round a teammate lying 0.2 m to the left, turning, at half urgency (a robot
    # keeping away from a set play's ball): the step out is not scaled by that walk
    lying = [(0.05, 0.2, P.guard_lying_reach)]
    out = guard_walk(MotionRequest(kind="walk", walk=(0.2, 0.05, 0.8), speed=0.5), lying, P)
    d = math.hypot(0.05, 0.2)
    ux, uy = -0.05 / d, -0.2 / d                         # straight away from it
    assert out.walk[2] == 0.0 and out.speed == 1.0
    assert out.walk[0] == pytest.approx(escape_speed(ux, uy, P) * ux)
    assert out.walk[1] == pytest.approx(escape_speed(ux, uy, P) * uy)
    # the walk engine runs it unscaled: inside its command volume, backwards at 0.6 of forwards
    assert WalkEngine()._clip_request(out.walk, out.speed) == pytest.approx(out.walk)
    f, l = out.walk[:2]
    assert (f / (0.6 * 0.35)) ** 2 + (l / 0.15) ** 2 < 1.0
    # between two lying teammates it leaves along the sum of the ways out; forwards it goes
    # at guard_lying_backoff
    two = [(-0.2, 0.3, P.guard_lying_reach), (-0.2, -0.3, P.guard_lying_reach)]
    out = guard_walk(walk(0.0), two, P)
    assert out.walk[0] == pytest.approx(P.guard_lying_backoff) and out.walk[1] == pytest.approx(0.0, abs=1e-9)


def test_field_player_does_not_walk_into_a_teammate_on_its_way():
    fp = FieldPlayer(2, rules=preset("current"))
    # the striker walks to the ball at (1, 0); a teammate (heard 0.2 s ago) stands 0.35 m ahead
    b = _board((0.0, 0.0, 0.0), mates=[(3, (0.35, 0.0), 9.8)])
    b.estimate = Estimate(pose=b.estimate.pose, robots=(),
                          ball=BallModel(valid=True, seen=True, rel=(1.0, 0.0), team=(1.0, 0.0), age=0.0),
                          team_ball=TeamBallModel(team=(1.0, 0.0), balls_visible_to_team=1))
    out = fp.decide(b)
    assert out.motion.kind == "walk"
    assert out.motion.walk[0] <= 1e-9


def test_a_track_at_the_seen_ball_is_no_robot():
    b = _board((0.0, 0.0, 0.0),
               tracks=[RobotObstacle(rel=(0.27, -0.04), age=0.1),          # on the ball: a ghost
                       RobotObstacle(rel=(0.55, 0.0), side="opponent", age=0.1)])   # beyond it: real
    b.estimate = Estimate(pose=b.estimate.pose, robots=b.estimate.robots,
                          ball=BallModel(valid=True, seen=True, rel=(0.28, -0.05), team=(0.28, -0.05), age=0.0),
                          team_ball=TeamBallModel(team=(0.28, -0.05), balls_visible_to_team=1))
    assert known_robots_rel(b, P) == [(0.55, 0.0)]
    no_ball = _board((0.0, 0.0, 0.0), tracks=[RobotObstacle(rel=(0.27, -0.04), age=0.1)])
    assert known_robots_rel(no_ball, P) == [(0.27, -0.04)]      # without a ball it counts


def test_striker_behind_the_ball_walks_on_to_it_despite_a_ghost_track_at_the_ball():
    from behaviours.team.shared_skills import SharedSkills
    fp = FieldPlayer(2, P, preset("current"), skills=SharedSkills(P))
    b = _board((1.0, 0.0, 0.0), tracks=[RobotObstacle(rel=(0.27, -0.01), age=0.1)])
    b.estimate = Estimate(pose=b.estimate.pose, robots=b.estimate.robots,
                          ball=BallModel(valid=True, seen=True, rel=(0.28, 0.0), team=(1.28, 0.0), age=0.0),
                          team_ball=TeamBallModel(team=(1.28, 0.0), balls_visible_to_team=1))
    out = fp.decide(b)
    assert out.motion.kind == "walk" and out.motion.walk[0] > 0.1     # steps up to the kick window
