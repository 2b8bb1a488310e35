"""Thread CPU time per pipeline stage, by wrapping bound methods: where a robot's tick
goes, measured in the process that runs it (match.bench stack, `spl-match robot
--stage-times`). Thread CPU time, so other work on the machine inflates it less than
wall time would."""
from __future__ import annotations

import collections
import time

# (label, path from the RobotRuntime to the object, method) of the full stack's stages
STAGES = (
    ("body_state", "sensing.body_estimator", "step"),
    ("localisation.predict", "sensing.localisation", "predict"),
    ("localisation.update", "sensing.localisation", "update"),
    ("projection.camera_poses", "sensing.projector", "camera_poses"),
    ("projection.project", "sensing.projector", "project_with"),
    ("ball_filter", "sensing.ball_filter", "step"),
    ("robot_filter", "sensing.robot_filter", "step"),
    ("team_ball", "sensing.team_ball_fusion", "step"),
    ("sensing_total", "sensing", "step"),
    ("behaviour", "behaviour", "decide"),
    ("motion", "motion", "step"),
)


class StageClock:
    """Thread CPU seconds and calls per label."""

    def __init__(self) -> None:
        self.seconds: collections.Counter = collections.Counter()
        self.calls: collections.Counter = collections.Counter()

    def wrap(self, obj, name: str, label: str) -> None:
        f = getattr(obj, name)

        def timed(*args, **kwargs):
            t = time.thread_time()
            try:
                return f(*args, **kwargs)
            finally:
                self.seconds[label] += time.thread_time() - t
                self.calls[label] += 1
        setattr(obj, name, timed)

    def wrap_runtime(self, runtime) -> None:
        """Every stage of STAGES that this runtime has (the stand-only stack has few)."""
        for label, path, method in STAGES:
            obj = runtime
            for part in (path.split(".") if path else ()):
                obj = getattr(obj, part, None)
            if obj is not None and hasattr(obj, method):
                self.wrap(obj, method, label)

    def table(self, ticks: int) -> dict:
        """Per label: ms per tick (over `ticks`), ms per call and calls, costliest first."""
        ticks = max(1, ticks)
        return {label: {"ms_per_tick": round(1000.0 * self.seconds[label] / ticks, 4),
                        "ms_per_call": round(1000.0 * self.seconds[label] / max(1, self.calls[label]), 4),
                        "calls": self.calls[label]}
                for label in sorted(self.seconds, key=lambda k: -self.seconds[k])}
