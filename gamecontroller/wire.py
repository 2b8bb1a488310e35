"""The official SPL GameController packets, byte for byte.

RoboCupGameControlData (header "RGme", version 18) and RoboCupGameControlReturnData
(header "RGrt", version 4), little-endian, no padding, as the official GameController3
sends and reads them. Layout learned from the public header
`game_controller_msgs/headers/RoboCupGameControlData.h` and its Rust writer/reader
(`game_controller_msgs/src/control_message.rs`, `status_message.rs`) of
RoboCup-SPL/GameController3:

  RobotInfo   (2 B)   u8 penalty, u8 secsTillUnpenalised
  TeamInfo    (50 B)  u8 teamNumber, fieldPlayerColour, goalkeeperColour, goalkeeper,
                      score, penaltyShot; u16 singleShots, messageBudget;
                      RobotInfo players[20]
  GameControlData (118 B)  char header[4]; u8 version, packetNumber, playersPerTeam,
                      competitionPhase, competitionType, gamePhase, state, setPlay,
                      firstHalf, kickingTeam; i16 secsRemaining, secondaryTime;
                      TeamInfo teams[2]
  ReturnData  (32 B)  char header[4]; u8 version, playerNum, teamNum, fallen;
                      f32 pose[3] (mm, mm, rad); f32 ballAge (s); f32 ball[2] (mm)

Decoders never crash on bad bytes: they raise PacketError (a ValueError) naming the
field, the value and what is allowed; a RejectCounter tallies the reasons.
"""
from __future__ import annotations

import math
import struct
from collections import Counter
from dataclasses import dataclass, field
from enum import IntEnum

GAMECONTROLLER_DATA_PORT = 3838
GAMECONTROLLER_RETURN_PORT = 3939

GAMECONTROLLER_STRUCT_HEADER = b"RGme"
GAMECONTROLLER_MONITOR_HEADER = b"RGTD"   # same layout, sent to monitor applications
GAMECONTROLLER_STRUCT_VERSION = 18
GAMECONTROLLER_RETURN_STRUCT_HEADER = b"RGrt"
GAMECONTROLLER_RETURN_STRUCT_VERSION = 4

MAX_NUM_PLAYERS = 20
KICKING_TEAM_NONE = 255


class TeamColour(IntEnum):
    BLUE = 0    # blue, cyan
    RED = 1     # red, magenta, pink
    YELLOW = 2
    BLACK = 3   # black, dark grey
    WHITE = 4
    GREEN = 5
    ORANGE = 6
    PURPLE = 7  # purple, violet
    BROWN = 8
    GRAY = 9    # lighter grey


class CompetitionPhase(IntEnum):
    ROUNDROBIN = 0
    PLAYOFF = 1


class CompetitionType(IntEnum):
    NORMAL = 0
    MOST_PASSES = 1


class GamePhase(IntEnum):
    NORMAL = 0
    PENALTYSHOOT = 1
    OVERTIME = 2
    TIMEOUT = 3


class GameState(IntEnum):
    INITIAL = 0
    READY = 1
    SET = 2
    PLAYING = 3
    FINISHED = 4
    STANDBY = 5


class SetPlay(IntEnum):
    NONE = 0
    GOAL_KICK = 1
    PUSHING_FREE_KICK = 2
    CORNER_KICK = 3
    KICK_IN = 4
    PENALTY_KICK = 5


class Penalty(IntEnum):
    NONE = 0
    ILLEGAL_BALL_CONTACT = 1     # ball holding / playing with hands
    PLAYER_PUSHING = 2
    ILLEGAL_MOTION_IN_SET = 3
    INACTIVE_PLAYER = 4          # fallen, inactive
    ILLEGAL_POSITION = 5
    LEAVING_THE_FIELD = 6
    REQUEST_FOR_PICKUP = 7
    LOCAL_GAME_STUCK = 8
    ILLEGAL_POSITION_IN_SET = 9
    PLAYER_STANCE = 10
    ILLEGAL_MOTION_IN_STANDBY = 11
    SUBSTITUTE = 14
    MANUAL = 15


# the penalties a robot serves where it stands (rulebook "Forbidden Motion"); every other
# takes it off the field and back on (the referee's hands, gamecontroller/referee.py; the
# robot's motion hears of it, robots/runtime.py)
IN_PLACE_PENALTIES = (Penalty.ILLEGAL_MOTION_IN_SET, Penalty.ILLEGAL_MOTION_IN_STANDBY)


