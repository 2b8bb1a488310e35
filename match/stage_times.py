"""The robots' stage-time tables of one match (`[robots] stage_times`, `spl-match run
--stage-times`), collected after the match from each robot process's summary line (its
last JSON line with "stages", robots/stage_clock.py's table) and written beside the match
log as `<log>.stage_times.json` (without --record: `<match_id>.stage_times.json` in the
current folder): every robot's table and, per stage, the median over the robots of their
CPU ms per call (mean, and the median call from the robots' call histograms) and per tick,
and each stage's median call over every robot's calls pooled. A robot the world declared dead and restarted appends a
run to the same log; its runs are summed (a killed run prints nothing and is missing)."""
from __future__ import annotations

import json
import os
import statistics
from pathlib import Path

from robots.stage_timer import merge_hist, percentile_ms


def robot_stage_lines(text: str) -> list[dict]:
    """Every JSON object line of a robot process's output that carries "stages" (one per
    run of the process: a restarted robot appends to the same log)."""
    found = []
    for line in text.splitlines():
        line = line.strip()
        if not line.startswith("{"):
            continue
        try:
            value = json.loads(line)
        except ValueError:
            continue
        if isinstance(value, dict) and isinstance(value.get("stages"), dict) and "robot" in value:
            found.append(value)
    return found


def merge_runs(rows: list[dict]) -> dict | None:
    """One robot's runs as one table: CPU and calls summed per stage (a run's ms per call
    times its calls), ticks summed; None without a run that ticked."""
    rows = [r for r in rows if r.get("ticks", 0) > 0 and r["stages"]]
    if not rows:
        return None
    ticks = sum(r["ticks"] for r in rows)
    ms: dict[str, float] = {}
    calls: dict[str, int] = {}
    hists: dict[str, list[dict]] = {}
    for r in rows:
        for label, cell in r["stages"].items():
            ms[label] = ms.get(label, 0.0) + cell["ms_per_call"] * cell["calls"]
            calls[label] = calls.get(label, 0) + cell["calls"]
            hists.setdefault(label, []).append(cell.get("hist", {}))
    stages = {}
    for label in sorted(ms, key=lambda k: -ms[k]):
        hist = merge_hist(hists[label])
        stages[label] = {"ms_per_tick": round(ms[label] / ticks, 4),
                         "ms_per_call": round(ms[label] / max(1, calls[label]), 4),
                         "calls": calls[label]}
        if hist:       # a table from before the histograms has none
            stages[label].update(ms_per_call_p50=round(percentile_ms(hist, 0.5), 4),
                                 ms_per_call_p90=round(percentile_ms(hist, 0.9), 4), hist=hist)
    return {"robot": rows[-1]["robot"], "ticks": ticks, "runs": len(rows), "stages": stages}


def medians(robots: list[dict]) -> dict:
    """Per stage label: the median over the robots of ms per call (each robot's mean) and ms
    per tick; with call histograms also the median over the robots of each robot's median
    call, and the median and 90th percentile of all the robots' calls pooled."""
    labels: dict[str, list[dict]] = {}
    for row in robots:
        for label, cell in row["stages"].items():
            labels.setdefault(label, []).append(cell)
    out = {}
    for label, cells in sorted(labels.items()):
        out[label] = {"ms_per_call_median": round(statistics.median(c["ms_per_call"] for c in cells), 4),
                      "ms_per_tick_median": round(statistics.median(c["ms_per_tick"] for c in cells), 4),
                      "robots": len(cells)}
        with_hist = [c for c in cells if c.get("hist")]
        if with_hist:
            pooled = merge_hist(c["hist"] for c in with_hist)
            out[label].update(
                p50_median=round(statistics.median(c["ms_per_call_p50"] for c in with_hist), 4),
                pooled_p50=round(percentile_ms(pooled, 0.5), 4),
                pooled_p90=round(percentile_ms(pooled, 0.9), 4))
    return out


def collect(log_paths: list[str]) -> dict:
    """{"robots": [each robot's summary line], "median": medians(...)} of the logs that hold one."""
    robots = []
    for path in log_paths:
        try:
            text = Path(path).read_text(errors="replace")
        except OSError:
            continue
        row = merge_runs(robot_stage_lines(text))
        if row is not None:
            robots.append(row)
    robots.sort(key=lambda r: str(r["robot"]))
    return {"robots": robots, "median": medians(robots)}


def output_path(record: str, match_id: str) -> str:
    """Beside the match log, or in the current folder without one."""
    if record:
        p = Path(record)
        return str(p.with_name(p.stem + ".stage_times.json"))
    return os.path.join(os.getcwd(), f"{match_id}.stage_times.json")


def headline(table: dict) -> str:
    """One line for the terminal: the behaviour's and the whole tick's stages (the mean call;
    with histograms also the median call of all robots' calls)."""
    med = table["median"]
    parts = []
    for label in ("behaviour", "sensing_total", "motion"):
        if label in med:
            part = f"{label} {med[label]['ms_per_call_median']:.4f}"
            if "pooled_p50" in med[label]:
                part += f" (median call {med[label]['pooled_p50']:.4f})"
            parts.append(part)
    return (f"stage times, ms per call (mean, median of {len(table['robots'])} robots): "
            + ", ".join(parts))
