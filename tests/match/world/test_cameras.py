"""Simulated cameras: field of view, occlusion, noise levels; sensor noise."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from match.world.cameras import Cameras
from match.world.perception_config import DetectionNoise, PerceptionConfig, PerceptionConfigError
from match.world.config import PlayerSpec, TeamSpec, WorldConfig
from match.world.ids import RobotId
from match.world.robot_senses import RobotSenses
from match.world.sensor_noise import SensorNoise, SensorNoiseConfig, SensorNoiseConfigError
from match.world.world import World
from robots.interface import ActuatorFrame, camera_phase
from robots.nao.joints import JOINT_INDEX
from robots.nao.poses import STAND
from robots.sensing.projection import Projector
from tests.match.world.scenes import crowded_world, turn_heads

A, B = RobotId(0, 1), RobotId(1, 1)


def _world(ball, b_pose=(0.0, 0.0, math.pi), seed=3):
    cfg = WorldConfig(teams=(TeamSpec(1, "blue", [PlayerSpec(1, (-1.0, 0.0, 0.0))]),
                             TeamSpec(2, "red", [PlayerSpec(1, b_pose)])),
                      seed=seed, ball_start=ball)
    w = World(cfg)
    w.settle(0.2)
    return w


def _no_fp(cfg: PerceptionConfig) -> PerceptionConfig:
    rows = {n: replace(getattr(cfg, n), false_positive_rate=0.0)
            for n in ("ball", "post", "point", "circle", "segment", "robot")}
    return replace(cfg, **rows)


def test_ball_hidden_behind_a_robot_is_not_reported():
    w = _world(ball=(0.6, 0.0), b_pose=(-0.4, 0.0, math.pi))   # B between A (x=-1) and the ball
    for level in ("perfect", "simulated"):
        cams = Cameras(w, seed=1, config=_no_fp(PerceptionConfig(level=level)))
        for _ in range(30):
            assert cams.percepts(A).balls == []
    # the robot in between is seen, with its team (0.6 m < 2 m)
    seen = Cameras(w, seed=1, config=PerceptionConfig(level="perfect")).percepts(A).robots
    assert len(seen) == 1 and seen[0].team == 1


def test_ball_beside_the_robot_in_front_is_reported_where_it_is():
    w = _world(ball=(0.6, 0.6))
    cams = Cameras(w, seed=1, config=PerceptionConfig(level="perfect"))
    p = cams.percepts(A)
    assert len(p.balls) == 1
    sf, tr = w.sensor_frame(A), w.robot_truth(A)
    gp = Projector().project(p, sf.joint_position, sf.head_angles, tr.torso_rpy[0], tr.torso_rpy[1])
    ball = w.ball_truth().position
    x, y, th = tr.pose_field
    rel = (math.cos(th) * (ball[0] - x) + math.sin(th) * (ball[1] - y),
           -math.sin(th) * (ball[0] - x) + math.cos(th) * (ball[1] - y))
    assert math.dist(gp.balls[0].ball_rel, rel) < 0.03


def test_ball_outside_the_field_of_view_is_not_reported_until_the_head_turns():
    w = _world(ball=(-1.0, 1.2), b_pose=(2.0, 2.0, 0.0))   # 1.2 m to A's left, 90 deg off axis
    cams = Cameras(w, seed=1, config=_no_fp(PerceptionConfig(level="perfect")))
    assert cams.percepts(A).balls == []
    target = list(STAND)
    target[JOINT_INDEX["HeadYaw"]] = 1.3
    target[JOINT_INDEX["HeadPitch"]] = 0.3
    for _ in range(100):
        w.step({A: ActuatorFrame(tick=w.tick, joint_target=target, joint_stiffness=[1.0] * 25)})
    assert len(cams.percepts(A).balls) == 1


def test_ball_behind_the_robot_is_not_reported():
    w = _world(ball=(-2.5, 0.0), b_pose=(2.0, 2.0, 0.0))
    cams = Cameras(w, seed=1, config=_no_fp(PerceptionConfig()))
    assert all(cams.percepts(A).balls == [] for _ in range(30))


def test_simulated_noise_grows_with_distance_and_is_deterministic():
    errs = {}
    for bx in (-0.3, 2.0):
        w = _world(ball=(bx, 0.3), b_pose=(2.5, -2.5, 0.0))
        perfect = Cameras(w, 1, PerceptionConfig(level="perfect")).percepts(A).balls[0]
        cams = Cameras(w, 1, _no_fp(PerceptionConfig()))
        frames = [cams.percepts(A).balls for _ in range(200)]
        seen = [b[0] for b in frames if b]
        errs[bx] = np.std([b.pitch - perfect.pitch for b in seen])
        again = Cameras(w, 1, _no_fp(PerceptionConfig()))
        assert [again.percepts(A).balls for _ in range(200)] == frames   # same seed, same percepts
    assert 0.0 < errs[-0.3] < errs[2.0]


def test_detection_probability_falls_with_distance():
    rates = []
    for bx in (-0.2, 3.5):
        w = _world(ball=(bx, 0.2), b_pose=(2.5, -2.5, 0.0))
        cams = Cameras(w, 2, _no_fp(PerceptionConfig()))
        rates.append(np.mean([len(cams.percepts(A).balls) > 0 for _ in range(300)]))
    assert rates[0] > 0.9 and rates[1] < rates[0] - 0.15


def test_config_errors_name_the_field():
    with pytest.raises(PerceptionConfigError, match="level"):
        PerceptionConfig(level="fast")
    with pytest.raises(PerceptionConfigError, match="ball.p_near"):
        PerceptionConfig(ball=DetectionNoise(6.0, 2.0, 1.5, 0.4, 0.004, 0.001, 0.0))
    with pytest.raises(SensorNoiseConfigError, match="LFsrXX"):
        SensorNoiseConfig(faulty_fsrs={"0/1": {"LFsrXX": "dead"}})


def test_sensor_noise_bias_faults_and_perfect_level():
    w = _world(ball=(2.0, 2.0))
    truth = w.sensor_frame(A)
    perfect = SensorNoise(A, 5, SensorNoiseConfig(level="perfect"))
    assert perfect.apply(truth) == truth
    noise = SensorNoise(A, 5, SensorNoiseConfig(faulty_fsrs={"0/1": {"LFsrFL": "dead", "RFsrRR": "stuck"}}))
    gyros, rr = [], []
    for _ in range(300):
        w.step()
        f = noise.apply(w.sensor_frame(A))
        gyros.append(np.array(f.gyro) - np.array(w.sensor_frame(A).gyro))
        assert f.fsr_left[0] == 0.0
        rr.append(f.fsr_right[3])
    assert len(set(rr)) == 1
    assert np.allclose(np.mean(gyros, axis=0), noise.gyro_bias, atol=0.005)
    other = SensorNoise(RobotId(0, 2), 5, SensorNoiseConfig())
    assert not np.allclose(other.gyro_bias, noise.gyro_bias)


def test_robot_senses_adds_percepts_on_camera_frames_only():
    w = _world(ball=(1.0, 0.5))
    senses = RobotSenses(w, seed=4)
    for _ in range(6):
        f = senses(A)
        assert (f.percepts is not None) == (w.tick % 3 == camera_phase(A.team, A.number)) == f.camera_pose_valid
        w.step()


def test_faulty_fsrs_from_the_world_are_found_by_the_body_state():
    from robots.sensing.body_state import BodyStateEstimator
    w = _world(ball=(2.0, 2.0))
    faults = {"LFsrFL": "dead", "RFsrRR": "stuck", "LFsrRR": "noisy"}
    noise = SensorNoise(A, 6, SensorNoiseConfig(faulty_fsrs={"0/1": faults}))
    body = BodyStateEstimator()
    for _ in range(350):
        bs = body.step(noise.apply(w.sensor_frame(A)), 0.01)
        w.step()
    assert set(bs.faulty_fsrs) == set(faults)
    assert bs.support_foot == "both" and not bs.fallen


def _facing_corner(seed=3):
    """A at 1.27 m from the field corner L (-4.5, 3.0), facing it; B far away."""
    corner = (-4.5, 3.0)
    pose = (-3.6, 2.1, math.atan2(corner[1] - 2.1, corner[0] + 3.6))
    cfg = WorldConfig(teams=(TeamSpec(1, "blue", [PlayerSpec(1, pose)]),
                             TeamSpec(2, "red", [PlayerSpec(1, (3.0, -2.0, 0.0))])),
                      seed=seed, ball_start=(2.0, -2.0))
    w = World(cfg)
    w.settle(0.2)
    return w, corner


def _corner_orientation_errors(w, corner, cams, frames):
    """Per frame: the error (rad) of the projected direction of the L percept at `corner`,
    against the bisector of its arms (field frame: (1, -1)/sqrt 2, into the field), in
    A's frame; None when no such L or its direction is unknown."""
    tr = w.robot_truth(A)
    x, y, th = tr.pose_field
    corner_rel = (math.cos(th) * (corner[0] - x) + math.sin(th) * (corner[1] - y),
                  -math.sin(th) * (corner[0] - x) + math.cos(th) * (corner[1] - y))
    bisector_rel = math.atan2(-1.0, 1.0) - th
    sf = w.sensor_frame(A)
    out = []
    for _ in range(frames):
        gp = Projector().project(cams.percepts(A), sf.joint_position, sf.head_angles,
                                 tr.torso_rpy[0], tr.torso_rpy[1])
        near = [obs for obs in gp.lines if obs.kind == "L" and math.dist(obs.point_rel, corner_rel) < 0.4
                and math.isfinite(obs.orientation)]   # (seen by both cameras, the top one without)
        out.append(abs(math.remainder(near[0].orientation - bisector_rel, 2 * math.pi)) if near else None)
    return out


