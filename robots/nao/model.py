"""The Nao V6 as a MuJoCo model, built with mujoco.MjSpec from the published data.

Sources: docs/reference.md (link offsets, masses, centres of mass, joint table, IMU,
FSR and camera poses) through robots.nao.kinematics (offsets) and robots.nao.joints
(axes, limits, motors). No meshes: every link is made of primitives.

Choices (see also docs in the module constants):
- Inertia: only masses and CoMs are published. Each link's mass is spread as one
  primitive (the link's collision shape where it has one, else a small box/sphere of the
  link's size), that primitive's inertia about its own centre is used about the
  published CoM. `LINK_INERTIA_SHAPES` lists them.
- LHipYawPitch and RHipYawPitch are two hinges tied by a joint equality
  (RHipYawPitch = LHipYawPitch), driven by the one LHipYawPitch actuator, as the real
  robot's single motor.
- LHand/RHand: a finger body on a 0..1 rad hinge (the joint value is the open fraction
  of the real hand); 20 g of the published wrist/hand mass is moved to it.
- Actuators: position servos (kp, kv) whose force range is the motor's stall torque.
  Stiffness in [0, 1] is applied by the world by scaling `actuator_forcerange` at run
  time, as a Nao's stiffness caps its motor current; the world also narrows that range
  with joint speed (the motor's torque-speed line to ACTUATOR_MAX_SPEED), see
  `motor_force_range`.
- Self-collision: only left leg vs right leg (thighs, tibiae, feet) collide inside one
  robot; every other pair of a robot's own links is excluded (arms hang next to the
  torso and would touch it in normal poses). Every collision geom still collides with
  the ground and with other robots.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import combinations

import mujoco
import numpy as np

from robots.nao import kinematics as kin
from robots.nao.joints import JOINTS, R_HIP_YAW_PITCH, Joint

TORSO_HEIGHT_ZERO_POSE = kin.TORSO_HEIGHT_ZERO_POSE   # m, 333.09 mm: torso origin above the soles
CAMERA_FOV = kin.CAMERA_FOV                           # rad (horizontal, vertical): 56.3 x 43.7 deg
CAMERA_RESOLUTION = (640, 480)                        # px, V6 default stream (docs/reference.md)
# Sensor ranges (docs/reference.md): readings saturate there as on the robot (MuJoCo sensor cutoff).
GYRO_RANGE = math.radians(500.0)       # rad/s per axis: about +-500 deg/s
ACCELEROMETER_RANGE = 2.0 * 9.80665    # m/s^2 per axis: about +-2 g
FSR_MAX_FORCE = kin.FSR_MAX_FORCE      # N, each FSR reads 0..25 N

# --- mass properties (docs/reference.md, "masses and centres of mass"; left side, link frame) ---
# name -> (mass kg, CoM m); right-side links mirror y.
LINK_MASS: dict[str, tuple[float, tuple[float, float, float]]] = {
    "torso": (1.04956, (-0.00413, 0.0, 0.04342)),
    "Neck": (0.07842, (-0.00001, 0.0, -0.02742)),
    "Head": (0.65973, (0.00109, 0.00146, 0.05719)),       # V6 head
    "Shoulder": (0.09304, (-0.00165, -0.02663, 0.00014)),
    "Bicep": (0.15777, (0.02455, 0.00563, 0.00330)),
    "Elbow": (0.06483, (-0.02744, 0.0, -0.00014)),
    "ForeArm": (0.07761, (0.02556, 0.00281, 0.00076)),
    "Wrist": (0.18533, (0.03434, -0.00088, 0.00308)),     # wrist + hand
    "Pelvis": (0.06981, (-0.00781, -0.01114, 0.02661)),
    "Hip": (0.14053, (-0.01549, 0.00029, -0.00515)),
    "Thigh": (0.38968, (0.00138, 0.00221, -0.05373)),
    "Tibia": (0.30142, (0.00453, 0.00225, -0.04936)),
    "AnklePitch": (0.13416, (0.00045, 0.00029, 0.00685)),
    "Foot": (0.17184, (0.02542, 0.00330, -0.03239)),
}
FINGER_MASS = 0.020   # kg, taken from the wrist/hand mass for the finger body
PUBLISHED_TOTAL_MASS = 5.305   # kg, URDF V5 (docs/reference.md); the V6 datasheet says 5.48 kg


@dataclass(frozen=True)
class Shape:
    """A primitive in a link frame: kind 'box' (size = half extents), 'sphere' (radius,),
    'capsule' (radius, half length) along `axis` ('x' or 'z'), centred at pos."""
    kind: str
    size: tuple[float, ...]
    pos: tuple[float, float, float]
    axis: str = "z"


# Left-side shapes (right side mirrors y). Sizes in m, chosen to the Nao's outer shape.
_FOOT_BOX = Shape("box", (kin.SOLE_LENGTH / 2, kin.SOLE_WIDTH / 2, 0.0125),
                  (kin.SOLE_CENTRE_X, kin.SOLE_CENTRE_Y_LEFT, -kin.FOOT_HEIGHT + 0.0125))
COLLISION_SHAPES: dict[str, Shape] = {
    "torso": Shape("box", (0.050, 0.062, 0.082), (-0.008, 0.0, 0.037)),
    "Head": Shape("sphere", (0.062,), (0.0, 0.0, 0.058)),
    "Bicep": Shape("capsule", (0.027, 0.040), (0.050, 0.008, 0.0), "x"),
    "ForeArm": Shape("capsule", (0.024, 0.022), (0.026, 0.0, 0.0), "x"),
    "Wrist": Shape("capsule", (0.022, 0.025), (0.040, 0.0, -0.006), "x"),
    "Thigh": Shape("capsule", (0.036, 0.040), (0.0, 0.0, -0.050)),
    "Tibia": Shape("capsule", (0.033, 0.042), (0.0, 0.0, -0.050)),
    "Foot": _FOOT_BOX,
}
# Links without collision geoms get a small shape for their inertia only.
LINK_INERTIA_SHAPES: dict[str, Shape] = {
    **COLLISION_SHAPES,
    "Neck": Shape("capsule", (0.018, 0.015), (0.0, 0.0, -0.027)),
    "Shoulder": Shape("sphere", (0.026,), (0.0, -0.02, 0.0)),
    "Elbow": Shape("sphere", (0.022,), (0.0, 0.0, 0.0)),
    "Pelvis": Shape("box", (0.025, 0.025, 0.025), (-0.008, -0.01, 0.025)),
    "Hip": Shape("box", (0.030, 0.022, 0.022), (-0.015, 0.0, 0.0)),
    "AnklePitch": Shape("sphere", (0.025,), (0.0, 0.0, 0.0)),
    "Finger": Shape("box", (0.012, 0.012, 0.006), (0.0, 0.0, 0.0)),
}

# --- actuation ---
# Position servos, force-limited at the stall torque. The motor's torque-speed line (torque
# falling to 0 at the no-load speed ACTUATOR_MAX_SPEED) is applied by whoever steps the
# physics, by narrowing `actuator_forcerange` with joint speed each step (match/world does,
# PhysicsParams.torque_speed_limit); the spec itself carries only passive gear friction,
# so the limit is never counted twice.
#
# (kp Nm/rad, kv Nm s/rad) by joint group, identified on STAND at 2 ms, implicitfast, torso
# held: legs hold STAND to 0.012 rad; 0.3 rad hip/knee steps overshoot < 5 % and reach
# 90 % in about 60 ms (kv 1.5 let the swinging leg overshoot 10 %, kv < 1 rings at
# 10-30 %, kv 2.5 is sluggish). Arms, head, wrists, hands: < 5 % overshoot on 0.3-0.6 rad
# steps in 80-160 ms. Reproduced by tests/robots/nao/test_nao_servos.py.
_GAINS_LEG = (60.0, 2.0)
_GAINS_ARM = (30.0, 1.0)
_GAINS_HEAD = (25.0, 0.9)
_GAINS_WRIST = (5.0, 0.15)
_GAINS_HAND = (2.0, 0.12)


def _group_gains(name: str) -> tuple[float, float]:
    if "Hip" in name or "Knee" in name or "Ankle" in name:
        return _GAINS_LEG
    if name.startswith("Head"):
        return _GAINS_HEAD
    if "Wrist" in name:
        return _GAINS_WRIST
    if name.endswith("Hand"):
        return _GAINS_HAND
    return _GAINS_ARM


ACTUATOR_GAINS: dict[str, tuple[float, float]] = {j.name: _group_gains(j.name) for j in JOINTS}
# Passive viscous gear friction (Nm s/rad), present also when limp.
JOINT_DAMPING: dict[str, float] = {j.name: 0.01 if ("Wrist" in j.name or j.name.endswith("Hand")) else 0.05
                                   for j in (*JOINTS, R_HIP_YAW_PITCH)}
ACTUATOR_FULL_FORCE: dict[str, float] = {j.name: j.stall_torque for j in JOINTS}   # Nm, stall torque
ACTUATOR_MAX_SPEED: dict[str, float] = {j.name: j.max_speed for j in JOINTS}       # rad/s, no-load


def motor_force_range(peak, velocity, max_speed) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) actuator force range of Nao motors at joint `velocity` (rad/s): the
    full `peak` (stiffness x stall torque, Nm) at rest; driving along the motion, torque
    falls linearly to 0 at the no-load speed `max_speed`; braking keeps the full peak (a
    DC motor's torque-speed line under the current limit that stiffness sets).
    Arrays broadcast; set `actuator_forcerange[:, 0] = lower, [:, 1] = upper` each step."""
    peak, velocity = np.asarray(peak, dtype=float), np.asarray(velocity, dtype=float)
    inv = 1.0 / np.asarray(max_speed, dtype=float)
    upper = peak * np.clip(1.0 - np.maximum(velocity, 0.0) * inv, 0.0, 1.0)
    lower = -peak * np.clip(1.0 - np.maximum(-velocity, 0.0) * inv, 0.0, 1.0)
    return lower, upper


