"""The automatic referee with scripted ball and robot positions (no robots, no physics)."""
from __future__ import annotations

import math

import pytest

from gamecontroller.game import Phase, SetPlayKind, State
from gamecontroller.referee import RefereeParams
from gamecontroller.referee_view import TeamWifi
from gamecontroller.wire import (GameControlReturnData, GameState, Penalty, SetPlay,
                                 decode_game_control_data, encode_return_data)
from tests.gamecontroller.scripted import ScriptedMatch, line


def two_teams(match: ScriptedMatch) -> ScriptedMatch:
    """Home (team 0) in the -x half, away in the +x half (first half), legal for kick-off."""
    match.add(0, 1, -4.3, 0.0)
    match.add(0, 2, -2.0, 1.0)
    match.add(0, 3, -1.0, -1.0)
    match.add(1, 1, 4.3, 0.0)
    match.add(1, 2, 2.0, -1.0)
    match.add(1, 3, 1.5, 1.5)
    return match


def last_packet(match: ScriptedMatch):
    data = next(d.packet for d in reversed(match.decisions) if d.packet is not None)
    return decode_game_control_data(data)


def test_ball_across_the_line_between_the_posts_scores():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.move_ball(line((3.8, 0.3), (4.8, 0.3)), touch="0/3")
    assert m.game.teams[0].score == 1
    assert m.game.state == State.READY and m.game.kicking_team == 1
    goals = m.events("goal")
    assert len(goals) == 1 and goals[0].data["team"] == 0
    assert m.ball[:2] == (0.0, 0.0)                      # placed on the centre mark
    p = last_packet(m)
    assert p.team(1).score == 1 and p.state == GameState.READY and p.kicking_team == 2


def test_ball_in_the_goal_but_not_fully_over_the_line_is_no_goal():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.move_ball(line((3.8, 0.0), (4.55, 0.0)), touch="0/3")  # centre over, ball not fully
    assert m.game.teams[0].score == 0 and m.game.state == State.PLAYING


def test_own_goal_counts_for_the_other_team():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.move_ball(line((-3.8, -0.2), (-4.8, -0.2)), touch="0/2")
    assert m.game.teams[1].score == 1 and m.game.teams[0].score == 0
    assert "own goal" in m.events("goal")[0].reason


@pytest.mark.parametrize("end_y, deflected", [(0.1, True), (1.2, False)])
def test_a_goalie_deflecting_a_shot_on_target_in_scores_no_own_goal(end_y, deflected):
    """The away striker shoots at the home goal; the home goalie touches the ball on its
    way, after a defender. Going in anyway (end_y 0.1 at the line): the shooter's goal.
    Going wide (1.2 m out at the line, the defenders turn it in): an own goal."""
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.run(10.5)
    m.move_ball(line((-2.0, 0.0), (-4.0, end_y * 2.0 / 2.5)), touch="1/2")   # 2 m/tick x 20: 10 m/s
    m.move_ball(line((-4.0, 0.1), (-4.2, 0.12), steps=5), touch="0/3")    # a defender first ...
    m.move_ball(line((-4.2, 0.12), (-4.8, 0.2)), touch="0/1")             # ... then the goalie
    goal = m.events("goal")[0]
    assert m.game.teams[1].score == 1
    assert ("deflected shot" in goal.reason) == deflected
    assert ("own goal" in goal.reason) == (not deflected)


def test_beside_the_post_by_the_attackers_is_a_goal_kick():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.run(10.5)                                   # kick-off over: ball free
    m.move_ball(line((3.8, 1.0), (4.8, 1.3)), touch="0/3")
    assert m.game.set_play == SetPlayKind.GOAL_KICK and m.game.kicking_team == 1
    assert m.ball[:2] == pytest.approx((4.5 - 0.6, 1.1))  # the goal area's corner, same side
    p = last_packet(m)
    assert p.set_play == SetPlay.GOAL_KICK and p.kicking_team == 2 and p.secondary_time == 30
    assert m.game.teams[0].score == 0


def test_beside_the_post_by_the_defenders_is_a_corner_kick():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.run(10.5)
    m.move_ball(line((3.8, -1.0), (4.8, -1.3)), touch="1/2")
    assert m.game.set_play == SetPlayKind.CORNER_KICK and m.game.kicking_team == 0
    assert m.ball[:2] == pytest.approx((4.5, -3.0))        # the corner on that side


