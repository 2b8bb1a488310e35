"""Seed 5.4.1 shouldClear and 5.4.2 shouldBeAggressive, every numbered step on hand-built
blackboards; each test sits on both sides of its step's constant, so it fails if the
step is removed or its number changed."""
import dataclasses

import pytest

from behaviours.goalie import GoalieParams
from behaviours.goalie.intercept import clear_target, intercept, should_be_aggressive, should_clear
from behaviours.goalie.situation import situation
from boards import DIMS, GOAL_X, board, teammate

P = GoalieParams()
ORIGIN = (GOAL_X + 0.25, 0.0, 0.0)
IN_BOX = (GOAL_X + 0.5, 0.5)            # in the goal area
NEAR = (GOAL_X + 0.8, 0.0)              # near the goal box, outside it


def clear(params=P, transition_out=False, **kw):
    return should_clear(situation(board(**kw), params, DIMS), params, DIMS, transition_out)


def aggressive(params=P, transition_out=False, **kw):
    return should_be_aggressive(situation(board(**kw), params, DIMS), params, DIMS, transition_out)


def test_switch_turns_should_clear_off():
    assert clear(ball=IN_BOX) == (True, "5.4.1.3:True")
    assert clear(params=dataclasses.replace(P, should_clear=False), ball=IN_BOX) == (False, "5.4.1:off")


def test_step1_no_ball_for_the_team():
    assert clear(ball=IN_BOX, visible=0) == (False, "5.4.1.1:False")
    assert clear(ball=IN_BOX, visible=1)[0] is True


def test_step2_unseen_ball_needs_the_goalie_close_to_its_goal():
    # close to goal = in the goal area grown by 0.3 m; the ball only from the team
    inside = (GOAL_X + 0.6 + 0.25, 0.0, 0.0)
    outside = (GOAL_X + 0.6 + 0.35, 0.0, 0.0)
    assert clear(pose=outside, ball=IN_BOX, ball_seen=False, visible=2) == (False, "5.4.1.2:False")
    assert clear(pose=inside, ball=IN_BOX, ball_seen=False, visible=2) == (True, "5.4.1.3:True")
    # seeing the ball, the goalie's place does not matter
    assert clear(pose=outside, ball=IN_BOX, visible=1) == (True, "5.4.1.3:True")


def test_step3_ball_in_the_goal_box_is_cleared_before_any_back_off():
    ball = (GOAL_X + 0.62, 1.0)            # inside the goal area (its line included)
    enemy = [((ball[0] + 0.2, ball[1]), "opponent")]
    assert clear(ball=ball, robots=enemy) == (True, "5.4.1.3:True")
    outside = (GOAL_X + 0.64, 1.0)         # beyond the goal area line: step 5 backs off
    assert clear(ball=outside, robots=[((outside[0] + 0.2, 1.0), "opponent")]) == (False, "5.4.1.5:False")


def test_step4_ball_must_be_near_the_goal_box():
    assert clear(ball=(GOAL_X + 1.05, 0.0)) == (False, "5.4.1.4:False")
    assert clear(ball=(GOAL_X + 0.95, 0.0)) == (True, "5.4.1.6:True")
    assert clear(ball=(GOAL_X + 0.8, 1.45)) == (False, "5.4.1.4:False")
    assert clear(ball=(GOAL_X + 0.8, 1.35)) == (True, "5.4.1.6:True")


def test_step5_far_goalie_backs_off_from_an_enemy_at_the_ball():
    ball = (GOAL_X + 0.9, 0.0)
    far = (ball[0] - 0.75, 0.0, 0.0)       # 750 mm from the ball
    near = (ball[0] - 0.65, 0.0, 0.0)      # 650 mm
    enemy_at = [((ball[0] + 0.25, 0.0), "opponent")]
    enemy_off = [((ball[0] + 0.35, 0.0), "opponent")]
    assert clear(pose=far, ball=ball, robots=enemy_at) == (False, "5.4.1.5:False")
    assert clear(pose=far, ball=ball, robots=enemy_off) == (True, "5.4.1.6:True")
    assert clear(pose=near, ball=ball, robots=enemy_at) == (True, "5.4.1.6:True")
    assert clear(pose=far, ball=ball, robots=[((ball[0] + 0.25, 0.0), "team")]) == (True, "5.4.1.6:True")


def test_step6_no_valid_striker_means_clear():
    down = teammate(2, pose=(NEAR[0] + 0.3, 0.0, 0.0), ball=NEAR, fallen=True)
    blind = teammate(3, pose=(NEAR[0] + 0.3, 0.0, 0.0), ball=None)
    stale = teammate(4, pose=(NEAR[0] + 0.3, 0.0, 0.0), ball=NEAR, ball_age=1.5)
    assert clear(ball=NEAR, teammates=[down, blind, stale]) == (True, "5.4.1.6:True")
    up = teammate(5, pose=(NEAR[0] + 0.3, 0.0, 0.0), ball=NEAR)
    assert clear(ball=NEAR, teammates=[up])[1].startswith("5.4.1.8")