# struct formats ('<': little-endian, standard sizes, no padding, as the C structs pack)
_CONTROL_HEAD = struct.Struct("<4s10B2h")          # 18 bytes
_TEAM = struct.Struct("<6B2H" + "B" * (2 * MAX_NUM_PLAYERS))  # 50 bytes
_RETURN = struct.Struct("<4s4B3ff2f")               # 32 bytes

ROBOT_INFO_SIZE = 2
TEAM_INFO_SIZE = _TEAM.size
GAMECONTROLLER_STRUCT_SIZE = _CONTROL_HEAD.size + 2 * _TEAM.size
GAMECONTROLLER_RETURN_STRUCT_SIZE = _RETURN.size
assert TEAM_INFO_SIZE == 50 and GAMECONTROLLER_STRUCT_SIZE == 118
assert GAMECONTROLLER_RETURN_STRUCT_SIZE == 32


class PacketError(ValueError):
    """A packet that is not a valid official packet: names the field, value and allowed."""

    def __init__(self, field_name: str, value: object, allowed: str) -> None:
        super().__init__(f"packet field {field_name}={value!r}: not allowed; allowed: {allowed}")
        self.field = field_name
        self.value = value
        self.allowed = allowed


@dataclass
class RejectCounter:
    """Counts rejected packets by the field that made them invalid."""

    by_field: Counter = field(default_factory=Counter)
    accepted: int = 0

    def record(self, error: PacketError) -> None:
        self.by_field[error.field] += 1

    @property
    def rejected(self) -> int:
        return sum(self.by_field.values())


@dataclass(frozen=True)
class RobotInfo:
    penalty: Penalty = Penalty.NONE
    secs_till_unpenalised: int = 0


@dataclass(frozen=True)
class TeamInfo:
    team_number: int = 0
    field_player_colour: TeamColour = TeamColour.BLUE
    goalkeeper_colour: TeamColour = TeamColour.BLUE
    goalkeeper: int = 1             # jersey number 1..20, 0: none
    score: int = 0
    penalty_shot: int = 0           # shot counter in a shoot-out, else fallback-mode flag
    single_shots: int = 0           # bit i: penalty shot i scored
    message_budget: int = 0         # team messages left for the rest of the game
    players: tuple[RobotInfo, ...] = tuple(RobotInfo() for _ in range(MAX_NUM_PLAYERS))


@dataclass(frozen=True)
class GameControlData:
    packet_number: int = 0
    players_per_team: int = 7
    competition_phase: CompetitionPhase = CompetitionPhase.ROUNDROBIN
    competition_type: CompetitionType = CompetitionType.NORMAL
    game_phase: GamePhase = GamePhase.NORMAL
    state: GameState = GameState.INITIAL
    set_play: SetPlay = SetPlay.NONE
    first_half: bool = True
    kicking_team: int = KICKING_TEAM_NONE   # team number, or KICKING_TEAM_NONE
    secs_remaining: int = 0
    secondary_time: int = 0
    teams: tuple[TeamInfo, TeamInfo] = (TeamInfo(), TeamInfo())

    def team(self, team_number: int) -> TeamInfo | None:
        """The TeamInfo of `team_number` (teams[0] is the team defending the left goal)."""
        for info in self.teams:
            if info.team_number == team_number:
                return info
        return None


@dataclass(frozen=True)
class GameControlReturnData:
    player_num: int = 1
    team_num: int = 0
    fallen: bool = False
    pose: tuple[float, float, float] = (0.0, 0.0, 0.0)   # mm, mm, rad, field frame of the team
    ball_age: float = -1.0                                 # s since seen, -1: never
    ball: tuple[float, float] = (0.0, 0.0)                 # mm, robot-relative


# ---------------------------------------------------------------- checks shared by both ways

def _enum(cls: type[IntEnum], name: str, value: int) -> IntEnum:
    try:
        return cls(value)
    except ValueError:
        allowed = ", ".join(f"{m.value} ({m.name})" for m in cls)
        raise PacketError(name, value, allowed) from None


def _in_range(name: str, value: int, low: int, high: int) -> int:
    if not isinstance(value, int) or not low <= value <= high:
        raise PacketError(name, value, f"integer {low}..{high}")
    return int(value)


def _check_length(data: bytes, expected: int) -> None:
    if len(data) != expected:
        raise PacketError("length", len(data), f"exactly {expected} bytes")


# ---------------------------------------------------------------- GameControlData

