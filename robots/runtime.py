"""RobotRuntime: the per-tick pipeline of one robot (docs/architecture.md, the robot pipeline).

It knows nothing of processes, zenoh or which behaviour runs: the process entry point
(match/robot_process.py) hands it its stages and feeds it one tick at a time:

    step(sensor, team_in, gc_packet) -> (ActuatorFrame, team_out, gc_return)

1. the GameController packet (if one came) -> GameInfo, and game events;
2. team messages received -> the latest state of each teammate (and the team ball);
3. sensing: SensorFrame (+ odometry) -> Estimate (body state, pose, ball, robots, team ball);
4. on camera frames: behaviour.decide(Blackboard) -> BehaviourOutput;
5. a team message out when the send policy and the budget allow;
6. motion (every tick): MotionRequest -> joint targets and stiffnesses; the head from the
   behaviour's HeadRequest;
7. GameControlReturnData at 2 Hz.

Game events (state, penalized, unpenalized, half, set play, fallen, got up) reach both the
sensing stage and the behaviour through their `on_event`; every change of the behaviour's
role, state, sub-state or head action is kept as a StateChange with its tick, for the
debug stream.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Protocol


from gamecontroller import wire
from gamecontroller.wire import IN_PLACE_PENALTIES
from robots.comm import team_message
from robots.comm.send_policy import SendPolicyParams, SendSnapshot, TeamSendPolicy, snapshot
from robots.comm.team_message import TeamMessage, TeamMessageError
from robots.game_info import game_info_from_packet
from robots.interface import CAMERA_EVERY_TICKS, CONTROL_DT, ActuatorFrame, SensorFrame
from robots.motion.head import HEAD_PITCH, HEAD_YAW, HeadController
from robots.motion.output import MotionOutput
from robots.motion.request import MotionRequest
from robots.representations import (
    BehaviourOutput,
    Blackboard,
    Decision,
    Estimate,
    GameEvent,
    GameInfo,
    StateChange,
    Teammate,
)
from robots.stage_timer import StageTimer

GC_RETURN_EVERY_TICKS = 50      # 2 Hz (SPL: robots answer the GameController at 2 Hz)
MAX_PENDING_CHANGES = 1000      # state changes kept until the debug stream takes them


class SensingStage(Protocol):
    def step(self, sensor: SensorFrame, odometry_delta: tuple[float, float, float], dt: float) -> Estimate: ...
    def on_event(self, event: GameEvent) -> None: ...
    def on_teammate(self, message: TeamMessage, sim_time: float) -> None: ...


class MotionStage(Protocol):
    def step(self, request: MotionRequest, sensor: SensorFrame, body: Any, dt: float) -> MotionOutput: ...
    def placed(self) -> None: ...


class Behaviour(Protocol):
    def decide(self, board: Blackboard) -> BehaviourOutput: ...
    def on_event(self, event: GameEvent) -> None: ...


class SendPolicy(Protocol):
    """When to send the team message (robots/comm/send_policy.py): True sends it now."""
    def step(self, now: float, game: GameInfo, snapshot: SendSnapshot, urgent: bool = False) -> bool: ...


@dataclass
class RuntimeCounters:
    ticks: int = 0
    team_received: int = 0
    team_rejected: int = 0
    team_sent: int = 0
    gc_received: int = 0
    gc_rejected: int = 0
    decisions: int = 0
    last_error: str = ""


_DECISION_FIELDS = ("role", "state", "sub_state", "head_action")


class RobotRuntime:
    def __init__(self, player_number: int, team_number: int, sensing: SensingStage,
                 behaviour: Behaviour, motion: MotionStage,
                 send_policy: SendPolicy | None = None, camera_phase: int = 0,
                 teammate_timeout: float = 5.0, timer: StageTimer | None = None):
        """`camera_phase`: the tick phase of this robot's camera frames
        (robots.interface.camera_phase), on which the behaviour runs; `teammate_timeout`:
        s after which a silent teammate counts as absent; `timer`: times the stages
        (sensing_total, behaviour, motion; robots/stage_timer.py), None: not timed."""
        self.sensing = sensing
        self.behaviour = behaviour
        self.motion = motion
        self.send_policy = send_policy if send_policy is not None else TeamSendPolicy(SendPolicyParams())
        self.board = Blackboard(player_number=player_number, team_number=team_number,
                                teammate_timeout=teammate_timeout)
        self.output = BehaviourOutput()
        self.counters = RuntimeCounters()
        self.changes: list[StateChange] = []   # taken (and emptied) by the debug stream
        self.head = HeadController()
        self._odometry = (0.0, 0.0, 0.0)
        self._seq = 0
        self._fallen = False
        self.camera_phase = camera_phase
        self.timer = timer

    def step(self, sensor: SensorFrame, team_in: list[bytes], gc_packet: bytes | None
             ) -> tuple[ActuatorFrame, list[bytes], bytes | None]:
        board, counters = self.board, self.counters
        tick = sensor.tick
        board.tick, board.sim_time, board.sensor = tick, sensor.sim_time, sensor
        if gc_packet is not None:
            self._read_gc(gc_packet)
        for data in team_in:
            self._read_team(data)
        timer = self.timer
        t = timer.start() if timer is not None else 0.0
        board.estimate = estimate = self.sensing.step(sensor, self._odometry, CONTROL_DT)
        if timer is not None:
            timer.stop("sensing_total", t)
        if estimate.fallen != self._fallen:
            self._fallen = estimate.fallen
            self._event("fallen" if estimate.fallen else "got_up")
        if tick % CAMERA_EVERY_TICKS == self.camera_phase or counters.ticks == 0:
            self._decide()
        output = self.output
        team_out = []
        game = board.game
        if self.send_policy.step(board.sim_time, game, snapshot(output.intent, estimate, game, self._down()),
                                 output.intent.urgent):
            team_out.append(self._team_message(sensor))
        t = timer.start() if timer is not None else 0.0
        out = self.motion.step(output.motion, sensor, estimate.body, CONTROL_DT)
        if timer is not None:
            timer.stop("motion", t)
        self._odometry = out.odometry_delta
        board.active_motion = out.active_motion
        # copies: the head angles go in, and a stage may hand over the same lists every tick
        targets, stiffness = list(out.joint_target), list(out.joint_stiffness)
        if out.head_free:
            head = self.head.step(output.head, sensor.joint_position[HEAD_YAW:HEAD_PITCH + 1], CONTROL_DT)
            if head is not None:
                targets[HEAD_YAW], targets[HEAD_PITCH] = head
        else:   # a get-up, dive or fall owns the head; the request resumes from the measured angles
            self.head.reset()
        frame = ActuatorFrame(tick=tick, joint_target=targets, joint_stiffness=stiffness)
        gc_return = None
        if tick % GC_RETURN_EVERY_TICKS == board.player_number % GC_RETURN_EVERY_TICKS:
            gc_return = self._gc_return()
        counters.ticks += 1
        return frame, team_out, gc_return

    # ---- the behaviour ------------------------------------------------------------
    def _decide(self) -> None:
        old = self.output.decision          # Decision() before the first call
        timer = self.timer
        t = timer.start() if timer is not None else 0.0
        self.output = self.behaviour.decide(self.board)
        if timer is not None:
            timer.stop("behaviour", t)
        self.counters.decisions += 1
        if self.output.decision is not old:
            self._record_changes(old, self.output.decision)

    def _record_changes(self, old: Decision, new: Decision) -> None:
        board = self.board
        for name in _DECISION_FIELDS:
            a, b = getattr(old, name), getattr(new, name)
            if a != b:
                self.changes.append(StateChange(board.tick, board.sim_time, name, a, b))
        if len(self.changes) > MAX_PENDING_CHANGES:   # nobody takes them: keep the latest
            del self.changes[:len(self.changes) - MAX_PENDING_CHANGES]

    def take_changes(self) -> list[StateChange]:
        changes, self.changes = self.changes, []
        return changes

    def _event(self, kind: str, old: str = "", new: str = "") -> None:
        event = GameEvent(kind, self.board.tick, self.board.sim_time, old, new)
        self.sensing.on_event(event)
        self.behaviour.on_event(event)

    # ---- inputs -------------------------------------------------------------------
    def _read_gc(self, data: bytes) -> None:
        board = self.board
        try:
            packet = wire.decode_game_control_data(data)
            new = game_info_from_packet(packet, board.team_number, board.player_number)
        except ValueError as exc:  # wire.PacketError or not our game: keep the last state
            self.counters.gc_rejected += 1
            self.counters.last_error = str(exc)
            return
        old, board.game = board.game, new
        self.counters.gc_received += 1
        if old.state != new.state:
            self._event("state", old.state.name, new.state.name)
        if old.penalized != new.penalized:
            self._event("penalized" if new.penalized else "unpenalized", old.penalty.name, new.penalty.name)
            # taken off to the touch line or put back on the field, standing (the referee's
            # hands in the tick of this packet): the motion stops whatever it played
            if (new.penalty if new.penalized else old.penalty) not in IN_PLACE_PENALTIES:
                self.motion.placed()
        if old.first_half != new.first_half:
            self._event("half", "first" if old.first_half else "second", "first" if new.first_half else "second")
        if old.set_play != new.set_play:
            self._event("set_play", old.set_play.name, new.set_play.name)

    def _read_team(self, data: bytes) -> None:
        board = self.board
        try:
            msg = team_message.decode(data)
        except TeamMessageError as exc:
            self.counters.team_rejected += 1
            self.counters.last_error = str(exc)
            return
        if msg.team_number != board.team_number or msg.player_number == board.player_number:
            self.counters.team_rejected += 1
            return
        board.teammates[msg.player_number] = Teammate(msg, board.sim_time)
        self.counters.team_received += 1
        self.sensing.on_teammate(msg, board.sim_time)

    # ---- outputs ------------------------------------------------------------------
    def _down(self) -> bool:
        """The team message's `fallen` (the SPL message's: the robot cannot play): fallen, or
        a get-up still running. The torso is upright again (body_state's 30 deg) early in
        a get-up, when the back get-up sits up, 2 s into its 9-10 s; a teammate lying
        beside it that waits for it (behaviours/team/field_player.lower_mate_lying_near)
        started then and knocked it (a 5v5 check match on 9636584, r005, docs/motion.md)."""
        return self.board.estimate.fallen or self.board.active_motion.startswith("getup")

    def _team_message(self, sensor: SensorFrame) -> bytes:
        est, game, intent = self.board.estimate, self.board.game, self.output.intent
        pose = est.pose.pose_team if est.pose.pose_team is not None else (0.0, 0.0, 0.0)
        ball = est.ball
        ball_team = ball.team if ball.team is not None else (0.0, 0.0)
        distance = min(99.0, math.hypot(*ball.rel)) if ball.rel is not None else 0.0
        msg = TeamMessage(
            player_number=self.board.player_number, team_number=self.board.team_number,
            pose_team=_clamp_pose(pose), pose_std=tuple(min(99.0, s) for s in est.pose.std),
            ball_team=tuple(max(-99.0, min(99.0, v)) for v in ball_team),
            ball_velocity_team=tuple(max(-49.0, min(49.0, v)) for v in ball.velocity_team),
            ball_age=max(0.0, min(ball.age, 1.0e6)), ball_valid=ball.team is not None,
            fallen=self._down(), penalized=game.penalized, role=intent.role,
            intention=intent.intention, distance_to_ball=distance,
            time_to_ball=max(0.0, min(intent.time_to_ball, 1.0e6)),
            sim_time=sensor.sim_time, seq=self._seq, extra=bytes(intent.extra))   # bytes or a lazy extra
        self._seq = (self._seq + 1) & 0xFFFF
        self.counters.team_sent += 1
        return team_message.encode(msg)

    def _gc_return(self) -> bytes:
        est = self.board.estimate
        pose = est.pose.pose_team or (0.0, 0.0, 0.0)
        ball = est.ball.rel or (0.0, 0.0)
        return wire.encode_return_data(wire.GameControlReturnData(
            player_num=self.board.player_number, team_num=self.board.team_number,
            fallen=est.fallen, pose=(pose[0] * 1000.0, pose[1] * 1000.0, pose[2]),
            ball_age=-1.0 if est.ball.rel is None else min(est.ball.age, 1.0e6),
            ball=(ball[0] * 1000.0, ball[1] * 1000.0)))


def _clamp_pose(pose: tuple[float, float, float]) -> tuple[float, float, float]:
    theta = math.atan2(math.sin(pose[2]), math.cos(pose[2]))
    return (max(-99.0, min(99.0, pose[0])), max(-99.0, min(99.0, pose[1])), theta)
