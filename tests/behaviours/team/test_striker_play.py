"""The field player's striker: the shared skill's kick, and the dribble when pressed or
when lining up takes too long."""
import math

from behaviours.team.params import TeamParams
from behaviours.team.striker_play import TeamStriker
from robots.representations import BallModel, Blackboard, Estimate, PoseModel, RobotObstacle, TeamBallModel

GOAL = (4.5, 0.0)


def board(pose, ball_rel, now=10.0, robots=()):
    b = Blackboard(2, 7)
    b.sim_time = now
    c, s = math.cos(pose[2]), math.sin(pose[2])
    team = (pose[0] + c * ball_rel[0] - s * ball_rel[1], pose[1] + s * ball_rel[0] + c * ball_rel[1])
    b.estimate = Estimate(pose=PoseModel(pose_team=pose, std=(0.1, 0.1, 0.1), is_lost=False),
                          ball=BallModel(valid=True, seen=True, rel=ball_rel, team=team, age=0.0),
                          team_ball=TeamBallModel(team=team, balls_visible_to_team=1), robots=tuple(robots))
    return b


def test_kicks_with_the_foot_on_the_balls_side_when_lined_up():
    motion, sub = TeamStriker().strike(board((0.0, 0.0, 0.0), (0.17, 0.05)), GOAL)
    assert (motion.kind, motion.kick_foot, sub) == ("kick", "left", "kick")
    motion, sub = TeamStriker().strike(board((0.0, 0.0, 0.0), (0.17, -0.05)), GOAL)
    assert (motion.kind, motion.kick_foot) == ("kick", "right")


def test_dribbles_at_once_when_an_opponent_is_near_the_ball():
    opp = RobotObstacle(rel=(0.75, 0.1), side="opponent", age=0.1)
    motion, sub = TeamStriker().strike(board((0.0, 0.0, 0.0), (0.30, 0.02), robots=[opp]), GOAL)
    assert sub == "dribble" and motion.kind == "walk"
    assert motion.walk[0] >= 0.2                      # walks the ball forward


def test_dribbles_after_aligning_for_the_patience():
    s = TeamStriker()
    p = TeamParams()
    motion, sub = s.strike(board((0.0, 0.0, 0.0), (0.30, 0.02), now=10.0), GOAL)
    assert sub == "align"
    motion, sub = s.strike(board((0.0, 0.0, 0.0), (0.30, 0.02), now=10.0 + p.dribble_patience / 2), GOAL)
    assert sub == "align"
    motion, sub = s.strike(board((0.0, 0.0, 0.0), (0.30, 0.02), now=10.0 + p.dribble_patience + 0.05), GOAL)
    assert sub == "dribble" and motion.walk[0] > 0.1


def test_no_dribble_facing_away_from_the_target_or_with_the_ball_beside():
    opp = RobotObstacle(rel=(0.6, 0.0), side="opponent", age=0.1)
    _, sub = TeamStriker().strike(board((0.0, 0.0, math.pi), (0.30, 0.0), robots=[opp]), GOAL)
    assert sub != "dribble"                            # it would push the ball to its own goal
    _, sub = TeamStriker().strike(board((0.0, 0.0, 0.0), (0.20, 0.25), robots=[opp]), GOAL)
    assert sub != "dribble"


def test_a_requested_kick_is_held_while_the_ball_stays_in_reach():
    s = TeamStriker()
    motion, sub = s.strike(board((0.0, 0.0, 0.0), (0.17, 0.05)), GOAL)
    assert (motion.kind, motion.kick_foot) == ("kick", "left")
    # the walk's last steps: the ball now 0.235 m ahead and 0.10 m out, outside the window
    # the shared skill kicks in, but the kick still reaches it: held
    motion, sub = s.strike(board((0.0, 0.0, 0.0), (0.235, 0.10), now=10.03), GOAL)
    assert (motion.kind, motion.kick_foot, sub) == ("kick", "left", "kick")
    fresh, _ = TeamStriker().strike(board((0.0, 0.0, 0.0), (0.235, 0.10), now=10.03), GOAL)
    assert fresh.kind != "kick"                       # a new request needs the window
    # out of reach: the kick is given up
    motion, sub = s.strike(board((0.0, 0.0, 0.0), (0.30, 0.05), now=10.06), GOAL)
    assert motion.kind != "kick"


