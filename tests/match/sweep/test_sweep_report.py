"""The report from rows: its numbers are the rows' (synthetic rows, no matches)."""
from __future__ import annotations

import json
import math

import pytest

from match.sweep.dataset import ResultsFolder, read_rows
from match.sweep.player import base_row, task_of
from match.sweep.report import write_report
from match.sweep.rows import STATUS_CRASH, STATUS_OK, result_fields
from match.sweep.spec import load
from match.sweep.stats import bootstrap_mean, permutation_test, wilson

SWEEP = """
[sweep]
name = "synthetic"
base = "base.toml"
repeats = 6
seed = 2
[axes]
"wifi.packet_loss" = [0.0, 0.3, 0.6]
"wifi.loss_model" = ["bernoulli", "gilbert"]
"wifi.burst" = [4.0]
"""


def _summary(home: int, away: int, handoffs: int) -> dict:
    goals = [{"sim_time": 10.0 + i, "team": 0, "scorer": 1} for i in range(home)] + \
            [{"sim_time": 50.0 + i, "team": 1, "scorer": None} for i in range(away)]
    return {"score": [home, away], "goals": goals, "complete": True,
            "robots": [{"team": 0, "number": 1, "falls": 1}, {"team": 1, "number": 1, "falls": 2}],
            "penalties": [{"team": 1, "number": 1}],
            "team_messages": [{"team": 0, "sent": 100, "lost": 7, "delivered": 93, "over_budget": 0},
                              {"team": 1, "sent": 90, "lost": 30, "delivered": 60, "over_budget": 1}],
            "behaviour": [{"team": 0, "no_striker_share": 0.1, "multi_striker_share": 0.2,
                           "handoffs": handoffs, "goalie_state_share": {"guard": 0.9, "clear": 0.1},
                           "dives": 1, "saves": 0},
                          {"team": 1, "no_striker_share": 0.0, "multi_striker_share": 0.0, "handoffs": 0,
                           "goalie_state_share": {"guard": 1.0}, "dives": 0, "saves": 2}]}


@pytest.fixture
def folder(tmp_path):
    (tmp_path / "base.toml").write_text("[match]\nplayers = 1\n")
    (tmp_path / "s.toml").write_text(SWEEP)
    spec = load(str(tmp_path / "s.toml"))
    out = ResultsFolder(tmp_path / "out", spec)
    out.open(resume=False)
    for i, job in enumerate(spec.jobs()):
        task = task_of(job)
        if i == 5:   # one crashed match: listed, not counted
            out.write({**base_row(task), "status": STATUS_CRASH, "error": "worker exited with -9"})
            continue
        home, away = (i * 7) % 3, (i * 5 + job.cell.index) % 4
        out.write({**base_row(task), **result_fields({"rtf": 1.0, "sim_time": 30.0}, _summary(home, away, i % 4)),
                   "status": STATUS_OK, "wall_time": 12.0})
    return tmp_path / "out"


def test_rows_carry_the_summary_fields(folder):
    rows = read_rows(folder).to_pylist()
    ok = [r for r in rows if r["status"] == STATUS_OK]
    r = ok[0]
    assert r["goal_teams"] == [0] * r["score_home"] + [1] * r["score_away"]
    assert r["falls_home"] == 1 and r["falls_away"] == 2 and r["penalties_away"] == 1
    assert r["msgs_lost_away"] == 30 and r["msgs_over_budget_away"] == 1
    assert r["multi_striker_share_home"] == pytest.approx(0.2) and r["saves_away"] == 2
    assert json.loads(r["goalie_states_home"]) == {"clear": 0.1, "guard": 0.9}
    assert {r["axis:wifi.loss_model"] for r in rows} == {"bernoulli", "gilbert"}
    assert len(rows) == 36 and len(ok) == 35


