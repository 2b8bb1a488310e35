"""Physical constants and unit conversions the whole project shares (SI units)."""
from __future__ import annotations

import math

GRAVITY = 9.81            # m/s^2, the standard gravity as the world's physics uses it
DEG = math.pi / 180.0     # rad in one degree: `20.0 * DEG`
