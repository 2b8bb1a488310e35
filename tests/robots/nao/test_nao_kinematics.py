"""Forward kinematics against the published offsets, and the MuJoCo model against the FK."""
from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from robots.nao import kinematics as kin
from robots.nao.joints import JOINT_INDEX, JOINT_NAMES, JOINTS, NUM_JOINTS
from robots.nao.model import nao_spec

MM = 1e-3
ZERO = np.zeros(NUM_JOINTS)

# Published zero-pose positions in the torso frame, worked out by hand from the offset
# table of docs/reference.md (mm), independent of the constants in robots.nao.kinematics.
PUBLISHED_ZERO_POSE_MM = {
    "Neck": (0, 0, 126.5),
    "Head": (0, 0, 126.5),
    "LShoulder": (0, 98, 100),
    "LElbow": (105, 98 + 15, 100),
    "LWrist": (105 + 55.95, 113, 100),
    "RShoulder": (0, -98, 100),
    "RElbow": (105, -113, 100),
    "RWrist": (160.95, -113, 100),
    "LPelvis": (0, 50, -85),
    "LThigh": (0, 50, -85),
    "LTibia": (0, 50, -185),
    "LAnklePitch": (0, 50, -287.9),
    "LFoot": (0, 50, -287.9),
    "RPelvis": (0, -50, -85),
    "RTibia": (0, -50, -185),
    "RFoot": (0, -50, -287.9),
}


def test_fk_zero_pose_reproduces_published_link_offsets():
    links = kin.link_transforms(ZERO)
    for name, pos_mm in PUBLISHED_ZERO_POSE_MM.items():
        np.testing.assert_allclose(links[name][:3, 3], np.array(pos_mm) * MM, atol=1 * MM, err_msg=name)
        np.testing.assert_allclose(links[name][:3, :3], np.eye(3), atol=1e-12, err_msg=name)


def test_fk_zero_pose_soles_hands_cameras():
    np.testing.assert_allclose(kin.torso_to_sole(ZERO, "left")[:3, 3], np.array([0, 50, -333.09]) * MM, atol=1 * MM)
    np.testing.assert_allclose(kin.torso_to_sole(ZERO, "right")[:3, 3], np.array([0, -50, -333.09]) * MM, atol=1 * MM)
    np.testing.assert_allclose(kin.torso_to_hand(ZERO, "left")[:3, 3],
                               np.array([160.95 + 57.75, 113, 100 - 12.31]) * MM, atol=1 * MM)
    top = kin.torso_to_camera(ZERO, "top")
    bottom = kin.torso_to_camera(ZERO, "bottom")
    np.testing.assert_allclose(top[:3, 3], np.array([58.71, 0, 126.5 + 63.64]) * MM, atol=1 * MM)
    np.testing.assert_allclose(bottom[:3, 3], np.array([50.71, 0, 126.5 + 17.74]) * MM, atol=1 * MM)
    # optical axis (x) pitched down by the published angles
    assert math.degrees(math.atan2(-top[2, 0], top[0, 0])) == pytest.approx(1.2, abs=1e-6)
    assert math.degrees(math.atan2(-bottom[2, 0], bottom[0, 0])) == pytest.approx(39.7, abs=1e-6)
    assert kin.TORSO_HEIGHT_ZERO_POSE == pytest.approx(0.33309, abs=1e-9)


def test_named_constants_are_the_published_millimetres():
    assert (kin.NECK_OFFSET_Z, kin.SHOULDER_OFFSET_Y, kin.SHOULDER_OFFSET_Z) == (0.1265, 0.098, 0.100)
    assert (kin.HIP_OFFSET_Y, kin.HIP_OFFSET_Z, kin.THIGH_LENGTH, kin.TIBIA_LENGTH) == (0.050, 0.085, 0.100, 0.1029)
    assert kin.FOOT_HEIGHT == 0.04519
    assert np.degrees(kin.CAMERA_FOV) == pytest.approx((56.3, 43.7))


def _q(**angles):
    q = np.zeros(NUM_JOINTS)
    for n, v in angles.items():
        q[JOINT_INDEX[n]] = v
    return q


def test_signs_follow_the_nao_conventions():
    # HeadYaw positive looks left, HeadPitch positive looks down
    top = kin.torso_to_camera(_q(HeadYaw=0.5), "top")
    assert top[1, 0] > 0.4
    top = kin.torso_to_camera(_q(HeadPitch=0.4), "top")
    assert top[2, 0] < -0.4
    # left hip roll positive moves the left foot outwards (+y), right hip roll negative the right one
    assert kin.torso_to_sole(_q(LHipRoll=0.3), "left")[1, 3] > 0.05 + 0.05
    assert kin.torso_to_sole(_q(RHipRoll=-0.3), "right")[1, 3] < -0.05 - 0.05
    # knee positive bends backwards: the ankle goes behind the knee
    assert kin.link_transforms(_q(LKneePitch=0.5))["LFoot"][0, 3] < -0.04
    # hip pitch negative lifts the leg forwards
    assert kin.torso_to_sole(_q(LHipPitch=-0.5), "left")[0, 3] > 0.1
    # shoulder pitch positive lowers the arm; left shoulder roll positive moves it outwards
    assert kin.torso_to_hand(_q(LShoulderPitch=1.5), "left")[2, 3] < 0.0
    assert kin.torso_to_hand(_q(LShoulderRoll=1.0), "left")[1, 3] > 0.2
    assert kin.torso_to_hand(_q(RShoulderRoll=-1.0), "right")[1, 3] < -0.2
    # HipYawPitch: both legs turn together, mirrored
    q = _q(LHipYawPitch=-0.6)
    left, right = kin.torso_to_sole(q, "left"), kin.torso_to_sole(q, "right")
    assert left[0, 3] == pytest.approx(right[0, 3], abs=1e-12)
    assert left[1, 3] == pytest.approx(-right[1, 3], abs=1e-12)


