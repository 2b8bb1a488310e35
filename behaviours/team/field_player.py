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
    supporter  positions.supporter_position, away from teammates (positions.field_post);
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
import random

from behaviours.team import positions as pos
from behaviours.team import roles as R
from behaviours.team.allocation import MessageParts, RoleAllocator, SelfView, mate_views
from behaviours.team.claim_codec import LazyExtra, encode_claim_fields
from behaviours.team.collision_guard import guard_walk, known_robots_rel, lying_known
from behaviours.team.debug_values import FieldValues
from behaviours.skills.kick_guard import forward_target
from behaviours.team.carry import carry
from behaviours.team.free_kick import least_turn_target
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
WAIT_LYING = MotionRequest(kind="limp")   # lying still: the motion starts no get-up
FREE_KICKS = (SetPlay.KICK_IN, SetPlay.GOAL_KICK, SetPlay.CORNER_KICK, SetPlay.PUSHING_FREE_KICK)
_STATE_NAMES = {s: s.name.lower() for s in GameState}


def _claim_extra(claims: bool, strength: float, held: float, target, ball, dims, goal_area_margin: float) -> bytes:
    """The message's extra: the claim, and whether the ball is in the own goal area (the
    field players hold off it: the goalie's)."""
    in_area = ball is not None and pos.near_own_goal_area(ball, dims, goal_area_margin)
    return encode_claim_fields(claims, strength, held, target, in_area)


