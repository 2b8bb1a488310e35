"""What each robot's hardware reports: the world's true readings with sensor noise
(match/world/sensor_noise.py) and, on camera frames (every CAMERA_EVERY_TICKS-th tick, phased per robot),
the percepts of its cameras (match/world/cameras.py). A callable rid -> SensorFrame, the
world server's sensor source; a StageTimer (robots/stage_timer.py) times the cameras and the
noise ("world.cameras", "world.sensor_noise", as `python -m match.bench stack` reports them)."""
from __future__ import annotations

from msgspec.structs import replace

from match.world.cameras import Cameras
from match.world.perception_config import PerceptionConfig
from match.world.ids import RobotId
from match.world.sensor_noise import SensorNoise, SensorNoiseConfig
from robots.interface import SensorFrame, is_camera_tick
from robots.stage_timer import StageTimer


class RobotSenses:
    def __init__(self, world, seed: int, perception: PerceptionConfig = PerceptionConfig(),
                 noise: SensorNoiseConfig | None = None, timer: StageTimer | None = None) -> None:
        self.world = world
        self.timer = timer
        if noise is None:
            noise = SensorNoiseConfig(level=perception.level)
        self.cameras = Cameras(world, seed, perception)
        self.noise = {rid: SensorNoise(rid, seed, noise) for rid in world.robot_ids}

    def __call__(self, rid: RobotId) -> SensorFrame:
        timer = self.timer
        frame = self.world.sensor_frame(rid)
        if is_camera_tick(self.world.tick, rid.team, rid.number):
            t = timer.start() if timer is not None else 0.0
            percepts = self.cameras.percepts(rid)
            if timer is not None:
                timer.stop("world.cameras", t)
            frame = replace(frame, camera_pose_valid=True, percepts=percepts)
        t = timer.start() if timer is not None else 0.0
        frame = self.noise[rid].apply(frame)
        if timer is not None:
            timer.stop("world.sensor_noise", t)
        return frame
