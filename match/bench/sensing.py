"""`python -m match.bench sensing --json`: the robot's sensing against the world's truth,
with the simulated cameras and sensor noise (match/world/robot_senses.py) and the robot's
own pipeline (robots/sensing/pipeline.py).

- ball: a standing robot points its head at balls placed (referee hands) at random spots
  0.3-6 m ahead; ball filter position error by distance bin, detection share, and how
  often a resting ball is wrongly flagged moving;
- rolling: balls rolled past the robot at 0.8-2.5 m/s; velocity error while the filter
  says moving, delay until it says so;
- localisation: a scripted walk around the pitch (commands from the true pose towards
  waypoints, MotionEngine walk, head sweeping) for --walk-seconds (300: five
  minutes); position and heading error median and 95th percentile, fraction of time lost.
`--robot-side` adds match/bench/robot_sensing.py's measurements (IMU, gyro offset, team ball).
"""
from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np

from match.world.config import PlayerSpec, TeamSpec, WorldConfig
from match.world.ids import RobotId
from match.world.robot_senses import RobotSenses
from match.world.world import World
from robots.interface import ActuatorFrame
from robots.nao.joints import JOINT_INDEX
from robots.nao.poses import STAND
from robots.sensing.pipeline import SensingPipeline

ME = RobotId(0, 1)
DISTANCE_BINS = (0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0)


def _rel(point, pose):
    dx, dy = point[0] - pose[0], point[1] - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (c * dx + s * dy, -s * dx + c * dy)


def _head_towards(rel, camera_height: float = 0.45) -> tuple[float, float]:
    """Head yaw/pitch that put a ground point in the top camera (far) or the bottom (near)."""
    d = math.hypot(*rel)
    yaw = max(-2.0, min(2.0, math.atan2(rel[1], rel[0])))
    down = math.atan2(camera_height, max(d, 0.1))
    pitch = down - (0.69 if d < 1.0 else 0.02)   # bottom camera looks 39.7 deg lower
    return yaw, max(-0.6, min(0.5, pitch))


def _world(seed: int, me_pose, others=()) -> World:
    teams = (TeamSpec(1, "blue", [PlayerSpec(1, me_pose)]),
             TeamSpec(2, "red", [PlayerSpec(i + 1, p) for i, p in enumerate(others)]))
    return World(WorldConfig(teams=teams, seed=seed, ball_start=(3.0, 2.5)))


def _stand_frame(world: World, head) -> dict:
    t = list(STAND)
    t[JOINT_INDEX["HeadYaw"]], t[JOINT_INDEX["HeadPitch"]] = head
    return {ME: ActuatorFrame(tick=world.tick, joint_target=t, joint_stiffness=[1.0] * 25)}


def ball_and_rolling(seed: int, placements: int, rolls: int) -> dict:
    rng = np.random.default_rng([seed, 1])
    me = (-3.5, 0.0, 0.0)
    world = _world(seed, me, others=[(2.0, 2.5, math.pi)])
    senses = RobotSenses(world, seed)
    pipe = SensingPipeline(world.preset.field, own_team=0, seed=seed, initial_poses=[me])
    head = (0.0, 0.3)
    for _ in range(100):                          # settle, gyro calibration
        pipe.step(senses(ME), (0.0, 0.0, 0.0), 0.01)
        world.step(_stand_frame(world, head))
    errors = {i: [] for i in range(len(DISTANCE_BINS) - 1)}
    seen = {i: [0, 0] for i in errors}
    false_moving, resting_frames = 0, 0
    for _ in range(placements):
        d = rng.uniform(0.3, 6.0)
        a = rng.uniform(-0.5, 0.5)
        world.place_ball((me[0] + d * math.cos(a), me[1] + d * math.sin(a)))
        for k in range(250):                      # 2.5 s per placement, the first 1 s to settle
            truth = world.ball_truth().position
            rel = _rel(truth, world.robot_truth(ME).pose_field)
            head = _head_towards(rel)
            f = senses(ME)
            pipe.step(f, (0.0, 0.0, 0.0), 0.01)
            world.step(_stand_frame(world, head))
            if k < 100 or f.percepts is None:
                continue
            dist = math.hypot(*rel)
            b = min(int(np.searchsorted(DISTANCE_BINS, dist, side="right")) - 1, len(errors) - 1)
            seen[b][1] += 1
            if pipe.ball.valid and pipe.ball.seen_recently:
                seen[b][0] += 1
                errors[b].append(math.dist(pipe.ball.ball_rel, rel))
                resting_frames += 1
                false_moving += pipe.ball.ball_moving
    ball = {}
    for i, e in errors.items():
        key = f"{DISTANCE_BINS[i]:.0f}-{DISTANCE_BINS[i + 1]:.0f} m"
        ball[key] = {"median_error": float(np.median(e)) if e else None,
                     "p95_error": float(np.percentile(e, 95)) if e else None,
                     "seen_fraction": seen[i][0] / seen[i][1] if seen[i][1] else None,
                     "frames": seen[i][1]}
    vel_err, delays, moving_share = [], [], []
    for _ in range(rolls):
        start = (me[0] + rng.uniform(3.0, 4.5), rng.uniform(-1.0, 1.0))
        speed = rng.uniform(0.8, 2.5)
        aim = (me[0] + rng.uniform(0.5, 1.5), rng.uniform(-0.8, 0.8))
        dirn = np.array(aim) - np.array(start)
        dirn /= np.linalg.norm(dirn)
        world.place_ball(start)
        for _ in range(60):                        # the filter sees it at rest first
            truth = world.ball_truth().position
            head = _head_towards(_rel(truth, world.robot_truth(ME).pose_field))
            pipe.step(senses(ME), (0.0, 0.0, 0.0), 0.01)
            world.step(_stand_frame(world, head))
        world.place_ball(start, tuple(speed * dirn))
        t_kick, t_flag, frames, flagged = world.sim_time, None, 0, 0
        for k in range(250):
            truth = world.ball_truth()
            pose = world.robot_truth(ME).pose_field
            head = _head_towards(_rel(truth.position, pose))
            f = senses(ME)
            pipe.step(f, (0.0, 0.0, 0.0), 0.01)
            world.step(_stand_frame(world, head))
            v_true = np.array(truth.velocity[:2])
            if f.percepts is None or np.linalg.norm(v_true) < 0.3 or math.hypot(*_rel(truth.position, pose)) < 0.4:
                continue
            frames += 1
            if pipe.ball.ball_moving:
                flagged += 1
                if t_flag is None:
                    t_flag = world.sim_time - t_kick
                c, s = math.cos(pose[2]), math.sin(pose[2])
                v_rel = np.array([c * v_true[0] + s * v_true[1], -s * v_true[0] + c * v_true[1]])
                vel_err.append(float(np.linalg.norm(np.array(pipe.ball.velocity_rel) - v_rel)))
        if t_flag is not None:
            delays.append(t_flag)
        if frames:
            moving_share.append(flagged / frames)
    rolling = {"rolls": rolls,
               "velocity_error_median": float(np.median(vel_err)) if vel_err else None,
               "velocity_error_p95": float(np.percentile(vel_err, 95)) if vel_err else None,
               "moving_flag_delay_median_s": float(np.median(delays)) if delays else None,
               "rolls_flagged_moving": len(delays),
               "moving_flag_share_while_rolling": float(np.mean(moving_share)) if moving_share else None}
    return {"ball_by_distance": ball, "resting_ball_flagged_moving": false_moving / max(resting_frames, 1),
            "rolling": rolling}


