"""The physics benchmarks print the JSON the docs quote (schema only; speed is not tested)."""
import json

from match.bench import ball, physics
from match.world.config import DEFAULT_TIMESTEP


def test_physics_bench_prints_one_json_object_per_case(capsys):
    assert physics.main(["--json", "--robots", "1", "2", "--seconds", "0.05", "--warmup", "0",
                         "--repeat", "1"]) == 0
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [(r["robots"], r["mode"]) for r in rows] == [(1, "stand"), (2, "stand"), (1, "flail"), (2, "flail")]
    for r in rows:
        assert {"robots", "mode", "steps_per_s", "tick_ms", "rtf"} <= set(r)
        assert r["steps_per_s"] > 0 and r["tick_ms"] > 0 and r["rtf"] > 0
        assert r["rtf"] == r["rtf"] and r["timestep"] == DEFAULT_TIMESTEP


def test_ball_bench_reports_distance_against_prediction(capsys):
    assert ball.main(["--json", "--speeds", "1.0", "--timesteps", "0.002", "--cones", "pyramidal"]) == 0
    (row,) = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert row["predicted"] == 1.25 and abs(row["ratio"] - 1.0) < 0.15
