"""Leg IK round trip through the FK of robots/nao/kinematics.py (to 1e-12), and the solver's
floats against the textbook composition of its rotations."""
import math

import numpy as np
import pytest

from robots.motion.leg_ik import ankle_from_sole, hip_position, leg_ik, legs_ik, required_hip_yaw_pitch, rot_z
from robots.nao.kinematics import FOOT_HEIGHT, leg_to_sole


def _ankle_target(side, q):
    t = leg_to_sole(side, *q)
    rot = t[:3, :3]
    return ankle_from_sole(t[:3, 3], rot) - hip_position(side), rot


@pytest.mark.parametrize("side", ["left", "right"])
def test_round_trip_random_poses(side):
    rng = np.random.default_rng(4)
    for _ in range(300):
        q = rng.uniform([-0.6, -0.3, -1.2, 0.05, -0.9, -0.3], [0.3, 0.3, 0.3, 1.9, 0.6, 0.3])
        ankle, rot = _ankle_target(side, q)
        hyp = required_hip_yaw_pitch(side, ankle, rot)
        got = leg_ik(side, ankle, rot, hyp).as_tuple()
        assert np.max(np.abs(np.subtract(got, q))) < 1e-12
        # and the FK of the answer reaches the target pose
        t = leg_to_sole(side, *got)
        assert np.max(np.abs(t[:3, :3] - rot)) < 1e-12
        assert np.max(np.abs(ankle_from_sole(t[:3, 3], t[:3, :3]) - hip_position(side) - ankle)) < 1e-12


def test_shared_hip_yaw_pitch_reaches_symmetric_yawed_feet():
    """Both legs share one HipYawPitch: mirrored foot poses (the walk's turn) are reached
    exactly; other poses within a fraction of a degree of foot yaw."""
    yaw = math.radians(15)
    left = np.array([0.02, 0.01, -0.19])
    right = left * [1, -1, 1]
    la, ra = legs_ik(left, rot_z(yaw), right, rot_z(-yaw))
    assert la.hip_yaw_pitch == ra.hip_yaw_pitch
    for side, ang, pos, r in (("left", la, left, rot_z(yaw)), ("right", ra, right, rot_z(-yaw))):
        t = leg_to_sole(side, *ang.as_tuple())
        assert np.max(np.abs(t[:3, :3] - r)) < 1e-12
        assert np.max(np.abs(t[:3, 3] + t[:3, :3] @ [0, 0, FOOT_HEIGHT] - hip_position(side) - pos)) < 1e-12


def test_asymmetric_feet_share_a_compromise_hip_yaw_pitch():
    yaw = math.radians(15)
    la, ra = legs_ik(np.array([0.03, 0.01, -0.19]), rot_z(yaw), np.array([-0.03, -0.02, -0.18]), rot_z(-yaw))
    for side, ang, want in (("left", la, yaw), ("right", ra, -yaw)):
        t = leg_to_sole(side, *ang.as_tuple())
        got = math.atan2(t[1, 0], t[0, 0])
        assert abs(got - want) < math.radians(1.5)
        assert abs(t[2, 0]) < 0.02 and abs(t[2, 1]) < 0.02    # sole still nearly flat


def test_unreachable_target_stretches_the_leg_without_nan():
    a = leg_ik("left", np.array([0.0, 0.0, -0.5]), np.eye(3), 0.0)
    assert all(math.isfinite(v) for v in a.as_tuple())
    assert abs(a.knee_pitch) < 1e-3


# The textbook composition of the solver (3x3 products on row tuples, one matrix at a time),
# which the written-out solver in robots/motion/leg_ik.py must match float for float.
def _mm(a, b):
    return tuple(tuple(a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] for j in range(3)) for i in range(3))


def _mv(a, v):
    return tuple(a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2] for i in range(3))


def _t(a):
    return tuple(zip(*a))


def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return ((1.0, 0.0, 0.0), (0.0, c, -s), (0.0, s, c))


def _ry(a):
    c, s = math.cos(a), math.sin(a)
    return ((c, 0.0, s), (0.0, 1.0, 0.0), (-s, 0.0, c))


