"""The field player's lazy debug values read, compare and pickle like the dict they stand for."""
import pickle

import msgspec

from behaviours.team.allocation import Allocation, MateView
from behaviours.team.debug_values import FieldValues
from robots.representations import Decision


def _values():
    alloc = Allocation(role="striker", claims_striker=True, claim_held=1.005, striker=3, best=3,
                       reason="holding")
    claimants = [MateView(number=4, time_to_ball=2.345, x=0.0, claims=True)]
    return FieldValues((1.23456, True, alloc, claimants, ("kick", "centre", False, [(1.0, -0.5)]),
                        [(0.3, 0.125)], "teammate 4: extra tag"))


WANT = {"time_to_ball": 1.235, "claims": True, "striker": 3, "best": 3, "yielded_to": 0,
        "reason": "holding", "claim_held": round(1.005, 2), "claimants": "4:%.2f" % 2.345,
        "skill": "kick", "shot": "centre", "carry": False, "opponents": "1.00,-0.50", "guard": "0.30,%.2f" % 0.125,
        "extra_error": "teammate 4: extra tag"}


def test_values_read_like_the_dict():
    v = _values()
    assert dict(v) == WANT and list(v) == list(WANT)
    assert v["reason"] == "holding" and v.get("missing", 7) == 7 and "guard" in v
    assert v == WANT and WANT == v and v != {**WANT, "best": 2}


def test_a_decision_with_lazy_values_equals_one_with_the_dict():
    assert Decision(role="striker", values=_values()) == Decision(role="striker", values=WANT)
    assert Decision(role="striker", values=_values()) != Decision(role="striker", values={**WANT, "claims": False})


def test_values_pickle_as_the_dict_and_encode():
    back = pickle.loads(pickle.dumps(_values()))
    assert type(back) is dict and back == WANT
    assert msgspec.msgpack.decode(msgspec.msgpack.encode(dict(_values()))) == WANT


def test_outside_playing_only_time_to_ball_and_claims():
    v = FieldValues((0.5, False, None, [], None, None, ""))
    assert dict(v) == {"time_to_ball": 0.5, "claims": False}
