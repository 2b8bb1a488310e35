"""The FSR fault detector keeps its window statistics incrementally; it must decide
exactly as the plain rule over the whole window does, tick by tick."""
import math

import numpy as np

from robots.sensing.fsr_faults import FsrFaultDetector, FsrFaultParams


class _WindowRule:
    """The rule of robots/sensing/fsr_faults.py computed from the whole window each tick."""

    def __init__(self, p=FsrFaultParams()):
        self.p, self.h, self.faulty, self.stuck = p, [], [False] * 8, [0] * 8

    def step(self, left, right):
        p = self.p
        v = [float(x) for x in (*left, *right)]
        for i, x in enumerate(v):
            if not math.isfinite(x) or not p.min_force <= x <= p.max_force:
                self.faulty[i] = True
                v[i] = v[i] if math.isfinite(x) else 0.0
        self.h = (self.h + [v])[-p.window:]
        if len(self.h) == p.window:
            h = np.array(self.h)
            span, jump = np.ptp(h, axis=0), np.abs(np.diff(h, axis=0)).mean(axis=0)
            for foot in (0, 4):
                for i in range(foot, foot + 4):
                    others = [j for j in range(foot, foot + 4) if j != i and not self.faulty[j]]
                    if not others:
                        continue
                    if span[i] == 0.0 and max(span[j] for j in others) > p.siblings_moving_span:
                        self.stuck[i] += 1
                        self.faulty[i] |= self.stuck[i] >= p.stuck_persist
                    else:
                        self.stuck[i] = 0
                    sib = sum(jump[j] for j in others) / len(others)
                    self.faulty[i] |= jump[i] > p.erratic_min_jump and jump[i] > p.erratic_ratio * max(sib, 1e-3)
        return tuple(self.faulty)


def test_incremental_window_decides_as_the_whole_window_rule():
    rng = np.random.default_rng(11)
    for case in range(5):
        fast, slow = FsrFaultDetector(), _WindowRule()
        for t in range(900):
            x = 6.0 + rng.normal(0.0, 0.3, 8) * (1.0 + 3.0 * math.sin(t / 40.0) ** 2)
            if case >= 1:
                x[1] = 0.0                                   # dead
            if case >= 2:
                x[5] = 3.3                                   # stuck
            if case >= 3:
                x[6] = rng.uniform(0.0, 25.0) if t % 2 else 0.0   # erratic
            if case == 4 and t % 200 < 60:
                x[:4] = 0.0                                  # a lifted foot: all four at rest
            if case == 4 and t == 450:
                x[2] = float("nan")
            assert fast.step(x[:4], x[4:]) == slow.step(x[:4], x[4:]), (case, t)
        assert any(fast.faulty) == (case >= 1)