def test_ball_over_the_touch_line_gives_a_kick_in_where_it_went_out():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.run(10.5)
    m.move_ball(line((1.0, 2.5), (1.4, 3.3)), touch="1/3")
    assert m.game.set_play == SetPlayKind.KICK_IN and m.game.kicking_team == 0
    # crossing of the touch line's outer edge (y = 3.025 + ball radius path) near x = 1.26
    assert m.ball[1] == pytest.approx(3.0)
    assert 1.2 < m.ball[0] < 1.3
    events = m.events("action")
    assert any("kick_in" in e.reason for e in events)
    # the kicking team plays the ball: ball free, the set play ends
    m.move_ball(line(m.ball[:2], (m.ball[0], 2.0)), touch="0/3")
    assert m.game.set_play == SetPlayKind.NONE


def test_2012_preset_throw_in_goes_one_metre_back_on_the_throw_in_line():
    m = ScriptedMatch(preset="spl2012")
    m.add(0, 1, -2.8, 0.0)
    m.add(0, 2, -1.0, 0.5)
    m.add(1, 1, 2.8, 0.0)
    m.add(1, 2, 1.0, -0.5)
    m.to_playing()
    m.run(10.5)
    m.robots["0/2"].pose = (0.6, 1.4, 0.0)                  # the kicker, by the ball
    m.move_ball(line((0.5, 1.5), (0.5, 2.3)), touch="0/2")   # home attacks +x
    assert m.game.set_play == SetPlayKind.NONE and m.game.state == State.PLAYING
    # farthest back of: 1 m behind where it went out (-0.5), 1 m behind the kicker (-0.4)
    assert m.ball[:2] == pytest.approx((0.5 - 1.0, 2.0 - 0.4))
    assert len(m.events("throw_in")) == 1
    m.robots["1/2"].pose = (0.9, 1.0, 0.0)                  # away kicks it out from afar
    m.move_ball(line((-0.5, 1.5), (-0.5, 2.3)), touch="1/2")
    # "back" for away is +x: 1 m behind the kicker (1.9) is farther back than 1 m behind
    # the exit (0.5)
    assert m.ball[:2] == pytest.approx((1.9, 1.6))
    assert len(m.events("throw_in")) == 2


def test_a_second_defender_in_the_goal_area_is_penalized_2012():
    m = ScriptedMatch(preset="spl2012")
    keeper = m.add(0, 1, -2.8, 0.0)
    defender = m.add(0, 2, -1.5, 0.5)
    m.add(1, 1, 2.8, 0.0)
    m.to_playing()
    m.robots[defender].pose = (-2.7, 0.6, 0.0)     # walks into the goal area
    m.run(0.1)
    player = m.game.teams[0].player(2)
    assert player.penalty == Penalty.ILLEGAL_POSITION
    assert m.game.teams[0].player(1).penalty == Penalty.NONE   # the goalie may be there
    assert player.penalty_remaining == pytest.approx(30.0, abs=0.15)
    assert "illegal defender" in m.events("penalty")[0].reason
    spot = m.robots[defender].pose
    assert spot[0] < 0 and abs(spot[1]) == pytest.approx(2.0 + 0.5)   # outside the touch line
    assert keeper in m.robots


def test_a_fourth_defender_in_the_goal_area_is_penalized_current_rules():
    m = two_teams(ScriptedMatch())
    m.add(0, 4, -2.5, 0.0)
    m.to_playing()
    for i, key in enumerate(("0/2", "0/3")):      # with the keeper: three, allowed
        m.robots[key].pose = (-4.2, -0.9 + 0.6 * i, 0.0)
        m.run(0.2)
    assert all(m.game.teams[0].player(n).penalty == Penalty.NONE for n in (1, 2, 3, 4))
    m.robots["0/4"].pose = (-4.0, 0.9, 0.0)       # a fourth player enters
    m.run(0.1)
    assert m.game.teams[0].player(4).penalty == Penalty.ILLEGAL_POSITION
    assert [m.game.teams[0].player(n).penalty for n in (1, 2, 3)] == [Penalty.NONE] * 3


