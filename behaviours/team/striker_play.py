"""The field player's striker: the shared Striker skill (behaviours/skills/striker.py:
approach from behind on the line to the target, align, kick with the foot on the ball's
side) with the field player's kick window, plus a dribble.

    TeamStriker(params).strike(board, target_team) -> (MotionRequest, sub_state)

Why a dribble: in six 5v5 matches of 2 x 3 min the strikers spent 28 % of their striking
time within 0.35 m of the ball, mostly stepping to line the ball up in the kick window
(about 19 kicks a match for ten robots), half of that with no opponent within 0.5 m. A
robot behind the ball and facing the target walks it forward instead of waiting for the
window when an opponent is near the ball (a kick would come too late) or when it has been
aligning for `dribble_patience` s: the issue's "dribble when an opponent is close or no
kick is lined up". It steers the ball with small sidesteps and turns towards the target.

The kick window is the shared skill's (the kick's measured reach), with a stronger
aligning gain (small commands barely move the walk).

Why the kick's heading tolerance narrows with the distance to the target: the kick drives
the ball within 5 deg of the robot's heading (59 clean kicks of two 5v5 matches: -5..+6 deg),
but the shared skill fires within 0.25 rad (14 deg) of the line to the target, 0.7 m beside
it at 3 m, which from a post point (0.25 m inside the post) is 0.45 m wide of the goal. In
`striker_scores_past_opponent_at_the_ball` (seed 1) the striker took the ball past the
opponent and shot at the right post point from 2.8 m 9 deg off: the ball left the pitch
beside the goal. The kick now fires while the heading puts the ball at most
`kick_aim_margin` beside the target at its distance (`kick_heading_min` at least, the
skill's 0.25 rad at most): between the posts, as the issue asks.

Why no new kick with an opponent at the ball: from the kick request to the foot at the
ball took about 2.2 s in those matches (the walk's stop and the torso's settling, median
1.1 s, then 1.1 s of the kick's weight shift, lift and swing; 0.72 s with today's kick
frames, docs/motion.md "Kick timing"). In the six 5v5 check matches on 721320d, of
the kicks asked for with an opponent's centre within 0.4 m of the ball 31 of 53 were
next touched by that opponent within 0.5 m (median gain 0.06-0.2 m up the pitch), and 55
more of 131 such requests never became a kick; with none within 1 m, 0 of 36 were
blocked (median gain 2.2 m). While an opponent is within `kick_contest_range` of the ball
the striker does not ask for a new kick but dribbles (towards the shot target, which
turns away from that opponent: shot_target.py); a kick already asked for is held as
before. Off by default (`kick_contest_range` 0): in a 3v3 match with 0.5 m the two strikers
dribbled face to face, 4 kicks instead of 16 and the ball in a scrum 59 % of PLAYING
instead of 20 % (docs/team.md, "No new kick with an opponent at the ball").

Why the kick is held: a kick asked for while walking starts only after the walk has
stopped and the torso settled; in a 2 x 60 s 5v5 match 7 of 21 kick requests left the
window and went back to aligning before the kick began. Once asked for, the kick is held
(behaviours/skills/kick_hold.py, shared with the goalie) while the ball stays in the
kick's reach and the robot faces the target within `kick_hold_heading`.
"""
from __future__ import annotations

import math
from dataclasses import replace

from behaviours.skills.geometry import clamp, wrap_angle
from behaviours.skills.kick_guard import KICK_GUARD, KickGuardParams, push_safe, refused_kick_params
from behaviours.skills.kick_hold import KickHold
from behaviours.skills.striker import STRIKER, StrikerParams, striker
from behaviours.team.params import TeamParams
from robots.motion.request import MotionRequest
from robots.representations import Blackboard

FIELD_STRIKER: StrikerParams = replace(STRIKER, align_gain=2.0)


