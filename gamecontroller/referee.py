"""The automatic referee: pure, stepped by the world's view once per tick.

`Referee.step(view) -> RefereeDecision` advances the game by the view's sim time, then
judges what a head referee and assistants would see, one judge per foul or game event
(gamecontroller/judges/: goals, the ball leaving the field, set plays, illegal positions,
leaving the field, fallen and inactive robots, pushing, motion in STANDBY and SET, dead
robot processes); the referee keeps their order (`_judge`) and what they remember. It
returns the official packet (2 Hz and on every change), the penalties, the placements
(ball; a penalized robot to the sideline and back, gamecontroller/referee_hands.py) and
one event per decision with its reason. Geometry comes from field/zones.py.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from field import zones
from field.presets import RulePreset, preset as rule_preset
from field.units import ROLLING_DECELERATION
from gamecontroller import actions as a, referee_hands
from gamecontroller.config import GameConfig
from gamecontroller.game import Game, Phase, Player, SetPlayKind, State
from gamecontroller.judges import (ball_out, free_kick_encroachment, goal, illegal_defender,
                                   inactive_player, leaving_the_field, motion_in_set,
                                   motion_in_standby, penalty_over, penalty_shot_over, pushing,
                                   ready_over, request_for_pickup, set_play_over)
from gamecontroller.packet import control_data
from gamecontroller.referee_view import (Event, PenaltyNotice, Placement, RefereeDecision,
                                         RefereeView, RobotView, parse_robot_key, robot_key)
from gamecontroller.wire import (IN_PLACE_PENALTIES, Penalty, RejectCounter, decode_counted,
                                 decode_return_data, encode_game_control_data)

_FREE_KICKS = (SetPlayKind.KICK_IN, SetPlayKind.GOAL_KICK, SetPlayKind.CORNER_KICK,
               SetPlayKind.PUSHING_FREE_KICK)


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
    shot_deceleration: float = ROLLING_DECELERATION  # m/s^2: how far a ball still rolls (the
                                           # carpet's default), to tell a shot on target
    deflection_window: float = 3.0         # s: a goal this soon after a defender deflected a
                                           # shot on target is the shooter's, not an own goal


@dataclass
class RobotTrack:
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
        # what the judges read and remember (gamecontroller/judges/)
        self.now = 0.0
        self.robots: dict[str, RobotView] = {}       # this tick's robots the rules know
        self.tracks: dict[str, RobotTrack] = {}
        self.prev_ball: tuple[float, float, float] | None = None
        self.last_touch: str | None = None
        self.prev_ball_velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self.deflected_at: float | None = None   # when the last toucher deflected a shot on target
        self.set_play_ball: tuple[float, float] | None = None
        self.contact_since: dict[tuple[str, str], float] = {}
        self.still_since: float | None = None         # READY: since when all stand still
        self.standby_poses: dict[str, tuple[float, float, float]] = {}
        self.start_poses: dict[str, tuple[float, float, float]] = {}
        self.shot_touched_at: float | None = None
        self.ball_still_since: float | None = None
        # the referee's own bookkeeping
        self._last_time: float | None = None
        self._packet_number = 0
        self._last_packet_time: float | None = None
        self._last_packet_revision = -1
        self._reasons: dict[str, str] = {}
        self._events: list[Event] = []
        self._placements: list[Placement] = []
        self._penalties: list[PenaltyNotice] = []
        self._log_seen = 0
        self._ball_placed = False
        self._world_reports_touches = False
        self._summary_seen = self._game_summary()
        self._snapshot = self._penalty_snapshot()
        # penalties change only through actions (Game.apply bumps the revision): the
        # snapshot is compared again only after one
        self._snapshot_revision = (id(self.game), self.game.revision)
        self._players: dict[str, tuple[Game, Player]] = {}   # key -> its game and Player

    # ------------------------------------------------------------ the tick

    def step(self, view: RefereeView) -> RefereeDecision:
        self.now = view.sim_time
        dt = 0.0 if self._last_time is None else max(0.0, view.sim_time - self._last_time)
        self._last_time = view.sim_time
        self.game.advance(dt)
        robots = {r.key: r for r in view.robots   # robots the rules know; others are ignored
                  if r.team in (0, 1) and 1 <= r.number <= len(self.game.teams[0].players)}
        self.robots = robots
        if self.game.phase == Phase.FIRST_HALF and self.game.state == State.INITIAL:
            for key, robot in robots.items():   # where each robot stood before the game
                self.start_poses.setdefault(key, robot.pose_field)
        self._read_returns(view)
        self._count_messages(view)
        self._track_touch(view, robots)
        if not self.game.clock_paused:
            self._judge(view, robots)
        self.prev_ball = view.ball_position
        self.prev_ball_velocity = view.ball_velocity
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
            self.event("goal", reason, {"team": action.team, "score_home": g.teams[0].score,
                                        "score_away": g.teams[1].score})
            self.last_touch = None
        return ok

    def note(self, kind: str, reason: str, data: dict | None = None) -> None:
        """An event with no action behind it (an operator command that was refused); it
        goes out with the next decision."""
        self.event(kind, reason, data)

    # ------------------------------------------------------------ judging

    def _judge(self, view: RefereeView, robots: dict[str, RobotView]) -> None:
        """The judges in the order a head referee and assistants watch, each in the states
        it applies to; a goal ends the tick's judging of the ball."""
        g = self.game
        for key, robot in robots.items():
            request_for_pickup.judge(self, key, robot)
        penalty_over.judge(self, robots)
        if self._ball_placed and zones.in_field(self.rules.field, view.ball_position[:2]):
            self._ball_placed = False   # the world has put the ball where we asked
        if g.state == State.PLAYING and not self._ball_placed:
            if goal.judge(self, view):
                return
            ball_out.judge(self, view)
            if g.phase == Phase.PENALTY_SHOOTOUT:
                penalty_shot_over.judge(self, view)
            else:
                set_play_over.judge(self, view)
        if g.state in (State.SET, State.PLAYING) and g.phase != Phase.PENALTY_SHOOTOUT:
            illegal_defender.judge(self, robots)
        if g.state == State.PLAYING and g.set_play in _FREE_KICKS:
            free_kick_encroachment.judge(self, view, robots)
        if g.state == State.STANDBY:
            motion_in_standby.judge(self, robots)
        else:
            self.standby_poses = {}
        if g.state == State.READY:
            ready_over.judge(self, robots)
        if g.state == State.SET:
            motion_in_set.judge(self, robots)
        else:
            for key in robots:
                self.track(key).set_pose = None
        if g.state in (State.READY, State.SET, State.PLAYING):
            for key, robot in robots.items():
                leaving_the_field.judge(self, key, robot)
                inactive_player.judge(self, key, robot)
        if g.state == State.PLAYING:
            pushing.judge(self, view, robots)

    # ------------------------------------------------------------ what judges use

    def track(self, key: str) -> RobotTrack:
        track = self.tracks.get(key)
        if track is None:   # not setdefault: that would build a RobotTrack on every call
            track = self.tracks[key] = RobotTrack()
        return track

    def own_sign(self, team: int) -> int:
        """-1 when `team` defends the goal at negative x of the field frame, else +1."""
        return -1 if self.game.defends_negative_x(team) else 1

    def penalized(self, key: str) -> bool:
        # the robot's Player, found once per game (Players stay the same objects all game)
        hit = self._players.get(key)
        if hit is None or hit[0] is not self.game:
            team, number = parse_robot_key(key)   # ValueError for a bad key
            hit = self._players[key] = (self.game, self.game.teams[team].player(number))
        return hit[1].penalty != Penalty.NONE

    def penalize(self, key: str, penalty: Penalty, reason: str,
                 then: SetPlayKind = SetPlayKind.NONE) -> bool:
        team, number = parse_robot_key(key)
        return self.apply(a.PenalizePlayer(team, number, penalty, then), reason, key)

    def place_ball(self, xy: tuple[float, float], reason: str) -> None:
        self._placements.append(Placement("", (float(xy[0]), float(xy[1]), 0.0), reason))
        self._ball_placed = True
        self.event("ball_placement", reason, {"x": float(xy[0]), "y": float(xy[1])})

    def place_robot(self, key: str, pose: tuple[float, float, float], reason: str) -> None:
        self._placements.append(Placement(key, tuple(float(v) for v in pose), reason))  # type: ignore[arg-type]
        track = self.track(key)
        if track.set_pose is not None:
            track.set_pose = pose   # moved by the referee's hands: not motion in SET
        self.event("robot_placement", reason, {"robot": key, "x": float(pose[0]),
                                               "y": float(pose[1]), "theta": float(pose[2])})

    def event(self, kind: str, reason: str, data: dict | None = None) -> None:
        self._events.append(Event(kind, reason, self.now, data or {}))

    # the names tests/gamecontroller/test_referee_fast_paths.py checks the fast paths by
    _penalized = penalized

    @property
    def _tracks(self) -> dict[str, RobotTrack]:
        return self.tracks

    def _in_goal_area(self, robot: RobotView, sign: int) -> bool:
        return illegal_defender.in_goal_area(self, robot, sign)

    # ------------------------------------------------------------ inputs

    def _read_returns(self, view: RefereeView) -> None:
        for data in view.gc_returns:
            packet = decode_counted(decode_return_data, data, self.returns_rejected)
            if packet is None:
                self.event("packet_rejected", "GameControlReturnData rejected",
                           {"count": self.returns_rejected.rejected})
                continue
            team = self.game.team_of_number(packet.team_num)
            if team is not None:
                self.track(robot_key(team, packet.player_num)).last_return = packet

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
                self.event("illegal_communication", f"team {wifi.team}: {why}; score set to 0",
                           {"team": wifi.team})

    def _track_touch(self, view: RefereeView, robots: dict[str, RobotView]) -> None:
        active = [k for k in view.ball_contacts if k in robots and not self.penalized(k)]
        if view.ball_contacts:
            self._world_reports_touches = True
        if active:
            self._touched(active[0])
            return
        if self._world_reports_touches:
            return   # the world's contact list is the truth; no guessing from distance
        bx, by = view.ball_position[0], view.ball_position[1]
        best, best_d = None, self.params.ball_touch_distance
        for key, robot in robots.items():
            if self.penalized(key):
                continue
            d = math.hypot(robot.pose_field[0] - bx, robot.pose_field[1] - by)
            if d <= best_d:
                best, best_d = key, d
        if best is not None:
            self._touched(best)

    def _touched(self, key: str) -> None:
        """`key` touches the ball. A defender's touch of a shot that was going into its own
        goal (the ball before this tick on target, rolling far enough) is a deflection, and
        so is a second defender's of the still-on-target deflected ball: a goal soon after
        is not an own goal (football's convention: a shot on target deflected in by a
        defender or parried in by the goalkeeper is the shooter's goal)."""
        if key == self.last_touch:
            return
        previous = self.last_touch
        self.last_touch = key
        team = parse_robot_key(key)[0]
        # the first defending touch of a shot on target, or another defender's while the
        # deflected ball is still on target
        deflecting = previous is not None and (parse_robot_key(previous)[0] != team or self.deflected_at is not None)
        self.deflected_at = self.now if deflecting and self._on_target(team) else None

    def _on_target(self, team: int) -> bool:
        """Whether last tick's ball was rolling into `team`'s own goal: towards its goal
        line, crossing it between the posts, with speed to get there."""
        if self.prev_ball is None:
            return False
        dims = self.rules.field
        vx, vy = self.prev_ball_velocity[0], self.prev_ball_velocity[1]
        cross = zones.ball_path_at_goal_line(dims, self.prev_ball[:2], (vx, vy), self.own_sign(team))
        if cross is None or abs(cross[0]) >= dims.goal_inner_width / 2.0:
            return False
        return (vx * vx + vy * vy) / (2.0 * self.params.shot_deceleration) >= cross[1]

    # ------------------------------------------------------------ outputs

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
                    self.event("action", entry.reason or entry.action,
                               {"action": entry.action})
            self._log_seen = len(g.log)
        now_summary, before = self._game_summary(), self._summary_seen
        self._summary_seen = now_summary
        if now_summary != before:
            phase, state, set_play, kicking = now_summary
            self.event("state", f"{phase.value} {state.value} {set_play.value}",
                       {"phase": phase.value, "state": state.value, "set_play": set_play.value,
                        "kicking_team": -1 if kicking is None else kicking})
            if state == State.READY and set_play == SetPlayKind.KICK_OFF and before[1] != State.READY:
                self.place_ball((0.0, 0.0), "kick-off: ball on the centre mark")
            if state == State.SET and phase == Phase.PENALTY_SHOOTOUT and kicking is not None:
                referee_hands.set_up_penalty_shot(self, kicking)
            if phase == Phase.SECOND_HALF and before[0] == Phase.FIRST_HALF \
                    and self.params.place_for_second_half:
                referee_hands.place_for_second_half(self)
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
            track = self.track(key)
            if penalty != Penalty.NONE:
                self.event("penalty", reason, {"robot": key, "penalty": penalty.name,
                                               "seconds": seconds})
                if penalty not in IN_PLACE_PENALTIES and old in (Penalty.NONE, *IN_PLACE_PENALTIES):
                    spot = referee_hands.removal_spot(self, key)
                    track.removal_spot = spot
                    self.place_robot(key, spot, f"removed to the touch line: {reason}")
            else:
                self.event("unpenalize", reason, {"robot": key, "was": old.name})
                if old not in IN_PLACE_PENALTIES and track.removal_spot is not None:
                    x, y, theta = track.removal_spot
                    side = 1.0 if y > 0 else -1.0
                    self.place_robot(key, (x, side * self.rules.field.half_width, theta),
                                     "returned to the field at its re-entry point")
                    track.removal_spot = None
        self._snapshot = snapshot

    def _packet_due(self) -> bytes | None:
        g = self.game
        due = (self._last_packet_time is None or g.revision != self._last_packet_revision
               or self.now - self._last_packet_time >= self.config.packet_interval - 1e-9)
        if not due:
            return None
        self._last_packet_time = self.now
        self._last_packet_revision = g.revision
        data = encode_game_control_data(control_data(g, self._packet_number))
        self._packet_number = (self._packet_number + 1) % 256
        return data

    def current_packet(self) -> bytes:
        """The packet as it stands (for a UDP bridge or an operator query)."""
        return encode_game_control_data(control_data(self.game, self._packet_number))
