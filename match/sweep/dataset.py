"""The sweep's results folder: a Parquet dataset of one file per match, so a match's row is
on disk the moment it ends and a killed sweep loses only the matches in flight.

    OUT/sweep.json          the sweep's identity (name, seed, cells), for --resume
    OUT/rows/MATCH_ID.parquet   one row (written to a temporary name, then renamed)
    OUT/summaries/MATCH_ID.summary.json   the match summary (small; always kept)
    OUT/logs/MATCH_ID.mcap  the match log, only with --keep-logs
    OUT/work/               the matches' process logs while they run (a failed match's
                            stay; emptied when the sweep starts)
"""
from __future__ import annotations

import json
import os
import shutil
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

from match.sweep.rows import OUTCOME_FLOATS, OUTCOME_NUMBERS, OUTCOME_STRINGS
from match.sweep.spec import SIDES, SweepSpec

AXIS_PREFIX = "axis:"
IDENTITY = "sweep.json"


class ResultsFolderError(ValueError):
    pass


def _arrow_type(values: list) -> pa.DataType:
    if all(isinstance(v, bool) for v in values):
        return pa.bool_()
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return pa.int64()
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return pa.float64()
    return pa.string()


def schema(spec: SweepSpec) -> pa.Schema:
    fields = [("sweep", pa.string()), ("match_id", pa.string()), ("cell", pa.int32()),
              ("cell_label", pa.string()), ("cell_key", pa.string()), ("repeat", pa.int32()),
              ("seed", pa.int64())]
    for key, values in spec.axes.items():
        fields.append((AXIS_PREFIX + key, _arrow_type(values)))
    for side in SIDES:
        fields.append((f"variant_{side}", pa.string()))
    fields += [("status", pa.string()), ("error", pa.string()), ("wall_time", pa.float64()),
               ("finished_at", pa.float64()), ("log_path", pa.string())]
    fields += [(k, pa.int64()) for k in OUTCOME_NUMBERS]
    fields += [(k, pa.float64()) for k in OUTCOME_FLOATS]
    fields += [(k, pa.string()) for k in OUTCOME_STRINGS]
    fields += [("goal_times", pa.list_(pa.float64())), ("goal_teams", pa.list_(pa.int8())),
               ("goal_scorers", pa.list_(pa.int64())), ("summary_complete", pa.bool_())]
    schema = pa.schema(fields)
    for name in ("rtf", "sim_time"):   # measured floats, not counts
        i = schema.get_field_index(name)
        schema = schema.set(i, pa.field(name, pa.float64()))
    return schema


class ResultsFolder:
    def __init__(self, out: str | Path, spec: SweepSpec) -> None:
        self.out = Path(out)
        self.spec = spec
        self.rows = self.out / "rows"
        self.summaries = self.out / "summaries"
        self.logs = self.out / "logs"
        self.work = self.out / "work"
        self.schema = schema(spec)

    def open(self, resume: bool) -> None:
        """Create the folder, or check it holds this sweep (resume) or nothing yet."""
        ident = self.out / IDENTITY
        if ident.exists():
            stored = json.loads(ident.read_text())
            if stored != self.spec.identity():
                raise ResultsFolderError(
                    f"--out: {str(self.out)!r} holds the results of another sweep ({stored.get('name')!r}, "
                    "other cells or seed); allowed: a new folder, or the same sweep file (its "
                    "repeats may grow)")
            if not resume and any(self.rows.glob("*.parquet")):
                raise ResultsFolderError(
                    f"--out: {str(self.out)!r} already has results of this sweep; allowed: --resume "
                    "to play only the missing matches, or a new folder")
        shutil.rmtree(self.work, ignore_errors=True)   # what matches killed with the sweep left
        for d in (self.out, self.rows, self.summaries, self.logs, self.work):
            d.mkdir(parents=True, exist_ok=True)
        tmp = ident.with_suffix(".tmp")
        tmp.write_text(json.dumps(self.spec.identity(), indent=1))
        os.replace(tmp, ident)

    def done(self) -> set[str]:
        return {p.stem for p in self.rows.glob("*.parquet")}

    def write(self, row: dict[str, Any]) -> Path:
        table = pa.Table.from_pylist([{k: row.get(k) for k in self.schema.names}], schema=self.schema)
        path = self.rows / f"{row['match_id']}.parquet"
        tmp = path.with_name(path.name + ".tmp")
        pq.write_table(table, tmp)
        os.replace(tmp, path)   # atomic: a row file is whole or absent
        return path


def read_rows(out: str | Path) -> pa.Table:
    """Every row of a results folder (one table)."""
    rows = Path(out) / "rows"
    files = sorted(rows.glob("*.parquet"))
    if not files:
        raise ResultsFolderError(f"{str(out)!r}: no result rows (rows/*.parquet); allowed: the --out "
                                 "folder of a sweep that played at least one match")
    return pa.concat_tables([pq.read_table(f) for f in files], promote_options="default")
