"""The team check (match/sweep/team_check.py): issue 13/14's targets over match summaries."""
import json

from match.sweep import team_check


def _summary(match_id, goals, own, multi, falls=0.1, pen=0.0, complete=True, penalties=()):
    return {"match_id": match_id, "score": [goals, 0], "complete": True,
            "gc_state": "FINISHED" if complete else "READY",
            "goals": [{"team": 0, "own_goal": i < own} for i in range(goals)],
            "penalties": [{"team": 0, "number": n, "penalty": kind} for n, kind in penalties],
            "behaviour": [{"team": t, "falls_per_robot_minute": falls, "penalized_share": pen,
                           "multi_striker_share": multi, "no_striker_share": 0.0, "handoffs": 3,
                           "dives": 1, "saves": 1, "false_dives": 0, "goalie_state_share": {}}
                          for t in (0, 1)]}


def _write(tmp_path, summaries):
    paths = []
    for s in summaries:
        p = tmp_path / f"{s['match_id']}.summary.json"
        p.write_text(json.dumps(s))
        paths.append(str(p))
    return paths


def test_every_target_holds_on_good_matches(tmp_path, capsys):
    paths = _write(tmp_path, [_summary("a", 2, 0, 0.02), _summary("b", 1, 0, 0.049)])
    assert team_check.main(paths + ["--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["figures"]["goals_per_match"] == 1.5
    assert all(v["ok"] for v in out["targets"].values())


def test_each_target_can_fail(tmp_path):
    rows = [team_check.match_row(s, None) for s in (
        _summary("a", 1, 1, 0.06, falls=0.35, pen=0.12, penalties=[(1, "LEAVING_THE_FIELD"), (2, "PLAYER_PUSHING")]),
        _summary("b", 0, 0, 0.0, falls=0.35, pen=0.12, complete=False),
        _summary("c", 0, 0, 0.0, falls=0.35, pen=0.12))]
    verdicts = team_check.aggregate(rows)["targets"]
    assert not any(v["ok"] for v in verdicts.values())
    assert verdicts["goals_per_match"]["value"] == 0.5 and verdicts["own_goal_share"]["value"] == 1.0
    assert verdicts["goalie_forbidden_penalties"]["value"] == 1       # the field player's push does not count


def test_an_unfinished_match_is_left_out_of_the_figures():
    rows = [team_check.match_row(s, None) for s in (_summary("a", 2, 0, 0.0), _summary("stopped", 0, 0, 0.3, complete=False))]
    out = team_check.aggregate(rows)
    assert out["figures"]["matches"] == 1 and out["figures"]["goals_per_match"] == 2.0
    assert out["figures"]["multi_striker_share_max"] == 0.0
    assert out["targets"]["unfinished_matches"] == {"value": 1, "limit": 0, "ok": False,
                                                    "target": team_check.TARGETS["unfinished_matches"][2]}


def test_stage_times_beside_a_summary_give_the_field_players_call(tmp_path):
    paths = _write(tmp_path, [_summary("m", 1, 0, 0.0)])
    table = {"robots": [{"robot": f"0/{n}", "stages": {"behaviour": {"ms_per_call": 0.05 * n,
                                                                     "ms_per_call_p50": 0.04 * n}}}
                        for n in (1, 2, 3, 4)]}
    (tmp_path / "m.stage_times.json").write_text(json.dumps(table))
    row = team_check.match_row(team_check.load(paths[0]), team_check.stage_table(paths[0]))
    assert row["behaviour_call_ms"]["field_players"] == {"robots": 3, "mean_median_over_robots": 0.15,
                                                          "p50_median_over_robots": 0.12, "p50_max_over_robots": 0.16}
    assert row["behaviour_call_ms"]["goalies"]["robots"] == 1


def test_goalie_state_shares_pool_by_playing_time_and_deflections_are_counted():
    a = _summary("a", 1, 0, 0.0)
    a["goals"][0]["deflected"] = True
    for b, share, secs in zip(a["behaviour"], ({"Anticipate": 1.0}, {"Anticipate": 0.5, "Intercept": 0.5}),
                              (100.0, 300.0)):
        b["goalie_state_share"], b["goalie_playing_s"] = share, secs
    f = team_check.aggregate([team_check.match_row(a, None)])["figures"]
    assert f["goalie_state_share"] == {"Anticipate": 0.625, "Intercept": 0.375}
    assert f["deflected_goals"] == 1 and f["own_goal_share"] == 0.0
