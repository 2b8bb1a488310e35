"""A scenario file, read and checked before any process starts.

`load(path) -> Scenario`; every key of [scenario], [wifi], [ball], [[robot]], [[action]]
and [[expect]] is checked (docs/scenarios.md), and a bad one raises one ScenarioError
naming the file, the key, the value and what is allowed. Coordinates in the file are in
the `frame` team's team frame (own goal at -x); the Scenario gives the world-frame match
config (MatchConfig.lineup, ball_start) and the director's plan."""
from __future__ import annotations

import json
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from field import frames
from field.presets import PRESETS, preset as rule_preset
from match import config as match_config
from match.scenario import actions as scenario_actions
from match.scenario import expectations
from match.scenario.checks import (BOOL, POINT, POSE, STRING, VELOCITY, ScenarioError, check_table, choice,
                                   integer, number, robot_name)
from match.scenario.plan import ScenarioPlan

STATES = ("INITIAL", "STANDBY", "READY", "SET", "PLAYING")
SET_PLAYS = ("NONE", "KICK_IN", "GOAL_KICK", "CORNER_KICK", "PUSHING_FREE_KICK")
MAX_DURATION = 600.0      # s of simulated time
_SEEDS = ((lambda v: isinstance(v, list) and len(v) >= 1 and len(set(v)) == len(v)
           and all(isinstance(s, int) and not isinstance(s, bool) and 0 <= s < 2**63 for s in v)),
          "a non-empty list of distinct integers >= 0")
SCENARIO_KEYS = {
    "name": STRING, "description": STRING, "preset": choice(tuple(sorted(PRESETS))),
    "duration": number(0.0, MAX_DURATION, lo_open=True), "seeds": _SEEDS, "pass_rate": number(0.0, 1.0),
    "state": choice(STATES), "set_play": choice(SET_PLAYS), "kicking_team": choice(("home", "away")),
    "perception": choice(match_config.PERCEPTION_LEVELS), "frame": choice(("home", "away")),
    "fast": BOOL, "restart": BOOL, "team_message_interval": number(0.0, 60.0),
}
BALL_KEYS = {"position": POINT, "velocity": VELOCITY}
ROBOT_KEYS = {"team": choice(("home", "away")), "number": integer(1, 20), "pose": POSE,
              "behaviour": STRING, "role": STRING, "belief": POSE}
SECTIONS = ("scenario", "wifi", "ball", "robot", "action", "expect")


@dataclass(frozen=True)
class RobotSpec:
    team: int
    number: int
    pose_world: tuple[float, float, float]
    behaviour: str
    role: str = ""
    script: dict[str, Any] = field(default_factory=dict)    # the robot's own team frame
    belief_team: tuple[float, float, float] | None = None  # the robot's own team frame

    @property
    def name(self) -> str:
        return robot_name(self.team, self.number)


@dataclass(frozen=True)
class Scenario:
    path: str
    name: str
    preset: str
    duration: float
    seeds: tuple[int, ...]
    pass_rate: float
    fast: bool
    frame_team: int
    robots: tuple[RobotSpec, ...]
    ball_world: tuple[float, float]
    plan: ScenarioPlan
    expectations: tuple[Any, ...]
    raw: dict = field(default_factory=dict, repr=False)

    @property
    def slug(self) -> str:
        return re.sub(r"[^A-Za-z0-9_-]+", "-", Path(self.path).stem)[:40] or "scenario"

    def match_config(self, seed: int, match_id: str, record: str = "", view: bool = False,
                     port: int | None = None) -> match_config.MatchConfig:
        """The match config of one run: the scenario's rules, WiFi and line-up."""
        s = self.raw["scenario"]
        players = max(r.number for r in self.robots)
        overrides = {"match.id": match_id, "match.seed": seed, "match.preset": self.preset,
                     "match.players": players, "match.half_length": max(60.0, self.duration + 30.0),
                     "match.max_sim_time": self.duration, "match.restart": s.get("restart", False),
                     "world.perception": s.get("perception", "simulated"),
                     "output.record": record, "output.view": view, "network.port": port}
        if "team_message_interval" in s:
            overrides["robots.team_message_interval"] = float(s["team_message_interval"])
        raw = {"wifi": self.raw.get("wifi", {})}
        try:
            conf = match_config.resolve(raw, overrides)
        except match_config.MatchConfigError as exc:
            raise ScenarioError(f"{self.path}: {exc}") from None
        import msgspec
        lineup = tuple(match_config.StartSpot(
            team=r.team, number=r.number, pose_field=r.pose_world, behaviour=r.behaviour, role=r.role,
            script=json.dumps(r.script) if r.script else "", belief_team=r.belief_team) for r in self.robots)
        return msgspec.structs.replace(conf, lineup=lineup, ball_start=self.ball_world,
                                       port_given=port is not None)


