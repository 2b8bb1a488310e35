"""What the goalie's conditions read, taken from the blackboard once per decide() call.

The seed's names: isLost, isMyBallSeen, ballsVisibleToTeam, myDistToBall, enemyRobots,
teammates. "The ball position that the goalie sees is always used if its available, since
its the most accurate. If its not available, filtered team ball position is used instead"
(5.4.1 step 4): `ball_team` / `ball_rel` are the own ball when seen, else the team ball
(through the pose into the robot frame), else None.
"""
from __future__ import annotations

import math

from behaviours.goalie.params import GoalieParams
from behaviours.skills.geometry import rel_to_team, team_to_rel
from field.presets import FieldDims
from robots.comm.team_message import TeamMessage
from robots.representations import Blackboard
from robots.sensing.team_ball import TEAM_BALL_SEEN_RECENTLY


class Situation:
    __slots__ = ("now", "pose", "is_lost", "fallen", "my_ball_seen", "ball_team", "ball_rel",
                 "ball_source", "ball_vel_rel", "ball_vel_team", "ball_moving", "balls_visible_to_team",
                 "my_dist_to_ball", "enemies_rel", "robots_rel", "teammates", "goal_x", "goal_post_y",
                 "ball_seen_for")

    def __init__(self) -> None:
        self.now = 0.0
        self.pose: tuple[float, float, float] | None = None
        self.is_lost = True
        self.fallen = False
        self.my_ball_seen = False
        self.ball_team: tuple[float, float] | None = None
        self.ball_rel: tuple[float, float] | None = None
        self.ball_source = "none"            # "own" | "team" | "none"
        self.ball_vel_rel = (0.0, 0.0)
        self.ball_vel_team = (0.0, 0.0)
        self.ball_moving = False
        self.balls_visible_to_team = 0
        self.my_dist_to_ball = math.inf
        self.enemies_rel: list[tuple[float, float]] = []     # robot filter: opponents
        self.robots_rel: list[tuple[float, float]] = []      # robot filter: every track
        self.teammates: list[TeamMessage] = []               # present, not this robot
        self.goal_x = 0.0
        self.goal_post_y = 0.0
        # s the own ball has been seen without a break (isMyBallSeen); the goalie sets it,
        # inf: long enough for the robot filter to report the robots beside it
        self.ball_seen_for = math.inf

    def dist_to_ball(self, point_rel: tuple[float, float]) -> float:
        """A robot-frame point's distance to the ball (inf without a ball)."""
        b = self.ball_rel
        if b is None:
            return math.inf
        return math.hypot(point_rel[0] - b[0], point_rel[1] - b[1])


def goal_post_y(dims: FieldDims) -> float:
    """GOAL_POST_Y: the post centres' |y| (the inner width plus a post's radius each side)."""
    return dims.goal_inner_width / 2.0 + dims.post_diameter / 2.0


def situation(board: Blackboard, params: GoalieParams, dims: FieldDims,
              ball_age: float | None = None) -> Situation:
    """`ball_age`: the own ball's age for isMyBallSeen (behaviours.goalie.ball_memory: the
    localise window does not age it); None: the ball filter's."""
    s = Situation()
    est = board.estimate
    s.now = board.sim_time
    s.goal_x = -dims.half_length
    s.goal_post_y = goal_post_y(dims)
    pose = est.pose.pose_team
    s.pose = pose
    s.is_lost = est.pose.is_lost
    s.fallen = est.fallen
    ball = est.ball
    age = ball.age if ball_age is None else ball_age
    s.my_ball_seen = ball.valid and ball.rel is not None and age < params.my_ball_seen_age
    s.ball_vel_rel = ball.velocity_rel
    s.ball_vel_team = ball.velocity_team
    s.ball_moving = ball.moving and s.my_ball_seen
    s.balls_visible_to_team = est.team_ball.balls_visible_to_team
    if ball_age is not None:
        # ballsVisibleToTeam counts this robot by its ball filter's age (robots/sensing/
        # team_ball.py); here by the same isMyBallSeen as the rest of 5.8
        own_counted = ball.valid and ball.age < TEAM_BALL_SEEN_RECENTLY
        others = max(0, s.balls_visible_to_team - (1 if own_counted else 0))
        s.balls_visible_to_team = others + (1 if s.my_ball_seen else 0)
    if s.my_ball_seen:
        s.ball_rel = ball.rel
        s.ball_team = ball.team if ball.team is not None else (
            rel_to_team(ball.rel, pose) if pose is not None else None)
        s.ball_source = "own"
    elif est.team_ball.team is not None:
        s.ball_team = est.team_ball.team
        s.ball_rel = team_to_rel(est.team_ball.team, pose) if pose is not None else None
        s.ball_source = "team"
    if s.ball_rel is not None:
        s.my_dist_to_ball = math.hypot(s.ball_rel[0], s.ball_rel[1])
    for track in est.robots:
        s.robots_rel.append(track.rel)
        if track.side == "opponent":
            s.enemies_rel.append(track.rel)
    me = board.player_number
    s.teammates = [t.message for t in board.present_teammates() if t.message.player_number != me]
    return s
