"""On synthetic percepts: a lone robot (no team ball) keeps its side through
spells without usable features, corner directions tell corners apart, the vectorised
likelihood scores as the per-landmark one, and the particle count adapts."""
from __future__ import annotations

import math

import numpy as np
import pytest

from field.presets import preset
from match.bench.percept_synthetic import visible_ground_percepts
from match.bench.sensing_synthetic import BLIND_SPELL, solo_walk_blind_spells
from robots.sensing.feature_likelihood import frame_observations, observation_costs
from robots.sensing.field_features import field_features
from robots.sensing.localisation import Localisation, LocalisationParams
from robots.sensing.projection import GroundPercepts, LineObservation, PostObservation

DIMS = preset("current").field
FEATURES = field_features(DIMS)
@pytest.mark.parametrize("seed", [1, 2])
def test_solo_walk_with_blind_spells_never_takes_the_mirror(seed):
    # how often the mirror was taken before the side anchor, and after: docs/sensing.md
    mirrored, n, good = 0, 0, []
    for t, pose, est in solo_walk_blind_spells(130.0, seed):
        x, y, _ = pose
        err = math.dist(est.pose_team[:2], (x, y))
        mirrored += math.dist(est.pose_team[:2], (-x, -y)) < 1.0 < err
        n += 1
        since = (t % 60.0) - BLIND_SPELL[1]
        if t > 5.0 and not BLIND_SPELL[0] <= t % 60.0 < BLIND_SPELL[1] and not 0.0 <= since < 5.0:
            good.append(err)                 # features visible for 5 s: re-localised
    assert mirrored / n < 0.02
    assert np.median(good) < 0.1 and np.percentile(good, 95) < 0.6


def _rel(p, pose):
    dx, dy = p[0] - pose[0], p[1] - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (c * dx + s * dy, -s * dx + c * dy)


def test_kidnapped_robot_without_team_ball_becomes_lost_and_recovers():
    rng = np.random.default_rng(21)
    pose = (-2.0, 1.0, 0.5)
    loc = Localisation(DIMS, np.random.default_rng(22), initial_poses=[pose])
    for k in range(60):
        est = loc.update(visible_ground_percepts(FEATURES, pose, 1.2 * math.sin(2 * math.pi * k / 90), rng))
    assert not est.is_lost
    # Carried off 2.4 m and turned by 1.1 rad. Without a team ball only continuity tells
    # this pose from its mirror (4.7 m and 2.1 rad from the last sure pose); a pose as far
    # from the last sure one as from its mirror is a coin toss for any filter.
    pose = (-2.8, -1.2, 1.6)
    lost, recovered = False, None
    for k in range(60, 360):
        est = loc.update(visible_ground_percepts(FEATURES, pose, 1.2 * math.sin(2 * math.pi * k / 90), rng))
        lost = lost or est.is_lost
        ok = math.dist(est.pose_team[:2], pose[:2]) < 0.2
        if lost and recovered is None and ok and not est.is_lost:
            recovered = k
    assert lost
    assert recovered is not None and recovered - 60 < 240      # within 8 s
    assert math.dist(est.pose_team[:2], pose[:2]) < 0.2 and not est.is_lost


def _corner_frame(kind: str, rel, orientation: float) -> GroundPercepts:
    second = (rel[0] + 0.25 * math.cos(orientation), rel[1] + 0.25 * math.sin(orientation))
    return GroundPercepts(lines=[LineObservation(kind, rel, second, orientation)])


def test_corner_direction_tells_corners_apart():
    """The robot sees the field corner (4.5, 3.0) 2 m ahead. Turned by 90 deg about the
    corner it would see the same point: only the direction tells which is right."""
    loc = Localisation(DIMS, np.random.default_rng(0))
    corner = np.array([4.5, 3.0])
    truth = np.array([corner[0] - 2.0 * math.cos(0.6), corner[1] - 2.0 * math.sin(0.6), 0.6])
    turned = truth.copy()       # the same corner 2 m ahead, the robot turned about it by 90 deg
    turned[2] = truth[2] + math.pi / 2
    turned[:2] = corner - 2.0 * np.array([math.cos(turned[2]), math.sin(turned[2])])
    rel = _rel(corner, truth)
    seen = math.remainder(FEATURES.point_angles["L"][0] - truth[2], 2 * math.pi)
    poses = np.array([truth, turned])
    with_dir = frame_observations(_corner_frame("L", rel, seen), loc.grid, loc._model, (0.0, 0.0, 0.5))
    no_dir = frame_observations(GroundPercepts(lines=[LineObservation("L", rel, None, math.nan)]),
                                loc.grid, loc._model, (0.0, 0.0, 0.5))
    c_dir = observation_costs(poses, with_dir, loc.grid)[:, 0]
    c_none = observation_costs(poses, no_dir, loc.grid)[:, 0]
    assert c_none[0] < 0.01 and c_none[1] < 0.01          # the point alone: both fit
    # with its direction the turned pose pays the full (capped) direction cost
    cap = loc.params.orientation_cost_cap
    assert c_dir[0] < 0.01 and c_dir[1] > cap - 0.01


def _angle_cost(o, d_o, h, s_psi, s_b, px, py):
    """The measurement model written out for one observation o (camera at the origin):
    depression angle atan(h/d) and bearing, each Gaussian."""
    d_p = np.hypot(px, py)
    dpsi = np.arctan(h / d_o) - np.arctan(h / d_p)
    db = np.remainder(np.arctan2(py, px) - math.atan2(o[1], o[0]) + math.pi, 2 * math.pi) - math.pi
    return (dpsi / s_psi) ** 2 + (db / s_b) ** 2


