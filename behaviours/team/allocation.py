"""Role allocation and the striker handoff, run in every field player from its own time to
ball and its teammates' latest messages. Same information gives the same answer in every
robot: every comparison is a total order that ends in the jersey number.

The striker handoff (a robot claims the striker role in its message, behaviours/team/
claim_codec.py; the others yield when they hear a better claim):

- A claim is valid while its message is younger than `claim_timeout` and its sender is
  neither fallen nor penalized; a claim not refreshed lapses, so a lost message or a dead,
  fallen or penalized striker hands the ball on.
- Between two claims the winner (`claim_winner`) is the one faster to the ball by more than
  `handoff_margin` s; within the margin the one held longer (by more than `hold_tie` s);
  then the lower jersey. A heard claim's time is credited with up to `claim_aging_cap` s
  of walking since its message (its stale report would make it look slower).
- A claimant yields to a claim that wins against its own (two strikers who missed each
  other's claims resolve as soon as one hears the other). Against a claim that answered
  its own (a message that arrived since its own claim began: a claimant hearing another
  claim resends its own at once and every `conflict_resend` s, field_player.py, urgent)
  the times compared are the claims' advertised strengths: the other's as in its claim,
  its own time to ball of now (what its next message carries). Not the times this robot
  computes on its own ball: two claimants whose ball estimates differ would each find
  itself the faster and both keep claiming (issue 14, match r002: 9.3 % of PLAYING with two
  strikers); the strengths are what both hear, so both decide the same. A claim that has
  not answered, and every claim for a robot without one, counts with its time on this
  robot's own ball: its message may be seconds stale (the old striker's, from before the
  ball rolled away from it; a claim whose withdrawal was lost). A claimant also yields to a
  teammate that has been faster by the margin on its own ball for `anticipate_time` s
  (longer than a challenger waits): that one is about to challenge, and under loss its
  claim may take seconds to arrive.
- Each compares its own time of now with the other's as sent, so near a margin the two can
  see the numbers on different sides: a conflict still standing after `conflict_limit` s
  of answers is settled on the jersey alone (the higher gives way), which both know.
- A robot without a claim challenges the winning claim only when it has been faster by the
  margin on its own ball for `challenge_time` s and that claim has been held
  `min_hold_time` s (hysteresis: a margin, a hold time, and a persistence that noisy times
  to ball do not pass; the own ball, since a rolling ball changes who is nearest faster
  than messages arrive). After giving way to that claim in a conflict it must also beat the
  claim's advertised strength (while its message is younger than `strength_trust_age`, so
  within one refresh): the conflict would be settled on it again, and a challenge that loses
  would come back every few seconds, each time with messages. After giving way on the
  jersey it does not challenge that claim again (the claimant still yields when it sees it
  clearly faster, and its claim lapses or drops as any).
- Nobody claims: the best robot by (time to ball, jersey) claims (a teammate whose claim
  lapsed is no candidate; one that did not claim counts while heard from within
  `candidate_timeout`); after `no_striker_grace`
  s without any claim, any robot within the margin of the best claims too (the conflict
  resolves by the rule above), so differing information cannot leave the ball alone.

The other field players take the remaining roles of roles.field_roles(n): defenders are the
ones furthest back (team-frame x), a robot announcing `defender` counted `role_x_margin`
further back so two robots at nearly the same x do not swap every frame.
"""
from __future__ import annotations

import math
from collections.abc import Iterable

import msgspec

from behaviours.team import roles as R
from behaviours.team.claim_codec import read_claim
from behaviours.team.params import TeamParams
from behaviours.team.time_to_ball import time_to_ball_along
from robots.representations import Teammate


