"""The MuJoCo Nao: it loads, and its joints, actuators, masses, sensors and sites are the
published ones."""
from __future__ import annotations

import itertools

import mujoco
import numpy as np
import pytest

from robots.nao import kinematics as kin
from robots.nao.joints import JOINT_NAMES, JOINTS, R_HIP_YAW_PITCH
from robots.nao.model import (ACTUATOR_FULL_FORCE, ACTUATOR_GAINS, COLLISION_GROUP, PUBLISHED_TOTAL_MASS,
                              TORSO_HEIGHT_ZERO_POSE, VISUAL_GROUP, NaoModelError, nao_spec)
from robots.nao.poses import STAND, ZERO

# The official table (docs/reference.md), written out here so the test does not trust joints.py alone.
PUBLISHED_LIMITS = {
    "HeadYaw": (-2.08567, 2.08567), "HeadPitch": (-0.67195, 0.51487),
    "LShoulderPitch": (-2.08567, 2.08567), "LShoulderRoll": (-0.31416, 1.32645),
    "LElbowYaw": (-2.08567, 2.08567), "LElbowRoll": (-1.54462, -0.03491), "LWristYaw": (-1.82387, 1.82387),
    "LHipYawPitch": (-1.14529, 0.74072), "LHipRoll": (-0.37944, 0.79046), "LHipPitch": (-1.53589, 0.48398),
    "LKneePitch": (-0.09233, 2.11255), "LAnklePitch": (-1.18944, 0.92258), "LAnkleRoll": (-0.39776, 0.76899),
    "RHipRoll": (-0.79046, 0.37944), "RHipPitch": (-1.53589, 0.48398), "RKneePitch": (-0.09233, 2.11255),
    "RAnklePitch": (-1.1863, 0.93201), "RAnkleRoll": (-0.76899, 0.39776),
    "RShoulderPitch": (-2.08567, 2.08567), "RShoulderRoll": (-1.32645, 0.31416),
    "RElbowYaw": (-2.08567, 2.08567), "RElbowRoll": (0.03491, 1.54462), "RWristYaw": (-1.82387, 1.82387),
    "LHand": (0.0, 1.0), "RHand": (0.0, 1.0),
}
S = 0.7071067811865476
PUBLISHED_AXES = {
    "HeadYaw": (0, 0, 1), "HeadPitch": (0, 1, 0),
    **{f"{s}{j}": a for s in "LR" for j, a in (
        ("ShoulderPitch", (0, 1, 0)), ("ShoulderRoll", (0, 0, 1)), ("ElbowYaw", (1, 0, 0)),
        ("ElbowRoll", (0, 0, 1)), ("WristYaw", (1, 0, 0)), ("HipRoll", (1, 0, 0)), ("HipPitch", (0, 1, 0)),
        ("KneePitch", (0, 1, 0)), ("AnklePitch", (0, 1, 0)), ("AnkleRoll", (1, 0, 0)))},
    "LHipYawPitch": (0, S, -S), "RHipYawPitch": (0, S, S),
}
OFFICIAL_ORDER = (
    "HeadYaw", "HeadPitch", "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw",
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll", "RHipRoll",
    "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll", "RShoulderPitch", "RShoulderRoll",
    "RElbowYaw", "RElbowRoll", "RWristYaw", "LHand", "RHand")


@pytest.fixture(scope="module")
def model():
    return nao_spec().compile()


