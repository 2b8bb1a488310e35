"""One match of a sweep, played exactly as `spl-match run` plays it: the job's raw config is
resolved by match.config and handed to the Conductor, which starts the real process set
(world, GameController, one process per robot, the recorder). The match is always
recorded (the summary, and so every metric, comes from the log); the log is deleted
afterwards unless the sweep keeps logs.

A task is plain data (JSON-able), so a worker process or a Ray task can play it.
"""
from __future__ import annotations

import io
import json
import os
import shutil
import tempfile
import time
from pathlib import Path
from typing import Any

import msgspec

from match.conductor import Conductor
from match.config import resolve
from match.recording.writer import summary_path_for
from match.sweep.dataset import AXIS_PREFIX
from match.sweep.rows import STATUS_CRASH, STATUS_ERROR, STATUS_OK, result_fields
from match.sweep.spec import SIDES, MatchJob
from match.zenoh_session import free_port

SUMMARY_KEY = "_summary"   # the summary JSON travels with the row, written by the caller


def task_of(job: MatchJob) -> dict:
    return {"sweep": job.sweep, "match_id": job.match_id, "cell": job.cell.index,
            "cell_label": job.cell.label, "cell_key": job.cell.key, "repeat": job.repeat,
            "seed": job.seed, "values": job.cell.values, "variants": job.cell.variants,
            "raw": job.raw_config()}


def base_row(task: dict) -> dict[str, Any]:
    row = {k: task[k] for k in ("sweep", "match_id", "cell", "cell_label", "cell_key", "repeat", "seed")}
    for key, value in task["values"].items():
        row[AXIS_PREFIX + key] = value
    for side in SIDES:
        row[f"variant_{side}"] = task["variants"].get(side)
    return row


def crash_row(task: dict, error: str, wall_time: float = 0.0) -> dict[str, Any]:
    return {**base_row(task), "status": STATUS_CRASH, "error": error, "wall_time": wall_time,
            "finished_at": time.time()}


def play(task: dict, logs_dir: str | None) -> dict[str, Any] | None:
    """Play the task's match; its row (with the summary JSON under SUMMARY_KEY), or None
    when the match was interrupted (it is then missing, and --resume plays it again).
    `logs_dir`: keep the match log there; None: delete it after the summary is read."""
    start = time.monotonic()
    root = task.get("work_root")
    try:   # the results folder's work/ (on another host of a cluster: the temp folder)
        os.makedirs(root, exist_ok=True) if root else None
    except OSError:
        root = None
    workdir = tempfile.mkdtemp(prefix=f"{task['match_id']}-", dir=root)
    log_path = (Path(logs_dir) / f"{task['match_id']}.mcap") if logs_dir else Path(workdir) / "match.mcap"
    raw = json.loads(json.dumps(task["raw"]))
    raw["output"] = {**raw.get("output", {}), "record": str(log_path), "view": False,
                     "gc_udp": False, "event_log": os.path.join(workdir, "events.jsonl")}
    raw.get("network", {}).pop("port", None)
    conf = resolve(raw)
    # a port of its own: matches in parallel must not race for the default one
    conf = msgspec.structs.replace(conf, port=free_port(), port_given=False)
    chatter = io.StringIO()
    conductor = Conductor(conf, out=chatter, workdir=workdir)
    res = conductor.run()
    if res.interrupted:
        shutil.rmtree(workdir, ignore_errors=True)
        return None
    summary_file = summary_path_for(log_path)
    summary_text = summary_file.read_text() if summary_file.exists() else None
    summary = json.loads(summary_text) if summary_text else None
    row = {**base_row(task), **result_fields(res.result or {}, summary)}
    error = res.error
    if not error and summary is None:
        error = "no match summary: the recorder did not close its log"
    row.update(status=STATUS_ERROR if error else STATUS_OK, error=error or None,
               wall_time=time.monotonic() - start, finished_at=time.time(),
               log_path=str(log_path) if logs_dir and log_path.exists() else None)
    if error:
        row["error"] = f"{error} | {chatter.getvalue().strip()[-800:]}"
    row[SUMMARY_KEY] = summary_text
    if not logs_dir:
        log_path.unlink(missing_ok=True)
        summary_file.unlink(missing_ok=True)
    if error:   # keep the processes' logs of a failed match (text only)
        row["error"] += f" (process logs: {workdir})"
    else:
        shutil.rmtree(workdir, ignore_errors=True)
    return row


def play_safely(task: dict, logs_dir: str | None) -> dict[str, Any] | None:
    """`play`, with any exception of the sweep's own code a crash row (never a lost sweep)."""
    start = time.monotonic()
    try:
        return play(task, logs_dir)
    except KeyboardInterrupt:
        return None
    except Exception as exc:   # noqa: BLE001 - the row records it; the sweep goes on
        return crash_row(task, f"{type(exc).__name__}: {exc}", time.monotonic() - start)
