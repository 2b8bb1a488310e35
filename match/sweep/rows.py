"""One result row per match: built from the world's result line and the match summary
(summary.json of the match log), or from the error when the match failed.

Team figures are by side (home team index 0, away 1). Behaviour figures come from the
summary's `behaviour` list (match/recording/behaviour_figures.py, one entry per team:
`goalie_state_share` {state: share of PLAYING time}, `dives`, `saves`, `false_dives`,
`own_goals`, `no_striker_share`, `multi_striker_share`, `handoffs`,
`falls_per_robot_minute`, `penalized_share`); a summary without them gives nulls.
"""
from __future__ import annotations

import json
from typing import Any

STATUS_OK = "ok"
STATUS_ERROR = "error"         # the match failed (a process, the world, a timeout)
STATUS_CRASH = "crash"         # the worker running the match died


def _team(entries: list[dict] | None, team: int) -> dict:
    for e in entries or []:
        if e.get("team") == team:
            return e
    return {}


def _share_json(value: Any) -> str | None:
    return None if value is None else json.dumps(value, sort_keys=True)


def result_fields(result: dict, summary: dict | None) -> dict:
    """The row's outcome columns of a finished match."""
    row: dict[str, Any] = {}
    score = (summary or {}).get("score") or result.get("score") or [0, 0]
    row["score_home"], row["score_away"] = int(score[0]), int(score[1])
    row["goal_diff"] = row["score_home"] - row["score_away"]
    row["winner"] = ("home" if score[0] > score[1] else "away" if score[1] > score[0] else "draw")
    goals = (summary or {}).get("goals")
    row["goal_times"] = None if goals is None else [float(g["sim_time"]) for g in goals]
    row["goal_teams"] = None if goals is None else [int(g["team"]) for g in goals]
    row["goal_scorers"] = None if goals is None else [g.get("scorer") for g in goals]
    robots = (summary or {}).get("robots")
    penalties = (summary or {}).get("penalties")
    messages = (summary or {}).get("team_messages")
    wifi_teams = (result.get("wifi") or {}).get("teams") or []
    behaviour = (summary or {}).get("behaviour")
    for side, team in (("home", 0), ("away", 1)):
        row[f"falls_{side}"] = None if robots is None else sum(
            r["falls"] for r in robots if r["team"] == team)
        row[f"penalties_{side}"] = None if penalties is None else sum(
            1 for p in penalties if p["team"] == team)
        m = _team(messages, team)
        w = _team(wifi_teams, team)
        row[f"msgs_sent_{side}"] = m.get("sent", w.get("sent"))
        row[f"msgs_lost_{side}"] = m.get("lost")
        row[f"msgs_delivered_{side}"] = m.get("delivered")
        row[f"msgs_over_budget_{side}"] = m.get("over_budget", w.get("over_budget"))
        b = _team(behaviour, team)
        row[f"goalie_states_{side}"] = _share_json(b.get("goalie_state_share"))
        for key in BEHAVIOUR_NUMBERS + BEHAVIOUR_FLOATS:
            row[f"{key}_{side}"] = b.get(key)
    row["sim_time"] = float(result.get("sim_time", 0.0))
    row["rtf"] = float(result.get("rtf", 0.0))
    row["deaths"] = int(result.get("deaths", 0))
    row["summary_complete"] = None if summary is None else bool(summary.get("complete"))
    return row


BEHAVIOUR_NUMBERS = ["handoffs", "dives", "saves", "false_dives", "own_goals"]
BEHAVIOUR_FLOATS = ["no_striker_share", "multi_striker_share", "falls_per_robot_minute", "penalized_share"]
OUTCOME_NUMBERS = ["score_home", "score_away", "goal_diff", "sim_time", "rtf", "deaths",
                   *(f"{k}_{s}" for s in ("home", "away")
                     for k in ("falls", "penalties", "msgs_sent", "msgs_lost", "msgs_delivered",
                               "msgs_over_budget", *BEHAVIOUR_NUMBERS))]
OUTCOME_FLOATS = [f"{k}_{s}" for s in ("home", "away") for k in BEHAVIOUR_FLOATS]
OUTCOME_STRINGS = ["winner", *(f"goalie_states_{s}" for s in ("home", "away"))]
