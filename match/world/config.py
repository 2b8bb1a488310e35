"""What a world is built from: the rule preset, two teams with their start poses, physics.

`WorldConfig.validate()` (called by World) raises WorldConfigError naming the field, the
value and what is allowed: unknown preset, more robots than the rules allow, a start pose
off the pitch or inside another robot, a timestep that does not divide the control tick.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from field.presets import RulePreset, preset as rule_preset
from robots.interface import CONTROL_DT

# GameController team colours (RoboCupGameControlData.h) as jersey RGBA.
TEAM_COLOURS: dict[str, tuple[float, float, float, float]] = {
    "blue": (0.10, 0.30, 0.90, 1.0),
    "red": (0.85, 0.10, 0.10, 1.0),
    "yellow": (0.95, 0.85, 0.10, 1.0),
    "black": (0.08, 0.08, 0.08, 1.0),
    "white": (0.97, 0.97, 0.97, 1.0),
    "green": (0.10, 0.65, 0.20, 1.0),
    "orange": (1.00, 0.50, 0.05, 1.0),
    "purple": (0.50, 0.15, 0.65, 1.0),
    "brown": (0.45, 0.28, 0.12, 1.0),
    "gray": (0.50, 0.50, 0.50, 1.0),
}

# Chosen from measurements (docs/performance.md, `python -m match.bench physics_settings`):
# 2.5 ms stands as stably as 2 ms and lets falling robots sink about as deep (10 against
# 9 mm) at 25 % more speed; 5 ms runs faster still but lets them sink twice as deep.
DEFAULT_TIMESTEP = 0.0025
# s; the carpet's contact time constant (0.01 s, field/pitch.py) needs a step of at most
# half of it, or MuJoCo silently softens the contact
TIMESTEP_RANGE = (0.0005, 0.005)
# Two start poses closer than this overlap (a standing Nao is about 0.3 m across at the
# arms; its feet span about 0.2 m).
MIN_START_SEPARATION = 0.35        # m
MIN_BALL_CLEARANCE = 0.20          # m, ball centre to a robot's start position


class WorldConfigError(ValueError):
    """A world config field with a bad value: names the field, the value, what is allowed."""


@dataclass(frozen=True)
class PlayerSpec:
    number: int
    start_pose_field: tuple[float, float, float]   # x, y (m), theta (rad), field frame


@dataclass(frozen=True)
class TeamSpec:
    team_number: int          # the GameController's team number (0..255)
    color: str                # one of TEAM_COLOURS
    players: list[PlayerSpec] = field(default_factory=list)


@dataclass(frozen=True, kw_only=True)
class WorldConfig:
    teams: tuple[TeamSpec, TeamSpec]
    preset: str = "current"
    timestep: float = DEFAULT_TIMESTEP
    seed: int = 0
    ball_start: tuple[float, float] = (0.0, 0.0)
    rolling_deceleration: float = 0.4   # m/s^2, seed 5.7.1: carpet measured at about 0.4

    def rules(self) -> RulePreset:
        try:
            return rule_preset(self.preset)
        except ValueError as exc:
            raise WorldConfigError(f"preset: {exc}") from None

    def validate(self) -> RulePreset:
        """The rule preset, after checking every field; WorldConfigError otherwise."""
        rules = self.rules()
        if not isinstance(self.teams, (tuple, list)) or len(self.teams) != 2:
            raise WorldConfigError(f"teams: {self.teams!r}; allowed: exactly two TeamSpec (home, away)")
        lo, hi = TIMESTEP_RANGE
        steps = CONTROL_DT / self.timestep if self.timestep > 0 else 0.0
        if not (lo <= self.timestep <= hi) or abs(steps - round(steps)) > 1e-9:
            raise WorldConfigError(
                f"timestep: {self.timestep!r}; allowed: {lo}..{hi} s dividing the "
                f"{CONTROL_DT} s control tick into whole steps")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise WorldConfigError(f"seed: {self.seed!r}; allowed: an integer >= 0")
        if not (0.0 < self.rolling_deceleration <= 5.0):
            raise WorldConfigError(
                f"rolling_deceleration: {self.rolling_deceleration!r}; allowed: 0 < value <= 5 m/s^2")
        d = rules.field
        hx, hy = d.carpet_length / 2, d.carpet_width / 2
        numbers = set()
        colours = []
        starts: list[tuple[str, tuple[float, float, float]]] = []
        for t, team in enumerate(self.teams):
            where = f"teams[{t}]"
            if not isinstance(team.team_number, int) or not 0 <= team.team_number <= 255:
                raise WorldConfigError(f"{where}.team_number: {team.team_number!r}; allowed: 0..255")
            if team.color not in TEAM_COLOURS:
                raise WorldConfigError(f"{where}.color: {team.color!r}; allowed: {sorted(TEAM_COLOURS)}")
            colours.append(team.color)
            n_max = rules.game.players_per_team
            if len(team.players) > n_max:
                raise WorldConfigError(
                    f"{where}.players: {len(team.players)} robots; allowed: 0..{n_max} "
                    f"(preset {rules.name!r})")
            for i, p in enumerate(team.players):
                pw = f"{where}.players[{i}]"
                if isinstance(p.number, bool) or not isinstance(p.number, int) \
                        or not 1 <= p.number <= rules.game.max_jersey_number:
                    raise WorldConfigError(
                        f"{pw}.number: {p.number!r}; allowed: 1..{rules.game.max_jersey_number}")
                if (t, p.number) in numbers:
                    raise WorldConfigError(f"{pw}.number: {p.number!r}; allowed: unique within the team")
                numbers.add((t, p.number))
                pose = tuple(float(v) for v in p.start_pose_field)
                if len(pose) != 3 or not all(math.isfinite(v) for v in pose):
                    raise WorldConfigError(f"{pw}.start_pose_field: {p.start_pose_field!r}; "
                                           "allowed: finite (x, y, theta)")
                margin = 0.15   # half a robot's footprint stays on the carpet
                if abs(pose[0]) > hx - margin or abs(pose[1]) > hy - margin:
                    raise WorldConfigError(
                        f"{pw}.start_pose_field: {pose!r}; allowed: on the pitch, "
                        f"|x| <= {hx - margin:.2f}, |y| <= {hy - margin:.2f} m")
                for other_name, other in starts:
                    dist = math.hypot(pose[0] - other[0], pose[1] - other[1])
                    if dist < MIN_START_SEPARATION:
                        raise WorldConfigError(
                            f"{pw}.start_pose_field: {pose!r} is {dist:.2f} m from {other_name}; "
                            f"allowed: at least {MIN_START_SEPARATION} m from every other robot")
                starts.append((f"t{t}p{p.number}", pose))
        if self.teams[0].team_number == self.teams[1].team_number:
            raise WorldConfigError(f"teams[1].team_number: {self.teams[1].team_number!r}; "
                                   "allowed: different from teams[0]")
        if colours[0] == colours[1]:
            raise WorldConfigError(f"teams[1].color: {colours[1]!r}; allowed: different from teams[0]")
        bx, by = (float(v) for v in self.ball_start)
        if abs(bx) > hx - d.ball_radius or abs(by) > hy - d.ball_radius:
            raise WorldConfigError(f"ball_start: {self.ball_start!r}; allowed: on the pitch, "
                                   f"|x| <= {hx - d.ball_radius:.2f}, |y| <= {hy - d.ball_radius:.2f} m")
        for name, pose in starts:
            dist = math.hypot(bx - pose[0], by - pose[1])
            if dist < MIN_BALL_CLEARANCE:
                raise WorldConfigError(f"ball_start: {self.ball_start!r} is {dist:.2f} m from {name}; "
                                       f"allowed: at least {MIN_BALL_CLEARANCE} m from every robot")
        return rules


def sideline_start_poses(rules: RulePreset, team: int, count: int) -> list[tuple[float, float, float]]:
    """Start poses on the touch lines of the team's own half (first half: team 0 defends
    -x), facing into the field, as robots are placed before an initial kick-off
    (rulebook, Initial Kick-off). Alternates left and right touch line, goal end first."""
    d = rules.field
    own = -1.0 if team == 0 else 1.0
    spacing = max(MIN_START_SEPARATION + 0.1, (d.half_length - 0.5) / max(1, math.ceil(count / 2)))
    poses = []
    for i in range(count):
        side = 1.0 if i % 2 == 0 else -1.0
        k = i // 2
        x = own * (d.half_length - 0.5 - k * spacing)
        if abs(x) < 0.3:
            raise WorldConfigError(f"players: {count}; allowed: at most {i} on a touch line half "
                                   f"of preset {rules.name!r}")
        poses.append((x, side * d.half_width, -side * math.pi / 2))
    return poses


def standard_config(players_per_team: int | tuple[int, int] = 5, preset: str = "current",
                    **kwargs) -> WorldConfig:
    """A two-team world with robots on their own touch lines (numbers 1..n), the ball on
    the centre spot: what `spl-match world` and the physics benchmark build."""
    counts = (players_per_team, players_per_team) if isinstance(players_per_team, int) else players_per_team
    tmp = WorldConfig(teams=(TeamSpec(1, "blue"), TeamSpec(2, "red")), preset=preset)
    rules = tmp.rules()
    for team, n in enumerate(counts):
        if not 0 <= n <= rules.game.players_per_team:
            raise WorldConfigError(f"players: {n} for team {team}; allowed: 0..{rules.game.players_per_team} "
                                   f"(preset {rules.name!r})")
    teams = tuple(
        TeamSpec(team_number=team + 1, color=("blue", "red")[team],
                 players=[PlayerSpec(i + 1, pose)
                          for i, pose in enumerate(sideline_start_poses(rules, team, n))])
        for team, n in enumerate(counts))
    return WorldConfig(teams=teams, preset=preset, **kwargs)
