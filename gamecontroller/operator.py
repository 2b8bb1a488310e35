"""Operator commands: what a person at the GameController can do to a running match.

`OperatorCommand` (JSON on `spl/<match-id>/gc/operator`) -> `execute(referee, command)`
-> `OperatorResult`. Pure: the process shell only carries the bytes. Every command goes
through the referee, so its effects appear in the next decision's events with the reason.
"""
from __future__ import annotations

import msgspec

from gamecontroller import actions as a
from gamecontroller.game import SetPlayKind, State
from gamecontroller.referee import Referee
from gamecontroller.referee_view import robot_key
from gamecontroller.wire import Penalty

COMMANDS = ("pause", "resume", "state", "penalize", "unpenalize", "goal", "timeout",
            "set_play", "finish_set_play", "game_stuck", "status")
STATES = tuple(s.name.lower() for s in State if s != State.TIMEOUT)
PENALTIES = tuple(p.name.lower() for p in Penalty if p not in (Penalty.NONE, Penalty.SUBSTITUTE))
SET_PLAYS = tuple(k.value for k in SetPlayKind if k not in (SetPlayKind.NONE,
                                                            SetPlayKind.KICK_OFF))


class OperatorCommand(msgspec.Struct, frozen=True):
    action: str                     # one of COMMANDS
    team: int | None = None         # 0 home, 1 away
    number: int | None = None       # jersey
    state: str | None = None        # for "state": one of STATES
    penalty: str = "manual"         # for "penalize": one of PENALTIES
    set_play: str | None = None     # for "set_play": one of SET_PLAYS
    reason: str = "operator"


class OperatorResult(msgspec.Struct, frozen=True):
    ok: bool
    message: str
    state: str = ""
    score: tuple[int, int] = (0, 0)


class OperatorError(ValueError):
    pass


def _need_team(command: OperatorCommand) -> int:
    if command.team not in (0, 1):
        raise OperatorError(f"operator {command.action}: team={command.team!r}; allowed: 0 "
                            "(home) or 1 (away)")
    return int(command.team)


def _need_number(command: OperatorCommand) -> int:
    if command.number is None or not 1 <= command.number <= 20:
        raise OperatorError(f"operator {command.action}: number={command.number!r}; "
                            "allowed: 1..20")
    return int(command.number)


def parse_command(data: bytes) -> OperatorCommand:
    try:
        return msgspec.json.decode(data, type=OperatorCommand)
    except (msgspec.DecodeError, msgspec.ValidationError) as exc:
        raise OperatorError(f"operator command: {exc}; allowed: JSON with action in "
                            f"{', '.join(COMMANDS)}") from None


def build_action(referee: Referee, command: OperatorCommand):
    """(action, robot key or None) for a command; OperatorError naming what is wrong."""
    c = command
    if c.action == "pause":
        return a.PauseClock(), None
    if c.action == "resume":
        return a.ResumeClock(), None
    if c.action == "state":
        if c.state not in STATES:
            raise OperatorError(f"operator state: state={c.state!r}; allowed: {', '.join(STATES)}")
        return a.SetState(State[c.state.upper()]), None
    if c.action == "penalize":
        team, number = _need_team(c), _need_number(c)
        if c.penalty not in PENALTIES:
            raise OperatorError(f"operator penalize: penalty={c.penalty!r}; allowed: "
                                f"{', '.join(PENALTIES)}")
        return a.PenalizePlayer(team, number, Penalty[c.penalty.upper()]), robot_key(team, number)
    if c.action == "unpenalize":
        team, number = _need_team(c), _need_number(c)
        return a.UnpenalizePlayer(team, number, force=True), robot_key(team, number)
    if c.action == "goal":
        return a.ScoreGoal(_need_team(c)), None
    if c.action == "timeout":
        return a.Timeout(None if c.team is None else _need_team(c)), None
    if c.action == "set_play":
        if c.set_play not in SET_PLAYS:
            raise OperatorError(f"operator set_play: set_play={c.set_play!r}; allowed: "
                                f"{', '.join(SET_PLAYS)}")
        return a.StartSetPlay(SetPlayKind(c.set_play), _need_team(c)), None
    if c.action == "finish_set_play":   # ball free now (a kick-off's or a free kick's)
        return a.FinishSetPlay(), None
    if c.action == "game_stuck":
        return a.GlobalGameStuck(), None
    raise OperatorError(f"operator action={c.action!r}: unknown; allowed: {', '.join(COMMANDS)}")


def execute(referee: Referee, command: OperatorCommand) -> OperatorResult:
    game = referee.game
    score = (game.teams[0].score, game.teams[1].score)
    if command.action == "status":
        return OperatorResult(True, f"{game.phase.name} {game.state.name} "
                              f"{game.set_play.name} paused={game.clock_paused}",
                              game.state.name, score)
    try:
        action, robot = build_action(referee, command)
    except OperatorError as exc:
        refuse(referee, command, str(exc))
        return OperatorResult(False, str(exc), game.state.name, score)
    ok = referee.apply(action, f"{command.reason}: {command.action}", robot)
    score = (game.teams[0].score, game.teams[1].score)
    message = f"{type(action).__name__} applied" if ok else \
        f"{type(action).__name__} not legal in {game.phase.name} {game.state.name}"
    if not ok:
        refuse(referee, command, message)
    return OperatorResult(ok, message, game.state.name, score)


def refuse(referee: Referee, command: OperatorCommand | None, message: str) -> None:
    """A refused command is a decision too: an "operator_refused" event with the reason.
    (An applied one shows as the events of what it changed, with its reason.)"""
    data: dict = {} if command is None else {
        k: v for k, v in (("action", command.action), ("team", command.team),
                          ("number", command.number), ("state", command.state))
        if v is not None}
    why = message if command is None else f"{command.reason}: {command.action}: {message}"
    referee.note("operator_refused", why, data)
