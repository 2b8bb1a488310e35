"""The shared skills (behaviours/skills/) and head skills as the field player's Skills and
HeadPolicy (behaviours/team/seam.py): the same walkToPoint, Striker skill and head
skills the goalie uses, so a field player and the goalie walk, kick and look alike."""
from __future__ import annotations

from behaviours.skills import head as head_skills
from behaviours.skills.search import search_for_ball
from behaviours.skills.walk import walk_to_point
from behaviours.team.params import TeamParams
from behaviours.team.striker_play import TeamStriker
from robots.motion.request import MotionRequest
from robots.representations import Blackboard, HeadRequest


class SharedSkills:
    def __init__(self, params: TeamParams = TeamParams()) -> None:
        self.params = params
        self.striker = TeamStriker(params)
        self.last_strike_sub = ""        # the striker's sub-state, for the debug stream

    def walk_to_point(self, board: Blackboard, target_team, urgency: float = 1.0,
                      keep_facing: bool = False, use_avoidance: bool = True) -> MotionRequest:
        """keep_facing: face the ball while walking (walkToPoint's keepFacing); with
        avoidance, the teammates' reported positions are obstacles beside the robot
        filter's tracks."""
        mates: tuple = ()
        if use_avoidance and board.teammates:
            # board.present_teammates()' (x, y), in one loop: no list and two comprehensions
            # made on every frame
            now, limit, points = board.sim_time, board.teammate_timeout, []
            for t in board.teammates.values():
                if now - t.received_time <= limit:
                    points.append(t.message.pose_team[:2])      # a tuple's slice is a tuple
            mates = tuple(points)
        # urgency kept in 0.05..1 (max(0.05, min(1.0, urgency)) written out); the walk's
        # arguments positionally (board, target, urgency, keep_facing, use_avoidance,
        # face_team, fixed_obstacles_team): no keyword matching on every frame
        urgency = urgency if urgency < 1.0 else 1.0
        urgency = urgency if urgency > 0.05 else 0.05
        return walk_to_point(board, tuple(target_team), urgency, keep_facing, use_avoidance, None, mates)

    def strike(self, board: Blackboard, target_team, dribble: bool = False) -> MotionRequest:
        motion, self.last_strike_sub = self.striker.strike(board, target_team, dribble)
        return motion

    def search(self, board: Blackboard) -> MotionRequest:
        return search_for_ball(board, board.estimate.team_ball.team)


class SharedHead:
    """trackBall and localise (seed 5.8's head skills); localise sweeps on its own clock."""

    def __init__(self) -> None:
        self._localise_since: float | None = None

    def head(self, board: Blackboard, action: str) -> HeadRequest | None:
        if action == "localise":
            if self._localise_since is None:
                self._localise_since = board.sim_time
            return head_skills.localise(board.sim_time - self._localise_since)
        self._localise_since = None
        if action == "track_ball":
            return head_skills.track_ball(board)
        return None
