"""RobotRuntime: the per-tick pipeline of one robot (DESIGN.md, The robot pipeline).

It knows nothing of processes, zenoh or which behaviour runs: the process entry point
(match/robot_process.py) hands it its stages and feeds it one tick at a time:

    step(sensor, team_in, gc_packet) -> (ActuatorFrame, team_out, gc_return)

1. the GameController packet (if one came) -> GameInfo;
2. team messages received -> the latest state of each teammate;
3. sensing: SensorFrame (+ odometry) -> Estimate (body state, pose, ball);
4. on camera frames: behaviour(Blackboard) -> ActionCommand;
5. a team message out when the send policy and the budget allow;
6. motion (every tick): MotionRequest -> joint targets and stiffnesses;
7. GameControlReturnData at 2 Hz.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

import msgspec

from gamecontroller import wire
from robots.action_command import ActionCommand
from robots.comm import team_message
from robots.comm.team_message import TeamMessage, TeamMessageError
from robots.game_info import GameInfo, game_info_from_packet
from robots.interface import CAMERA_EVERY_TICKS, CONTROL_DT, ActuatorFrame, SensorFrame
from robots.motion.request import MotionRequest
from robots.nao.joints import JOINT_INDEX

GC_RETURN_EVERY_TICKS = 50      # 2 Hz (SPL: robots answer the GameController at 2 Hz)
_HEAD_YAW = JOINT_INDEX["HeadYaw"]
_HEAD_PITCH = JOINT_INDEX["HeadPitch"]


class Estimate(msgspec.Struct, frozen=True):
    """What sensing knows this tick. Team frame: own goal at negative x. A frozen Struct,
    not a frozen dataclass: made every tick, and built 20 times faster (no object.__setattr__
    per field)."""
    body: Any = None                                   # robots.sensing.body_state.BodyState
    fallen: bool = False
    pose_team: tuple[float, float, float] | None = None
    pose_std: tuple[float, float, float] = (10.0, 10.0, 3.14159)
    ball_team: tuple[float, float] | None = None
    ball_rel: tuple[float, float] | None = None        # robot frame
    ball_velocity_team: tuple[float, float] = (0.0, 0.0)
    ball_age: float = 1.0e6                            # s since seen
    team_ball_team: tuple[float, float] | None = None  # fused from teammates and self
    balls_visible_to_team: int = 0                     # robots (self included) seeing it now


class MotionOutput(msgspec.Struct, frozen=True):   # every tick: a Struct, as Estimate
    joint_target: list[float]
    joint_stiffness: list[float]
    odometry_delta: tuple[float, float, float] = (0.0, 0.0, 0.0)  # robot frame since last step
    active_motion: str = "stand"


class SensingStage(Protocol):
    def step(self, sensor: SensorFrame, odometry_delta: tuple[float, float, float], dt: float) -> Estimate: ...


class MotionStage(Protocol):
    def step(self, request: MotionRequest, sensor: SensorFrame, body: Any, dt: float) -> MotionOutput: ...


@dataclass
class Teammate:
    message: TeamMessage
    received_tick: int


@dataclass
class Blackboard:
    """Everything a behaviour may read; rebuilt in place each tick."""
    player_number: int
    team_number: int
    tick: int = 0
    sim_time: float = 0.0
    sensor: SensorFrame | None = None
    game: GameInfo = field(default_factory=GameInfo)
    estimate: Estimate = field(default_factory=Estimate)
    teammates: dict[int, Teammate] = field(default_factory=dict)
    active_motion: str = "stand"


@dataclass(frozen=True)
class TeamSendPolicy:
    """Send every `interval_ticks`, player `phase_ticks` into the interval, while the
    GameController says budget is left."""
    interval_ticks: int = 100
    phase_ticks: int = 0

    def due(self, tick: int, game: GameInfo) -> bool:
        if game.message_budget is not None and game.have_packet and game.message_budget <= 0:
            return False
        return (tick - self.phase_ticks) % self.interval_ticks == 0


@dataclass
class RuntimeCounters:
    ticks: int = 0
    team_received: int = 0
    team_rejected: int = 0
    team_sent: int = 0
    gc_received: int = 0
    gc_rejected: int = 0
    last_error: str = ""


class RobotRuntime:
    def __init__(self, player_number: int, team_number: int, sensing: SensingStage,
                 behaviour: Callable[[Blackboard], ActionCommand], motion: MotionStage,
                 send_policy: TeamSendPolicy = TeamSendPolicy(),
                 on_teammate: Callable[[TeamMessage, float], None] | None = None,
                 on_game: Callable[[GameInfo, GameInfo], None] | None = None,
                 camera_phase: int = 0):
        """`on_teammate(message, sim_time)` sees every teammate's message as it arrives
        (the team ball); `on_game(old, new)` every change of the GameController's view
        (penalty returns, half time) — both for the sensing stage's side information.
        `camera_phase`: the tick phase of this robot's camera frames
        (robots.interface.camera_phase), on which the behaviour runs."""
        self.sensing = sensing
        self.on_teammate = on_teammate
        self.on_game = on_game
        self.behaviour = behaviour
        self.motion = motion
        self.send_policy = send_policy
        self.board = Blackboard(player_number=player_number, team_number=team_number)
        self.action = ActionCommand()
        self.counters = RuntimeCounters()
        self._odometry = (0.0, 0.0, 0.0)
        self._seq = 0
        self.camera_phase = camera_phase

    def step(self, sensor: SensorFrame, team_in: list[bytes], gc_packet: bytes | None
             ) -> tuple[ActuatorFrame, list[bytes], bytes | None]:
        board, counters = self.board, self.counters
        tick = sensor.tick
        board.tick, board.sim_time, board.sensor = tick, sensor.sim_time, sensor
        if gc_packet is not None:
            self._read_gc(gc_packet)
        for data in team_in:
            self._read_team(data, tick)
        board.estimate = estimate = self.sensing.step(sensor, self._odometry, CONTROL_DT)
        if tick % CAMERA_EVERY_TICKS == self.camera_phase or counters.ticks == 0:
            self.action = self.behaviour(board)
        action = self.action
        team_out = []
        if self.send_policy.due(tick, board.game):
            team_out.append(self._team_message(sensor))
        out = self.motion.step(action.motion, sensor, estimate.body, CONTROL_DT)
        self._odometry = out.odometry_delta
        board.active_motion = out.active_motion
        # copies: the head angles go in, and a stage may hand over the same lists every tick
        targets, stiffness = list(out.joint_target), list(out.joint_stiffness)
        head = action.head
        if head is not None:
            targets[_HEAD_YAW], targets[_HEAD_PITCH] = head
        frame = ActuatorFrame(tick=tick, joint_target=targets, joint_stiffness=stiffness)
        gc_return = None
        if tick % GC_RETURN_EVERY_TICKS == board.player_number % GC_RETURN_EVERY_TICKS:
            gc_return = self._gc_return()
        counters.ticks += 1
        return frame, team_out, gc_return

    def _read_gc(self, data: bytes) -> None:
        try:
            packet = wire.decode_game_control_data(data)
            old = self.board.game
            self.board.game = game_info_from_packet(packet, self.board.team_number, self.board.player_number)
            self.counters.gc_received += 1
            if self.on_game is not None and _changed(old, self.board.game):
                self.on_game(old, self.board.game)
        except ValueError as exc:  # wire.PacketError or not our game: keep the last state
            self.counters.gc_rejected += 1
            self.counters.last_error = str(exc)

    def _read_team(self, data: bytes, tick: int) -> None:
        try:
            msg = team_message.decode(data)
        except TeamMessageError as exc:
            self.counters.team_rejected += 1
            self.counters.last_error = str(exc)
            return
        if msg.team_number != self.board.team_number or msg.player_number == self.board.player_number:
            self.counters.team_rejected += 1
            return
        self.board.teammates[msg.player_number] = Teammate(msg, tick)
        self.counters.team_received += 1
        if self.on_teammate is not None:
            self.on_teammate(msg, self.board.sim_time)

    def _team_message(self, sensor: SensorFrame) -> bytes:
        est, game = self.board.estimate, self.board.game
        pose = est.pose_team if est.pose_team is not None else (0.0, 0.0, 0.0)
        ball = est.ball_team if est.ball_team is not None else (0.0, 0.0)
        distance = 0.0
        if est.ball_rel is not None:
            distance = min(99.0, (est.ball_rel[0] ** 2 + est.ball_rel[1] ** 2) ** 0.5)
        msg = TeamMessage(
            player_number=self.board.player_number, team_number=self.board.team_number,
            pose_team=_clamp_pose(pose), pose_std=tuple(min(99.0, s) for s in est.pose_std),
            ball_team=tuple(max(-99.0, min(99.0, v)) for v in ball),
            ball_velocity_team=tuple(max(-49.0, min(49.0, v)) for v in est.ball_velocity_team),
            ball_age=max(0.0, min(est.ball_age, 1.0e6)), ball_valid=est.ball_team is not None,
            fallen=est.fallen, penalized=game.penalized, role=self.action.role,
            intention=self.action.intention, distance_to_ball=distance,
            time_to_ball=max(0.0, min(self.action.time_to_ball, 1.0e6)),
            sim_time=sensor.sim_time, seq=self._seq)
        self._seq = (self._seq + 1) & 0xFFFF
        self.counters.team_sent += 1
        return team_message.encode(msg)

    def _gc_return(self) -> bytes:
        est = self.board.estimate
        pose = est.pose_team or (0.0, 0.0, 0.0)
        ball = est.ball_rel or (0.0, 0.0)
        return wire.encode_return_data(wire.GameControlReturnData(
            player_num=self.board.player_number, team_num=self.board.team_number,
            fallen=est.fallen, pose=(pose[0] * 1000.0, pose[1] * 1000.0, pose[2]),
            ball_age=-1.0 if est.ball_rel is None else min(est.ball_age, 1.0e6),
            ball=(ball[0] * 1000.0, ball[1] * 1000.0)))


def _changed(old: GameInfo, new: GameInfo) -> bool:
    return (old.state, old.penalized, old.first_half, old.set_play) != \
        (new.state, new.penalized, new.first_half, new.set_play)


def _clamp_pose(pose: tuple[float, float, float]) -> tuple[float, float, float]:
    theta = math.atan2(math.sin(pose[2]), math.cos(pose[2]))
    return (max(-99.0, min(99.0, pose[0])), max(-99.0, min(99.0, pose[1])), theta)
