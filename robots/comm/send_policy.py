"""When a robot sends its team message: on a change a teammate acts on, and otherwise at
the pace the team's message budget allows. A pure object stepped with explicit time.

The budget (rulebook: 1200 messages per team per game, plus 60 per extra minute, counted in
STANDBY, READY, SET and PLAYING; an over-budget message costs the team its score) is read
from the GameController's packets (GameInfo.message_budget: the team's messages left). Each
step this robot's share of it is

    rate = (left - reserve - lag floor) / counted time left * weight / team weight

- counted time left: the game clock left (this half and, in the first, the second) times
  1 + `stoppage_allowance` (READY and SET after goals and at the halves are counted too,
  with the clock stopped); never less than `min_time_left`;
- reserve: `reserve_fraction` of the game's budget, kept for the end (extra counted time,
  changes in the last minutes); only urgent changes may spend it (paced over the time left
  like the rest), heartbeats and other changes never do;
- lag floor: `lag_floor_per_player` messages per player are never spent: the packet's count
  lags the team's sends by up to a packet interval, so a team that sends down to 0 by the
  packet would go over;
- weight: the robot claiming the striker role counts `striker_weight` times a field player
  (its claim must be refreshed before it lapses), a penalized robot `penalized_weight`.

The rate fills a credit (at most `max_credit` messages beyond `urgent_credit`). A change
(role, striker claim, ball seen or lost, ball moved more than `ball_move_threshold`, fallen,
penalized, or the behaviour's TeamIntent.urgent) is sent at once when `min_gap` has passed
and a message's credit is there beyond `urgent_credit`. The urgent ones (striker claim,
fallen, penalized, intent.urgent) may spend the kept credit and go `urgent_borrow` messages
below zero (`intent_urgent_borrow` when the behaviour flagged it: a striker repeating its
claim to a teammate that claims too; the behaviour limits how often it flags), and are repeated `urgent_repeats` times, `urgent_repeat_after` s apart (under
loss one copy misses a teammate too often); a fall or a penalty `fall_repeats` times,
`fall_repeat_after` s apart, outside the credit (that robot is out of play and its claim
must not linger; falls are rare, and the pace takes the copies out of the budget left).
Without a change the robot sends a heartbeat every `heartbeat_factor` / rate seconds, and
outside the credit (while any budget above the reserve is left) a claimant at least every
`claim_refresh` s and every robot at least every `max_silence` s: the teammates' claim and
candidate timeouts must not run out between two messages (at most 1/3.5 + 4/15 messages a
second for a team of five, 800 in a 2 x 10 min game: inside the budget on their own).
Outside the counted states (INITIAL, FINISHED) nothing is counted: a message every
`uncounted_interval`. Without a budget (no GameController, a preset without one): changes
at `min_gap`, heartbeats every `unbudgeted_interval`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import msgspec

from gamecontroller.wire import GameState

COUNTED_STATES = (GameState.STANDBY, GameState.READY, GameState.SET, GameState.PLAYING)


class SendPolicyError(ValueError):
    """A send-policy parameter out of range: names it, its value and what is allowed."""


@dataclass(frozen=True)
class SendPolicyParams:
    players: int = 5                    # robots of the team sharing the budget
    budget_total: int | None = 1200     # the game's budget; None: the largest the packets show
    half_duration: float = 600.0        # s (rulebook: 10 min)
    stoppage_allowance: float = 0.25    # counted time beyond the clock, as a fraction of it
    min_time_left: float = 30.0         # s, the least counted time the pace assumes
    reserve_fraction: float = 0.05      # of the budget, for the end (changes only)
    lag_floor_per_player: int = 2       # messages per player never spent (the count's lag)
    min_gap: float = 0.4                # s between two messages of this robot
    max_credit: float = 3.0             # messages a robot may save up for a burst of changes
    urgent_credit: float = 1.0          # of it kept for urgent changes (others leave it)
    urgent_borrow: float = 1.0          # messages an urgent change may go below zero credit
    intent_urgent_borrow: float = 4.0   # ... when the behaviour flags it (it limits its own flags)
    striker_weight: float = 2.0         # the claiming striker's share against a field player's
    penalized_weight: float = 0.25
    heartbeat_factor: float = 1.2       # heartbeat interval in units of 1 / rate
    ball_move_threshold: float = 0.5    # m since the last message
    urgent_repeats: int = 1             # an urgent change is sent again this many times (loss)
    urgent_repeat_after: float = 1.0    # s after the previous copy
    fall_repeats: int = 2               # a fall or a penalty is repeated more, whatever the credit
    fall_repeat_after: float = 0.6      # s
    claim_refresh: float = 3.5          # s: a striker claim is sent at least this often (it lapses
                                        # at the teammates after behaviours' claim_timeout, 8 s:
                                        # two copies lost in a row)
    max_silence: float = 15.0           # s: every robot at least this often (a quiet teammate
                                        # drops out of the others' candidates after 20 s)
    uncounted_interval: float = 2.0     # s, INITIAL and FINISHED
    unbudgeted_interval: float = 1.0    # s, no budget known

    def __post_init__(self) -> None:
        checks = (("players", self.players, 1, 20), ("stoppage_allowance", self.stoppage_allowance, 0.0, 5.0),
                  ("min_time_left", self.min_time_left, 1.0, 1e4),
                  ("reserve_fraction", self.reserve_fraction, 0.0, 0.9),
                  ("lag_floor_per_player", self.lag_floor_per_player, 0, 100),
                  ("min_gap", self.min_gap, 0.0, 60.0), ("max_credit", self.max_credit, 1.0, 100.0),
                  ("urgent_credit", self.urgent_credit, 0.0, 100.0),
                  ("urgent_borrow", self.urgent_borrow, 0.0, 100.0),
                  ("intent_urgent_borrow", self.intent_urgent_borrow, 0.0, 100.0),
                  ("striker_weight", self.striker_weight, 0.1, 20.0),
                  ("penalized_weight", self.penalized_weight, 0.0, 20.0),
                  ("heartbeat_factor", self.heartbeat_factor, 1.0, 10.0),
                  ("ball_move_threshold", self.ball_move_threshold, 0.0, 20.0),
                  ("urgent_repeats", self.urgent_repeats, 0, 10),
                  ("urgent_repeat_after", self.urgent_repeat_after, 0.0, 60.0),
                  ("fall_repeats", self.fall_repeats, 0, 10),
                  ("fall_repeat_after", self.fall_repeat_after, 0.0, 60.0),
                  ("claim_refresh", self.claim_refresh, 0.1, 600.0),
                  ("max_silence", self.max_silence, 0.1, 600.0),
                  ("uncounted_interval", self.uncounted_interval, 0.01, 600.0),
                  ("unbudgeted_interval", self.unbudgeted_interval, 0.01, 600.0),
                  ("half_duration", self.half_duration, 1.0, 1e5))
        for name, value, lo, hi in checks:
            if not (lo <= value <= hi):
                raise SendPolicyError(f"send policy {name}: {value!r}; allowed: {lo}..{hi}")
        if self.budget_total is not None and self.budget_total < 0:
            raise SendPolicyError(f"send policy budget_total: {self.budget_total!r}; allowed: >= 0 or None")


class SendSnapshot(msgspec.Struct, frozen=True):
    """What a teammate acts on, as this robot would send it now."""
    role: str = "none"
    claims_striker: bool = False
    ball_valid: bool = False
    ball_team: tuple[float, float] | None = None
    fallen: bool = False
    penalized: bool = False


def snapshot(intent, estimate, game, fallen: bool | None = None) -> SendSnapshot:
    """The snapshot of a robot's next message from its behaviour's TeamIntent, its Estimate
    and its GameInfo (robots/representations.py): the runtime's one call before `step`.
    `fallen`: the message's (the runtime's: fallen or getting up), default the estimate's.
    The striker claim itself is in the behaviour's `extra`; the policy counts a robot whose
    intent role is "striker" as the claimant (the behaviour flags a claim change urgent)."""
    ball = estimate.ball
    return SendSnapshot(role=intent.role, claims_striker=intent.role == "striker",
                        ball_valid=ball.valid, ball_team=ball.team if ball.valid else None,
                        fallen=estimate.fallen if fallen is None else fallen, penalized=game.penalized)


class GameView(msgspec.Struct, frozen=True):
    """The GameInfo fields the policy reads (robots.representations.GameInfo has them)."""
    state: GameState = GameState.PLAYING
    first_half: bool = True
    secs_remaining: int = 0
    message_budget: int | None = None
    have_packet: bool = False


class TeamSendPolicy:
    """One robot's send decisions. `step(now, game, snapshot, urgent)` once per tick (or
    per camera frame); True: send the message now (the policy counts it as sent)."""

    def __init__(self, params: SendPolicyParams = SendPolicyParams()) -> None:
        self.params = params
        self.last_sent = -math.inf
        self.last_step: float | None = None
        self.credit = params.urgent_credit + 1.0
        self.sent_snapshot: SendSnapshot | None = None
        self.budget_seen = params.budget_total
        self.sent = 0
        self.rate = 0.0                   # messages/s this robot may send now (for the debug stream)
        self.repeats_left = 0
        self.repeat_after = params.urgent_repeat_after
        self.last_reason = ""

    def step(self, now: float, game, snapshot: SendSnapshot, urgent: bool = False) -> bool:
        p = self.params
        dt = 0.0 if self.last_step is None else max(0.0, now - self.last_step)
        self.last_step = now
        since = now - self.last_sent
        change, urgent_change = self._change(snapshot)
        urgent_change = urgent_change or urgent
        change = change or urgent
        if game.state not in COUNTED_STATES:
            return self._send_if(since >= p.uncounted_interval, now, snapshot, "uncounted heartbeat", 0.0)
        budget = game.message_budget if game.have_packet else None
        if budget is None:
            if change and since >= p.min_gap:
                return self._send(now, snapshot, "change", 0.0)
            return self._send_if(since >= p.unbudgeted_interval, now, snapshot, "heartbeat", 0.0)
        if self.budget_seen is None or budget > self.budget_seen:
            self.budget_seen = budget
        hard = budget - p.lag_floor_per_player * p.players
        if hard <= 0:
            self.rate = 0.0
            return False
        soft = hard - p.reserve_fraction * self.budget_seen
        clock_left = game.secs_remaining + (p.half_duration if game.first_half else 0.0)
        time_left = max(p.min_time_left, clock_left * (1.0 + p.stoppage_allowance))
        weight = (p.striker_weight if snapshot.claims_striker else
                  p.penalized_weight if snapshot.penalized else 1.0)
        team_weight = p.players - 1 + p.striker_weight
        # in the reserve (soft <= 0) the credit still fills, from what is left above the
        # floor, but only urgent changes may spend it
        self.rate = rate = (soft if soft > 0.0 else hard) / time_left * weight / team_weight
        self.credit = min(p.max_credit + p.urgent_credit, self.credit + rate * dt)
        if since < p.min_gap:
            return False
        borrow = p.intent_urgent_borrow if urgent else p.urgent_borrow
        if urgent_change and self.credit >= -borrow:
            last = self.sent_snapshot
            out_of_play = (snapshot.fallen or snapshot.penalized) and \
                (last is None or not (last.fallen or last.penalized))
            falling = out_of_play or (self.repeats_left > 0 and self.repeat_after == p.fall_repeat_after)
            self.repeats_left = max(self.repeats_left, p.urgent_repeats, p.fall_repeats if out_of_play else 0)
            self.repeat_after = p.fall_repeat_after if falling else p.urgent_repeat_after
            return self._send(now, snapshot, "urgent change")
        if self.repeats_left > 0 and since >= self.repeat_after:
            if self.repeat_after == p.fall_repeat_after:   # a fall's copies: outside the credit
                self.repeats_left -= 1
                return self._send(now, snapshot, "fall repeat", 0.0)
            if self.credit >= -p.urgent_borrow:
                self.repeats_left -= 1
                return self._send(now, snapshot, "urgent repeat")
        spare = self.credit - p.urgent_credit
        if soft <= 0.0:
            return False
        if change and spare >= 1.0:
            return self._send(now, snapshot, "change")
        if rate > 0.0 and spare >= 1.0 and since * rate >= p.heartbeat_factor:
            return self._send(now, snapshot, "heartbeat")
        if since >= p.max_silence or (snapshot.claims_striker and since >= p.claim_refresh):
            return self._send(now, snapshot, "refresh", 0.0)   # outside the credit: the teammates' timeouts
        return False

    def _change(self, snap: SendSnapshot) -> tuple[bool, bool]:
        """(any change a teammate acts on, an urgent one) since the last message sent."""
        last = self.sent_snapshot
        if last is None:
            return True, True
        urgent = (snap.claims_striker != last.claims_striker
                  or snap.fallen != last.fallen or snap.penalized != last.penalized)
        if urgent or snap.ball_valid != last.ball_valid or snap.role != last.role:
            return True, urgent
        if snap.ball_team is not None and last.ball_team is not None:
            moved = math.hypot(snap.ball_team[0] - last.ball_team[0], snap.ball_team[1] - last.ball_team[1])
            return moved > self.params.ball_move_threshold, False
        return False, False

    def _send_if(self, due: bool, now: float, snapshot: SendSnapshot, reason: str, cost: float) -> bool:
        return self._send(now, snapshot, reason, cost) if due else False

    def _send(self, now: float, snapshot: SendSnapshot, reason: str, cost: float = 1.0) -> bool:
        self.last_sent = now
        self.credit -= cost
        self.sent_snapshot = snapshot
        self.sent += 1
        self.last_reason = reason
        return True


class FixedIntervalPolicy:
    """Today's policy (match/robot_process.py team_send_policy) as a comparable object: every
    `interval` s, staggered by `phase`, while the packet shows budget left."""

    def __init__(self, interval: float, phase: float = 0.0) -> None:
        self.interval, self.phase = interval, phase
        self.next_time = phase
        self.sent = 0

    def step(self, now: float, game, snapshot: SendSnapshot | None = None, urgent: bool = False) -> bool:
        if game.have_packet and game.message_budget is not None and game.message_budget <= 0:
            return False
        if now + 1e-9 >= self.next_time:
            self.next_time += self.interval * max(1, math.floor((now - self.next_time) / self.interval) + 1)
            self.sent += 1
            return True
        return False
