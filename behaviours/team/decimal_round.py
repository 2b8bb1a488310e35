"""round(x, places) and "%.{places}f" % x for the debug values built on every camera frame,
without the decimal conversion (dtoa) and the formatting machinery that the built-ins use:
on a robot the behaviour's code is cold at every call, and those are among the dearest
paths it touches.

x * 10**places rounded to an integer (round half even, as the built-in) and divided back
by 10**places is the same double as round(x, places): the division of an exact integer by
an exact power of ten is correctly rounded, so it gives the double nearest to the decimal,
which is what the built-in returns. The integer is right unless the product lies within a
hair of a half (a tie, or a product that the multiplication rounded across one): there,
and for large or non-finite x, the built-in decides. The text is that integer's digits
with the point put in, and the sign of x ("%.2f" % -0.001 is "-0.00").
"""
from __future__ import annotations

import math

_SCALES = {places: 10.0 ** places for places in range(7)}
_TIE_BAND = 0.5 - 1e-6     # |x * scale - integer| beyond this: the built-in rounds
_LIMIT = 1e6               # |x * scale| below this the product's error is under 2e-10


def round_places(x: float, places: int) -> float:
    """round(x, places) for a float x and 0 <= places <= 6: the same value, sign of zero
    included."""
    scale = _SCALES[places]
    y = x * scale
    if -_LIMIT < y < _LIMIT:               # False for NaN
        n = round(y)
        if -_TIE_BAND < y - n < _TIE_BAND:
            return n / scale if n else math.copysign(0.0, x)
    return round(x, places)


def format_places(x: float, places: int) -> str:
    """"%.{places}f" % x for a float x and 1 <= places <= 6: the same text."""
    scale = _SCALES[places]
    y = x * scale
    if -_LIMIT < y < _LIMIT:               # False for NaN
        n = round(y)
        if -_TIE_BAND < y - n < _TIE_BAND:
            digits = str(n if n >= 0 else -n).zfill(places + 1)
            sign = "-" if n < 0 or (n == 0 and math.copysign(1.0, x) < 0.0) else ""
            return sign + digits[:-places] + "." + digits[-places:]
    return "%.*f" % (places, x)
