"""Ball out: the set play it gives (kick-in, goal kick, corner kick; the 2012 throw-in)
and the ball placed for it. In the shoot-out it ends the shot."""
from __future__ import annotations

from typing import TYPE_CHECKING

from field import zones
from gamecontroller import actions as a
from gamecontroller.game import Phase, SetPlayKind
from gamecontroller.referee_view import RefereeView, parse_robot_key

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, view: RefereeView) -> None:
    dims = ref.rules.field
    out = zones.ball_out(dims, view.ball_position, ref.prev_ball)
    if out is None:
        return
    if ref.game.phase == Phase.PENALTY_SHOOTOUT:
        ref.apply(a.FinishPenaltyShot(), "penalty shot: ball out")
        return
    toucher = ref.last_touch
    kicker_pos = None   # the 2012 throw-in also measures "one meter back" from the kicker
    if toucher is not None:
        touch_team = parse_robot_key(toucher)[0]
        if toucher in ref.robots:
            kicker_pos = ref.robots[toucher].pose_field[:2]
    else:   # nobody seen touching it: count it as the attackers' towards that end
        end_sign = out.goal_sign or (1 if out.crossing_field[0] >= 0 else -1)
        touch_team = 0 if ref.own_sign(0) != end_sign else 1
    restart = zones.ball_restart(dims, out, ref.own_sign(touch_team), kicker_pos)
    awarded = 1 - touch_team
    reason = f"ball out over {out.line.value}, last touched by team {touch_team}"
    if restart.set_play == zones.SetPlay.THROW_IN:
        ref.place_ball(restart.ball_field, f"throw-in: {reason}")
        ref.event("throw_in", reason, {"team": awarded})
    else:
        kind = {zones.SetPlay.KICK_IN: SetPlayKind.KICK_IN,
                zones.SetPlay.GOAL_KICK: SetPlayKind.GOAL_KICK,
                zones.SetPlay.CORNER_KICK: SetPlayKind.CORNER_KICK}[restart.set_play]
        if ref.game.set_play != SetPlayKind.NONE and ref.game.kicking_team == awarded:
            ref.apply(a.FinishSetPlay(), "set play ball went out")
        ref.apply(a.StartSetPlay(kind, awarded), f"{kind.value}: {reason}")
        ref.place_ball(restart.ball_field, f"{kind.value} for team {awarded}")
        ref.set_play_ball = restart.ball_field
    ref.last_touch = None
