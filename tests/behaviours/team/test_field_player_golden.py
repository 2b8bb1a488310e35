"""FieldPlayer.decide returns exactly the recorded outputs (motion, head, intent with its
extra bytes, decision with its values) on the recorded 5v5 blackboards under every game
variant, replayed through fresh behaviours after the recording's round trip through its
file (field_player_golden.py; across two trees it is run by hand with --write / --check)."""
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))   # field_player_golden.py

import field_player_golden as golden


@pytest.fixture(scope="module")
def GOLDEN(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("golden") / "field_player_golden.pickle.gz")
    # seed 3: its 1200 ticks hold a fall (test_recorded_streams_are_varied). Which seeds do
    # changes with the play: since the shot target's opponent-at-the-ball block and the
    # narrowed kick aim, seed 1's hold none; with the walk's ellipsoid clamp (not the
    # default) seeds 1, 2 and 6 of 1-7 do and seed 3 does not
    golden.save(golden.build(seed=3), path)
    return golden.load(path)


@pytest.mark.parametrize("variant", sorted(golden.variants()))
def test_field_player_outputs_equal_recorded(variant, GOLDEN):
    spec = golden.variants()[variant]
    recorded = GOLDEN["outputs"][variant]
    assert len(recorded) == len(GOLDEN["streams"]) >= 8
    compared = 0
    for stream, want in zip(GOLDEN["streams"], recorded):
        got = golden.replay(stream, spec)
        assert len(got) == len(want) >= 300
        for i, (g, w) in enumerate(zip(got, want)):
            assert g == w, f"{variant} robot {stream['team']}/{stream['number']} call {i}:\n got {g}\nwant {w}"
            compared += 1
    assert compared >= 2400


def test_recorded_streams_are_varied(GOLDEN):
    """The recording exercises teammates, every field role and the strike path."""
    boards = [item for s in GOLDEN["streams"] for kind, item in s["items"] if kind == "board"]
    assert sum(1 for b in boards if len(b.teammates) == 4) > 0.9 * len(boards)
    subs = {o.decision.sub_state for outs in GOLDEN["outputs"]["playing"] for o in outs}
    assert {"strike", "support", "defend", "search", "fallen"} <= subs


def test_goalie_outputs_equal_recorded(GOLDEN):
    """The goalie shares behaviours/skills/ (walkToPoint, Striker, head skills): its
    recorded outputs stay equal too."""
    streams, recorded = GOLDEN["goalie_streams"], GOLDEN["goalie_outputs"]
    assert len(streams) == 2
    for stream, want in zip(streams, recorded):
        got = golden.replay_goalie(stream)
        assert len(got) == len(want) >= 300
        for i, (g, w) in enumerate(zip(got, want)):
            assert g == w, f"goalie {stream['team']}/{stream['number']} call {i}:\n got {g}\nwant {w}"
    subs = {o.decision.sub_state for outs in recorded for o in outs}
    assert len(subs) >= 2
