"""The scenario suite (scenarios/**/*.toml) as test items, one per scenario: each runs
through the real match processes over its seeds and must meet its pass rate. By default
the files marked `fast = true` run (the README's bounded test command); SPL_LONG=1 runs
every file. Every file, fast or not, must load (its keys are checked here)."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from match.scenario import spec
from match.scenario.report import scenario_line
from match.scenario.runner import run_all

SUITE = Path(__file__).resolve().parents[3] / "scenarios"
FILES = sorted(SUITE.rglob("*.toml"))
LONG = os.environ.get("SPL_LONG") == "1"
# the goalie's behaviour may not be installed in this tree yet: its files still load
BEHAVIOURS = spec.available_behaviours()


def _id(path: Path) -> str:
    return str(path.relative_to(SUITE).with_suffix(""))


def _fast(path: Path) -> bool:
    try:
        return spec.load(path, BEHAVIOURS).fast
    except spec.ScenarioError:
        return True   # a broken file runs by default too: its test shows the error


def _selected() -> list[Path]:
    return FILES if LONG else [p for p in FILES if _fast(p)]


def test_the_suite_has_at_least_forty_scenarios_each_citing_its_source():
    assert len(FILES) >= 40
    for path in FILES:
        text = path.read_text()
        assert text.startswith("#"), f"{path}: no comment naming its seed section or case"


@pytest.mark.parametrize("path", FILES, ids=_id)
def test_every_scenario_file_loads(path):
    scenario = spec.load(path, BEHAVIOURS)
    assert scenario.expectations and scenario.seeds


@pytest.mark.long
@pytest.mark.parametrize("path", _selected(), ids=_id)
def test_scenario(path):
    """Bounded by default: the fast files on their first seed; SPL_LONG=1: every file on
    every seed, judged against its pass rate."""
    scenario = spec.load(path)
    result, = run_all([scenario], seeds=None if LONG else scenario.seeds[:1])
    assert result.ok, scenario_line(result)