def test_vectorised_costs_match_the_per_landmark_costs():
    """Near the truth the grid's nearest map feature is the one the angle-space score
    prefers: the vectorised costs equal the minimum over every landmark of the kind."""
    rng = np.random.default_rng(5)
    loc = Localisation(DIMS, np.random.default_rng(6))
    truth = (-1.5, 0.8, -0.4)
    gp = visible_ground_percepts(FEATURES, truth, 0.3, rng, max_range=4.0)
    gp.posts.append(PostObservation(_rel(FEATURES.posts[2], truth), -1))
    obs = frame_observations(gp, loc.grid, loc._model, (0.0, 0.0, 0.5))
    assert len(obs.points) >= 2 and len(obs.segments) >= 1
    poses = np.array(truth) + rng.normal(0, 1, (50, 3)) * np.array([0.15, 0.15, 0.05])
    got = observation_costs(poses, obs, loc.grid)
    a, h = loc.params.angle_std, 0.5
    for j, (kind, o) in enumerate(zip(obs.kinds, obs.points)):
        marks = loc.grid.landmarks(kind)
        d_o = math.hypot(*o)
        s_psi = a + loc.params.obs_std_base * h / (d_o * d_o + h * h)
        s_b = a + loc.params.obs_std_base / d_o
        best = np.full(len(poses), np.inf)
        for m in marks:
            c, s = np.cos(poses[:, 2]), np.sin(poses[:, 2])
            dx, dy = m[0] - poses[:, 0], m[1] - poses[:, 1]
            cost = _angle_cost(o, d_o, h, s_psi, s_b, c * dx + s * dy, c * dy - s * dx)
            best = np.minimum(best, cost)
        np.testing.assert_allclose(got[:, j], best, rtol=1e-9, atol=1e-9)


def test_particle_count_adapts_to_the_state():
    rng = np.random.default_rng(9)
    prm = LocalisationParams()
    pose = (-2.5, -1.0, 0.3)
    loc = Localisation(DIMS, np.random.default_rng(10))
    loc.reset_own_half()
    assert len(loc.p) == prm.particles
    for k in range(150):
        loc.update(visible_ground_percepts(FEATURES, pose, 1.2 * math.sin(2 * math.pi * k / 90), rng))
    assert len(loc.p) == prm.particles_tracking           # converged: the cheap count
    for k in range(60):                                    # kidnapped: back to many
        loc.update(visible_ground_percepts(FEATURES, (1.0, 2.0, -2.0), 1.2 * math.sin(2 * math.pi * k / 90), rng))
        if len(loc.p) == prm.particles:
            break
    assert len(loc.p) == prm.particles


def test_odometry_is_applied_on_the_next_camera_frame():
    loc = Localisation(DIMS, np.random.default_rng(3), initial_poses=[(0.0, 0.0, math.pi / 2)])
    x0, y0, _ = loc.estimate().pose_team
    for _ in range(30):                       # 0.3 m forward (along +y), turning 0.3 rad
        loc.predict((0.01, 0.0, 0.01))
    est = loc.update(GroundPercepts())        # no features: odometry only
    x, y, th = est.pose_team
    assert abs(y - y0 - 0.3) < 0.03 and abs(x - x0 + 0.045) < 0.03
    assert abs(math.remainder(th - (math.pi / 2 + 0.3), 2 * math.pi)) < 0.05


def test_corner_directions_localise_from_the_own_half():
    rng = np.random.default_rng(13)
    loc = Localisation(DIMS, np.random.default_rng(14))
    loc.reset_own_half()
    pose = (-3.2, 1.2, -0.8)
    for k in range(120):
        est = loc.update(visible_ground_percepts(FEATURES, pose, 1.2 * math.sin(2 * math.pi * k / 90), rng,
                                                 corner_directions=True))
    assert math.dist(est.pose_team[:2], pose[:2]) < 0.2 and not est.is_lost
    assert abs(math.remainder(est.pose_team[2] - pose[2], 2 * math.pi)) < math.radians(10)


def test_bad_particle_counts_are_rejected_naming_the_field():
    with pytest.raises(ValueError, match="particles_tracking: 400"):
        LocalisationParams(particles_tracking=400)


@pytest.mark.parametrize("lost_share, recovers", [(0.8, True), (0.0, False)])
def test_a_robot_lost_most_of_the_time_gets_new_particles_although_lines_half_fit(lost_share, recovers):
    """A goalie carried to the centre circle: in the world its old pose still explained
    0.5-0.6 of what it saw (lines fit by chance), above `inject_quality`, and it kept that
    pose for 30 s (scenarios/goalie/lostscan_kidnapped.toml, seed 2). Being lost most of
    the time with the slow quality under `lost_quality` also injects new particles. Here
    the slow quality is pinned at 0.55 each frame, so only that second trigger can fire."""
    rng = np.random.default_rng(3)
    loc = Localisation(DIMS, np.random.default_rng(4), initial_poses=[(-4.25, 0.0, 0.0)])
    truth = (-0.8, 0.0, math.pi / 2)
    for k in range(90):
        loc.slow_quality, loc.lost_share = 0.55, lost_share
        est = loc.update(visible_ground_percepts(FEATURES, truth, 1.2 * math.sin(2 * math.pi * k / 90), rng))
    assert (math.dist(est.pose_team[:2], truth[:2]) < 0.3) == recovers
