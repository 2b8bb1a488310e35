"""Sweeps of real matches (the real process set) on both backends: rows as matches end,
a killed sweep resumed completes, resume then plays nothing, the report equals the rows.

Bounded by default: 1 v 1 with 4 s halves; SPL_LONG=1: 3 v 3 with 30 s halves (the
issue's size)."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from match.sweep.backends import LocalBackend, RayBackend
from match.sweep.dataset import read_rows, schema
from match.sweep.rows import STATUS_OK
from match.sweep.spec import load
from match.sweep.sweeper import run_sweep
from tests.conftest import long_scale
from tests.polling import wait_for

FULL = long_scale() == 1.0
PLAYERS = 3 if FULL else 1
HALF = 30.0 if FULL else 4.0
MATCH_WALL_LIMIT = 600.0 if FULL else 240.0   # s: a bound on one match, never a timing claim


def _sweep_file(tmp_path: Path, name: str) -> str:
    (tmp_path / "base.toml").write_text(
        f"[match]\nplayers = {PLAYERS}\nhalf_length = {HALF}\nhalf_time_break = 1.0\n")
    path = tmp_path / f"{name}.toml"
    path.write_text(f'[sweep]\nname = "{name}"\nbase = "base.toml"\nrepeats = 2\nseed = 11\n'
                    'cpus_per_match = 1\n[axes]\n"wifi.packet_loss" = [0.0, 0.5]\n')
    return str(path)


def _check_rows(out: Path, spec) -> list[dict]:
    table = read_rows(out)
    assert table.schema.equals(schema(spec))
    rows = table.to_pylist()
    assert sorted(r["match_id"] for r in rows) == sorted(j.match_id for j in spec.jobs())
    seeds = {j.match_id: j.seed for j in spec.jobs()}
    for r in rows:
        assert r["status"] == STATUS_OK, r["error"]
        assert r["seed"] == seeds[r["match_id"]]
        assert r["sim_time"] >= 2 * HALF                # the whole match was played
        assert r["score_home"] + r["score_away"] == len(r["goal_times"])
        assert r["msgs_sent_home"] > 0 and r["falls_home"] is not None
        assert r["summary_complete"] is True
        assert (out / "summaries" / f"{r['match_id']}.summary.json").exists()
    assert not list((out / "logs").iterdir())           # no --keep-logs: no logs kept
    return rows


def _check_report(out: Path, rows: list[dict]) -> None:
    report = json.loads((out / "report.json").read_text())
    assert report["ok"] == len(rows) == 4
    for cell in report["cells"]:
        mine = [r for r in rows if r["cell"] == cell["cell"]]
        assert cell["n"] == len(mine) == 2
        assert cell["win"]["count"] == sum(r["winner"] == "home" for r in mine)
        assert cell["goals_against"]["mean"] == pytest.approx(sum(r["score_away"] for r in mine) / 2)
    text = (out / "report.md").read_text()
    assert all(f"| c{c['cell']} | {c['label']} | 2 |" in text for c in report["cells"])
    for png in ("outcomes", "goals", "goal_diff_vs_loss", "behaviour"):
        assert (out / "plots" / f"{png}.png").stat().st_size > 5000


@pytest.mark.long
def test_a_killed_local_sweep_resumed_completes_and_a_second_resume_plays_nothing(tmp_path):
    path = _sweep_file(tmp_path, "killed")
    spec = load(path)
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "match.cli", "sweep", path, "--out", str(out),
                             "--jobs", "2", "--no-progress"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        assert wait_for(lambda: any((out / "rows").glob("*.parquet")) or proc.poll() is not None,
                        timeout=MATCH_WALL_LIMIT, period=0.1)
        assert proc.poll() is None, proc.stderr.read().decode()
    finally:
        os.kill(proc.pid, signal.SIGKILL)                # no clean-up of any kind
        proc.wait(timeout=30)
    first = {p.stem for p in (out / "rows").glob("*.parquet")}
    assert 1 <= len(first) < 4
    assert not list((out / "rows").glob("*.tmp"))      # a row file is whole or absent
    outcome = run_sweep(spec, out, LocalBackend(2), resume=True, progress=False)
    assert outcome.skipped == len(first) and outcome.played == 4 - len(first) and outcome.failed == 0
    rows = _check_rows(out, spec)
    _check_report(out, rows)
    again = run_sweep(spec, out, LocalBackend(2), resume=True, progress=False)
    assert (again.played, again.skipped) == (0, 4)
    assert read_rows(out).to_pylist() == rows         # nothing rewritten


@pytest.mark.long
def test_a_ray_sweep_on_a_local_ray_writes_the_same_rows(tmp_path):
    path = _sweep_file(tmp_path, "ray")
    spec = load(path)
    out = tmp_path / "out"
    outcome = run_sweep(spec, out, RayBackend(cpus_per_match=1, num_cpus=2), progress=False,
                        keep_logs=True)
    assert (outcome.played, outcome.failed) == (4, 0)
    rows = read_rows(out).to_pylist()
    for r in rows:                                     # --keep-logs: each match's log is kept
        assert r["status"] == STATUS_OK, r["error"]
        assert r["log_path"] and Path(r["log_path"]).stat().st_size > 0
    assert sorted(r["seed"] for r in rows) == sorted(j.seed for j in spec.jobs())
    _check_report(out, rows)
    again = run_sweep(spec, out, RayBackend(cpus_per_match=1, num_cpus=2), resume=True, progress=False)
    assert (again.played, again.skipped) == (0, 4)
