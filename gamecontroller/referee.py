"""The automatic referee: pure, stepped by the world's view once per tick.

`Referee.step(view) -> RefereeDecision` advances the game by the view's sim time, then
judges what a head referee and assistants would see: goals, the ball leaving the field
(set play and ball placement), illegal positions, leaving the field, fallen and inactive
robots, pushing, motion in SET, dead robot processes (request for pick-up), the message
budget. It returns the official packet (2 Hz and on every change), the penalties, the
placements (ball; a penalized robot to the sideline and back) and one event per decision
with its reason. Geometry comes from field/zones.py.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from field import zones
from field.frames import point_field_to_team
from field.markings import penalty_box_dims
from field.presets import RulePreset, preset as rule_preset
from gamecontroller import actions as a
from gamecontroller.config import GameConfig
from gamecontroller.game import EPS, Game, Phase, Player, SetPlayKind, State
from gamecontroller.packet import control_data
from gamecontroller.referee_view import (Event, PenaltyNotice, Placement, RefereeDecision,
                                         RefereeView, RobotView, parse_robot_key, robot_key)
from gamecontroller.wire import (Penalty, RejectCounter, decode_counted, decode_return_data,
                                 encode_game_control_data)

# Penalties served in place (no removal from the field), rulebook "Forbidden Motion".
IN_PLACE_PENALTIES = (Penalty.ILLEGAL_MOTION_IN_SET, Penalty.ILLEGAL_MOTION_IN_STANDBY)
# Tuples, not sets, of enum members: `in` on a tuple tests identity first, a set would call
# the enum's Python-level __hash__ (the referee asks these for every player every tick)
_NOT_SERVING = (Penalty.NONE, Penalty.SUBSTITUTE)
_RETURN_STATES = (State.READY, State.PLAYING, State.SET)


@dataclass(frozen=True)
class RefereeParams:
    """How the simulated referee judges (thresholds a human referee applies by eye)."""
    ball_touch_distance: float = 0.20      # m, torso to ball centre = a touch (no contact list)
    ball_free_distance: float = 0.20       # m, "moved clearly" ends a set play
    fallen_timeout: float = 20.0           # s; 2012 rules "unable to stand within 20 s"
    inactive_timeout: float = 10.0         # s; rulebook: ceased activity for 10 s
    activity_translation: float = 0.02     # m of torso motion that counts as activity
    activity_rotation: float = 0.05        # rad of body or head turn that counts as activity
    pushing_min_speed: float = 0.10        # m/s towards the other robot: "moving into"
    pushing_contact_time: float = 0.5      # s of contact before pushing is called
    pushing_ball_radius: float = 0.5       # m; rulebook: foul near the ball -> free kick
    motion_in_set_translation: float = 0.10  # m from the SET pose
    leaving_field_margin: float = 0.10     # m inside the carpet edge
    goal_area_foot_margin: float = 0.08    # m: a foot touching the area, from the torso
    encroachment_grace: float = 10.0       # s for defenders to clear the free-kick circle
    removal_distance: float = 0.5          # m outside the touch line (rulebook)
    removal_spacing: float = 0.4           # m between robots waiting at the touch line
    early_set_after: float = 5.0           # s of READY before "set" may come early
    early_set_still_time: float = 1.0      # s all robots must have stood still for it
    still_speed: float = 0.05              # m/s below which a robot stands still
    place_for_second_half: bool = True     # the teams' hands at half-time: each robot on the
                                           # mirror of its first-half starting spot


@dataclass
class _Track:
    """What the referee remembers about one robot."""
    last_pose: tuple[float, float, float] | None = None
    last_head_yaw: float = 0.0
    fallen_since: float | None = None
    still_since: float | None = None
    in_goal_area_since: float | None = None
    near_ball_since: float | None = None
    set_pose: tuple[float, float, float] | None = None
    removal_spot: tuple[float, float, float] | None = None
    alive: bool = True
    last_return: object = None


@dataclass
class Referee:
    config: GameConfig = field(default_factory=GameConfig.from_preset)
    params: RefereeParams = field(default_factory=RefereeParams)
    game: Game = None  # type: ignore[assignment]
    rules: RulePreset = None  # type: ignore[assignment]
    returns_rejected: RejectCounter = field(default_factory=RejectCounter)

    def __post_init__(self) -> None:
        if self.game is None:
            self.game = Game.new(self.config)
        if self.rules is None:
            self.rules = rule_preset(self.config.preset)
        self._tracks: dict[str, _Track] = {}
        self._last_time: float | None = None
        self._prev_ball: tuple[float, float, float] | None = None
        self._last_touch: str | None = None
        self._set_play_ball: tuple[float, float] | None = None
        self._contact_since: dict[tuple[str, str], float] = {}
        self._packet_number = 0
        self._last_packet_time: float | None = None
        self._last_packet_revision = -1
        self._reasons: dict[str, str] = {}
        self._events: list[Event] = []
        self._placements: list[Placement] = []
        self._penalties: list[PenaltyNotice] = []
        self._now = 0.0
        self._log_seen = 0
        self._robots: dict[str, RobotView] = {}
        self._ball_placed = False
        self._world_reports_touches = False
        self._still_since: float | None = None
        self._standby_poses: dict[str, tuple[float, float, float]] = {}
        self._start_poses: dict[str, tuple[float, float, float]] = {}
        self._shot_touched_at: float | None = None
        self._ball_still_since: float | None = None
        self._summary_seen = self._game_summary()
        self._snapshot = self._penalty_snapshot()
        # penalties change only through actions (Game.apply bumps the revision): the
        # snapshot is compared again only after one
        self._snapshot_revision = (id(self.game), self.game.revision)
        self._players: dict[str, tuple[Game, Player]] = {}   # key -> its game and Player

    # ------------------------------------------------------------ the tick

    def step(self, view: RefereeView) -> RefereeDecision:
        self._now = view.sim_time
        dt = 0.0 if self._last_time is None else max(0.0, view.sim_time - self._last_time)
        self._last_time = view.sim_time
        self.game.advance(dt)
        robots = {r.key: r for r in view.robots   # robots the rules know; others are ignored
                  if r.team in (0, 1) and 1 <= r.number <= len(self.game.teams[0].players)}
        self._robots = robots
        if self.game.phase == Phase.FIRST_HALF and self.game.state == State.INITIAL:
            for key, robot in robots.items():   # where each robot stood before the game
                self._start_poses.setdefault(key, robot.pose_field)
        self._read_returns(view)
        self._count_messages(view)
        self._track_touch(view, robots)
        if not self.game.clock_paused:
            self._judge(view, robots)
        self._prev_ball = view.ball_position
        self._after_actions()
        decision = RefereeDecision(
            tick=view.tick, packet=self._packet_due(), penalties=self._penalties,
            placements=self._placements, events=self._events, state=self.game.state.name,
            phase=self.game.phase.name, score=(self.game.teams[0].score, self.game.teams[1].score),
            game_over=self.game.is_over())
        self._events, self._placements, self._penalties = [], [], []
        return decision

    def apply(self, action, reason: str, robot: str | None = None) -> bool:
        """Apply an action (automatic, or an operator's between ticks) with the reason its
        events carry; what it changes is reported in the next decision."""
        if robot is not None:
            self._reasons[robot] = reason
        ok = self.game.apply(action, reason)
        if ok and isinstance(action, a.ScoreGoal):
            # one "goal" event per goal, judged or awarded by the operator alike: the log's
            # summary counts goals from these events
            g = self.game
            self._event("goal", reason, {"team": action.team, "score_home": g.teams[0].score,
                                         "score_away": g.teams[1].score})
            self._last_touch = None
        return ok

    def note(self, kind: str, reason: str, data: dict | None = None) -> None:
        """An event with no action behind it (an operator command that was refused); it
        goes out with the next decision."""
        self._event(kind, reason, data)

    # ------------------------------------------------------------ inputs

    def _read_returns(self, view: RefereeView) -> None:
        for data in view.gc_returns:
            packet = decode_counted(decode_return_data, data, self.returns_rejected)
            if packet is None:
                self._event("packet_rejected", "GameControlReturnData rejected",
                            {"count": self.returns_rejected.rejected})
                continue
            team = self.game.team_of_number(packet.team_num)
            if team is not None:
                self._track(robot_key(team, packet.player_num)).last_return = packet

    def _count_messages(self, view: RefereeView) -> None:
        for wifi in view.wifi:
            if wifi.team not in (0, 1):
                continue
            seen = self.game.messages_seen[wifi.team]
            big = self.game.oversize_seen[wifi.team]
            new, new_big = wifi.messages_sent - seen, wifi.oversize_messages - big
            if new <= 0 and new_big <= 0:
                continue
            self.game.messages_seen[wifi.team] = max(seen, wifi.messages_sent)
            self.game.oversize_seen[wifi.team] = max(big, wifi.oversize_messages)
            team = self.game.teams[wifi.team]
            was_illegal = team.illegal_communication
            self.game.apply(a.TeamMessages(wifi.team, max(new, 0), max(new_big, 0)), "wifi")
            if team.illegal_communication and not was_illegal:
                why = "oversize team message" if new_big > 0 else "message budget exceeded"
                self._event("illegal_communication", f"team {wifi.team}: {why}; score set to 0",
                            {"team": wifi.team})

    def _track(self, key: str) -> _Track:
        track = self._tracks.get(key)
        if track is None:   # not setdefault: that would build a _Track on every call
            track = self._tracks[key] = _Track()
        return track

    def _track_touch(self, view: RefereeView, robots: dict[str, RobotView]) -> None:
        active = [k for k in view.ball_contacts if k in robots and not self._penalized(k)]
        if view.ball_contacts:
            self._world_reports_touches = True
        if active:
            self._last_touch = active[0]
            return
        if self._world_reports_touches:
            return   # the world's contact list is the truth; no guessing from distance
        bx, by = view.ball_position[0], view.ball_position[1]
        best, best_d = None, self.params.ball_touch_distance
        for key, robot in robots.items():
            if self._penalized(key):
                continue
            d = math.hypot(robot.pose_field[0] - bx, robot.pose_field[1] - by)
            if d <= best_d:
                best, best_d = key, d
        if best is not None:
            self._last_touch = best

    # ------------------------------------------------------------ judging

    def _judge(self, view: RefereeView, robots: dict[str, RobotView]) -> None:
        g = self.game
        for key, robot in robots.items():
            self._judge_pickup(key, robot)
        self._judge_returns(robots)
        if self._ball_placed and zones.in_field(self.rules.field, view.ball_position[:2]):
            self._ball_placed = False   # the world has put the ball where we asked
        if g.state == State.PLAYING and not self._ball_placed:
            if self._judge_goal(view):
                return
            self._judge_ball_out(view)
            if g.phase == Phase.PENALTY_SHOOTOUT:
                self._judge_penalty_shot(view)
            else:
                self._judge_set_play_done(view)
        if g.state in (State.SET, State.PLAYING) and g.phase != Phase.PENALTY_SHOOTOUT:
            self._judge_goal_area(robots)
        if g.state == State.PLAYING and g.set_play in (
                SetPlayKind.KICK_IN, SetPlayKind.GOAL_KICK, SetPlayKind.CORNER_KICK,
                SetPlayKind.PUSHING_FREE_KICK):
            self._judge_encroachment(view, robots)
        if g.state == State.STANDBY:
            self._judge_standby(robots)
        else:
            self._standby_poses = {}
        if g.state == State.READY:
            self._judge_ready_done(robots)
        if g.state == State.SET:
            self._judge_set(robots)
        else:
            for key in robots:
                self._track(key).set_pose = None
        if g.state in (State.READY, State.SET, State.PLAYING):
            for key, robot in robots.items():
                self._judge_leaving(key, robot)
                self._judge_fallen_inactive(key, robot)
        if g.state == State.PLAYING:
            self._judge_pushing(view, robots)

    def _own_sign(self, team: int) -> int:
        return -1 if self.game.defends_negative_x(team) else 1

    def _penalized(self, key: str) -> bool:
        # the robot's Player, found once per game (Players stay the same objects all game)
        hit = self._players.get(key)
        if hit is None or hit[0] is not self.game:
            team, number = parse_robot_key(key)   # ValueError for a bad key
            hit = self._players[key] = (self.game, self.game.teams[team].player(number))
        return hit[1].penalty != Penalty.NONE

    def _penalize(self, key: str, penalty: Penalty, reason: str,
                  then: SetPlayKind = SetPlayKind.NONE) -> bool:
        team, number = parse_robot_key(key)
        return self.apply(a.PenalizePlayer(team, number, penalty, then), reason, key)

    def _judge_pickup(self, key: str, robot: RobotView) -> None:
        track = self._track(key)
        track.alive = robot.alive
        if robot.alive:
            return
        team, number = parse_robot_key(key)
        if self.game.teams[team].player(number).penalty not in (
                Penalty.REQUEST_FOR_PICKUP, Penalty.SUBSTITUTE):
            self._penalize(key, Penalty.REQUEST_FOR_PICKUP, "robot process dead: picked up")

    def _judge_returns(self, robots: dict[str, RobotView]) -> None:
        """Penalty time over: the operator lifts the penalty (a picked-up robot comes back
        only once its process is alive again)."""
        for t, team in enumerate(self.game.teams):
            for n, player in enumerate(team.players, start=1):
                if player.penalty in _NOT_SERVING or player.penalty_remaining > EPS:
                    continue
                if self.game.state not in _RETURN_STATES:
                    continue
                key = robot_key(t, n)
                if player.penalty == Penalty.REQUEST_FOR_PICKUP and (
                        key not in robots or not robots[key].alive):
                    continue
                self.apply(a.UnpenalizePlayer(t, n), "penalty time over", key)

    def _judge_goal(self, view: RefereeView) -> bool:
        goal_sign = zones.ball_in_goal(self.rules.field, view.ball_position)
        if goal_sign == 0:
            return False
        scorer = 0 if self._own_sign(1) == goal_sign else 1
        own_goal = self._last_touch is not None and parse_robot_key(self._last_touch)[0] != scorer
        reason = f"ball over the goal line at x {'+' if goal_sign > 0 else '-'}" + \
            (" (own goal)" if own_goal else "")
        self.apply(a.ScoreGoal(scorer), reason)   # its "goal" event comes from apply
        return True

    def _judge_ball_out(self, view: RefereeView) -> None:
        dims = self.rules.field
        out = zones.ball_out(dims, view.ball_position, self._prev_ball)
        if out is None:
            return
        if self.game.phase == Phase.PENALTY_SHOOTOUT:
            self.apply(a.FinishPenaltyShot(), "penalty shot: ball out")
            return
        toucher = self._last_touch
        kicker_pos = None   # the 2012 throw-in also measures "one meter back" from the kicker
        if toucher is not None:
            touch_team = parse_robot_key(toucher)[0]
            if toucher in self._robots:
                kicker_pos = self._robots[toucher].pose_field[:2]
        else:   # nobody seen touching it: count it as the attackers' towards that end
            end_sign = out.goal_sign or (1 if out.crossing_field[0] >= 0 else -1)
            touch_team = 0 if self._own_sign(0) != end_sign else 1
        restart = zones.ball_restart(dims, out, self._own_sign(touch_team), kicker_pos)
        awarded = 1 - touch_team
        reason = f"ball out over {out.line.value}, last touched by team {touch_team}"
        if restart.set_play == zones.SetPlay.THROW_IN:
            self._place_ball(restart.ball_field, f"throw-in: {reason}")
            self._event("throw_in", reason, {"team": awarded})
        else:
            kind = {zones.SetPlay.KICK_IN: SetPlayKind.KICK_IN,
                    zones.SetPlay.GOAL_KICK: SetPlayKind.GOAL_KICK,
                    zones.SetPlay.CORNER_KICK: SetPlayKind.CORNER_KICK}[restart.set_play]
            if self.game.set_play != SetPlayKind.NONE and self.game.kicking_team == awarded:
                self.apply(a.FinishSetPlay(), "set play ball went out")
            self.apply(a.StartSetPlay(kind, awarded), f"{kind.value}: {reason}")
            self._place_ball(restart.ball_field, f"{kind.value} for team {awarded}")
            self._set_play_ball = restart.ball_field
        self._last_touch = None

    def _judge_set_play_done(self, view: RefereeView) -> None:
        g = self.game
        if g.set_play == SetPlayKind.NONE or g.kicking_team is None:
            self._set_play_ball = None
            return
        if self._set_play_ball is None:
            self._set_play_ball = (view.ball_position[0], view.ball_position[1])
            return
        moved = math.hypot(view.ball_position[0] - self._set_play_ball[0],
                           view.ball_position[1] - self._set_play_ball[1])
        if moved >= self.params.ball_free_distance and self._last_touch is not None \
                and parse_robot_key(self._last_touch)[0] == g.kicking_team:
            self.apply(a.FinishSetPlay(), "ball free: the kicking team moved the ball")
            self._set_play_ball = None

    def _judge_goal_area(self, robots: dict[str, RobotView]) -> None:
        dims = self.rules.field
        limit = self.config.goal_area_max_defenders
        for team in (0, 1):
            sign = self._own_sign(team)
            inside = []
            for key, robot in robots.items():
                if robot.team != team or self._penalized(key):   # key is robot's own key
                    continue
                track = self._track(key)
                if self._in_goal_area(robot, sign):
                    if track.in_goal_area_since is None:
                        track.in_goal_area_since = self._now
                    inside.append(key)
                else:
                    track.in_goal_area_since = None
            if len(inside) <= limit:
                continue
            keeper = self.game.teams[team].goalkeeper
            if self.game.state == State.SET:   # the extras closest to the area's border
                inside.sort(key=lambda k: (parse_robot_key(k)[1] != keeper,
                                           -self._depth_in_goal_area(robots[k], sign)))
            else:                               # the latest to enter
                inside.sort(key=lambda k: (parse_robot_key(k)[1] != keeper,
                                           self._track(k).in_goal_area_since, k))
            for key in inside[limit:]:
                self._penalize(key, Penalty.ILLEGAL_POSITION,
                               f"illegal defender: {len(inside)} robots of team {team} in their "
                               f"goal area (at most {limit})")

    def _in_goal_area(self, robot: RobotView, sign: int) -> bool:
        m = self.params.goal_area_foot_margin
        x, y = robot.pose_field[0], robot.pose_field[1]
        d = self.rules.field
        # most robots are far from the area: none of the five points can be in it when the
        # torso is more than the margin (and a rounding guard) outside the area's box
        h, reach = d.line_width / 2.0, m + 1e-6
        depth = sign * x
        if depth < d.half_length - d.goal_area_length - h - reach or depth > d.half_length + h + reach \
                or abs(y) > d.goal_area_width / 2.0 + h + reach:
            return False
        return any(zones.in_goal_area(d, (x + dx, y + dy), sign)
                   for dx, dy in ((0, 0), (m, 0), (-m, 0), (0, m), (0, -m)))

    def _depth_in_goal_area(self, robot: RobotView, sign: int) -> float:
        d = self.rules.field
        x_in = d.half_length - sign * robot.pose_field[0]
        return min(x_in, d.goal_area_length - x_in, d.goal_area_width / 2 - abs(robot.pose_field[1]))

    def _judge_encroachment(self, view: RefereeView, robots: dict[str, RobotView]) -> None:
        bx, by = view.ball_position[0], view.ball_position[1]
        radius = self.config.set_play_defender_distance
        for key, robot in robots.items():
            team = parse_robot_key(key)[0]
            track = self._track(key)
            near = math.hypot(robot.pose_field[0] - bx, robot.pose_field[1] - by) < radius
            if team == self.game.kicking_team or self._penalized(key) or not near:
                track.near_ball_since = None
                continue
            if track.near_ball_since is None:
                track.near_ball_since = self._now
            elif self._now - track.near_ball_since >= self.params.encroachment_grace:
                self._penalize(key, Penalty.ILLEGAL_POSITION,
                               f"defender within {radius} m of the ball during a free kick")

    def _judge_standby(self, robots: dict[str, RobotView]) -> None:
        """Rulebook, Motion in Standby: a robot that walks before the ready signal gets its
        whole team penalized (in place) until the ready phase is over."""
        for key, robot in robots.items():
            start = self._standby_poses.setdefault(key, robot.pose_field)
            moved = math.hypot(robot.pose_field[0] - start[0], robot.pose_field[1] - start[1])
            if moved <= self.params.motion_in_set_translation or self._penalized(key):
                continue
            team = robot.team
            for number in self.config.playing_jerseys(team):
                self._penalize(robot_key(team, number), Penalty.ILLEGAL_MOTION_IN_STANDBY,
                               f"team {team}: {key} moved {moved:.2f} m in STANDBY")

    def _judge_ready_done(self, robots: dict[str, RobotView]) -> None:
        """The head referee calls "set" when there is no more progress: every robot on the
        field has stood still for a while (the ready time limit still applies)."""
        p = self.params
        moving = [k for k, r in robots.items() if not self._penalized(k) and r.alive
                  and math.hypot(*r.velocity_field) >= p.still_speed]
        if moving or not robots:
            self._still_since = None
            return
        if self._still_since is None:
            self._still_since = self._now
        if self.game.state_time >= p.early_set_after and \
                self._now - self._still_since >= p.early_set_still_time:
            self.apply(a.WaitForSetPlay(), "referee: every robot in position, no more progress")
            self._still_since = None

    def _judge_set(self, robots: dict[str, RobotView]) -> None:
        g = self.game
        first = all(self._track(k).set_pose is None for k in robots)
        for key, robot in robots.items():
            track = self._track(key)
            if track.set_pose is None:
                track.set_pose = robot.pose_field
                continue
            if self._penalized(key):
                continue
            moved = math.hypot(robot.pose_field[0] - track.set_pose[0],
                               robot.pose_field[1] - track.set_pose[1])
            if moved > self.params.motion_in_set_translation:
                if self._penalize(key, Penalty.ILLEGAL_MOTION_IN_SET,
                                  f"moved {moved:.2f} m in SET"):
                    self._place_robot(key, track.set_pose, "motion in set: moved back")
        if first and g.set_play == SetPlayKind.KICK_OFF and g.phase != Phase.PENALTY_SHOOTOUT:
            self._judge_kick_off_positions(robots)

    def _judge_kick_off_positions(self, robots: dict[str, RobotView]) -> None:
        dims = self.rules.field
        half_line = dims.line_width / 2.0
        kicking = self.game.kicking_team
        outside_own: dict[int, list[str]] = {0: [], 1: []}
        for key, robot in robots.items():
            team = parse_robot_key(key)[0]
            if self._penalized(key):
                continue
            p_team = point_field_to_team(robot.pose_field[:2], self._own_sign(team) < 0)
            in_own_goal = (p_team[0] < -dims.half_length
                           and abs(p_team[1]) < dims.goal_inner_width / 2.0)
            if not (zones.in_field(dims, p_team) or in_own_goal):
                self._penalize(key, Penalty.ILLEGAL_POSITION,
                               "not on the field at SET (kick-off)")
                continue
            if p_team[0] > half_line or (team != kicking and zones.in_centre_circle(dims, p_team)):
                outside_own[team].append(key)
        for team, keys in outside_own.items():
            if team == kicking:   # one kick-off player inside the centre circle is legal
                keys.sort(key=lambda k: math.hypot(*robots[k].pose_field[:2]))
                if keys and zones.in_centre_circle(dims, robots[keys[0]].pose_field[:2]):
                    keys = keys[1:]
            for key in keys:
                self._penalize(key, Penalty.ILLEGAL_POSITION,
                               "not in a legal kick-off position at SET")

    def _judge_leaving(self, key: str, robot: RobotView) -> None:
        if self._penalized(key):
            return
        dims = self.rules.field
        x, y = robot.pose_field[0], robot.pose_field[1]
        if zones.on_carpet(dims, (x, y), self.params.leaving_field_margin):
            return   # every robot every tick: the goal test only for one off the carpet
        in_goal = (abs(x) > dims.half_length and abs(y) < dims.goal_inner_width / 2.0
                   and abs(x) < dims.half_length + dims.goal_depth + dims.line_width)
        if not in_goal:
            if self.game.phase == Phase.PENALTY_SHOOTOUT and self.game.state != State.PLAYING:
                return
            self._penalize(key, Penalty.LEAVING_THE_FIELD,
                           f"left the carpet at ({x:.2f}, {y:.2f})")

    def _judge_fallen_inactive(self, key: str, robot: RobotView) -> None:
        track = self._track(key)
        pose, now, p = robot.pose_field, self._now, self.params
        if self._penalized(key) or not robot.alive:
            track.fallen_since = track.still_since = None
            track.last_pose = pose
            return
        if robot.fallen:
            track.fallen_since = now if track.fallen_since is None else track.fallen_since
            if now - track.fallen_since >= p.fallen_timeout:
                self._penalize(key, Penalty.INACTIVE_PLAYER,
                               f"fallen for {now - track.fallen_since:.0f} s without getting up")
                track.fallen_since = None
        else:
            track.fallen_since = None
        if robot.head_yaw is None:
            return   # without the head's motion a looking-around robot seems inactive
        last = track.last_pose
        active = last is None or robot.fallen or \
            math.hypot(pose[0] - last[0], pose[1] - last[1]) > p.activity_translation or \
            abs(math.remainder(pose[2] - last[2], 2 * math.pi)) > p.activity_rotation or \
            abs(robot.head_yaw - track.last_head_yaw) > p.activity_rotation
        if active:
            track.last_pose, track.last_head_yaw, track.still_since = pose, robot.head_yaw, now
        elif self.game.state in (State.READY, State.PLAYING) and \
                now - (track.still_since if track.still_since is not None else now) \
                >= p.inactive_timeout:
            self._penalize(key, Penalty.INACTIVE_PLAYER,
                           f"inactive for {p.inactive_timeout:.0f} s (no walking, turning or "
                           "head motion)")
            track.still_since = now

    def _judge_pushing(self, view: RefereeView, robots: dict[str, RobotView]) -> None:
        live: set[tuple[str, str]] = set()
        for a_key, b_key in view.contacts:
            if a_key not in robots or b_key not in robots:
                continue
            pair = tuple(sorted((a_key, b_key)))
            ra, rb = robots[pair[0]], robots[pair[1]]
            if ra.team == rb.team:
                continue   # pushing is only between players of different teams
            live.add(pair)  # type: ignore[arg-type]
            since = self._contact_since.setdefault(pair, self._now)  # type: ignore[arg-type]
            if self._now - since < self.params.pushing_contact_time:
                continue
            pusher = self._pusher(ra, rb)
            if pusher is None:
                continue
            pushed = rb if pusher is ra else ra
            self._call_pushing(view, pusher, pushed)
            self._contact_since.pop(pair, None)  # type: ignore[arg-type]
        for pair in list(self._contact_since):
            if pair not in live:
                del self._contact_since[pair]

    def _pusher(self, ra: RobotView, rb: RobotView) -> RobotView | None:
        """The robot moving into the other (faster towards it than the other is towards
        it); stationary, fallen and getting-up robots, and a goalkeeper in its own penalty
        area, cannot push."""
        dx, dy = rb.pose_field[0] - ra.pose_field[0], rb.pose_field[1] - ra.pose_field[1]
        d = math.hypot(dx, dy) or 1.0
        ux, uy = dx / d, dy / d
        va = ra.velocity_field[0] * ux + ra.velocity_field[1] * uy
        vb = -(rb.velocity_field[0] * ux + rb.velocity_field[1] * uy)
        for robot, speed, other_speed in ((ra, va, vb), (rb, vb, va)):
            if speed >= self.params.pushing_min_speed and speed > other_speed \
                    and not robot.fallen and not self._keeper_in_own_area(robot) \
                    and not self._penalized(robot.key):
                return robot
        return None

    def _keeper_in_own_area(self, robot: RobotView) -> bool:
        keeper = self.game.teams[robot.team].goalkeeper
        return robot.number == keeper and zones.in_penalty_area(
            self.rules.field, robot.pose_field[:2], self._own_sign(robot.team))

    def _call_pushing(self, view: RefereeView, pusher: RobotView, pushed: RobotView) -> None:
        near_ball = math.hypot(pusher.pose_field[0] - view.ball_position[0],
                               pusher.pose_field[1] - view.ball_position[1]) \
            <= self.params.pushing_ball_radius
        then = SetPlayKind.NONE
        g = self.game
        if near_ball and g.set_play == SetPlayKind.NONE and g.config.has_set_plays:
            in_area = zones.in_penalty_area(self.rules.field, pushed.pose_field[:2],
                                            self._own_sign(pusher.team))
            then = SetPlayKind.PENALTY_KICK if in_area else SetPlayKind.PUSHING_FREE_KICK
        reason = f"pushing {pushed.key}"
        if self._penalize(pusher.key, Penalty.PLAYER_PUSHING, reason, then) and \
                then == SetPlayKind.PENALTY_KICK:
            sign = self._own_sign(pusher.team)
            mark = sign * (self.rules.field.half_length - self.rules.field.penalty_mark_distance)
            self._place_ball((mark, 0.0), "penalty kick: ball on the penalty mark")

    # ------------------------------------------------------------ outputs

    def _place_ball(self, xy: tuple[float, float], reason: str) -> None:
        self._placements.append(Placement("", (float(xy[0]), float(xy[1]), 0.0), reason))
        self._ball_placed = True
        self._event("ball_placement", reason, {"x": float(xy[0]), "y": float(xy[1])})

    def _place_robot(self, key: str, pose: tuple[float, float, float], reason: str) -> None:
        self._placements.append(Placement(key, tuple(float(v) for v in pose), reason))  # type: ignore[arg-type]
        track = self._track(key)
        if track.set_pose is not None:
            track.set_pose = pose   # moved by the referee's hands: not motion in SET
        self._event("robot_placement", reason, {"robot": key, "x": float(pose[0]),
                                                "y": float(pose[1]), "theta": float(pose[2])})

    def _event(self, kind: str, reason: str, data: dict | None = None) -> None:
        self._events.append(Event(kind, reason, self._now, data or {}))

    def _penalty_snapshot(self) -> dict[str, Penalty]:
        return {robot_key(t, n): p.penalty for t, team in enumerate(self.game.teams)
                for n, p in enumerate(team.players, start=1)}

    def _game_summary(self) -> tuple:
        g = self.game
        return (g.phase, g.state, g.set_play, g.kicking_team)

    def _after_actions(self) -> None:
        """Turn what changed in the game into notices, placements and events."""
        g = self.game
        if len(g.log) != self._log_seen:
            for entry in g.log[self._log_seen:]:
                if entry.action not in ("TeamMessages",):
                    self._event("action", entry.reason or entry.action,
                                {"action": entry.action})
            self._log_seen = len(g.log)
        now_summary, before = self._game_summary(), self._summary_seen
        self._summary_seen = now_summary
        if now_summary != before:
            phase, state, set_play, kicking = now_summary
            self._event("state", f"{phase.value} {state.value} {set_play.value}",
                        {"phase": phase.value, "state": state.value, "set_play": set_play.value,
                         "kicking_team": -1 if kicking is None else kicking})
            if state == State.READY and set_play == SetPlayKind.KICK_OFF and before[1] != State.READY:
                self._place_ball((0.0, 0.0), "kick-off: ball on the centre mark")
            if state == State.SET and phase == Phase.PENALTY_SHOOTOUT and kicking is not None:
                self._set_up_penalty_shot(kicking)
            if phase == Phase.SECOND_HALF and before[0] == Phase.FIRST_HALF \
                    and self.params.place_for_second_half:
                self._place_for_second_half()
        revision = (id(g), g.revision)
        if revision == self._snapshot_revision:
            return   # no action since the last snapshot: no penalty has changed
        self._snapshot_revision = revision
        snapshot = self._penalty_snapshot()
        for key, penalty in snapshot.items():
            old = self._snapshot.get(key, Penalty.NONE)
            if penalty == old:
                continue
            team, number = parse_robot_key(key)
            seconds = g.teams[team].player(number).penalty_remaining
            reason = self._reasons.pop(key, None) or (g.log[-1].reason if g.log else "")
            self._penalties.append(PenaltyNotice(key, int(penalty), seconds, reason))
            if penalty == Penalty.SUBSTITUTE or old == Penalty.SUBSTITUTE:
                continue
            track = self._track(key)
            if penalty != Penalty.NONE:
                self._event("penalty", reason, {"robot": key, "penalty": penalty.name,
                                                "seconds": seconds})
                if penalty not in IN_PLACE_PENALTIES and old in (Penalty.NONE, *IN_PLACE_PENALTIES):
                    spot = self._removal_spot(key)
                    track.removal_spot = spot
                    self._place_robot(key, spot, f"removed to the touch line: {reason}")
            else:
                self._event("unpenalize", reason, {"robot": key, "was": old.name})
                if old not in IN_PLACE_PENALTIES and track.removal_spot is not None:
                    x, y, theta = track.removal_spot
                    side = 1.0 if y > 0 else -1.0
                    self._place_robot(key, (x, side * self.rules.field.half_width, theta),
                                      "returned to the field at its re-entry point")
                    track.removal_spot = None
        self._snapshot = snapshot

    def _place_for_second_half(self) -> None:
        """Rulebook, Initial Kick-off: before each half the teams place their robots on the
        touch lines of their own half. The sides have switched: each robot goes to the
        mirror image (through the centre spot) of where it stood at the start."""
        for key in sorted(self._start_poses):
            x, y, theta = self._start_poses[key]
            self._place_robot(key, (-x, -y, math.remainder(theta + math.pi, 2 * math.pi)),
                              "half-time: placed by its team in its new half")

    def _set_up_penalty_shot(self, kicking: int) -> None:
        """Rulebook, Penalty Kick (shoot-out): the referees place the ball on the penalty
        mark, the striker on the edge of the penalty area facing the goal, the keeper on
        the middle of the goal line; robots not taking part wait off the field."""
        d, p = self.rules.field, self.params
        goal = -self._own_sign(kicking)          # the goal the striker attacks
        self._place_ball((goal * (d.half_length - d.penalty_mark_distance), 0.0),
                         "penalty shot: ball on the penalty mark")
        area_length = penalty_box_dims(d)[0]
        facing_goal = 0.0 if goal > 0 else math.pi
        waiting = 0
        for key in sorted(self._robots):
            team, number = parse_robot_key(key)
            penalty = self.game.teams[team].player(number).penalty
            if penalty == Penalty.NONE and team == kicking:
                self._place_robot(key, (goal * (d.half_length - area_length), 0.0, facing_goal),
                                  "penalty shot: striker on the edge of the penalty area")
            elif penalty == Penalty.NONE:
                self._place_robot(key, (goal * d.half_length, 0.0, facing_goal + math.pi),
                                  "penalty shot: keeper on the goal line")
            else:
                side = 1.0 if waiting % 2 == 0 else -1.0
                x = -goal * (0.5 + (waiting // 2) * p.removal_spacing)
                self._place_robot(key, (x, side * (d.half_width + p.removal_distance),
                                        -side * math.pi / 2.0),
                                  "penalty shot: not taking part, off the field")
                waiting += 1
        self._shot_touched_at = None

    def _judge_penalty_shot(self, view: RefereeView) -> None:
        """The shot is over once the ball stops after the striker's contact."""
        g = self.game
        if self._last_touch is not None and parse_robot_key(self._last_touch)[0] == g.kicking_team \
                and self._shot_touched_at is None:
            self._shot_touched_at = self._now
        if self._shot_touched_at is None:
            return
        speed = math.hypot(view.ball_velocity[0], view.ball_velocity[1])
        if speed >= self.params.still_speed:
            self._ball_still_since = None
            return
        if self._ball_still_since is None:
            self._ball_still_since = self._now
        if self._now - self._ball_still_since >= self.params.early_set_still_time and \
                self._now - self._shot_touched_at > self.params.early_set_still_time:
            self.apply(a.FinishPenaltyShot(), "penalty shot: the ball stopped after the kick")

    def _removal_spot(self, key: str) -> tuple[float, float, float]:
        """Outside the nearest touch line, in line with the own penalty mark, facing the
        field; a free place along the line in the own half if that one is taken."""
        dims, p = self.rules.field, self.params
        team = parse_robot_key(key)[0]
        sign = self._own_sign(team)
        robot = self._robots.get(key)
        y_robot = robot.pose_field[1] if robot is not None else 1.0
        side = 1.0 if y_robot >= 0 else -1.0
        x0 = sign * (dims.half_length - dims.penalty_mark_distance)
        y = side * (dims.half_width + p.removal_distance)
        taken = [t.removal_spot for k, t in self._tracks.items()
                 if k != key and t.removal_spot is not None]
        for i in range(2 * int(dims.half_length / p.removal_spacing) + 1):
            offset = ((i + 1) // 2) * p.removal_spacing * (1 if i % 2 else -1)
            x = x0 + offset
            if not 0.2 <= sign * x <= dims.half_length:
                continue
            if all(math.hypot(x - s[0], y - s[1]) >= p.removal_spacing - 1e-6 for s in taken):
                return (x, y, -side * math.pi / 2.0)
        return (x0, y, -side * math.pi / 2.0)

    def _packet_due(self) -> bytes | None:
        g = self.game
        due = (self._last_packet_time is None or g.revision != self._last_packet_revision
               or self._now - self._last_packet_time >= self.config.packet_interval - 1e-9)
        if not due:
            return None
        self._last_packet_time = self._now
        self._last_packet_revision = g.revision
        data = encode_game_control_data(control_data(g, self._packet_number))
        self._packet_number = (self._packet_number + 1) % 256
        return data

    def current_packet(self) -> bytes:
        """The packet as it stands (for a UDP bridge or an operator query)."""
        return encode_game_control_data(control_data(self.game, self._packet_number))
