"""The handoff end to end in the kinematic harness (FieldPlayers, their send policies,
lossy links; no physics): a ball rolling from one player toward another hands the striker
role over once, also under 50 % loss; a fallen striker is replaced."""
import statistics

import pytest

from behaviours.team.kinematic_sim import KinematicTeam

ROLL = dict(poses={2: (0.0, -2.2, 1.57), 3: (0.0, 2.2, -1.57)}, ball=(0.0, -1.9))


def rolled(loss, seed):
    sim = KinematicTeam(ROLL["poses"], ROLL["ball"], loss=loss, seed=seed)
    sim.run(7.0)                                    # 3 s SET, then 2 strikes, 3 hears it
    assert sim.result.claimants_at(7.0) == (2,)
    sim.kick_ball((0.0, 1.6))                       # the ball rolls from 2 towards 3
    best = None
    for _ in range(800):                            # 8 s
        sim.run(0.01)
        if best is None and sim.true_time_to_ball(3) < sim.true_time_to_ball(2):
            best = sim.now
    return sim.result, best


def two_striker_time(result, after):
    return sum(b[0] - a[0] for a, b in zip(result.claims, result.claims[1:]) if a[0] >= after and len(a[1]) >= 2)


def test_rolling_ball_hands_the_striker_over_exactly_once():
    r, best = rolled(0.0, 1)
    assert best is not None
    claimed = r.first_time(lambda who: 3 in who, after=best)
    alone = r.first_time(lambda who: who == (3,), after=best)
    assert claimed - best < 1.5                     # min hold + persistence, no message needed
    assert alone - claimed < 0.1                    # 2 hears the claim on the next tick
    assert r.handoffs() == 1 and r.claimants_at(15.0) == (3,)
    assert two_striker_time(r, 7.0) < 0.1


@pytest.mark.parametrize("seed", range(1, 7))
def test_with_half_the_messages_lost_the_handoff_still_comes_within_3_s(seed):
    r, best = rolled(0.5, seed)
    claimed = r.first_time(lambda who: 3 in who, after=best)
    alone = r.first_time(lambda who: who == (3,), after=best)
    assert claimed is not None and claimed - best < 3.0
    assert alone is not None and alone - best < 3.0  # 2 gave way (heard it, or saw 3 clearly faster)
    assert r.handoffs() == 1


def fall_replacement(loss, seed):
    sim = KinematicTeam({2: (-1.0, 0.0, 0.0), 3: (-1.0, 1.5, 0.0), 4: (-3.0, -1.0, 0.0)}, ball=(-0.6, 0.0),
                        loss=loss, seed=seed)
    sim.run(8.0)
    assert sim.result.claimants_at(8.0) == (2,)
    sim.fall(2, 12.0)
    sim.run(8.0)
    t = sim.result.first_time(lambda who: len(who) >= 1 and 2 not in who, after=8.0)
    return None if t is None else t - 8.0


def test_a_striker_that_falls_is_replaced_at_once_without_loss():
    assert fall_replacement(0.0, 1) < 0.2


def test_a_striker_that_falls_is_replaced_within_2_5_s_at_30_percent_loss():
    delays = [fall_replacement(0.3, seed) for seed in range(1, 11)]
    assert all(d is not None and d < 2.5 for d in delays)
    assert statistics.median(delays) < 0.5