def test_robot_leaving_the_field_is_penalized_and_returned_after_its_penalty_time():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.run(1.0)
    m.robots["1/3"].pose = (1.5, 3.65, 1.57)       # at the carpet's edge (3.7 m)
    m.tick()
    player = m.game.teams[1].player(3)
    assert player.penalty == Penalty.LEAVING_THE_FIELD
    removed = m.robots["1/3"].pose
    assert removed[0] == pytest.approx(4.5 - 1.3)  # in line with its own penalty mark (+x)
    assert removed[1] == pytest.approx(3.5) and removed[2] == pytest.approx(-math.pi / 2)
    m.run(44.5)
    assert player.penalty == Penalty.LEAVING_THE_FIELD
    m.run(1.0)
    assert player.penalty == Penalty.NONE
    returned = m.placements_of("1/3")[-1]
    assert returned.pose_field[:2] == pytest.approx((4.5 - 1.3, 3.0))
    assert "returned" in returned.reason
    assert [e.kind for e in m.events("unpenalize")] == ["unpenalize"]
    p = last_packet(m)
    assert p.team(2).players[2].penalty == Penalty.NONE


def test_penalty_shows_in_the_packet_with_seconds_left():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.robots["0/2"].pose = (-1.0, -3.69, 0.0)
    m.run(10.0)
    p = last_packet(m)
    info = p.team(1).players[1]
    assert info.penalty == Penalty.LEAVING_THE_FIELD
    assert 34 <= info.secs_till_unpenalised <= 36


def test_fallen_robot_is_penalized_after_the_timeout():
    m = two_teams(ScriptedMatch(params=RefereeParams(fallen_timeout=5.0)))
    m.to_playing()
    m.robots["0/3"].fallen = True
    m.run(4.9)
    assert m.game.teams[0].player(3).penalty == Penalty.NONE
    m.run(0.2)
    assert m.game.teams[0].player(3).penalty == Penalty.INACTIVE_PLAYER


def test_set_comes_early_when_every_robot_stands_in_position():
    m = two_teams(ScriptedMatch(overrides={"ready_duration": 45.0}))
    m.robots["0/2"].velocity = (0.2, 0.0)              # still walking to its position
    m.run_until(lambda: m.game.state == State.READY)
    m.run(8.0)
    assert m.game.state == State.READY
    m.robots["0/2"].velocity = (0.0, 0.0)
    m.run(1.1)
    assert m.game.state == State.SET
    assert any("in position" in e.reason for e in m.events("action"))


def test_inactive_robot_is_penalized_after_10_s_without_any_motion():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.robots["1/3"].head_frozen = True
    m.run(9.5)
    assert m.game.teams[1].player(3).penalty == Penalty.NONE
    assert m.game.teams[1].player(2).penalty == Penalty.NONE     # still, but looking around
    m.run(1.0)
    assert m.game.teams[1].player(3).penalty == Penalty.INACTIVE_PLAYER
    assert "inactive" in m.events("penalty")[0].reason


def test_motion_in_standby_penalizes_the_whole_team_until_set():
    m = two_teams(ScriptedMatch())
    m.run_until(lambda: m.game.state == State.STANDBY)
    m.tick()
    m.robots["1/3"].pose = (1.2, 1.5, 0.0)           # walks off before the ready signal
    m.tick()
    assert [m.game.teams[1].player(n).penalty for n in (1, 2, 3)] == \
        [Penalty.ILLEGAL_MOTION_IN_STANDBY] * 3
    assert m.game.teams[0].player(2).penalty == Penalty.NONE
    assert m.placements_of("1/3") == []               # penalized in place
    m.run_until(lambda: m.game.state == State.SET)
    m.tick()
    assert m.game.teams[1].player(3).penalty == Penalty.NONE    # lifted with the ready phase
    assert m.game.teams[1].player(2).penalty == Penalty.NONE


def test_a_robot_getting_up_in_standby_is_not_walking():
    m = two_teams(ScriptedMatch())
    m.run_until(lambda: m.game.state == State.STANDBY)
    m.tick()
    m.robots["1/3"].fallen = True                    # lying: the get-up shifts the torso
    m.robots["1/3"].pose = (1.2, 1.5, 0.0)
    m.tick()
    m.robots["1/3"].fallen = False                   # up where the get-up left it
    m.tick()
    assert m.game.teams[1].player(3).penalty == Penalty.NONE
    m.robots["1/3"].pose = (1.5, 1.5, 0.0)           # and then walks
    m.tick()
    assert m.game.teams[1].player(3).penalty == Penalty.ILLEGAL_MOTION_IN_STANDBY


