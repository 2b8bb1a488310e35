"""Field-player positions: legal (on the pitch, out of the own goal area), where the roles
want them, READY and set-play positions that the referee accepts."""
import math

import pytest

from behaviours.team import positions as pos
from behaviours.team.params import TeamParams
from field import zones
from field.markings import penalty_box_dims
from field.presets import preset

P = TeamParams()
PRESETS = ["current", "spl2012"]
FOOT = 0.08   # gamecontroller referee: a foot touching the area, from the torso


def grid(dims, step=0.5, beyond=1.0):
    nx, ny = int((dims.half_length + beyond) / step), int((dims.half_width + beyond) / step)
    return [(i * step, j * step) for i in range(-nx, nx + 1) for j in range(-ny, ny + 1)]


def assert_legal(dims, p):
    assert zones.in_field(dims, p, margin=-P.pitch_margin + 1e-9), p
    for dx, dy in ((0, 0), (FOOT, 0), (-FOOT, 0), (0, FOOT), (0, -FOOT)):
        assert not zones.in_own_goal_area(dims, (p[0] + dx, p[1] + dy)), p


@pytest.mark.parametrize("name", PRESETS)
def test_every_target_is_on_the_pitch_and_out_of_the_own_goal_area(name):
    dims = preset(name).field
    for p in grid(dims):
        assert_legal(dims, pos.legal_target(p, dims, P))
    assert pos.legal_target((0.3, -0.2), dims, P) == (0.3, -0.2)


@pytest.mark.parametrize("name", PRESETS)
def test_a_goalies_ball_is_held_off_farther_out_than_its_legal_target(name):
    dims = preset(name).field
    goal = pos.own_goal(dims)
    area_x = -dims.half_length + dims.goal_area_length
    # off by default: the hold spot is the ball's legal target
    assert pos.goal_area_hold_spot((area_x - 0.1, 0.0), dims, P) == pos.legal_target((area_x - 0.1, 0.0), dims, P)
    wide = TeamParams(goal_area_hold_back=0.35)
    # in front of the area: the full step out; by its side the pitch's touch line may clip it
    for ball, clipped in [((area_x - 0.1, 0.0), False), ((area_x + 0.2, 0.4), False),
                          ((-dims.half_length + 0.2, dims.goal_area_width / 2), True)]:
        assert pos.near_own_goal_area(ball, dims, wide.goal_area_margin)
        spot, legal = pos.goal_area_hold_spot(ball, dims, wide), pos.legal_target(ball, dims, wide)
        assert_legal(dims, spot)
        out = math.dist(spot, goal) - math.dist(legal, goal)
        assert out == pytest.approx(wide.goal_area_hold_back, abs=1e-6) or (clipped and 0.0 < out < wide.goal_area_hold_back)
        assert math.dist(spot, ball) > math.dist(legal, ball)


@pytest.mark.parametrize("name", PRESETS)
def test_supporter_behind_and_beside_the_striker_facing_the_ball(name):
    dims = preset(name).field
    for ball in [(0.0, 0.0), (1.0, 1.5), (-1.0, -1.2), (2.0, 0.2)]:
        striker = (ball[0] - 0.3, ball[1])
        x, y, th = pos.supporter_position(ball, striker, dims, P, side_hint=-1.0)
        assert_legal(dims, (x, y))
        assert x < striker[0] - 0.5                                # behind it
        assert math.hypot(x - striker[0], y - striker[1]) > 0.8   # not on top of it
        assert th == pytest.approx(math.atan2(ball[1] - y, ball[0] - x))
        if abs(ball[1]) > 0.5:
            assert (y - ball[1]) * ball[1] < 0                     # towards the centre line


@pytest.mark.parametrize("name", PRESETS)
def test_defender_between_ball_and_own_goal_outside_the_area(name):
    dims = preset(name).field
    goal = (-dims.half_length, 0.0)
    for ball in [(0.0, 0.0), (-2.0, 1.5), (-dims.half_length + 0.3, 0.2), (2.0, -2.0), (-1.0, 0.0)]:
        x, y, th = pos.defender_position(ball, dims, P)
        assert_legal(dims, (x, y))
        to_ball = math.hypot(ball[0] - goal[0], ball[1] - goal[1])
        if to_ball > P.defender_min_distance + 1.0:
            cross = (x - goal[0]) * (ball[1] - goal[1]) - (y - goal[1]) * (ball[0] - goal[0])
            assert abs(cross) / to_ball < 0.05                   # on the goal-ball line
            assert math.hypot(x - goal[0], y - goal[1]) < to_ball
        assert th == pytest.approx(math.atan2(ball[1] - y, ball[0] - x))
    a = pos.defender_position((0.0, 0.0), dims, P, 0, 2)
    b = pos.defender_position((0.0, 0.0), dims, P, 1, 2)
    assert math.hypot(a[0] - b[0], a[1] - b[1]) == pytest.approx(P.defender_spacing, abs=1e-6)


