"""Property tests: the decoders never crash, valid packets always round-trip."""
from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from gamecontroller.wire import (KICKING_TEAM_NONE, MAX_NUM_PLAYERS, CompetitionPhase,
                                 CompetitionType, GameControlData, GameControlReturnData,
                                 GamePhase, GameState, PacketError, Penalty, RejectCounter,
                                 RobotInfo, SetPlay, TeamColour, TeamInfo, decode_counted,
                                 decode_game_control_data, decode_return_data,
                                 encode_game_control_data, encode_return_data)

u8 = st.integers(0, 255)
robot = st.builds(RobotInfo, st.sampled_from(list(Penalty)), u8)
team = st.builds(TeamInfo, team_number=st.integers(0, 254),
                 field_player_colour=st.sampled_from(list(TeamColour)),
                 goalkeeper_colour=st.sampled_from(list(TeamColour)),
                 goalkeeper=st.integers(0, MAX_NUM_PLAYERS), score=u8, penalty_shot=u8,
                 single_shots=st.integers(0, 0xFFFF), message_budget=st.integers(0, 0xFFFF),
                 players=st.tuples(*[robot] * MAX_NUM_PLAYERS))


@st.composite
def control_packets(draw):
    teams = draw(st.tuples(team, team))
    kicking = draw(st.sampled_from([KICKING_TEAM_NONE, teams[0].team_number,
                                    teams[1].team_number]))
    return GameControlData(
        packet_number=draw(u8), players_per_team=draw(st.integers(0, MAX_NUM_PLAYERS)),
        competition_phase=draw(st.sampled_from(list(CompetitionPhase))),
        competition_type=draw(st.sampled_from(list(CompetitionType))),
        game_phase=draw(st.sampled_from(list(GamePhase))),
        state=draw(st.sampled_from(list(GameState))), set_play=draw(st.sampled_from(list(SetPlay))),
        first_half=draw(st.booleans()), kicking_team=kicking,
        secs_remaining=draw(st.integers(-32768, 32767)),
        secondary_time=draw(st.integers(-32768, 32767)), teams=teams)


f32 = st.floats(width=32, allow_nan=False)
return_packets = st.builds(GameControlReturnData, player_num=st.integers(1, MAX_NUM_PLAYERS),
                           team_num=u8, fallen=st.booleans(), pose=st.tuples(f32, f32, f32),
                           ball_age=f32, ball=st.tuples(f32, f32))


@settings(max_examples=200, deadline=None)
@given(control_packets())
def test_valid_control_packets_round_trip(packet):
    assert decode_game_control_data(encode_game_control_data(packet)) == packet


@settings(max_examples=200, deadline=None)
@given(return_packets)
def test_valid_return_packets_round_trip(packet):
    assert decode_return_data(encode_return_data(packet)) == packet


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=200))
def test_random_bytes_never_crash_the_decoders(data):
    counter = RejectCounter()
    for decoder in (decode_game_control_data, decode_return_data):
        result = decode_counted(decoder, data, counter)
        assert result is None or result.__class__.__name__ in (
            "GameControlData", "GameControlReturnData")
    assert counter.accepted + counter.rejected == 2


def _corrupted(encode, decode, packet, index: int, value: int):
    """(bytes, decoded packet or None, PacketError or None) of `packet` with byte `index` set."""
    data = bytearray(encode(packet))
    data[index] = value
    try:
        return bytes(data), decode(bytes(data)), None
    except PacketError as err:
        return bytes(data), None, err


@settings(max_examples=300, deadline=None)
@given(control_packets(), st.integers(0, 117), u8)
def test_one_corrupted_byte_is_decoded_or_rejected_with_a_field(packet, index, value):
    data, decoded, err = _corrupted(encode_game_control_data, decode_game_control_data, packet, index, value)
    if err is not None:
        assert err.field and "allowed" in str(err)
    else:
        assert encode_game_control_data(decoded) == data


@settings(max_examples=200, deadline=None)
@given(return_packets, st.integers(0, 31), u8)
def test_one_corrupted_return_byte_is_decoded_or_rejected(packet, index, value):
    _, decoded, err = _corrupted(encode_return_data, decode_return_data, packet, index, value)
    if err is not None:
        assert err.field
    else:
        assert decoded.player_num in range(1, MAX_NUM_PLAYERS + 1)
