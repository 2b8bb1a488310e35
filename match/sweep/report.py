"""The sweep report: `DIR/report.md`, `DIR/report.json` (the same numbers, for tools and
tests) and `DIR/plots/*.png`, computed from the rows of DIR/rows/ alone.

Results are seen from the home team: win = home scored more. Only matches that ended
(status ok) count; failed ones are listed. Intervals and tests: see match/sweep/stats.py.
"""
from __future__ import annotations

import json
import math
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")   # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

from match.sweep.dataset import AXIS_PREFIX, read_rows  # noqa: E402
from match.sweep.rows import STATUS_OK  # noqa: E402
from match.sweep.stats import (ALPHA, bootstrap_mean, permutation_test,  # noqa: E402
                               sign_flip_test, wilson)

SIDES = ("home", "away")
# per-team figures reported per cell (mean per match, with a bootstrap interval)
BEHAVIOUR_METRICS = ("no_striker_share", "multi_striker_share", "handoffs", "dives", "saves", "false_dives",
                     "own_goals", "falls", "falls_per_robot_minute", "penalized_share", "penalties",
                     "msgs_sent", "msgs_lost", "msgs_over_budget")
PLOTS = "plots"


def _num(v):
    return None if v is None or (isinstance(v, float) and math.isnan(v)) else v


def cell_stats(rows: list[dict]) -> list[dict]:
    """Per cell, in cell order: n, outcome shares (Wilson), goals (bootstrap), tests."""
    by_cell: dict[int, list[dict]] = defaultdict(list)
    labels: dict[int, str] = {}
    values: dict[int, dict] = {}
    failed: dict[int, int] = defaultdict(int)
    for r in rows:
        labels[r["cell"]] = r["cell_label"]
        values[r["cell"]] = {k[len(AXIS_PREFIX):]: v for k, v in r.items() if k.startswith(AXIS_PREFIX)}
        values[r["cell"]].update({f"variant.{s}": r.get(f"variant_{s}") for s in SIDES
                                  if r.get(f"variant_{s}") is not None})
        if r["status"] == STATUS_OK:
            by_cell[r["cell"]].append(r)
        else:
            failed[r["cell"]] += 1
    cells = sorted(labels)
    reference = by_cell.get(cells[0], []) if cells else []
    out = []
    for c in cells:
        ok = by_cell.get(c, [])
        n = len(ok)
        entry = {"cell": c, "label": labels[c], "values": values[c], "n": n, "failed": failed[c]}
        for outcome in ("home", "draw", "away"):
            k = sum(1 for r in ok if r["winner"] == outcome)
            share, low, high = wilson(k, n)
            name = {"home": "win", "draw": "draw", "away": "loss"}[outcome]
            entry[name] = {"count": k, "share": share, "low": low, "high": high}
        for name, key in (("goals_for", "score_home"), ("goals_against", "score_away"),
                          ("goal_diff", "goal_diff")):
            mean, low, high = bootstrap_mean([r[key] for r in ok])
            entry[name] = {"mean": mean, "low": low, "high": high}
        # both teams' goals: what a loss shared by both teams changes (the goal
        # difference of two teams under the same loss is 0 by symmetry)
        totals = [r["score_home"] + r["score_away"] for r in ok]
        mean, low, high = bootstrap_mean(totals)
        entry["goals_total"] = {"mean": mean, "low": low, "high": high,
                                "p_vs_reference": _p_vs(c, cells, totals,
                                                        [r["score_home"] + r["score_away"] for r in reference])}
        diffs = [r["goal_diff"] for r in ok]
        entry["p_goal_diff_zero"] = sign_flip_test(diffs)
        entry["p_vs_reference"] = _p_vs(c, cells, diffs, [r["goal_diff"] for r in reference])
        behaviour = {}
        for metric in BEHAVIOUR_METRICS:
            for side in SIDES:
                vals = _present(r.get(f"{metric}_{side}") for r in ok)
                if vals:
                    mean, low, high = bootstrap_mean(vals)
                    ref = _present(r.get(f"{metric}_{side}") for r in reference)
                    behaviour[f"{metric}_{side}"] = {"mean": mean, "low": low, "high": high,
                                                     "n": len(vals),
                                                     "p_vs_reference": _p_vs(c, cells, vals, ref)}
        for shares in ("goalie_states",):
            for side in SIDES:
                maps = [json.loads(r[f"{shares}_{side}"]) for r in ok if r.get(f"{shares}_{side}")]
                if maps:
                    keys = sorted({k for m in maps for k in m})
                    behaviour[f"{shares}_{side}"] = {
                        k: {"mean": sum(m.get(k, 0.0) for m in maps) / len(maps)} for k in keys}
                    behaviour[f"{shares}_{side}"]["n"] = len(maps)
        entry["behaviour"] = behaviour
        entry["rtf"] = bootstrap_mean([r["rtf"] for r in ok])[0]
        entry["wall_time"] = bootstrap_mean([r["wall_time"] for r in ok])[0]
        out.append(entry)
    return out