JOINT_ARMATURE = 0.01     # kg m^2, reflected rotor inertia (order of a Nao gear train)
SMALL_JOINT_ARMATURE = 0.003   # wrists, hands
FOOT_FRICTION = (1.0, 0.005, 0.0001)
BODY_FRICTION = (0.8, 0.005, 0.0001)

COLLISION_GROUP = 3
VISUAL_GROUP = 1

WHITE = (0.93, 0.93, 0.92, 1.0)
GREY = (0.38, 0.39, 0.42, 1.0)
DARK = (0.12, 0.12, 0.14, 1.0)
DEFAULT_JERSEY = (0.15, 0.35, 0.85, 1.0)

_SELF_COLLIDING = {frozenset((a, b)) for a in ("LThigh", "LTibia", "LFoot")
                   for b in ("RThigh", "RTibia", "RFoot")}


class NaoModelError(ValueError):
    """Bad arguments to nao_spec: names the field, the value and what is allowed."""


def _mirror(v, side: str) -> tuple[float, float, float]:
    return (v[0], -v[1], v[2]) if side == "R" else tuple(v)


def _shape_inertia(shape: Shape, mass: float) -> np.ndarray:
    """Diagonal inertia (link frame axes) of a solid primitive about its centre."""
    if shape.kind == "box":
        a, b, c = shape.size
        return mass / 3.0 * np.array([b * b + c * c, a * a + c * c, a * a + b * b])
    if shape.kind == "sphere":
        r = shape.size[0]
        return np.full(3, 0.4 * mass * r * r)
    if shape.kind == "capsule":
        r, h = shape.size
        length = 2.0 * h
        v_cyl, v_sph = math.pi * r * r * length, 4.0 / 3.0 * math.pi * r ** 3
        m_cyl, m_sph = mass * v_cyl / (v_cyl + v_sph), mass * v_sph / (v_cyl + v_sph)
        i_axial = m_cyl * r * r / 2.0 + m_sph * 0.4 * r * r
        i_perp = (m_cyl * (length * length / 12.0 + r * r / 4.0)
                  + m_sph * (0.4 * r * r + length * length / 4.0 + 3.0 * length * r / 8.0))
        return np.array([i_axial, i_perp, i_perp]) if shape.axis == "x" else np.array([i_perp, i_perp, i_axial])
    raise ValueError(f"shape.kind: {shape.kind!r}; allowed: box, sphere, capsule")


