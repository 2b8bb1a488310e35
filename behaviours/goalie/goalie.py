"""The goalie's state machine (seed chapter 5): one decide() per camera frame.

Each call: the game state (non-PLAYING states and penalties stand, READY walks to the
kick-off position in front of the own goal); in PLAYING, getHeadAction (5.8), the
transition of the current state (5.9), then the state's action (5.2-5.7). The Decision
carries role "goalie", the state, the sub-state, the head action and the values that
decided (which numbered step of shouldClear / shouldBeAggressive returned what, the time
to pass, the dive choice ...).
"""
from __future__ import annotations

import math

from behaviours.goalie import transition as tr
from behaviours.goalie.cover_goal import WalkPlan, cover_goal, get_goal_cover_pos, my_dist_to_cover_point
from behaviours.goalie.dive import DiveSequence, choose_dive, dive_check
from behaviours.goalie.intercept import GOALIE_STRIKER, intercept, should_be_aggressive, should_clear
from behaviours.goalie.params import GoalieParams
from behaviours.goalie.return_origin import my_distance_to_goal, return_heading, return_origin
from behaviours.goalie.situation import Situation, situation
from behaviours.goalie.ball_memory import BallMemory
from behaviours.head_action import LOCALISE, LOCALISE_WINDOW, HeadActionMeter, HeadActionParams
from behaviours.skills import head as head_skills
from behaviours.skills.geometry import wrap_angle
from behaviours.skills.kick_hold import KickHold
from behaviours.skills.lost_scan import lost_scan_skill
from behaviours.skills.walk import walk_to_point
from behaviours.zones import is_ball_on_our_side
from field.markings import goal_posts
from field.presets import FieldDims
from gamecontroller.wire import GameState
from robots.motion.request import MotionRequest
from robots.representations import (BehaviourOutput, Blackboard, Decision, GameEvent, HeadRequest,
                                    TeamIntent)

STAND = MotionRequest(kind="stand")
SQUAT = MotionRequest(kind="squat")
WALK_SPEED = 0.27          # m/s walked at full command (docs/motion.md), for the time to ball
_STANDING = (GameState.INITIAL, GameState.SET, GameState.FINISHED, GameState.STANDBY)


def anticipate() -> MotionRequest:
    """Anticipate (5.6): the squat, ready to dive."""
    return SQUAT


def head_action_params(p: GoalieParams) -> HeadActionParams:
    return HeadActionParams(min_balls_visible=p.head_min_balls_visible, enemy_near_ball=p.head_enemy_near_ball,
                            localise_interval=p.head_localise_interval,
                            localise_interval_our_side=p.head_localise_interval_our_side,
                            localise_start=p.head_localise_start, period=p.head_localise_period)