def encode_game_control_data(packet: GameControlData, *, to_monitor: bool = False) -> bytes:
    """The 118-byte official packet. Out-of-range values raise PacketError."""
    head = _CONTROL_HEAD.pack(
        GAMECONTROLLER_MONITOR_HEADER if to_monitor else GAMECONTROLLER_STRUCT_HEADER,
        GAMECONTROLLER_STRUCT_VERSION,
        _in_range("packetNumber", packet.packet_number, 0, 255),
        _in_range("playersPerTeam", packet.players_per_team, 0, MAX_NUM_PLAYERS),
        _enum(CompetitionPhase, "competitionPhase", packet.competition_phase),
        _enum(CompetitionType, "competitionType", packet.competition_type),
        _enum(GamePhase, "gamePhase", packet.game_phase),
        _enum(GameState, "state", packet.state),
        _enum(SetPlay, "setPlay", packet.set_play),
        1 if packet.first_half else 0,
        _in_range("kickingTeam", packet.kicking_team, 0, 255),
        _in_range("secsRemaining", packet.secs_remaining, -32768, 32767),
        _in_range("secondaryTime", packet.secondary_time, -32768, 32767),
    )
    if len(packet.teams) != 2:
        raise PacketError("teams", len(packet.teams), "exactly 2 TeamInfo")
    return head + b"".join(_encode_team(t, i) for i, t in enumerate(packet.teams))


def _encode_team(team: TeamInfo, index: int) -> bytes:
    p = f"teams[{index}]."
    if len(team.players) != MAX_NUM_PLAYERS:
        raise PacketError(p + "players", len(team.players), f"exactly {MAX_NUM_PLAYERS} RobotInfo")
    robots: list[int] = []
    for n, robot in enumerate(team.players):
        robots.append(_enum(Penalty, f"{p}players[{n}].penalty", robot.penalty))
        robots.append(_in_range(f"{p}players[{n}].secsTillUnpenalised",
                                robot.secs_till_unpenalised, 0, 255))
    return _TEAM.pack(
        _in_range(p + "teamNumber", team.team_number, 0, 255),
        _enum(TeamColour, p + "fieldPlayerColour", team.field_player_colour),
        _enum(TeamColour, p + "goalkeeperColour", team.goalkeeper_colour),
        _in_range(p + "goalkeeper", team.goalkeeper, 0, MAX_NUM_PLAYERS),
        _in_range(p + "score", team.score, 0, 255),
        _in_range(p + "penaltyShot", team.penalty_shot, 0, 255),
        _in_range(p + "singleShots", team.single_shots, 0, 0xFFFF),
        _in_range(p + "messageBudget", team.message_budget, 0, 0xFFFF),
        *robots,
    )


def decode_game_control_data(data: bytes, *, accept_monitor: bool = False) -> GameControlData:
    """Parse an official packet; PacketError names what is wrong (never another exception)."""
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise PacketError("type", type(data).__name__, "bytes")
    data = bytes(data)
    _check_length(data, GAMECONTROLLER_STRUCT_SIZE)
    (header, version, packet_number, players_per_team, competition_phase, competition_type,
     game_phase, state, set_play, first_half, kicking_team, secs_remaining,
     secondary_time) = _CONTROL_HEAD.unpack_from(data, 0)
    headers = (GAMECONTROLLER_STRUCT_HEADER, GAMECONTROLLER_MONITOR_HEADER) if accept_monitor \
        else (GAMECONTROLLER_STRUCT_HEADER,)
    if header not in headers:
        raise PacketError("header", header, " or ".join(repr(h) for h in headers))
    if version != GAMECONTROLLER_STRUCT_VERSION:
        raise PacketError("version", version, str(GAMECONTROLLER_STRUCT_VERSION))
    _in_range("playersPerTeam", players_per_team, 0, MAX_NUM_PLAYERS)
    if first_half not in (0, 1):
        raise PacketError("firstHalf", first_half, "0 or 1")
    teams = tuple(_decode_team(data, _CONTROL_HEAD.size + i * _TEAM.size, i) for i in range(2))
    if kicking_team != KICKING_TEAM_NONE and kicking_team not in (t.team_number for t in teams):
        raise PacketError("kickingTeam", kicking_team,
                          f"{KICKING_TEAM_NONE} (none) or a team number in the packet "
                          f"({teams[0].team_number}, {teams[1].team_number})")
    return GameControlData(
        packet_number=packet_number,
        players_per_team=players_per_team,
        competition_phase=_enum(CompetitionPhase, "competitionPhase", competition_phase),
        competition_type=_enum(CompetitionType, "competitionType", competition_type),
        game_phase=_enum(GamePhase, "gamePhase", game_phase),
        state=_enum(GameState, "state", state),
        set_play=_enum(SetPlay, "setPlay", set_play),
        first_half=first_half == 1,
        kicking_team=kicking_team,
        secs_remaining=secs_remaining,
        secondary_time=secondary_time,
        teams=teams,  # type: ignore[arg-type]
    )


