"""The world's per-tick fast paths give exactly what the plain per-robot / vector forms give."""
import math

import numpy as np

from match.world.config import standard_config
from match.world.ids import RobotId
from match.world.sensor_noise import SensorNoise, SensorNoiseConfig
from match.world.world import World
from robots.interface import ActuatorFrame
from robots.nao.joints import NUM_JOINTS
from robots.nao.poses import STAND


def _stepped_world() -> World:
    world = World(standard_config((2, 2)))
    a, b = world.robot_ids[0], world.robot_ids[3]
    bent = list(STAND)
    bent[2] += 0.4                                  # a shoulder swings: the robots move
    stiffness = [0.8] * NUM_JOINTS
    stiffness[5] = -0.0                             # a -0.0 command reads back as 0.0
    world.step({a: ActuatorFrame(0, bent, stiffness), b: ActuatorFrame(0, bent, [1.0] * NUM_JOINTS)})
    world.settle(0.1)
    world.set_limp(b, True)
    world.step()
    return world


def test_robot_truths_are_each_robots_truth():
    world = _stepped_world()
    truths = world.robot_truths()
    assert list(truths) == world.robot_ids
    for rid, truth in truths.items():
        assert truth == world.robot_truth(rid)


def test_sensor_frame_reads_the_state_as_it_is():
    world = _stepped_world()
    d = world.data
    a, b = world.robot_ids[0], world.robot_ids[3]
    frame = world.sensor_frame(a)
    i = world.robot_ids.index(a)
    assert frame.joint_position == d.qpos[world._qadr[i]].tolist()
    assert frame.head_angles == (frame.joint_position[0], frame.joint_position[1])
    assert frame.gyro == tuple(d.sensordata[world._gyro[i]].tolist())
    assert frame.fsr_left + frame.fsr_right == tuple(d.sensordata[world._fsr[i]].tolist())
    assert frame.joint_stiffness[5] == 0.0 and math.copysign(1.0, frame.joint_stiffness[5]) == 1.0
    assert frame.joint_stiffness[0] == 0.8
    assert world.sensor_frame(b).joint_stiffness == [0.0] * NUM_JOINTS     # limp


def _vector_noise(noise: SensorNoise, frames) -> list[tuple]:
    """The noise of SensorNoise written as numpy vector sums (the form it replaced)."""
    c, rng = noise.config, noise.rng
    bias0, target = np.array(noise._bias0), np.array(noise._drift_target)
    drift, walk, acc_bias = np.zeros(3), np.zeros(3), np.array(noise.accel_bias)
    last, out = None, []
    for f in frames:
        dt = 0.0 if last is None else max(0.0, f.sim_time - last)
        last = f.sim_time
        z = rng.standard_normal(17 + len(f.joint_position))
        if dt > 0.0:
            drift += (1.0 - math.exp(-dt / c.gyro_drift_time)) * (target - drift)
            walk += (c.gyro_random_walk * math.sqrt(dt)) * z[14:17]
        gyro = np.asarray(f.gyro) + (bias0 + drift + walk) + c.gyro_std * z[0:3]
        acc = np.asarray(f.accelerometer) + acc_bias + c.accel_std * z[3:6]
        fsr = np.asarray(f.fsr_left + f.fsr_right, dtype=float) + c.fsr_std * z[6:14]
        q = np.asarray(f.joint_position) + c.encoder_std * z[17:]
        out.append((tuple(gyro.tolist()), tuple(acc.tolist()), tuple(fsr.tolist()), q.tolist()))
    return out


def test_sensor_noise_is_the_vector_form_exactly():
    world = World(standard_config((1, 1)))
    rid = RobotId(0, 1)
    frames = []
    for _ in range(20):
        world.step()
        frames.append(world.sensor_frame(rid))
    scalar = SensorNoise(rid, 3, SensorNoiseConfig())
    got = [scalar.apply(f) for f in frames]
    want = _vector_noise(SensorNoise(rid, 3, SensorNoiseConfig()), frames)
    for g, (gyro, acc, fsr, q) in zip(got, want):
        assert g.gyro == gyro and g.accelerometer == acc
        assert g.fsr_left + g.fsr_right == fsr and g.joint_position == q


def test_sensor_frames_follow_the_referees_hands_at_once():
    world = World(standard_config((1, 1)))
    rid = world.robot_ids[0]
    before = world.sensor_frame(rid)
    world.set_limp(rid, True)
    assert world.sensor_frame(rid).joint_stiffness == [0.0] * NUM_JOINTS
    folded = [0.1] * NUM_JOINTS
    world.place_robot(rid, (-2.0, 1.0, 0.0), joint_positions=folded)
    after = world.sensor_frame(rid)
    assert after.joint_position == folded and after.joint_position != before.joint_position
    after.joint_position[0] = 9.0                  # a reader's copy: the next frame is not changed
    assert world.sensor_frame(rid).joint_position == folded
