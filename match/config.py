"""The match configuration: a TOML file, CLI flags over it, every key validated up front.

Validation happens entirely here, before any process starts: an unknown key, a value of
the wrong type or out of range gives one MatchConfigError naming the key, the value and
what is allowed. The resolved `MatchConfig` is plain data (a msgspec Struct), handed to the
world and GameController processes as JSON.

    [match]   id, seed, preset, players, half_length, half_time_break, pace, restart,
              dead_timeout, startup_timeout, max_sim_time
    [network] port, listen, connect
    [wifi]    loss_model, packet_loss, burst, latency_ticks, jitter_ticks, budget
    [wifi.team.0] / [wifi.team.1]   the same keys but budget, for one team
    [[wifi.link]] team, sender, receiver and the same keys, for one directed link
    [teams.home] / [teams.away]     team_number, color, behaviour (overrides [robots])
    [robots]  behaviour, team_message_interval, teammate_timeout, stack (full | stand:
              benchmarks), stage_times (each robot's stage CPU time, written beside the log: match/stage_times.py)
    [behaviour.SECTION]             a behaviour's parameters (behaviours/registry.py lists
                                    the sections; e.g. [behaviour.goalie] should_clear)
    [teams.home.behaviour.SECTION]  the same for one team, over [behaviour.SECTION]
    [world]   senses (full: sensor noise and cameras | truth: benchmarks)
    [output]  record, view, event_log
"""
from __future__ import annotations

import math
import re
import tomllib
from collections.abc import Callable, Mapping
from typing import Any

import msgspec

from behaviours import registry as behaviour_registry
from field.presets import PRESETS, preset as rule_preset
from match.keys import check_match_id
from match.world.perception_config import PERCEPTION_LEVELS
from match.world.wifi import LOSS_MODELS, LinkParams, WifiConfigError, WifiParams
from match.zenoh_session import check_endpoint

COLORS = ("blue", "red", "yellow", "black", "white", "green", "orange", "purple", "brown", "gray")
DEFAULT_BEHAVIOUR = "runswift2012"
STACKS = ("full", "stand")    # robots: the whole pipeline, or stand only (benchmarks)
SENSES = ("full", "truth")    # world: noise and cameras, or true readings only (benchmarks)


class MatchConfigError(ValueError):
    """A config key with a bad value: names the key, the value and what is allowed."""


class LinkConfig(msgspec.Struct, frozen=True):
    loss_model: str = "bernoulli"
    packet_loss: float = 0.0
    burst: float = 1.0
    latency_ticks: int = 0
    jitter_ticks: int = 0

    def params(self) -> LinkParams:
        model = "none" if self.packet_loss == 0.0 and self.loss_model != "gilbert" else self.loss_model
        return LinkParams(loss_model=model, loss=self.packet_loss, burst=self.burst,
                          latency_ticks=self.latency_ticks, jitter_ticks=self.jitter_ticks)


class TeamConfig(msgspec.Struct, frozen=True):
    team_number: int
    color: str
    behaviour: str = DEFAULT_BEHAVIOUR
    behaviour_params: dict[str, dict[str, Any]] = {}   # section -> key -> value, validated


class StartSpot(msgspec.Struct, frozen=True):
    """One robot of a fixed line-up (a scenario's robots): where it stands and what it runs."""
    team: int                                       # 0 home, 1 away
    number: int                                     # jersey
    pose_field: tuple[float, float, float]          # x m, y m, theta rad, world frame
    behaviour: str = ""                             # "": the match's behaviour
    role: str = ""                                  # a fixed role; "": allocated by the team
    script: str = ""                                # JSON object: a scripted behaviour's arguments
    belief_team: tuple[float, float, float] | None = None  # where it believes it starts (team frame)


