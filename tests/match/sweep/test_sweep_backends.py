"""A match that cannot be played is a row with its error, never a lost sweep (no matches
played here: the failures come before any process starts)."""
from __future__ import annotations

import sys

from match.sweep.backends import LocalBackend, default_jobs
from match.sweep.player import play_safely, task_of
from match.sweep.rows import STATUS_CRASH
from match.sweep.spec import parse


def _task(tmp_path) -> dict:
    (tmp_path / "b.toml").write_text("[match]\nplayers = 1\nhalf_length = 2.0\n")
    spec = parse({"sweep": {"name": "f", "base": str(tmp_path / "b.toml"), "repeats": 1, "seed": 4},
                  "axes": {"wifi.packet_loss": [0.25]}})
    return task_of(spec.jobs()[0])


def test_an_exception_in_the_players_code_is_a_crash_row(tmp_path):
    task = _task(tmp_path)
    task["raw"]["match"]["players"] = 0          # made bad after validation
    row = play_safely(task, None)
    assert row["status"] == STATUS_CRASH and "match.players: 0" in row["error"]
    assert row["match_id"] == "f-c000-r000" and row["axis:wifi.packet_loss"] == 0.25
    assert row["seed"] == task["seed"]


def test_a_worker_that_dies_is_a_crash_row_with_its_exit_status(tmp_path):
    script = tmp_path / "dying.py"
    script.write_text("import sys\nsys.stdin.read()\nsys.stderr.write('out of memory\\n')\nsys.exit(9)\n")
    rows = []
    LocalBackend(1, worker=[sys.executable, str(script)]).run([_task(tmp_path)], None, rows.append)
    assert len(rows) == 1 and rows[0]["status"] == STATUS_CRASH
    assert rows[0]["error"] == "worker exited with 9: out of memory"


def test_a_worker_row_is_read_from_its_row_line(tmp_path):
    script = tmp_path / "talky.py"
    script.write_text("import json, sys\ntask = json.loads(sys.stdin.read())\nprint('chatter')\n"
                      "print('ROW ' + json.dumps({'match_id': task['match_id'], 'status': 'ok'}))\n")
    rows = []
    LocalBackend(2, worker=[sys.executable, str(script)]).run([_task(tmp_path)] * 3, None, rows.append)
    assert rows == [{"match_id": "f-c000-r000", "status": "ok"}] * 3


def test_local_jobs_default_to_the_cores_over_a_matchs_cpus(monkeypatch):
    monkeypatch.setattr("os.cpu_count", lambda: 8)
    assert default_jobs(2) == 4 and default_jobs(3) == 2 and default_jobs(16) == 1
