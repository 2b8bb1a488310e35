"""The robot_sensing benchmark's team-ball and localisation parts (match/bench/robot_sensing.py),
on synthetic data: no physics, no world.

- team_ball_run: the fused team ball against the true ball with packet loss (synthetic
  teammates and ball, team messages at 1 Hz);
- localisation_synthetic: synthetic percepts from the field map (match/bench/percept_synthetic.py)
  along a walk around the pitch with 10 % odometry error;
- solo_walk_blind_spells / localisation_blind_spells: the same walk with blind spells: how
  often the estimate is the mirror pose.
"""
from __future__ import annotations

import math

import numpy as np

from field.presets import preset
from match.bench.percept_synthetic import visible_ground_percepts
from robots.sensing.field_features import field_features
from robots.sensing.localisation import Localisation
from robots.sensing.projection import LineObservation
from robots.sensing.team_ball import BallReport, TeamBall

BLIND_SPELL = (20.0, 45.0)      # s of every minute in which the camera sees only spurious corners


def team_ball_run(loss: float, seconds: float, rng: np.random.Generator) -> dict:
    """Four teammates at fixed poses see a ball that is kicked around; a fifth robot that
    never sees it fuses their 1 Hz reports, some lost."""
    mates = [(-3.5, 0.0), (-1.5, 1.5), (-1.5, -1.5), (1.5, 0.0)]
    tb = TeamBall()
    ball = np.array([0.0, 0.0])
    vel = np.zeros(2)
    last_seen = {i: (-1e9, np.zeros(2), 1.0) for i in range(len(mates))}
    errs, valid = [], 0
    dt = 1.0 / 30.0
    n = int(seconds / dt)
    for k in range(n):
        t = k * dt
        if k % int(5.0 / dt) == 0:
            vel = rng.normal(0, 1.0, 2)
        speed = float(np.linalg.norm(vel))
        if speed > 0:
            vel = vel * max(0.0, speed - 0.4 * dt) / speed
        ball = np.clip(ball + vel * dt, [-4.5, -3.0], [4.5, 3.0])
        for i, m in enumerate(mates):
            d = math.dist(m, ball)
            if d < 4.0 and rng.random() < 0.8:
                std = 0.05 + 0.05 * d
                last_seen[i] = (t, ball + rng.normal(0, std, 2), std)
            if k % int(1.0 / dt) == (i * 7) % 30:   # 1 Hz, staggered
                seen_t, pos, std = last_seen[i]
                if seen_t > -1e8 and rng.random() >= loss:
                    tb.receive(BallReport(i + 1, (float(pos[0]), float(pos[1])), std, t - seen_t, t))
        est = tb.step(t)
        if est.valid:
            valid += 1
            errs.append(math.dist(est.ball_team, ball))
    return {"loss": loss, "median_error": float(np.median(errs)) if errs else None,
            "p95_error": float(np.percentile(errs, 95)) if errs else None,
            "valid_fraction": valid / n}


def localisation_synthetic(seconds: float, rng: np.random.Generator) -> dict:
    dims = preset("current").field
    feats = field_features(dims)
    waypoints = [(-3.5, -2.0), (3.5, -2.0), (3.5, 2.0), (-3.5, 2.0)]
    pose = np.array([-3.5, -2.0, 0.0])
    loc = Localisation(dims, np.random.default_rng(rng.integers(1 << 31)), initial_poses=[tuple(pose)])
    dt = 1.0 / 30.0
    pos_err, head_err, lost = [], [], 0
    wp = 1
    n = int(seconds / dt)
    for k in range(n):
        target = waypoints[wp]
        dx, dy = target[0] - pose[0], target[1] - pose[1]
        if math.hypot(dx, dy) < 0.3:
            wp = (wp + 1) % len(waypoints)
        bearing = math.remainder(math.atan2(dy, dx) - pose[2], 2 * math.pi)
        turn = max(-0.6, min(0.6, 1.5 * bearing))
        fwd = 0.2 if abs(bearing) < 0.5 else 0.05
        step = np.array([fwd * dt, 0.0, turn * dt])
        c, s = math.cos(pose[2]), math.sin(pose[2])
        pose = pose + np.array([c * step[0], s * step[0], step[2]])
        loc.predict(tuple(step * (1.0 + rng.normal(0, 0.1, 3))), dt)
        head = 1.0 * math.sin(2 * math.pi * k / 120)
        est = loc.update(visible_ground_percepts(feats, tuple(pose), head, rng))
        pos_err.append(math.dist(est.pose_team[:2], pose[:2]))
        head_err.append(abs(math.remainder(est.pose_team[2] - pose[2], 2 * math.pi)))
        lost += est.is_lost
    return {"seconds": seconds,
            "position_error_median": float(np.median(pos_err)),
            "position_error_p95": float(np.percentile(pos_err, 95)),
            "heading_error_median_deg": math.degrees(float(np.median(head_err))),
            "heading_error_p95_deg": math.degrees(float(np.percentile(head_err, 95))),
            "lost_fraction": lost / n}


