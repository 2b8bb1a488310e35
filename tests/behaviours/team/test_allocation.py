"""Role allocation and the striker handoff on hand-built teammate messages."""
import math
import random

import pytest

from behaviours.team import roles as R
from behaviours.team.allocation import MessageParts, RoleAllocator, SelfView, mate_views
from behaviours.team.claim_codec import TeamClaim, encode_claim
from behaviours.team.params import TeamParams
from behaviours.team.time_to_ball import time_to_ball
from robots.comm.team_message import TeamMessage
from robots.representations import Teammate

P = TeamParams()


def message(number, ttb, claims=False, held=0.0, x=0.0, fallen=False, penalized=False, role="none",
            extra=None):
    if extra is None:
        extra = encode_claim(TeamClaim(claims_striker=claims, strength=ttb, held=held))
    return TeamMessage(player_number=number, team_number=7, pose_team=(x, 0.0, 0.0), fallen=fallen,
                       penalized=penalized, role=role, time_to_ball=ttb, extra=extra)


def mate(number, ttb, received, **kw):
    return Teammate(message(number, ttb, **kw), received)


def step(alloc, now, ttb, mates, **kw):
    return alloc.step(now, SelfView(alloc.number, ttb, **kw), mate_views(mates, now, alloc.number, P))


class Team:
    """Field players that hear each other's messages (with an optional loss rule), each
    sending every `period` s."""

    def __init__(self, numbers, params=P, period=0.3):
        self.alloc = {n: RoleAllocator(n, params) for n in numbers}
        self.heard = {n: {} for n in numbers}
        self.params, self.period = params, period
        self.last = {}

    def step(self, now, ttbs, lost=lambda sender, receiver, now: False, fallen=()):
        out = {}
        for n, a in self.alloc.items():
            mates = mate_views(self.heard[n].values(), now, n, self.params)
            out[n] = a.step(now, SelfView(n, ttbs[n], fallen=n in fallen), mates)
        for n, al in out.items():
            msg = message(n, ttbs[n], claims=al.claims_striker, held=al.claim_held, fallen=n in fallen,
                          role=al.role)
            for m in self.alloc:
                if m != n and not lost(n, m, now):
                    self.heard[m][n] = Teammate(msg, now)
        self.last = out
        return out

    def strikers(self):
        return sorted(n for n, a in self.last.items() if a.claims_striker)


def test_two_robots_with_equal_information_decide_the_same():
    a2, a3 = RoleAllocator(2), RoleAllocator(3)
    r2 = step(a2, 10.0, 4.0, [mate(3, 4.0, 10.0)])
    r3 = step(a3, 10.0, 4.0, [mate(2, 4.0, 10.0)])
    assert (r2.claims_striker, r3.claims_striker) == (True, False)   # the lower jersey
    assert r2.best == r3.best == 2 and r2.striker == r3.striker == 2


def test_simultaneous_claims_resolve_to_one_by_jersey():
    team = Team([2, 3, 4])
    team.alloc[3].claiming = team.alloc[4].claiming = True          # each missed the other's claim
    team.alloc[3].claim_since = team.alloc[4].claim_since = 0.0
    for k in range(1, 5):
        team.step(0.3 * k, {2: 6.0, 3: 3.0, 4: 3.2})
    assert team.strikers() == [3]
    assert team.last[4].yielded_to == 3 or team.last[4].reason.endswith("strikes")


def test_a_clearly_faster_claim_wins_a_conflict_whatever_the_jersey():
    a = RoleAllocator(2)
    a.claiming, a.claim_since = True, 0.0
    r = step(a, 5.0, 6.0, [mate(5, 2.0, 5.0, claims=True, held=5.0)])
    assert not r.claims_striker and r.yielded_to == 5


def test_ball_rolling_from_one_to_the_other_hands_over_exactly_once_despite_noise():
    team, rng = Team([2, 3]), random.Random(4)
    changes, holder = 0, None
    for k in range(200):                  # 60 s, robot 2's time to ball rises, robot 3's falls
        now = 0.3 * k
        f = k / 199
        ttbs = {2: 2.0 + 8.0 * f + rng.gauss(0, 0.5), 3: 10.0 - 8.0 * f + rng.gauss(0, 0.5)}
        team.step(now, {n: max(0.0, t) for n, t in ttbs.items()})
        s = team.strikers()
        assert len(s) <= 2
        if len(s) == 1 and s[0] != holder:
            changes += holder is not None
            holder = s[0]
    assert holder == 3 and changes == 1


