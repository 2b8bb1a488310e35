"""FieldPlayer on hand-built blackboards: roles, the claim in its message, set plays,
penalized and READY, robots exchanging messages."""
import math

import msgspec
import pytest

from behaviours.team.claim_codec import decode_claim
from behaviours.team.collision_guard import escape_speed
from behaviours.team.field_player import FieldPlayer
from behaviours.team.params import TeamParams
from behaviours.team.shared_skills import SharedSkills
from behaviours.team import positions as pos
from field.presets import preset
from gamecontroller.wire import GameState, SetPlay
from robots.comm.team_message import TeamMessage
from robots.representations import (BallModel, Blackboard, Estimate, GameEvent, GameInfo, PoseModel,
                                    RobotObstacle, TeamBallModel, Teammate)

RULES = preset("current")


def board(number, pose, ball_team=None, now=10.0, state=GameState.PLAYING, **game):
    b = Blackboard(number, 7)
    b.sim_time = now
    ball = BallModel()
    if ball_team is not None:
        dx, dy = ball_team[0] - pose[0], ball_team[1] - pose[1]
        c, s = math.cos(pose[2]), math.sin(pose[2])
        ball = BallModel(valid=True, seen=True, rel=(c * dx + s * dy, -s * dx + c * dy), team=ball_team, age=0.0)
    b.estimate = Estimate(pose=PoseModel(pose_team=pose, std=(0.1, 0.1, 0.1), is_lost=False), ball=ball,
                          team_ball=TeamBallModel(team=ball_team, balls_visible_to_team=1 if ball_team else 0))
    b.game = GameInfo(state=state, **game)
    return b


def as_message(number, b, out):
    est = b.estimate
    return TeamMessage(player_number=number, team_number=7, pose_team=est.pose.pose_team,
                       ball_team=est.ball.team or (0.0, 0.0), ball_valid=est.ball.valid, fallen=est.fallen,
                       penalized=b.game.penalized, role=out.intent.role, time_to_ball=out.intent.time_to_ball,
                       extra=out.intent.extra, sim_time=b.sim_time)


def test_alone_it_strikes_and_claims_in_its_message():
    fp = FieldPlayer(2, rules=RULES)
    out = fp.decide(board(2, (-1.0, 0.0, 0.0), (0.0, 0.0)))
    assert out.decision.role == "striker" and out.decision.sub_state == "strike"
    assert out.intent.role == "striker" and out.intent.urgent
    claim = decode_claim(out.intent.extra)
    assert claim.claims_striker and claim.strength == pytest.approx(out.intent.time_to_ball, abs=0.01)
    assert claim.kick_target_team == (RULES.field.half_length, 0.0)
    assert out.motion.kind == "walk"
    again = fp.decide(board(2, (-1.0, 0.0, 0.0), (0.0, 0.0), now=10.03))
    assert not again.intent.urgent                       # nothing changed for the team
    # what the debug stream and the message carry: the values as a dict (robot_process.
    # debug_message), the extra's bytes (runtime._team_message)
    values = msgspec.msgpack.decode(msgspec.msgpack.encode(dict(again.decision.values)))
    assert values["claims"] is True and values["time_to_ball"] == pytest.approx(again.intent.time_to_ball, abs=1e-3)
    assert type(bytes(again.intent.extra)) is bytes and decode_claim(bytes(again.intent.extra)).claims_striker


def test_kicks_when_the_ball_is_close_in_front():
    out = FieldPlayer(2, rules=RULES).decide(board(2, (0.0, 0.0, 0.0), (0.15, 0.03)))
    assert out.motion.kind == "kick" and out.motion.kick_foot == "left"


def test_from_the_middle_with_no_opponent_near_it_carries_the_ball_on():
    """carry.py: lined up for a kick at the goal 4.3 m away, nobody near: a dribble."""
    fp = FieldPlayer(2, rules=RULES, skills=SharedSkills())
    out = fp.decide(board(2, (0.0, 0.0, 0.0), (0.2, 0.03)))
    assert out.motion.kind == "walk" and out.motion.walk[0] > 0.1
    assert out.decision.values["skill"] == "dribble" and out.decision.values["carry"] is True


