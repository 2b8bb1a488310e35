"""The head joints: a behaviour's HeadRequest turned into HeadYaw/HeadPitch targets each
tick, moved toward the request at most at its speed and kept inside the joint limits, so a
jump in the request never swings the camera faster than the behaviour asked."""
from __future__ import annotations

from robots.nao.joints import JOINT_INDEX, JOINTS
from robots.representations import HeadRequest

HEAD_YAW = JOINT_INDEX["HeadYaw"]
HEAD_PITCH = JOINT_INDEX["HeadPitch"]
_YAW, _PITCH = JOINTS[HEAD_YAW], JOINTS[HEAD_PITCH]


def _clip(v: float, lo: float, hi: float) -> float:
    return lo if v < lo else hi if v > hi else v


class HeadController:
    def __init__(self) -> None:
        self.angles: tuple[float, float] | None = None   # the last commanded (yaw, pitch)

    def reset(self) -> None:
        self.angles = None

    def step(self, request: HeadRequest | None, measured: tuple[float, float], dt: float
             ) -> tuple[float, float] | None:
        """The head targets this tick, or None (no request: the motion's own head angles).
        Starts from the measured angles after a pause in requests."""
        if request is None:
            self.angles = None
            return None
        yaw0, pitch0 = self.angles if self.angles is not None else measured
        yaw = _clip(request.yaw, _YAW.lower, _YAW.upper)
        pitch = _clip(request.pitch, _PITCH.lower, _PITCH.upper)
        limit = max(0.0, request.speed) * dt
        yaw = yaw0 + _clip(yaw - yaw0, -limit, limit)
        pitch = pitch0 + _clip(pitch - pitch0, -limit, limit)
        self.angles = (yaw, pitch)
        return self.angles