class MateView(msgspec.Struct, frozen=True):
    """One teammate as the allocator sees it now."""
    number: int
    time_to_ball: float          # s, on this robot's own ball (mate_views), else as advertised
    x: float                     # m, team frame
    y: float = 0.0               # m, team frame
    role: str = R.NONE           # its announced role
    claims: bool = False         # a valid claim (fresh, not fallen, not penalized)
    claimed: bool = False        # its last message claimed (valid or lapsed)
    held: float = 0.0            # s it has held its claim, as of now
    fallen: bool = False
    penalized: bool = False
    age: float = 0.0             # s since its message arrived
    kick_target_team: tuple[float, float] | None = None
    strength: float = math.inf   # s, as it advertised: its claim's strength (or its message's
    #                              time to ball), the fall penalty applied; never recomputed

    @property
    def pose_xy(self) -> tuple[float, float]:
        return (self.x, self.y)


class SelfView(msgspec.Struct, frozen=True):
    number: int
    time_to_ball: float
    x: float = 0.0
    role: str = R.NONE           # the role this robot holds now
    fallen: bool = False
    penalized: bool = False


class Allocation(msgspec.Struct, frozen=True):
    role: str
    claims_striker: bool
    claim_held: float = 0.0              # s
    striker: int | None = None           # who this robot believes strikes (itself if claiming)
    yielded_to: int | None = None        # the claim this robot gave way to this step
    reason: str = ""
    best: int | None = None              # the fastest eligible robot by (time to ball, jersey)
    roles: dict[int, str] = {}           # every active field player's role as this robot sees it


class _Claim(msgspec.Struct, frozen=True):
    number: int
    strength: float              # s: what the comparison uses (see RoleAllocator.step), aging credit taken
    held: float
    age: float = 0.0             # s since its message arrived
    advertised: float = 0.0      # s: its advertised strength, aging credit taken (shared)


def claim_winner(a: _Claim, b: _Claim, params: TeamParams) -> _Claim:
    """The claim that keeps the striker role of two (a total order, the same in every robot)."""
    m = params.handoff_margin
    if a.strength + m < b.strength:
        return a
    if b.strength + m < a.strength:
        return b
    if abs(a.held - b.held) > params.hold_tie:
        return a if a.held > b.held else b
    return a if a.number < b.number else b


def mate_views(teammates: Iterable[Teammate], now: float, own_number: int,
               params: TeamParams, errors: list[str] | None = None,
               ball_team: tuple[float, float] | None = None,
               target_team: tuple[float, float] | None = None,
               kick_angle: float | None = None, kept: MessageParts | None = None) -> list[MateView]:
    """The field-player teammates heard from within `teammate_timeout`, their claims read
    from `extra` (a malformed extra counts as no claim; its reason goes to `errors`).

    A teammate's time to ball is its claim's strength (or its message's time to ball); with
    `ball_team` (this robot's own, freshly seen ball) and `target_team` it is instead
    computed here from the teammate's reported pose and this ball: a rolling ball changes
    who is nearest faster than messages arrive, and under loss a teammate's report can be
    seconds old while its pose has moved little. `strength` keeps the time as advertised (a
    claim conflict is settled on it: both claimants hear the same). `kick_angle`: the
    direction (rad) from `ball_team` to `target_team` when the caller has it already. `kept`: the caller's
    MessageParts for (own_number, params), so each message is read once, not every frame."""
    out = []
    timeout, claim_timeout = params.teammate_timeout, params.claim_timeout
    own_ball = ball_team is not None and target_team is not None
    if own_ball:      # the kick line is the same for every teammate
        kick = kick_angle if kick_angle is not None else \
            math.atan2(target_team[1] - ball_team[1], target_team[0] - ball_team[0])
        fallen_penalty, inf = params.fallen_penalty, math.inf
    for mate in teammates:
        age = now - mate.received_time
        if age > timeout:
            continue
        msg = mate.message
        if kept is None:
            part = message_part(msg, own_number, params)
        else:            # the kept part while the message is the same object
            entry = kept.get(msg.player_number)
            if entry is None or entry[0] is not msg:
                entry = kept[msg.player_number] = (msg, message_part(msg, own_number, params))
            part = entry[1]
        if part is None:
            continue      # its own message, or the goalie's
        number, role, ttb, pose, fallen, penalized, claimed, claimable, held, target, mate_ball, why = part
        if why and errors is not None:
            errors.append(why)
        strength = ttb
        if own_ball:     # time_to_ball.time_to_ball with the kick line worked out above
            ttb = inf if penalized else time_to_ball_along(pose, ball_team, kick, params, fallen, mate_ball)
            if fallen:
                ttb = max(ttb, fallen_penalty)
        out.append(MateView(number, ttb, pose[0], pose[1], role, claimable and age <= claim_timeout,
                            claimed, held + age if held is not None else 0.0, fallen,
                            penalized, age, target, strength))
    return out