class MatchConfig(msgspec.Struct, frozen=True):
    match_id: str = "match"
    seed: int = 1
    preset: str = "current"
    players: int = 2                    # per team
    half_length: float = 60.0           # s of simulated time
    half_time_break: float = 5.0        # s (the rules' 10 min, shortened)
    pace: float = 0.0                   # real-time factor cap; 0: as fast as possible
    restart: bool = True                # restart a dead robot process
    dead_timeout: float = 2.0           # s of wall time a robot may stay silent
    startup_timeout: float = 120.0      # s of wall time for every process to come up
    max_sim_time: float = 0.0           # s; 0: derived from the half length
    port: int = 7447
    port_given: bool = False            # True: a busy port is an error, not a reason to pick another
    listen: tuple[str, ...] = ()        # extra endpoints beyond loopback (only when asked)
    connect: str = ""                   # endpoint the others connect to; "" the world's loopback one
    wifi: LinkConfig = LinkConfig()
    wifi_team: dict[int, LinkConfig] = {}
    wifi_link: list[tuple[int, int, int, LinkConfig]] = []
    budget: int = -1                    # messages per team per game; -1: the preset's
    home: TeamConfig = TeamConfig(team_number=1, color="blue")
    away: TeamConfig = TeamConfig(team_number=2, color="red")
    behaviour: str = DEFAULT_BEHAVIOUR  # [robots] behaviour: both teams' unless a team sets its own
    teammate_timeout: float = 5.0       # s without a message: the teammate counts as absent
    stack: str = "full"
    stage_times: bool = False           # robots measure each stage's CPU time (diagnostics)
    senses: str = "full"
    perception: str = "simulated"       # "perfect" separates behaviour from perception effects
    team_message_interval: float = 0.0  # s between a robot's team messages; 0: from the budget
    remote: tuple[tuple[int, int], ...] = ()  # (team, number) started on other hosts, not here
    record: str = ""
    view: bool = False
    gc_udp: bool = False                # bridge GameController packets to UDP 3838/3939 on loopback
    event_log: str = ""
    lineup: tuple[StartSpot, ...] = ()  # (): players 1..players a team at kick-off spots
    ball_start: tuple[float, float] = (0.0, 0.0)   # m, world frame

    @property
    def loopback_endpoint(self) -> str:
        return f"tcp/127.0.0.1:{self.port}"

    @property
    def connect_endpoint(self) -> str:
        return self.connect or self.loopback_endpoint

    @property
    def sim_time_limit(self) -> float:
        """When the world stops at the latest: both halves, the break and the preset's
        READY/SET time for a kick-off per half and a few goals."""
        if self.max_sim_time > 0:
            return self.max_sim_time
        game = rule_preset(self.preset).game
        return 2 * self.half_length + self.half_time_break + 10 * (game.ready_duration + 5.0)

    def team_budget(self) -> int | None:
        if self.budget >= 0:
            return self.budget
        return rule_preset(self.preset).game.message_budget

    def wifi_params(self) -> WifiParams:
        return WifiParams(
            default=self.wifi.params(),
            per_team={t: c.params() for t, c in self.wifi_team.items()},
            per_link={(t, s, r): c.params() for t, s, r, c in self.wifi_link},
            max_bytes=rule_preset(self.preset).game.message_max_bytes,
            budget=self.team_budget())

    def team(self, index: int) -> TeamConfig:
        return (self.home, self.away)[index]


# --- the schema: key -> (converter/check, allowed description) ---

def _int(low: int, high: int) -> tuple[Callable[[Any], bool], str]:
    return (lambda v: isinstance(v, int) and not isinstance(v, bool) and low <= v <= high,
            f"integer {low}..{high}")


def _float(low: float, high: float, low_open: bool = False) -> tuple[Callable[[Any], bool], str]:
    def ok(v: Any) -> bool:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            return False
        return (low < v if low_open else low <= v) and v <= high
    return ok, f"number {'>' if low_open else '>='} {low} and <= {high}"


def _choice(options: tuple[str, ...]) -> tuple[Callable[[Any], bool], str]:
    return (lambda v: v in options), ", ".join(options)


_BOOL = ((lambda v: isinstance(v, bool)), "true or false")
_STR = ((lambda v: isinstance(v, str)), "a string")

