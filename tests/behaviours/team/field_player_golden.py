"""Recorded field-player decisions: the inputs and the full BehaviourOutput of
FieldPlayer.decide, to check that a change meant to be pure (speed) decides the same.

`python tests/behaviours/team/field_player_golden.py --write` runs a short 5v5 in one
process (as match/bench/stack.py, with the team messages delivered to the teammates on the
next tick), records every field player's blackboard (a snapshot: body and sensor left out,
the behaviour reads neither) and events in order, then replays each robot's sequence
through fresh FieldPlayers under several game-state variants (READY, set plays, penalty
kick, their kick-off, penalized, fallen, a fixed role) and stores every output
(data/field_player_golden.pickle.gz). test_field_player_golden.py replays the same streams
through the current code and compares.
"""
from __future__ import annotations

import gzip
import os
import pickle
import sys

import msgspec

HERE = os.path.dirname(os.path.abspath(__file__))
GOLDEN = os.path.join(HERE, "data", "field_player_golden.pickle.gz")
REPO = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
if REPO not in sys.path:
    sys.path.insert(0, REPO)   # this checkout's code, also when run as a script


def variants():
    """name -> (GameInfo changes, estimate fallen override or None, fixed role)."""
    from gamecontroller.wire import GameState, SetPlay
    return {
        "playing": ({}, None, ""),
        "ready_ours": ({"state": GameState.READY, "our_kick_off": True}, None, ""),
        "ready_theirs": ({"state": GameState.READY, "our_kick_off": False}, None, ""),
        "ready_penalty": ({"state": GameState.READY, "set_play": SetPlay.PENALTY_KICK, "our_kick_off": False}, None, ""),
        "kick_in_theirs": ({"set_play": SetPlay.KICK_IN, "our_kick_off": False}, None, ""),
        "goal_kick_ours": ({"set_play": SetPlay.GOAL_KICK, "our_kick_off": True}, None, ""),
        "corner_theirs": ({"set_play": SetPlay.CORNER_KICK, "our_kick_off": False}, None, ""),
        "penalty_ours": ({"set_play": SetPlay.PENALTY_KICK, "our_kick_off": True}, None, ""),
        "penalty_theirs": ({"set_play": SetPlay.PENALTY_KICK, "our_kick_off": False}, None, ""),
        "their_kickoff": ({"secondary_time": 8, "our_kick_off": False}, None, ""),
        "set": ({"state": GameState.SET}, None, ""),
        "penalized": ({"penalized": True}, None, ""),
        "fallen": ({}, True, ""),
        "fixed_defender": ({}, None, "defender"),
        "fixed_supporter": ({}, None, "supporter"),
    }


def snapshot(board):
    from robots.representations import Blackboard
    s = Blackboard(board.player_number, board.team_number, board.teammate_timeout)
    s.tick, s.sim_time, s.game = board.tick, board.sim_time, board.game
    s.estimate = msgspec.structs.replace(board.estimate, body=None)
    s.teammates = dict(board.teammates)
    s.active_motion = board.active_motion
    return s


def apply_variant(board, variant):
    """A copy of `board` with the variant's game changes (and fallen)."""
    from robots.representations import Blackboard
    game_changes, fallen, _ = variant
    s = Blackboard(board.player_number, board.team_number, board.teammate_timeout)
    s.tick, s.sim_time, s.active_motion = board.tick, board.sim_time, board.active_motion
    s.teammates = board.teammates
    s.game = msgspec.structs.replace(board.game, **game_changes) if game_changes else board.game
    s.estimate = msgspec.structs.replace(board.estimate, fallen=fallen) if fallen is not None else board.estimate
    return s


def make_player(number: int, fixed_role: str):
    from behaviours.team.field_player import FieldPlayer
    from behaviours.team.params import TeamParams
    from behaviours.team.shared_skills import SharedHead, SharedSkills
    from field.presets import preset
    params = TeamParams()
    return FieldPlayer(number, params, preset("current"), skills=SharedSkills(params), head=SharedHead(),
                       fixed_role=fixed_role)


def replay(stream, variant):
    """The outputs of a fresh FieldPlayer fed one robot's recorded stream under `variant`."""
    number = stream["number"]
    player = make_player(number, variant[2])
    outputs = []
    for kind, item in stream["items"]:
        if kind == "event":
            player.on_event(item)
        else:
            outputs.append(player.decide(apply_variant(item, variant)))
    return outputs


def make_goalie():
    from behaviours.goalie import Goalie, GoalieParams
    from field.presets import preset
    return Goalie(GoalieParams(), preset("current").field)