_X_TO_Z = (math.sqrt(0.5), 0.0, math.sqrt(0.5), 0.0)   # quat turning a z-capsule onto x


def _add_shape_geom(body, shape: Shape, side: str, *, rgba, collision: bool, scale: float = 1.0,
                    name: str | None = None, friction=BODY_FRICTION):
    kind = {"box": mujoco.mjtGeom.mjGEOM_BOX, "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
            "capsule": mujoco.mjtGeom.mjGEOM_CAPSULE}[shape.kind]
    size = [s * scale for s in shape.size] + [0.0] * (3 - len(shape.size))
    g = body.add_geom(type=kind, size=size, pos=_mirror(shape.pos, side), rgba=rgba)
    if name:
        g.name = name
    if shape.kind == "capsule" and shape.axis == "x":
        g.quat = _X_TO_Z
    _set_collision(g, collision, friction)
    return g


def _set_collision(g, collision: bool, friction=BODY_FRICTION) -> None:
    if collision:
        g.contype, g.conaffinity, g.group, g.condim = 1, 1, COLLISION_GROUP, 3
        g.friction = friction
    else:
        g.contype, g.conaffinity, g.group = 0, 0, VISUAL_GROUP
        g.mass = 0.0


def _visual(body, kind: str, size, pos, rgba, quat=None):
    types = {"box": mujoco.mjtGeom.mjGEOM_BOX, "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
             "capsule": mujoco.mjtGeom.mjGEOM_CAPSULE, "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
             "ellipsoid": mujoco.mjtGeom.mjGEOM_ELLIPSOID}
    size = list(size) + [0.0] * (3 - len(size))
    g = body.add_geom(type=types[kind], size=size, pos=pos, rgba=rgba)
    if quat is not None:
        g.quat = quat
    _set_collision(g, False)
    return g