def _present(values) -> list:
    return [v for v in values if v is not None]


def _p_vs(cell: int, cells: list[int], values: list, reference: list) -> float:
    """The permutation test of equal means against the reference cell (c0); nan for c0
    itself or without data."""
    if cell == cells[0] or not values or not reference:
        return math.nan
    return permutation_test(values, reference)


def _fmt_share(s: dict) -> str:
    if math.isnan(s["share"]):
        return "-"
    return f"{s['share']:.2f} [{s['low']:.2f}, {s['high']:.2f}]"


def _fmt_mean(s: dict, digits: int = 2) -> str:
    if s["mean"] is None or math.isnan(s["mean"]):
        return "-"
    return f"{s['mean']:.{digits}f} [{s['low']:.{digits}f}, {s['high']:.{digits}f}]"


def _star(p: float) -> str:
    return " *" if p < ALPHA else ""


def _fmt_p(p: float) -> str:
    if math.isnan(p):
        return "-"
    return f"{p:.3f}{' *' if p < ALPHA else ''}"


def _loss_axes(cells: list[dict]) -> tuple[str | None, str | None]:
    keys = list(cells[0]["values"]) if cells else []
    loss = next((k for k in keys if k.endswith("packet_loss")), None)
    model = next((k for k in keys if k.endswith("loss_model")), None)
    return loss, model


def _errorbars(ax, xs, stats: list[dict], key_mean="mean", **kw):
    ys = [s[key_mean] for s in stats]
    lo = [max(0.0, y - s["low"]) if not math.isnan(y) else 0.0 for y, s in zip(ys, stats)]
    hi = [max(0.0, s["high"] - y) if not math.isnan(y) else 0.0 for y, s in zip(ys, stats)]
    return ax.errorbar(xs, ys, yerr=[lo, hi], capsize=4, **kw)


def _save(fig, path: Path) -> None:
    """The figure laid out, written as a PNG at 110 dpi, and closed."""
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_outcomes(cells: list[dict], path: Path) -> None:
    fig, ax = plt.subplots(figsize=(max(5.0, 1.2 * len(cells) + 2), 3.8))
    width = 0.27
    for i, (name, colour) in enumerate((("win", "tab:green"), ("draw", "tab:gray"), ("loss", "tab:red"))):
        xs = [c["cell"] + (i - 1) * width for c in cells]
        stats = [dict(mean=c[name]["share"], low=c[name]["low"], high=c[name]["high"]) for c in cells]
        ax.bar(xs, [s["mean"] for s in stats], width=width, color=colour, alpha=0.75, label=name)
        _errorbars(ax, xs, stats, fmt="none", ecolor="black")
    ax.set_xticks([c["cell"] for c in cells], [f"c{c['cell']}\nn={c['n']}" for c in cells])
    ax.set_ylim(0, 1)
    ax.set_ylabel("share of matches (home's view)")
    ax.set_title("win / draw / loss per cell, 95 % Wilson intervals")
    ax.legend(fontsize=8)
    _save(fig, path)


def plot_goals(cells: list[dict], path: Path) -> None:
    fig, ax = plt.subplots(figsize=(max(5.0, 1.2 * len(cells) + 2), 3.8))
    for offset, name, colour in ((-0.15, "goals_for", "tab:blue"), (0.15, "goals_against", "tab:orange")):
        xs = [c["cell"] + offset for c in cells]
        _errorbars(ax, xs, [c[name] for c in cells], fmt="o", color=colour,
                   label=name.replace("_", " ") + " (home)")
    ax.set_xticks([c["cell"] for c in cells], [f"c{c['cell']}\nn={c['n']}" for c in cells])
    ax.set_ylabel("goals per match")
    ax.set_title("goals per cell, mean and 95 % bootstrap interval")
    ax.legend(fontsize=8)
    _save(fig, path)