def test_step7_goalie_clears_only_when_500_mm_nearer_than_the_striker():
    my = 0.55                              # goalie at the origin, ball 0.55 m ahead
    ball = (ORIGIN[0] + my, 0.0)
    s_far = teammate(2, pose=(ball[0] + my + 0.55, 0.0, 0.0), ball=ball)
    s_close = teammate(2, pose=(ball[0] + my + 0.45, 0.0, 0.0), ball=ball)
    assert clear(ball=ball, teammates=[s_far]) == (True, "5.4.1.7:True")
    assert clear(ball=ball, teammates=[s_close]) == (False, "5.4.1.8:False")
    # within 300 mm of the ball the comparison is skipped
    touching = (ball[0] - 0.25, 0.0, 0.0)
    s_distant = teammate(2, pose=(ball[0] + 3.0, 0.0, 0.0), ball=ball)
    assert clear(pose=touching, ball=ball, teammates=[s_distant]) == (False, "5.4.1.8:False")
    at_35 = (ball[0] - 0.35, 0.0, 0.0)
    assert clear(pose=at_35, ball=ball, teammates=[s_distant]) == (True, "5.4.1.7:True")


def test_step8_striker_thinking_the_ball_is_in_the_goal_box_makes_the_goalie_clear():
    striker_close = teammate(2, pose=(NEAR[0] + 0.3, 0.0, 0.0), ball=IN_BOX)   # its ball: in the box
    assert clear(ball=NEAR, teammates=[striker_close]) == (True, "5.4.1.8:True")
    striker_out = teammate(2, pose=(NEAR[0] + 0.3, 0.0, 0.0), ball=NEAR)
    assert clear(ball=NEAR, teammates=[striker_out]) == (False, "5.4.1.8:False")


def test_transition_out_widens_the_zone_and_loosens_the_distances():
    # zones: +0.3 m (near the goal box: 1.0 m deep -> 1.3 m)
    ball = (GOAL_X + 1.25, 0.0)
    assert clear(ball=ball) == (False, "5.4.1.4:False")
    assert clear(ball=ball, transition_out=True) == (True, "5.4.1.6:True")
    assert clear(ball=(GOAL_X + 1.35, 0.0), transition_out=True) == (False, "5.4.1.4:False")
    # step 5: 700 mm -> 900 mm
    b = (GOAL_X + 0.9, 0.0)
    enemy = [((b[0] + 0.25, 0.0), "opponent")]
    at_88 = (b[0] - 0.88, 0.0, 0.0)
    at_92 = (b[0] - 0.92, 0.0, 0.0)
    assert clear(pose=at_88, ball=b, robots=enemy) == (False, "5.4.1.5:False")
    assert clear(pose=at_88, ball=b, robots=enemy, transition_out=True) == (True, "5.4.1.6:True")
    assert clear(pose=at_92, ball=b, robots=enemy, transition_out=True) == (False, "5.4.1.5:False")
    # step 7: the striker's margin 500 mm -> 300 mm
    my = 0.55
    ball7 = (ORIGIN[0] + my, 0.0)
    s33 = teammate(2, pose=(ball7[0] + my + 0.33, 0.0, 0.0), ball=ball7)
    s27 = teammate(2, pose=(ball7[0] + my + 0.27, 0.0, 0.0), ball=ball7)
    assert clear(ball=ball7, teammates=[s33]) == (False, "5.4.1.8:False")
    assert clear(ball=ball7, teammates=[s33], transition_out=True) == (True, "5.4.1.7:True")
    assert clear(ball=ball7, teammates=[s27], transition_out=True) == (False, "5.4.1.8:False")


# ---- 5.4.2 ------------------------------------------------------------------------------

AGGRO = (GOAL_X + 1.9, 0.5)


def test_aggressive_switch():
    assert aggressive(ball=AGGRO)[0] is True
    assert aggressive(params=dataclasses.replace(P, should_be_aggressive=False), ball=AGGRO) == (False, "5.4.2:off")


def test_aggressive_step1_seen_and_in_the_aggro_zone():
    assert aggressive(ball=AGGRO) == (True, "5.4.2.2:True")
    assert aggressive(ball=AGGRO, ball_seen=False, visible=3) == (False, "5.4.2.1:False")
    assert aggressive(ball=(GOAL_X + 2.05, 0.5)) == (False, "5.4.2.1:False")
    assert aggressive(ball=(GOAL_X + 1.95, 0.5)) == (True, "5.4.2.2:True")
    assert aggressive(ball=(GOAL_X + 1.5, 1.55)) == (False, "5.4.2.1:False")
    assert aggressive(ball=(GOAL_X + 1.5, 1.45)) == (True, "5.4.2.2:True")