def _set_inertial(body, key: str, side: str, mass: float | None = None) -> None:
    """Published mass and CoM of link `key` (left-side name without the side letter),
    with the inertia of its primitive about that CoM."""
    published_mass, com = LINK_MASS[key]
    m = published_mass if mass is None else mass
    body.explicitinertial = True
    body.mass = m
    body.ipos = _mirror(com, side)
    body.inertia = _shape_inertia(LINK_INERTIA_SHAPES[key], m)


def _add_joint(body, joint: Joint, armature: float):
    j = body.add_joint(type=mujoco.mjtJoint.mjJNT_HINGE, name=joint.name)
    j.axis = joint.axis
    j.range = (joint.lower, joint.upper)
    j.limited = mujoco.mjtLimited.mjLIMITED_TRUE
    j.armature = armature
    j.damping = [JOINT_DAMPING[joint.name], 0.0, 0.0]
    return j


_JOINT = {j.name: j for j in JOINTS}
_JOINT[R_HIP_YAW_PITCH.name] = R_HIP_YAW_PITCH


def _rot_quat(mat: np.ndarray) -> np.ndarray:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(mat, dtype=float).ravel())
    return q


def _check_rgba(jersey_rgba) -> tuple[float, float, float, float]:
    try:
        rgba = tuple(float(c) for c in jersey_rgba)
    except (TypeError, ValueError):
        raise NaoModelError(f"jersey_rgba: {jersey_rgba!r}; allowed: 4 numbers in 0..1") from None
    if len(rgba) != 4 or not all(0.0 <= c <= 1.0 for c in rgba):
        raise NaoModelError(f"jersey_rgba: {jersey_rgba!r}; allowed: 4 numbers in 0..1")
    return rgba


