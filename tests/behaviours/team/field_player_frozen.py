"""The frozen field-player outputs: a slice of a golden recording (field_player_golden.py)
with the outputs the code of its tree gave, kept in git (data/field_player_frozen.msgpack.gz)
so that test_field_player_frozen.py compares today's FieldPlayer against the outputs of an
older tree, not against itself.

`python tests/behaviours/team/field_player_frozen.py --write GOLDEN`, run on the tree whose
outputs are to be frozen (GOLDEN: any `field_player_golden.py --write` recording), writes
the file: calls `FIRST` to `FIRST + BOARDS` of every field player's stream with the events
between them (mid-match: every role, teammates heard, claims held), and the outputs this
tree's fresh FieldPlayers give on them under the `VARIANTS`. Boards, events and outputs are msgpack maps
(msgspec Structs by field name), so a field added to a representation with a default
still decodes."""
from __future__ import annotations

import gzip
import os
import sys

import msgspec

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
FILE = os.path.join(HERE, "data", "field_player_frozen.msgpack.gz")
if REPO not in sys.path:
    sys.path.insert(0, REPO)

FIRST, BOARDS = 300, 100         # calls per stream (8 streams): about 300 kB
VARIANTS = ("playing", "fixed_supporter", "kick_in_theirs")


from robots.representations import BehaviourOutput, Estimate, GameEvent, GameInfo, Teammate  # noqa: E402


class Board(msgspec.Struct):
    """A Blackboard's fields that a behaviour reads (field_player_golden.snapshot)."""
    player_number: int
    team_number: int
    teammate_timeout: float
    tick: int
    sim_time: float
    active_motion: str
    game: GameInfo
    estimate: Estimate
    teammates: dict[int, Teammate]


class Item(msgspec.Struct):
    board: Board | None = None
    event: GameEvent | None = None


class Stream(msgspec.Struct):
    team: int
    number: int
    items: list[Item]
    outputs: dict[str, list[BehaviourOutput]]


def _plain(output):
    """The output with its lazy parts made (the extra's bytes, the debug values' dict)."""
    replace = msgspec.structs.replace
    return replace(output, intent=replace(output.intent, extra=bytes(output.intent.extra)),
                   decision=replace(output.decision, values=dict(output.decision.values)))


def write(golden: dict, path: str = FILE) -> dict:
    import field_player_golden as tool
    streams = []
    for s in golden["streams"]:
        items, boards = [], 0
        for kind, item in s["items"]:
            if kind == "event":
                if boards >= FIRST:            # the events within the slice
                    items.append(Item(event=item))
                continue
            boards += 1
            if boards <= FIRST:
                continue
            if boards > FIRST + BOARDS:
                break
            items.append(Item(board=Board(item.player_number, item.team_number, item.teammate_timeout,
                                          item.tick, item.sim_time, item.active_motion, item.game,
                                          item.estimate, dict(item.teammates))))
        while items and items[-1].event is not None:       # no events after the last call
            items.pop()
        sliced = {"number": s["number"], "items": [("event", i.event) if i.event is not None else ("board", i.board)
                                                   for i in items]}
        outputs = {v: [_plain(o) for o in tool.replay(sliced, tool.variants()[v])] for v in VARIANTS}
        streams.append(Stream(s["team"], s["number"], items, outputs))
    data = msgspec.msgpack.encode(streams)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with gzip.open(path, "wb", compresslevel=9) as f:
        f.write(data)
    return {"file": path, "bytes": os.path.getsize(path), "streams": len(streams)}


def load(path: str = FILE) -> list:
    """[{"team", "number", "items": [("board", Blackboard) | ("event", GameEvent)],
    "outputs": {variant: [BehaviourOutput]}}]: the shape field_player_golden.replay reads."""
    from robots.representations import Blackboard
    with gzip.open(path, "rb") as f:
        streams = msgspec.msgpack.decode(f.read(), type=list[Stream])
    out = []
    for s in streams:
        items = []
        for item in s.items:
            if item.event is not None:
                items.append(("event", item.event))
                continue
            b = item.board
            board = Blackboard(b.player_number, b.team_number, b.teammate_timeout)
            board.tick, board.sim_time, board.active_motion = b.tick, b.sim_time, b.active_motion
            board.game, board.estimate, board.teammates = b.game, b.estimate, b.teammates
            items.append(("board", board))
        out.append({"team": s.team, "number": s.number, "items": items, "outputs": s.outputs})
    return out


if __name__ == "__main__":
    import json
    if len(sys.argv) != 3 or sys.argv[1] != "--write":
        print(__doc__)
        sys.exit(2)
    sys.path.insert(0, HERE)
    import field_player_golden
    print(json.dumps(write(field_player_golden.load(sys.argv[2]))))