@pytest.mark.parametrize("name", PRESETS)
@pytest.mark.parametrize("our_kick_off", [True, False])
def test_ready_positions_are_legal_kick_off_positions(name, our_kick_off):
    dims = preset(name).field
    r = dims.centre_circle_diameter / 2.0
    poses = [pos.ready_pose(slot, our_kick_off, dims) for slot in range(7)]
    for slot, (x, y, _) in enumerate(poses):
        assert x < -dims.line_width / 2.0 and zones.in_field(dims, (x, y), margin=-0.2)
        assert_legal(dims, (x, y)) if slot else None
        in_circle = zones.in_centre_circle(dims, (x, y))
        assert not in_circle or (our_kick_off and slot == 0), (slot, x, y)
        if not (our_kick_off and slot == 0):
            assert math.hypot(x, y) > r + 0.15
    for i, a in enumerate(poses):
        for b in poses[i + 1:]:
            assert math.hypot(a[0] - b[0], a[1] - b[1]) > 0.5
    g = pos.goalie_ready_pose(dims)
    assert zones.in_own_goal_area(dims, g[:2])


def test_ready_slots_by_jersey_order():
    assert pos.ready_slots([5, 2, 4]) == {2: 0, 4: 1, 5: 2}


@pytest.mark.parametrize("ball", [(4.5, 3.0), (-4.5, -3.0), (-3.9, 1.1), (3.9, -1.1), (1.0, 3.0), (-2.0, -3.0), (0, 0)])
def test_set_play_wall_keeps_the_rules_distance(ball):
    rules = preset("current")
    dims, d = rules.field, rules.game.set_play_defender_distance
    x, y, _ = pos.set_play_wall_position(ball, dims, P, d)
    assert_legal(dims, (x, y))
    assert math.hypot(x - ball[0], y - ball[1]) >= d + 0.05
    for t in [(ball[0] - 0.2, ball[1]), ball, (0.0, 0.0)]:
        k = pos.keep_away_from_ball(t, ball, dims, P, d)
        assert_legal(dims, k)
        assert math.hypot(k[0] - ball[0], k[1] - ball[1]) >= d - 1e-9


@pytest.mark.parametrize("name", PRESETS)
def test_penalty_kick_positions(name):
    dims = preset(name).field
    area_length, area_width = penalty_box_dims(dims)
    mark_att = pos.penalty_mark(dims, True)
    kicker = pos.penalty_kick_pose(0, True, dims, P)
    assert kicker[0] < mark_att[0] and abs(kicker[0] - mark_att[0]) < 0.5
    for slot in range(1, 5):
        x, y, _ = pos.penalty_kick_pose(slot, True, dims, P)
        assert x <= mark_att[0] - P.penalty_kick_clearance and zones.in_field(dims, (x, y))
    mark_def = pos.penalty_mark(dims, False)
    spots = [pos.penalty_kick_pose(slot, False, dims, P) for slot in range(5)]
    for x, y, _ in spots:
        assert not zones.in_own_penalty_area(dims, (x, y)) and zones.in_field(dims, (x, y))
        assert x >= mark_def[0] + P.penalty_kick_clearance
    assert len({s[:2] for s in spots}) == 5


def test_obstacles_in_the_team_frame():
    obs = pos.obstacles_team((1.0, 1.0, math.pi / 2), [(1.0, 0.0)], [(3.0, 3.0)])
    assert obs[0] == (3.0, 3.0)
    assert obs[1] == pytest.approx((1.0, 2.0))
    assert pos.obstacles_team(None, [(1.0, 0.0)]) == []