def nao_spec(jersey_rgba: tuple[float, float, float, float] = DEFAULT_JERSEY,
             number: int | None = None) -> mujoco.MjSpec:
    """One Nao V6 as an MjSpec: root body `torso` with a free joint, placed at
    TORSO_HEIGHT_ZERO_POSE so the soles are at z = 0 in the zero pose."""
    rgba = _check_rgba(jersey_rgba)
    if number is not None and (isinstance(number, bool) or not isinstance(number, int) or not 1 <= number <= 20):
        raise NaoModelError(f"number: {number!r}; allowed: None or an integer 1..20")

    spec = mujoco.MjSpec()
    spec.modelname = "nao_v6"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.option.timestep = 0.002
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST

    torso = spec.worldbody.add_body(name="torso", pos=(0.0, 0.0, TORSO_HEIGHT_ZERO_POSE))
    torso.add_freejoint(name="root")
    _set_inertial(torso, "torso", "")
    _build_torso(torso, rgba, number)

    bodies = {"torso": torso}
    for link in kin.LINKS[1:]:   # parents come first
        side = link.name[0] if link.name[0] in "LR" else ""
        key = link.name[len(side):]
        body = bodies[link.parent].add_body(name=link.name, pos=link.offset)
        wrist = key == "Wrist"
        _set_inertial(body, key, side, LINK_MASS["Wrist"][0] - FINGER_MASS if wrist else None)
        _add_joint(body, _JOINT[link.joint], SMALL_JOINT_ARMATURE if wrist else JOINT_ARMATURE)
        _LINK_BUILDERS[key](body, side, rgba)
        bodies[link.name] = body

    for side in "LR":
        _add_finger(bodies[f"{side}Wrist"], side)
        _add_foot_sites(bodies[f"{side}Foot"], side)
    _add_head_sites(bodies["Head"])
    _add_imu(torso)

    eq = spec.add_equality(type=mujoco.mjtEq.mjEQ_JOINT, name="HipYawPitchCoupling")
    eq.objtype = mujoco.mjtObj.mjOBJ_JOINT
    eq.name1, eq.name2 = "RHipYawPitch", "LHipYawPitch"
    eq.data = [0.0, 1.0] + [0.0] * 10   # polycoef: RHipYawPitch = 0 + 1 * LHipYawPitch
    eq.solref = (0.004, 1.0)

    for joint in JOINTS:
        kp, kv = ACTUATOR_GAINS[joint.name]
        act = spec.add_actuator(name=joint.name, target=joint.name)
        act.trntype = mujoco.mjtTrn.mjTRN_JOINT
        act.set_to_position(kp=kp, kv=kv)
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.ctrlrange = (joint.lower, joint.upper)
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = (-ACTUATOR_FULL_FORCE[joint.name], ACTUATOR_FULL_FORCE[joint.name])

    _add_excludes(spec)
    _add_sensors(spec)
    return spec


def _add_excludes(spec) -> None:
    colliding = ["torso", "Head"] + [f"{s}{n}" for s in "LR" for n in COLLISION_SHAPES if n not in ("torso", "Head")]
    for a, b in combinations(colliding, 2):
        if frozenset((a, b)) not in _SELF_COLLIDING:
            spec.add_exclude(bodyname1=a, bodyname2=b)


