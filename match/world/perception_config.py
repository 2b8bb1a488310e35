"""The simulated cameras' settings: the perception level and one table of detection noise
(range, detection probability, angle noise, false positives per kind of percept), motion
blur, the ball's apparent size, team colours, the line and circle sampling
(match/world/cameras.py)."""
from __future__ import annotations

from dataclasses import dataclass

PERCEPTION_LEVELS = ("simulated", "perfect")  # the cameras: noisy percepts, or the noise-free truth in view
TEAM_COLOUR_RANGE = 2.0  # m; seed 5.4.1: the robot filter is accurate up to 2 meters


class PerceptionConfigError(ValueError):
    """A perception config field with a bad value: names the field, value and what is allowed."""


@dataclass(frozen=True)
class DetectionNoise:
    """One row of the noise table."""
    max_range: float            # m, ground distance from the camera
    near_range: float           # m, detection probability is p_near up to here ...
    p_near: float
    p_at_max: float             # ... and falls linearly to this at max_range
    angle_std: float            # rad, at 0 m
    angle_std_per_metre: float  # rad per m of distance
    false_positive_rate: float  # per camera image


@dataclass(frozen=True)
class PerceptionConfig:
    level: str = "simulated"
    #                              range near  p_near p_max  angle  per_m  fp/image
    ball: DetectionNoise = DetectionNoise(6.0, 2.0, 0.95, 0.40, 0.004, 0.0015, 0.005)
    post: DetectionNoise = DetectionNoise(8.0, 3.0, 0.90, 0.40, 0.004, 0.0010, 0.003)
    point: DetectionNoise = DetectionNoise(5.0, 2.0, 0.85, 0.30, 0.005, 0.0015, 0.005)  # L/T/X, marks
    circle: DetectionNoise = DetectionNoise(5.0, 2.5, 0.90, 0.40, 0.006, 0.0015, 0.002)
    segment: DetectionNoise = DetectionNoise(5.0, 2.5, 0.90, 0.50, 0.004, 0.0015, 0.005)
    robot: DetectionNoise = DetectionNoise(5.0, 2.0, 0.90, 0.40, 0.006, 0.0020, 0.005)
    blur_std_per_rad_s: float = 0.01       # rad of angle noise per rad/s of camera rotation
    blur_miss_per_rad_s: float = 0.15      # detection probability lost per rad/s
    ball_size_rel_std: float = 0.05        # relative noise of the ball's apparent radius
    team_range: float = TEAM_COLOUR_RANGE
    team_misclassification: float = 0.05
    segment_spacing: float = 0.15          # m between the samples a line is checked at
    segment_min_length: float = 0.3        # m, shorter visible pieces are not reported
    circle_samples: int = 24
    circle_min_visible: int = 6            # samples of the centre circle in view to detect it
    occlusion_tolerance: float = 0.05      # m

    def __post_init__(self) -> None:
        if self.level not in PERCEPTION_LEVELS:
            raise PerceptionConfigError(
                f"perception level: {self.level!r}; allowed: {', '.join(PERCEPTION_LEVELS)}")
        for name in ("ball", "post", "point", "circle", "segment", "robot"):
            row = getattr(self, name)
            for f in ("p_near", "p_at_max", "false_positive_rate"):
                v = getattr(row, f)
                if not 0.0 <= v <= 1.0:
                    raise PerceptionConfigError(f"perception {name}.{f}: {v!r}; allowed: 0..1")
            if not 0.0 < row.near_range <= row.max_range:
                raise PerceptionConfigError(
                    f"perception {name}.near_range: {row.near_range!r}; allowed: 0 < near_range <= max_range ({row.max_range})")

    @property
    def perfect(self) -> bool:
        return self.level == "perfect"