def test_leg_chain_equals_whole_body_fk():
    rng = np.random.default_rng(3)
    legs = ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")
    for _ in range(20):
        q = np.array([rng.uniform(j.lower, j.upper) for j in JOINTS])
        for side, prefix in (("left", "L"), ("right", "R")):
            angles = [q[JOINT_INDEX[prefix + n]] if prefix + n in JOINT_INDEX else q[JOINT_INDEX["LHipYawPitch"]]
                      for n in legs]
            np.testing.assert_allclose(kin.leg_to_sole(side, *angles), kin.torso_to_sole(q, side), atol=1e-12)


def test_fk_rejects_a_wrong_vector():
    with pytest.raises(ValueError, match="q: shape"):
        kin.link_transforms(np.zeros(24))
    with pytest.raises(ValueError, match="camera"):
        kin.torso_to_camera(ZERO, "left")


def _mujoco_torso_frame(model, data, kind, name):
    """Pose of a body or site relative to the torso body, 4x4."""
    tid = model.body("torso").id
    t_torso = np.eye(4)
    t_torso[:3, :3] = data.xmat[tid].reshape(3, 3)
    t_torso[:3, 3] = data.xpos[tid]
    t = np.eye(4)
    if kind == "body":
        i = model.body(name).id
        t[:3, :3], t[:3, 3] = data.xmat[i].reshape(3, 3), data.xpos[i]
    else:
        i = model.site(name).id
        t[:3, :3], t[:3, 3] = data.site_xmat[i].reshape(3, 3), data.site_xpos[i]
    return np.linalg.inv(t_torso) @ t


def _mujoco_at(q):
    model = nao_spec().compile()
    data = mujoco.MjData(model)
    for n, v in zip(JOINT_NAMES, q):
        data.qpos[model.joint(n).qposadr[0]] = v
    data.qpos[model.joint("RHipYawPitch").qposadr[0]] = q[JOINT_INDEX["LHipYawPitch"]]
    mujoco.mj_forward(model, data)   # kinematics and camera poses
    return model, data


@pytest.mark.parametrize("seed", [None, 11, 12])
def test_mujoco_model_agrees_with_fk(seed):
    """Bodies, cameras, soles and the IMU within 1 mm (and orientation), at the zero pose and
    at random poses (which also checks every axis and sign of the model)."""
    if seed is None:
        q = ZERO.copy()
    else:
        rng = np.random.default_rng(seed)
        q = np.array([rng.uniform(j.lower, j.upper) for j in JOINTS])
    model, data = _mujoco_at(q)
    links = kin.link_transforms(q)
    for name, t in links.items():
        got = _mujoco_torso_frame(model, data, "body", name)
        np.testing.assert_allclose(got[:3, 3], t[:3, 3], atol=1 * MM, err_msg=name)
        np.testing.assert_allclose(got[:3, :3], t[:3, :3], atol=1e-6, err_msg=name)
    sites = {
        "CameraTop": kin.torso_to_camera(q, "top"), "CameraBottom": kin.torso_to_camera(q, "bottom"),
        "LSole": kin.torso_to_sole(q, "left"), "RSole": kin.torso_to_sole(q, "right"),
    }
    for name, t in sites.items():
        got = _mujoco_torso_frame(model, data, "site", name)
        np.testing.assert_allclose(got[:3, 3], t[:3, 3], atol=1 * MM, err_msg=name)
        np.testing.assert_allclose(got[:3, :3], t[:3, :3], atol=1e-6, err_msg=name)
    imu = _mujoco_torso_frame(model, data, "site", "imu")
    np.testing.assert_allclose(imu[:3, 3], np.array([-8, 6.06, 27]) * MM, atol=1 * MM)
    np.testing.assert_allclose(imu[:3, :3], np.eye(3), atol=1e-9)
    for name, (x, y) in kin.FSR_POSITIONS.items():
        foot = links["LFoot" if name[0] == "L" else "RFoot"]
        want = foot @ np.array([x, y, kin.FSR_Z, 1.0])
        got = _mujoco_torso_frame(model, data, "site", name)
        np.testing.assert_allclose(got[:3, 3], want[:3], atol=1 * MM, err_msg=name)


def test_mujoco_cameras_look_along_the_site_x_axis():
    model, data = _mujoco_at(_q(HeadYaw=0.3, HeadPitch=0.2))
    for name in ("CameraTop", "CameraBottom"):
        site_x = data.site_xmat[model.site(name).id].reshape(3, 3)[:, 0]
        cam = data.cam_xmat[model.camera(name).id].reshape(3, 3)
        np.testing.assert_allclose(-cam[:, 2], site_x, atol=1e-9)          # camera looks along -z
        np.testing.assert_allclose(data.cam_xpos[model.camera(name).id], data.site_xpos[model.site(name).id])
        assert model.cam_fovy[model.camera(name).id] == pytest.approx(43.7)  # degrees in MuJoCo
