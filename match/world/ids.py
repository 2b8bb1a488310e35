"""Robot identities in the world: team index and jersey number."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, order=True)
class RobotId:
    team: int     # 0 home (attacks +x of the field in the first half), 1 away
    number: int   # jersey number 1..20

    @property
    def prefix(self) -> str:
        """Prefix of this robot's element names in the world model: "t0p1/"."""
        return f"t{self.team}p{self.number}/"

    @property
    def key(self) -> str:
        """Key segment in zenoh key expressions: "0/1"."""
        return f"{self.team}/{self.number}"

    def __hash__(self) -> int:   # ids key the world's per-robot tables: hashed often
        return self.team << 8 | self.number

    def __str__(self) -> str:
        return f"t{self.team}p{self.number}"
