"""lostScanSkill (seed 5.2: "turns left and right slowly and scan for near field
features"): the body turns on the spot, left then right, while the head sweeps low for
the lines close to the robot. Pure in the time since the scan began."""
from __future__ import annotations

from dataclasses import dataclass

from behaviours.skills.head import HEAD, HeadSkillParams, sweep
from robots.motion.request import MotionRequest
from robots.representations import HeadRequest


@dataclass(frozen=True)
class LostScanParams:
    turn: float = 0.35                # rad/s, slow (the walk turns up to 1.75 rad/s)
    turn_time: float = 3.0            # s each way (about 60 deg)
    head_yaw: float = 1.0             # rad, the head sweep's half range
    head_pitch: float = 0.45          # rad down: lines 0.5-1.5 m away fill the top camera
    head_speed: float = 1.0           # rad/s (blur, behaviours.skills.head)


LOST_SCAN = LostScanParams()


def lost_scan_skill(elapsed: float, params: LostScanParams = LOST_SCAN,
                    head: HeadSkillParams = HEAD) -> tuple[MotionRequest, HeadRequest]:
    """Body: left for turn_time/2 first (so the scan is centred on the start heading),
    then right for turn_time, left for turn_time, ...; head: a low sweep."""
    p = params
    phase = (elapsed + 0.5 * p.turn_time) % (2.0 * p.turn_time)
    turn = p.turn if phase < p.turn_time else -p.turn
    return (MotionRequest(kind="walk", walk=(0.0, 0.0, turn)),
            sweep(elapsed, p.head_yaw, p.head_pitch, p.head_speed, head))
