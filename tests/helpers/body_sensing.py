"""A sensing stage for RobotRuntime tests: the body-state estimator (IMU filters, fall
state, CoP) and nothing else, so pose and ball stay unknown."""
from __future__ import annotations

from robots.interface import SensorFrame
from robots.representations import Estimate
from robots.sensing.body_state import BodyStateEstimator


class BodySensing:
    def __init__(self) -> None:
        self.body = BodyStateEstimator()

    def step(self, sensor: SensorFrame, odometry_delta: tuple[float, float, float], dt: float) -> Estimate:
        body = self.body.step(sensor, dt)
        return Estimate(body=body, fallen=body.fallen)

    def on_event(self, event) -> None:
        """No localisation or team ball: game events change nothing."""

    def on_teammate(self, message, sim_time: float) -> None:
        """No team ball: teammates' messages change nothing."""