def test_no_flapping_under_noisy_equal_times():
    team, rng = Team([2, 3, 4]), random.Random(9)
    history = []
    for k in range(300):
        team.step(0.3 * k, {n: 4.0 + rng.gauss(0, 0.6) for n in (2, 3, 4)})
        history.append(tuple(team.strikers()))
    assert history[5:] == [history[5]] * len(history[5:])
    assert len(history[5]) == 1


def test_hysteresis_margin_and_minimum_hold_time():
    a = RoleAllocator(3)
    m = P.handoff_margin
    # better, but by less than the margin: no challenge
    r = step(a, 10.0, 5.0 - 0.8 * m, [mate(2, 5.0, 10.0, claims=True, held=10.0)])
    assert not r.claims_striker and r.striker == 2
    # better by more than the margin, but the claim is fresh: no challenge yet
    a = RoleAllocator(3)
    r = step(a, 10.0, 5.0 - 1.5 * m, [mate(2, 5.0, 10.0, claims=True, held=0.5 * P.min_hold_time)])
    assert not r.claims_striker
    # held long enough: challenge once faster for the challenge time, and the incumbent
    # yields when it hears it
    held = 1.5 * P.min_hold_time
    r = step(a, 10.0, 5.0 - 1.5 * m, [mate(2, 5.0, 10.0, claims=True, held=held)])
    assert not r.claims_striker
    t = 10.0 + P.challenge_time + 0.01
    r = step(a, t, 5.0 - 1.5 * m, [mate(2, 5.0, t, claims=True, held=held + P.challenge_time)])
    assert r.claims_striker and r.reason.startswith("challenged")
    inc = RoleAllocator(2)
    inc.claiming, inc.claim_since = True, 0.0
    r2 = step(inc, 10.1, 5.0, [mate(3, 5.0 - 1.5 * m, 10.1, claims=True, held=0.1)])
    assert not r2.claims_striker and r2.yielded_to == 3


def test_a_claim_lapses_when_not_refreshed():
    for age, valid in ((P.claim_timeout - 0.05, True), (P.claim_timeout + 0.05, False)):
        a = RoleAllocator(3)
        r = step(a, 100.0, 8.0, [mate(2, 2.0, 100.0 - age, claims=True, held=30.0)])
        assert r.claims_striker is (not valid)
        assert r.striker == (2 if valid else 3)


def test_lost_messages_two_strikers_then_one_when_they_hear_each_other():
    team = Team([2, 3])
    for k in range(10):
        team.step(0.3 * k, {2: 3.0, 3: 4.0})
    assert team.strikers() == [2]
    cut = lambda s, r, now: now < 15.0           # nothing gets through for a while
    for k in range(10, 50):
        team.step(0.3 * k, {2: 3.0, 3: 4.0}, lost=cut)
        if 2.7 + P.claim_timeout + 0.4 < 0.3 * k < 15.0:
            assert team.strikers() == [2, 3]      # 3 saw 2's claim lapse and claimed
    for k in range(50, 60):
        team.step(0.3 * k, {2: 3.0, 3: 4.0})
    assert team.strikers() == [2]                 # within the margin: the older claim keeps


def test_a_fallen_striker_hands_the_ball_on():
    team = Team([2, 3, 4])
    for k in range(10):
        team.step(0.3 * k, {2: 2.0, 3: 4.0, 4: 6.0})
    assert team.strikers() == [2]
    team.step(3.0, {2: 2.0 + P.fallen_penalty, 3: 4.0, 4: 6.0}, fallen={2})
    assert team.last[2].claims_striker is False and team.last[2].reason == "dropped: fallen"
    team.step(3.3, {2: 2.0 + P.fallen_penalty, 3: 4.0, 4: 6.0}, fallen={2})
    assert team.strikers() == [3]


def test_a_fallen_or_penalized_claimant_is_not_a_claim():
    for kw in ({"fallen": True}, {"penalized": True}):
        a = RoleAllocator(3)
        r = step(a, 10.0, 5.0, [mate(2, 1.0, 10.0, claims=True, held=20.0, **kw)])
        assert r.claims_striker and r.striker == 3


def test_stale_teammates_are_absent_and_the_roles_shrink():
    a = RoleAllocator(2)
    fresh = [mate(3, 9.0, 100.0, x=-3.0), mate(4, 9.0, 100.0, x=-1.0)]
    stale = [mate(5, 9.0, 100.0 - P.teammate_timeout - 1.0, x=-3.5)]
    r = step(a, 100.0, 1.0, fresh + stale)
    assert r.roles == {2: R.STRIKER, 3: R.DEFENDER, 4: R.SUPPORTER}


def test_a_malformed_extra_is_ignored_and_reported():
    errors = []
    views = mate_views([mate(3, 2.0, 10.0, extra=b"T\x09garbage!!")], 10.0, 2, P, errors)
    assert len(views) == 1 and views[0].claims is False and views[0].time_to_ball == 2.0
    assert errors and "version" in errors[0]