def load(path: str | Path, behaviours: frozenset[str] | None = None) -> Scenario:
    """The checked Scenario of a TOML file. `behaviours`: the names allowed for a robot
    (default: what behaviours/registry.py can build)."""
    file = str(path)
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except FileNotFoundError:
        raise ScenarioError(f"{file}: no such file") from None
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{file}: not valid TOML ({exc})") from None
    for section in data:
        if section not in SECTIONS:
            raise ScenarioError(f"{file}: {section}: unknown section; allowed: {', '.join(SECTIONS)}")
    s = check_table(file, "scenario", data.get("scenario"), SCENARIO_KEYS, ("name", "duration"))
    preset_name = s.get("preset", "current")
    rules = rule_preset(preset_name)
    dims = rules.field
    duration = float(s["duration"])
    frame_team = 0 if s.get("frame", "home") == "home" else 1
    if s.get("state", "PLAYING") == "STANDBY" and preset_name == "spl2012":
        raise ScenarioError(f"{file}: scenario.state: 'STANDBY'; allowed: INITIAL, READY, SET, PLAYING "
                            "(preset spl2012 has no STANDBY)")
    if s.get("set_play", "NONE") != "NONE" and s.get("state", "PLAYING") != "PLAYING":
        raise ScenarioError(f"{file}: scenario.set_play: {s['set_play']!r}; allowed: NONE unless "
                            "state = \"PLAYING\" (a free kick is part of PLAYING)")
    # the file's frame -> the world frame (first half: home attacks +x)
    frame_plus_x = frames.attacks_positive_x(frame_team, True)

    def point(p) -> tuple[float, float]:
        return tuple(frames.point_team_to_field((float(p[0]), float(p[1])), frame_plus_x))  # type: ignore

    def pose(p) -> tuple[float, float, float]:
        return tuple(frames.pose_team_to_field(tuple(float(v) for v in p), frame_plus_x))  # type: ignore

    def vector(v) -> tuple[float, float]:
        return (float(v[0]), float(v[1])) if frame_plus_x else (-float(v[0]), -float(v[1]))

    ball = check_table(file, "ball", data.get("ball", {}), BALL_KEYS)
    ball_world = point(ball.get("position", [0.0, 0.0]))
    ball_velocity = vector(ball.get("velocity", [0.0, 0.0]))

    robot_tables = data.get("robot", [])
    if not isinstance(robot_tables, list) or not robot_tables:
        raise ScenarioError(f"{file}: robot: {robot_tables!r}; allowed: one or more [[robot]] tables")
    allowed = behaviours if behaviours is not None else available_behaviours()
    robots: list[RobotSpec] = []
    for i, table in enumerate(robot_tables):
        where = f"robot[{i}]"
        check_table(file, where, table, ROBOT_KEYS, ("team", "number", "pose", "behaviour"), extra=("script",))
        robots.append(_robot(file, where, table, allowed, rules, frame_team, pose))
    names = [r.name for r in robots]
    for i, name in enumerate(names):
        if name in names[:i]:
            raise ScenarioError(f"{file}: robot[{i}]: {name!r} twice; allowed: each team/number once")
    for team in (0, 1):
        count = sum(r.team == team for r in robots)
        if count > rules.game.players_per_team:
            raise ScenarioError(f"{file}: robot: {count} robots of {'home' if team == 0 else 'away'}; "
                                f"allowed: at most {rules.game.players_per_team} (preset {preset_name!r})")
    _check_start(file, robots, ball_world, rules)
    try:   # the [wifi] keys as a match config checks them
        match_config.resolve({"wifi": data.get("wifi", {})},
                             {"match.preset": preset_name, "match.players": max(r.number for r in robots)})
    except match_config.MatchConfigError as exc:
        raise ScenarioError(f"{file}: {exc}") from None
    robot_set = frozenset(names)

    action_tables = data.get("action", [])
    if not isinstance(action_tables, list):
        raise ScenarioError(f"{file}: action: {action_tables!r}; allowed: [[action]] tables")
    planned = [scenario_actions.planned_action(file, f"action[{i}]", t, duration, robot_set, point, pose, vector)
               for i, t in enumerate(action_tables)]
    expect_tables = data.get("expect", [])
    if not isinstance(expect_tables, list) or not expect_tables:
        raise ScenarioError(f"{file}: expect: {expect_tables!r}; allowed: one or more [[expect]] tables")
    judged = tuple(expectations.build(t, expectations.ExpectContext(file, f"expect[{i}]", robot_set, duration, dims))
                   for i, t in enumerate(expect_tables))
    plan = ScenarioPlan(name=s["name"], ball_velocity=ball_velocity,
                        gc_start=gc_start_commands(s.get("state", "PLAYING"), s.get("set_play", "NONE"),
                                                   s.get("kicking_team", "home"), preset_name),
                        actions=sorted(planned, key=lambda a: a.tick))
    return Scenario(path=file, name=s["name"], preset=preset_name, duration=duration,
                    seeds=tuple(s.get("seeds", [1])), pass_rate=float(s.get("pass_rate", 1.0)),
                    fast=bool(s.get("fast", False)), frame_team=frame_team, robots=tuple(robots),
                    ball_world=ball_world, plan=plan, expectations=judged, raw=data)


