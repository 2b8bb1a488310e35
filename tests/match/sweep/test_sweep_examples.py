"""The example sweeps are valid sweep files (every cell resolved) of the size they say."""
from __future__ import annotations

import pytest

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


def test_goalie_variant_sweep_sets_one_teams_behaviour_and_goalie_parameters():
    spec = load("examples/sweeps/goalie_variant.toml")
    assert [c.variants for c in spec.cells] == [{"home": "seed_goalie"}, {"home": "no_clear"}]
    home = spec.cells[1].raw["teams"]["home"]["behaviour"]
    assert home["name"] == "runswift2012" and home["goalie"]["should_clear"] is False


def test_a_variant_naming_an_unknown_behaviour_parameter_is_one_error_before_anything_runs(tmp_path):
    (tmp_path / "base.toml").write_text("[match]\nplayers = 1\n")
    (tmp_path / "s.toml").write_text('[sweep]\nname = "x"\nbase = "base.toml"\nrepeats = 1\nseed = 1\n'
                                     '[variants.home]\nbad = { "behaviour.goalie.shuld_clear" = false }\n')
    with pytest.raises(SweepConfigError, match="shuld_clear"):
        load(str(tmp_path / "s.toml"))