# A message's own part of its MateView (mate_views adds what depends on the time and on
# this robot's ball): number, role, time to ball (the claim's strength or the message's,
# the fall penalty applied), pose, fallen, penalized, claimed (its extra claims), claimable
# (claimed, and valid while the message is fresh: not fallen, not penalized), held (s, as
# sent; None without a claim), kick target, its ball seen, and the extra's error text.
MessagePart = tuple[int, str, float, tuple[float, float, float], bool, bool, bool, bool,
                    "float | None", "tuple[float, float] | None", bool, str]


def message_part(msg, own_number: int, params: TeamParams) -> MessagePart | None:
    """The part of a teammate's view that its message alone gives; None for this robot's
    own message and the goalie's (announced, or jersey 1 announcing nothing)."""
    number, role = msg.player_number, msg.role
    if number == own_number or role == R.GOALIE or (number == R.GOALIE_NUMBER and role == R.NONE):
        return None
    claim, why = read_claim(msg.extra)
    ttb, fallen, penalized = msg.time_to_ball, msg.fallen, msg.penalized
    claimed = claimable = False
    held = target = None
    if claim is not None:
        if claim.strength != math.inf:
            ttb = claim.strength
        claimed = claim.claims_striker
        claimable = claimed and not fallen and not penalized
        held, target = claim.held, claim.kick_target_team
    if fallen:
        ttb = max(ttb, params.fallen_penalty)
    return (number, role, ttb, msg.pose_team, fallen, penalized, claimed, claimable, held, target,
            msg.ball_valid and msg.ball_age <= params.ball_age_limit,
            f"teammate {number}: {why}" if why and msg.extra else "")


class MessageParts(dict):
    """message_part of each teammate's latest message, kept until its next message (a
    teammate sends every few seconds; a field player reads its messages on every frame):
    jersey -> (message, its part), filled by mate_views. A new message is a new object:
    mate_views recomputes a part when the message object changes. One robot's: its jersey
    and parameters are fixed (mate_views is called with the same ones)."""

    def __init__(self, own_number: int, params: TeamParams) -> None:
        super().__init__()
        self.own_number = own_number
        self.params = params


_TEXTS: dict[tuple[str, int], str] = {}


def _text(fmt: str, number: int) -> str:
    """`fmt % number`, kept: the reasons naming a jersey are made on every frame."""
    text = _TEXTS.get((fmt, number))
    if text is None:
        text = _TEXTS[(fmt, number)] = fmt % number
    return text


_DEFENDERS: dict[int, int] = {}


def _defender_count(n: int) -> int:
    """Defenders among `n` active field players (roles.field_roles; the striker is one of them)."""
    count = _DEFENDERS.get(n)
    if count is None:
        slots = list(R.field_roles(n))
        slots.remove(R.STRIKER)
        count = _DEFENDERS[n] = slots.count(R.DEFENDER)
    return count


