"""Seed 5.8 getHeadAction, every step, and the two head skills it selects."""
import math

import pytest

from behaviours.head_action import HeadActionMeter, HeadActionParams
from behaviours.skills.head import HEAD, localise, look_at_rel, track_ball, triangle
from boards import GOAL_X, board
from robots.nao.joints import JOINT_INDEX, JOINTS

FRAME = 0.03


def run(meter, seconds, on_our_side=False, start=0.0, **kw):
    """Calls at camera frames for `seconds`; the actions with their times."""
    out = []
    t = start
    args = dict(is_lost=False, my_ball_seen=True, balls_visible_to_team=3, enemy_distances_to_ball=(),
                ball_on_our_side=on_our_side)
    args.update(kw)
    while t <= start + seconds + 1e-9:
        out.append((round(t, 3), meter.get_head_action(now=t, **args)))
        t += FRAME
    return out


def localise_span(actions):
    times = [t for t, (a, _) in actions if a == "localise"]
    return (min(times), max(times)) if times else None


def test_step1_lost_localises_and_resets_the_meter():
    m = HeadActionMeter()
    run(m, 3.0)
    assert m.meter > 2.9
    assert m.get_head_action(True, True, 3, (), False, 3.1) == ("localise", "5.8.1:lost")
    assert m.meter == 0.0


def test_step1_unseen_ball_and_few_team_sightings_track():
    m = HeadActionMeter()
    assert m.get_head_action(False, False, 3, (), False, 0.0) == ("track_ball", "5.8.1:not_seen")
    assert m.get_head_action(False, True, 1, (), False, 0.1) == ("track_ball", "5.8.1:team_sees_few")
    assert m.get_head_action(False, True, 2, (), False, 0.2)[1].startswith("5.8.3")


def test_step2_enemy_within_900_mm_of_the_ball_tracks():
    m = HeadActionMeter()
    assert m.get_head_action(False, True, 3, (0.85,), False, 0.0) == ("track_ball", "5.8.2:enemy_near")
    assert m.get_head_action(False, True, 3, (0.95,), False, 0.1)[1].startswith("5.8.3")


def test_step3_localise_2_s_of_every_20_s_after_4_s():
    m = HeadActionMeter()
    actions = run(m, 45.0)
    first = [t for t, (a, _) in actions if a == "localise" and t < 20.0]
    assert min(first) == pytest.approx(4.0 + FRAME, abs=1.5 * FRAME)
    assert max(first) == pytest.approx(6.0, abs=1.5 * FRAME)
    second = [t for t, (a, _) in actions if a == "localise" and 20.0 < t < 40.0]
    assert min(second) == pytest.approx(24.0 + FRAME, abs=2 * FRAME)   # the meter restarts after 20 s
    assert max(second) - min(second) == pytest.approx(2.0, abs=2 * FRAME)


def test_step3_half_the_window_with_the_ball_on_our_side():
    lo, hi = localise_span(run(HeadActionMeter(), 10.0, on_our_side=True))
    assert hi - lo == pytest.approx(1.0, abs=2 * FRAME)
    assert lo == pytest.approx(4.0, abs=2 * FRAME)


def test_step3_every_early_return_resets_the_meter():
    m = HeadActionMeter()
    run(m, 3.5)
    m.get_head_action(False, True, 3, (0.5,), False, 3.6)     # enemy near: reset
    actions = run(m, 3.0, start=3.7)
    assert localise_span(actions) is None                      # 4 s not reached again


def test_params_for_other_roles():
    m = HeadActionMeter(HeadActionParams(localise_interval=0.5, localise_start=1.0, period=5.0))
    lo, hi = localise_span(run(m, 4.0))
    assert lo == pytest.approx(1.0, abs=2 * FRAME) and hi - lo == pytest.approx(0.5, abs=2 * FRAME)


# ---- head skills ---------------------------------------------------------------------

YAW = JOINTS[JOINT_INDEX["HeadYaw"]]
PITCH = JOINTS[JOINT_INDEX["HeadPitch"]]


@pytest.mark.parametrize("rel", [(2.0, 0.0), (0.5, 0.5), (0.2, 0.0), (-1.0, 0.1), (0.1, -2.0), (6.0, -0.3)])
def test_track_ball_centres_within_the_joint_limits_at_a_blur_safe_speed(rel):
    h = look_at_rel(rel)
    assert YAW.lower <= h.yaw <= YAW.upper and PITCH.lower <= h.pitch <= PITCH.upper
    assert h.speed <= 1.0
    near = math.atan2(HEAD.camera_height, math.hypot(*rel)) > HEAD.bottom_camera_below
    limit = HEAD.near_yaw_max if near else YAW.upper
    if rel[0] > 0 and abs(math.atan2(rel[1], rel[0])) < limit:
        assert h.yaw == pytest.approx(math.atan2(rel[1], rel[0]))


@pytest.mark.parametrize("rel", [(0.2, -0.35), (0.5, 0.5), (0.1, 0.3)])
def test_a_near_ball_far_to_the_side_is_looked_at_past_the_shoulder(rel):
    # the bottom camera's view beside the feet is hidden by the own shoulder beyond
    # |yaw| 0.7 rad: the head stops there, the ball inside the image (half hfov 0.49 rad)
    h = look_at_rel(rel)
    bearing = math.atan2(rel[1], rel[0])
    assert abs(bearing) > HEAD.near_yaw_max
    assert h.yaw == pytest.approx(math.copysign(HEAD.near_yaw_max, bearing))
    assert HEAD.near_yaw_max == pytest.approx(0.7)
    far = look_at_rel((3.0 * rel[0] / math.hypot(*rel), 3.0 * rel[1] / math.hypot(*rel)))
    assert far.yaw == pytest.approx(bearing)        # far balls: the top camera, no cap


def test_track_ball_pitch_centres_far_balls_in_the_top_camera_and_near_ones_in_the_bottom():
    far = look_at_rel((3.0, 0.0))
    assert far.pitch == pytest.approx(math.atan2(HEAD.camera_height, 3.0) - HEAD.top_camera_pitch)
    near = look_at_rel((0.3, 0.0))
    assert near.pitch == pytest.approx(math.atan2(HEAD.camera_height, 0.3) - HEAD.bottom_camera_pitch)


def test_track_ball_falls_back_to_the_team_ball_then_a_sweep():
    own = track_ball(board(ball=(GOAL_X + 2.0, 1.0)))
    team = track_ball(board(ball=(GOAL_X + 2.0, 1.0), ball_seen=False, visible=2))
    assert own.yaw == pytest.approx(team.yaw) and own.yaw > 0.3
    swept = {round(track_ball(board(ball=None, now=t)).yaw, 2) for t in (0.0, 0.5, 1.0, 2.0, 3.0)}
    assert len(swept) > 2


def test_localise_sweeps_both_sides_within_the_limits():
    yaws = [localise(t * 0.1).yaw for t in range(100)]
    assert max(yaws) > 1.0 and min(yaws) < -1.0
    assert all(YAW.lower <= y <= YAW.upper for y in yaws)
    assert triangle(0.0, 1.0, 1.0) == 0.0 and triangle(1.0, 1.0, 1.0) == pytest.approx(1.0)
    assert triangle(3.0, 1.0, 1.0) == pytest.approx(-1.0)
