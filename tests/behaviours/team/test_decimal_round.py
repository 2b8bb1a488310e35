"""decimal_round gives exactly what the built-ins give (the debug values must not change)."""
import math
import random

from behaviours.team.decimal_round import format_places, round_places

# ties and near-ties in binary and decimal, signed zeros, large and non-finite values
SPECIAL = [0.0, -0.0, 0.0005, 0.0015, -0.0005, 0.005, 0.015, -0.005, 0.125, 0.375, 2.675, 1.005,
           -0.001, -0.0001, 999.9995, 119.9995, 5e-7, -5e-7, 1e5, 1e9, -1e9, 1e300,
           math.inf, -math.inf]


def _values():
    rng = random.Random(20261221)
    values = list(SPECIAL)
    for _ in range(20000):
        values.append(rng.uniform(-200.0, 200.0))
        values.append(rng.randint(-200000, 200000) / 1000.0 + rng.choice((0.0, 0.0005, -0.0005, 5e-7)))
        values.append(rng.randint(-20000, 20000) / 100.0 + rng.choice((0.0, 0.005, -0.005)))
        values.append(rng.uniform(-0.02, 0.02))
    return values


def test_round_places_is_the_builtin_round_sign_of_zero_included():
    for x in _values():
        for places in (0, 1, 2, 3, 6):
            got, want = round_places(x, places), round(x, places)
            assert got == want and math.copysign(1.0, got) == math.copysign(1.0, want), (x, places, got, want)
    assert math.isnan(round_places(math.nan, 3))


def test_format_places_is_the_percent_f_text():
    for x in _values() + [math.nan]:
        for places in (1, 2, 3, 6):
            assert format_places(x, places) == "%.*f" % (places, x), (x, places)
    assert format_places(-0.001, 2) == "-0.00"
    assert format_places(0.125, 2) == "0.12"        # the exact binary value is a tie: to even
