"""The roles of a team and the order in which they drop when fewer players are on the
field (penalized, dead, or a smaller team).

- The goalie is jersey 1 (or a robot announcing the role goalie, when a scenario fixes
  it), never part of the field players' allocation (its own behaviour, behaviours/goalie/,
  decides when it plays the ball).
- The field players take the first n roles of FIELD_ROLE_ORDER, n being how many field
  players are active (not penalized, heard from recently):

      n = 1  striker
      n = 2  striker, defender
      n = 3  striker, defender, supporter
      n = 4  striker, defender, supporter, defender
      n = 5  striker, defender, supporter, defender, supporter
      n = 6  ... supporter

  so with fewer players the roles drop from the end: supporters first, then the second
  defender, then the defender; the striker is the last to go.
"""
from __future__ import annotations

from robots.comm.team_message import ROLES

GOALIE_NUMBER = 1
GOALIE, STRIKER, DEFENDER, SUPPORTER, NONE = "goalie", "striker", "defender", "supporter", "none"
assert all(r in ROLES for r in (GOALIE, STRIKER, DEFENDER, SUPPORTER, NONE))

FIELD_ROLE_ORDER = (STRIKER, DEFENDER, SUPPORTER, DEFENDER, SUPPORTER, SUPPORTER,
                    SUPPORTER, SUPPORTER, SUPPORTER, SUPPORTER)


def field_roles(n: int) -> tuple[str, ...]:
    """The roles of `n` active field players, in priority order (striker first)."""
    if n <= 0:
        return ()
    if n <= len(FIELD_ROLE_ORDER):
        return FIELD_ROLE_ORDER[:n]
    return FIELD_ROLE_ORDER + (SUPPORTER,) * (n - len(FIELD_ROLE_ORDER))