def test_from_the_middle_with_an_opponent_near_it_kicks():
    b = board(2, (0.0, 0.0, 0.0), (0.2, 0.03))
    # an opponent 0.9 m from the ball, to the side: no block of the shot, but no carry
    b.estimate = msgspec.structs.replace(b.estimate, robots=(RobotObstacle(rel=(0.2, -0.9), side="opponent"),))
    out = FieldPlayer(2, rules=RULES, skills=SharedSkills()).decide(b)
    assert out.motion.kind == "kick" and out.decision.values["carry"] is False


def test_our_kick_off_is_kicked_not_carried():
    b = board(2, (-0.2, 0.0, 0.0), (0.0, 0.03), set_play=SetPlay.NONE, our_kick_off=True, secondary_time=8.0)
    out = FieldPlayer(2, rules=RULES, skills=SharedSkills()).decide(b)
    assert out.motion.kind == "kick"


def test_three_players_exchanging_messages_settle_on_one_striker_and_the_roles():
    poses = {2: (-0.5, 0.2, 0.0), 3: (-2.5, 1.0, 0.0), 4: (-3.0, -1.0, 0.0)}
    players = {n: FieldPlayer(n, rules=RULES) for n in poses}
    heard = {n: {} for n in poses}
    for k in range(20):
        now = 10.0 + 0.03 * k
        outs = {}
        for n, fp in players.items():
            b = board(n, poses[n], (0.5, 0.0), now=now)
            b.teammates = dict(heard[n])
            outs[n] = (b, fp.decide(b))
        for n, (b, out) in outs.items():
            for m in poses:
                if m != n:
                    heard[m][n] = Teammate(as_message(n, b, out), now)
    roles = {n: out.decision.role for n, (_, out) in outs.items()}
    assert roles == {2: "striker", 3: "supporter", 4: "defender"}
    assert [n for n, (_, out) in outs.items() if decode_claim(out.intent.extra).claims_striker] == [2]
    d = outs[4][1]
    assert d.decision.sub_state == "defend" and d.decision.values["striker"] == 2


def test_penalized_stands_without_role_or_claim():
    fp = FieldPlayer(3, rules=RULES)
    fp.decide(board(3, (-1.0, 0.0, 0.0), (0.0, 0.0)))
    fp.on_event(GameEvent(kind="penalized", tick=1, sim_time=10.0))
    out = fp.decide(board(3, (-1.0, 0.0, 0.0), (0.0, 0.0), penalized=True))
    assert out.motion.kind == "stand" and out.intent.role == "none"
    assert not decode_claim(out.intent.extra).claims_striker and out.intent.urgent


def test_ready_walks_to_its_kick_off_slot():
    fp = FieldPlayer(2, rules=RULES)
    b = board(2, (-3.0, -2.0, 0.0), state=GameState.READY, our_kick_off=False)
    out = fp.decide(b)
    assert out.decision.sub_state == "ready_position" and out.motion.kind == "walk"
    target = pos.ready_pose(0, False, RULES.field)
    assert target[0] < -RULES.field.centre_circle_diameter / 2
    assert not decode_claim(out.intent.extra).claims_striker
    assert out.decision.role == "striker" and out.intent.role == "none"   # the slot, not a claim


@pytest.mark.parametrize("state", [GameState.INITIAL, GameState.SET, GameState.FINISHED, GameState.STANDBY])
def test_stands_outside_ready_and_playing(state):
    out = FieldPlayer(2, rules=RULES).decide(board(2, (-1.0, 0.0, 0.0), (0.0, 0.0), state=state))
    assert out.motion.kind == "stand" and out.decision.sub_state == "stand"


def test_their_free_kick_the_striker_walls_at_the_rules_distance():
    fp = FieldPlayer(2, rules=RULES)
    b = board(2, (1.0, 2.0, 0.0), (1.5, 3.0), set_play=SetPlay.KICK_IN, our_kick_off=False)
    out = fp.decide(b)
    assert out.decision.sub_state == "set_play_wall" and out.intent.intention == "defend"


def test_our_free_kick_the_striker_takes_it():
    b = board(2, (1.0, 2.0, 0.0), (1.5, 3.0), set_play=SetPlay.KICK_IN, our_kick_off=True)
    assert FieldPlayer(2, rules=RULES).decide(b).decision.sub_state == "strike"