def test_a_corner_in_view_reports_the_bisector_of_its_arms():
    w, corner = _facing_corner()
    perfect = _corner_orientation_errors(w, corner, Cameras(w, 1, PerceptionConfig(level="perfect")), 1)
    assert perfect[0] is not None and perfect[0] < math.radians(10)
    noisy = _corner_orientation_errors(w, corner, Cameras(w, 1, _no_fp(PerceptionConfig())), 100)
    seen = [e for e in noisy if e is not None]
    assert len(seen) > 50                       # p_near 0.85 at 1.3 m
    assert np.mean(seen) < math.radians(25)


def test_a_corner_whose_second_point_is_out_of_view_has_no_direction():
    w, corner = _facing_corner()
    target = list(STAND)
    target[JOINT_INDEX["HeadYaw"]] = 0.45         # the corner near the right image edge ...
    target[JOINT_INDEX["HeadPitch"]] = 0.05
    cams = Cameras(w, 1, _no_fp(PerceptionConfig(level="perfect")))
    kinds = set()
    for k in range(80):                           # ... sweeping it across the image edge
        target[JOINT_INDEX["HeadYaw"]] = 0.45 - 0.004 * k
        w.step({A: ActuatorFrame(tick=w.tick, joint_target=target, joint_stiffness=[1.0] * 25)})
        for line in cams.percepts(A).lines:
            assert all(math.isfinite(v) for v in (line.yaw, line.pitch, line.yaw2, line.pitch2))
            if line.kind == "L":
                kinds.add("degenerate" if (line.yaw2, line.pitch2) == (line.yaw, line.pitch) else "oriented")
    assert kinds == {"degenerate", "oriented"}


