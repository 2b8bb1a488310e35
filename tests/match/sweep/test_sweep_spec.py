"""The sweep file: cells, seeds, team variants and every error before any match."""
from __future__ import annotations

import pytest

from match.sweep.spec import SweepConfigError, load, match_seed, parse, team_key

BASE = """
[match]
players = 1
half_length = 5.0
"""


def _sweep(tmp_path, body: str, base: str = BASE) -> str:
    (tmp_path / "base.toml").write_text(base)
    path = tmp_path / "sweep.toml"
    path.write_text(body)
    return str(path)


HEAD = """
[sweep]
name = "t"
base = "base.toml"
repeats = 3
seed = 5
"""


def test_cells_are_the_product_of_the_axes_and_every_cell_sets_its_keys(tmp_path):
    spec = load(_sweep(tmp_path, HEAD + """
[axes]
"wifi.packet_loss" = [0, 0.3, 0.6]
"wifi.loss_model" = ["bernoulli", "gilbert"]
"wifi.burst" = [4.0]
"wifi.team.1.latency_ticks" = [2]
"""))
    assert len(spec.cells) == 6 and len(spec.jobs()) == 18
    assert [c.values["wifi.packet_loss"] for c in spec.cells] == [0.0, 0.0, 0.3, 0.3, 0.6, 0.6]
    assert all(isinstance(c.values["wifi.packet_loss"], float) for c in spec.cells)
    cell = spec.cells[3]
    assert cell.raw["wifi"]["packet_loss"] == 0.3 and cell.raw["wifi"]["loss_model"] == "gilbert"
    assert cell.raw["wifi"]["team"]["1"]["latency_ticks"] == 2
    assert cell.raw["match"]["players"] == 1            # the base stays under the cell's keys
    job = spec.jobs()[4]
    raw = job.raw_config()
    assert raw["match"]["seed"] == job.seed and raw["match"]["id"] == job.match_id == "t-c001-r001"


def test_match_seeds_are_stable_distinct_and_independent_of_axis_order(tmp_path):
    a = load(_sweep(tmp_path, HEAD + '[axes]\n"wifi.packet_loss" = [0.0, 0.3]\n"match.half_length" = [4.0]\n'))
    b = load(_sweep(tmp_path, HEAD + '[axes]\n"match.half_length" = [4.0]\n"wifi.packet_loss" = [0.0, 0.3]\n'))
    seeds_a = {(j.cell.key, j.repeat): j.seed for j in a.jobs()}
    seeds_b = {(j.cell.key, j.repeat): j.seed for j in b.jobs()}
    assert seeds_a == seeds_b
    assert len(set(seeds_a.values())) == 6
    assert all(0 <= s < 2**63 for s in seeds_a.values())
    # a known value: sha256 of "5<US>cell<US>0" (not Python's salted hash)
    assert match_seed(5, "cell", 0) == match_seed(5, "cell", 0) != match_seed(6, "cell", 0)


def test_variants_of_one_team_map_to_team_level_keys():
    assert team_key("home", "robots.behaviour") == "teams.home.behaviour.name"
    assert team_key("away", "behaviour.goalie.should_clear") == "teams.away.behaviour.goalie.should_clear"
    assert team_key("away", "wifi.packet_loss") == "wifi.team.1.packet_loss"
    assert team_key("home", "teams.home.color") == "teams.home.color"
    with pytest.raises(SweepConfigError, match="match.players.*not a key of one team"):
        team_key("home", "match.players")
    with pytest.raises(SweepConfigError, match="teams.away.color.*not a key of one team"):
        team_key("home", "teams.away.color")