def solo_walk_blind_spells(seconds: float, seed: int):
    """Issue 7's failure on synthetic percepts: a lone robot (no team ball) walks around
    the pitch (10 % odometry error, odometry every 10 ms tick, 30 camera frames a second);
    in BLIND_SPELL of every minute the camera sees only two spurious corners a frame, so
    the estimate explains nothing, new particles are drawn and the last sure pose grows
    old: before this issue the robot then often re-localised onto the mirror pose.
    Yields (t, true pose, LocalisationEstimate) per camera frame."""
    dims = preset("current").field
    feats = field_features(dims)
    dt = 1.0 / 30.0
    rng = np.random.default_rng(seed)
    waypoints = [(-3.5, -2.0), (3.5, -2.0), (3.5, 2.0), (-3.5, 2.0)]
    pose = np.array([-3.5, -2.0, 0.0])
    wp = 1
    loc = Localisation(dims, np.random.default_rng(seed + 100), initial_poses=[tuple(pose)])
    for k in range(int(seconds / dt)):
        t = k * dt
        dx, dy = waypoints[wp][0] - pose[0], waypoints[wp][1] - pose[1]
        if math.hypot(dx, dy) < 0.3:
            wp = (wp + 1) % len(waypoints)
        bearing = math.remainder(math.atan2(dy, dx) - pose[2], 2 * math.pi)
        step = np.array([(0.2 if abs(bearing) < 0.5 else 0.05) * dt, 0.0,
                         max(-0.6, min(0.6, 1.5 * bearing)) * dt])
        c, s = math.cos(pose[2]), math.sin(pose[2])
        pose = pose + np.array([c * step[0], s * step[0], step[2]])
        for _ in range(3):
            loc.predict(tuple(step / 3 * (1.0 + rng.normal(0, 0.1, 3))), dt / 3)
        gp = visible_ground_percepts(feats, tuple(pose), math.sin(2 * math.pi * k / 120), rng)
        if BLIND_SPELL[0] <= t % 60.0 < BLIND_SPELL[1]:
            gp.lines.clear()
            gp.posts.clear()
            for _ in range(2):
                gp.lines.append(LineObservation(str(rng.choice(["L", "T", "X"])),
                                                (float(rng.uniform(0.5, 3.0)), float(rng.uniform(-1.5, 1.5))),
                                                None, math.nan))
        yield t, pose.copy(), loc.update(gp)


def localisation_blind_spells(seconds: float, seed: int) -> dict:
    """solo_walk_blind_spells summarised: mirrored share of all frames; position error
    outside the spells and the 5 s after them."""
    mirrored, n, good = 0, 0, []
    for t, (x, y, _), est in solo_walk_blind_spells(seconds, seed):
        err = math.dist(est.pose_team[:2], (x, y))
        mirrored += math.dist(est.pose_team[:2], (-x, -y)) < 1.0 < err
        n += 1
        if t > 5.0 and not BLIND_SPELL[0] <= t % 60.0 < BLIND_SPELL[1] + 5.0:
            good.append(err)
    return {"seconds": seconds, "mirrored_fraction": mirrored / n,
            "position_error_median_outside_spells": float(np.median(good)),
            "position_error_p95_outside_spells": float(np.percentile(good, 95))}