def test_clears_to_a_wing_under_pressure_in_the_own_half():
    b = board(2, (-2.6, 0.5, 0.0), (-2.0, 0.5))
    rel = (0.9, 0.0)   # an opponent 0.3 m beyond the ball
    b.estimate = msgspec.structs.replace(b.estimate, robots=(RobotObstacle(rel=rel, side="opponent"),))
    out = FieldPlayer(2, rules=RULES).decide(b)
    target = decode_claim(out.intent.extra).kick_target_team
    assert target[0] == pytest.approx(0.0) and target[1] > 2.0


def test_no_ball_known_the_striker_searches_and_tracks():
    out = FieldPlayer(2, rules=RULES).decide(board(2, (-1.0, 0.0, 0.0)))
    assert out.decision.sub_state == "search" and out.decision.head_action == "track_ball"


def test_a_teammates_malformed_extra_is_reported_not_fatal():
    b = board(2, (-1.0, 0.0, 0.0), (0.0, 0.0))
    b.teammates = {3: Teammate(TeamMessage(player_number=3, team_number=7, extra=b"T\x07bad bytes"), 9.9)}
    out = FieldPlayer(2, rules=RULES).decide(b)
    assert "version" in out.decision.values["extra_error"]


def test_fallen_drops_the_claim_and_stands():
    fp = FieldPlayer(2, rules=RULES)
    fp.decide(board(2, (-1.0, 0.0, 0.0), (0.0, 0.0)))
    b = board(2, (-1.0, 0.0, 0.0), (0.0, 0.0), now=10.1)
    b.estimate = msgspec.structs.replace(b.estimate, fallen=True)
    out = fp.decide(b)
    assert out.decision.sub_state == "fallen" and not decode_claim(out.intent.extra).claims_striker
    assert out.intent.urgent


def test_lying_beside_a_lower_numbered_fallen_teammate_it_waits_for_its_getup():
    P = TeamParams()

    def lying(number, now, mates):
        b = board(number, (-1.0, 0.0, 0.0), (0.0, 0.0), now=now)
        b.estimate = msgspec.structs.replace(b.estimate, fallen=True)
        b.teammates = {n: Teammate(TeamMessage(player_number=n, team_number=7, pose_team=xy + (0.0,),
                                               fallen=fallen, sim_time=now - 1.0), now - 1.0)
                       for n, xy, fallen in mates}
        return b

    waiting = FieldPlayer(4, rules=RULES)
    out = waiting.decide(lying(4, 10.0, [(3, (-1.5, 0.2), True)]))       # 0.54 m away, lower number
    assert out.decision.sub_state == "fallen_wait" and out.motion.kind == "limp"
    # the other robot does not wait for it, nor does one whose near teammate stands or is far
    assert FieldPlayer(3, rules=RULES).decide(lying(3, 10.0, [(4, (-1.0, 0.0), True)])).motion.kind == "stand"
    assert FieldPlayer(4, rules=RULES).decide(lying(4, 10.0, [(3, (-1.5, 0.2), False)])).motion.kind == "stand"
    assert FieldPlayer(4, rules=RULES).decide(lying(4, 10.0, [(3, (-2.5, 0.0), True)])).motion.kind == "stand"
    # a get-up the motion has started already is not stopped
    getting_up = lying(4, 10.1, [(3, (-1.5, 0.2), True)])
    getting_up.active_motion = "getup_back"
    assert FieldPlayer(4, rules=RULES).decide(getting_up).motion.kind == "stand"
    # it waits at most getup_wait_max from its fall
    late = waiting.decide(lying(4, 10.0 + P.getup_wait_max + 0.1, [(3, (-1.5, 0.2), True)]))
    assert late.decision.sub_state == "fallen" and late.motion.kind == "stand"
    # ... and again before its next attempt, when that one fell back while the lower robot
    # still lies (the two would otherwise start again at the same tick)
    t = 10.0 + P.getup_wait_max + 0.2
    attempt = lying(4, t, [(3, (-1.5, 0.2), True)])
    attempt.active_motion = "getup_back"
    assert waiting.decide(attempt).decision.sub_state == "fallen"
    again = lying(4, t + 5.0, [(3, (-1.5, 0.2), True)])
    again.active_motion = "fallen"                         # fell back: lying again
    assert waiting.decide(again).decision.sub_state == "fallen_wait"
    over = lying(4, t + 5.0 + P.getup_wait_max + 0.1, [(3, (-1.5, 0.2), True)])
    over.active_motion = "fallen"
    assert waiting.decide(over).decision.sub_state == "fallen"


