"""The stage timer's call histograms: the median and 90th percentile call of a stage, and
histograms that merge over runs and robots (robots/stage_timer.py)."""
import math

from robots import stage_timer
from robots.stage_timer import StageTimer, bin_ms, bin_of, merge_hist, percentile_ms


def test_a_bin_holds_the_calls_within_ten_percent():
    for seconds in (2e-6, 5.3e-5, 1e-4, 0.0123):
        index = bin_of(seconds)
        low = stage_timer.BIN_FLOOR_S * stage_timer.BIN_RATIO ** (index - 1)
        assert low <= seconds * (1 + 1e-9) and seconds < low * stage_timer.BIN_RATIO * (1 + 1e-9)
        # the representative time is within one bin of the call
        assert abs(math.log(bin_ms(index) / (1000.0 * seconds))) <= math.log(stage_timer.BIN_RATIO)
    assert bin_of(0.0) == 0 and bin_of(-1.0) == 0 and bin_ms(0) == 1e-3


def test_the_median_call_is_not_the_mean():
    # 90 cheap calls (0.05 ms) and 10 dear ones (1 ms): mean 0.145 ms, median 0.05 ms
    hist = merge_hist([{bin_of(5e-5): 90}, {str(bin_of(1e-3)): 10}])   # JSON keys are strings
    assert abs(percentile_ms(hist, 0.5) - 0.05) < 0.05 * 0.1
    assert abs(percentile_ms(hist, 0.95) - 1.0) < 0.1
    assert percentile_ms({}, 0.5) == 0.0


def test_the_timer_table_carries_percentiles_and_histogram(monkeypatch):
    clock = iter([0.0, 5e-5, 1.0, 1.0 + 5e-5, 2.0, 2.001])
    monkeypatch.setattr(stage_timer.time, "thread_time", lambda: next(clock))
    timer = StageTimer()
    for _ in range(3):
        timer.stop("behaviour", timer.start())
    row = timer.table(ticks=3)["behaviour"]
    assert row["calls"] == 3 and sum(row["hist"].values()) == 3
    assert abs(row["ms_per_call"] - (0.05 + 0.05 + 1.0) / 3) < 1e-3
    assert abs(row["ms_per_call_p50"] - 0.05) < 0.005 and abs(row["ms_per_call_p90"] - 1.0) < 0.1