def test_aggressive_step2_only_with_nobody_within_500_mm_and_nobody_nearer():
    pose = (AGGRO[0] - 0.3, AGGRO[1], 0.0)             # goalie 0.3 m from the ball
    at_45 = [((AGGRO[0] + 0.45, AGGRO[1]), "opponent")]
    at_55 = [((AGGRO[0] + 0.55, AGGRO[1]), "unknown")]
    assert aggressive(pose=pose, ball=AGGRO, robots=at_45) == (False, "5.4.2.2:False")
    assert aggressive(pose=pose, ball=AGGRO, robots=at_55) == (True, "5.4.2.2:True")
    far_pose = (AGGRO[0] - 0.6, AGGRO[1], 0.0)         # the other robot is nearer than the goalie
    assert aggressive(pose=far_pose, ball=AGGRO, robots=[((AGGRO[0] + 0.65, AGGRO[1]), "opponent")])[0] is True
    assert aggressive(pose=far_pose, ball=AGGRO, robots=at_55) == (False, "5.4.2.2:False")
    # a teammate's broadcast position counts too
    mate = teammate(2, pose=(AGGRO[0] + 0.4, AGGRO[1], 0.0), ball=None)
    assert aggressive(pose=pose, ball=AGGRO, teammates=[mate]) == (False, "5.4.2.2:False")


def test_aggressive_transition_out():
    # step 2's 500 mm -> 300 mm, and the goalie may be 200 mm farther than the nearest robot
    pose = (AGGRO[0] - 0.3, AGGRO[1], 0.0)
    at_32 = [((AGGRO[0] + 0.32, AGGRO[1]), "opponent")]
    at_28 = [((AGGRO[0] + 0.28, AGGRO[1]), "opponent")]
    assert aggressive(pose=pose, ball=AGGRO, robots=at_32) == (False, "5.4.2.2:False")
    assert aggressive(pose=pose, ball=AGGRO, robots=at_32, transition_out=True) == (True, "5.4.2.2:True")
    assert aggressive(pose=pose, ball=AGGRO, robots=at_28, transition_out=True) == (False, "5.4.2.2:False")
    farther = (AGGRO[0] - 0.75, AGGRO[1], 0.0)
    at_60 = [((AGGRO[0] + 0.6, AGGRO[1]), "opponent")]
    assert aggressive(pose=farther, ball=AGGRO, robots=at_60, transition_out=True) == (True, "5.4.2.2:True")
    assert aggressive(pose=(AGGRO[0] - 0.85, AGGRO[1], 0.0), ball=AGGRO, robots=at_60,
                      transition_out=True) == (False, "5.4.2.2:False")
    # the aggro zone: 2.0 m deep -> 2.3 m
    assert aggressive(ball=(GOAL_X + 2.25, 0.5), transition_out=True)[0] is True
    assert aggressive(ball=(GOAL_X + 2.35, 0.5), transition_out=True)[0] is False


# ---- the Striker skill with the goalie's exceptions -----------------------------------

@pytest.mark.parametrize("ball", [(GOAL_X + 0.3, 0.6), (GOAL_X + 0.2, -1.0), (GOAL_X + 0.5, 0.0)])
def test_clearance_aims_away_from_the_own_goal(ball):
    tx, ty = clear_target(ball, DIMS, P)
    assert tx > ball[0] and abs(ty) > abs(ball[1]) - 1e-9


def test_intercept_searches_without_its_own_sight_of_the_ball():
    b = board(ball=IN_BOX, ball_seen=False, visible=2)
    action = intercept(b, situation(b, P, DIMS), P, DIMS)
    assert action.sub_state == "search" and action.motion.kind == "walk"


def test_intercept_never_kicks_facing_its_own_goal():
    # the ball right in front of the feet, but the goalie faces its own goal
    ball = (GOAL_X + 0.5, 0.05)
    facing_goal = (ball[0] + 0.16, ball[1] + 0.05, 3.14159)
    b = board(pose=facing_goal, ball=ball)
    action = intercept(b, situation(b, P, DIMS), P, DIMS)
    assert action.motion.kind != "kick"