def test_no_hold_after_the_kick_has_run():
    s = TeamStriker()
    s.strike(board((0.0, 0.0, 0.0), (0.17, 0.05)), GOAL)
    b = board((0.0, 0.0, 0.0), (0.17, 0.05), now=11.0)
    b.active_motion = "kick_left"
    motion, _ = s.strike(b, GOAL)
    assert motion.kind == "kick"
    after = board((0.0, 0.0, 0.0), (0.235, 0.10), now=12.5)     # the kick ran, the ball barely moved
    after.active_motion = "to_stance"
    motion, _ = s.strike(after, GOAL)
    assert motion.kind != "kick"                      # line up again instead of standing on a spent request


def test_no_kick_with_the_ball_at_the_toes():
    # 0.12 m ahead the kick only taps the ball (0.3 m/s): step back into the window instead
    motion, sub = TeamStriker().strike(board((0.0, 0.0, 0.0), (0.12, 0.05)), GOAL)
    assert motion.kind == "walk" and motion.walk[0] < 0.0
    motion, _ = TeamStriker().strike(board((0.0, 0.0, 0.0), (0.20, 0.05)), GOAL)
    assert motion.kind == "kick"


# ---- the own-goal guard (behaviours/skills/kick_guard.py) ------------------------------

def _with_heading_std(b, std):
    import msgspec
    pose = msgspec.structs.replace(b.estimate.pose, std=(0.1, 0.1, std))
    b.estimate = msgspec.structs.replace(b.estimate, pose=pose)
    return b


def _lined_up(heading, ball=(-1.0, 0.0), ball_rel=(0.20, 0.05)):
    """The robot with the ball in its kick window, facing `heading` (team frame)."""
    c, s = math.cos(heading), math.sin(heading)
    pose = (ball[0] - (c * ball_rel[0] - s * ball_rel[1]), ball[1] - (s * ball_rel[0] + c * ball_rel[1]), heading)
    target = (ball[0] + 3.0 * c, ball[1] + 3.0 * s)           # straight along its heading
    return pose, target


def test_no_kick_from_the_own_half_towards_the_own_goal():
    # lined up on a target sideways-back (100 deg off +x): the skill would kick
    pose, target = _lined_up(math.radians(100.0))
    motion, sub = TeamStriker().strike(_with_heading_std(board(pose, (0.20, 0.05)), 0.02), target)
    assert motion.kind != "kick" and sub != "kick"
    # the same kick in the opponent half is allowed (the ball cannot roll back to the goal)
    pose, target = _lined_up(math.radians(100.0), ball=(1.0, 0.0))
    motion, sub = TeamStriker().strike(_with_heading_std(board(pose, (0.20, 0.05)), 0.02), target)
    assert motion.kind == "kick"


def test_no_kick_from_the_own_half_when_the_heading_is_too_uncertain():
    pose, target = _lined_up(math.radians(72.0))
    motion, _ = TeamStriker().strike(_with_heading_std(board(pose, (0.20, 0.05)), 0.02), target)
    assert motion.kind == "kick"                              # 72 + 5 deg: within 80
    motion, _ = TeamStriker().strike(_with_heading_std(board(pose, (0.20, 0.05)), 0.10), target)
    assert motion.kind != "kick"                              # 72 + 11.5 deg: the ball may go back