def replay_goalie(stream):
    """The outputs of a fresh goalie fed a goalie's recorded stream (the shared skills)."""
    goalie = make_goalie()
    outputs = []
    for kind, item in stream["items"]:
        if kind == "event":
            goalie.on_event(item)
        else:
            outputs.append(goalie.decide(item))
    return outputs


def record(ticks: int, seed: int, goalies: bool = False) -> list[dict]:
    """Each field player's (`goalies`: each goalie's) stream: [("board", Blackboard) |
    ("event", GameEvent)] in order."""
    from behaviours.team.field_player import FieldPlayer
    from match import config as mc
    from gamecontroller import wire
    from match.robot_process import build_runtime, parse_args
    from match.world.robot_senses import RobotSenses
    from match.world.server import build_world
    from robots.interface import decode_sensor_frame, encode
    players = 5
    conf = mc.resolve({"match": {"id": "golden", "players": players, "seed": seed}})
    world = build_world(conf)
    senses = RobotSenses(world, conf.seed)
    runtimes, streams = {}, []
    for rid in world.robot_ids:
        args = parse_args(["--match-id", "golden", "--team", str(rid.team), "--number", str(rid.number),
                           "--connect", "tcp/127.0.0.1:0", "--seed", str(seed), "--players", str(players)])
        rt = build_runtime(args, None)
        runtimes[rid] = rt
        if isinstance(rt.behaviour, FieldPlayer) != goalies:
            stream = {"team": rid.team, "number": rid.number, "items": []}
            streams.append(stream)
            beh, items = rt.behaviour, stream["items"]

            def decide(board, _orig=beh.decide, _items=items):
                snap = snapshot(board)
                _items.append(("board", snap))
                return _orig(snap)

            def on_event(event, _orig=beh.on_event, _items=items):
                _items.append(("event", event))
                _orig(event)
            beh.decide, beh.on_event = decide, on_event
    # PLAYING as in match/bench/stack.py, with a message budget so the robots talk
    packet = wire.encode_game_control_data(wire.GameControlData(
        players_per_team=players, state=wire.GameState.PLAYING, kicking_team=1, secs_remaining=600,
        teams=(wire.TeamInfo(team_number=1, message_budget=1200), wire.TeamInfo(team_number=2, message_budget=1200))))
    inbox = {rid: [] for rid in runtimes}
    for k in range(ticks):
        gc = packet if k % 50 == 0 else None
        actuators, outbox = {}, {rid: [] for rid in runtimes}
        for rid, rt in runtimes.items():
            frame, team_out, _ = rt.step(decode_sensor_frame(encode(senses(rid))), inbox[rid], gc)
            actuators[rid] = frame
            for other in runtimes:
                if other.team == rid.team and other != rid:
                    outbox[other].extend(team_out)
        inbox = outbox
        world.step(actuators)
    return streams


def write(ticks: int = 1200, seed: int = 1) -> None:
    streams = record(ticks, seed)
    golden = {"streams": streams, "outputs": {}}
    for name, variant in variants().items():
        golden["outputs"][name] = [replay(s, variant) for s in streams]
    os.makedirs(os.path.dirname(GOLDEN), exist_ok=True)
    with gzip.open(GOLDEN, "wb", compresslevel=9) as f:
        pickle.dump(golden, f, protocol=pickle.HIGHEST_PROTOCOL)
    calls = sum(len(o) for outs in golden["outputs"].values() for o in outs)
    print(f"{GOLDEN}: {len(streams)} streams, {calls} recorded outputs, {os.path.getsize(GOLDEN)} bytes")


def load() -> dict:
    with gzip.open(GOLDEN, "rb") as f:
        return pickle.load(f)


def write_goalies(ticks: int = 1200, seed: int = 1) -> None:
    """Adds the goalies' streams and outputs to the recording."""
    golden = load()
    streams = record(ticks, seed, goalies=True)
    golden["goalie_streams"] = streams
    golden["goalie_outputs"] = [replay_goalie(s) for s in streams]
    with gzip.open(GOLDEN, "wb", compresslevel=9) as f:
        pickle.dump(golden, f, protocol=pickle.HIGHEST_PROTOCOL)
    print(f"{GOLDEN}: {len(streams)} goalie streams, {sum(map(len, golden['goalie_outputs']))} outputs")


if __name__ == "__main__":
    if "--write" in sys.argv:
        write()
    elif "--write-goalies" in sys.argv:
        write_goalies()
    else:
        print(__doc__)
        sys.exit(2)