def test_step8_clears_every_ball_the_field_players_hold_off():
    """The seed shares isInGoalBox between striker and goalie; the team's striker holds off
    within goal_area_margin of the area, so step 8 asks the same function with that margin
    (a check match deadlocked 60 s: the striker held a ball 0.11 m outside the area for the
    goalie, and the goalie left it to the striker)."""
    from behaviours.team import positions
    from behaviours.team.params import TeamParams
    margin = TeamParams().goal_area_margin
    ball = (GOAL_X + 0.6 + 0.11, -0.98)                      # outside the area, inside the margin
    striker = teammate(3, pose=(ball[0] + 0.2, ball[1], 3.0), ball=ball)
    sit = situation(board(ball=ball, teammates=[striker]), P, DIMS)
    assert should_clear(sit, P, DIMS) == (False, "5.4.1.8:False")          # the area alone
    assert should_clear(sit, P, DIMS, striker_hold_margin=margin) == (True, "5.4.1.8:True")
    # the invariant over the zone: wherever the striker holds off, the goalie clears
    for dx in (0.05, 0.3, 0.6, 0.8, 0.89):
        for y in (-1.35, -0.6, 0.0, 0.9, 1.35):
            b = (GOAL_X + dx, y)
            mate = teammate(3, pose=(b[0] + 0.2, b[1], 3.0), ball=b)
            s = situation(board(ball=b, teammates=[mate]), P, DIMS)
            holds = positions.near_own_goal_area(b, DIMS, margin)
            cleared = should_clear(s, P, DIMS, striker_hold_margin=margin)[0]
            assert cleared or not holds, (b, should_clear(s, P, DIMS, striker_hold_margin=margin))


def test_the_default_team_builds_its_goalie_with_the_teams_margin():
    from behaviours.registry import BehaviourContext, build
    goalie = build("runswift2012", BehaviourContext(player_number=1, params={"team": {"goal_area_margin": 0.45}}))
    assert goalie.striker_hold_margin == 0.45


def test_intercept_no_clearance_when_the_heading_is_too_uncertain():
    # lined up on its clearance with the goalie's heading 70 deg off +x (within its 80 deg):
    # with a heading sigma of 0.1 rad the ball may leave beyond 80 deg
    import math

    import msgspec
    ball = (GOAL_X + 0.5, 0.0)
    tx, ty = clear_target(ball, DIMS, P)
    heading = math.radians(70.0)
    assert abs(heading - math.atan2(ty - ball[1], tx - ball[0])) < 0.25
    c, s = math.cos(heading), math.sin(heading)
    pose = (ball[0] - (c * 0.17 - s * 0.05), ball[1] - (s * 0.17 + c * 0.05), heading)

    def with_std(std):
        b = board(pose=pose, ball=ball)
        b.estimate = msgspec.structs.replace(
            b.estimate, pose=msgspec.structs.replace(b.estimate.pose, std=(0.05, 0.05, std)))
        return intercept(b, situation(b, P, DIMS), P, DIMS)
    assert with_std(0.02).motion.kind == "kick"
    action = with_std(0.10)
    assert action.motion.kind != "kick" and action.sub_state != "kick"


def _lined_up_behind(ball, rel):
    """A goalie pose that sees `ball` (team frame) at `rel` while facing its clearance."""
    import math
    from behaviours.skills.kick_guard import forward_target
    target = forward_target(ball, clear_target(ball, DIMS, P))
    h = math.atan2(target[1] - ball[1], target[0] - ball[0])
    c, s = math.cos(h), math.sin(h)
    return (ball[0] - c * rel[0] + s * rel[1], ball[1] - s * rel[0] - c * rel[1], h)


def _ball_at(pose, rel):
    import math
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (pose[0] + c * rel[0] - s * rel[1], pose[1] + s * rel[0] + c * rel[1])


def test_intercept_holds_a_kick_asked_for_while_the_ball_stays_in_reach():
    from behaviours.skills.kick_hold import KickHold
    ball = (GOAL_X + 0.55, 0.2)
    pose = _lined_up_behind(ball, (0.20, 0.05))
    hold = KickHold()
    b = board(pose=pose, ball=ball)
    first = intercept(b, situation(b, P, DIMS), P, DIMS, hold)
    assert (first.sub_state, first.motion.kick_foot) == ("kick", "left")
    # the walk's last steps: the ball now 0.235 m ahead and 0.10 m out, past the window's
    # edge, where the kick still drives it: held; a goalie without the request aligns
    edge = board(pose=pose, ball=_ball_at(pose, (0.235, 0.10)), now=10.03)
    assert intercept(edge, situation(edge, P, DIMS), P, DIMS, hold).motion.kind == "kick"
    fresh = intercept(edge, situation(edge, P, DIMS), P, DIMS, KickHold())
    assert fresh.sub_state == "align" and fresh.motion.kind == "walk"
    # out of reach: given up
    far = board(pose=pose, ball=_ball_at(pose, (0.32, 0.05)), now=10.06)
    assert intercept(far, situation(far, P, DIMS), P, DIMS, hold).motion.kind != "kick"
