"""The zenoh key space of one match (docs/architecture.md, Zenoh key space): every key in one place."""
from __future__ import annotations

import re

_MATCH_ID = re.compile(r"^[A-Za-z0-9_-]{1,64}$")


class MatchIdError(ValueError):
    pass


def check_match_id(match_id: str) -> str:
    if not _MATCH_ID.match(match_id or ""):
        raise MatchIdError(f"match_id: {match_id!r}; allowed: 1-64 of A-Z a-z 0-9 _ -")
    return match_id


class Keys:
    """Keys under `spl/<match-id>/`."""

    def __init__(self, match_id: str):
        self.root = f"spl/{check_match_id(match_id)}"
        self.clock = f"{self.root}/clock"
        self.events = f"{self.root}/events"
        self.world_state = f"{self.root}/world/state"
        self.referee_view = f"{self.root}/referee/view"
        self.referee_decision = f"{self.root}/referee/decision"
        self.gc_data = f"{self.root}/gc/data"
        self.team_messages = f"{self.root}/team/messages"  # the WiFi's record of each message
        self.robots_out = f"{self.root}/robot/*/*/out/**"   # the world's one robot subscriber
        self.robots_debug = f"{self.root}/robot/*/*/debug"

    def robot(self, team: int, number: int) -> str:
        return f"{self.root}/robot/{team}/{number}"

    def robot_in(self, team: int, number: int, kind: str) -> str:
        """kind: team, gc, sensors."""
        return f"{self.robot(team, number)}/in/{kind}"

    def robot_out(self, team: int, number: int, kind: str) -> str:
        """kind: team, gc, actuators, hello."""
        return f"{self.robot(team, number)}/out/{kind}"

    def parse_robot_out(self, key: str) -> tuple[int, int, str]:
        """(team, number, kind) of a key `robot/<team>/<n>/out/<kind>`; ValueError otherwise."""
        prefix = f"{self.root}/robot/"
        if not key.startswith(prefix):
            raise ValueError(f"key: {key!r}; allowed: {prefix}<team>/<n>/out/<kind>")
        parts = key[len(prefix):].split("/")
        if len(parts) != 4 or parts[2] != "out" or not parts[0].isdigit() or not parts[1].isdigit():
            raise ValueError(f"key: {key!r}; allowed: {prefix}<team>/<n>/out/<kind>")
        return int(parts[0]), int(parts[1]), parts[3]