class TeamStriker:
    def __init__(self, params: TeamParams = TeamParams(), striker_params: StrikerParams = FIELD_STRIKER,
                 guard: KickGuardParams = KICK_GUARD) -> None:
        self.params = params
        self.striker_params = striker_params
        self.guard = guard
        self._align_since: float | None = None
        self.hold = KickHold(params.kick_hold_heading, striker_params.max_kick_heading_team,
                             striker_params.ball_age)
        self._aimed: dict[float, StrikerParams] = {}   # heading tolerance -> the skill's parameters

    def strike(self, board: Blackboard, target_team, dribble: bool = False) -> tuple[MotionRequest, str]:
        """`dribble`: walk the ball towards the target instead of kicking it (a dodge past an
        opponent whose kick would roll out, shot_target.is_dribble)."""
        p = self.params
        now = board.sim_time
        params = self._aimed_params(board, target_team)
        action = striker(board, tuple(target_team), params)
        if action.sub_state == "kick" and not dribble and self.params.kick_contest_range > 0.0 \
                and self.hold.idle and self._kick_contested(board):
            # an opponent at the ball reaches it before a new kick would (1.6-2.0 s from
            # the request to the foot at the ball after a walk): walk the ball away from it instead
            pushed = self._dribble(board, target_team)
            if pushed is not None:
                self._align_since = None
                return pushed, "dribble"
        if action.sub_state == "kick" and (dribble or not self._push_safe(board)):
            # a dribble, or the own-goal guard (kick_guard.py): the skill lines up instead
            action = striker(board, tuple(target_team), refused_kick_params(params))
        action = self.hold.apply(board, action, target_team, allowed=not dribble,
                                 safe=lambda: self._push_safe(board))
        if action.sub_state != "align":
            self._align_since = None
        elif self._align_since is None:
            self._align_since = now
        if action.sub_state not in ("align", "approach"):
            return action.motion, action.sub_state
        # a dribble when waited too long or pressed, and the robot is placed for it
        waited = self._align_since is not None and now - self._align_since >= p.dribble_patience
        if dribble or waited or self._opponent_near_ball(board):
            dribble = self._dribble(board, target_team)
            if dribble is not None:
                return dribble, "dribble"
        return action.motion, action.sub_state

    def _aimed_params(self, board: Blackboard, target_team) -> StrikerParams:
        """The skill's parameters with the kick's heading tolerance narrowed to the target's
        distance: the kick may fire while the heading error would put the ball at most
        `kick_aim_margin` beside the target there (at least `kick_heading_min`)."""
        est = board.estimate
        ball = est.ball.team if est.ball.valid and est.ball.team is not None else est.team_ball.team
        base = self.striker_params
        if ball is None:
            return base
        p = self.params
        distance = math.hypot(target_team[0] - ball[0], target_team[1] - ball[1])
        tolerance = max(p.kick_heading_min, min(base.kick_heading_tolerance,
                                                math.atan2(p.kick_aim_margin, max(distance, 1e-3))))
        if tolerance >= base.kick_heading_tolerance:
            return base
        key = round(tolerance, 2)
        aimed = self._aimed.get(key)
        if aimed is None:
            aimed = self._aimed[key] = replace(base, kick_heading_tolerance=key)
        return aimed

    def _push_safe(self, board: Blackboard) -> bool:
        """The own-goal guard for a kick or dribble from here (kick_guard.push_safe)."""
        pose = board.estimate.pose
        return push_safe(pose.pose_team, pose.std[2], board.estimate.ball.team, self.guard, pose.is_lost)

    def _dribble(self, board: Blackboard, target_team) -> MotionRequest | None:
        """The walk that pushes the ball towards the target, or None when the robot is not
        behind the ball facing the target with the ball in front of its feet."""
        p = self.params
        est = board.estimate
        pose, ball = est.pose.pose_team, est.ball
        if pose is None or not ball.valid or ball.rel is None or ball.team is None or ball.age > 0.5:
            return None
        bx, by = ball.rel
        kick_heading = math.atan2(target_team[1] - ball.team[1], target_team[0] - ball.team[0])
        heading_error = wrap_angle(kick_heading - pose[2])
        if not (0.05 < bx < p.dribble_reach and abs(by) < p.dribble_width
                and abs(heading_error) < p.dribble_heading) or not self._push_safe(board):
            return None
        forward = p.dribble_speed if abs(heading_error) < 0.5 * p.dribble_heading else 0.5 * p.dribble_speed
        return MotionRequest(kind="walk", walk=(forward, clamp(1.5 * by, 0.12), clamp(1.5 * heading_error, 1.0)),
                             speed=1.0)

    def _kick_contested(self, board: Blackboard) -> bool:
        """Whether an opponent's track (not a ghost at the ball) is within
        `kick_contest_range` of the seen ball."""
        ball = board.estimate.ball
        if ball.rel is None:
            return False
        rel, near, ghost = ball.rel, self.params.kick_contest_range, self.params.guard_ball_ghost
        for t in board.estimate.robots:
            if t.side == "opponent" and t.age <= 1.0 and ghost < math.dist(t.rel, rel) < near:
                return True
        return False

    def _opponent_near_ball(self, board: Blackboard) -> bool:
        ball = board.estimate.ball
        if ball.rel is None:
            return False
        rel, pressure = ball.rel, self.params.dribble_pressure
        for t in board.estimate.robots:
            if t.side == "opponent" and t.age <= 1.0 and math.dist(t.rel, rel) < pressure:
                return True
        return False
