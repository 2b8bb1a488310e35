"""Hand-built blackboards for behaviour tests: a goalie (jersey 1) in PLAYING, localised,
with the ball, teammates and robot-filter tracks given in the team frame."""
from __future__ import annotations

import math

from field import frames
from field.presets import preset
from gamecontroller.wire import GameState
from robots.comm.team_message import TeamMessage
from robots.representations import (BallModel, Blackboard, Estimate, GameInfo, PoseModel, RobotObstacle,
                                    TeamBallModel, Teammate)

DIMS = preset("current").field
GOAL_X = -DIMS.half_length
POST_Y = DIMS.goal_inner_width / 2 + DIMS.post_diameter / 2


def teammate(number: int, pose=(0.0, 0.0, 0.0), ball=None, fallen=False, penalized=False, ball_age=0.1):
    """A teammate's message; `ball` (team frame) gives its distance to the ball."""
    dist = math.hypot(ball[0] - pose[0], ball[1] - pose[1]) if ball is not None else 0.0
    return TeamMessage(player_number=number, team_number=1, pose_team=pose,
                       ball_team=ball if ball is not None else (0.0, 0.0), ball_age=ball_age if ball else 1.0e6,
                       ball_valid=ball is not None, fallen=fallen, penalized=penalized, distance_to_ball=dist)


def board(pose=(GOAL_X + 0.25, 0.0, 0.0), ball=None, ball_seen=True, ball_velocity_team=(0.0, 0.0),
          ball_moving=False, team_ball=None, visible=None, lost=False, robots=(), teammates=(),
          state=GameState.PLAYING, penalized=False, now=10.0, fallen=False, ball_age=0.0,
          active_motion="stand") -> Blackboard:
    """`ball` (team frame) is the goalie's own ball when ball_seen, else only the team ball.
    `robots`: (team-frame point, side) pairs for the robot filter."""
    b = Blackboard(player_number=1, team_number=1)
    b.sim_time = now
    b.game = GameInfo(state=state, penalized=penalized)
    b.active_motion = active_motion
    own = BallModel()
    if ball is not None and ball_seen and pose is not None:
        rel = frames.point_field_to_rel(ball, pose)
        c, s = math.cos(pose[2]), math.sin(pose[2])
        vx, vy = ball_velocity_team
        vel_rel = (c * vx + s * vy, -s * vx + c * vy)
        own = BallModel(valid=True, seen=ball_age == 0.0, rel=rel, team=ball, velocity_rel=vel_rel,
                        velocity_team=ball_velocity_team, moving=ball_moving, age=ball_age, uncertainty=0.05)
    tb = team_ball if team_ball is not None else ball
    n_visible = visible if visible is not None else (1 if (ball is not None and ball_seen) else 0)
    tracks = tuple(RobotObstacle(rel=frames.point_field_to_rel(p, pose), side=side) for p, side in robots)
    b.estimate = Estimate(fallen=fallen,
                          pose=PoseModel(pose_team=pose, std=(0.05, 0.05, 0.05), is_lost=lost),
                          ball=own, robots=tracks,
                          team_ball=TeamBallModel(team=tb, std=0.2, balls_visible_to_team=n_visible))
    b.teammates = {m.player_number: Teammate(m, now - 0.1) for m in teammates}
    return b
