"""The goalie in physics, through the real process set (world, GameController, one process
per robot, WiFi): scenarios/goalie_physics/, one seed each (the scenario suite runs all
their seeds with SPL_LONG=1). Issue 13's checks: a ball rolled at the goal from 3 m at 2 m/s
toward each third is met by the matching dive; a goalie placed beside the goal returns
around the post and squats; a still ball in the goal area is cleared out of it (on all
three of its seeds: a ghost ball from false positives at the feet once held the goalie)."""
from __future__ import annotations

from pathlib import Path

import pytest

from match.scenario import spec
from match.scenario.report import scenario_line
from match.scenario.runner import run_all

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios" / "goalie_physics"


@pytest.mark.parametrize("name", ["shot_left_third", "shot_centre_third", "shot_right_third",
                                  "return_around_post_and_squat"])
def test_goalie_in_physics(name):
    scenario = spec.load(SCENARIOS / f"{name}.toml")
    result, = run_all([scenario], seeds=[scenario.seeds[0]])
    assert result.ok, scenario_line(result)


def test_still_ball_in_the_goal_area_is_cleared_on_every_seed():
    scenario = spec.load(SCENARIOS / "still_ball_in_goal_area_cleared.toml")
    results = run_all([scenario], seeds=list(scenario.seeds))
    assert len(results) == 1 and results[0].ok, scenario_line(results[0])
