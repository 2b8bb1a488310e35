"""Today's FieldPlayer gives exactly the outputs an older tree gave (frozen in
data/field_player_frozen.msgpack.gz by field_player_frozen.py --write on 4bbdfad): motion,
head, intent with its extra bytes and decision with its debug values, on 100 mid-match calls
of each of the 8 field players of a recorded 5v5, under open play, a fixed supporter and
their kick-in. Code changes meant to be pure (speed) must keep this test passing; a change
meant to alter decisions refreshes the file on its own tree (and says so)."""
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))   # field_player_frozen.py, field_player_golden.py

import field_player_frozen as frozen
import field_player_golden as golden


@pytest.fixture(scope="module")
def STREAMS():
    return frozen.load()


@pytest.mark.parametrize("variant", frozen.VARIANTS)
def test_outputs_equal_the_frozen_ones(variant, STREAMS):
    compared = 0
    for stream in STREAMS:
        want = stream["outputs"][variant]
        got = golden.replay(stream, golden.variants()[variant])
        assert len(got) == len(want) == frozen.BOARDS
        for i, (g, w) in enumerate(zip(got, want)):
            assert g == w, f"{variant} robot {stream['team']}/{stream['number']} call {i}:\n got {g}\nwant {w}"
            compared += 1
    assert compared == 8 * frozen.BOARDS


def test_frozen_calls_cover_the_field_roles(STREAMS):
    """The slice holds defenders, supporters and strikers, with teammates heard."""
    subs = {o.decision.sub_state for s in STREAMS for o in s["outputs"]["playing"]}
    assert {"defend", "support", "strike"} <= subs
    boards = [item for s in STREAMS for kind, item in s["items"] if kind == "board"]
    assert sum(1 for b in boards if len(b.teammates) == 4) > 0.9 * len(boards)