def test_motion_in_set_is_penalized_in_place_and_moved_back():
    m = two_teams(ScriptedMatch())
    m.run_until(lambda: m.game.state == State.SET)
    m.tick()
    m.robots["1/2"].pose = (1.7, -1.0, 0.0)        # walks 0.3 m during SET
    m.tick()
    assert m.game.teams[1].player(2).penalty == Penalty.ILLEGAL_MOTION_IN_SET
    assert m.robots["1/2"].pose[:2] == pytest.approx((2.0, -1.0))   # put back, not removed


def test_a_robot_getting_up_in_set_is_not_moving_in_set():
    """A check match: the goalie fell in READY and its get-up in SET moved its torso 0.10 m."""
    m = two_teams(ScriptedMatch())
    m.run_until(lambda: m.game.state == State.SET)
    m.tick()
    m.robots["0/1"].fallen = True
    m.robots["0/1"].pose = (-4.1, 0.1, 0.0)        # the get-up shifts it 0.22 m
    m.tick()
    m.robots["0/1"].fallen = False
    m.tick()
    assert m.game.teams[0].player(1).penalty == Penalty.NONE
    m.robots["0/1"].pose = (-3.9, 0.1, 0.0)        # then it walks: 0.2 m from where it stood up
    m.tick()
    assert m.game.teams[0].player(1).penalty == Penalty.ILLEGAL_MOTION_IN_SET


def test_illegal_kick_off_position_at_set():
    m = two_teams(ScriptedMatch())
    m.robots["1/3"].pose = (-0.5, 2.0, 0.0)        # away robot in the home half
    m.robots["0/3"].pose = (0.3, 0.0, 0.0)         # kick-off player in the centre circle: legal
    m.run_until(lambda: m.game.state == State.SET)
    m.tick()
    assert m.game.teams[1].player(3).penalty == Penalty.ILLEGAL_POSITION_IN_SET
    assert m.game.teams[1].player(3).penalty_remaining == pytest.approx(15.0)
    assert m.game.teams[0].player(3).penalty == Penalty.NONE


def test_pushing_from_contact_with_a_robot_moving_into_another():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.run(10.5)
    m.robots["0/3"].pose, m.robots["0/3"].velocity = (1.0, 0.0, 0.0), (0.3, 0.0)
    m.robots["1/2"].pose = (1.25, 0.0, math.pi)
    m.ball = (3.0, 2.0, 0.05)                     # far from the ball: no free kick
    m.contacts = [("0/3", "1/2")]
    m.run(0.6)
    assert m.game.teams[0].player(3).penalty == Penalty.PLAYER_PUSHING
    assert m.game.teams[1].player(2).penalty == Penalty.NONE
    assert m.game.set_play == SetPlayKind.NONE


def test_pushing_near_the_ball_gives_a_pushing_free_kick():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.run(10.5)
    m.robots["1/2"].pose, m.robots["1/2"].velocity = (0.0, 0.5, 0.0), (0.0, -0.3)
    m.robots["0/3"].pose = (0.0, 0.25, 0.0)
    m.ball = (0.1, 0.3, 0.05)
    m.contacts = [("1/2", "0/3")]
    m.run(0.6)
    assert m.game.teams[1].player(2).penalty == Penalty.PLAYER_PUSHING
    assert m.game.set_play == SetPlayKind.PUSHING_FREE_KICK and m.game.kicking_team == 0


def test_pushing_into_a_robot_in_the_own_penalty_area_gives_a_penalty_kick():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.run(10.5)
    m.robots["0/2"].pose, m.robots["0/2"].velocity = (-3.6, 0.5, 0.0), (0.0, -0.3)
    m.robots["1/2"].pose = (-3.6, 0.25, 0.0)      # the attacker, in home's penalty area
    m.ball = (-3.5, 0.3, 0.05)
    m.contacts = [("0/2", "1/2")]
    m.run(0.6)
    assert m.game.teams[0].player(2).penalty == Penalty.PLAYER_PUSHING
    assert m.game.state == State.READY and m.game.set_play == SetPlayKind.PENALTY_KICK
    assert m.game.kicking_team == 1
    assert m.ball[:2] == pytest.approx((-4.5 + 1.3, 0.0))     # home's penalty mark
    assert last_packet(m).set_play == SetPlay.PENALTY_KICK


