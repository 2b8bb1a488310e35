"""What the goalie counts as its own ball seen, and a teammate's ball as valid (seed 5.8:
the ball filter keeps the ball 30 cycles = 1 s; 5.4.1 step 6: a teammate that cannot see
the ball has a NaN distance)."""
import json

from behaviours.goalie import GoalieParams
from behaviours.goalie.intercept import should_clear
from behaviours.goalie.situation import situation
from boards import DIMS, GOAL_X, board, teammate
from match.bench import goalie as bench

P = GoalieParams()
NEAR = (GOAL_X + 0.8, 0.0)


def test_own_ball_is_seen_for_1_s_after_the_last_sighting():
    assert situation(board(ball=NEAR, ball_age=0.9), P, DIMS).my_ball_seen is True
    late = situation(board(ball=NEAR, ball_age=1.1, visible=0, team_ball=NEAR), P, DIMS)
    assert late.my_ball_seen is False and late.ball_source == "team"


def test_teammate_ball_counts_for_1_s():
    fresh = teammate(2, pose=(NEAR[0] + 0.3, 0.0, 0.0), ball=NEAR, ball_age=0.9)
    stale = teammate(2, pose=(NEAR[0] + 0.3, 0.0, 0.0), ball=NEAR, ball_age=1.1)
    assert should_clear(situation(board(ball=NEAR, teammates=[fresh]), P, DIMS), P, DIMS)[1] == "5.4.1.8:False"
    assert should_clear(situation(board(ball=NEAR, teammates=[stale]), P, DIMS), P, DIMS)[1] == "5.4.1.6:True"


def test_bench_prints_json_medians(capsys):
    assert bench.main(["--calls", "3"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(bench.BOARDS) <= set(out) and out["all_median_us"] > 0.0
