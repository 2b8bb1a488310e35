"""The report's statistics, numpy only, each named for what it is:

- `wilson`: the Wilson score interval of a share (95 %): right also near 0 and 1 and for
  few matches, where the normal (Wald) interval is not.
- `bootstrap_mean`: the mean with a 95 % percentile bootstrap interval (resampling the
  matches, seeded, so the report is reproducible).
- `sign_flip_test`: the two-sided exact/Monte-Carlo sign-flip permutation test of "the
  mean of these paired differences is 0" (per match: home goals - away goals).
- `permutation_test`: the two-sided permutation test of "two groups have the same mean"
  (cell against the reference cell).
"""
from __future__ import annotations

import functools
import itertools
import math

import numpy as np

Z95 = 1.959963984540054     # the standard normal's 97.5 % quantile
BOOTSTRAP_SAMPLES = 4000
PERMUTATIONS = 20000
EXACT_UP_TO = 16            # sign flips: enumerate all 2^n up to this n
ALPHA = 0.05
STATS_SEED = 20_120         # a fixed seed: the same rows give the same report


def wilson(successes: int, n: int, z: float = Z95) -> tuple[float, float, float]:
    """(share, low, high); n = 0 gives nan."""
    if n == 0:
        return math.nan, math.nan, math.nan
    p = successes / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return p, max(0.0, centre - half), min(1.0, centre + half)


def bootstrap_mean(values, seed: int = STATS_SEED,
                   samples: int = BOOTSTRAP_SAMPLES) -> tuple[float, float, float]:
    """(mean, low, high) of the 95 % percentile bootstrap; one value: (v, v, v)."""
    x = np.asarray([v for v in values if v is not None], dtype=float)
    if x.size == 0:
        return math.nan, math.nan, math.nan
    mean = float(x.mean())
    if x.size == 1:
        return mean, mean, mean
    rng = np.random.default_rng(seed)
    means = x[rng.integers(0, x.size, size=(samples, x.size))].mean(axis=1)
    low, high = np.quantile(means, [0.025, 0.975])
    return mean, float(low), float(high)


def sign_flip_test(differences, seed: int = STATS_SEED, permutations: int = PERMUTATIONS) -> float:
    """p-value of mean(differences) = 0 against != 0; nan without data."""
    d = np.asarray([v for v in differences if v is not None], dtype=float)
    if d.size == 0:
        return math.nan
    observed = abs(d.mean())
    if d.size <= EXACT_UP_TO:
        signs = np.array(list(itertools.product((1.0, -1.0), repeat=d.size)))
    else:
        rng = np.random.default_rng(seed)
        signs = rng.choice((1.0, -1.0), size=(permutations, d.size))
    means = np.abs((signs * d).mean(axis=1))
    return float(np.mean(means >= observed - 1e-12))


@functools.lru_cache(maxsize=8)
def _relabellings(seed: int, permutations: int, size: int) -> np.ndarray:
    """The permutations' index arrays: they depend on the seed and sizes alone, and a
    report runs this test on every figure of every cell (the same sizes each time)."""
    rng = np.random.default_rng(seed)
    idx = np.argsort(rng.random((permutations, size)), axis=1)
    idx.flags.writeable = False
    return idx


def permutation_test(a, b, seed: int = STATS_SEED, permutations: int = PERMUTATIONS) -> float:
    """p-value of mean(a) = mean(b) against !=, by relabelling the pooled values."""
    x = np.asarray([v for v in a if v is not None], dtype=float)
    y = np.asarray([v for v in b if v is not None], dtype=float)
    if x.size == 0 or y.size == 0:
        return math.nan
    pooled = np.concatenate([x, y])
    observed = abs(x.mean() - y.mean())
    perm = pooled[_relabellings(seed, permutations, pooled.size)]
    diffs = np.abs(perm[:, :x.size].mean(axis=1) - perm[:, x.size:].mean(axis=1))
    # the observed labelling counts as one of the permutations (p is never 0)
    return float((np.sum(diffs >= observed - 1e-12) + 1) / (permutations + 1))
