"""What the world shows the referee each tick, and what the referee decides.

msgspec Structs, msgpack on zenoh (`spl/<match-id>/referee/view` world -> gc,
`spl/<match-id>/referee/decision` gc -> world). Defined here because gamecontroller/ may
not import match/. All positions are in the world frame (origin at the centre spot, x
towards the goal the home team (team 0) attacks in the first half, y left), SI units.
Robots are named by `key` = "<team>/<number>" (team 0 home, 1 away; number = jersey),
the same string as match.world.ids.RobotId.key.
"""
from __future__ import annotations

import functools

import msgspec


@functools.lru_cache(maxsize=256)   # the referee asks for the same few keys every tick
def robot_key(team: int, number: int) -> str:
    return f"{team}/{number}"


def parse_robot_key(key: str) -> tuple[int, int]:
    """(team, number) of a key "<team>/<number>"; ValueError naming the allowed form."""
    return _parse_robot_key(key) if isinstance(key, str) else _parse_robot_key_uncached(key)


@functools.lru_cache(maxsize=256)   # the referee parses the same few keys every tick
def _parse_robot_key(key: str) -> tuple[int, int]:
    return _parse_robot_key_uncached(key)


def _parse_robot_key_uncached(key) -> tuple[int, int]:
    try:
        team_text, number_text = key.split("/")
        team, number = int(team_text), int(number_text)
    except (ValueError, AttributeError):
        raise ValueError(f"robot {key!r}: not a robot key; allowed: '<team>/<number>', "
                         "team 0 or 1, number 1..20") from None
    if team not in (0, 1) or not 1 <= number <= 20:
        raise ValueError(f"robot {key!r}: out of range; allowed: team 0 or 1, number 1..20")
    return team, number


class RobotView(msgspec.Struct, frozen=True):
    team: int                                  # 0 home, 1 away
    number: int                                # jersey 1..20
    pose_field: tuple[float, float, float]     # x, y (m), theta (rad), world frame
    velocity_field: tuple[float, float] = (0.0, 0.0)  # m/s of the torso, world frame
    fallen: bool = False
    alive: bool = True                         # False: the robot process is dead / silent
    head_yaw: float | None = None              # rad; head motion counts as activity
                                               # (None: unknown, inactivity is not judged)

    @property
    def key(self) -> str:
        return robot_key(self.team, self.number)


class TeamWifi(msgspec.Struct, frozen=True):
    """Cumulative counters of the WiFi emulator for one team since the match started."""
    team: int
    messages_sent: int = 0      # team messages the team put on the air
    oversize_messages: int = 0  # of those, messages longer than the rules allow


class RefereeView(msgspec.Struct, frozen=True):
    tick: int
    sim_time: float
    ball_position: tuple[float, float, float]
    ball_velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)
    robots: list[RobotView] = []
    contacts: list[tuple[str, str]] = []       # robot-robot contact pairs this tick (keys)
    ball_contacts: list[str] = []              # robots touching the ball this tick (keys)
    wifi: list[TeamWifi] = []
    gc_returns: list[bytes] = []               # GameControlReturnData forwarded by the world


class PenaltyNotice(msgspec.Struct, frozen=True):
    robot: str          # key
    penalty: int        # gamecontroller.wire.Penalty value (NONE: unpenalized)
    seconds: float      # penalty time given (0 for an unpenalize)
    reason: str


class Placement(msgspec.Struct, frozen=True):
    """A referee's hands: move the ball (robot == "") or a robot to a pose."""
    robot: str                                  # "" for the ball
    pose_field: tuple[float, float, float]      # x, y, theta (theta ignored for the ball)
    reason: str


class Event(msgspec.Struct, frozen=True):
    kind: str           # "goal", "penalty", "unpenalize", "set_play", "state", ...
    reason: str
    sim_time: float
    data: dict[str, str | int | float | bool] = {}


class RefereeDecision(msgspec.Struct, frozen=True):
    tick: int
    packet: bytes | None = None     # RoboCupGameControlData to forward now (2 Hz + changes)
    penalties: list[PenaltyNotice] = []
    placements: list[Placement] = []
    events: list[Event] = []
    state: str = ""                 # INITIAL STANDBY READY SET PLAYING FINISHED TIMEOUT
    phase: str = ""                 # FIRST_HALF SECOND_HALF PENALTY_SHOOTOUT
    score: tuple[int, int] = (0, 0)  # home, away
    game_over: bool = False         # the whole game is over (after any shoot-out)


VIEW_ENCODER = msgspec.msgpack.Encoder()
VIEW_DECODER = msgspec.msgpack.Decoder(RefereeView)
DECISION_DECODER = msgspec.msgpack.Decoder(RefereeDecision)