def test_dead_robot_is_picked_up_and_comes_back_when_alive():
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.robots["0/2"].alive = False
    m.tick()
    assert m.game.teams[0].player(2).penalty == Penalty.REQUEST_FOR_PICKUP
    assert abs(m.robots["0/2"].pose[1]) == pytest.approx(3.5)
    m.run(50.0)
    assert m.game.teams[0].player(2).penalty == Penalty.REQUEST_FOR_PICKUP   # still dead
    m.robots["0/2"].alive = True
    m.tick()
    assert m.game.teams[0].player(2).penalty == Penalty.NONE


def test_message_budget_from_wifi_counters_and_oversize_sanction():
    m = two_teams(ScriptedMatch(overrides={"message_budget": 10}))
    m.wifi = [TeamWifi(0, messages_sent=4), TeamWifi(1, messages_sent=0)]
    m.run(0.5)                                          # INITIAL: not counted
    assert m.game.teams[0].message_budget == 10
    m.to_playing()
    m.wifi = [TeamWifi(0, messages_sent=8), TeamWifi(1, messages_sent=0)]
    m.run(0.1)
    assert m.game.teams[0].message_budget == 6          # 4 counted (8 - 4 sent in INITIAL)
    assert last_packet(m).team(1).message_budget == 6
    m.move_ball(line((-3.8, 0.3), (-4.8, 0.3)), touch="1/2")
    assert m.game.teams[1].score == 1
    m.wifi = [TeamWifi(0, messages_sent=8), TeamWifi(1, messages_sent=1, oversize_messages=1)]
    m.tick()
    assert m.game.teams[1].illegal_communication and m.game.teams[1].score == 0
    assert len(m.events("illegal_communication")) == 1


def test_return_packets_are_read_and_bad_ones_counted():
    m = two_teams(ScriptedMatch())
    good = encode_return_data(GameControlReturnData(player_num=2, team_num=1, fallen=True))
    m.gc_returns = [good, b"RGrt\x04junk"]
    m.tick()
    assert m.referee.returns_rejected.accepted == 1
    assert m.referee.returns_rejected.by_field["length"] == 1
    assert m.referee._tracks["0/2"].last_return.fallen
    assert len(m.events("packet_rejected")) == 1


def test_packets_at_2_hz_and_on_every_change():
    m = two_teams(ScriptedMatch())
    decisions = m.run(0.9)                      # INITIAL: nothing changes
    sent = [d.tick for d in decisions if d.packet is not None]
    assert sent == [0, 50]
    m.run(0.2)                                  # STANDBY at 1.0 s: a packet at once
    assert m.decisions[100].packet is not None
    numbers = [decode_game_control_data(d.packet).packet_number
               for d in m.decisions if d.packet is not None]
    assert numbers == list(range(len(numbers)))


def test_whole_shortened_game_through_the_referee():
    m = two_teams(ScriptedMatch(overrides={"half_duration": 15.0}))
    states = []
    for d in m.run(70.0):
        if not states or states[-1] != d.state:
            states.append(d.state)
    assert states == ["INITIAL", "STANDBY", "READY", "SET", "PLAYING", "FINISHED",
                      "INITIAL", "STANDBY", "READY", "SET", "PLAYING", "FINISHED"]
    assert m.game.phase == Phase.SECOND_HALF and m.game.is_over()
    assert m.decisions[-1].game_over and not m.decisions[0].game_over
    # at half-time the teams put their robots into their new halves
    moved = m.placements_of("0/2")
    assert moved and moved[0].pose_field[:2] == pytest.approx((2.0, -1.0))
    assert abs(math.remainder(moved[0].pose_field[2] - math.pi, 2 * math.pi)) < 1e-9
    assert "half-time" in moved[0].reason
    # after half-time the home team defends +x: its packet TeamInfo is teams[1]
    p = last_packet(m)
    assert p.teams[1].team_number == 1 and not p.first_half