def _robot(file: str, where: str, table: dict, allowed: frozenset[str], rules, frame_team: int, pose) -> RobotSpec:
    from behaviours.scripted import SCRIPT_ARGS
    from robots.comm.team_message import ROLES
    team = 0 if table["team"] == "home" else 1
    number_ = table["number"]
    if number_ > rules.game.max_jersey_number:
        raise ScenarioError(f"{file}: {where}.number: {number_!r}; allowed: 1..{rules.game.max_jersey_number}")
    behaviour = table["behaviour"]
    if behaviour not in allowed:
        raise ScenarioError(f"{file}: {where}.behaviour: {behaviour!r}; allowed: {', '.join(sorted(allowed))}")
    role = table.get("role", "")
    if role and role not in ROLES:
        raise ScenarioError(f"{file}: {where}.role: {role!r}; allowed: {', '.join(r for r in ROLES if r != 'none')}")
    # the robot's own team frame from the file's frame: the same, or turned by pi
    same = team == frame_team

    def own_point(p):
        return (float(p[0]), float(p[1])) if same else (-float(p[0]), -float(p[1]))

    def own_pose(p):
        x, y = own_point(p)
        return (x, y, float(p[2]) if same else frames.wrap_angle(float(p[2]) + math.pi))

    script: dict[str, Any] = {}
    raw_script = table.get("script", {})
    if behaviour in SCRIPT_ARGS:
        spec = SCRIPT_ARGS[behaviour]
        kinds = {"point": POINT, "points": ((lambda v: isinstance(v, list) and len(v) >= 1 and all(POINT[0](p) for p in v)),
                                            "a list of [x, y] in metres"),
                 "number": number(0.0), "bool": BOOL}
        check_table(file, f"{where}.script", raw_script, {k: kinds[kind] for k, (kind, _) in spec.items()},
                    tuple(k for k, (_, default) in spec.items() if default is None))
        for k, v in raw_script.items():
            kind = spec[k][0]
            script[k] = (list(own_point(v)) if kind == "point" else
                         [list(own_point(p)) for p in v] if kind == "points" else v)
    elif raw_script:
        raise ScenarioError(f"{file}: {where}.script: {raw_script!r}; allowed: only for a scripted behaviour "
                            f"({', '.join(SCRIPT_ARGS)})")
    belief = own_pose(table["belief"]) if "belief" in table else own_pose(table["pose"])
    return RobotSpec(team=team, number=number_, pose_world=pose(table["pose"]), behaviour=behaviour, role=role,
                     script=script, belief_team=belief)