def _add_sensors(spec) -> None:
    s = spec.add_sensor(name="gyro", type=mujoco.mjtSensor.mjSENS_GYRO)
    s.objtype, s.objname, s.cutoff = mujoco.mjtObj.mjOBJ_SITE, "imu", GYRO_RANGE
    s = spec.add_sensor(name="accelerometer", type=mujoco.mjtSensor.mjSENS_ACCELEROMETER)
    s.objtype, s.objname, s.cutoff = mujoco.mjtObj.mjOBJ_SITE, "imu", ACCELEROMETER_RANGE
    s = spec.add_sensor(name="torso_quat", type=mujoco.mjtSensor.mjSENS_FRAMEQUAT)
    s.objtype, s.objname = mujoco.mjtObj.mjOBJ_BODY, "torso"
    for name in kin.FSR_POSITIONS:
        s = spec.add_sensor(name=name, type=mujoco.mjtSensor.mjSENS_TOUCH)
        s.objtype, s.objname, s.cutoff = mujoco.mjtObj.mjOBJ_SITE, name, FSR_MAX_FORCE


def _add_imu(torso) -> None:
    # One site at the accelerometer (where the lever arm matters); a gyro reads the same
    # angular rate anywhere on the rigid torso.
    torso.add_site(name="imu", pos=kin.ACCELEROMETER_POS, size=(0.004, 0.004, 0.004),
                   type=mujoco.mjtGeom.mjGEOM_BOX, group=4)