def test_goalie_and_own_messages_are_not_field_players():
    views = mate_views([mate(1, 0.5, 10.0), mate(2, 0.5, 10.0), mate(3, 1.0, 10.0),
                        mate(4, 0.5, 10.0, role="goalie")], 10.0, 2, P)
    assert [v.number for v in views] == [3]
    # jersey 1 playing a field role (a scenario) counts as a field player
    views = mate_views([mate(1, 0.5, 10.0, role="striker")], 10.0, 2, P)
    assert [v.number for v in views] == [1]


@pytest.mark.parametrize("n, expected", [
    (1, ["striker"]), (2, ["striker", "defender"]), (3, ["striker", "defender", "supporter"]),
    (4, ["striker", "defender", "supporter", "defender"]),
    (5, ["striker", "defender", "supporter", "defender", "supporter"])])
def test_roles_drop_in_the_documented_order(n, expected):
    assert list(R.field_roles(n)) == expected


def test_defenders_are_the_furthest_back_with_a_margin_for_the_current_defender():
    a = RoleAllocator(2)
    mates = [mate(3, 9.0, 10.0, x=-2.0, role="supporter"), mate(4, 9.0, 10.0, x=-1.8, role="defender"),
             mate(5, 9.0, 10.0, x=0.5), mate(6, 9.0, 10.0, x=-3.0)]
    r = step(a, 10.0, 1.0, mates, x=1.0)
    assert r.roles[2] == R.STRIKER
    assert {n for n, role in r.roles.items() if role == R.DEFENDER} == {4, 6}   # 4 keeps its role
    assert r.roles[3] == r.roles[5] == R.SUPPORTER


def test_penalized_self_has_no_role_and_no_claim():
    a = RoleAllocator(2)
    a.claiming = True
    r = step(a, 1.0, math.inf, [mate(3, 2.0, 1.0)], penalized=True)
    assert r.role == R.NONE and not r.claims_striker and r.reason == "dropped: penalized"


# ---------------------------------------------------------------- the kept message parts

def test_kept_parts_give_the_same_views_as_reading_every_message():
    kept = MessageParts(2, P)
    mates = [mate(1, 0.5, 9.0), mate(3, 1.2, 9.5, claims=True, held=2.0), mate(4, 2.0, 8.0, fallen=True),
             mate(5, 1.0, 9.9, extra=b"T\x09garbage!!")]
    # the claim and the views age: 3's claim lapses after claim_timeout, 4 times out last
    for now in (10.0, 10.3, 9.5 + P.claim_timeout + 0.1, 8.0 + P.teammate_timeout + 0.1):
        for ball in (None, (0.5, 0.2)):
            e1, e2 = [], []
            plain = mate_views(mates, now, 2, P, e1, ball_team=ball, target_team=(4.5, 0.0))
            cached = mate_views(mates, now, 2, P, e2, ball_team=ball, target_team=(4.5, 0.0), kept=kept)
            assert cached == plain and e2 == e1 and len(e1) == 1
        if now == 10.0:
            assert [(v.number, v.claims) for v in plain] == [(3, True), (4, False), (5, False)]
    assert [(v.number, v.claims, v.claimed) for v in plain] == [(3, False, True), (5, False, False)]


def test_a_new_message_replaces_the_kept_part():
    kept = MessageParts(2, P)
    first = mate_views([mate(3, 1.2, 10.0)], 10.1, 2, P, kept=kept)
    assert not first[0].claims and first[0].time_to_ball == pytest.approx(1.2)
    second = mate_views([mate(3, 0.8, 10.2, claims=True, held=1.0, x=-1.0)], 10.3, 2, P, kept=kept)
    assert second[0].claims and second[0].held == pytest.approx(1.1)
    assert second[0].time_to_ball == pytest.approx(0.8) and second[0].x == -1.0


def test_a_moved_ball_moves_the_kept_teammates_time_to_ball():
    kept = MessageParts(2, P)
    mates = [mate(3, 5.0, 10.0, x=1.0)]
    near = mate_views(mates, 10.1, 2, P, ball_team=(1.2, 0.0), target_team=(4.5, 0.0), kept=kept)
    far = mate_views(mates, 10.13, 2, P, ball_team=(3.0, 0.0), target_team=(4.5, 0.0), kept=kept)
    assert near[0].time_to_ball < far[0].time_to_ball
    assert far == mate_views(mates, 10.13, 2, P, ball_team=(3.0, 0.0), target_team=(4.5, 0.0))


