"""Scenario files are checked before any process starts: a bad key gives one error naming
the file, the key and what is allowed; a good file gives the world-frame start."""
from __future__ import annotations

import json
import math

import pytest

from match.scenario.checks import ScenarioError
from match.scenario.spec import gc_start_commands, load

GOOD = """
[scenario]
name = "goalie clears a still ball"
duration = 20.0
seeds = [1, 2, 3]
frame = "home"
[wifi]
packet_loss = 0.1
[ball]
position = [-3.9, 0.2]
[[robot]]
team = "home"
number = 1
pose = [-4.3, 0.0, 0.0]
behaviour = "stand"
role = "goalie"
[[robot]]
team = "away"
number = 3
pose = [-3.0, 0.1, 3.14159]
behaviour = "shooter"
script = { target = [-4.5, 0.0], strength = 0.8 }
[[action]]
at = 2.0
kind = "kick_ball"
velocity = [-1.5, 0.2]
[[expect]]
kind = "ball_outside"
region = "own_goal_area"
by = 15.0
"""


def write(tmp_path, text, name="s.toml"):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


def error_of(tmp_path, text) -> str:
    path = write(tmp_path, text)
    with pytest.raises(ScenarioError) as info:
        load(path)
    message = str(info.value)
    assert message.startswith(path + ": ")
    return message


def test_a_good_file_loads_into_world_frame_start_and_plan(tmp_path):
    s = load(write(tmp_path, GOOD))
    assert s.seeds == (1, 2, 3) and s.duration == 20.0
    home, away = s.robots
    assert home.pose_world == pytest.approx((-4.3, 0.0, 0.0))
    assert away.pose_world[:2] == pytest.approx((-3.0, 0.1))
    # the shooter's target in its own team frame (away: turned by pi)
    assert away.script["target"] == pytest.approx([4.5, 0.0])
    assert away.belief_team == pytest.approx((3.0, -0.1, math.remainder(3.14159 + math.pi, 2 * math.pi)))
    assert s.plan.actions[0].tick == 200 and s.plan.actions[0].xy == (-1.5, 0.2)
    conf = s.match_config(seed=2, match_id="t1")
    assert conf.seed == 2 and conf.players == 3 and conf.max_sim_time == 20.0
    assert conf.wifi.packet_loss == pytest.approx(0.1)
    assert [(x.team, x.number) for x in conf.lineup] == [(0, 1), (1, 3)]
    assert json.loads(conf.lineup[1].script)["strength"] == 0.8
    assert conf.ball_start == pytest.approx((-3.9, 0.2))


def test_the_away_frame_turns_every_coordinate(tmp_path):
    text = GOOD.replace('frame = "home"', 'frame = "away"')
    s = load(write(tmp_path, text))
    assert s.robots[0].pose_world[:2] == pytest.approx((4.3, 0.0))
    assert s.ball_world == pytest.approx((3.9, -0.2))
    assert s.plan.actions[0].xy == pytest.approx((1.5, -0.2))


@pytest.mark.parametrize("change, key, allowed", [
    (("duration = 20.0", "duration = -1.0"), "scenario.duration", "a number > 0.0"),
    (("duration = 20.0", "duration = 20.0\nspeed = 2"), "scenario.speed", "allowed keys"),
    (('frame = "home"', 'frame = "left"'), "scenario.frame", "home, away"),
    (("packet_loss = 0.1", "packet_loss = 1.5"), "wifi.packet_loss", "allowed"),
    (("position = [-3.9, 0.2]", "position = [-3.9]"), "ball.position", "[x, y] in metres"),
    (('behaviour = "stand"', 'behaviour = "dance"'), "robot[0].behaviour", "shooter"),
    (('role = "goalie"', 'role = "keeper"'), "robot[0].role", "goalie"),
    (("strength = 0.8 }", "strength = 0.8, aim = 1 }"), "robot[1].script.aim", "allowed keys"),
    (('kind = "kick_ball"', 'kind = "teleport"'), "action[0].kind", "kick_ball"),
    (("at = 2.0", "at = 25.0"), "action[0].at", "<= 20.0"),
    (('region = "own_goal_area"', 'region = "goal"'), "expect[0].region", "own_goal_area"),
    (('kind = "ball_outside"', 'kind = "robot_inside"\nrobot = "home/9"'), "expect[0].robot", "home/1"),
    (("pose = [-3.0, 0.1, 3.14159]", "pose = [-4.1, 0.0, 0.0]"), "robot[1].pose", "at least 0.35 m"),
    (("by = 15.0", "by = 15.0\nuntil = 10.0"), "expect[0].until", ">= by (15.0)"),
    (('kind = "ball_outside"\nregion = "own_goal_area"\nby = 15.0', 'kind = "no_fall"\nfrom = 4.0\nuntil = 2.0'),
     "expect[0].until", ">= from (4.0)"),
    (('kind = "ball_outside"\nregion = "own_goal_area"\nby = 15.0', 'kind = "role_count"\nrole = "strike"'),
     "expect[0].role", "goalie, striker, defender, supporter"),
])
def test_a_bad_key_is_named_with_what_is_allowed(tmp_path, change, key, allowed):
    old, new = change
    assert old in GOOD
    message = error_of(tmp_path, GOOD.replace(old, new, 1))
    assert f": {key}" in message and allowed in message


def test_missing_and_unknown_sections(tmp_path):
    assert "expect: []" in error_of(tmp_path, GOOD.split("[[expect]]")[0])
    assert "fun: unknown section" in error_of(tmp_path, GOOD + "\n[fun]\nx = 1\n")
    assert "scenario.name: missing" in error_of(tmp_path, GOOD.replace('name = "goalie clears a still ball"', ""))
    assert "not valid TOML" in error_of(tmp_path, "[scenario\n")


def test_a_region_rectangle_needs_its_rect(tmp_path):
    text = GOOD.replace('region = "own_goal_area"', 'region = "rectangle"')
    assert "expect[0].rect" in error_of(tmp_path, text)


def test_start_state_commands_walk_the_operator_buttons():
    assert gc_start_commands("INITIAL", "NONE", "home", "current") == []
    assert [c.get("state") for c in gc_start_commands("SET", "NONE", "home", "current")] == ["standby", "ready", "set"]
    playing = gc_start_commands("PLAYING", "KICK_IN", "away", "current")
    assert playing[-2] == {"action": "finish_set_play"}
    assert playing[-1] == {"action": "set_play", "set_play": "kick_in", "team": 1}
    assert [c.get("state") for c in gc_start_commands("PLAYING", "NONE", "home", "spl2012")][:3] == \
        ["ready", "set", "playing"]
