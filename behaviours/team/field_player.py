"""FieldPlayer: the decision of one field player (not the goalie), each camera frame.

    decide(board) -> BehaviourOutput      on_event(event) -> None

Game states:
- INITIAL, STANDBY, SET, FINISHED: stand; penalized: stand (no claim, no role).
- READY: walk to the READY pose of its slot (positions.ready_slots: the active field
  players in jersey order; the lowest kicks off); a penalty kick: positions.penalty_kick_pose.
- PLAYING: the role from the allocation (behaviours/team/allocation.py; the striker claim
  goes out in the message's extra, claim_codec.py):
    striker    strikes the ball towards the kick target (the opponent goal's centre; a
               wing when an opponent presses near the ball in the own half), searches
               when no ball is known; a ball in (or at the edge of) the own goal area is
               the goalie's: the striker holds at the area's edge and says so in its extra;
    supporter  positions.supporter_position, away from teammates;
    defender   positions.defender_position (side by side when there are two);
  set plays (kick-in, goal kick, corner, pushing free kick): ours, the striker (the
  fastest) takes it; theirs, the striker forms the wall (positions.set_play_wall_position)
  and everyone keeps the rules' distance plus a margin; a penalty kick in PLAYING: the
  kicker strikes, everyone else holds the penalty-kick positions; the opponent's kick-off
  before the ball is free (PLAYING, the secondary time running): everyone keeps out of the
  centre circle, the striker walls at its edge; fallen: stand (the motion's safety skill
  gets up).

The skills and head angles come through behaviours/team/seam.py (Skills, HeadPolicy);
without them the minimal local ones (local_skills.py) are used. Light: plain floats, one
claim decoded per new teammate message, no numpy.
"""
from __future__ import annotations

import math

from behaviours.team import positions as pos
from behaviours.team import roles as R
from behaviours.team.allocation import RoleAllocator, SelfView, mate_views
from behaviours.team.claim_codec import encode_claim_fields
from behaviours.team.collision_guard import guard_walk, known_robots_rel
from behaviours.team.decimal_round import format_places, round_places
from behaviours.skills.kick_guard import forward_target
from behaviours.team.carry import carry
from behaviours.team.shot_target import DRIBBLE_PREFIX, shot_target
from behaviours.team.field_head import FieldHeadAction, FieldHeadParams
from behaviours.team.local_skills import LocalHead, LocalSkills
from behaviours.team.params import TeamParams
from behaviours.team.seam import HeadPolicy, Skills
from behaviours.team.time_to_ball import time_to_ball_along
from field.presets import RulePreset, preset as rule_preset
from gamecontroller.wire import GameState, SetPlay
from robots.motion.request import MotionRequest
from robots.representations import BehaviourOutput, Blackboard, Decision, GameEvent, TeamIntent

STAND = MotionRequest(kind="stand")
FREE_KICKS = (SetPlay.KICK_IN, SetPlay.GOAL_KICK, SetPlay.CORNER_KICK, SetPlay.PUSHING_FREE_KICK)
_STATE_NAMES = {s: s.name.lower() for s in GameState}


def _xy_text(points) -> str:
    """Points as "x,y x,y" with 2 decimals (the debug values), as "%.2f,%.2f" gives them."""
    return " ".join([format_places(pt[0], 2) + "," + format_places(pt[1], 2) for pt in points])


def _claimants_text(claimants) -> str:
    """The claiming teammates as "number:time_to_ball" (2 decimals, as "%d:%.2f" gives
    them), space-separated."""
    if not claimants:
        return ""
    return " ".join([str(m.number) + ":" + format_places(m.time_to_ball, 2) for m in claimants])


