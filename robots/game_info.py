"""The game as one robot knows it: read from the GameController packets it receives
(robots.representations.GameInfo, with the wire enums).

Without any packet (no GameController in the match) the robot plays: state PLAYING.
"""
from __future__ import annotations

from gamecontroller import wire
from robots.representations import GameInfo



def game_info_from_packet(packet: wire.GameControlData, team_number: int, player_number: int) -> GameInfo:
    """The robot's view of `packet`; ValueError if its team is not in the packet."""
    own = packet.team(team_number)
    if own is None:
        raise ValueError(f"team_number: {team_number}; allowed: "
                         f"{[t.team_number for t in packet.teams]} (the packet's teams)")
    opponent = packet.teams[1] if packet.teams[0] is own else packet.teams[0]
    robot = own.players[player_number - 1] if 1 <= player_number <= len(own.players) else None
    penalty = robot.penalty if robot is not None else wire.Penalty.NONE
    kicking = packet.kicking_team
    return GameInfo(
        state=packet.state, set_play=packet.set_play, first_half=packet.first_half,
        our_kick_off=kicking in (team_number, wire.KICKING_TEAM_NONE),
        penalized=penalty != wire.Penalty.NONE, penalty=penalty,
        secs_remaining=packet.secs_remaining, secondary_time=packet.secondary_time,
        own_score=own.score, opponent_score=opponent.score, left_team=packet.teams[0] is own,
        message_budget=own.message_budget,
        have_packet=True, packet_number=packet.packet_number)