def _decode_team(data: bytes, offset: int, index: int) -> TeamInfo:
    p = f"teams[{index}]."
    values = _TEAM.unpack_from(data, offset)
    (number, fp_colour, gk_colour, goalkeeper, score, penalty_shot, single_shots,
     message_budget) = values[:8]
    robots = values[8:]
    players = tuple(
        RobotInfo(penalty=_enum(Penalty, f"{p}players[{n}].penalty", robots[2 * n]),
                  secs_till_unpenalised=robots[2 * n + 1])
        for n in range(MAX_NUM_PLAYERS))
    return TeamInfo(
        team_number=number,
        field_player_colour=_enum(TeamColour, p + "fieldPlayerColour", fp_colour),
        goalkeeper_colour=_enum(TeamColour, p + "goalkeeperColour", gk_colour),
        goalkeeper=_in_range(p + "goalkeeper", goalkeeper, 0, MAX_NUM_PLAYERS),
        score=score,
        penalty_shot=penalty_shot,
        single_shots=single_shots,
        message_budget=message_budget,
        players=players,
    )


# ---------------------------------------------------------------- GameControlReturnData

def encode_return_data(packet: GameControlReturnData) -> bytes:
    """The 32-byte official return packet. Out-of-range values raise PacketError."""
    floats = (*packet.pose, packet.ball_age, *packet.ball)
    if len(packet.pose) != 3 or len(packet.ball) != 2:
        raise PacketError("pose/ball", (len(packet.pose), len(packet.ball)), "3 and 2 components")
    for name, value in zip(("pose[0]", "pose[1]", "pose[2]", "ballAge", "ball[0]", "ball[1]"),
                           floats):
        if not isinstance(value, (int, float)) or math.isnan(value):
            raise PacketError(name, value, "a number (not NaN)")
    try:
        return _RETURN.pack(
            GAMECONTROLLER_RETURN_STRUCT_HEADER, GAMECONTROLLER_RETURN_STRUCT_VERSION,
            _in_range("playerNum", packet.player_num, 1, MAX_NUM_PLAYERS),
            _in_range("teamNum", packet.team_num, 0, 255),
            1 if packet.fallen else 0,
            *floats)
    except OverflowError as exc:  # a float beyond f32 range
        raise PacketError("pose/ballAge/ball", floats, f"within f32 range ({exc})") from None


def decode_return_data(data: bytes) -> GameControlReturnData:
    """Parse a robot's return packet; PacketError names what is wrong."""
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise PacketError("type", type(data).__name__, "bytes")
    data = bytes(data)
    _check_length(data, GAMECONTROLLER_RETURN_STRUCT_SIZE)
    header, version, player_num, team_num, fallen, x, y, theta, ball_age, bx, by = \
        _RETURN.unpack(data)
    if header != GAMECONTROLLER_RETURN_STRUCT_HEADER:
        raise PacketError("header", header, repr(GAMECONTROLLER_RETURN_STRUCT_HEADER))
    if version != GAMECONTROLLER_RETURN_STRUCT_VERSION:
        raise PacketError("version", version, str(GAMECONTROLLER_RETURN_STRUCT_VERSION))
    _in_range("playerNum", player_num, 1, MAX_NUM_PLAYERS)
    if fallen not in (0, 1):
        raise PacketError("fallen", fallen, "0 or 1")
    for name, value in (("pose", (x, y, theta)), ("ballAge", (ball_age,)), ("ball", (bx, by))):
        if any(math.isnan(v) for v in value):
            raise PacketError(name, value, "numbers (not NaN)")
    return GameControlReturnData(player_num=player_num, team_num=team_num, fallen=fallen == 1,
                                 pose=(x, y, theta), ball_age=ball_age, ball=(bx, by))


def decode_counted(decoder, data: bytes, counter: RejectCounter, **kwargs):
    """`decoder(data)` or None when rejected; the reason is counted in `counter`."""
    try:
        packet = decoder(data, **kwargs)
    except PacketError as error:
        counter.record(error)
        return None
    counter.accepted += 1
    return packet