def test_line_intersection_directions_of_the_pitch():
    from field.presets import preset
    from match.world.camera_geometry import feature_directions
    from robots.sensing.field_features import field_features
    for name in ("current", "spl2012"):
        dims = preset(name).field
        f, dirs = field_features(dims), feature_directions(dims)
        for kind in ("L", "T", "X"):
            assert dirs[kind].shape == f.points[kind].shape
            assert np.allclose(np.hypot(dirs[kind][:, 0], dirs[kind][:, 1]), 1.0)
        # L and T point into the field (a second point 0.25 m along lies inside it) ...
        for kind in ("L", "T"):
            inner = f.points[kind] + 0.25 * dirs[kind]
            assert np.all(np.abs(inner[:, 0]) < dims.half_length) and np.all(np.abs(inner[:, 1]) < dims.half_width)
        # ... a field corner's L along the diagonal, the halfway line's T along it, the X's along it
        k = int(np.argmin(np.hypot(*(f.points["L"] - [dims.half_length, dims.half_width]).T)))
        assert np.allclose(dirs["L"][k], [-math.sqrt(0.5), -math.sqrt(0.5)])
        for p, d in zip(f.points["T"], dirs["T"]):
            if abs(p[0]) < 1e-9:
                assert np.allclose(d, [0.0, -math.copysign(1.0, p[1])])
        assert np.allclose(np.abs(dirs["X"]), [0.0, 1.0])
        # the localisation's map agrees (an X modulo pi)
        for kind, period in (("L", 2 * math.pi), ("T", 2 * math.pi), ("X", math.pi)):
            if kind in getattr(f, "point_angles", {}):
                mine = np.arctan2(dirs[kind][:, 1], dirs[kind][:, 0])
                diff = np.remainder(mine - f.point_angles[kind] + period / 2, period) - period / 2
                assert np.allclose(diff, 0.0, atol=1e-9)


