"""Which head action a field player takes: the seed's track-versus-localise scheme (5.8,
getHeadAction, written for the goalie) with field-player numbers. The scheme picks the
action's name; the head angles for it come from the head policy (behaviours/team/seam.py
HeadPolicy, the shared behaviours/head_action.py once it is plugged in).

1. lost -> localise; own ball not seen -> track ball; fewer than 2 robots of the team see
   the ball -> track ball (seed 5.8 step 1).
2. an opponent within `enemy_near_ball` of the ball -> track ball (seed 5.8 step 2: 900 mm);
   a field player's addition: the striker within `striker_track_distance` of the ball
   tracks it.
3. otherwise a localise window of `localise_frames` out of every `cycle_frames` behaviour
   frames, starting `start_delay_frames` into the cycle (seed: 60 of 600 at 30 fps, from the
   120th; halved with the ball in the own half). The field player localises more often than
   the goalie (it walks further and has no goal box to anchor it): 60 of 300.

Frames are behaviour calls (camera frames, 33.3 Hz here against the seed's 30 fps: the
seed's cycle counts are kept, so its 20 s cycle is 18 s here).
"""
from __future__ import annotations

from dataclasses import dataclass

TRACK_BALL, LOCALISE = "track_ball", "localise"


@dataclass(frozen=True)
class FieldHeadParams:
    cycle_frames: int = 300          # seed 5.8: 600 for the goalie
    localise_frames: int = 60        # seed 5.8: 60
    start_delay_frames: int = 120    # seed 5.8: 120 (4 s at 30 fps)
    enemy_near_ball: float = 0.90    # m, seed 5.8: 900 mm
    min_team_seeing: int = 2         # seed 5.8: ballsVisibleToTeam < 2 -> track


class FieldHeadAction:
    """The head action's name for one behaviour frame; `frames` counts the seed's
    localiseMeter."""

    def __init__(self, params: FieldHeadParams = FieldHeadParams()) -> None:
        self.params = params
        self.meter = 0

    def choose(self, lost: bool, ball_seen: bool, balls_visible_to_team: int,
               enemy_ball_distance: float, striker_near_ball: bool, ball_on_our_side: bool) -> str:
        """Positional or by keyword (the field player passes them positionally: no
        keyword matching on every frame)."""
        p = self.params
        if lost:
            self.meter = 0
            return LOCALISE
        if not ball_seen or balls_visible_to_team < p.min_team_seeing \
                or enemy_ball_distance < p.enemy_near_ball or striker_near_ball:
            self.meter = 0
            return TRACK_BALL
        self.meter += 1
        if self.meter > p.cycle_frames:
            self.meter = 0
        window = p.localise_frames // 2 if ball_on_our_side else p.localise_frames
        if p.start_delay_frames < self.meter <= p.start_delay_frames + window:
            return LOCALISE
        return TRACK_BALL
