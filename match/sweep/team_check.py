"""The default team's check figures over a set of matches (issues 13 and 14): from each
match's summary (`<log>.summary.json`, written by the recorder; a sweep with --keep-logs
keeps them in its logs/ folder) and, where present, its stage-time table
(`<log>.stage_times.json`), the targets the issues set, and whether each holds:

    python -m match.sweep.team_check out/sweep/logs/*.summary.json [--json]

Targets (issue 14, six 2 x 3 min matches at 0 % loss): at least one goal per match on
average, own goals under 10 % of goals, two strikers at once under 5 % of PLAYING time
(each team-match), under 0.3 falls per robot-minute of PLAYING and under 10 % of robot
time penalized (team means); issue 13: the goalie never penalized for leaving the field
or an illegal position, no goal scored by a goalie's own team into its goal, no crash."""
from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

GOALIE_NUMBER = 1
GOALIE_FORBIDDEN = ("LEAVING_THE_FIELD", "ILLEGAL_POSITION", "ILLEGAL_POSITION_IN_SET")
TARGETS = {                     # figure: (limit, "min" | "max", issue wording)
    "goals_per_match": (1.0, "min", "at least one goal per match on average"),
    "own_goal_share": (0.10, "max_excl", "own goals under 10 % of goals"),
    "multi_striker_share_max": (0.05, "max_excl", "two strikers under 5 % of PLAYING time"),
    "falls_per_robot_minute": (0.3, "max_excl", "under 0.3 falls per robot-minute"),
    "penalized_share": (0.10, "max_excl", "under 10 % of robot time penalized"),
    "goalie_forbidden_penalties": (0, "max", "goalie never off the field or illegally placed"),
    "unfinished_matches": (0, "max", "every match played to FINISHED (no crash, none stopped)"),
}


def load(path: str) -> dict:
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError) as exc:
        raise SystemExit(f"team_check: {path}: not a readable match summary ({exc})")


def stage_table(summary_path: str) -> dict | None:
    """The stage-time table beside a summary (`X.summary.json` -> `X.stage_times.json`)."""
    p = Path(summary_path)
    name = p.name.removesuffix(".summary.json")
    table = p.with_name(name + ".stage_times.json")
    return json.loads(table.read_text()) if table.exists() else None


def match_row(summary: dict, stages: dict | None) -> dict:
    goals = summary.get("goals", [])
    behaviour = summary.get("behaviour", [])
    goalie_pens = [p for p in summary.get("penalties", [])
                   if p.get("number") == GOALIE_NUMBER and p.get("penalty") in GOALIE_FORBIDDEN]
    row = {"match": summary.get("match_id"), "score": summary.get("score"),
           "finished": summary.get("gc_state") == "FINISHED" and bool(summary.get("complete")),
           "goals": len(goals), "own_goals": sum(1 for g in goals if g.get("own_goal")),
           "deflected_goals": sum(1 for g in goals if g.get("deflected")),
           "penalties": [p.get("penalty") for p in summary.get("penalties", [])],
           "goalie_forbidden_penalties": len(goalie_pens),
           "teams": []}
    for b in behaviour:
        row["teams"].append({k: b.get(k) for k in (
            "team", "falls_per_robot_minute", "penalized_share", "multi_striker_share",
            "no_striker_share", "handoffs", "dives", "saves", "false_dives", "goalie_state_share",
            "goalie_playing_s")})
    if stages:
        fp = [r for r in stages.get("robots", []) if not str(r["robot"]).endswith(f"/{GOALIE_NUMBER}")]
        gk = [r for r in stages.get("robots", []) if str(r["robot"]).endswith(f"/{GOALIE_NUMBER}")]
        row["behaviour_call_ms"] = {name: _call_figures(rows) for name, rows in
                                    (("field_players", fp), ("goalies", gk)) if rows}
    return row


def _call_figures(rows: list[dict]) -> dict:
    cells = [r["stages"]["behaviour"] for r in rows if "behaviour" in r["stages"]]
    out = {"robots": len(cells),
           "mean_median_over_robots": round(statistics.median(c["ms_per_call"] for c in cells), 4)}
    p50 = [c["ms_per_call_p50"] for c in cells if "ms_per_call_p50" in c]
    if p50:
        out["p50_median_over_robots"] = round(statistics.median(p50), 4)
        out["p50_max_over_robots"] = round(max(p50), 4)
    return out