def plot_goal_diff_vs_loss(cells: list[dict], loss: str, model: str | None, path: Path) -> None:
    """Two panels against the loss axis, one line per value of the other axes: the goal
    difference (what a loss on one team costs it) and both teams' goals per match (what a
    loss both teams share changes)."""
    groups: dict[str, list[dict]] = defaultdict(list)
    for c in cells:
        rest = {k: v for k, v in c["values"].items() if k != loss}
        groups[", ".join(f"{k}={v}" for k, v in rest.items()) or "all"].append(c)
    fig, (ax, ax_total) = plt.subplots(1, 2, figsize=(11.0, 4.0))
    span = max(c["values"][loss] for c in cells) - min(c["values"][loss] for c in cells) or 1.0
    for i, (name, members) in enumerate(groups.items()):
        members = sorted(members, key=lambda c: c["values"][loss])
        dodge = (i - (len(groups) - 1) / 2.0) * 0.015 * span   # lines side by side, not on top
        xs = [c["values"][loss] + dodge for c in members]
        n = sum(c["n"] for c in members)
        _errorbars(ax, xs, [c["goal_diff"] for c in members], fmt="-o", label=f"{name} (n={n})")
        _errorbars(ax_total, xs, [c["goals_total"] for c in members], fmt="-o", label=f"{name} (n={n})")
    ax.axhline(0.0, color="black", lw=0.6)
    ax.set_ylabel("goal difference, home - away")
    ax.set_title("goal difference" + (f" per {model}" if model else "") + ", 95 % bootstrap", fontsize=10)
    ax_total.set_ylabel("goals per match, both teams")
    ax_total.set_ylim(bottom=0.0)
    ax_total.set_title("both teams' goals, 95 % bootstrap", fontsize=10)
    for a in (ax, ax_total):
        a.set_xlabel(loss)
        a.legend(fontsize=7)
    _save(fig, path)


def plot_behaviour(cells: list[dict], path: Path) -> list[str]:
    metrics = [m for m in BEHAVIOUR_METRICS
               if any(f"{m}_{s}" in c["behaviour"] for c in cells for s in SIDES)]
    if not metrics:
        return []
    cols = min(3, len(metrics))
    rows_n = math.ceil(len(metrics) / cols)
    fig, axes = plt.subplots(rows_n, cols, figsize=(4.2 * cols, 3.0 * rows_n), squeeze=False)
    for ax, metric in zip(axes.flat, metrics):
        for offset, side, colour in ((-0.15, "home", "tab:blue"), (0.15, "away", "tab:orange")):
            have = [c for c in cells if f"{metric}_{side}" in c["behaviour"]]
            _errorbars(ax, [c["cell"] + offset for c in have],
                       [c["behaviour"][f"{metric}_{side}"] for c in have], fmt="o", color=colour,
                       label=side)
        ax.set_title(metric.replace("_", " "), fontsize=9)
        ax.set_xticks([c["cell"] for c in cells], [f"c{c['cell']}" for c in cells], fontsize=8)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(metrics):]:
        ax.axis("off")
    fig.suptitle("per-team figures per match, mean and 95 % bootstrap interval", fontsize=10)
    _save(fig, path)
    return metrics


