"""The referee's judges, one foul or game event per module. Each module has one
`judge(ref, ...)` that reads the world's view and the referee's memory (`Referee`:
`track`, `penalized`, `last_touch`, ...) and acts through the referee (`penalize`,
`apply`, `place_ball`, `place_robot`, `event`). `Referee._judge` calls them in the order
a head referee and assistants watch for them, each in the game states it applies to.

| module | judges | penalty or action |
|---|---|---|
| request_for_pickup | a dead robot process | REQUEST_FOR_PICKUP |
| penalty_over | penalty time served | UnpenalizePlayer |
| goal | ball in a goal | ScoreGoal |
| ball_out | ball over a line | StartSetPlay, ball placement (throw-in in 2012) |
| penalty_shot_over | shoot-out: ball stopped after the kick | FinishPenaltyShot |
| set_play_over | ball moved clearly by the kicking team | FinishSetPlay |
| illegal_defender | too many defenders in the goal area | ILLEGAL_POSITION |
| free_kick_encroachment | a defender near the ball at a free kick | ILLEGAL_POSITION |
| motion_in_standby | a robot walking before the ready signal | ILLEGAL_MOTION_IN_STANDBY (team) |
| ready_over | every robot in position: "set" early | WaitForSetPlay |
| motion_in_set | a robot moving in SET | ILLEGAL_MOTION_IN_SET, put back |
| kick_off_position | positions at a kick-off's SET | ILLEGAL_POSITION |
| leaving_the_field | a robot off the carpet | LEAVING_THE_FIELD |
| inactive_player | fallen too long, or no motion at all | INACTIVE_PLAYER |
| pushing | moving into an opponent | PLAYER_PUSHING (+ free kick or penalty kick) |
"""
from gamecontroller.judges import (ball_out, free_kick_encroachment, goal, illegal_defender,
                                   inactive_player, kick_off_position, leaving_the_field,
                                   motion_in_set, motion_in_standby, penalty_over,
                                   penalty_shot_over, pushing, ready_over, request_for_pickup,
                                   set_play_over)

__all__ = [
    "ball_out", "free_kick_encroachment", "goal", "illegal_defender", "inactive_player",
    "kick_off_position", "leaving_the_field", "motion_in_set", "motion_in_standby",
    "penalty_over", "penalty_shot_over", "pushing", "ready_over", "request_for_pickup",
    "set_play_over",
]