_MATCH_KEYS = {
    "id": ((lambda v: isinstance(v, str) and _match_id_ok(v)), "1-64 of A-Z a-z 0-9 _ -"),
    "seed": _int(0, 2**63 - 1),
    "preset": _choice(tuple(sorted(PRESETS))),
    "players": _int(1, 20),  # checked against the preset below
    "half_length": _float(0.0, 3600.0, low_open=True),
    "half_time_break": _float(0.0, 3600.0),
    "pace": _float(0.0, 1000.0),
    "restart": _BOOL,
    "dead_timeout": _float(0.05, 600.0),
    "startup_timeout": _float(1.0, 3600.0),
    "max_sim_time": _float(0.0, 36000.0),
}
_NETWORK_KEYS = {
    "port": _int(1, 65535),
    "listen": ((lambda v: isinstance(v, list) and all(_endpoint_ok(e) for e in v)),
               "a list of tcp/HOST:PORT"),
    "connect": ((lambda v: isinstance(v, str) and (v == "" or _endpoint_ok(v))), "tcp/HOST:PORT"),
}
_LINK_KEYS = {
    "loss_model": _choice(LOSS_MODELS),
    "packet_loss": _float(0.0, 1.0),
    "burst": _float(1.0, 1.0e6),
    "latency_ticks": _int(0, 1000),
    "jitter_ticks": _int(0, 1000),
}
_WIFI_KEYS = {**_LINK_KEYS, "budget": _int(0, 10**9)}
def _behaviour_ok(v: Any) -> bool:
    return isinstance(v, str) and v in behaviour_registry.names()


_BEHAVIOUR = (_behaviour_ok, "a registered behaviour")
_TEAM_KEYS = {"team_number": _int(0, 255), "color": _choice(COLORS), "behaviour": _BEHAVIOUR}
_REMOTE = re.compile(r"^[01]/([1-9]|1[0-9]|20)$")
_ROBOT_KEYS = {"remote": ((lambda v: isinstance(v, list) and all(isinstance(e, str) and _REMOTE.match(e) for e in v)),
                          'a list of "TEAM/NUMBER" (team 0 home or 1 away, number 1..20), e.g. ["1/2"]'),
               "behaviour": _BEHAVIOUR, "team_message_interval": _float(0.0, 3600.0),
               "teammate_timeout": _float(0.0, 3600.0, low_open=True),
               "stack": _choice(STACKS), "stage_times": _BOOL}
_WORLD_KEYS = {"senses": _choice(SENSES), "perception": _choice(PERCEPTION_LEVELS)}
_OUTPUT_KEYS = {"record": _STR, "view": _BOOL, "gc_udp": _BOOL, "event_log": _STR}


def _match_id_ok(v: str) -> bool:
    try:
        check_match_id(v)
    except ValueError:
        return False
    return True


def _endpoint_ok(v: Any) -> bool:
    try:
        check_endpoint(v)
    except ValueError:
        return False
    return isinstance(v, str)


def _check_table(where: str, table: Any, schema: Mapping[str, tuple], nested: tuple[str, ...] = ()) -> dict:
    if not isinstance(table, dict):
        raise MatchConfigError(f"{where}: {table!r}; allowed: a table")
    for key, value in table.items():
        if key in nested:
            continue
        if key not in schema:
            raise MatchConfigError(
                f"{where}.{key}: unknown key (value {value!r}); allowed keys: "
                f"{', '.join(sorted((*schema, *nested)))}")
        ok, allowed = schema[key]
        if ok is _behaviour_ok:
            allowed = ", ".join(behaviour_registry.names())
        if not ok(value):
            raise MatchConfigError(f"{where}.{key}: {value!r}; allowed: {allowed}")
    return table


def _link(where: str, table: dict, base: LinkConfig) -> LinkConfig:
    fields = {k: table.get(k, getattr(base, k)) for k in _LINK_KEYS}
    conf = LinkConfig(**{k: (float(v) if k in ("packet_loss", "burst") else v) for k, v in fields.items()})
    if conf.loss_model == "none" and conf.packet_loss > 0:
        raise MatchConfigError(
            f"{where}.packet_loss: {conf.packet_loss!r} with loss_model 'none'; allowed: 0 "
            "(choose loss_model bernoulli or gilbert for loss)")
    try:
        conf.params()
    except WifiConfigError as exc:
        raise MatchConfigError(f"{where}.{exc}") from None
    return conf


def load_toml(path: str) -> dict:
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except FileNotFoundError:
        raise MatchConfigError(f"config: {path!r}: no such file") from None
    except tomllib.TOMLDecodeError as exc:
        raise MatchConfigError(f"config: {path!r}: not valid TOML ({exc})") from None


