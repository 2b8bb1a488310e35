"""`python -m match.bench lockstep --json` prints its keys for each size (a short
real match; speed itself is not tested)."""
import json

from match.bench import lockstep


def test_lockstep_bench_prints_the_keys_per_size(capsys):
    assert lockstep.main(["--json", "--sizes", "1", "--seconds", "0.3"]) == 0
    (row,) = [json.loads(line) for line in capsys.readouterr().out.splitlines() if line.startswith("{")]
    assert {"players_per_team", "rtf", "physics_only_rtf", "overhead_fraction", "robot_rss_mb",
            "total_rss_mb", "cpu_ms_per_tick", "rtf_runs"} <= set(row)
    assert row["players_per_team"] == 1 and row["rtf"] > 0 and row["rtf_runs"] == [row["rtf"]]
    assert 0 < row["robot_rss_mb"] < row["total_rss_mb"] and row["deaths"] == 0
    cpu = row["cpu_ms_per_tick"]   # a short match: sampled a few times only
    assert set(cpu) >= {"all"} and all(v >= 0.0 for v in cpu.values())
