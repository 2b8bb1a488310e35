"""`python -m match.bench compare`: matches of each tree, interleaved, then the medians."""
import json
import os

import pytest

from match.bench import compare

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_compare_runs_each_tree_per_round_and_summarises(capsys):
    assert compare.main(["--json", "--tree", ROOT, "--tree", ROOT, "--players", "1",
                         "--seconds", "0.3", "--rounds", "1"]) == 0
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    matches, summaries = rows[:2], rows[2:]
    assert [m["round"] for m in matches] == [0, 0] and all(m["rtf"] > 0 for m in matches)
    assert len(summaries) == 2 and all(s["runs"] == 1 and s["rtf_median"] > 0 for s in summaries)


def test_a_tree_that_is_not_a_checkout_is_refused(tmp_path, capsys):
    with pytest.raises(SystemExit):
        compare.main(["--tree", str(tmp_path)])
    assert f"--tree: {str(tmp_path)!r}; allowed: a checkout" in capsys.readouterr().err
