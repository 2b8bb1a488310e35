"""Fall odometry: the heading change over a fall and get-up from the gyro, and the get-up's
shift in the frame of the side first lain on."""
import math

import numpy as np
import pytest

from robots.sensing.fall_odometry import FallOdometry, FallOdometryParams, _skew_exp
from robots.sensing.localisation import Localisation
from robots.sensing.orientation import matrix_to_rpy
from field.presets import preset

DT = 0.01
P = FallOdometryParams()


def _run(fo, phases):
    """phases: (seconds, frame, angular velocity rad/s[, the motion odometry's turn on the
    phase's first tick]), frame "level" (about the world's axes) or "body" (the torso's).
    The torso's true rotation is integrated here and fed as body rates, with the roll, pitch
    and the body state's fallen hysteresis (50 deg in, 30 deg out) from it. Returns the
    emissions."""
    rot = np.eye(3)
    fallen, out = False, []
    for seconds, frame, w, *odometry in phases:
        for i in range(int(round(seconds / DT))):
            w_body = rot.T @ np.asarray(w, float) if frame == "level" else np.asarray(w, float)
            rot = rot @ _skew_exp(w_body, DT)
            roll, pitch, _ = matrix_to_rpy(rot)
            tilt = math.acos(max(-1.0, min(1.0, rot[2, 2])))
            fallen = tilt > math.radians(30.0) if fallen else tilt > math.radians(50.0)
            m = fo.step(tuple(w_body), (0.0, 0.0, 0.0), roll, pitch, fallen, DT,
                        odometry[0] if odometry and i == 0 else 0.0)
            if m is not None:
                out.append(m)
    return out


def test_standing_and_a_stumble_give_nothing():
    fo = FallOdometry()
    out = _run(fo, [(1.0, "level", (0.0, 0.0, 0.5)),              # turning upright: the walk's
                    (0.5, "body", (0.0, 0.6, 0.0)), (0.5, "body", (0.0, -0.6, 0.0))])   # 17 deg and back
    assert out == []


def test_a_fall_onto_the_front_turned_while_lying_gives_the_turn_and_the_front_shift():
    fo = FallOdometry()
    quarter = math.pi / 2
    heading = -math.radians(100.0)
    out = _run(fo, [(1.0, "body", (0.0, quarter, 0.0)),       # forward onto the front
                    (1.0, "level", (0.0, 0.0, heading)),      # turned 100 deg right, lying
                    (1.0, "body", (0.0, -quarter, 0.0))])     # up again
    assert len(out) == 1
    m = out[0]
    assert m.side == "front"
    assert m.dtheta == pytest.approx(heading, abs=math.radians(2.0))
    assert m.shift == pytest.approx(P.shift_front, abs=0.02)     # the head pointed ahead when it first lay


def test_a_fall_onto_the_back_shifts_along_the_head_pointing_back():
    fo = FallOdometry()
    quarter = math.pi / 2
    out = _run(fo, [(1.0, "body", (0.0, -quarter, 0.0)), (1.0, "body", (0.0, quarter, 0.0))])
    assert len(out) == 1 and out[0].side == "back"
    assert out[0].dtheta == pytest.approx(0.0, abs=math.radians(2.0))
    # lying on the back the head points backwards: the shift turned by pi
    assert out[0].shift == pytest.approx((-P.shift_back[0], -P.shift_back[1]), abs=0.02)


def test_localisation_moves_every_particle_by_the_fall_in_its_own_frame():
    dims = preset("current").field
    loc = Localisation(dims, np.random.default_rng(3), initial_poses=[(1.0, 1.0, math.pi / 2)])
    loc.on_fall(-math.pi / 2, (0.5, -0.4))
    est = loc.estimate()
    x, y, th = est.pose_team
    # facing +y, 0.5 m forward and 0.4 m to the right: +0.5 in y, +0.4 in x; now facing +x
    assert (x, y) == pytest.approx((1.4, 1.5), abs=0.06)
    assert math.remainder(th, 2 * math.pi) == pytest.approx(0.0, abs=0.08)


def test_a_turn_the_motions_odometry_gave_during_the_fall_is_not_counted_twice():
    # a side dive: onto the back, turned 20 deg left while lying, of which the dive's own
    # odometry (seed 5.7.2's constant) already gave 15 deg
    fo = FallOdometry()
    quarter = math.pi / 2
    out = _run(fo, [(1.0, "body", (0.0, -quarter, 0.0)),
                    (1.0, "level", (0.0, 0.0, math.radians(20.0)), math.radians(15.0)),
                    (1.0, "body", (0.0, quarter, 0.0))])
    assert len(out) == 1
    assert out[0].dtheta == pytest.approx(math.radians(5.0), abs=math.radians(2.0))


def test_in_physics_a_forward_fall_and_front_getup_turns_the_belief_with_the_robot():
    # the bench's trial (match/bench/fall_odometry.py): pushed over forward, up again; the
    # front get-up turns the robot about 90-110 deg, which the gyro's turn follows
    from match.bench.fall_odometry import trial
    r = trial("front", np.random.default_rng(5))
    assert r["fell"] and r["stood"]
    assert r["heading_err_without_deg"] > 60.0          # the case: without, the belief is far off
    assert r["heading_err_deg"] < 20.0
    assert r["shift_err"] < r["shift_err_without"]