def test_path_waypoint_passes_an_obstacle_at_the_clearance():
    start, target = (0.0, 0.0), (4.0, 0.0)
    assert pos.path_waypoint(start, target, [(2.0, 1.0), (-1.0, 0.0), (5.0, 0.0)], 0.45) == target
    w = pos.path_waypoint(start, target, [(2.0, 0.1), (3.0, 0.0)], 0.45)
    assert w[0] == pytest.approx(2.0, abs=0.1) and w[1] < 0.1 - 0.45   # the near one, on the other side
    # the leg to the waypoint does not come nearer than the clearance to the obstacle
    for k in range(101):
        px, py = start[0] + (w[0] - start[0]) * k / 100, start[1] + (w[1] - start[1]) * k / 100
        assert math.hypot(px - 2.0, py - 0.1) >= 0.45 - 1e-6 or k == 100
    dims = preset("current").field
    w = pos.path_waypoint((4.0, 2.6), (4.0, -2.6), [(4.1, 0.0)], 0.45, dims, P)
    assert_legal(dims, w)


def test_spread_from_teammates():
    p = pos.spread_from((1.0, 0.0), [(1.2, 0.0)], 0.8)
    assert p == pytest.approx((0.4, 0.0))
    assert pos.spread_from((3.0, 0.0), [(1.2, 0.0)], 0.8) == (3.0, 0.0)


def test_off_the_ball_keeps_defenders_and_supporters_out_of_the_strikers_way():
    dims = preset("current").field
    ball = (-3.4, 0.6)                                   # near the own goal
    post = pos.defender_position(ball, dims, P, 0, 2)
    spot = pos.off_the_ball(post[:2], ball, dims, P)
    assert math.dist(spot, ball) >= P.ball_clearance - 1e-9
    assert spot[0] <= ball[0] + 1e-9 or abs(spot[1] - ball[1]) >= 0.5 * P.ball_clearance  # not in front of it
    in_front = pos.off_the_ball((ball[0] + 0.3, ball[1]), ball, dims, P)
    assert in_front[0] < ball[0] + 0.1 and math.dist(in_front, ball) >= P.ball_clearance - 1e-9
    far = (0.0, 0.0)
    assert pos.off_the_ball(far, ball, dims, P) == pos.legal_target(far, dims, P)


@pytest.mark.parametrize("name", PRESETS)
def test_field_post_is_the_spread_legal_clear_post_facing_the_ball(name):
    """field_post (the field player's one call per frame) gives exactly what spread_from,
    legal_target, off_the_ball and facing give one after the other, also for posts at the
    ball, in the goal area, off the pitch, crowded by teammates and with no ball."""
    import random
    dims = preset(name).field
    rng = random.Random(5)
    hl, hw = dims.half_length + 0.5, dims.half_width + 0.5
    at_ball = 0
    for _ in range(3000):
        ball = (rng.uniform(-hl, hl), rng.uniform(-hw, hw))
        point = (ball[0] + rng.uniform(-1.0, 1.0), ball[1] + rng.uniform(-1.0, 1.0)) if rng.random() < 0.5 \
            else (rng.uniform(-hl, hl), rng.uniform(-hw, hw))
        others = [(point[0] + rng.uniform(-0.8, 0.8), point[1] + rng.uniform(-0.8, 0.8))
                  for _ in range(rng.randrange(4))]
        clear_of = ball if rng.random() < 0.8 else None
        face = ball if clear_of is not None else (0.0, 0.0)
        want = pos.legal_target(pos.spread_from(point, others, P.teammate_spacing), dims, P)
        if clear_of is not None:
            at_ball += math.dist(want, ball) < P.ball_clearance
            want = pos.off_the_ball(want, clear_of, dims, P)
        want = (want[0], want[1], pos.facing(want, face))
        assert pos.field_post(point, others, clear_of, face, dims, P) == want
    assert at_ball > 100     # the off-the-ball branch is exercised


@pytest.mark.parametrize("name", PRESETS)
def test_defender_and_supporter_points_are_their_positions_without_the_facing(name):
    dims = preset(name).field
    for ball in grid(dims, step=0.7):
        assert pos.defender_position(ball, dims, P, 1, 2)[:2] == pos.defender_point(ball, dims, P, 1, 2)
        assert pos.supporter_position(ball, (0.3, -0.2), dims, P, 0.4)[:2] == \
            pos.supporter_point(ball, (0.3, -0.2), dims, P, 0.4)