class Goalie:
    """Goalie(params, dims).decide(board) -> BehaviourOutput; on_event(event)."""

    def __init__(self, params: GoalieParams = GoalieParams(), dims: FieldDims | None = None,
                 striker_hold_margin: float = 0.0) -> None:
        """`striker_hold_margin`: how far outside the goal area the team's field players
        hold off a ball (5.4.1 step 8 clears what they hold off; runswift2012 passes the
        team's goal_area_margin)."""
        if dims is None:
            from field.presets import preset
            dims = preset("current").field
        self.params = params
        self.dims = dims
        self.striker_hold_margin = striker_hold_margin
        self.state = tr.RETURN_ORIGIN
        self.head_meter = HeadActionMeter(head_action_params(params))
        self.ball_memory = BallMemory()     # 5.8 step 3: the window does not age the own ball
        self.kick_hold = KickHold(max_kick_heading_team=GOALIE_STRIKER.max_kick_heading_team)
        self._ball_age: float | None = None
        self._ball_seen_since: float | None = None   # the own ball seen without a break since
        self.dive: DiveSequence | None = None
        self.dive_heading_update = 0.0      # rad, + left: the last side dive's heading change (5.7.2)
        self._state_since = 0.0
        self._localise_since: float | None = None
        self._reset = True
        # the own goal's posts, obstacles for walkToPoint's avoidance
        self._own_posts = tuple(post.centre for post in goal_posts(dims) if post.centre[0] < 0.0)

    # ---- lifecycle --------------------------------------------------------------------
    def on_event(self, event: GameEvent) -> None:
        """A new game state, a penalty or its end, a new half: start again from
        ReturnOrigin with a fresh localise meter (a dive in progress is not cut short)."""
        if event.kind in ("state", "penalized", "unpenalized", "half"):
            if self.state != tr.DIVE:
                self._reset = True

    def _restart(self, now: float) -> None:
        self.state = tr.RETURN_ORIGIN
        self._state_since = now
        self.head_meter.reset()
        self.ball_memory.reset()
        self._ball_seen_since = None
        self._localise_since = None
        self._reset = False

    # ---- decide -----------------------------------------------------------------------
    def decide(self, board: Blackboard) -> BehaviourOutput:
        game = board.game
        if game.penalized:
            return self._idle(board, "PENALIZED")
        if game.state in _STANDING:
            return self._idle(board, game.state.name)
        if game.state == GameState.READY:
            return self._ready(board)
        return self._play(board)

    def _idle(self, board: Blackboard, name: str) -> BehaviourOutput:
        self._reset = True
        head = head_skills.track_ball(board) if name == "SET" else None
        return BehaviourOutput(motion=STAND, head=head, intent=TeamIntent(role="goalie"),
                               decision=Decision(role="goalie", state=name, sub_state="stand",
                                                 head_action="track_ball" if head else "none"))

    def _ready(self, board: Blackboard) -> BehaviourOutput:
        self._reset = True
        target = (-self.dims.half_length + self.params.ready_offset, 0.0, 0.0)
        motion = walk_to_point(board, target, 1.0, False, True, fixed_obstacles_team=self._own_posts)
        if self._localise_since is None:
            self._localise_since = board.sim_time
        head = head_skills.localise(board.sim_time - self._localise_since)
        return BehaviourOutput(motion=motion, head=head, intent=TeamIntent(role="goalie", intention="walk"),
                               decision=Decision(role="goalie", state="READY", sub_state="walk",
                                                 head_action=LOCALISE))

    def _play(self, board: Blackboard) -> BehaviourOutput:
        p, dims = self.params, self.dims
        now = board.sim_time
        if self._reset:
            self._restart(now)
        ball = board.estimate.ball
        self.ball_memory.update(now, ball.age)
        self._ball_age = self.ball_memory.effective_age(ball.age, ball.moving)
        sit = situation(board, p, dims, self._ball_age)
        if not sit.my_ball_seen:
            self._ball_seen_since = None
        elif self._ball_seen_since is None:
            self._ball_seen_since = now
        sit.ball_seen_for = 0.0 if self._ball_seen_since is None else now - self._ball_seen_since
        values: dict = {"ball_source": sit.ball_source}
        if self.ball_memory.look_away > 0.0:
            values["ball_look_away"] = self.ball_memory.look_away

        # 5.8: getHeadAction first, every cycle
        enemy_d = [sit.dist_to_ball(e) for e in sit.enemies_rel]
        head_action, head_label = self.head_meter.get_head_action(
            sit.is_lost, sit.my_ball_seen, sit.balls_visible_to_team, enemy_d,
            is_ball_on_our_side(sit.ball_team), now)
        self.ball_memory.localising = head_label == LOCALISE_WINDOW
        values["head"] = head_label

        # 5.7.1 and 5.4: the conditions every transition may read
        check = dive_check(sit, p)
        values["time_to_pass"] = check.raw_time
        values["dive_time"] = check.time
        values["dive_check"] = check.label
        if not math.isnan(check.dest_y):
            values["dest_y"] = check.dest_y
        clear, clear_label = should_clear(sit, p, dims, striker_hold_margin=self.striker_hold_margin)
        aggressive, aggressive_label = should_be_aggressive(sit, p, dims)
        values["should_clear"] = clear_label
        values["should_be_aggressive"] = aggressive_label

        previous = self.state
        next_state, label = self._transition(sit, check, clear, aggressive, values)
        values["transition"] = label
        if next_state != previous:
            self._enter(next_state, now, sit, check, values)
        motion, head, sub_state = self._act(board, sit, check, head_action, values)
        distance = sit.my_dist_to_ball
        intent = TeamIntent(role="goalie",
                            intention="kick" if self.state == tr.INTERCEPT else "keep",
                            time_to_ball=min(distance / WALK_SPEED, 1.0e5) if math.isfinite(distance) else 1.0e5,
                            urgent=next_state != previous and next_state in (tr.INTERCEPT, tr.DIVE))
        decision = Decision(role="goalie", state=self.state, sub_state=sub_state, head_action=head_action,
                            values=values)
        return BehaviourOutput(motion=motion, head=head, intent=intent, decision=decision)

    # ---- 5.9 ------------------------------------------------------------------------
    def _transition(self, sit: Situation, check, clear: bool, aggressive: bool,
                    values: dict) -> tuple[str, str]:
        p, dims = self.params, self.dims
        state = self.state
        if state == tr.DIVE:
            return tr.DIVE, "5.7:diving"
        if sit.pose is None:
            return tr.shared_transition(check.time, True, False, False, 0, False, p)
        shared = tr.shared_transition(check.time, sit.is_lost, clear, aggressive,
                                      sit.balls_visible_to_team, sit.my_ball_seen, p)
        if state == tr.RETURN_ORIGIN:
            d = my_distance_to_goal(sit, dims, p)
            hd = wrap_angle(return_heading(sit, dims, p) - sit.pose[2])
            values["dist_to_goal"] = d
            return tr.transition_return_origin(shared, d, hd, p)
        if state == tr.COVER_GOAL:
            if sit.ball_team is None:
                return shared
            d, hd = self._cover_distance_heading(sit)
            values["dist_to_cover"] = d
            return tr.transition_cover_goal(shared, d, hd, p)
        if state == tr.ANTICIPATE:
            d_goal = my_distance_to_goal(sit, dims, p)
            hd_origin = wrap_angle(return_heading(sit, dims, p) - sit.pose[2])
            d_cover, hd_cover = self._cover_distance_heading(sit) if sit.ball_team is not None else (math.inf, math.pi)
            values["dist_to_goal"] = d_goal
            values["dist_to_cover"] = d_cover
            return tr.transition_anticipate(shared, d_cover, d_goal, hd_cover, hd_origin, check.raw_time, p)
        if state == tr.INTERCEPT:
            clear_out, clear_out_label = should_clear(sit, p, dims, transition_out=True,
                                                            striker_hold_margin=self.striker_hold_margin)
            aggressive_out, aggressive_out_label = should_be_aggressive(sit, p, dims, transition_out=True)
            values["should_clear_out"] = clear_out_label
            values["should_be_aggressive_out"] = aggressive_out_label
            return tr.transition_intercept(shared, clear_out, sit.my_ball_seen, aggressive_out)
        return shared

    def _cover_distance_heading(self, sit: Situation) -> tuple[float, float]:
        cover = get_goal_cover_pos(sit.ball_team, self.dims, self.params)
        heading = math.atan2(sit.ball_team[1] - sit.pose[1], sit.ball_team[0] - sit.pose[0])
        return my_dist_to_cover_point(sit, cover), wrap_angle(heading - sit.pose[2])

    def _enter(self, state: str, now: float, sit: Situation, check, values: dict) -> None:
        self.state = state
        self._state_since = now
        if state == tr.DIVE:
            kind = choose_dive(check.dest_y, sit.ball_vel_team[0], self.params)
            self.dive = DiveSequence(kind, now)
            values["dive"] = kind
        if state == tr.LOST_SCAN:
            self._localise_since = None

    # ---- the states' actions ----------------------------------------------------------
    def _act(self, board: Blackboard, sit: Situation, check, head_action: str,
             values: dict) -> tuple[MotionRequest, HeadRequest | None, str]:
        p, dims, now = self.params, self.dims, board.sim_time
        head = self._head(board, head_action, now)
        state = self.state
        if state == tr.DIVE:
            assert self.dive is not None
            threatened = check.time < p.dive_threshold
            step = self.dive.step(now, sit, board.active_motion, p, threatened)
            if step.sub_state in ("flick", "getup") and not self.dive.heading_reported:
                self.dive.heading_reported = True
                self.dive_heading_update = self.dive.heading_update(p)
                values["dive_heading_update"] = self.dive_heading_update
            if step.done:
                self.dive = None
                self.state = tr.RETURN_ORIGIN
                self._state_since = now
            return step.motion, head, step.sub_state
        if sit.fallen:
            return STAND, head, "getup"          # the motion engine's safety skill gets up
        if sit.pose is None and state != tr.LOST_SCAN:
            return STAND, head, "no_pose"
        if state == tr.LOST_SCAN:
            motion, scan_head = lost_scan_skill(now - self._state_since)
            return motion, scan_head, "scan"
        if state == tr.RETURN_ORIGIN:
            plan = return_origin(sit, p, dims)
            values["urgency"] = plan.urgency
            values["keep_facing"] = plan.keep_facing
            return self._walk(board, plan), head, "walk"
        if state == tr.COVER_GOAL:
            if sit.ball_team is None:
                return STAND, head, "no_ball"
            plan = cover_goal(sit, p, dims)
            values["cover_x"], values["cover_y"] = plan.target[0], plan.target[1]
            values["urgency"] = plan.urgency
            return self._walk(board, plan), head, "walk"
        if state == tr.ANTICIPATE:
            return anticipate(), head, "squat"
        if state == tr.INTERCEPT:
            action = intercept(board, sit, p, dims, self.kick_hold)
            return action.motion, head, action.sub_state
        return STAND, head, "stand"

    def _walk(self, board: Blackboard, plan: WalkPlan) -> MotionRequest:
        return walk_to_point(board, plan.target, plan.urgency, plan.keep_facing, plan.use_avoidance,
                             fixed_obstacles_team=self._own_posts)

    def _head(self, board: Blackboard, head_action: str, now: float) -> HeadRequest:
        if head_action == LOCALISE:
            if self._localise_since is None:
                self._localise_since = now
            return head_skills.localise(now - self._localise_since)
        self._localise_since = None
        return head_skills.track_ball(board, ball_age=self._ball_age)