def test_culled_ray_casts_give_what_casting_every_ray_gives():
    """Occlusion casts only the rays an occluder may block; casting all of them through
    mj_ray in the world model itself gives the same answers, for crowded robots that hide
    lines, posts, the ball and each other, heads turning, one robot's arms forward (its
    own arms in its view)."""
    import mujoco
    from match.world.occlusion import Occlusion
    w = crowded_world()
    cams = Cameras(w, 1, PerceptionConfig(level="perfect"))
    occ = cams.occlusion
    m, d = w.model, w.data
    groups = np.array([1, 0, 0, 1, 0, 0], dtype=np.uint8)
    checked = {"rays": 0, "hidden": 0}
    clear = occ.clear

    def checked_clear(cam_pos, cam_to_frame, cam_robot, cam, targets, own_sphere, own_geom, own_robot):
        ok = clear(cam_pos, cam_to_frame, cam_robot, cam, targets, own_sphere, own_geom, own_robot)
        for i in range(len(targets)):
            origin = cam_pos[cam[i]]
            dist = float(np.linalg.norm(targets[i] - origin))
            geom = np.zeros(1, dtype=np.int32)
            hit = mujoco.mj_ray(m, d, origin, (targets[i] - origin) / dist, groups, 1,
                                occ.head_body[cam_robot[cam[i]]], geom)
            g = int(geom[0])
            seen = (g < 0 or hit >= dist - occ.params.tolerance or g == occ.carpet_geom
                    or g == own_geom[i] or (own_robot[i] >= 0 and occ.geom_robot[g] == own_robot[i]))
            assert ok[i] == seen
            checked["hidden"] += not seen
        checked["rays"] += len(targets)
        return ok

    occ.clear = checked_clear
    for k in range(24):
        turn_heads(w, k)
        for rid in w.robot_ids:
            cams.percepts(rid)
    assert checked["rays"] > 2000 and checked["hidden"] > 100


def test_a_robot_facing_a_goal_reports_its_posts_with_sides_and_the_lines_in_front():
    cfg = WorldConfig(teams=(TeamSpec(1, "blue", [PlayerSpec(1, (1.6, 0.0, 0.0))]),
                             TeamSpec(2, "red", [PlayerSpec(1, (-3.0, 2.0, 0.0))])),
                      seed=3, ball_start=(-2.0, -2.0))
    w = World(cfg)
    w.settle(0.2)
    p = Cameras(w, 1, PerceptionConfig(level="perfect")).percepts(A)
    top = sorted((q for q in p.posts if q.camera == 0), key=lambda q: -q.yaw)
    assert [q.side for q in top] == [0, 1] and top[0].yaw > 0 > top[1].yaw   # left post first
    kinds = {line.kind for line in p.lines}
    assert {"segment", "L", "T", "penalty_mark"} <= kinds
    assert p.balls == [] and p.robots == []        # both behind A


def _lay_down(w: World, rid: RobotId, xy: tuple[float, float]) -> None:
    """Puts `rid` on its back at `xy` (torso 0.1 m up, its z axis along the carpet)."""
    import mujoco
    m, d = w.model, w.data
    q = m.jnt_qposadr[m.joint(rid.prefix + "root").id]
    d.qpos[q:q + 3] = (xy[0], xy[1], 0.1)
    d.qpos[q + 3:q + 7] = (math.cos(-math.pi / 4), 0.0, math.sin(-math.pi / 4), 0.0)
    mujoco.mj_forward(m, d)


def test_a_robot_lying_within_the_team_range_is_reported_fallen():
    w = _world(ball=(3.0, 2.0), b_pose=(-0.2, 0.0, math.pi))          # B 0.8 m in front of A
    for level in ("perfect", "simulated"):
        seen = Cameras(w, seed=1, config=_no_fp(PerceptionConfig(level=level))).percepts(A).robots
        assert seen and not any(r.fallen for r in seen), level      # standing
    _lay_down(w, B, (-0.3, 0.0))
    seen = Cameras(w, seed=1, config=_no_fp(PerceptionConfig(level="perfect"))).percepts(A).robots
    assert len(seen) == 1 and seen[0].fallen is True
    cams = Cameras(w, seed=1, config=_no_fp(PerceptionConfig(level="simulated")))
    frames = [cams.percepts(A).robots for _ in range(20)]
    assert any(frames) and all(r.fallen for f in frames for r in f)
    _lay_down(w, B, (2.0, 0.0))                                       # 3 m away: beyond the team range
    cams = Cameras(w, seed=1, config=_no_fp(PerceptionConfig(level="simulated")))
    frames = [cams.percepts(A).robots for _ in range(20)]
    assert any(frames) and not any(r.fallen for f in frames for r in f)
