"""The robot filter figures' track error: radial and lateral to the observer, and the
change of the robot's distance to the ball."""
import pytest

from match.recording.robot_filter_figures import _error_figures, _track_error


def test_a_track_beyond_the_robot_is_a_positive_radial_error():
    # observer at the origin, robot 1 m ahead on x, track 0.06 m farther and 0.02 m left
    radial, lateral, size, to_ball = _track_error((1.06, 0.02), (1.0, 0.0), (0.0, 0.0), (0.8, 0.0))
    assert radial == pytest.approx(0.06) and lateral == pytest.approx(0.02)
    assert size == pytest.approx((0.06 ** 2 + 0.02 ** 2) ** 0.5)
    assert to_ball == pytest.approx(((0.26 ** 2 + 0.02 ** 2) ** 0.5) - 0.2)


def test_lateral_is_to_the_observers_left_whatever_the_bearing():
    # robot straight to the observer's left (+y): a track at smaller x is to its left
    radial, lateral, _, _ = _track_error((-0.05, 2.0), (0.0, 2.0), (0.0, 0.0), (0.0, 0.0))
    assert radial == pytest.approx(0.0, abs=1e-12) and lateral == pytest.approx(0.05)


def test_figures_are_means_and_medians():
    out = _error_figures([(0.1, 0.0, 0.1, 0.05), (0.3, 0.0, 0.3, 0.1), (0.2, 0.0, 0.2, 0.0)])
    assert out["samples"] == 3
    assert out["radial_mean_m"] == pytest.approx(0.2) and out["radial_median_m"] == pytest.approx(0.2)
    assert out["to_ball_median_m"] == pytest.approx(0.05)
    assert _error_figures([]) == {"samples": 0}