def walk_localisation(seed: int, seconds: float) -> dict:
    from robots.motion.engine import MotionEngine
    from robots.motion.head import HEAD_PITCH, HEAD_YAW
    from robots.motion.request import MotionRequest
    start = (-3.0, -2.0, 0.0)
    world = _world(seed, start, others=[(0.0, 0.5, math.pi), (2.5, -0.5, math.pi)])
    senses = RobotSenses(world, seed)
    pipe = SensingPipeline(world.preset.field, own_team=0, seed=seed, initial_poses=[start])
    engine = MotionEngine()
    waypoints = [(3.0, -2.0), (3.0, 2.0), (-3.0, 2.0), (-3.0, -2.0)]
    wp = 0
    odo = (0.0, 0.0, 0.0)
    pos_err, head_err, lost, falls, was_fallen, mirrored = [], [], 0, 0, False, 0
    n = int(seconds / 0.01)
    for k in range(n):
        truth = world.robot_truth(ME)
        x, y, th = truth.pose_field
        tx, ty = waypoints[wp]
        if math.hypot(tx - x, ty - y) < 0.3:
            wp = (wp + 1) % len(waypoints)
        bearing = math.remainder(math.atan2(ty - y, tx - x) - th, 2 * math.pi)
        walk = (0.2 if abs(bearing) < 0.4 else 0.0, 0.0, max(-0.5, min(0.5, 1.2 * bearing)))
        head = (1.0 * math.sin(2 * math.pi * k / 300), 0.2)
        f = senses(ME)
        est = pipe.step(f, odo, 0.01)
        out = engine.step(MotionRequest("walk", walk), f, pipe.body, 0.01)
        odo = out.odometry_delta
        frame = out.actuator_frame(f.tick)
        frame.joint_target[HEAD_YAW], frame.joint_target[HEAD_PITCH] = head
        world.step({ME: frame})
        falls += truth.fallen and not was_fallen
        was_fallen = truth.fallen
        if k % 3 == 0:
            pos_err.append(math.dist(est.pose.pose_team[:2], (x, y)))
            head_err.append(abs(math.remainder(est.pose.pose_team[2] - th, 2 * math.pi)))
            lost += pipe.pose.is_lost
            mirrored += math.dist(est.pose.pose_team[:2], (-x, -y)) < 1.0 < math.dist(est.pose.pose_team[:2], (x, y))
    return {"seconds": seconds, "falls": falls,
            "position_error_median": float(np.median(pos_err)),
            "position_error_p95": float(np.percentile(pos_err, 95)),
            "heading_error_median_deg": math.degrees(float(np.median(head_err))),
            "heading_error_p95_deg": math.degrees(float(np.percentile(head_err, 95))),
            "lost_fraction": lost / len(pos_err),
            "mirrored_fraction": mirrored / len(pos_err)}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.bench sensing", description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--placements", type=int, default=40)
    ap.add_argument("--rolls", type=int, default=15)
    ap.add_argument("--walk-seconds", type=float, default=300.0)
    ap.add_argument("--robot-side", action="store_true", help="also run match/bench/robot_sensing.py")
    a = ap.parse_args(argv)
    for name in ("placements", "rolls", "walk_seconds"):
        if getattr(a, name) <= 0:
            ap.error(f"--{name.replace('_', '-')}: {getattr(a, name)}; allowed: > 0")
    t0 = time.time()
    res = {"seed": a.seed, **ball_and_rolling(a.seed, a.placements, a.rolls),
           "localisation_walk": walk_localisation(a.seed, a.walk_seconds)}
    if a.robot_side:
        from match.bench import robot_sensing
        res["robot_side"] = robot_sensing.run(20.0, a.seed, 300.0, 300.0)
    res["wall_seconds"] = time.time() - t0
    print(json.dumps(res) if a.json else json.dumps(res, indent=2))
    return 0