def test_spec_compiles_standalone_with_a_free_torso(model):
    assert model.body(1).name == "torso"
    free = [j for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    assert len(free) == 1 and model.jnt_bodyid[free[0]] == model.body("torso").id
    assert model.njnt == 1 + 26 and model.nu == 25
    assert model.opt.timestep == 0.002 and model.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST


def test_joint_names_order_axes_limits_equal_the_table(model):
    assert JOINT_NAMES == OFFICIAL_ORDER
    assert [model.actuator(i).name for i in range(model.nu)] == list(OFFICIAL_ORDER)
    for i, name in enumerate(OFFICIAL_ORDER):
        j = model.joint(name)
        assert model.actuator_trnid[i, 0] == j.id, name
        assert j.type[0] == mujoco.mjtJoint.mjJNT_HINGE
        assert model.jnt_limited[j.id]
        np.testing.assert_allclose(model.jnt_range[j.id], PUBLISHED_LIMITS[name], atol=1e-9, err_msg=name)
        np.testing.assert_allclose(model.actuator_ctrlrange[i], PUBLISHED_LIMITS[name], atol=1e-9, err_msg=name)
        if name in PUBLISHED_AXES:
            np.testing.assert_allclose(model.jnt_axis[j.id], PUBLISHED_AXES[name], atol=1e-6, err_msg=name)
            np.testing.assert_allclose(JOINTS[i].axis, PUBLISHED_AXES[name], atol=1e-6, err_msg=name)
    r = model.joint("RHipYawPitch")
    np.testing.assert_allclose(model.jnt_axis[r.id], PUBLISHED_AXES["RHipYawPitch"], atol=1e-6)
    np.testing.assert_allclose(model.jnt_range[r.id], (R_HIP_YAW_PITCH.lower, R_HIP_YAW_PITCH.upper))
    assert "RHipYawPitch" not in [model.actuator(i).name for i in range(model.nu)]


def test_hip_yaw_pitch_coupling_is_one_joint_equality(model):
    assert model.neq == 1
    assert model.eq_type[0] == mujoco.mjtEq.mjEQ_JOINT
    assert (model.eq_obj1id[0], model.eq_obj2id[0]) == (model.joint("RHipYawPitch").id, model.joint("LHipYawPitch").id)
    np.testing.assert_allclose(model.eq_data[0, :5], [0, 1, 0, 0, 0])


def test_actuators_are_force_limited_position_servos(model):
    for i, name in enumerate(OFFICIAL_ORDER):
        kp, kv = ACTUATOR_GAINS[name]
        assert model.actuator_forcelimited[i] and model.actuator_ctrllimited[i]
        np.testing.assert_allclose(model.actuator_forcerange[i], (-ACTUATOR_FULL_FORCE[name], ACTUATOR_FULL_FORCE[name]))
        assert model.actuator_gainprm[i, 0] == kp
        np.testing.assert_allclose(model.actuator_biasprm[i, :3], (0, -kp, -kv))
    # full force = published stall torque
    assert ACTUATOR_FULL_FORCE["LKneePitch"] == 8.51 and ACTUATOR_FULL_FORCE["LHipRoll"] == 13.1
    assert ACTUATOR_FULL_FORCE["HeadYaw"] == 2.15 and ACTUATOR_FULL_FORCE["LHand"] == 0.34


def test_total_mass_within_two_percent_of_the_published_mass(model):
    # Published: 5.305 kg (ros-naoqi URDF V5). The model carries the link masses of docs/reference.md,
    # which sum to 5.360 kg (the V6 head is heavier than V5's).
    assert PUBLISHED_TOTAL_MASS == 5.305
    total = float(model.body_mass.sum())
    assert abs(total - 5.305) / 5.305 < 0.02
    assert total == pytest.approx(5.35975, abs=1e-6)


def test_inertias_are_physical(model):
    for b in range(1, model.nbody):
        i = model.body_inertia[b]
        assert np.all(i > 0), model.body(b).name
        assert i[0] + i[1] >= i[2] - 1e-12 and i[1] + i[2] >= i[0] - 1e-12 and i[0] + i[2] >= i[1] - 1e-12


def test_names_of_sensors_sites_and_bodies(model):
    fsrs = ["LFsrFL", "LFsrFR", "LFsrRL", "LFsrRR", "RFsrFL", "RFsrFR", "RFsrRL", "RFsrRR"]
    sensors = {model.sensor(i).name: model.sensor_type[i] for i in range(model.nsensor)}
    assert sensors["gyro"] == mujoco.mjtSensor.mjSENS_GYRO
    assert sensors["accelerometer"] == mujoco.mjtSensor.mjSENS_ACCELEROMETER
    assert sensors["torso_quat"] == mujoco.mjtSensor.mjSENS_FRAMEQUAT
    for f in fsrs:
        assert sensors[f] == mujoco.mjtSensor.mjSENS_TOUCH
        assert model.site_type[model.site(f).id] == mujoco.mjtGeom.mjGEOM_BOX
    for site in ["imu", "CameraTop", "CameraBottom", "LSole", "RSole", *fsrs]:
        model.site(site)
    for body in ["torso", "Neck", "Head", "LShoulder", "LBicep", "LElbow", "LForeArm", "LWrist", "LPelvis",
                 "LHip", "LThigh", "LTibia", "LAnklePitch", "LFoot", "RFoot", "RShoulder"]:
        model.body(body)


def test_collision_and_visual_groups(model):
    n_collision = 0
    for g in range(model.ngeom):
        if model.geom_contype[g] or model.geom_conaffinity[g]:
            n_collision += 1
            assert model.geom_group[g] == COLLISION_GROUP and model.geom_contype[g] == 1
        else:
            assert model.geom_group[g] == VISUAL_GROUP
    assert n_collision == 14   # torso, head, 2 x (upper arm, forearm, hand, thigh, tibia, foot)
    for side in "LR":
        sole = model.geom(f"{side}Foot_sole")
        assert sole.type[0] == mujoco.mjtGeom.mjGEOM_BOX and model.geom_condim[sole.id] == 3
        assert model.geom_friction[sole.id][0] == pytest.approx(1.0)
        np.testing.assert_allclose(2 * model.geom_size[sole.id][:2], (0.150, 0.089))


def test_soles_are_on_the_ground_plane_in_the_zero_pose(model):
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    assert data.xpos[model.body("torso").id][2] == pytest.approx(TORSO_HEIGHT_ZERO_POSE)
    for side in "LR":
        assert data.site_xpos[model.site(f"{side}Sole").id][2] == pytest.approx(0.0, abs=1e-9)
        sole = model.geom(f"{side}Foot_sole").id
        bottom = data.geom_xpos[sole][2] - model.geom_size[sole][2]
        assert bottom == pytest.approx(0.0, abs=1e-9)
        # toe 100 mm in front of, heel 50 mm behind the ankle
        ankle_x = data.xpos[model.body(f"{side}Foot").id][0]
        assert data.geom_xpos[sole][0] + model.geom_size[sole][0] - ankle_x == pytest.approx(0.100)
        assert ankle_x - (data.geom_xpos[sole][0] - model.geom_size[sole][0]) == pytest.approx(0.050)


def test_fsr_sites_tile_the_sole(model):
    """Every point of a sole's contact face lies in exactly one FSR box (so a touch sensor sees
    every contact once), the one of its quadrant."""
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    for side in "LR":
        sole = model.geom(f"{side}Foot_sole").id
        c, h = data.geom_xpos[sole], model.geom_size[sole]
        boxes = {n: (data.site_xpos[model.site(n).id], model.site_size[model.site(n).id])
                 for n in kin.FSR_POSITIONS if n[0] == side}
        for fx, fy in itertools.product(np.linspace(-0.999, 0.999, 23), repeat=2):
            p = c + np.array([fx * h[0], fy * h[1], -h[2] - 0.0005])   # just below the face
            inside = [n for n, (bc, bh) in boxes.items() if np.all(np.abs(p - bc) <= bh)]
            assert len(inside) == 1, (side, p, inside)


def test_no_self_contacts_standing_but_the_feet_collide(model):
    data = mujoco.MjData(model)
    torso_qadr = model.joint("root").qposadr[0]

    def self_contacts(pose):
        for n, q in zip(JOINT_NAMES, pose):
            data.qpos[model.joint(n).qposadr[0]] = q
        data.qpos[model.joint("RHipYawPitch").qposadr[0]] = pose[JOINT_NAMES.index("LHipYawPitch")]
        data.qpos[torso_qadr + 2] = 2.0   # in the air
        mujoco.mj_forward(model, data)
        return {frozenset((model.body(model.geom_bodyid[c.geom1]).name, model.body(model.geom_bodyid[c.geom2]).name))
                for c in data.contact[:data.ncon]}

    assert self_contacts(ZERO) == set()
    assert self_contacts(STAND) == set()
    crossed = list(ZERO)
    crossed[JOINT_NAMES.index("LHipRoll")] = -0.37
    crossed[JOINT_NAMES.index("RHipRoll")] = 0.37
    assert frozenset(("LFoot", "RFoot")) in self_contacts(crossed)


def test_attached_with_a_prefix_every_name_is_prefixed():
    world = mujoco.MjSpec()
    world.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    world.attach(nao_spec(), frame=world.worldbody.add_frame(pos=[1, 2, 0]), prefix="t1p3/")
    world.attach(nao_spec(), frame=world.worldbody.add_frame(pos=[-1, 2, 0]), prefix="t0p3/")
    m = world.compile()
    assert m.nu == 50 and m.neq == 2 and m.nexclude == 2 * nao_spec().compile().nexclude
    assert m.eq_obj2id[0] == m.joint("t1p3/LHipYawPitch").id
    for name in ("t1p3/torso", "t0p3/LFoot"):
        m.body(name)
    for name in ("t1p3/gyro", "t1p3/LFsrFL", "t0p3/torso_quat"):
        m.sensor(name)
    np.testing.assert_allclose(m.jnt_range[m.joint("t1p3/HeadYaw").id], (-2.08567, 2.08567))


def test_robots_collide_with_each_other():
    """The self-collision exclusions are per robot: two Naos face to face touch."""
    world = mujoco.MjSpec()
    world.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    world.attach(nao_spec(), frame=world.worldbody.add_frame(pos=[0, 0, 0.5]), prefix="a/")
    world.attach(nao_spec(), frame=world.worldbody.add_frame(pos=[0.10, 0.0, 0.5], quat=[0, 0, 0, 1]), prefix="b/")
    m = world.compile()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    pairs = {tuple(sorted(m.body(m.geom_bodyid[g]).name.split("/")[0] for g in (c.geom1, c.geom2)))
             for c in d.contact[:d.ncon]}
    assert ("a", "b") in pairs
    assert ("a", "a") not in pairs and ("b", "b") not in pairs


def test_jersey_colour_and_number_are_checked():
    rgba = (0.9, 0.1, 0.1, 1.0)
    m = nao_spec(rgba, number=12).compile()
    assert any(np.allclose(m.geom_rgba[g], rgba) for g in range(m.ngeom))
    assert m.ngeom > nao_spec(rgba).compile().ngeom   # digits on the back
    with pytest.raises(NaoModelError, match="jersey_rgba"):
        nao_spec((1.0, 0.0, 0.0))
    with pytest.raises(NaoModelError, match="jersey_rgba"):
        nao_spec((2.0, 0.0, 0.0, 1.0))
    with pytest.raises(NaoModelError, match=r"number: 21; allowed"):
        nao_spec(number=21)
