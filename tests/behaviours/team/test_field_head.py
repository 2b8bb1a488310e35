from behaviours.team.field_head import LOCALISE, TRACK_BALL, FieldHeadAction, FieldHeadParams

CALM = dict(lost=False, ball_seen=True, balls_visible_to_team=3, enemy_ball_distance=5.0,
            striker_near_ball=False, ball_on_our_side=False)


def test_quick_conditions_of_seed_5_8():
    h = FieldHeadAction()
    assert h.choose(**{**CALM, "lost": True}) == LOCALISE
    assert h.choose(**{**CALM, "ball_seen": False}) == TRACK_BALL
    assert h.choose(**{**CALM, "balls_visible_to_team": 1}) == TRACK_BALL
    assert h.choose(**{**CALM, "enemy_ball_distance": 0.5}) == TRACK_BALL
    assert h.choose(**{**CALM, "striker_near_ball": True}) == TRACK_BALL


def test_localise_window_after_the_delay_halved_on_our_side():
    p = FieldHeadParams(cycle_frames=300, localise_frames=60, start_delay_frames=120)
    for our_side, window in ((False, 60), (True, 30)):
        h = FieldHeadAction(p)
        actions = [h.choose(**{**CALM, "ball_on_our_side": our_side}) for _ in range(300)]
        assert actions[:120] == [TRACK_BALL] * 120
        assert actions[120:120 + window] == [LOCALISE] * window
        assert actions.count(LOCALISE) == window


def test_a_reason_to_track_restarts_the_cycle():
    h = FieldHeadAction()
    for _ in range(125):
        h.choose(**CALM)
    assert h.choose(**CALM) == LOCALISE
    h.choose(**{**CALM, "ball_seen": False})
    assert h.choose(**CALM) == TRACK_BALL