def write_report(out: str | Path) -> Path:
    out = Path(out)
    table = read_rows(out)
    rows = sorted(table.to_pylist(), key=lambda r: (r["cell"], r["repeat"]))
    cells = cell_stats(rows)
    plots = out / PLOTS
    plots.mkdir(exist_ok=True)
    plot_outcomes(cells, plots / "outcomes.png")
    plot_goals(cells, plots / "goals.png")
    loss, model = _loss_axes(cells)
    if loss:
        plot_goal_diff_vs_loss(cells, loss, model, plots / "goal_diff_vs_loss.png")
    metrics = plot_behaviour(cells, plots / "behaviour.png")
    ok = [r for r in rows if r["status"] == STATUS_OK]
    failed = [r for r in rows if r["status"] != STATUS_OK]
    name = rows[0]["sweep"]
    (out / "report.json").write_text(json.dumps(
        {"sweep": name, "rows": len(rows), "ok": len(ok), "failed": len(failed), "cells": cells},
        indent=1, default=lambda v: None))

    lines = [f"# Sweep `{name}`", "",
             f"{len(rows)} matches: {len(ok)} ended, {len(failed)} failed (not counted below). "
             "Results are the home team's: win = home scored more. Each figure's n is the number "
             "of ended matches behind it.", "",
             "Intervals (95 %): shares are Wilson score intervals; means are percentile bootstrap "
             "intervals over the matches (4000 resamples, fixed seed). Tests (two-sided, "
             f"significant at p < {ALPHA}, marked *, not corrected for multiple comparisons): "
             "`p(diff=0)` is the sign-flip permutation test of mean goal difference = 0 within the "
             "cell (exact up to 16 matches); `p(vs c0)` is the permutation test (20000 relabellings) "
             "of equal mean goal difference in this cell and cell c0 (the same test, on each "
             "figure below, marks a cell that differs from c0 with *). Goals both: both teams' "
             "goals per match (a loss that both teams share changes it, not the goal "
             "difference).", "",
             "| cell | values | n | win | draw | loss | goals for | goals against | goal diff | "
             "p(diff=0) | p(vs c0) | goals both |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in cells:
        lines.append(f"| c{c['cell']} | {c['label']} | {c['n']} | {_fmt_share(c['win'])} | "
                     f"{_fmt_share(c['draw'])} | {_fmt_share(c['loss'])} | {_fmt_mean(c['goals_for'])} | "
                     f"{_fmt_mean(c['goals_against'])} | {_fmt_mean(c['goal_diff'])} | "
                     f"{_fmt_p(c['p_goal_diff_zero'])} | {_fmt_p(c['p_vs_reference'])} | "
                     f"{_fmt_mean(c['goals_total'])}{_star(c['goals_total']['p_vs_reference'])} |")
    significant = [c for c in cells if c["p_goal_diff_zero"] < ALPHA or c["p_vs_reference"] < ALPHA]
    lines += ["", "Significant at p < 0.05: " + (", ".join(
        f"c{c['cell']}" + (f" goal difference != 0 (p = {c['p_goal_diff_zero']:.3f})"
                           if c["p_goal_diff_zero"] < ALPHA else "")
        + (f" differs from c0 (p = {c['p_vs_reference']:.3f})" if c["p_vs_reference"] < ALPHA else "")
        for c in significant) or "none of the differences above") + ".", "",
        "![outcomes](plots/outcomes.png)", "", "![goals](plots/goals.png)", ""]
    if loss:
        lines += [f"Goal difference and both teams' goals per match against `{loss}`"
                  + (f", one line per `{model}`" if model else "") + " (n per line in the legend):", "", "![goal difference](plots/goal_diff_vs_loss.png)", ""]
    if metrics:
        # one row a figure and side, one column a cell: 14 figures x 2 sides side by side
        # made a table too wide to read
        lines += ["## Per-team figures", "",
                  "Mean per match [95 % bootstrap interval]; * where the cell's matches differ from "
                  f"c0's (the permutation test above, p < {ALPHA}, not corrected for the "
                  f"{len(metrics) * len(SIDES)} figures); n matches per cell as in the first table "
                  "unless given. Msgs lost counts copies: a message sent to four teammates can "
                  "be lost up to four times.", "",
                  "| figure | team | " + " | ".join(f"c{c['cell']}" for c in cells) + " |",
                  "|---|---|" + "---|" * len(cells)]
        for m in metrics:
            for s in SIDES:
                cols = []
                for c in cells:
                    b = c["behaviour"].get(f"{m}_{s}")
                    if not b:
                        cols.append("-")
                        continue
                    digits = 3 if m.endswith("share") else 2
                    text = _fmt_mean(b, digits) + _star(b["p_vs_reference"])
                    cols.append(text if b["n"] == c["n"] else f"{text} (n={b['n']})")
                lines.append(f"| {m.replace('_', ' ')} | {s} | " + " | ".join(cols) + " |")
        lines += ["", "![per-team figures](plots/behaviour.png)", ""]
    shares = [(c, k) for c in cells for k in c["behaviour"] if k.startswith("goalie_states")]
    if shares:
        lines += ["## Shares of match time (mean over matches)", ""]
        for c, k in shares:
            entry = c["behaviour"][k]
            parts = ", ".join(f"{s}: {v['mean']:.2f}" for s, v in entry.items() if s != "n")
            lines.append(f"- c{c['cell']} {k} (n={entry['n']}): {parts}")
        lines.append("")
    lines += ["## Speed", "", "| cell | mean real-time factor | mean wall time per match (s) |",
              "|---|---|---|"]
    lines += [f"| c{c['cell']} | {c['rtf']:.2f} | {c['wall_time']:.1f} |" for c in cells if c["n"]]
    if failed:
        lines += ["", "## Failed matches", ""]
        lines += [f"- {r['match_id']} ({r['status']}): {(r['error'] or '')[:300]}" for r in failed]
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path
