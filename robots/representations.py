"""Robot representations: what sensing, the GameController and teammates tell a behaviour,
and what a behaviour answers. Plain typed data in one place, imported by sensing (which
fills the estimate), the runtime (which keeps the blackboard) and behaviours (which read
it), so no producer imports its consumer.

Frames are in the names: `*_rel` robot frame (x forward, y left, origin between the
feet), `*_team` team frame (own goal at negative x, whatever the half). SI units.

Every Struct here is frozen and made often (the estimate every tick, a behaviour's output
on every camera frame): msgspec Structs, which build far faster than frozen dataclasses.
"""
from __future__ import annotations

import math
from typing import Any

import msgspec

from gamecontroller.wire import GameState, Penalty, SetPlay
from robots.comm.team_message import TeamMessage
from robots.motion.request import MotionRequest

# ---------------------------------------------------------------------------- sensing


class BallModel(msgspec.Struct, frozen=True):
    """The robot's own ball (ball filter), in both frames."""
    valid: bool = False                                  # a confirmed track exists
    seen: bool = False                                   # an observation was accepted this camera frame
    rel: tuple[float, float] | None = None               # m, robot frame
    team: tuple[float, float] | None = None              # m, team frame (through the pose estimate)
    velocity_rel: tuple[float, float] = (0.0, 0.0)       # m/s, robot frame (ground velocity)
    velocity_team: tuple[float, float] = (0.0, 0.0)      # m/s, team frame
    moving: bool = False                                 # the ball filter's moving-ball mode
    age: float = 1.0e6                                   # s since last seen
    uncertainty: float = 10.0                            # m, 1-sigma along the worst axis


class PoseModel(msgspec.Struct, frozen=True):
    """Localisation's answer: the pose in the team frame and its 1-sigma."""
    pose_team: tuple[float, float, float] | None = None  # x m, y m, theta rad
    std: tuple[float, float, float] = (10.0, 10.0, math.pi)
    is_lost: bool = True


OBSTACLE_SIDES = ("team", "opponent", "unknown")


class RobotObstacle(msgspec.Struct, frozen=True):
    """One track of the robot filter."""
    rel: tuple[float, float]                             # m, robot frame
    side: str = "unknown"                                # OBSTACLE_SIDES
    age: float = 0.0                                     # s since last seen
    uncertainty: float = 0.5                             # m
    fallen: bool = False                                 # lying on the carpet (seen within 2 m)


class TeamBallModel(msgspec.Struct, frozen=True):
    """The ball fused from the robot's own and its teammates' reports."""
    team: tuple[float, float] | None = None              # m, team frame
    std: float = 10.0                                    # m
    balls_visible_to_team: int = 0                       # robots (self included) that see it now
    contributors: tuple[int, ...] = ()                   # jerseys; 0 is this robot


class Estimate(msgspec.Struct, frozen=True):
    """What sensing knows this tick."""
    body: Any = None                                     # robots.sensing.body_state.BodyState
    fallen: bool = False
    pose: PoseModel = PoseModel()
    ball: BallModel = BallModel()
    robots: tuple[RobotObstacle, ...] = ()
    team_ball: TeamBallModel = TeamBallModel()


# ----------------------------------------------------------------------- GameController


class GameInfo(msgspec.Struct, frozen=True):
    """The game as this robot knows it from the GameController packets it received, with
    the wire enums. Without any packet (no GameController) the robot plays."""
    state: GameState = GameState.PLAYING
    set_play: SetPlay = SetPlay.NONE
    first_half: bool = True
    our_kick_off: bool = True         # our team kicks off / has the set play (or nobody does)
    penalized: bool = False           # this robot
    penalty: Penalty = Penalty.NONE
    secs_remaining: int = 0
    secondary_time: int = 0
    own_score: int = 0
    opponent_score: int = 0
    left_team: bool = True            # our team defends the left goal (GameControlData.teams[0])
    message_budget: int | None = None  # our team's messages left; None: not told
    have_packet: bool = False
    packet_number: int = -1


# ----------------------------------------------------------------------------- teammates


class Teammate(msgspec.Struct, frozen=True):
    """A teammate's latest message and when it arrived (this robot's sim time)."""
    message: TeamMessage
    received_time: float

    def age(self, now: float) -> float:
        return now - self.received_time


# --------------------------------------------------------------------------- game events

EVENT_KINDS = ("state", "penalized", "unpenalized", "half", "fallen", "got_up", "set_play")


class GameEvent(msgspec.Struct, frozen=True):
    """Something a behaviour (and sensing) reacts to once, not every frame."""
    kind: str                         # EVENT_KINDS
    tick: int
    sim_time: float
    old: str = ""                     # e.g. the previous state's name
    new: str = ""


# ------------------------------------------------------------------------ the blackboard


class Blackboard:
    """Everything a behaviour may read; the runtime updates it in place each tick.
    `teammates` holds every teammate heard from; `present_teammates()` those heard from
    within `teammate_timeout` seconds (the others count as absent)."""
    __slots__ = ("player_number", "team_number", "tick", "sim_time", "sensor", "game",
                 "estimate", "teammates", "active_motion", "teammate_timeout")

    def __init__(self, player_number: int, team_number: int, teammate_timeout: float = 5.0) -> None:
        self.player_number = player_number
        self.team_number = team_number
        self.tick = 0
        self.sim_time = 0.0
        self.sensor = None
        self.game = GameInfo()
        self.estimate = Estimate()
        self.teammates: dict[int, Teammate] = {}
        self.active_motion = "stand"
        self.teammate_timeout = teammate_timeout

    def present_teammates(self) -> list[Teammate]:
        now, limit = self.sim_time, self.teammate_timeout
        return [t for t in self.teammates.values() if now - t.received_time <= limit]


# --------------------------------------------------------------------- behaviour output

HEAD_ACTIONS = ("none", "track_ball", "localise", "scan", "fixed")


class HeadRequest(msgspec.Struct, frozen=True):
    """Where the head should look: joint targets, reached at most at `speed`."""
    yaw: float = 0.0                  # rad, HeadYaw
    pitch: float = 0.0                # rad, HeadPitch
    speed: float = 2.0                # rad/s, the fastest the head may turn toward the target


class TeamIntent(msgspec.Struct, frozen=True):
    """What the robot tells its team in its next message."""
    role: str = "none"                # robots.comm.team_message.ROLES
    intention: str = "none"           # robots.comm.team_message.INTENTIONS
    time_to_ball: float = 0.0         # s, the behaviour's estimate
    extra: bytes = b""                # the behaviour's own fields (team message `extra`): bytes, or an
    #                                   object whose bytes() they are, taken when the message is sent
    urgent: bool = False              # something a teammate acts on changed: send soon


class Decision(msgspec.Struct, frozen=True):
    """The decision path of one behaviour call, for the debug stream: role, state,
    sub-state, head action and the values that decided (msgpack-able scalars)."""
    role: str = ""
    state: str = ""
    sub_state: str = ""
    head_action: str = ""
    values: dict[str, Any] = {}


class StateChange(msgspec.Struct, frozen=True):
    """One change of a behaviour's state (or sub-state or role), with the tick it happened."""
    tick: int
    sim_time: float
    what: str                         # "role" | "state" | "sub_state" | "head_action"
    old: str
    new: str


class BehaviourOutput(msgspec.Struct, frozen=True):
    """A behaviour's one output type."""
    motion: MotionRequest = msgspec.field(default_factory=MotionRequest)
    head: HeadRequest | None = None   # None: the motion's own head angles
    intent: TeamIntent = TeamIntent()
    decision: Decision = Decision()
