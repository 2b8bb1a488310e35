"""The Nao on a plane floor: it stands with full stiffness, collapses without, and its
coupled hip, FSRs and IMU behave as on the robot."""
from __future__ import annotations

import math

import numpy as np
import pytest

from field.units import GRAVITY
from robots.nao.joints import JOINT_NAMES
from robots.nao.poses import STAND, TORSO_HEIGHT_STAND


FSRS = ["LFsrFL", "LFsrFR", "LFsrRL", "LFsrRR", "RFsrFL", "RFsrFR", "RFsrRL", "RFsrRR"]


def test_stand_with_full_stiffness_stays_upright_for_10_s(plane_world):
    w = plane_world(STAND, TORSO_HEIGHT_STAND)
    start_xy = w.data.xpos[w.torso][:2].copy()
    heights, tilts = [], []
    for _ in w.step(10.0):
        heights.append(w.torso_height())
        tilts.append(w.torso_tilt())
    assert min(heights) > 0.25
    assert math.degrees(max(tilts)) < 15.0
    # it does more than not fall: it stands still where it was put, joints on target
    assert math.degrees(max(tilts[-500:])) < 2.0
    assert np.linalg.norm(w.data.xpos[w.torso][:2] - start_xy) < 0.01
    assert abs(w.q("LKneePitch") - STAND[JOINT_NAMES.index("LKneePitch")]) < 0.05


def test_stiffness_zero_collapses(plane_world):
    w = plane_world(STAND, TORSO_HEIGHT_STAND)
    w.command(STAND, stiffness=0.0)
    for _ in w.step(2.0):
        pass
    assert w.torso_height() < TORSO_HEIGHT_STAND - 0.12


def test_hip_yaw_pitch_coupling_holds_while_the_motor_moves(plane_world):
    w = plane_world(STAND, TORSO_HEIGHT_STAND)
    target = list(STAND)
    i = JOINT_NAMES.index("LHipYawPitch")
    worst = 0.0
    for k, _ in enumerate(w.step(1.5)):
        target[i] = -0.3 * min(1.0, k * 0.002 / 1.0)   # ramp to -0.3 rad in 1 s, loaded legs
        w.command(target)
        worst = max(worst, abs(w.q("LHipYawPitch") - w.q("RHipYawPitch")))
    assert w.q("LHipYawPitch") == pytest.approx(-0.3, abs=0.05)
    assert worst < 0.01


def test_fsrs_and_imu_read_the_standing_robot(plane_world):
    w = plane_world(STAND, TORSO_HEIGHT_STAND)
    for _ in w.step(1.0):
        pass
    fsr = np.array([w.sensor(n)[0] for n in FSRS])
    total_mass = float(w.model.body_mass.sum())
    assert np.all(fsr > 0.5)                                   # all eight pressed
    assert fsr.sum() == pytest.approx(total_mass * GRAVITY, rel=0.03)  # they carry the robot
    assert fsr[:4].sum() == pytest.approx(fsr[4:].sum(), rel=0.05)  # symmetric stance
    acc = w.sensor("accelerometer")
    np.testing.assert_allclose(acc, [0, 0, GRAVITY], atol=0.15)      # specific force: +g up at rest
    np.testing.assert_allclose(w.sensor("gyro"), [0, 0, 0], atol=0.01)
    quat = w.sensor("torso_quat")
    assert abs(quat[0]) > math.cos(math.radians(2) / 2)


def test_lifted_foot_unloads_its_fsrs(plane_world):
    w = plane_world(STAND, TORSO_HEIGHT_STAND)
    for _ in w.step(0.5):
        pass
    # the world lifts the robot off the ground (a referee's hands): every FSR reads 0
    w.data.qpos[w.model.joint("t0p1/root").qposadr[0] + 2] += 0.2
    w.data.qvel[:] = 0
    for _ in w.step(0.01):
        pass
    assert all(w.sensor(n)[0] == 0.0 for n in FSRS)
