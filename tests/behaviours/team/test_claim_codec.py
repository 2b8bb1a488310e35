import math

import pytest

from behaviours.team.claim_codec import (SIZE, ClaimCodecError, TeamClaim, decode_claim, encode_claim,
                                         read_claim)
from robots.comm import team_message
from robots.comm.team_message import MAX_EXTRA_BYTES, TeamMessage


def test_round_trip_within_the_units():
    claim = TeamClaim(claims_striker=True, strength=3.456, held=12.3, kick_target_team=(4.5, -0.42))
    back = decode_claim(encode_claim(claim))
    assert back.claims_striker is True
    assert back.strength == pytest.approx(3.46, abs=0.005)
    assert back.held == pytest.approx(12.3, abs=0.005)
    assert back.kick_target_team == pytest.approx((4.5, -0.42), abs=0.0005)


def test_ball_in_goal_area_flag():
    assert decode_claim(encode_claim(TeamClaim(ball_in_own_goal_area=True))).ball_in_own_goal_area
    assert not decode_claim(encode_claim(TeamClaim())).ball_in_own_goal_area


def test_unknown_strength_no_target_and_saturation():
    back = decode_claim(encode_claim(TeamClaim(strength=math.inf, held=1e5)))
    assert back.claims_striker is False and back.strength == math.inf
    assert back.kick_target_team is None and back.held == pytest.approx(655.34)


def test_fits_the_message_and_survives_its_codec():
    extra = encode_claim(TeamClaim(claims_striker=True, strength=1.0))
    assert len(extra) == SIZE <= MAX_EXTRA_BYTES
    msg = team_message.decode(team_message.encode(TeamMessage(player_number=3, team_number=5, extra=extra)))
    assert decode_claim(msg.extra).claims_striker


@pytest.mark.parametrize("bad, field", [
    (b"", "length"), (b"T\x01", "length"), (b"X" + bytes(SIZE - 1), "tag"),
    (b"T\x02" + bytes(SIZE - 2), "version"), (b"T\x01\x80" + bytes(SIZE - 3), "flags"),
    (b"T\x01\x00\x00\x00\xff\xff\x00\x00\x00\x00", "held"),
])
def test_malformed_bytes_name_the_field(bad, field):
    with pytest.raises(ClaimCodecError, match=field):
        decode_claim(bad)
    claim, why = read_claim(bad)
    assert claim is None and (why == "no extra" if not bad else field in why)


def test_values_the_layout_cannot_carry_are_refused():
    with pytest.raises(ClaimCodecError, match="strength"):
        encode_claim(TeamClaim(strength=float("nan")))
    with pytest.raises(ClaimCodecError, match="kick_target_team.x"):
        encode_claim(TeamClaim(kick_target_team=(40.0, 0.0)))
    with pytest.raises(ClaimCodecError, match="held"):
        encode_claim(TeamClaim(held=-1.0))


def test_a_lazy_extra_encodes_once_when_asked_and_stands_for_its_bytes():
    import pickle
    from behaviours.team.claim_codec import LazyExtra, encode_claim_fields
    calls = []

    def encode(*args):
        calls.append(args)
        return encode_claim_fields(*args)
    extra = LazyExtra(encode, (True, 1.25, 0.5, (4.5, 0.0), False))
    assert calls == []                                    # nothing encoded until asked
    want = encode_claim_fields(True, 1.25, 0.5, (4.5, 0.0), False)
    assert bytes(extra) == want and extra == want and want == extra and len(extra) == len(want)
    assert extra != encode_claim_fields(False, 1.25, 0.5, (4.5, 0.0), False)
    assert read_claim(extra)[0] == read_claim(want)[0] and read_claim(want)[0].claims_striker
    back = pickle.loads(pickle.dumps(extra))
    assert type(back) is bytes and back == want
    assert len(calls) == 1                                # encoded once, kept
