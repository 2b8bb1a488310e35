"""TeamParams: every number of the team logic (roles, time to ball, striker handoff,
positions, set plays), SI units, with its source. The integrator registers it as the
config section `[behaviour.team]` (`register_params("team", TeamParams)`)."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

DEG = math.pi / 180.0


def _r(lo: float, hi: float) -> dict:
    return {"range": (lo, hi)}


@dataclass(frozen=True)
class TeamParams:
    # --- time to ball (behaviours/team/time_to_ball.py) ---------------------------------
    # docs/motion.md, "Figures beside the seed": walked speeds at full command
    walk_speed: float = field(default=0.27, metadata=_r(0.01, 2.0))        # m/s forward, measured 0.274
    turn_speed: float = field(default=70.0 * DEG, metadata=_r(0.1, 10.0))  # rad/s, measured 70.4 deg/s
    ramp_time: float = field(default=0.6, metadata=_r(0.0, 5.0))          # s lost starting from stand (1.33 s to full speed: about half of it lost)
    kick_align_time: float = field(default=1.0, metadata=_r(0.0, 10.0))   # s to line up behind the ball
    behind_ball_detour: float = field(default=0.5, metadata=_r(0.0, 3.0))  # m extra when the ball is between the robot and the target's far side
    fallen_penalty: float = field(default=12.0, metadata=_r(0.0, 100.0))   # s: a get-up takes 10.5-11.8 s (docs/motion.md)
    ball_unseen_penalty: float = field(default=3.0, metadata=_r(0.0, 100.0))  # s: the ball only from the team
    ball_unknown_time: float = field(default=60.0, metadata=_r(1.0, 1000.0))  # s: no ball known at all
    ball_age_limit: float = field(default=2.0, metadata=_r(0.1, 60.0))    # s: an older own ball is "not seen"
    time_to_ball_cap: float = field(default=120.0, metadata=_r(1.0, 1000.0))  # s, what a message carries at most

    # --- striker handoff (behaviours/team/allocation.py) --------------------------------
    handoff_margin: float = field(default=1.5, metadata=_r(0.0, 30.0))    # s a challenger must be better by
    challenge_time: float = field(default=0.6, metadata=_r(0.0, 10.0))    # s a challenger must stay faster by the margin
    anticipate_time: float = field(default=1.2, metadata=_r(0.0, 30.0))   # s a claimant sees a clearly faster teammate before giving way
    claim_aging_cap: float = field(default=1.5, metadata=_r(0.0, 10.0))   # s of walking credited to a striker since its message
    min_hold_time: float = field(default=2.0, metadata=_r(0.0, 30.0))     # s a fresh claim is not challenged
    claim_timeout: float = field(default=11.0, metadata=_r(0.5, 60.0))     # s: an unrefreshed claim lapses (the send policy refreshes it every 3.5 s)
    conflict_resend: float = field(default=1.0, metadata=_r(0.1, 30.0))   # s: a claimant hearing another claim repeats its own this often
    hold_tie: float = field(default=1.0, metadata=_r(0.0, 10.0))          # s: claims this close in age are a tie (jersey decides)
    strength_trust_age: float = field(default=4.0, metadata=_r(0.0, 60.0))  # s: after a lost conflict, a claim's strength this young bounds a challenge (refreshed every 3.5 s)
    conflict_limit: float = field(default=3.0, metadata=_r(0.0, 60.0))    # s of answered conflict before the jersey decides (3 resends)
    candidate_timeout: float = field(default=20.0, metadata=_r(0.5, 120.0))  # s: a quiet non-claimant still counts for "best"
    teammate_timeout: float = field(default=25.0, metadata=_r(0.5, 120.0))  # s: a teammate not heard from is absent
    no_striker_grace: float = field(default=1.5, metadata=_r(0.0, 30.0))  # s without any claim: the near-best claim too
    role_x_margin: float = field(default=0.6, metadata=_r(0.0, 5.0))      # m: a defender stays defender unless this much further back

    # --- positions (behaviours/team/positions.py) ----------------------------------------
    pitch_margin: float = field(default=0.35, metadata=_r(0.0, 1.0))      # m inside the field lines: a robot falling (0.5 m tall) near a line gets up inside it
    goal_area_margin: float = field(default=0.30, metadata=_r(0.0, 1.0))  # m outside the own goal area (the referee counts a foot 0.08 m out)
    goal_area_hold_back: float = field(default=0.0, metadata=_r(0.0, 2.0))  # m farther out a field player holds off the goalie's ball (goal_area_hold_spot; 0.35 tried, docs/motion.md)
    supporter_back: float = field(default=1.2, metadata=_r(0.0, 4.0))     # m behind the striker (toward the own goal)
    supporter_side: float = field(default=1.0, metadata=_r(0.0, 4.0))     # m beside it
    defender_fraction: float = field(default=0.45, metadata=_r(0.05, 0.95))  # of the goal-ball distance, from the goal
    defender_min_distance: float = field(default=1.1, metadata=_r(0.3, 5.0))  # m from the own goal centre
    defender_max_distance: float = field(default=3.0, metadata=_r(0.5, 9.0))  # m from the own goal centre
    defender_spacing: float = field(default=0.7, metadata=_r(0.1, 3.0))   # m between two defenders
    set_play_extra_distance: float = field(default=0.35, metadata=_r(0.0, 2.0))  # m beyond set_play_defender_distance
    penalty_kick_clearance: float = field(default=1.0, metadata=_r(0.3, 4.0))  # m behind the mark for the others
    obstacle_clearance: float = field(default=0.45, metadata=_r(0.1, 2.0))  # m between robot centres on a path
    ball_clearance: float = field(default=0.8, metadata=_r(0.0, 3.0))     # m a defender's or supporter's open-play target keeps from the ball
    teammate_spacing: float = field(default=0.8, metadata=_r(0.0, 3.0))   # m a position target keeps from teammates

    # --- collision guard (behaviours/team/collision_guard.py) ---------------------------
    # the referee's pushing contacts were at 0.11-0.46 m between robot centres (six 5v5
    # matches, median 0.27 m): the guard stops short of contact and slows from 0.8 m
    guard_stop_distance: float = field(default=0.42, metadata=_r(0.0, 2.0))   # m: no walking towards a robot this near
    guard_slow_distance: float = field(default=0.80, metadata=_r(0.1, 3.0))   # m: walking towards a robot slows from here
    # a lying Nao (0.57 m tall) reaches about 0.3 m from its torso where a standing one
    # reaches 0.1: a teammate that reports itself fallen is kept this much farther off, so
    # its get-up is not knocked (scenarios/motion/getups_in_play.toml, seed 1)
    guard_lying_reach: float = field(default=0.25, metadata=_r(0.0, 1.0))    # m added for a fallen teammate
    # a fallen robot's message goes out at once, and so does the one when it stands (urgent
    # changes, robots/comm/send_policy.py); between them the budget paces its messages 1.5-
    # 5.5 s apart, so a fallen report is believed until it is replaced or the referee's
    # 20 s fallen-robot rule would have taken the robot off. In nine 5v5 matches 22 of the 64
    # failed get-ups were touched by a standing teammate (a defender or the striker holding
    # at the goal area beside a goalie down after a dive), which had forgotten the fall
    # after guard_mate_age and closed to the plain stop distance.
    guard_lying_age: float = field(default=20.0, metadata=_r(0.0, 60.0))     # s: a teammate's "fallen" this young counts
    guard_lying_backoff: float = field(default=0.25, metadata=_r(0.0, 0.35)) # m/s at most away from a fallen teammate inside its stop distance (collision_guard.escape_speed: less where the walk's command volume allows less)
    # an opponent seen lying is kept off like a fallen teammate unless the own seen ball is
    # this near it (the contest for a ball beside it keeps the plain guard): a lying Nao's
    # reach, 0.3 m, plus a ball's radius and a step's length
    guard_lying_ball: float = field(default=0.5, metadata=_r(0.0, 3.0))      # m, ball to a lying opponent
    # two teammates lying together: the higher jersey number waits for the lower one's
    # get-up (field_player.lower_mate_lying_near; the lower one's message says fallen until
    # its get-up has ended, robots/runtime.py); a front get-up is up as the referee judges
    # it 6.9 s in, a back one 8.7 s (match/bench/getups.py), so a robot that waited 6 s
    # still has its own get-up inside the 20 s fallen-robot rule (8 s was tried: in
    # scenarios/motion/getups_against_robot.toml seed 4 the waiting robot lay 8 s against
    # the lower one, whose five attempts all fell back on it, and both were removed)
    getup_wait_distance: float = field(default=0.8, metadata=_r(0.0, 3.0))   # m between the torsos
    getup_wait_max: float = field(default=6.0, metadata=_r(0.0, 20.0))       # s a fallen robot waits at most, before each get-up attempt
    # an opponent lying against the robot hears nothing of it, and the two start their
    # get-ups at the same tick and knock each other over (scenarios/motion/
    # getups_against_opponent.toml: 35 of 45 attempts touched by a lying opponent fell
    # back). A robot that lies down with a robot-filter track not of its team this near,
    # or whose get-up has fallen back (alone 1 in 14-20 does), tosses a coin (its own
    # seeded stream): tails, it lies still `getup_yield_wait` first, so that of two such
    # robots one gets up while the other waits half the time. Only while the wait and a
    # back get-up (judged up 8.7 s in, match/bench/getups.py) still end inside the
    # referee's 20 s from the fall; teammates lying together go by jersey (below)
    getup_yield_distance: float = field(default=0.7, metadata=_r(0.0, 3.0))    # m robot centre to the track
    getup_yield_age: float = field(default=2.0, metadata=_r(0.0, 30.0))        # s: tracks this young count
    getup_yield_wait: float = field(default=6.0, metadata=_r(0.0, 20.0))       # s: the first robot's get-up past its sit-up
    # the coin's chance to wait; 0 = off (the default): in six 5v5 check matches with 0.5,
    # 36 of 42 falls stood within 20 s against 33 of 34 without, the waiting robot
    # removed in two of the five removals (docs/motion.md, "Opponents lying together")
    getup_yield_share: float = field(default=0.0, metadata=_r(0.0, 1.0))
    getup_time: float = field(default=8.7, metadata=_r(0.0, 20.0))             # s: a back get-up judged up
    getup_deadline: float = field(default=20.0, metadata=_r(0.0, 60.0))        # s: the fallen-robot rule (gamecontroller/referee.py)
    guard_ball_stop_distance: float = field(default=0.34, metadata=_r(0.0, 2.0))  # m: ... beyond the ball the striker is at
    guard_ball_reach: float = field(default=0.45, metadata=_r(0.0, 2.0))      # m: the ball this near is "at the ball"
    guard_sidestep: float = field(default=0.10, metadata=_r(0.0, 0.35))      # m/s round a robot held back from
    guard_track_age: float = field(default=1.0, metadata=_r(0.0, 10.0))       # s: robot-filter tracks this young count
    guard_mate_age: float = field(default=2.0, metadata=_r(0.0, 30.0))        # s: a teammate's reported position this young counts
    # a robot's centre cannot be this near the ball (its feet are in the way: a kicking
    # robot's centre is 0.16-0.2 m behind it); the robot filter does report tracks there
    # (a lone striker's filter, 0.01-0.07 m from the ball, held it 0.28 m behind the ball)
    guard_ball_ghost: float = field(default=0.12, metadata=_r(0.0, 0.5))      # m: a track this near the seen ball is no robot

    # --- field-player decisions (behaviours/team/field_player.py) -------------------------
    position_tolerance: float = field(default=0.15, metadata=_r(0.01, 1.0))  # m: arrived
    wing_clear_pressure: float = field(default=0.9, metadata=_r(0.0, 5.0))   # m: opponent this near the ball in the own half: clear to a wing
    # striker (behaviours/team/striker_play.py): the dribble
    dribble_patience: float = field(default=1.5, metadata=_r(0.0, 30.0))   # s aligning without a kick: dribble instead
    dribble_pressure: float = field(default=0.7, metadata=_r(0.0, 5.0))    # m: an opponent this near the ball: dribble
    dribble_reach: float = field(default=0.40, metadata=_r(0.1, 1.0))      # m: the ball at most this far ahead
    dribble_width: float = field(default=0.10, metadata=_r(0.01, 0.5))     # m: ... and this far to the side
    dribble_heading: float = field(default=0.40, metadata=_r(0.05, 1.5))   # rad: facing the target this well
    dribble_speed: float = field(default=0.25, metadata=_r(0.05, 0.35))    # m/s forward command
    # m ball to an opponent's centre: no new kick, a dribble (a kick's request to contact
    # takes 2.2 s); 0 = off: at 0.5 m a 3v3 match stalled in scrums (docs/team.md)
    kick_contest_range: float = field(default=0.0, metadata=_r(0.0, 2.0))
    # the shot (behaviours/team/shot_target.py): past the opponents near the ball
    shot_block_range: float = field(default=1.1, metadata=_r(0.0, 9.0))     # m ahead of the ball: farther opponents do not block (their tracks are too noisy; the blocks seen were 0.5-1 m on)
    shot_block_near: float = field(default=0.35, metadata=_r(0.0, 2.0))    # m ahead of the ball: nearer tracks do not block
    # an opponent at the ball (its feet at it: a striker lined up face to face) blocks the
    # kicks pointing near it (shot_target.py); its centre 0.2-0.35 m from the ball in the
    # matches' blocked shots, the track's angle seen from the ball +-0.2 rad
    shot_contest_range: float = field(default=0.45, metadata=_r(0.0, 1.5))   # m ball to the opponent's centre
    shot_contest_angle: float = field(default=1.0, metadata=_r(0.0, 1.5))    # rad off the direction to it: blocked
    shot_contest_margin: float = field(default=0.15, metadata=_r(0.0, 0.5))  # rad: the hysteresis on that angle
    shot_block_width: float = field(default=0.25, metadata=_r(0.0, 1.0))    # m from the ball's line: a robot's feet and the ball's radius
    shot_post_inset: float = field(default=0.25, metadata=_r(0.0, 0.75))    # m inside a post: the post aim points
    shot_dodge_angle: float = field(default=0.5, metadata=_r(0.0, 1.5))     # rad off the line to the goal centre: a dodge kick
    shot_dodge_angle_wide: float = field(default=1.1, metadata=_r(0.0, 1.5))  # rad: the wider dodge kick
    shot_dodge_margin: float = field(default=0.2, metadata=_r(0.0, 3.0))    # m inside the touchline: a dodge kick's roll
    shot_switch_margin: float = field(default=0.08, metadata=_r(0.0, 0.5))  # m: the shot target's hysteresis on the block width
    kick_aim_margin: float = field(default=0.25, metadata=_r(0.01, 2.0))    # m beside the target at its distance: the kick's heading tolerance (striker_play.py)
    kick_heading_min: float = field(default=0.08, metadata=_r(0.01, 0.5))   # rad: ... at least (the heading estimate's noise)
    kick_hold_heading: float = field(default=0.35, metadata=_r(0.05, 1.5))  # rad: a kick asked for is held while facing the target this well
    # the carry (behaviours/team/carry.py): from the middle third with no opponent near, the
    # ball is dribbled on and shot from closer (a kick rolls about 5 m; from the middle third
    # 39 of 57 kicks in three 5v5 matches were next touched by an opponent)
    carry_from_x: float = field(default=-1.5, metadata=_r(-9.0, 9.0))        # m (team frame): the ball at least this far up the pitch
    carry_shot_distance: float = field(default=3.2, metadata=_r(0.0, 12.0))  # m ball to the target: shoot from within this (kicks of 1.7-2.1 m/s rolled 2.0-5.3 m, median 3.8 m: docs/team.md)
    carry_clear: float = field(default=1.2, metadata=_r(0.0, 5.0))           # m: no opponent this near the ball to start a carry
    carry_clear_margin: float = field(default=0.2, metadata=_r(0.0, 2.0))    # m: ... a carry goes on until one is within carry_clear minus this
    # the free kick direction (behaviours/team/free_kick.py): beyond shooting range the
    # striker kicks forward in the clear direction nearest to the one it comes from. Off
    # (12 m: no ball on the pitch is that far from the goal): with 3.2 m, six 5v5 check
    # matches scored no more (docs/team.md, "Tried: the free kick direction and a second
    # supporter"); a sweep variant can set it
    free_kick_distance: float = field(default=12.0, metadata=_r(0.0, 12.0))  # m ball to the goal centre: beyond, the direction is free (3.2: carry_shot_distance, shots from within)
    free_kick_span: float = field(default=1.05, metadata=_r(0.0, 1.5))       # rad either side of the line to the goal centre
    free_kick_step: float = field(default=0.35, metadata=_r(0.05, 1.5))      # rad between two candidate directions
    free_kick_turn_margin: float = field(default=0.3, metadata=_r(0.0, 3.0))  # rad: the previous direction is kept within this of the best
    free_kick_roll: float = field(default=4.0, metadata=_r(0.5, 12.0))       # m: a candidate's roll stays on the pitch (kicks of 1.7-2.1 m/s rolled a median 3.8 m: carry_shot_distance)
    free_kick_aim: float = field(default=1.0, metadata=_r(0.3, 5.0))         # m from the ball: the aim point (the skill's widest heading tolerance)
    striker_track_distance: float = field(default=1.0, metadata=_r(0.0, 5.0))  # m: a striker this near the ball only tracks it