def test_no_dribble_from_the_own_half_towards_the_own_goal():
    heading = math.radians(100.0)
    pose, target = _lined_up(heading, ball_rel=(0.30, 0.02))
    opp_rel = (0.75, 0.1)                                     # an opponent near the ball: dribble
    opp = RobotObstacle(rel=opp_rel, side="opponent", age=0.1)
    _, sub = TeamStriker().strike(_with_heading_std(board(pose, (0.30, 0.02), robots=[opp]), 0.02), target)
    assert sub != "dribble"
    pose, target = _lined_up(heading, ball=(1.0, 0.0), ball_rel=(0.30, 0.02))
    _, sub = TeamStriker().strike(_with_heading_std(board(pose, (0.30, 0.02), robots=[opp]), 0.02), target)
    assert sub == "dribble"


def test_a_requested_kick_is_not_held_once_the_heading_is_too_uncertain():
    pose, target = _lined_up(math.radians(70.0))
    s = TeamStriker()
    motion, _ = s.strike(_with_heading_std(board(pose, (0.20, 0.05)), 0.02), target)
    assert motion.kind == "kick"
    # outside the window but in the kick's reach: held while safe, given up when not
    motion, _ = s.strike(_with_heading_std(board(pose, (0.235, 0.10), now=10.03), 0.02), target)
    assert motion.kind == "kick"
    motion, _ = s.strike(_with_heading_std(board(pose, (0.235, 0.10), now=10.06), 0.15), target)
    assert motion.kind != "kick"


CONTEST = TeamParams(kick_contest_range=0.5)


def test_no_new_kick_with_an_opponent_at_the_ball_but_a_dribble():
    p = CONTEST
    ball = (0.17, 0.05)
    at_ball = RobotObstacle(rel=(ball[0] + 0.30, ball[1] + 0.1), side="opponent", age=0.1)   # 0.32 m from it
    motion, _ = TeamStriker().strike(board((0.0, 0.0, 0.0), ball, robots=[at_ball]), GOAL)
    assert motion.kind == "kick"                      # off by default
    motion, sub = TeamStriker(p).strike(board((0.0, 0.0, 0.0), ball, robots=[at_ball]), GOAL)
    assert sub == "dribble" and motion.kind == "walk" and motion.walk[0] > 0.1
    farther = RobotObstacle(rel=(ball[0] + p.kick_contest_range + 0.2, ball[1]), side="opponent", age=0.1)
    motion, sub = TeamStriker(p).strike(board((0.0, 0.0, 0.0), ball, robots=[farther]), GOAL)
    assert (motion.kind, sub) == ("kick", "kick")
    mate = RobotObstacle(rel=at_ball.rel, side="teammate", age=0.1)
    motion, _ = TeamStriker(p).strike(board((0.0, 0.0, 0.0), ball, robots=[mate]), GOAL)
    assert motion.kind == "kick"                      # only an opponent contests the ball


def test_a_kick_asked_for_is_held_when_an_opponent_comes_to_the_ball():
    s = TeamStriker(CONTEST)
    ball = (0.17, 0.05)
    motion, _ = s.strike(board((0.0, 0.0, 0.0), ball), GOAL)
    assert motion.kind == "kick"
    at_ball = RobotObstacle(rel=(ball[0] + 0.30, ball[1]), side="opponent", age=0.1)
    motion, sub = s.strike(board((0.0, 0.0, 0.0), ball, now=10.03, robots=[at_ball]), GOAL)
    assert (motion.kind, sub) == ("kick", "kick")    # the walk is already stopping for it


def test_a_track_at_the_ball_does_not_contest_the_kick():
    p = CONTEST
    ball = (0.17, 0.05)
    ghost = RobotObstacle(rel=(ball[0] + 0.5 * p.guard_ball_ghost, ball[1]), side="opponent", age=0.1)
    motion, _ = TeamStriker(p).strike(board((0.0, 0.0, 0.0), ball, robots=[ghost]), GOAL)
    assert motion.kind == "kick"