def test_in_ready_too_a_robot_lying_beside_a_lower_numbered_fallen_teammate_waits():
    # after a goal (READY) two teammates lying together got up at once and knocked each
    # other's get-ups until the referee removed one; the wait was PLAYING's only
    def lying(number, mate_fallen):
        b = board(number, (-1.0, 0.0, 0.0), (0.0, 0.0), state=GameState.READY)
        b.estimate = msgspec.structs.replace(b.estimate, fallen=True)
        b.teammates = {3: Teammate(TeamMessage(player_number=3, team_number=7, pose_team=(-1.5, 0.2, 0.0),
                                               fallen=mate_fallen, sim_time=9.0), 9.0)}
        return b

    out = FieldPlayer(4, rules=RULES).decide(lying(4, True))
    assert out.decision.sub_state == "fallen_wait" and out.motion.kind == "limp"
    # with the teammate standing it lies for the motion's get-up, not walking to its READY pose
    out = FieldPlayer(4, rules=RULES).decide(lying(4, False))
    assert out.decision.sub_state == "fallen" and out.motion.kind == "stand"
    # standing in READY it walks to its pose as before
    up = board(4, (-1.0, 0.0, 0.0), (0.0, 0.0), state=GameState.READY)
    assert FieldPlayer(4, rules=RULES).decide(up).decision.sub_state == "ready_position"


def test_lying_by_an_opponent_it_tosses_a_seeded_coin_to_wait_before_its_getup():
    P = TeamParams(getup_yield_share=0.5)      # off by default (TeamParams)

    def lying(now, tracks=(RobotObstacle((0.4, 0.1), side="opponent"),), motion="fallen"):
        b = board(2, (-1.0, 0.0, 0.0), (0.0, 0.0), now=now)
        b.estimate = msgspec.structs.replace(b.estimate, fallen=True, robots=tracks)
        b.active_motion = motion
        return b

    def first_attempt_waits(seed):
        fp = FieldPlayer(2, P, rules=RULES, seed=seed)
        first = fp.decide(lying(10.0)).decision.sub_state
        later = fp.decide(lying(10.0 + P.getup_yield_wait + 0.05)).decision.sub_state
        assert later == "fallen"                           # the wait is bounded
        return first == "fallen_wait"

    # off by default: no coin, no wait
    assert not any(FieldPlayer(2, rules=RULES, seed=s).decide(lying(10.0)).decision.sub_state == "fallen_wait"
                   for s in range(12))
    coins = [first_attempt_waits(seed) for seed in range(40)]
    assert coins == [first_attempt_waits(seed) for seed in range(40)]   # seeded: the same again
    assert 10 <= sum(coins) <= 30                                       # about half wait
    # no wait: nobody near, a teammate's track, a track too old or too far
    for tracks in [(), (RobotObstacle((0.4, 0.1), side="team"),),
                   (RobotObstacle((0.4, 0.1), side="opponent", age=P.getup_yield_age + 0.5),),
                   (RobotObstacle((P.getup_yield_distance + 0.1, 0.0), side="unknown"),)]:
        assert not any(FieldPlayer(2, P, rules=RULES, seed=s).decide(lying(10.0, tracks)).decision.sub_state
                       == "fallen_wait" for s in range(12))
    # a teammate says it lies near: the jersey rule decides, not the coin
    mate_near = lying(10.0, (RobotObstacle((0.4, 0.1), side="unknown"),))
    mate_near.teammates = {5: Teammate(TeamMessage(player_number=5, team_number=7, pose_team=(-1.3, 0.2, 0.0),
                                                   fallen=True, sim_time=9.0), 9.0)}
    assert not any(FieldPlayer(2, P, rules=RULES, seed=s).decide(mate_near).decision.sub_state == "fallen_wait"
                   for s in range(12))
    # a get-up that fell back early: the coin again (something is in the way), though
    # lying has aged the tracks
    early = 0
    for seed in range(40):
        fp = FieldPlayer(2, P, rules=RULES, seed=seed)
        if fp.decide(lying(10.0)).decision.sub_state == "fallen_wait":
            continue
        fp.decide(lying(10.1, motion="getup_front"))
        old = (RobotObstacle((0.4, 0.1), side="opponent", age=4.0),)
        early += fp.decide(lying(14.0, old)).decision.sub_state == "fallen_wait"
    assert 3 <= early <= 17
    # after a get-up that fell back late in the fall, no wait: it would end past the 20 s rule
    waits_late = 0
    for seed in range(12):
        fp = FieldPlayer(2, P, rules=RULES, seed=seed)
        t = 10.0
        while fp.decide(lying(t)).decision.sub_state == "fallen_wait":
            t += 0.1
        fp.decide(lying(t + 0.1, motion="getup_back"))
        # the back get-up sits up: the estimate says upright while it still runs
        sitting = board(2, (-1.0, 0.0, 0.0), (0.0, 0.0), now=t + 3.0)
        sitting.active_motion = "getup_back"
        fp.decide(sitting)
        waits_late += fp.decide(lying(t + 6.0)).decision.sub_state == "fallen_wait"
    assert waits_late == 0


