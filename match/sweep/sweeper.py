"""A sweep from start to end: the results folder, the matches still missing, a backend to
play them, a progress bar, each row written as its match ends, the report at the end."""
from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from tqdm import tqdm

from match.sweep.dataset import ResultsFolder
from match.sweep.player import SUMMARY_KEY, task_of
from match.sweep.rows import STATUS_OK
from match.sweep.spec import SweepSpec


@dataclass
class SweepOutcome:
    total: int        # matches of the sweep
    skipped: int      # already in the folder (--resume)
    played: int       # rows written now
    failed: int       # of those, not status ok
    wall_time: float


class Progress:
    """Matches done (of all), failed, matches per hour (this sitting) and the time left."""

    def __init__(self, total: int, done: int, name: str, stream: IO[str] | None) -> None:
        self.start = time.monotonic()
        self.played = 0
        self.failed = 0
        self.bar = tqdm(total=total, initial=done, desc=f"sweep {name}", unit="match",
                        file=stream or sys.stderr, disable=stream is False, dynamic_ncols=True,
                        bar_format="{desc}: {n}/{total} matches |{bar}|{postfix} [{elapsed}<{remaining}]")
        self._postfix()

    def _postfix(self) -> None:
        hours = (time.monotonic() - self.start) / 3600.0
        rate = self.played / hours if hours > 0 and self.played else 0.0
        self.bar.set_postfix_str(f"failed {self.failed}, {rate:.1f} matches/h")

    def add(self, row: dict) -> None:
        self.played += 1
        self.failed += row.get("status") != STATUS_OK
        self._postfix()
        self.bar.update(1)

    def close(self) -> None:
        self.bar.close()


def run_sweep(spec: SweepSpec, out: str | Path, backend, resume: bool = False,
              keep_logs: bool = False, progress: IO[str] | None | bool = None,
              report: bool = True) -> SweepOutcome:
    """Play every match of `spec` missing from `out` on `backend`; `progress` False: no bar."""
    start = time.monotonic()
    folder = ResultsFolder(out, spec)
    folder.open(resume)
    done = folder.done()
    jobs = spec.jobs()
    todo = [{**task_of(j), "work_root": str(folder.work.resolve())} for j in jobs if j.match_id not in done]
    bar = Progress(len(jobs), len(jobs) - len(todo), spec.name, progress)

    def on_row(row: dict) -> None:
        summary = row.pop(SUMMARY_KEY, None)
        if summary:
            (folder.summaries / f"{row['match_id']}.summary.json").write_text(summary)
        folder.write(row)
        bar.add(row)

    try:
        if todo:
            backend.run(todo, str(folder.logs.resolve()) if keep_logs else None, on_row)
    finally:
        bar.close()
    if report:
        from match.sweep.report import write_report
        write_report(out)
    return SweepOutcome(total=len(jobs), skipped=len(jobs) - len(todo), played=bar.played,
                        failed=bar.failed, wall_time=time.monotonic() - start)