class FieldPlayer:
    def __init__(self, number: int, params: TeamParams = TeamParams(), rules: RulePreset | None = None,
                 skills: Skills | None = None, head: HeadPolicy | None = None,
                 head_params: FieldHeadParams = FieldHeadParams(), fixed_role: str = "", seed: int = 0) -> None:
        """`fixed_role` (scenarios): play this role in PLAYING whatever the allocation says
        (the allocation still runs, so the claims in the messages stay true). `seed`: the
        robot's random stream (the coin before a get-up beside an opponent)."""
        self.number = number
        self.fixed_role = fixed_role
        self.params = params
        self.rules = rules or rule_preset("current")
        self.dims = self.rules.field
        self.skills: Skills = skills if skills is not None else LocalSkills(self.dims, params)
        self.head: HeadPolicy = head if head is not None else LocalHead()
        self.head_action = FieldHeadAction(head_params)
        self.allocator = RoleAllocator(number, params)
        self.heard = MessageParts(number, params)   # each teammate message read once
        self._sent_claim = False
        self._shot_key: str | None = None      # the shot target chosen last frame (shot_target.py)
        self._dribble_shot = False             # ... and it is a dodge to dribble, not to kick
        self._carrying = False                 # the ball is carried on to shoot from closer (carry.py)
        self._wing_clear = False               # the kick target is the wing clear (own half, pressed)
        self._free_key: str | None = None      # the free kick direction chosen last (free_kick.py)
        self._free_now: tuple | None = None    # ... and this frame's (key, target), None: not used
        self._conflict_sent = -math.inf
        self._lying_since: float | None = None   # s: since when it lies without a get-up running
        self._fell_at: float | None = None       # s: when this fall began (get-ups that fell back included)
        self._opponent_at_fall = False           # ... and a robot not of the team was by it then
        self._yield = 0.0                        # s to lie still before this attempt (the coin, _yield_wait)
        self._rng = random.Random(seed)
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
        opponents, enemy = self._opponents(pose, est.robots, ball)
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
            # positionally: (teammates, now, own_number, params, errors, ball_team,
            # target_team, kick_angle, kept)
            mates = mate_views(board.teammates.values(), now, self.number, p, errors,
                               ball if ball_seen else None, target, kick, self.heard)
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
        self._free_now = None
        sub, motion, intention = self._act(board, state, role, pose, ball, target, mates, alloc, ttb,
                                           opponents, open_play)
        if self._free_now is not None:
            target = self._free_now[1]                 # the kick the striker goes for, in its extra
        guarded = False
        known: list = []
        if (motion.kind == "walk" or (motion.kind == "stand" and not est.fallen and lying_known(board))) \
                and (playing or state == GameState.READY):
            # never walk into a robot it knows of (falls, PLAYER_PUSHING), and step out of a
            # fallen teammate's way when standing too (not while lying; a stand changes only
            # beside a fallen teammate, so without one the guard is not entered): collision_guard.py
            wanted = motion
            known = known_robots_rel(board, p)
            motion = guard_walk(motion, known, p, ball_rel=own_ball.rel if ball_seen else None)
            guarded = motion is not wanted
        # the head action (field_head.py; seed 5.8 with the field player's addition: a
        # striker near the ball tracks it), its inputs positionally (lost, ball_seen,
        # balls_visible_to_team, enemy_ball_distance, striker_near_ball, ball_on_our_side)
        ball_rel = own_ball.rel
        near = (role == R.STRIKER and ball_rel is not None
                and math.hypot(ball_rel[0], ball_rel[1]) < p.striker_track_distance)
        head_name = self.head_action.choose(est.pose.is_lost or pose is None, ball_seen,
                                            est.team_ball.balls_visible_to_team, enemy, near,
                                            ball is not None and ball[0] < 0.0)
        claims = alloc.claims_striker if alloc is not None else False
        urgent = claims != self._sent_claim          # a claim taken or given up: send soon
        self._sent_claim = claims
        claimants = []                               # a loop: no comprehension entered per call
        for m in mates:
            if m.claims:
                claimants.append(m)
        if claims and claimants and now - self._conflict_sent >= p.conflict_resend:
            urgent = True                            # another claims too and loses to this one:
            self._conflict_sent = now                # tell it again, so it yields
        finite_ttb = min(ttb, p.time_to_ball_cap)
        # encoded when the message is sent (claim_codec.LazyExtra)
        extra = LazyExtra(_claim_extra, (claims, finite_ttb, alloc.claim_held if alloc is not None else 0.0,
                                         target if role == R.STRIKER else None, ball, self.dims,
                                         p.goal_area_margin))
        # the debug values are built when the debug stream reads them (debug_values.py)
        values = FieldValues((finite_ttb, claims, alloc, claimants,
                              (getattr(self.skills, "last_strike_sub", ""),
                               self._free_now[0] if self._free_now is not None else (self._shot_key or ""),
                               self._carrying,
                               opponents)
                              if sub == "strike" else None,
                              known if guarded else None, self.extra_errors[-1] if self.extra_errors else ""))
        # positional Structs (fields in declaration order): no keyword matching on each call
        return BehaviourOutput(
            motion, self.head.head(board, head_name),
            # outside PLAYING the READY slot's role is for the debug stream only: the message
            # says "none", so the send policy does not pace it as a claiming striker
            TeamIntent(role if playing else R.NONE, intention, finite_ttb, extra, urgent),
            Decision(role, _STATE_NAMES.get(state) or str(state), sub, head_name, values))

    # ------------------------------------------------------------------ acting

    def _opponent_by(self, board: Blackboard) -> bool:
        """A robot-filter track not of the team within `getup_yield_distance` (TeamParams):
        asked as the fall begins, while the tracks are young (lying, the cameras see little)."""
        p = self.params
        for t in board.estimate.robots:
            if t.side != "team" and t.age <= p.getup_yield_age and math.hypot(*t.rel) < p.getup_yield_distance:
                return True
        return False

    def _yield_wait(self, board: Blackboard, since_fall: float, retry: bool) -> float:
        """The wait before this get-up attempt (TeamParams.getup_yield_*): a coin from the
        robot's own stream, when a robot not of its team was by it as it fell or an
        attempt has fallen back (alone, 1 in 14-20 does: something is in the way)."""
        p = self.params
        if p.getup_yield_share <= 0.0 or not (retry or self._opponent_at_fall) \
                or since_fall + p.getup_yield_wait + p.getup_time > p.getup_deadline \
                or lower_mate_lying_near(board, p, below=1 << 30):
            return 0.0        # off, nothing in the way, no time, or teammates (they go by jersey)
        return p.getup_yield_wait if self._rng.random() < p.getup_yield_share else 0.0

    def _fallen_act(self, board: Blackboard) -> tuple[str, MotionRequest, str]:
        """Lying, in READY or PLAYING: (sub-state, motion, intention). A get-up running goes
        on; before an attempt the robot may wait (the yield coin; a lower jersey lying near
        gets up first: lower_mate_lying_near)."""
        p = self.params
        if board.active_motion.startswith("getup"):
            # a get-up already running is not stopped (the wait goes before it); if it
            # falls back, the wait before the next attempt counts anew: two robots whose
            # attempts fell back together would otherwise start again together
            self._lying_since = None
            return "fallen", STAND, "none"
        now = board.sim_time
        if self._fell_at is None:
            self._fell_at = now
            self._opponent_at_fall = self._opponent_by(board)   # once a fall: _yield_wait checks the share
        if self._lying_since is None:
            self._lying_since = now
            self._yield = self._yield_wait(board, now - self._fell_at, retry=now > self._fell_at)
        lying = now - self._lying_since
        if lying < self._yield or (lying < p.getup_wait_max and lower_mate_lying_near(board, p)):
            return "fallen_wait", WAIT_LYING, "none"
        return "fallen", STAND, "none"

    def _act(self, board, state, role, pose, ball, target, mates, alloc, ttb, opponents, open_play):
        game, p, dims = board.game, self.params, self.dims
        if not board.estimate.fallen:
            self._lying_since = None           # in any state: a fall in READY ends there too
            if self._fell_at is not None and not board.active_motion.startswith("getup"):
                self._fell_at = None           # (a back get-up sits up long before it stands)
        if game.penalized:
            return "penalized", STAND, "none"
        if board.estimate.fallen and state in (GameState.READY, GameState.PLAYING):
            # READY too: after a goal two teammates lying together got up at once, again and
            # again, for 20 s (docs/motion.md, "Stepping out of a get-up's way")
            return self._fallen_act(board)
        if state == GameState.READY:
            slot = self._ready_slot(mates)
            if game.set_play == SetPlay.PENALTY_KICK:
                goal = pos.penalty_kick_pose(slot, game.our_kick_off, dims, p)
            else:
                goal = pos.ready_pose(slot, game.our_kick_off, dims)
            return "ready_position", self.skills.walk_to_point(board, goal, 1.0, True, True), "walk"
        if state != GameState.PLAYING:
            return "stand", STAND, "none"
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
                spot = pos.goal_area_hold_spot(ball, dims, p)
                goal = (spot[0], spot[1], pos.facing(spot, ball))
                return "hold_goal_area", self.skills.walk_to_point(board, goal, 1.0, True, True), "defend"
            if keep_out > 0.0:
                goal = pos.set_play_wall_position(ball, dims, p, keep_out - p.set_play_extra_distance)
                return "set_play_wall", self.skills.walk_to_point(board, goal, 1.0, True, True), "defend"
            if open_play and not (self._dribble_shot or self._wing_clear) and pose is not None:
                # beyond shooting range: forward, the way it comes from (free_kick.py)
                free = least_turn_target(ball, (pose[0], pose[1]), opponents, dims, self._free_key, p)
                self._free_key = free[0] if free is not None else None
                if free is not None:
                    self._free_now = free
                    target = forward_target(ball, free[1])      # the own-goal guard, as _kick_target
            else:
                self._free_key = None
            return "strike", self.skills.strike(board, target, self._dribble_shot), "kick"
        ball_or_centre = ball if ball is not None else (0.0, 0.0)
        if role == R.DEFENDER:
            # this robot's index among the defenders in jersey order, and their count
            roles, below, count = alloc.roles if alloc is not None else {}, 0, 1
            for m in mates:
                if roles.get(m.number) == R.DEFENDER:
                    count += 1
                    below += m.number < self.number
            post = pos.defender_point(ball_or_centre, dims, p, below, count)
            sub, intention = "defend", "defend"
        else:
            striker_xy = self._striker_xy(alloc, mates, pose)
            post = pos.supporter_point(ball_or_centre, striker_xy, dims, p, pose[1] if pose else 0.0)
            sub, intention = "support", "walk"
        others = []                                   # MateView.pose_xy of each (a loop, as above)
        for m in mates:
            others.append((m.x, m.y))
        # spread from the teammates, legal, and (open play) out of the striker's way
        goal = pos.field_post(post, others, ball if keep_out == 0.0 else None, ball_or_centre, dims, p)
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
                return (m.x, m.y)        # m.pose_xy without the property's call
        return None

    def _opponents(self, pose, robots, ball):
        """The opponent tracks in the team frame (as positions.obstacles_team), and the
        nearest one's distance to `ball` (inf without a ball or an opponent: the head
        action's enemy_ball_distance), in one loop."""
        if pose is None or not robots:
            return [], math.inf
        x, y, th = pose
        c, s = math.cos(th), math.sin(th)
        out, enemy = [], math.inf
        for r in robots:
            if r.side == "opponent":
                rx, ry = r.rel
                ox, oy = x + c * rx - s * ry, y + s * rx + c * ry
                out.append((ox, oy))
                if ball is not None:
                    d = math.hypot(ox - ball[0], oy - ball[1])
                    if d < enemy:
                        enemy = d
        return out, enemy

    def _kick_target(self, ball, opponents, open_play: bool = True) -> tuple[float, float]:
        """From the own half with an opponent pressing near the ball, the wing on the ball's
        side at the halfway line (clear it away from the goal); else the shot: a point in the
        opponent goal, or past an opponent, with a clear path (shot_target.py). From the own
        half the line to the target is at most 60 deg off +x (kick_guard.forward_target).
        In open play with no opponent near, a shot from beyond `carry_shot_distance` is
        dribbled on instead (carry.py)."""
        dims, p = self.dims, self.params
        self._dribble_shot = self._wing_clear = False
        carrying, self._carrying = self._carrying, False
        if ball is None:
            return pos.opponent_goal(dims)
        bx, by = ball
        if bx < 0.0:
            pressure = p.wing_clear_pressure
            for ox, oy in opponents:
                if math.hypot(ox - bx, oy - by) < pressure:
                    wing = (0.0, math.copysign(dims.half_width - 0.5, by if by != 0.0 else 1.0))
                    self._wing_clear = True
                    return forward_target(ball, wing)      # the own-goal guard: kick_guard.py
        self._shot_key, target = shot_target(ball, opponents, dims, self._shot_key, p)
        self._dribble_shot = self._shot_key.startswith(DRIBBLE_PREFIX)   # shot_target.is_dribble
        if bx < 0.0:
            target = forward_target(ball, target)
        self._carrying = carry(ball, opponents, self._shot_key, target, carrying, open_play, p)
        self._dribble_shot = self._dribble_shot or self._carrying
        return target


def lower_mate_lying_near(board: Blackboard, p: TeamParams, below: int | None = None) -> bool:
    """A teammate with a lower jersey number reports itself fallen within
    `getup_wait_distance` of this robot: it gets up first. Two robots lying against each
    other that get up at once knock each other's get-ups (18 of 64 failed get-ups in nine
    5v5 matches, 21 of 28 in scenarios/motion/getups_against_robot.toml seeds 1-4); alone
    each stands (match/bench/getups.py --starts: 12 of 12). Both read the same messages,
    so the lower number goes and the other waits, at most `getup_wait_max` before each of
    its attempts (match r005 of the 6723055 check: two robots whose first attempts fell back
    together, with the wait counted from the fall, started their next ones at the same tick).
    `below`: a jersey number to compare with instead of the own (a large one: any teammate)."""
    pose = board.estimate.pose.pose_team
    if pose is None:
        return False
    now, me = board.sim_time, board.player_number if below is None else below
    for mate in board.teammates.values():
        msg = mate.message
        if (msg.fallen and not msg.penalized and msg.player_number < me
                and now - mate.received_time <= p.guard_lying_age
                and math.dist(msg.pose_team[:2], pose[:2]) < p.getup_wait_distance):
            return True
    return False
