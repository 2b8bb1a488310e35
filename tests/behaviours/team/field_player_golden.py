"""Recorded field-player decisions: the inputs and the full BehaviourOutput of
FieldPlayer.decide, to check that a change meant to be pure (speed) decides the same.

`build()` runs a short 5v5 in one process (as match/bench/stack.py, with the team messages
delivered to the teammates on the next tick), records every field player's and goalie's
blackboard (a snapshot: body and sensor left out, the behaviour reads neither) and events
in order, then replays each robot's sequence through fresh behaviours under several
game-state variants (READY, set plays, penalty kick, their kick-off, penalized, fallen, a
fixed role) and keeps every output.

Across two trees (a change meant not to alter decisions, e.g. for speed): on the tree
before it `python tests/behaviours/team/field_player_golden.py --write FILE`, on the tree
after it `... --check FILE` (prints JSON; exit 1 at the first output that differs). The
recording is generated data (about 3 MB): it stays outside git (default under out/).
test_field_player_golden.py builds one in the test run and checks that a replay through
fresh behaviours gives the same outputs (no state leaks between instances or calls).
"""
from __future__ import annotations

import gzip
import os
import pickle
import sys

import msgspec

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
DEFAULT_FILE = os.path.join(REPO, "out", "golden", "field_player_golden.pickle.gz")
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


def build(ticks: int = 1200, seed: int = 1) -> dict:
    """The recorded streams and every output of the current code."""
    streams = record(ticks, seed)
    golden = {"streams": streams, "outputs": {}}
    for name, variant in variants().items():
        golden["outputs"][name] = [replay(s, variant) for s in streams]
    golden["goalie_streams"] = record(ticks, seed, goalies=True)
    golden["goalie_outputs"] = [replay_goalie(s) for s in golden["goalie_streams"]]
    return golden


def save(golden: dict, path: str) -> None:
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with gzip.open(path, "wb", compresslevel=9) as f:
        pickle.dump(golden, f, protocol=pickle.HIGHEST_PROTOCOL)


def load(path: str) -> dict:
    with gzip.open(path, "rb") as f:
        return pickle.load(f)


def check(golden: dict) -> dict:
    """Replays every recorded stream through the current code; the first output that
    differs raises AssertionError naming variant, robot and call."""
    compared = 0
    for name, variant in variants().items():
        for stream, want in zip(golden["streams"], golden["outputs"][name]):
            got = replay(stream, variant)
            for i, (g, w) in enumerate(zip(got, want)):
                assert g == w, f"{name} robot {stream['team']}/{stream['number']} call {i}:\n got {g}\nwant {w}"
            compared += len(want)
    for stream, want in zip(golden["goalie_streams"], golden["goalie_outputs"]):
        got = replay_goalie(stream)
        for i, (g, w) in enumerate(zip(got, want)):
            assert g == w, f"goalie {stream['team']}/{stream['number']} call {i}:\n got {g}\nwant {w}"
        compared += len(want)
    return {"compared_outputs": compared, "equal": True}


if __name__ == "__main__":
    import json
    mode = sys.argv[1] if len(sys.argv) > 1 else ""
    path = sys.argv[2] if len(sys.argv) > 2 else DEFAULT_FILE
    if mode == "--write":
        save(build(), path)
        print(json.dumps({"file": path, "bytes": os.path.getsize(path)}))
    elif mode == "--check":
        try:
            print(json.dumps(check(load(path))))
        except AssertionError as exc:
            print(json.dumps({"equal": False, "first_difference": str(exc)}))
            sys.exit(1)
    else:
        print(__doc__)
        sys.exit(2)
