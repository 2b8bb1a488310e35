"""The rUNSWift 2012 goalie (seed chapter 5), function by function.

Modules in the seed's order: lost scan (5.2, behaviours.skills.lost_scan), return_origin
(5.3), intercept (5.4: should_clear, should_be_aggressive), cover_goal (5.5:
get_goal_cover_pos), anticipate (5.6, in goalie), dive (5.7: ball_time_to_pass_goalie,
dive_check, choose_dive, DiveSequence), head action (5.8, behaviours.head_action),
transition (5.9: shared_transition and the per-state transitions), and the state machine
(goalie.Goalie). Every constant is in params.GoalieParams. Team frame (own goal at
negative x), robot frame (x forward, y left), metres, seconds, radians.

Readings: where the printed pseudo-code and the prose disagree, or the text leaves a
detail open, the code follows the prose's intent as below.

- 5.3 step 2: printed `|robotY| - 400 > GOAL_Y`; the prose adds 400 mm "if the
  y-position of the robot is still above or below the goal posts": compared with
  GOAL_POST_Y.
- 5.3 "returns the goalie to the goal centre": the goal centre on the goal line is no
  place to stand; the origin (and myDistanceToGoal's reference) is GOAL_X + 250 mm on the
  goal's axis, the seed's own on-axis cover position (5.5.1 step 1), facing the field.
- 5.4.1 step 2: isCloseToGoal has no number: the goalie stands in its goal area grown by
  0.3 m (params docstring).
- 5.4.1 step 6: a teammate's distToBall is "NaN" when it does not see the ball: here its
  message has no valid ball or one older than 1 s (30 cycles). Penalized teammates (off
  the field) are not strikers either.
- 5.4.1 step 7: printed `striker.distToBall + 500 > myDistToBall`; the prose: the goalie
  gets there first "if strikers distance is greater plus a 500mm margin in favour of
  striker", parameters "tuned to promote conservative play": the goalie clears only when
  `striker.distToBall - 500 > myDistToBall`.
- 5.4.2 step 1: printed `if isMyBallSeen ∨ ballInAggroZone then return False`; the prose:
  "the goalie must be able to see the ball and the ball must be in the ballInAggroZone":
  `if ¬isMyBallSeen ∨ ¬ballInAggroZone then return False`.
- 5.4.2 step 2: getNearestToBall is the nearest robot other than the goalie (with the
  goalie counted, `closestToBall.distToBall > myDistToBall` could never hold).
- 5.4.1 and 5.4.2 read the ball the goalie sees when it sees it, else the team ball
  (5.4.1 step 4's note), in every step.
- 5.4 "the Striker skill makes special goalie exceptions": the clearance aims ahead of the
  ball towards the touch line on its side, and the goalie kicks only when its heading is
  within 80 deg of the field's direction (never towards its own goal). Without its own
  sight of the ball the goalie runs searchForBall towards the team ball (5.4.1 step 2).
- 5.5.1 step 1: the two hard-coded cases replace steps 2 and 3 ("to prevent math error
  when calculating gradient"), not step 4: the 150 mm cap applies to them too, so the
  near-line case stands at GOAL_X + 150 mm. sign(0) = 0.
- 5.5.1 step 2: `angle = sign(m) * 10` is in degrees (the prose: "constantly 10
  degrees").
- 5.5.1 step 3: printed `targetY = m * x + c`: `m * targetX + c` (before step 4's cap,
  which moves x only).
- 5.7.1 step 1: the printed quadratic gives a negative time for a ball rolling away from
  the goalie or already behind it (the crossing of its path lies in the past). The prose:
  it "only returns a valid time if it intersects": a negative time is returned as
  infinity, so the goalie does not dive after its own clearance.
- 5.7.1 step 2: printed `destY = bally + robotVely * t`: the ball's y velocity (robot
  frame) projects the ball, not the robot's. `ballx > 3000` is robot-relative, as the rest
  of the decision ("balls further than 3000mm away ... from the goalie").
- 5.7.1 step 4: absBallVelX is the ball's velocity in the team frame (the seed's absolute
  frame with the own goal at negative x: "rolling away from the goal" is x velocity > 0).
- 5.7.1: the dive is decided on the goalie's own ball only ("decision to dive was made on
  robot-relative information alone").
- 5.7: once Dive is entered the goalie commits to the whole sequence (dive, flick, get
  up); then sharedTransition decides again. The centre block is held while the ball still
  comes (time to pass below DIVE_THRESHOLD) and at least 1 s.
- 5.8 step 1: "less than 2 out of 4 teammates including the goalie" is
  ballsVisibleToTeam < 2 (the team ball's count includes the robot itself).
- 5.8 step 3: the localiseMeter counts seconds (cycles / 30 fps).
- 5.9.2: headingDiff is the difference between the goalie's heading and the heading the
  state walks to: facing the ball in CoverGoal; in ReturnOrigin facing the ball while
  keepFacing (within 1000 mm, with a ball known), else the origin's heading. The printed
  `headingDiff < 20` (ReturnOrigin exit) is 20 degrees like its neighbour, and the printed
  `else if nextState = Intercept` is the comparison.
- 5.9.3: transitionOut's buffers have no numbers: 0.3 m on the zones, 0.2 m on the
  distances (params docstring).
- DIVE_THRESHOLD and the zone sizes: params docstring.
"""
from behaviours.goalie.cover_goal import get_goal_cover_pos
from behaviours.goalie.dive import ball_time_to_pass_goalie
from behaviours.goalie.goalie import Goalie
from behaviours.goalie.params import GoalieParams

__all__ = ["Goalie", "GoalieParams", "ball_time_to_pass_goalie", "get_goal_cover_pos"]