class FieldPlayer:
    def __init__(self, number: int, params: TeamParams = TeamParams(), rules: RulePreset | None = None,
                 skills: Skills | None = None, head: HeadPolicy | None = None,
                 head_params: FieldHeadParams = FieldHeadParams(), fixed_role: str = "") -> None:
        """`fixed_role` (scenarios): play this role in PLAYING whatever the allocation says
        (the allocation still runs, so the claims in the messages stay true)."""
        self.number = number
        self.fixed_role = fixed_role
        self.params = params
        self.rules = rules or rule_preset("current")
        self.dims = self.rules.field
        self.skills: Skills = skills if skills is not None else LocalSkills(self.dims, params)
        self.head: HeadPolicy = head if head is not None else LocalHead()
        self.head_action = FieldHeadAction(head_params)
        self.allocator = RoleAllocator(number, params)
        self._sent_claim = False
        self._shot_key: str | None = None      # the shot target chosen last frame (shot_target.py)
        self._dribble_shot = False             # ... and it is a dodge to dribble, not to kick
        self._carrying = False                 # the ball is carried on to shoot from closer (carry.py)
        self._conflict_sent = -math.inf
        self.extra_errors: list[str] = []

    # ------------------------------------------------------------------ events

    def on_event(self, event: GameEvent) -> None:
        if event.kind in ("penalized", "fallen"):
            self.allocator.drop_claim()

    # ------------------------------------------------------------------ decision

    def decide(self, board: Blackboard) -> BehaviourOutput:
        p, game, est, now = self.params, board.game, board.estimate, board.sim_time
        pose = est.pose.pose_team
        own_ball = est.ball
        ball_seen = own_ball.valid and own_ball.team is not None and own_ball.age <= p.ball_age_limit
        ball = own_ball.team if ball_seen else est.team_ball.team
        opponents = self._opponents(pose, est.robots)
        # open play: no set play, and not our kick-off while its secondary time runs
        open_play = board.game.set_play == SetPlay.NONE and not (board.game.secondary_time > 0
                                                                 and board.game.our_kick_off)
        target = self._kick_target(ball, opponents, open_play)
        penalized = game.penalized
        # time_to_ball.time_to_ball, with the kick line's direction shared with the teammates'
        kick = math.atan2(target[1] - ball[1], target[0] - ball[0]) if ball is not None else 0.0
        if penalized:
            ttb = math.inf
        elif pose is None or ball is None:
            ttb = p.ball_unknown_time
        else:
            ttb = time_to_ball_along(pose, ball, kick, p, est.fallen, ball_seen)
        mates = []
        if board.teammates:
            errors: list[str] = []
            mates = mate_views(board.teammates.values(), now, self.number, p, errors,
                               ball_team=ball if ball_seen else None, target_team=target, kick_angle=kick)
            if errors:
                self.extra_errors = errors[-4:]
        state = game.state
        playing = state == GameState.PLAYING
        if playing:
            alloc = self.allocator.step(now, SelfView(self.number, ttb, pose[0] if pose else 0.0,
                                                      self.allocator.role, est.fallen, penalized), mates)
            role = self.fixed_role or alloc.role
        else:
            self.allocator.drop_claim()
            alloc = None
            role = R.NONE if penalized else self._ready_role(mates)
        sub, motion, intention = self._act(board, state, role, pose, ball, target, mates, alloc, ttb)
        guarded = False
        known: list = []
        if motion.kind == "walk" and (playing or state == GameState.READY):
            # never walk into a robot it knows of (falls, PLAYER_PUSHING): collision_guard.py
            wanted = motion
            known = known_robots_rel(board, p)
            motion = guard_walk(motion, known, p, ball_rel=own_ball.rel if ball_seen else None)
            guarded = motion is not wanted
        head_name = self._head_name(board, role, pose, ball, ball_seen, opponents)
        claims = alloc.claims_striker if alloc is not None else False
        urgent = claims != self._sent_claim          # a claim taken or given up: send soon
        self._sent_claim = claims
        claimants = [m for m in mates if m.claims]
        if claims and claimants and now - self._conflict_sent >= p.conflict_resend:
            urgent = True                            # another claims too and loses to this one:
            self._conflict_sent = now                # tell it again, so it yields
        finite_ttb = min(ttb, p.time_to_ball_cap)
        in_area = ball is not None and pos.near_own_goal_area(ball, self.dims, p.goal_area_margin)
        extra = encode_claim_fields(claims, finite_ttb, alloc.claim_held if alloc is not None else 0.0,
                                    target if role == R.STRIKER else None, in_area)
        if alloc is None:
            values = {"time_to_ball": round_places(finite_ttb, 3), "claims": claims}
        else:
            striker, best, yielded_to = alloc.striker, alloc.best, alloc.yielded_to
            values = {"time_to_ball": round_places(finite_ttb, 3), "claims": claims,
                      "striker": striker if striker is not None else 0,
                      "best": best if best is not None else 0,
                      "yielded_to": yielded_to if yielded_to is not None else 0,
                      "reason": alloc.reason, "claim_held": round_places(alloc.claim_held, 2),
                      "claimants": _claimants_text(claimants)}
        if sub == "strike":
            values["skill"] = getattr(self.skills, "last_strike_sub", "")
            values["shot"] = self._shot_key or ""
            values["carry"] = self._carrying
            values["opponents"] = _xy_text(opponents)
        if guarded:                                   # the collision guard changed the walk
            values["guard"] = _xy_text(known)
        if self.extra_errors:
            values["extra_error"] = self.extra_errors[-1]
        return BehaviourOutput(
            motion=motion, head=self.head.head(board, head_name),
            # outside PLAYING the READY slot's role is for the debug stream only: the message
            # says "none", so the send policy does not pace it as a claiming striker
            intent=TeamIntent(role=role if playing else R.NONE, intention=intention,
                              time_to_ball=finite_ttb, extra=extra,
                              urgent=urgent),
            decision=Decision(role=role, state=_STATE_NAMES.get(state) or str(state), sub_state=sub,
                              head_action=head_name, values=values))

    # ------------------------------------------------------------------ acting

    def _act(self, board, state, role, pose, ball, target, mates, alloc, ttb):
        game, p, dims = board.game, self.params, self.dims
        if game.penalized:
            return "penalized", STAND, "none"
        if state == GameState.READY:
            slot = self._ready_slot(mates)
            if game.set_play == SetPlay.PENALTY_KICK:
                goal = pos.penalty_kick_pose(slot, game.our_kick_off, dims, p)
            else:
                goal = pos.ready_pose(slot, game.our_kick_off, dims)
            return "ready_position", self.skills.walk_to_point(board, goal, 1.0, True, True), "walk"
        if state != GameState.PLAYING:
            return "stand", STAND, "none"
        if board.estimate.fallen:
            return "fallen", STAND, "none"
        set_play = game.set_play
        theirs = set_play != SetPlay.NONE and not game.our_kick_off
        # their kick-off, the ball not free yet (the secondary time runs): out of the circle
        keep_out = 0.0
        if set_play == SetPlay.NONE and game.secondary_time > 0 and not game.our_kick_off:
            keep_out = self.dims.centre_circle_diameter / 2.0 + p.set_play_extra_distance
        elif theirs and set_play in FREE_KICKS:
            keep_out = self.rules.game.set_play_defender_distance + p.set_play_extra_distance
        if set_play == SetPlay.PENALTY_KICK and not (role == R.STRIKER and game.our_kick_off):
            slot = self._ready_slot(mates)
            if game.our_kick_off:
                slot = max(1, slot)          # slot 0 is the kicker's
            goal = pos.penalty_kick_pose(slot, game.our_kick_off, dims, p)
            return "penalty_kick_hold", self.skills.walk_to_point(board, goal, 0.6, True, True), "walk"
        if role == R.STRIKER:
            if ball is None:
                return "search", self.skills.search(board), "search"
            if pos.near_own_goal_area(ball, dims, p.goal_area_margin):
                spot = pos.legal_target(ball, dims, p)
                goal = (spot[0], spot[1], pos.facing(spot, ball))
                return "hold_goal_area", self.skills.walk_to_point(board, goal, 1.0, True, True), "defend"
            if keep_out > 0.0:
                goal = pos.set_play_wall_position(ball, dims, p, keep_out - p.set_play_extra_distance)
                return "set_play_wall", self.skills.walk_to_point(board, goal, 1.0, True, True), "defend"
            return "strike", self.skills.strike(board, target, self._dribble_shot), "kick"
        ball_or_centre = ball if ball is not None else (0.0, 0.0)
        if role == R.DEFENDER:
            roles = alloc.roles if alloc is not None else {}
            defenders = sorted([m.number for m in mates if roles.get(m.number) == R.DEFENDER] + [self.number])
            goal = pos.defender_position(ball_or_centre, dims, p, defenders.index(self.number), len(defenders))
            sub, intention = "defend", "defend"
        else:
            striker_xy = self._striker_xy(alloc, mates, pose)
            goal = pos.supporter_position(ball_or_centre, striker_xy, dims, p, pose[1] if pose else 0.0)
            sub, intention = "support", "walk"
        others = [(m.x, m.y) for m in mates]          # MateView.pose_xy
        spread = pos.legal_target(pos.spread_from(goal[:2], others, p.teammate_spacing), dims, p)
        if ball is not None and keep_out == 0.0:
            spread = pos.off_the_ball(spread, ball, dims, p)     # out of the striker's way
        goal = (spread[0], spread[1], pos.facing(spread, ball_or_centre))
        if keep_out > 0.0 and ball is not None:
            kept = pos.keep_away_from_ball(goal[:2], ball, dims, p, keep_out)
            goal = (kept[0], kept[1], pos.facing(kept, ball))
            sub = "set_play_keep_away"
        return sub, self.skills.walk_to_point(board, goal, 0.8, True, True), intention

    # ------------------------------------------------------------------ helpers

    def _ready_slot(self, mates) -> int:
        active = [m.number for m in mates if not m.penalized] + [self.number]
        return pos.ready_slots(active)[self.number]

    def _ready_role(self, mates) -> str:
        active = [m.number for m in mates if not m.penalized] + [self.number]
        roles = R.field_roles(len(active))
        return roles[pos.ready_slots(active)[self.number]]

    def _striker_xy(self, alloc, mates, pose):
        if alloc is None or alloc.striker is None:
            return None
        if alloc.striker == self.number:
            return pose[:2] if pose else None
        for m in mates:
            if m.number == alloc.striker:
                return m.pose_xy
        return None

    def _opponents(self, pose, robots):
        """The opponent tracks in the team frame (as positions.obstacles_team)."""
        if pose is None or not robots:
            return []
        x, y, th = pose
        c, s = math.cos(th), math.sin(th)
        out = []
        for r in robots:
            if r.side == "opponent":
                rx, ry = r.rel
                out.append((x + c * rx - s * ry, y + s * rx + c * ry))
        return out

    def _kick_target(self, ball, opponents, open_play: bool = True) -> tuple[float, float]:
        """From the own half with an opponent pressing near the ball, the wing on the ball's
        side at the halfway line (clear it away from the goal); else the shot: a point in the
        opponent goal, or past an opponent, with a clear path (shot_target.py). From the own
        half the line to the target is at most 60 deg off +x (kick_guard.forward_target).
        In open play with no opponent near, a shot from beyond `carry_shot_distance` is
        dribbled on instead (carry.py)."""
        dims, p = self.dims, self.params
        self._dribble_shot = False
        carrying, self._carrying = self._carrying, False
        if ball is None:
            return pos.opponent_goal(dims)
        bx, by = ball
        if bx < 0.0:
            pressure = p.wing_clear_pressure
            for ox, oy in opponents:
                if math.hypot(ox - bx, oy - by) < pressure:
                    wing = (0.0, math.copysign(dims.half_width - 0.5, by if by != 0.0 else 1.0))
                    return forward_target(ball, wing)      # the own-goal guard: kick_guard.py
        self._shot_key, target = shot_target(ball, opponents, dims, self._shot_key, p)
        self._dribble_shot = self._shot_key.startswith(DRIBBLE_PREFIX)   # shot_target.is_dribble
        if bx < 0.0:
            target = forward_target(ball, target)
        self._carrying = carry(ball, opponents, self._shot_key, target, carrying, open_play, p)
        self._dribble_shot = self._dribble_shot or self._carrying
        return target

    def _head_name(self, board, role, pose, ball, ball_seen, opponents) -> str:
        est = board.estimate
        enemy = math.inf
        if ball is not None and opponents:
            bx, by = ball
            enemy = min([math.hypot(ox - bx, oy - by) for ox, oy in opponents])
        near = False
        ball_rel = est.ball.rel
        if role == R.STRIKER and ball_rel is not None:
            near = math.hypot(ball_rel[0], ball_rel[1]) < self.params.striker_track_distance
        return self.head_action.choose(
            lost=est.pose.is_lost or pose is None, ball_seen=ball_seen,
            balls_visible_to_team=est.team_ball.balls_visible_to_team, enemy_ball_distance=enemy,
            striker_near_ball=near, ball_on_our_side=ball is not None and ball[0] < 0.0)