def test_penalty_shootout_set_up_goal_and_shot_over():
    m = two_teams(ScriptedMatch(overrides={"half_duration": 5.0, "shootout_after_draw": True,
                                           "shootout_shot_duration": 20.0}))
    m.run_until(lambda: m.game.phase == Phase.PENALTY_SHOOTOUT and m.game.state == State.SET)
    m.tick()
    # the home team shoots first, on the goal at +x: ball on that penalty mark
    assert m.ball[:2] == pytest.approx((4.5 - 1.3, 0.0))
    assert m.robots["0/2"].pose == pytest.approx((4.5 - 1.65, 0.0, 0.0))   # the striker
    assert m.robots["1/1"].pose == pytest.approx((4.5, 0.0, math.pi))      # the keeper
    assert abs(m.robots["0/3"].pose[1]) == pytest.approx(3.5)              # waits off the field
    m.run_until(lambda: m.game.state == State.PLAYING)
    m.move_ball(line(m.ball[:2], (4.8, 0.2)), touch="0/2")
    assert m.game.teams[0].score == 1 and m.game.teams[0].single_shots == 1
    assert m.game.state == State.FINISHED
    # the away team's shot: the sides swap, so it is on the same goal (rulebook); the
    # ball stops in front of it
    m.run_until(lambda: m.game.state == State.PLAYING)
    assert m.game.kicking_team == 1
    assert m.ball[:2] == pytest.approx((4.5 - 1.3, 0.0))
    assert m.robots["1/2"].pose[:2] == pytest.approx((4.5 - 1.65, 0.0))
    m.ball_contacts = ["1/2"]
    m.tick()
    m.ball_contacts = []
    m.ball = (3.6, 0.1, 0.05)
    m.run(2.5)
    assert m.game.state == State.FINISHED and m.game.teams[1].score == 0
    p = last_packet(m)
    assert p.game_phase.name == "PENALTYSHOOT" and p.team(1).penalty_shot == 1


def test_a_robot_penalized_over_half_time_returns_on_its_new_halfs_touch_line():
    m = two_teams(ScriptedMatch(overrides={"half_duration": 15.0}))
    m.to_playing()
    m.run(10.0)
    m.robots["1/3"].pose = (1.5, 3.65, 1.57)       # away leaves the field in its own (+x) half
    m.tick()
    assert m.game.teams[1].player(3).penalty == Penalty.LEAVING_THE_FIELD
    m.run_until(lambda: m.game.phase == Phase.SECOND_HALF and m.game.state == State.READY)
    assert m.game.teams[1].player(3).penalty == Penalty.NONE
    last = m.placements_of("1/3")[-1]
    # the away team defends -x now: on the touch line of that half (not of its first one)
    assert last.pose_field[0] == pytest.approx(-(4.5 - 1.3))
    assert abs(last.pose_field[1]) == pytest.approx(3.0)


def test_a_robot_whose_penalty_ends_as_set_begins_is_judged_at_its_re_entry_point():
    """Match team_5v5_3min r001 (20 December): the goalie's 45 s ended on the first tick of
    a kick-off's SET; it still stood at its removal spot, 0.5 m off the field, when the
    kick-off positions were judged, and got ILLEGAL_POSITION_IN_SET for waiting where the
    referee had put it."""
    from gamecontroller import actions as a
    m = two_teams(ScriptedMatch())
    m.to_playing()
    m.referee.penalize("0/1", Penalty.INACTIVE_PLAYER, "test: fallen")
    m.tick()
    assert m.robots["0/1"].pose[1] == pytest.approx(3.5)          # removed, off the field
    m.move_ball(line((3.8, 0.3), (4.8, 0.3)), touch="0/3")        # a goal: READY for the kick-off
    assert m.game.state == State.READY
    m.game.teams[0].player(1).penalty_timer.remaining = 0.0    # its time ends ...
    m.referee.apply(a.WaitForSetPlay(), "test: SET")            # ... as SET begins
    m.tick()
    assert m.game.state == State.SET
    assert m.game.teams[0].player(1).penalty == Penalty.NONE      # no ILLEGAL_POSITION_IN_SET
    assert m.robots["0/1"].pose[1] == pytest.approx(3.0)          # returned to the touch line


def test_a_robot_left_off_the_field_at_set_is_still_penalized():
    m = two_teams(ScriptedMatch())
    m.robots["0/2"].pose = (-2.0, 3.4, 0.0)                     # beyond the touch line
    m.run_until(lambda: m.game.state == State.SET)
    m.tick()
    assert m.game.teams[0].player(2).penalty == Penalty.ILLEGAL_POSITION_IN_SET