class RoleAllocator:
    """One field player's allocation, stepped with explicit time."""

    def __init__(self, number: int, params: TeamParams = TeamParams()) -> None:
        self.number = number
        self.params = params
        self.claiming = False
        self.claim_since = 0.0
        self.no_claim_since: float | None = None   # s: since when no valid claim (own or heard) exists
        self.challenge_since: float | None = None  # s: since when this robot beats the winning claim
        self.faster_since: float | None = None     # s: since when a teammate is clearly faster than this claimant
        self.faster_number = 0
        self.conflict_since: float | None = None   # s: since when this claimant holds against another valid claim
        self.conceded_to: int | None = None        # the claim this robot last gave way to in a conflict
        self.conceded_hard = False                 # ... on the jersey, past conflict_limit
        self.role = R.NONE

    def drop_claim(self) -> None:
        self.claiming = False

    def step(self, now: float, me: SelfView, mates: list[MateView]) -> Allocation:
        p = self.params
        eligible_self = not (me.penalized or me.fallen or me.time_to_ball == math.inf)
        # one pass over the teammates: the winning claim, and the candidates for the best.
        # A teammate whose claim lapsed is no candidate (it may have fallen, been penalized
        # or died since); one that did not claim counts while heard from within
        # `candidate_timeout` (a supporter sends rarely)
        yielded_to, reason = None, ""
        winner = None
        candidates = []
        aging_cap, candidate_timeout, inf = p.claim_aging_cap, p.candidate_timeout, math.inf
        # a claim's time: credited with up to `claim_aging_cap` s of walking towards the ball
        # since its message (its stale report would make it look slower). Against this
        # robot's own claim, a claim that answered it (its message arrived since this claim
        # began) counts with its advertised strength, which both hear; otherwise, and for a
        # robot without a claim, with its time on this robot's own ball (a stale claim whose
        # withdrawal was lost sits far from where the ball is now)
        held = now - self.claim_since if self.claiming and eligible_self else -1.0
        for m in mates:
            if m.claims:
                credit = m.age if m.age < aging_cap else aging_cap
                advertised = m.strength - credit
                seen = m.time_to_ball - credit
                c = _Claim(m.number, max(0.0, advertised if m.age <= held else seen), m.held, m.age,
                           max(0.0, advertised))
                winner = c if winner is None else claim_winner(winner, c, p)
            if not (m.fallen or m.penalized) and m.time_to_ball != inf \
                    and (m.claims or (not m.claimed and m.age <= candidate_timeout)):
                candidates.append((m.time_to_ball, m.number))
        if eligible_self:
            candidates.append((me.time_to_ball, self.number))
        best = min(candidates) if candidates else None

        if not eligible_self:
            if self.claiming:
                reason = "dropped: fallen" if me.fallen else "dropped: penalized" if me.penalized else "dropped"
            self.claiming = False
        elif self.claiming:
            mine = _Claim(self.number, me.time_to_ball, held)
            faster = self._clearly_faster(now, me, mates)
            # the winner's time is its advertised strength when it answered this claim (the
            # loop above), and this robot's own is its time of now, what its next message
            # carries: the numbers the other claimant compares too
            answered = winner is not None and winner.age <= held
            if not answered:
                self.conflict_since = None
            elif self.conflict_since is None:
                self.conflict_since = now
            if winner is not None and claim_winner(mine, winner, p) is not mine:
                self.claiming = False
                if answered:
                    self.conceded_to, self.conceded_hard = winner.number, False
                yielded_to, reason = winner.number, "yielded to a better claim"
            elif answered and now - self.conflict_since >= p.conflict_limit and winner.number < self.number:
                # still both after `conflict_limit`: the two see the numbers on different
                # sides of a margin (each compares its own time of now); the jersey decides
                self.claiming = False
                self.conceded_to, self.conceded_hard = winner.number, True
                yielded_to, reason = winner.number, "yielded: a lasting conflict, the lower jersey keeps"
            elif faster is not None:
                self.claiming = False
                yielded_to, reason = faster, "yielded: a teammate is clearly faster"
            else:
                reason = "holding"
        elif winner is not None:
            # a challenge: this robot faster by the margin on its own ball (a rolling ball
            # changes who is nearest before a message says so). Against a claim it gave way to
            # in a conflict, also on that claim's advertised strength while its message is
            # younger than `strength_trust_age` (the conflict would be settled on it again: a
            # challenge that loses would come back every few seconds; an older message missed
            # a refresh and may be far off); against one it gave way to on the jersey, never
            limit = winner.strength
            if winner.number == self.conceded_to:
                if self.conceded_hard:
                    limit = -inf
                elif winner.age <= p.strength_trust_age and winner.advertised < limit:
                    limit = winner.advertised
            if me.time_to_ball + p.handoff_margin < limit and winner.held >= p.min_hold_time:
                if self.challenge_since is None:
                    self.challenge_since = now
                if now - self.challenge_since >= p.challenge_time:
                    self._claim(now)
                    reason = _text("challenged %d", winner.number)
                else:
                    reason = f"{winner.number} strikes; faster for {now - self.challenge_since:.1f} s"
            else:
                self.challenge_since = None
                reason = _TEXTS.get(("%d strikes", winner.number)) or _text("%d strikes", winner.number)
        else:
            if self.no_claim_since is None:
                self.no_claim_since = now
            quiet = now - self.no_claim_since
            if best is not None and best[1] == self.number:
                self._claim(now)
                reason = "best, no claim heard"
            elif best is not None and quiet >= p.no_striker_grace \
                    and me.time_to_ball <= best[0] + p.handoff_margin:
                self._claim(now)
                reason = f"no claim for {quiet:.1f} s, near the best"
            else:
                reason = "waiting for the best to claim"
        if self.claiming or winner is not None:
            self.no_claim_since = None
        if self.claiming or winner is None:
            self.challenge_since = None
        if not self.claiming or winner is None:
            self.conflict_since = None
        if self.conceded_to is not None and (winner is None or winner.number != self.conceded_to):
            self.conceded_to = None          # that claim ended (or another wins): challenges as usual
        striker = self.number if self.claiming else (winner.number if winner is not None else
                                                     (best[1] if best is not None else None))
        roles = self._field_roles(me, mates, striker)
        self.role = roles.get(self.number, R.NONE)
        return Allocation(self.role, self.claiming,                  # positional: the fields in order
                          max(0.0, now - self.claim_since) if self.claiming else 0.0,
                          striker, yielded_to, reason, best[1] if best is not None else None, roles)

    def _clearly_faster(self, now: float, me: SelfView, mates: list[MateView]) -> int | None:
        """The teammate (not claiming) that has been faster than this claimant by the margin
        for `anticipate_time` s: it will challenge (its claim may be lost on the way), so the
        claimant gives way without waiting to hear it."""
        p = self.params
        best = None
        for m in mates:
            if m.claims or m.fallen or m.penalized or m.claimed or m.age > p.candidate_timeout:
                continue
            if m.time_to_ball + p.handoff_margin < me.time_to_ball and \
                    (best is None or (m.time_to_ball, m.number) < best):
                best = (m.time_to_ball, m.number)
        if best is None or now - self.claim_since < p.min_hold_time:
            self.faster_since = None
            return None
        if self.faster_since is None or self.faster_number != best[1]:
            self.faster_since, self.faster_number = now, best[1]
        return best[1] if now - self.faster_since >= p.anticipate_time else None

    def _claim(self, now: float) -> None:
        self.claiming = True
        self.claim_since = now

    def _field_roles(self, me: SelfView, mates: list[MateView], striker: int | None) -> dict[int, str]:
        """Every active field player's role: the striker, then defenders furthest back."""
        if me.penalized:
            return {self.number: R.NONE}
        # each active player's sort key (x, a defender counted `role_x_margin` further back;
        # then the jersey): the jerseys are distinct, so sorting the keys is sorting the players
        margin = self.params.role_x_margin
        defender = R.DEFENDER
        active = []                 # the active players but the striker, in one pass
        striker_active = False
        for m in mates:
            if m.penalized:
                continue
            if m.number == striker:
                striker_active = True
            else:
                active.append((m.x - (margin if m.role == defender else 0.0), m.number))
        if self.number == striker:
            striker_active = True
        else:
            active.append((me.x - (margin if self.role == defender else 0.0), self.number))
        n_active = len(active) + striker_active
        n_def = _DEFENDERS.get(n_active)          # kept; _defender_count works it out once
        if n_def is None:
            n_def = _defender_count(n_active)
        roles: dict[int, str] = {striker: R.STRIKER} if striker_active else {}
        if len(active) > 1:
            active.sort()
        for i, (_, number) in enumerate(active):
            roles[number] = defender if i < n_def else R.SUPPORTER
        return roles
