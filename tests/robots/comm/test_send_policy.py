"""The team message send policy: never over the budget in a full simulated 2 x 10 min game
of 5 players, urgent changes out within a bounded delay, pacing by the budget left."""
import pytest

from gamecontroller.wire import GameState
from robots.comm.send_policy import (FixedIntervalPolicy, GameView, SendPolicyError, SendPolicyParams,
                                     SendSnapshot, TeamSendPolicy)
from robots.comm.send_sim import SimConfig, simulate_team
from robots.comm.send_policy import snapshot
from robots.representations import BallModel, Estimate, GameInfo, TeamIntent


def _playing(budget, secs=600, first_half=True):
    return GameView(state=GameState.PLAYING, first_half=first_half, secs_remaining=secs,
                    message_budget=budget, have_packet=True)


@pytest.mark.parametrize("loss", [0.0, 0.3])
@pytest.mark.parametrize("seed", [1, 7])
def test_full_game_never_exceeds_the_budget_and_uses_most_of_it(loss, seed):
    result = simulate_team(lambda n: TeamSendPolicy(SendPolicyParams()), SimConfig(loss=loss, seed=seed))
    assert result.over_budget == 0
    assert result.counted <= 1200 - 5 * 2          # the lag floor is never spent
    assert result.counted >= 0.85 * 1200           # and the budget is not left idle


def test_more_stoppage_than_assumed_still_stays_inside_the_budget():
    cfg = SimConfig(goals_per_half=6, ready_time=45.0, set_time=10.0)   # 14 kick-offs, 770 s stopped
    result = simulate_team(lambda n: TeamSendPolicy(SendPolicyParams()), cfg)
    assert result.over_budget == 0 and result.min_budget_left >= 10


def test_urgent_changes_reach_the_team_fast_without_loss_and_faster_than_the_fixed_interval():
    cfg = SimConfig(loss=0.0, seed=3)
    paced = simulate_team(lambda n: TeamSendPolicy(SendPolicyParams()), cfg)
    fixed = simulate_team(lambda n: FixedIntervalPolicy(5.56, (n - 1) * 5.56 / 5), cfg)
    assert paced.urgent_whole_team.count > 50 and paced.urgent_whole_team.unresolved == 0
    assert paced.urgent_whole_team.p50 <= 0.1        # the next tick
    assert paced.urgent_whole_team.p95 <= 2.0
    assert paced.urgent_whole_team.mean < 0.25 * fixed.urgent_whole_team.mean


def test_an_urgent_change_goes_out_within_the_min_gap_when_credit_is_there():
    policy = TeamSendPolicy(SendPolicyParams())
    game = _playing(1000)
    snap = SendSnapshot(role="supporter")
    t, sends = 0.0, []
    for _ in range(3000):                 # 30 s of ticks: the first message and heartbeats
        t += 0.01
        if policy.step(t, game, snap):
            sends.append(t)
    claim = SendSnapshot(role="striker", claims_striker=True)
    for k in range(1, 100):
        if policy.step(t + 0.01 * k, game, claim):
            delay = 0.01 * k
            break
    else:
        pytest.fail("the claim was never sent")
    assert delay <= policy.params.min_gap + 0.011
    assert policy.last_reason == "urgent change"


def _reasons(policy, snaps, seconds, t0=0.0, game=None):
    game = game or _playing(1000)
    out = []
    for k in range(1, int(seconds * 100)):
        t = t0 + 0.01 * k
        if policy.step(t, game, snaps(t)):
            out.append((round(t, 2), policy.last_reason))
    return out


def test_urgent_changes_are_repeated_once():
    policy = TeamSendPolicy(SendPolicyParams(urgent_repeats=1, urgent_repeat_after=1.0))
    _reasons(policy, lambda t: SendSnapshot(), 20.0)                  # settled, credit full
    sent = _reasons(policy, lambda t: SendSnapshot(role="striker", claims_striker=True), 2.5, t0=20.0)
    assert [r for _, r in sent[:2]] == ["urgent change", "urgent repeat"]
    assert sent[1][0] - sent[0][0] == pytest.approx(1.0, abs=0.02)


def test_a_fall_is_repeated_outside_the_credit():
    p = SendPolicyParams(fall_repeats=2, fall_repeat_after=0.6, urgent_repeats=1)
    policy = TeamSendPolicy(p)
    _reasons(policy, lambda t: SendSnapshot(role="striker", claims_striker=True), 20.0)
    policy.credit = -p.urgent_borrow            # spent: a heartbeat or change would wait
    sent = _reasons(policy, lambda t: SendSnapshot(fallen=True), 2.0, t0=20.0)
    assert [r for _, r in sent] == ["urgent change", "fall repeat", "fall repeat"]
    assert policy.credit < 0.0                  # the copies did not cost credit beyond the change