def _check_start(file: str, robots: list[RobotSpec], ball: tuple[float, float], rules) -> None:
    """The world's own start checks (match/world/config.py), named by the file's keys."""
    from match.world.config import MIN_BALL_CLEARANCE, MIN_START_SEPARATION
    d = rules.field
    hx, hy = d.carpet_length / 2 - 0.15, d.carpet_width / 2 - 0.15
    for i, r in enumerate(robots):
        x, y, _ = r.pose_world
        if abs(x) > hx or abs(y) > hy:
            raise ScenarioError(f"{file}: robot[{i}].pose: on no carpet; allowed: |x| <= {hx:.2f}, |y| <= {hy:.2f} m")
        for j, o in enumerate(robots[:i]):
            dist = math.hypot(x - o.pose_world[0], y - o.pose_world[1])
            if dist < MIN_START_SEPARATION:
                raise ScenarioError(f"{file}: robot[{i}].pose: {dist:.2f} m from robot[{j}]; allowed: at least "
                                    f"{MIN_START_SEPARATION} m between robots")
        dist = math.hypot(x - ball[0], y - ball[1])
        if dist < MIN_BALL_CLEARANCE:
            raise ScenarioError(f"{file}: ball.position: {dist:.2f} m from robot[{i}]; allowed: at least "
                                f"{MIN_BALL_CLEARANCE} m from every robot")
    bx, by = d.carpet_length / 2 - d.ball_radius, d.carpet_width / 2 - d.ball_radius
    if abs(ball[0]) > bx or abs(ball[1]) > by:
        raise ScenarioError(f"{file}: ball.position: on no carpet; allowed: |x| <= {bx:.2f}, |y| <= {by:.2f} m")


def gc_start_commands(state: str, set_play: str, kicking_team: str, preset: str) -> list[dict]:
    """The operator commands that bring a fresh GameController from INITIAL to `state`
    (and `set_play` for `kicking_team`), as an operator would press them."""
    steps = ["standby", "ready", "set", "playing"] if preset != "spl2012" else ["ready", "set", "playing"]
    target = state.lower()
    commands: list[dict] = []
    if target != "initial":
        for step in steps[:steps.index(target) + 1]:
            commands.append({"action": "state", "state": step})
    if target == "playing":
        commands.append({"action": "finish_set_play"})   # the kick-off's ball is free at once
        if set_play != "NONE":
            commands.append({"action": "set_play", "set_play": set_play.lower(),
                             "team": 0 if kicking_team == "home" else 1})
    return commands


def available_behaviours() -> frozenset[str]:
    """The behaviour names behaviours/registry.py can build."""
    from behaviours import registry
    return frozenset(registry.names())


def find(paths: list[str]) -> list[Path]:
    """The .toml files of the given files and folders (folders searched recursively), sorted."""
    out: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            out.extend(sorted(p.rglob("*.toml")))
        elif p.exists():
            out.append(p)
        else:
            raise ScenarioError(f"{p}: no such file or folder; allowed: scenario .toml files or folders of them")
    return out