def test_a_ball_in_the_own_goal_area_is_the_goalies():
    dims = RULES.field
    ball = (-dims.half_length + 0.3, 0.2)
    out = FieldPlayer(2, rules=RULES).decide(board(2, (-3.0, 0.5, 3.0), ball))
    assert out.decision.sub_state == "hold_goal_area"
    assert decode_claim(out.intent.extra).ball_in_own_goal_area


def test_their_kick_off_keeps_out_of_the_centre_circle_until_the_ball_is_free():
    b = board(2, (-1.0, 0.3, 0.0), (0.0, 0.0), our_kick_off=False, secondary_time=8)
    out = FieldPlayer(2, rules=RULES).decide(b)
    assert out.decision.sub_state == "set_play_wall"
    wall = pos.set_play_wall_position((0.0, 0.0), RULES.field, TeamParams(), RULES.field.centre_circle_diameter / 2)
    assert math.hypot(*wall[:2]) > RULES.field.centre_circle_diameter / 2
    free = FieldPlayer(2, rules=RULES).decide(board(2, (-1.0, 0.3, 0.0), (0.0, 0.0), our_kick_off=False))
    assert free.decision.sub_state == "strike"


def test_a_wing_clearance_from_near_the_halfway_line_is_turned_forward():
    # the wing point (0, 2.5) from a ball at (-0.3, 0.1) is 83 deg off +x: with the kick's
    # 0.25 rad tolerance the ball could leave towards the own goal
    b = board(2, (-0.6, 0.1, 0.0), (-0.3, 0.1))
    b.estimate = msgspec.structs.replace(b.estimate, robots=(RobotObstacle(rel=(0.6, 0.2), side="opponent"),))
    out = FieldPlayer(2, rules=RULES).decide(b)
    tx, ty = decode_claim(out.intent.extra).kick_target_team
    angle = math.atan2(ty - 0.1, tx + 0.3)
    assert 0.0 < angle <= math.radians(60.0) + 1e-3
    assert tx > 0.5                                    # forward, still towards the wing


def test_standing_beside_a_fallen_teammate_it_steps_out_of_its_way():
    # the ball in the own goal area, the striker at its hold spot outside it, the goalie
    # lying 0.3 m away (match r002 of the 721320d check: the goalie's get-ups failed
    # against the standing striker for 20 s)
    P = TeamParams()
    dims = RULES.field
    ball = (-dims.half_length + 0.42, 0.0)
    spot = pos.goal_area_hold_spot(ball, dims, P)
    me = (spot[0], spot[1], pos.facing(spot, ball))
    fp = FieldPlayer(4, rules=RULES)
    b = board(4, me, ball)
    assert fp.decide(b).motion.kind == "stand"          # at its spot: nothing to walk to
    goalie = (spot[0] - 0.3, spot[1], 0.0)
    b = board(4, me, ball, now=10.03)
    b.teammates = {1: Teammate(TeamMessage(player_number=1, team_number=7, pose_team=goalie, fallen=True,
                                           role="goalie", sim_time=9.0), 9.0)}
    out = fp.decide(b)
    assert out.decision.sub_state == "hold_goal_area" and out.motion.kind == "walk"
    # its step is away from the goalie, in the robot frame
    c, s = math.cos(me[2]), math.sin(me[2])
    away = (c * (me[0] - goalie[0]) + s * (me[1] - goalie[1]), -s * (me[0] - goalie[0]) + c * (me[1] - goalie[1]))
    f, l, _ = out.motion.walk
    n = math.hypot(*away)
    assert (f * away[0] + l * away[1]) / n == pytest.approx(escape_speed(away[0] / n, away[1] / n, P), abs=1e-6)
