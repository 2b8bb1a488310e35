"""SPL rule presets as frozen data (SI units).

Each value carries its rulebook source. `current` follows the current SPL rulebook
(RoboCup-SPL/Rules; the figures with their sources in docs/reference.md); `spl2012` the 2012 rulebook
the seed thesis played under (Mexico City 2012).
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace


@dataclass(frozen=True)
class FieldDims:
    """Pitch geometry in metres. Lengths along x (goal to goal), widths along y."""

    # Rulebook (current, Field Construction): "measurements on this diagram are made to the
    # center of lines", so the goal lines' centres are at x = +-length/2, areas likewise.
    length: float            # between the goal lines' centres
    width: float             # between the touch lines' centres
    line_width: float
    goal_area_length: float  # depth into the field from the goal line
    goal_area_width: float
    penalty_area_length: float | None  # None: the preset has no separate penalty area
    penalty_area_width: float | None
    penalty_mark_distance: float  # from the goal line to the mark's centre
    penalty_mark_size: float
    centre_circle_diameter: float
    border_strip: float      # carpet beyond the lines on every side
    goal_inner_width: float  # between the posts' inner faces
    goal_depth: float
    goal_height: float       # crossbar's lower edge
    post_diameter: float
    ball_diameter: float
    ball_mass: float
    # 2012 rules only (section Lines): invisible throw-in lines 400 mm inside the touch
    # lines, 4 m long, centred; the ball is replaced on them. None: kick-in on the touch line.
    throw_in_line_inset: float | None = None
    throw_in_line_length: float | None = None

    @property
    def half_length(self) -> float:
        return self.length / 2.0

    @property
    def half_width(self) -> float:
        return self.width / 2.0

    @property
    def carpet_length(self) -> float:
        return self.length + 2.0 * self.border_strip

    @property
    def carpet_width(self) -> float:
        return self.width + 2.0 * self.border_strip

    @property
    def ball_radius(self) -> float:
        return self.ball_diameter / 2.0


@dataclass(frozen=True)
class GameRules:
    """Timing, team size and communication rules (seconds, counts)."""

    players_per_team: int          # on the field at once
    max_jersey_number: int
    half_duration: float
    half_time_break: float         # rules' value; the simulator shortens it by config
    ready_duration: float
    kickoff_ball_free_after: float  # ball free after kick-off, or when touched
    set_play_duration: float | None  # None: preset has no set plays (2012: throw-in only)
    penalty_kick_duration: float
    global_game_stuck: float
    timeouts_per_team: int
    mercy_goal_difference: int | None
    message_budget: int | None     # team messages per game; None: no budget in this preset
    message_budget_per_extra_minute: int
    message_max_bytes: int
    team_port_base: int            # UDP team port = base + team number
    penalty_duration: float        # standard removal penalty
    penalty_increment: float       # per earlier incremental infraction of the team
    illegal_position_in_set_penalty: float
    motion_in_set_penalty: float
    set_play_defender_distance: float
    shootout_shots: int
    shootout_sudden_death_shots: int
    shootout_shot_duration: float


@dataclass(frozen=True)
class RulePreset:
    name: str
    field: FieldDims
    game: GameRules

    def with_overrides(self, **game_overrides: float) -> "RulePreset":
        """A copy with some GameRules values changed (scenarios, sweeps shorten games)."""
        known = {f.name for f in fields(GameRules)}
        for key, value in game_overrides.items():
            if key not in known:
                raise ValueError(
                    f"rules override {key!r}={value!r}: unknown; allowed: {sorted(known)}")
        return replace(self, game=replace(self.game, **game_overrides))


CURRENT = RulePreset(
    name="current",
    field=FieldDims(
        length=9.0,                   # rulebook: field 9000 mm
        width=6.0,                    # rulebook: 6000 mm
        line_width=0.05,              # 50 mm
        goal_area_length=0.6,         # goal area 600 x 2200 mm
        goal_area_width=2.2,
        penalty_area_length=1.65,     # penalty area 1650 x 4000 mm
        penalty_area_width=4.0,
        penalty_mark_distance=1.3,    # 1300 mm from the goal line
        penalty_mark_size=0.1,        # 100 mm wide
        centre_circle_diameter=1.5,   # 1500 mm
        border_strip=0.7,             # 700 mm (carpet 10400 x 7400)
        goal_inner_width=1.5,         # 1500 mm between posts
        goal_depth=0.5,               # 500 mm
        goal_height=0.8,              # 800 mm
        post_diameter=0.1,            # 100 mm, white
        ball_diameter=0.1,            # 100 mm
        ball_mass=0.044,              # 44 g
    ),
    game=GameRules(
        players_per_team=7,           # Champions Cup: up to 7 (Challenge Shield 5)
        max_jersey_number=20,
        half_duration=600.0,          # 10 min
        half_time_break=600.0,        # 10 min
        ready_duration=45.0,          # ready phase up to 45 s
        kickoff_ball_free_after=10.0,
        set_play_duration=30.0,
        penalty_kick_duration=30.0,
        global_game_stuck=30.0,
        timeouts_per_team=1,
        mercy_goal_difference=10,
        message_budget=1200,          # per team per game
        message_budget_per_extra_minute=60,
        message_max_bytes=128,
        team_port_base=10000,
        penalty_duration=45.0,
        penalty_increment=10.0,
        illegal_position_in_set_penalty=15.0,
        motion_in_set_penalty=15.0,
        set_play_defender_distance=0.75,
        shootout_shots=3,
        shootout_sudden_death_shots=3,
        shootout_shot_duration=30.0,
    ),
)

SPL2012 = RulePreset(
    name="spl2012",
    field=FieldDims(
        length=6.0,                   # 2012 rules: field 6000 x 4000 mm
        width=4.0,
        line_width=0.05,              # 50 mm
        goal_area_length=0.6,         # 2012 "penalty area" 600 x 2200 mm (the goal box of seed ch. 5)
        goal_area_width=2.2,
        penalty_area_length=None,     # no separate larger area in 2012
        penalty_area_width=None,
        penalty_mark_distance=1.8,    # 1800 mm from the goal line
        penalty_mark_size=0.1,
        centre_circle_diameter=1.2,   # 1200 mm
        border_strip=0.7,             # 700 mm (carpet 7400 x 5400)
        goal_inner_width=1.4,         # 1400 mm between posts
        goal_depth=0.5,
        goal_height=0.8,
        post_diameter=0.1,
        ball_diameter=0.065,          # orange street-hockey ball, 65 mm
        ball_mass=0.055,              # 55 g
        throw_in_line_inset=0.4,      # 2012 rules, Lines: 400 mm from the outside lines
        throw_in_line_length=4.0,     # 2012 rules, Lines: each throw-in line 4 m long
    ),
    game=GameRules(
        players_per_team=4,           # 2012: 4 robots a team
        max_jersey_number=4,
        half_duration=600.0,
        half_time_break=600.0,
        ready_duration=45.0,
        kickoff_ball_free_after=10.0,
        set_play_duration=None,       # 2012: ball out -> referee throw-in, no set plays
        penalty_kick_duration=60.0,   # 2012 penalty shot: 1 min
        global_game_stuck=30.0,
        timeouts_per_team=1,
        mercy_goal_difference=None,
        message_budget=None,          # 2012: no per-game message budget
        message_budget_per_extra_minute=0,
        message_max_bytes=128,        # the simulator applies the modern limit in both presets
        team_port_base=10000,
        penalty_duration=30.0,        # 2012: 30 s removal
        penalty_increment=0.0,
        illegal_position_in_set_penalty=30.0,
        motion_in_set_penalty=30.0,
        set_play_defender_distance=0.0,
        shootout_shots=5,
        shootout_sudden_death_shots=0,
        shootout_shot_duration=60.0,
    ),
)

PRESETS: dict[str, RulePreset] = {p.name: p for p in (CURRENT, SPL2012)}


def preset(name: str) -> RulePreset:
    """The preset named `name`, or a ValueError naming the allowed names."""
    try:
        return PRESETS[name]
    except KeyError:
        raise ValueError(f"rules preset {name!r}: unknown; allowed: {sorted(PRESETS)}") from None
