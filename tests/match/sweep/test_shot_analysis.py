"""Touches, kicks and shot outcomes read from world states (match/sweep/shot_analysis.py)."""
from field.presets import preset
from field.units import ROLLING_DECELERATION
from match.sweep import shot_analysis as sa

DIMS = preset("current").field
DT = 1.0 / 30.0


def _roll(m, t0, ball, vel, robots, until):
    """World states of a ball rolling freely from `ball` at `vel` from t0 to `until`."""
    t, (x, y), (vx, vy) = t0, ball, vel
    while t < until:
        m.frames.append(sa._Frame(t, (x, y), (vx, vy), dict(robots)))
        sp = (vx * vx + vy * vy) ** 0.5
        if sp > 0:
            k = max(0.0, sp - ROLLING_DECELERATION * DT) / sp
            x, y, vx, vy = x + vx * DT, y + vy * DT, vx * k, vy * k
        t += DT
    return (x, y), (vx, vy)


def test_a_kick_is_one_touch_by_the_nearest_robot_and_a_goal_ends_the_shot():
    m = sa._Match()
    robots = {(0, 5): (2.8, 0.0), (1, 3): (-3.0, 1.0)}
    _roll(m, 0.0, (3.0, 0.0), (0.0, 0.0), robots, 1.0)            # ball lying at robot 0/5's feet
    _roll(m, 1.0, (3.0, 0.0), (2.0, 0.1), robots, 4.0)            # kicked towards +x
    m.goals.append((2.6, 0, False))
    touches = sa._touches(m)
    assert len(touches) == 1
    kick = touches[0]
    assert kick["who"] == (0, 5) and kick["speed"] >= sa.KICK_SPEED
    assert sa._shot_outcome(m, kick, None, None, 0, 1, DIMS) == "goal"


def test_an_opponent_touch_at_the_ball_blocks_the_shot():
    m = sa._Match()
    robots = {(0, 5): (2.8, 0.0), (1, 3): (3.4, 0.0)}
    _roll(m, 0.0, (3.0, 0.0), (0.0, 0.0), robots, 1.0)
    ball, _ = _roll(m, 1.0, (3.0, 0.0), (1.5, 0.0), robots, 1.2)
    _roll(m, 1.2, ball, (-0.6, 0.0), robots, 2.5)                # it bounces off the opponent's legs
    touches = sa._touches(m)
    assert [t["who"] for t in touches] == [(0, 5), (1, 3)]
    assert sa._shot_outcome(m, touches[0], touches[1], None, 0, 1, DIMS) == "blocked"


def test_a_ball_that_stops_before_the_line_is_short_and_a_placement_no_touch():
    m = sa._Match()
    robots = {(0, 2): (0.8, 0.0)}
    _roll(m, 0.0, (1.0, 0.0), (0.0, 0.0), robots, 0.5)
    _roll(m, 0.5, (1.0, 0.0), (1.0, 0.0), robots, 3.0)           # rolls about 1.7 m and stops
    _roll(m, 3.0, (0.0, 0.0), (0.0, 0.0), robots, 3.5)            # the referee puts the ball at the centre
    m.placements.append(3.0)
    touches = sa._touches(m)
    assert len(touches) == 1
    assert sa._shot_outcome(m, touches[0], None, None, 0, 1, DIMS) == "short"


def test_the_approach_near_the_ball_counts_the_robots_ground_speed_there():
    m = sa._Match()
    # robot 0/2 walks at 0.15 m/s towards a still ball, from 1.2 m to 0.3 m
    t, x = 0.0, -1.2
    while x < -0.3:
        m.frames.append(sa._Frame(t, (0.0, 0.0), (0.0, 0.0), {(0, 2): (x, 0.0)}))
        t, x = t + DT, x + 0.15 * DT
    times = [f.t for f in m.frames]
    far = sa._near_ball_walk(m, times, (0, 2), 0.5)                  # 1.1 m from the ball
    near = sa._near_ball_walk(m, times, (0, 2), 5.0)                 # 0.45 m from it
    assert far is None
    assert abs(near - 0.015) < 1e-6                                  # 0.15 m/s over 0.1 s
    assert sa._near_ball_walk(m, times, (0, 3), 5.0) is None         # no such robot


def test_a_ball_landing_in_the_open_is_no_touch_and_the_block_after_it_ends_the_shot():
    m = sa._Match()
    robots = {(0, 5): (-1.0, 0.0), (1, 4): (1.75, 0.0)}
    _roll(m, 0.0, (-0.8, 0.0), (0.0, 0.0), robots, 0.5)
    _roll(m, 0.5, (-0.8, 0.0), (2.0, 0.0), robots, 0.7)             # kicked towards +x
    (x, y), _v = _roll(m, 0.7, (-0.4, 0.0), (1.5, 0.0), robots, 2.3)   # lands 0.2 s on: 0.4 m/s lost
    _roll(m, 2.3, (x, y), (-0.3, 0.0), robots, 3.0)                 # stopped at the defender's feet
    plain = sa._touches(m)
    assert [t["who"] for t in plain] == [(0, 5), None, (1, 4)]
    touches = sa._touches(m, DIMS)
    assert [t["who"] for t in touches] == [(0, 5), (1, 4)]
    nxt = touches[1]
    assert sa._shot_outcome(m, touches[0], nxt, None, 0, 1, DIMS) == "blocked"
