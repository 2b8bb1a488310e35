"""`spl-match scenario` end to end: a bad file stops everything before any process with
one clear line; a real run whose expectation fails exits 1 and names the expectation, the
seed, the time and the value, in its line and in the JSON report."""
from __future__ import annotations

import json
import re

from match.cli import main

RUN = """# test: a standing robot, one expectation that holds and one that cannot
[scenario]
name = "one holds, one fails"
duration = 2.0
seeds = [4]

[ball]
position = [1.0, 0.0]

[[robot]]
team = "home"
number = 1
pose = [-2.0, 0.0, 0.0]
behaviour = "stand"

[[expect]]
kind = "robot_never_outside"
robot = "home/1"
region = "own_half"

[[expect]]
kind = "distance_to"
robot = "home/1"
point = [0.0, 0.0]
tolerance = 0.3
by = 1.5
"""


def test_a_bad_file_is_one_line_and_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text(RUN.replace('kind = "distance_to"', 'kind = "distance"'))
    good = tmp_path / "good.toml"
    good.write_text(RUN)
    assert main(["scenario", str(good), str(bad), "--report", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert f"{bad}: expect[1].kind: 'distance'; allowed:" in err[0] and "distance_to" in err[0]
    assert not (tmp_path / "r.json").exists()   # nothing ran


def test_a_failing_expectation_names_seed_time_and_value(tmp_path, capsys):
    path = tmp_path / "run.toml"
    path.write_text(RUN)
    report = tmp_path / "report.json"
    code = main(["scenario", str(path), "--report", str(report), "--record", str(tmp_path / "logs")])
    out = capsys.readouterr().out
    assert code == 1
    assert "FAIL 0/1 seeds" in out
    assert re.search(r"expect\[1\] distance_to\(robot=home/1, point=\[0.0, 0.0\], tolerance=0.3, by=1.5\): "
                     r"seed 4, at 1\.[45]\d s: home/1 at \(-2\.00, ", out)
    assert "2.00 m from (0.00, 0.00)" in out
    data = json.loads(report.read_text())
    seed = data["results"][0]["seeds"][0]
    assert seed["seed"] == 4 and not seed["passed"]
    assert [f["expectation"].split()[0] for f in seed["failures"]] == ["expect[1]"]
    assert (tmp_path / "logs" / "run-seed4.mcap").is_file()   # kept for spl-match replay