def test_report_numbers_equal_the_rows(folder):
    path = write_report(folder)
    report = json.loads((folder / "report.json").read_text())
    rows = read_rows(folder).to_pylist()
    assert report["rows"] == 36 and report["ok"] == 35 and report["failed"] == 1
    for cell in report["cells"]:
        ok = [r for r in rows if r["cell"] == cell["cell"] and r["status"] == STATUS_OK]
        assert cell["n"] == len(ok)
        wins = sum(r["score_home"] > r["score_away"] for r in ok)
        assert cell["win"]["count"] == wins
        assert [cell["win"]["share"], cell["win"]["low"], cell["win"]["high"]] == \
            pytest.approx(list(wilson(wins, len(ok))))
        assert cell["draw"]["count"] + cell["loss"]["count"] + wins == len(ok)
        assert cell["goals_for"]["mean"] == pytest.approx(sum(r["score_home"] for r in ok) / len(ok))
        assert cell["goal_diff"]["mean"] == pytest.approx(
            bootstrap_mean([r["score_home"] - r["score_away"] for r in ok])[0])
        assert cell["behaviour"]["handoffs_home"]["mean"] == pytest.approx(
            sum(r["handoffs_home"] for r in ok) / len(ok))
        assert cell["behaviour"]["goalie_states_home"]["guard"]["mean"] == pytest.approx(0.9)
        totals = [r["score_home"] + r["score_away"] for r in ok]
        assert cell["goals_total"]["mean"] == pytest.approx(sum(totals) / len(ok))
        reference = [r for r in rows if r["cell"] == 0 and r["status"] == STATUS_OK]
        if cell["cell"] == 0:
            assert math.isnan(cell["behaviour"]["handoffs_home"]["p_vs_reference"])
        else:   # the stated test on the rows' own values
            assert cell["behaviour"]["handoffs_home"]["p_vs_reference"] == pytest.approx(permutation_test(
                [r["handoffs_home"] for r in ok], [r["handoffs_home"] for r in reference]))
            assert cell["goals_total"]["p_vs_reference"] == pytest.approx(permutation_test(
                totals, [r["score_home"] + r["score_away"] for r in reference]))
    text = path.read_text()
    # the per-team figures: a row a figure and team, a column a cell
    assert "| figure | team | " + " | ".join(f"c{c['cell']}" for c in report["cells"]) + " |" in text
    row = next(line for line in text.splitlines() if line.startswith("| handoffs | home | "))
    cols = row.split(" | ")[2:]
    for cell, col in zip(report["cells"], cols):
        b = cell["behaviour"]["handoffs_home"]
        assert col.strip(" |").startswith(f"{b['mean']:.2f} [{b['low']:.2f}, {b['high']:.2f}]")
        assert col.strip(" |").endswith("*") == (b["p_vs_reference"] < 0.05)
    for cell in report["cells"]:
        assert f"| c{cell['cell']} | {cell['label']} | {cell['n']} |" in text
    assert "Wilson" in text and "bootstrap" in text and "permutation test" in text
    assert "synthetic-c000-r005 (crash): worker exited with -9" in text
    for png in ("outcomes", "goals", "goal_diff_vs_loss", "behaviour"):
        data = (folder / "plots" / f"{png}.png").read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000
        assert f"plots/{png}.png" in text


def test_report_of_a_folder_without_rows_is_one_clear_error(tmp_path):
    from match.cli import main
    assert main(["report", str(tmp_path)]) == 2


def test_a_results_folder_of_another_sweep_is_refused(folder, tmp_path):
    (tmp_path / "s2.toml").write_text(SWEEP.replace("seed = 2", "seed = 3"))
    other = ResultsFolder(folder, load(str(tmp_path / "s2.toml")))
    with pytest.raises(ValueError, match="holds the results of another sweep"):
        other.open(resume=True)
    same = ResultsFolder(folder, load(str(tmp_path / "s.toml")))
    with pytest.raises(ValueError, match="already has results of this sweep; allowed: --resume"):
        same.open(resume=False)
    same.open(resume=True)
    assert len(same.done()) == 36
    (tmp_path / "s3.toml").write_text(SWEEP.replace("repeats = 6", "repeats = 9"))
    more = load(str(tmp_path / "s3.toml"))          # a later sitting with more repeats
    ResultsFolder(folder, more).open(resume=True)
    assert len([j for j in more.jobs() if j.match_id not in same.done()]) == 18
