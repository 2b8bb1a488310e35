"""Physical constants and unit conversions the whole project shares (SI units)."""
from __future__ import annotations

import math

GRAVITY = 9.81            # m/s^2, the standard gravity as the world's physics uses it
ROLLING_DECELERATION = 0.4  # m/s^2, the carpet's default for the ball (seed 5.7.1: about 400 mm/s^2)
DEG = math.pi / 180.0     # rad in one degree: `20.0 * DEG`