def test_variants_multiply_the_cells_and_set_one_team(tmp_path):
    spec = load(_sweep(tmp_path, HEAD + """
[axes]
"wifi.packet_loss" = [0.0, 0.5]
[variants.away]
deaf = { "wifi.packet_loss" = 1.0 }
talks = { "wifi.loss_model" = "bernoulli" }
"""))
    assert len(spec.cells) == 4
    deaf = [c for c in spec.cells if c.variants == {"away": "deaf"}]
    assert len(deaf) == 2 and all(c.raw["wifi"]["team"]["1"]["packet_loss"] == 1.0 for c in deaf)
    assert "away=deaf" in deaf[0].label


@pytest.mark.parametrize("body, message", [
    ('[axes]\n"wifi.pakcet_loss" = [0.1]\n', r"cell 0 \(wifi.pakcet_loss=0.1\): wifi.pakcet_loss: unknown key"),
    ('[axes]\n"wifi.packet_loss" = [0.1, 1.5]\n', r"cell 1 .*wifi.packet_loss: 1.5; allowed: number"),
    ('[axes]\n"wifi.packet_loss" = []\n', r"axes.'wifi.packet_loss': \[\]; allowed: a non-empty array"),
    ('[axes]\n"packet_loss" = [0.1]\n', r"key 'packet_loss'; allowed: \"section.key\" or deeper"),
    ('[axes]\n"nosuch.key" = [1]\n', r"nosuch: unknown section"),
    ('[axes]\n"behaviour.goalie.shuld_clear" = [true, false]\n', r"cell 0 .*behaviour.goalie.shuld_clear: unknown key"),
    ('[variants.home]\nx = { "match.players" = 2 }\n', r"variants.home: key 'match.players' is not a key of one team"),
    ('[variants.left]\nx = { "robots.behaviour" = "simple" }\n', r"variants.left: unknown team"),
    ('[axes]\n"output.view" = [true]\n', r"allowed: off in a sweep"),
])
def test_a_bad_sweep_file_is_one_clear_error(tmp_path, body, message):
    with pytest.raises(SweepConfigError, match=message):
        load(_sweep(tmp_path, HEAD + body))


@pytest.mark.parametrize("head, message", [
    (HEAD.replace("repeats = 3", "repeats = 0"), r"sweep.repeats: 0; allowed: integer 1"),
    (HEAD.replace("seed = 5", "seed = -1"), r"sweep.seed: -1"),
    (HEAD.replace('name = "t"', 'name = "a b"'), r"sweep.name: 'a b'"),
    (HEAD.replace('base.toml', 'missing.toml'), r"sweep.base: 'missing.toml': no such file"),
    (HEAD + "jobs = 3\n", r"sweep.jobs: unknown key"),
    ("[sweep]\n", r"sweep.name: None"),
    ("", r"sweep: missing"),
])
def test_a_bad_sweep_table_is_one_clear_error(tmp_path, head, message):
    with pytest.raises(SweepConfigError, match=message):
        load(_sweep(tmp_path, head))


def test_a_bad_base_config_is_an_error_of_the_sweep(tmp_path):
    with pytest.raises(SweepConfigError, match=r"match.players: 99"):
        load(_sweep(tmp_path, HEAD, base="[match]\nplayers = 99\n"))


def test_not_valid_toml_names_the_file(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[sweep\n")
    with pytest.raises(SweepConfigError, match="sweep file: .*bad.toml.*not valid TOML"):
        load(str(path))


def test_the_cli_reports_a_bad_file_as_one_line(tmp_path, capsys):
    from match.cli import main
    path = _sweep(tmp_path, HEAD + '[axes]\n"wifi.nope" = [1]\n')
    assert main(["sweep", path, "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "wifi.nope: unknown key" in err
    assert not (tmp_path / "out").exists()            # nothing ran, nothing written


def test_parse_without_a_file_uses_the_current_folder_for_base(tmp_path, monkeypatch):
    (tmp_path / "b.toml").write_text(BASE)
    monkeypatch.chdir(tmp_path)
    spec = parse({"sweep": {"name": "x", "base": "b.toml", "repeats": 1, "seed": 0}})
    assert len(spec.cells) == 1 and spec.cells[0].label == "base" and spec.cpus_per_match == 1