def _add_head_sites(head) -> None:
    # A MuJoCo camera looks along its -z with y up: turn the site frame (x optical axis,
    # y left, z up) into that.
    site_to_cam = np.array([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    for name, t in (("CameraTop", kin.HEAD_TO_TOP_CAMERA), ("CameraBottom", kin.HEAD_TO_BOTTOM_CAMERA)):
        head.add_site(name=name, pos=t[:3, 3], quat=_rot_quat(t[:3, :3]), size=(0.006, 0.0, 0.0), group=4)
        cam = head.add_camera(name=name, pos=t[:3, 3], quat=_rot_quat(t[:3, :3] @ site_to_cam))
        cam.fovy = math.degrees(CAMERA_FOV[1])   # MJCF fovy is in degrees whatever the angle unit
        cam.resolution = CAMERA_RESOLUTION


def _fsr_box(name: str) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """Box site (centre, half size) over one FSR reaching exactly to the lines between it and
    its neighbours, and past the sole's outer edges: contacts anywhere on that sole
    quadrant count for that FSR."""
    x, y = kin.FSR_POSITIONS[name]
    side, corner = name[0], name[-2:]
    front = {k[-2:]: v for k, v in kin.FSR_POSITIONS.items() if k[0] == side}
    other_x = front["R" + corner[1]][0] if corner[0] == "F" else front["F" + corner[1]][0]
    other_y = front[corner[0] + ("R" if corner[1] == "L" else "L")][1]
    hx, hy = abs(x - other_x) / 2.0, abs(y - other_y) / 2.0
    return (x, y, kin.FSR_Z), (hx, hy, 0.010)


def _add_foot_sites(foot, side: str) -> None:
    foot.add_site(name=f"{side}Sole", pos=(0.0, 0.0, -kin.FOOT_HEIGHT), size=(0.005, 0, 0), group=4)
    for name in kin.FSR_POSITIONS:
        if name[0] != side:
            continue
        pos, half = _fsr_box(name)
        foot.add_site(name=name, pos=pos, size=half, type=mujoco.mjtGeom.mjGEOM_BOX,
                      rgba=(0.9, 0.6, 0.1, 0.3), group=4)


def _add_finger(wrist, side: str) -> None:
    finger = wrist.add_body(name=f"{side}Finger", pos=(kin.HAND_OFFSET_X, 0.0, -kin.HAND_OFFSET_Z))
    finger.explicitinertial = True
    finger.mass = FINGER_MASS
    finger.inertia = _shape_inertia(LINK_INERTIA_SHAPES["Finger"], FINGER_MASS)
    hand = _JOINT[f"{side}Hand"]
    j = finger.add_joint(type=mujoco.mjtJoint.mjJNT_HINGE, name=hand.name)
    j.axis = (0.0, 1.0, 0.0)     # fingers curl down about the hand's y axis
    j.range = (hand.lower, hand.upper)
    j.limited = mujoco.mjtLimited.mjLIMITED_TRUE
    j.armature = SMALL_JOINT_ARMATURE
    j.damping = [JOINT_DAMPING[hand.name], 0.0, 0.0]
    _visual(finger, "box", (0.014, 0.016, 0.005), (0.008, 0.0, 0.0), GREY)


# --- visual geometry: white shells, grey joints, jersey on torso and thighs ---

def _build_torso(torso, jersey, number) -> None:
    _add_shape_geom(torso, COLLISION_SHAPES["torso"], "", rgba=(0.8, 0.8, 0.8, 0.25), collision=True,
                    name="torso_collision")
    _visual(torso, "box", (0.048, 0.060, 0.080), (-0.008, 0.0, 0.039), WHITE)
    _visual(torso, "box", (0.052, 0.064, 0.055), (-0.008, 0.0, 0.020), jersey)       # jersey
    _visual(torso, "ellipsoid", (0.012, 0.030, 0.030), (0.043, 0.0, 0.060), GREY)    # chest button
    _visual(torso, "box", (0.040, 0.065, 0.018), (-0.008, 0.0, -0.038), GREY)        # hip block
    for s in (1.0, -1.0):
        _visual(torso, "cylinder", (0.018, 0.012), (0.0, s * 0.074, 0.100), GREY,
                quat=(math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0))                     # shoulder mounts
    if number is not None:
        _add_number(torso, number)


# seven-segment digits on the jersey's back: which segments (a..g) each digit lights
_SEGMENTS = {0: "abcdef", 1: "bc", 2: "abdeg", 3: "abcdg", 4: "bcfg", 5: "acdfg", 6: "acdefg",
             7: "abc", 8: "abcdefg", 9: "abcdfg"}


def _add_number(torso, number: int) -> None:
    digits = [int(d) for d in str(number)]
    w, h, t = 0.014, 0.021, 0.0028    # half width, half height of a digit, bar half thickness
    x_back = -0.008 - 0.052 - 0.001
    gap = 0.036
    for k, d in enumerate(digits):
        # seen from behind, the robot's +y is the viewer's left: the first digit sits at +y,
        # a digit's right-hand bars (b, c) at its -y side
        yc = -(k - (len(digits) - 1) / 2.0) * gap
        zc = 0.025
        bars = {"a": (yc, zc + h, w, t), "g": (yc, zc, w, t), "d": (yc, zc - h, w, t),
                "f": (yc + w, zc + h / 2, t, h / 2), "b": (yc - w, zc + h / 2, t, h / 2),
                "e": (yc + w, zc - h / 2, t, h / 2), "c": (yc - w, zc - h / 2, t, h / 2)}
        for seg in _SEGMENTS[d]:
            y, z, hy, hz = bars[seg]
            _visual(torso, "box", (0.001, hy, hz), (x_back, y, z), WHITE)


def _build_head(body, side, jersey) -> None:
    _add_shape_geom(body, COLLISION_SHAPES["Head"], "", rgba=(0.8, 0.8, 0.8, 0.25), collision=True)
    _visual(body, "sphere", (0.060,), (0.0, 0.0, 0.058), WHITE)
    _visual(body, "ellipsoid", (0.022, 0.052, 0.022), (0.042, 0.0, 0.050), DARK)   # face visor
    for s in (1.0, -1.0):
        _visual(body, "cylinder", (0.026, 0.010), (-0.005, s * 0.058, 0.050), GREY,
                quat=(math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0))                  # ears


def _build_neck(body, side, jersey) -> None:
    _visual(body, "cylinder", (0.018, 0.012), (0.0, 0.0, -0.010), GREY)


def _build_shoulder(body, side, jersey) -> None:
    _visual(body, "sphere", (0.024,), (0.0, 0.0, 0.0), GREY)


def _build_bicep(body, side, jersey) -> None:
    _add_shape_geom(body, COLLISION_SHAPES["Bicep"], side, rgba=(0.8, 0.8, 0.8, 0.25), collision=True)
    _add_shape_geom(body, COLLISION_SHAPES["Bicep"], side, rgba=WHITE, collision=False, scale=0.97)


def _build_elbow(body, side, jersey) -> None:
    _visual(body, "sphere", (0.021,), (0.0, 0.0, 0.0), GREY)


def _build_forearm(body, side, jersey) -> None:
    _add_shape_geom(body, COLLISION_SHAPES["ForeArm"], side, rgba=(0.8, 0.8, 0.8, 0.25), collision=True)
    _add_shape_geom(body, COLLISION_SHAPES["ForeArm"], side, rgba=WHITE, collision=False, scale=0.97)


def _build_wrist(body, side, jersey) -> None:
    _add_shape_geom(body, COLLISION_SHAPES["Wrist"], side, rgba=(0.8, 0.8, 0.8, 0.25), collision=True)
    _add_shape_geom(body, COLLISION_SHAPES["Wrist"], side, rgba=WHITE, collision=False, scale=0.97)
    _visual(body, "cylinder", (0.018, 0.006), (0.006, 0.0, 0.0), GREY, quat=_X_TO_Z)


def _build_pelvis(body, side, jersey) -> None:
    _visual(body, "cylinder", (0.022, 0.012), (0.0, 0.0, 0.012), GREY)


def _build_hip(body, side, jersey) -> None:
    _visual(body, "sphere", (0.028,), (0.0, 0.0, 0.0), GREY)


def _build_thigh(body, side, jersey) -> None:
    _add_shape_geom(body, COLLISION_SHAPES["Thigh"], side, rgba=(0.8, 0.8, 0.8, 0.25), collision=True)
    _add_shape_geom(body, COLLISION_SHAPES["Thigh"], side, rgba=WHITE, collision=False, scale=0.97)
    _visual(body, "cylinder", (0.0365, 0.022), (0.0, 0.0, -0.030), jersey)          # shorts band


def _build_tibia(body, side, jersey) -> None:
    _add_shape_geom(body, COLLISION_SHAPES["Tibia"], side, rgba=(0.8, 0.8, 0.8, 0.25), collision=True)
    _add_shape_geom(body, COLLISION_SHAPES["Tibia"], side, rgba=WHITE, collision=False, scale=0.97)
    _visual(body, "sphere", (0.030,), (0.0, 0.0, 0.0), GREY)                         # knee


def _build_ankle(body, side, jersey) -> None:
    _visual(body, "sphere", (0.024,), (0.0, 0.0, 0.0), GREY)


def _build_foot(body, side, jersey) -> None:
    _add_shape_geom(body, COLLISION_SHAPES["Foot"], side, rgba=(0.8, 0.8, 0.8, 0.25), collision=True,
                    name=f"{side}Foot_sole", friction=FOOT_FRICTION)
    box = COLLISION_SHAPES["Foot"]
    cx, cy, cz = _mirror(box.pos, side)
    hx, hy, hz = box.size
    _visual(body, "box", (hx * 0.98, hy * 0.98, hz * 0.7), (cx, cy, cz + hz * 0.3), WHITE)
    _visual(body, "box", (hx, hy, hz * 0.3), (cx, cy, cz - hz * 0.7), GREY)          # rubber sole
    _visual(body, "capsule", (0.022, 0.015), (0.0, 0.0, -0.018), WHITE, quat=_X_TO_Z)  # ankle housing


_LINK_BUILDERS = {
    "Neck": _build_neck, "Head": _build_head, "Shoulder": _build_shoulder, "Bicep": _build_bicep,
    "Elbow": _build_elbow, "ForeArm": _build_forearm, "Wrist": _build_wrist, "Pelvis": _build_pelvis,
    "Hip": _build_hip,
    "Thigh": _build_thigh, "Tibia": _build_tibia, "AnklePitch": _build_ankle, "Foot": _build_foot,
}