# ------------------------------------------------ two claimants with different balls

TARGET = (4.5, 0.0)


def own_ball_message(number, pose, ball, claims, held):
    """A teammate's message as a claimant sends it: its pose, its own ball and, in the claim,
    its time to ball on that ball."""
    ttb = time_to_ball(pose, ball, TARGET, P)
    return TeamMessage(player_number=number, team_number=7, pose_team=pose, ball_team=ball, ball_valid=True,
                       ball_age=0.0, role=R.STRIKER if claims else R.DEFENDER, time_to_ball=ttb,
                       extra=encode_claim(TeamClaim(claims_striker=claims, strength=ttb, held=held)))


def conflict_run(balls, poses, seconds=20.0, dt=0.1, exchange_every=10):
    """Two field players that both claim, each on its own ball estimate: each steps its
    allocation on its own ball and the other's latest message (one every `exchange_every`
    steps, as the conflict resend sends them). Returns per step {number: Allocation}."""
    allocs = {n: RoleAllocator(n, P) for n in poses}
    for n in allocs:
        allocs[n].claiming, allocs[n].claim_since = True, 0.0
    heard = {n: {} for n in poses}
    history = []
    for k in range(int(round(seconds / dt)) + 1):
        now = k * dt
        if k % exchange_every == 0:
            last = history[-1] if history else {n: None for n in poses}
            for n in poses:
                a = last[n]
                claims = allocs[n].claiming if a is None else a.claims_striker
                msg = own_ball_message(n, poses[n], balls[n], claims, a.claim_held if a else now)
                for m in poses:
                    if m != n:
                        heard[m][n] = Teammate(msg, now)
        step_out = {}
        for n, a in allocs.items():
            ttb = time_to_ball(poses[n], balls[n], TARGET, P)
            mates = mate_views(heard[n].values(), now, n, P, ball_team=balls[n], target_team=TARGET)
            step_out[n] = a.step(now, SelfView(n, ttb, poses[n][0], a.role), mates)
        history.append(step_out)
    return history


@pytest.mark.parametrize("balls, keeper", [
    # each sees the ball in front of itself, at nearly the same distance: a tie, the jersey keeps
    ({2: (-1.0, 1.5), 3: (-1.0, -1.6)}, 2),
    # robot 3 sees its ball much nearer than robot 2 sees its own: 3 keeps, whatever the jersey
    ({2: (1.5, 1.5), 3: (-1.4, -1.2)}, 3)])
def test_two_claimants_with_different_balls_settle_on_the_shared_strengths(balls, keeper):
    """Each robot computes the other's time to ball on its own ball (its rolling-ball
    estimate), so each finds itself the faster; the conflict is settled on the claims'
    advertised strengths, which both hear, so both pick the same striker within a few
    message exchanges and keep it."""
    poses = {2: (-2.0, 1.5, 0.0), 3: (-2.0, -1.5, 0.0)}
    for n, ball in balls.items():          # the conflict: on its own ball, each is clearly the faster
        other = 5 - n
        mine, theirs = time_to_ball(poses[n], ball, TARGET, P), time_to_ball(poses[other], ball, TARGET, P)
        assert mine + P.handoff_margin < theirs - P.claim_aging_cap
    history = conflict_run(balls, poses)
    settle = 2.5 / 0.1                     # steps: two message exchanges of one a second, and a margin
    for out in history[int(settle):]:
        assert [n for n, a in out.items() if a.claims_striker] == [keeper]
        assert out[2].striker == out[3].striker == keeper
    loser = 5 - keeper
    assert any(out[loser].yielded_to == keeper for out in history)


def test_a_lasting_conflict_is_settled_on_the_jersey_and_not_challenged_again():
    """Robot 3 wins on its own time of now against robot 2's advertised strength, while
    robot 2 (its own time near 3's advertised one) keeps on the jersey: each sees the numbers
    on a different side of the margin. After `conflict_limit` the higher jersey gives way,
    and does not challenge that claim again."""
    a = RoleAllocator(3)
    a.claiming, a.claim_since = True, 0.0
    times = [0.1 * k for k in range(1, int((P.conflict_limit + 3.0) / 0.1))]
    yielded = None
    for now in times:
        r = step(a, now, 5.0, [mate(2, 5.0 + P.handoff_margin + 0.2, now, claims=True, held=now)])
        if now < P.conflict_limit - 0.05:
            assert r.claims_striker, now
        if not r.claims_striker and yielded is None:
            yielded = now
            assert r.yielded_to == 2 and "jersey" in r.reason
    assert yielded is not None and yielded <= P.conflict_limit + 0.15
    assert not r.claims_striker and r.striker == 2     # and no challenge since