def _pooled_states(teams: list[dict]) -> dict:
    """The goalies' time share per state over all team-matches, weighted by PLAYING time."""
    total: dict[str, float] = {}
    weight = 0.0
    for t in teams:
        w = t.get("goalie_playing_s") or 0.0
        weight += w
        for state, share in (t.get("goalie_state_share") or {}).items():
            total[state] = total.get(state, 0.0) + share * w
    return {k: round(v / weight, 4) for k, v in sorted(total.items())} if weight else {}


def aggregate(all_rows: list[dict]) -> dict:
    """The figures over the finished matches (a match stopped or crashed before FINISHED
    counts only as unfinished), and each target's verdict."""
    rows = [r for r in all_rows if r["finished"]]
    teams = [t for r in rows for t in r["teams"]]
    goals = sum(r["goals"] for r in rows)
    own = sum(r["own_goals"] for r in rows)
    figures = {
        "matches": len(rows),
        "goals_per_match": round(goals / max(1, len(rows)), 3),
        "own_goal_share": round(own / goals, 3) if goals else 0.0,
        "multi_striker_share_max": round(max((t["multi_striker_share"] or 0.0) for t in teams), 4) if teams else 0.0,
        "multi_striker_share_mean": round(statistics.fmean(t["multi_striker_share"] or 0.0 for t in teams), 4) if teams else 0.0,
        "falls_per_robot_minute": round(statistics.fmean(t["falls_per_robot_minute"] or 0.0 for t in teams), 3) if teams else 0.0,
        "penalized_share": round(statistics.fmean(t["penalized_share"] or 0.0 for t in teams), 4) if teams else 0.0,
        "goalie_forbidden_penalties": sum(r["goalie_forbidden_penalties"] for r in rows),
        "unfinished_matches": sum(1 for r in all_rows if not r["finished"]),
        "dives": sum(t["dives"] or 0 for t in teams), "saves": sum(t["saves"] or 0 for t in teams),
        "false_dives": sum(t["false_dives"] or 0 for t in teams),
        "deflected_goals": sum(r["deflected_goals"] for r in rows),
        "goalie_state_share": _pooled_states(teams),
    }
    verdicts = {}
    for key, (limit, kind, wording) in TARGETS.items():
        value = figures[key]
        ok = value >= limit if kind == "min" else (value < limit if kind == "max_excl" else value <= limit)
        verdicts[key] = {"value": value, "limit": limit, "ok": ok, "target": wording}
    return {"figures": figures, "targets": verdicts}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m match.sweep.team_check", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("summaries", nargs="+", help="match summaries (*.summary.json)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    args = p.parse_args(argv)
    rows = [match_row(load(path), stage_table(path)) for path in args.summaries]
    result = {"matches": rows, **aggregate(rows)}
    if args.json:
        print(json.dumps(result, indent=1))
        return 0
    for r in rows:
        teams = "; ".join(f"t{t['team']} falls/min {t['falls_per_robot_minute']:.2f} pen {100 * t['penalized_share']:.1f} % "
                          f"2 strikers {100 * t['multi_striker_share']:.1f} %" for t in r["teams"])
        if not r["finished"]:
            print(f"{r['match']}: not finished (left out of the figures)")
            continue
        print(f"{r['match']}: {r['score'][0]}:{r['score'][1]}, own goals {r['own_goals']}; {teams}")
    f = result["figures"]
    states = ", ".join(f"{k} {100 * v:.1f} %" for k, v in sorted(f["goalie_state_share"].items(), key=lambda kv: -kv[1]))
    print(f"goalies over {f['matches']} matches: {states}; dives {f['dives']}, saves {f['saves']}, "
          f"false dives {f['false_dives']}; deflected shots scored {f['deflected_goals']}")
    for key, v in result["targets"].items():
        print(f"{'ok  ' if v['ok'] else 'MISS'} {v['target']}: {v['value']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