def resolve(raw: Mapping[str, Any], overrides: Mapping[str, Any] | None = None) -> MatchConfig:
    """The validated config of the TOML tables `raw`, with `overrides` ("section.key" ->
    value, from CLI flags) applied on top; MatchConfigError on the first bad key."""
    data: dict[str, Any] = {k: (dict(v) if isinstance(v, dict) else v) for k, v in raw.items()}
    for dotted, value in (overrides or {}).items():
        if value is None:
            continue
        section, key = dotted.split(".", 1)
        data.setdefault(section, {})
        if not isinstance(data[section], dict):
            raise MatchConfigError(f"{section}: {data[section]!r}; allowed: a table")
        data[section][key] = value
    sections = {"match", "network", "wifi", "teams", "robots", "output", "world", "behaviour"}
    for section in data:
        if section not in sections:
            raise MatchConfigError(f"{section}: unknown section; allowed: {', '.join(sorted(sections))}")
    m = _check_table("match", data.get("match", {}), _MATCH_KEYS)
    net = _check_table("network", data.get("network", {}), _NETWORK_KEYS)
    wifi = _check_table("wifi", data.get("wifi", {}), _WIFI_KEYS, nested=("team", "link"))
    robots = _check_table("robots", data.get("robots", {}), _ROBOT_KEYS)
    out = _check_table("output", data.get("output", {}), _OUTPUT_KEYS)
    world = _check_table("world", data.get("world", {}), _WORLD_KEYS)
    teams = _check_table("teams", data.get("teams", {}), {}, nested=("home", "away"))
    base_params = _behaviour_params("behaviour", data.get("behaviour", {}))

    defaults = MatchConfig()
    preset_name = m.get("preset", defaults.preset)
    game = rule_preset(preset_name).game
    players = m.get("players", defaults.players)
    if players > game.players_per_team:
        raise MatchConfigError(
            f"match.players: {players!r}; allowed: 1..{game.players_per_team} (preset {preset_name!r})")

    base_link = _link("wifi", wifi, LinkConfig())
    wifi_team: dict[int, LinkConfig] = {}
    team_tables = wifi.get("team", {})
    if not isinstance(team_tables, dict):
        raise MatchConfigError(f"wifi.team: {team_tables!r}; allowed: tables [wifi.team.0], [wifi.team.1]")
    for key, table in team_tables.items():
        if key not in ("0", "1"):
            raise MatchConfigError(f"wifi.team.{key}: unknown team; allowed: 0 (home), 1 (away)")
        _check_table(f"wifi.team.{key}", table, _LINK_KEYS)
        wifi_team[int(key)] = _link(f"wifi.team.{key}", table, base_link)
    wifi_link: list[tuple[int, int, int, LinkConfig]] = []
    links = wifi.get("link", [])
    if not isinstance(links, list):
        raise MatchConfigError(f"wifi.link: {links!r}; allowed: an array of tables [[wifi.link]]")
    link_schema = {**_LINK_KEYS, "team": _int(0, 1), "sender": _int(1, players),
                   "receiver": _int(1, players)}
    for i, table in enumerate(links):
        where = f"wifi.link[{i}]"
        _check_table(where, table, link_schema)
        for k in ("team", "sender", "receiver"):
            if k not in table:
                raise MatchConfigError(f"{where}.{k}: missing; allowed: {link_schema[k][1]}")
        if table["sender"] == table["receiver"]:
            raise MatchConfigError(f"{where}.receiver: {table['receiver']!r}; allowed: not the sender")
        base = wifi_team.get(table["team"], base_link)
        wifi_link.append((table["team"], table["sender"], table["receiver"],
                          _link(where, {k: v for k, v in table.items() if k in _LINK_KEYS}, base)))

    team_confs = []
    for side, default in (("home", defaults.home), ("away", defaults.away)):
        table = _check_table(f"teams.{side}", teams.get(side, {}), _TEAM_KEYS, nested=("behaviour",))
        # `behaviour = "NAME"`, or a table: `[teams.home.behaviour] name = "NAME"` beside
        # its parameter tables `[teams.home.behaviour.goalie]` (TOML allows not both)
        name = robots.get("behaviour", defaults.behaviour)
        team_behaviour = table.get("behaviour", {})
        params = {k: dict(v) for k, v in base_params.items()}
        if isinstance(team_behaviour, dict):
            name = team_behaviour.get("name", name)
            sections = {k: v for k, v in team_behaviour.items() if k != "name"}
            for section, values in _behaviour_params(f"teams.{side}.behaviour", sections).items():
                params.setdefault(section, {}).update(values)
        else:
            name = team_behaviour
        if not _behaviour_ok(name):
            raise MatchConfigError(f"teams.{side}.behaviour: {name!r}; allowed: "
                                   f"{', '.join(behaviour_registry.names())}")
        team_confs.append(TeamConfig(team_number=table.get("team_number", default.team_number),
                                     color=table.get("color", default.color),
                                     behaviour=name, behaviour_params=params))
    if team_confs[0].team_number == team_confs[1].team_number:
        raise MatchConfigError(f"teams.away.team_number: {team_confs[1].team_number!r}; "
                               "allowed: different from teams.home.team_number")
    if team_confs[0].color == team_confs[1].color:
        raise MatchConfigError(f"teams.away.color: {team_confs[1].color!r}; allowed: different from "
                               "teams.home.color")
    remote = tuple(sorted({(int(e[0]), int(e[2:])) for e in robots.get("remote", [])}))
    for team, number in remote:
        if number > players:
            raise MatchConfigError(f"robots.remote: '{team}/{number}'; allowed: numbers 1..{players} "
                                   f"(match.players = {players})")
    budget = wifi.get("budget", -1)
    return MatchConfig(
        match_id=m.get("id", defaults.match_id),
        seed=m.get("seed", defaults.seed),
        preset=preset_name,
        players=players,
        half_length=float(m.get("half_length", defaults.half_length)),
        half_time_break=float(m.get("half_time_break", defaults.half_time_break)),
        pace=float(m.get("pace", defaults.pace)),
        restart=m.get("restart", defaults.restart),
        dead_timeout=float(m.get("dead_timeout", defaults.dead_timeout)),
        startup_timeout=float(m.get("startup_timeout", defaults.startup_timeout)),
        max_sim_time=float(m.get("max_sim_time", defaults.max_sim_time)),
        port=net.get("port", defaults.port),
        port_given="port" in net,
        listen=tuple(net.get("listen", ())),
        connect=net.get("connect", ""),
        wifi=base_link, wifi_team=wifi_team, wifi_link=wifi_link,
        budget=budget,
        home=team_confs[0], away=team_confs[1],
        behaviour=robots.get("behaviour", defaults.behaviour),
        teammate_timeout=float(robots.get("teammate_timeout", defaults.teammate_timeout)),
        stack=robots.get("stack", defaults.stack), stage_times=robots.get("stage_times", defaults.stage_times),
        senses=world.get("senses", defaults.senses),
        perception=world.get("perception", defaults.perception),
        team_message_interval=float(robots.get("team_message_interval", defaults.team_message_interval)),
        remote=remote,
        record=out.get("record", ""), view=out.get("view", False), gc_udp=out.get("gc_udp", False),
        event_log=out.get("event_log", ""),
    )


def _behaviour_params(where: str, table: Any) -> dict[str, dict[str, Any]]:
    """`[behaviour.SECTION]` tables, each key checked against the section's parameters."""
    if not isinstance(table, dict):
        raise MatchConfigError(f"{where}: {table!r}; allowed: tables [{where}.SECTION]")
    out = {}
    for section, values in table.items():
        try:
            out[section] = behaviour_registry.check_params(f"{where}.{section}", section, values)
        except behaviour_registry.BehaviourConfigError as exc:
            raise MatchConfigError(str(exc)) from None
    return out


def load(path: str | None, overrides: Mapping[str, Any] | None = None) -> MatchConfig:
    return resolve(load_toml(path) if path else {}, overrides)


def to_json(conf: MatchConfig) -> bytes:
    return msgspec.json.encode(conf)


def from_json(data: bytes) -> MatchConfig:
    return msgspec.json.decode(data, type=MatchConfig)
