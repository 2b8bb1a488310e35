"""The start pose the rules give (kick-off formation) also fixes the side: a robot whose
first camera frames explain little must not settle on the point-symmetric mirror pose
(seen in a 1v1 match: truth (-3.80, 0.00, -0.03), estimate (3.83, -0.01, 3.135))."""
from __future__ import annotations

import math

import numpy as np

from field.presets import preset
from match.bench.percept_synthetic import visible_ground_percepts
from robots.sensing.field_features import field_features
from robots.sensing.localisation import Localisation

DIMS = preset("current").field
FEATURES = field_features(DIMS)
START = (-3.8, 0.0, 0.0)


def _head_yaw(k):
    return 1.2 * math.sin(2 * math.pi * k / 90)  # a 3 s look-around at 30 fps


def test_start_pose_prior_keeps_the_side_after_unexplained_first_frames():
    outcomes = []
    for seed in range(8):
        rng = np.random.default_rng(seed)
        loc = Localisation(DIMS, np.random.default_rng(100 + seed), initial_poses=[START])
        # frames that the start pose does not explain (as a wrong camera tilt at start-up):
        # quality falls, new particles are drawn from the features, in mirrored pairs
        for k in range(12):
            loc.update(visible_ground_percepts(FEATURES, (0.5, 1.5, 2.0), _head_yaw(k), rng))
        for k in range(12, 150):
            est = loc.update(visible_ground_percepts(FEATURES, START, _head_yaw(k), rng))
        x, y, _ = est.pose_team
        outcomes.append("start" if math.dist((x, y), START[:2]) < 0.5 else
                        "mirror" if math.dist((x, y), (-START[0], -START[1])) < 0.5 else "elsewhere")
    assert outcomes == ["start"] * 8, outcomes
