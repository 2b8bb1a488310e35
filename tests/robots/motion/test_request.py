"""A MotionRequest is checked when made: a bad walk command names the field and what is allowed."""
import math

import pytest

from robots.motion.request import MotionRequest, MotionRequestError


@pytest.mark.parametrize("walk", [(math.nan, 0.0, 0.0), (0.0, math.inf, 0.0), (0.0, 0.0, -10.5), (0.1, 0.2)])
def test_a_walk_that_is_not_three_finite_small_values_is_refused(walk):
    with pytest.raises(MotionRequestError, match="walk: .*allowed: 3 finite values"):
        MotionRequest("walk", walk)


def test_a_walk_within_the_limits_is_kept():
    r = MotionRequest("walk", (10.0, -10.0, 0.5), 0.8)
    assert (r.kind, r.walk, r.speed) == ("walk", (10.0, -10.0, 0.5), 0.8)
