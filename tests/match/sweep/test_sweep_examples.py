"""The example sweeps are valid sweep files (every cell resolved) of the size they say."""
from __future__ import annotations

import pytest

from match.config import BEHAVIOURS
from match.sweep.spec import SweepConfigError, load


def test_loss_sweep_is_packet_loss_times_loss_model_of_5v5():
    spec = load("examples/sweeps/loss.toml")
    assert [(c.values["wifi.packet_loss"], c.values["wifi.loss_model"]) for c in spec.cells] == [
        (p, m) for p in (0.0, 0.3, 0.6) for m in ("bernoulli", "gilbert")]
    assert spec.players == 5 and spec.repeats >= 10


def test_talk_sweep_has_a_deaf_team_both_ways_round():
    spec = load("examples/sweeps/talk.toml")
    deaf = [(c.raw["wifi"]["team"]["0"]["packet_loss"], c.raw["wifi"]["team"]["1"]["packet_loss"])
            for c in spec.cells]
    assert deaf == [(0.0, 1.0), (1.0, 1.0), (0.0, 0.0), (1.0, 0.0)]


def test_goalie_variant_sweep_needs_the_per_team_behaviour_keys():
    """Valid once match/config.py has teams.SIDE.behaviour and the seed behaviour; until
    then the one error names the key."""
    if "runswift2012" in BEHAVIOURS:
        spec = load("examples/sweeps/goalie_variant.toml")
        assert [c.variants for c in spec.cells] == [{"home": "seed_goalie"}, {"home": "no_clear"}]
        assert spec.cells[1].raw["teams"]["home"]["behaviour"]["goalie"]["should_clear"] is False
    else:
        with pytest.raises(SweepConfigError, match=r"cell 0 \(home=seed_goalie\): teams.home.behaviour"):
            load("examples/sweeps/goalie_variant.toml")