def _rz(a):
    c, s = math.cos(a), math.sin(a)
    return ((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0))


def _knee(dist):
    from robots.nao.kinematics import THIGH_LENGTH as l1, TIBIA_LENGTH as l2
    dist = min(max(dist, abs(l1 - l2) + 1e-9), l1 + l2)
    c = (l1 * l1 + l2 * l2 - dist * dist) / (2.0 * l1 * l2)
    return math.pi - math.acos(min(1.0, max(-1.0, c)))


def _reference_legs(left_ankle, left_rot, right_ankle, right_rot):
    from robots.nao.kinematics import THIGH_LENGTH as l1, TIBIA_LENGTH as l2
    side_rot = {"left": _rx(-math.pi / 4), "right": _rx(math.pi / 4)}

    def required(side, ankle, rot):
        q = side_rot[side]
        p, r = _mv(q, ankle), _mm(q, rot)
        v = tuple(-x for x in _mv(_t(r), p))
        ankle_roll = math.atan2(v[1], v[2])
        knee = _knee(math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]))
        rx = _rx(ankle_roll)
        vr = _mv(rx, v)
        ankle_pitch = -(math.atan2(vr[0], vr[2]) + math.atan2(l1 * math.sin(knee), l2 + l1 * math.cos(knee)))
        m = _mm(_mm(r, _t(rx)), _t(_ry(knee + ankle_pitch)))
        yaw = math.atan2(-m[0][1], m[1][1])
        return -yaw if side == "left" else yaw

    def leg(side, ankle, rot, hyp):
        yaw = -hyp if side == "left" else hyp
        u = _mm(_rz(-yaw), side_rot[side])
        p, r = _mv(u, ankle), _mm(u, rot)
        roll_q = math.atan2(p[1], -p[2])
        unroll = _rx(-roll_q)
        pp = _mv(unroll, p)
        knee = _knee(math.sqrt(pp[0] * pp[0] + pp[1] * pp[1] + pp[2] * pp[2]))
        hip_pitch = math.atan2(-pp[0], -pp[2]) - math.atan2(l2 * math.sin(knee), l1 + l2 * math.cos(knee))
        m = _mm(unroll, r)
        ankle_pitch = math.atan2(-m[2][0], m[0][0]) - hip_pitch - knee
        hip_roll = roll_q + (math.pi / 4 if side == "left" else -math.pi / 4)
        return (hyp, hip_roll, hip_pitch, knee, ankle_pitch, math.atan2(-m[1][2], m[1][1]))

    hyp = 0.5 * (required("left", left_ankle, left_rot) + required("right", right_ankle, right_rot))
    return leg("left", left_ankle, left_rot, hyp) + leg("right", right_ankle, right_rot, hyp)


def _same_floats(a, b):
    return all(x == y and math.copysign(1.0, x) == math.copysign(1.0, y) for x, y in zip(a, b))


def test_written_out_solver_gives_the_textbook_compositions_floats():
    """Bit for bit, signed zeros included: the walk's standing pose (zero offsets, zero yaw:
    many exact zeros), yawed feet and random full rotations."""
    rng = np.random.default_rng(7)
    cases = [((-0.01, 0.0, -0.2), rot_z(0.0), (-0.01, -0.0, -0.2), rot_z(-0.0))]
    for k in range(400):
        yaw = float(rng.uniform(-0.4, 0.4)) if k % 3 else 0.0
        left = tuple(float(v) for v in rng.uniform([-0.05, -0.03, -0.22], [0.05, 0.05, -0.15]))
        right = tuple(float(v) for v in rng.uniform([-0.05, -0.05, -0.22], [0.05, 0.03, -0.15]))
        lrot, rrot = _rz(yaw), _rz(-yaw)
        if k % 5 == 0:
            lrot = tuple(map(tuple, np.linalg.qr(rng.normal(size=(3, 3)))[0].tolist()))
        cases.append((left, lrot, right, rrot))
    for left, lrot, right, rrot in cases:
        la, ra = legs_ik(left, lrot, right, rrot)
        assert _same_floats(la.as_tuple() + ra.as_tuple(), _reference_legs(left, lrot, right, rrot))