def test_heartbeat_interval_follows_the_budget_left_over_the_time_left():
    def interval(budget, secs):
        policy = TeamSendPolicy(SendPolicyParams(max_silence=600.0))   # the pace alone
        sends, t = [], 0.0
        for _ in range(12000):            # 120 s
            t += 0.01
            if policy.step(t, _playing(budget, secs, first_half=False), SendSnapshot()):
                sends.append(t)
        return (sends[-1] - sends[2]) / (len(sends) - 3)
    rich, poor = interval(1000, 600), interval(250, 600)
    assert poor > 3.0 * rich
    p = SendPolicyParams(max_silence=600.0)
    # a field player's share of (left - reserve - floor) over the counted time left, heartbeat factor
    expected = p.heartbeat_factor / ((250 - 10 - 60) / (600 * 1.25) / (p.players - 1 + p.striker_weight))
    assert poor == pytest.approx(expected, rel=0.1)


def test_no_message_at_or_below_the_lag_floor_even_urgent():
    policy = TeamSendPolicy(SendPolicyParams(players=5, lag_floor_per_player=2))
    sent = [policy.step(0.5 * k, _playing(10), SendSnapshot(fallen=bool(k % 2))) for k in range(1, 100)]
    assert not any(sent)


def test_uncounted_states_and_no_budget_send_at_their_intervals():
    policy = TeamSendPolicy(SendPolicyParams(uncounted_interval=2.0, unbudgeted_interval=1.0))
    initial = GameView(state=GameState.INITIAL, message_budget=1200, have_packet=True)
    n = sum(policy.step(0.01 * k, initial, SendSnapshot()) for k in range(1, 1001))   # 10 s
    assert n == 5
    policy = TeamSendPolicy(SendPolicyParams(uncounted_interval=2.0, unbudgeted_interval=1.0))
    n = sum(policy.step(0.01 * k, GameInfo(), SendSnapshot()) for k in range(1, 1001))  # no packet
    assert n == 10


def test_reads_the_robot_game_info():
    policy = TeamSendPolicy()
    game = GameInfo(state=GameState.PLAYING, secs_remaining=300, message_budget=600, have_packet=True)
    assert policy.step(0.0, game, SendSnapshot())      # the first message goes out at once
    assert policy.rate > 0.0


def test_bad_parameters_name_the_field():
    with pytest.raises(SendPolicyError, match="min_gap"):
        SendPolicyParams(min_gap=-1.0)
    with pytest.raises(SendPolicyError, match="players"):
        SendPolicyParams(players=0)


def test_fixed_interval_policy_matches_todays_spacing():
    policy = FixedIntervalPolicy(5.5, phase=1.1)
    game = _playing(1000)
    sends = [0.01 * k for k in range(1, 2001) if policy.step(0.01 * k, game)]
    assert sends[0] == pytest.approx(1.1, abs=0.011)
    assert [round(b - a, 2) for a, b in zip(sends, sends[1:])] == [5.5, 5.5, 5.5]


def test_snapshot_from_the_behaviour_output_and_estimate():
    est = Estimate(fallen=True, ball=BallModel(valid=True, team=(1.0, 2.0)))
    snap = snapshot(TeamIntent(role="striker"), est, GameInfo(penalized=False))
    assert snap == SendSnapshot(role="striker", claims_striker=True, ball_valid=True, ball_team=(1.0, 2.0),
                                fallen=True, penalized=False)
    assert snapshot(TeamIntent(role="defender"), Estimate(), GameInfo(penalized=True)).ball_team is None


def test_a_claimant_refreshes_its_claim_and_everyone_breaks_a_long_silence_whatever_the_credit():
    p = SendPolicyParams(claim_refresh=3.5, max_silence=10.0)
    for snap, gap in ((SendSnapshot(role="striker", claims_striker=True), 3.5), (SendSnapshot(), 10.0)):
        policy = TeamSendPolicy(p)
        game = _playing(60, secs=600)             # a poor team: the pace alone is one a minute
        sent = [t for t, _ in _reasons(policy, lambda t: snap, 60.0, game=game)]
        gaps = [round(b - a, 2) for a, b in zip(sent, sent[1:])]
        assert gaps and max(gaps) <= gap + 0.011
    policy = TeamSendPolicy(p)                    # nothing above the reserve: no refresh either
    assert len(_reasons(policy, lambda t: SendSnapshot(role="striker", claims_striker=True), 30.0,
                        game=_playing(60 + 10, secs=600))) <= 2   # the first message and its repeat
