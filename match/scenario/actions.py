"""The test director's actions of a scenario file ([[action]] tables): their keys, and
each turned into a PlannedAction in the world frame for the director in the world process.

    at = 2.0; kind = "kick_ball"; velocity = [-1.5, 0.2]
    kind: kick_ball (velocity), place_ball (position, velocity), place_robot (robot, pose),
    penalize (robot, penalty), unpenalize (robot), set_state (state), set_play (set_play,
    team), kill_robot (robot), push_robot (robot, velocity), set_wifi (the [wifi] link keys,
    team)"""
from __future__ import annotations

from collections.abc import Callable

from gamecontroller.operator import PENALTIES, SET_PLAYS, STATES
from match.scenario.checks import (POINT, POSE, ROBOT, VELOCITY, Check, ScenarioError, check_table, choice,
                                   integer, number, parse_robot)
from match.scenario.plan import PlannedAction
from match.wifi import LOSS_MODELS, LinkParams, WifiConfigError
from robots.interface import CONTROL_DT

TEAM = choice(("home", "away"))
ACTION_KEYS: dict[str, dict[str, Check]] = {
    "kick_ball": {"velocity": VELOCITY},
    "place_ball": {"position": POINT, "velocity": VELOCITY},
    "place_robot": {"robot": ROBOT, "pose": POSE},
    "penalize": {"robot": ROBOT, "penalty": choice(PENALTIES)},
    "unpenalize": {"robot": ROBOT},
    "set_state": {"state": choice(tuple(s.upper() for s in STATES))},
    "set_play": {"set_play": choice(tuple(s.upper() for s in SET_PLAYS)), "team": TEAM},
    "kill_robot": {"robot": ROBOT},
    "push_robot": {"robot": ROBOT, "velocity": VELOCITY},
    "set_wifi": {"loss_model": choice(LOSS_MODELS), "packet_loss": number(0.0, 1.0),
                 "burst": number(1.0), "latency_ticks": integer(0, 1000),
                 "jitter_ticks": integer(0, 1000), "team": TEAM},
}
REQUIRED = {"kick_ball": ("velocity",), "place_ball": ("position",), "place_robot": ("robot", "pose"),
            "penalize": ("robot",), "unpenalize": ("robot",), "set_state": ("state",),
            "set_play": ("set_play", "team"), "kill_robot": ("robot",), "push_robot": ("robot", "velocity"),
            "set_wifi": ()}
ACTIONS = tuple(ACTION_KEYS)


def planned_action(file: str, where: str, table: dict, duration: float, robots: frozenset[str],
                   point: Callable, pose: Callable, vector: Callable) -> PlannedAction:
    """The checked PlannedAction of one [[action]] table; `point`, `pose` and `vector`
    convert the scenario frame to the world frame."""
    if not isinstance(table, dict):
        raise ScenarioError(f"{file}: {where}: {table!r}; allowed: a table")
    kind = table.get("kind")
    if kind not in ACTION_KEYS:
        raise ScenarioError(f"{file}: {where}.kind: {kind!r}; allowed: {', '.join(ACTIONS)}")
    schema = {"at": number(0.0, duration), "kind": choice(ACTIONS), **ACTION_KEYS[kind]}
    check_table(file, where, table, schema, ("at", "kind", *REQUIRED[kind]))
    at = float(table["at"])
    robot = table.get("robot")
    if robot is not None and robot not in robots:
        raise ScenarioError(f"{file}: {where}.robot: {robot!r}; allowed: {', '.join(sorted(robots))} "
                            "(the scenario's robots)")
    rid = parse_robot(robot) if robot is not None else None
    fields: dict = {"tick": int(round(at / CONTROL_DT)), "at": at, "kind": kind, "robot": rid}
    if kind == "kick_ball":
        fields["xy"] = vector(table["velocity"])
    elif kind == "place_ball":
        fields["xy"] = point(table["position"])
        fields["velocity"] = vector(table.get("velocity", [0.0, 0.0]))
    elif kind == "place_robot":
        fields["pose"] = pose(table["pose"])
    elif kind == "push_robot":
        fields["xy"] = vector(table["velocity"])
    elif kind == "penalize":
        fields["operator"] = {"action": "penalize", "team": rid[0], "number": rid[1],
                              "penalty": table.get("penalty", "manual")}
    elif kind == "unpenalize":
        fields["operator"] = {"action": "unpenalize", "team": rid[0], "number": rid[1]}
    elif kind == "set_state":
        fields["operator"] = {"action": "state", "state": table["state"].lower()}
    elif kind == "set_play":
        fields["operator"] = {"action": "set_play", "set_play": table["set_play"].lower(),
                              "team": 0 if table["team"] == "home" else 1}
    elif kind == "set_wifi":
        link = {"loss_model": table.get("loss_model", "bernoulli" if table.get("packet_loss", 0) > 0 else "none"),
                "loss": float(table.get("packet_loss", 0.0)), "burst": float(table.get("burst", 1.0)),
                "latency_ticks": table.get("latency_ticks", 0), "jitter_ticks": table.get("jitter_ticks", 0)}
        try:
            LinkParams(**link)
        except WifiConfigError as exc:
            raise ScenarioError(f"{file}: {where}.{exc}") from None
        fields["wifi"] = link
        if "team" in table:
            fields["team"] = 0 if table["team"] == "home" else 1
    return PlannedAction(**fields)
