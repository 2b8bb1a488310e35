"""The report's intervals and tests against values worked out by hand."""
from __future__ import annotations

import math

import numpy as np
import pytest

from match.sweep.stats import bootstrap_mean, permutation_test, sign_flip_test, wilson


def test_wilson_interval_matches_the_textbook_values():
    assert wilson(5, 10) == pytest.approx((0.5, 0.2366, 0.7634), abs=1e-4)
    share, low, high = wilson(0, 10)
    assert (share, low) == (0.0, 0.0) and high == pytest.approx(0.2775, abs=1e-4)
    assert wilson(10, 10)[1] == pytest.approx(1 - 0.2775, abs=1e-4)
    assert all(math.isnan(v) for v in wilson(0, 0))


def test_bootstrap_mean_is_reproducible_and_brackets_the_mean():
    values = [0, 1, 2, 3, 1, 0, 2, 5]
    mean, low, high = bootstrap_mean(values)
    assert mean == pytest.approx(np.mean(values))
    assert low < mean < high
    assert bootstrap_mean(values) == (mean, low, high)
    assert bootstrap_mean([2, 2, 2]) == (2.0, 2.0, 2.0)
    assert bootstrap_mean([4]) == (4.0, 4.0, 4.0)
    assert bootstrap_mean([None, 3, None])[0] == 3.0


def test_sign_flip_test_is_exact_for_few_matches():
    assert sign_flip_test([1] * 5) == pytest.approx(2 / 32)     # only all-plus and all-minus as extreme
    assert sign_flip_test([1] * 6) == pytest.approx(2 / 64)
    assert sign_flip_test([0, 0, 0]) == 1.0
    assert sign_flip_test([1, -1]) == 1.0
    assert math.isnan(sign_flip_test([]))
    assert sign_flip_test([2] * 30) < 0.001                      # Monte Carlo beyond 16


def test_permutation_test_separates_different_groups_only():
    assert permutation_test([1, 2, 3, 1], [1, 2, 3, 1]) == 1.0
    assert permutation_test([0] * 8 + [1], [3] * 8 + [4]) < 0.001
    p = permutation_test([0, 1, 0, 1, 2], [1, 0, 1, 1, 0])
    assert 0.3 < p <= 1.0
    assert math.isnan(permutation_test([], [1]))
