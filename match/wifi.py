"""The emulated WiFi between teammates: loss, latency, jitter and the SPL message budget.

A pure core (no zenoh): the world process feeds it each robot's team messages with the
tick they were sent in and asks it, each tick, which messages are due at which robot.
Every sent message goes to each teammate independently over a directed link
(team, sender, receiver), each link with its own loss model and its own random stream
seeded from the match seed, so one link's luck never depends on another's traffic.

Latency is in control ticks beyond the lockstep's own tick: a message sent with the
actuator frame of tick k is due at tick k + 1 + latency + U{0..jitter}, i.e. it rides
the next sensor frame at the earliest.

The budget (rulebook: 1200 messages per team per game plus 60 per extra minute, counted
in STANDBY, READY, SET and PLAYING) is counted here and reported to the GameController,
which applies the sanction; over-budget messages are still delivered (the radio does not
know the rules), oversize ones (more than 128 bytes) are not.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import msgspec
import numpy as np

LOSS_MODELS = ("none", "bernoulli", "gilbert")
_WIFI_STREAM = 0x57494649  # "WIFI": separates the links' streams from other seeded sources


class WifiConfigError(ValueError):
    """A WiFi parameter out of range: names the field, the value and what is allowed."""


@dataclass(frozen=True)
class LinkParams:
    loss_model: str = "none"
    loss: float = 0.0          # long-run fraction of messages lost, 0..1
    burst: float = 1.0         # gilbert: mean length of a loss burst, in messages (>= 1)
    latency_ticks: int = 0     # extra delay beyond the next tick
    jitter_ticks: int = 0      # uniform extra delay 0..jitter

    def __post_init__(self) -> None:
        if self.loss_model not in LOSS_MODELS:
            raise WifiConfigError(f"loss_model: {self.loss_model!r}; allowed: {', '.join(LOSS_MODELS)}")
        if not (0.0 <= self.loss <= 1.0):
            raise WifiConfigError(f"packet_loss: {self.loss!r}; allowed: 0..1")
        if self.loss_model == "none" and self.loss > 0.0:
            raise WifiConfigError(
                f"packet_loss: {self.loss!r} with loss_model 'none'; allowed: 0 "
                "(choose loss_model 'bernoulli' or 'gilbert' for loss)")
        if not (self.burst >= 1.0):
            raise WifiConfigError(f"burst: {self.burst!r}; allowed: >= 1 (messages)")
        if self.loss_model == "gilbert" and 0.0 < self.loss < 1.0:
            needed = self.loss / (1.0 - self.loss)
            if self.burst < needed:
                raise WifiConfigError(
                    f"burst: {self.burst!r} with packet_loss {self.loss!r}; allowed: >= "
                    f"{needed:.3g} (a Gilbert-Elliott channel with mean burst B loses at most B/(B+1))")
        for name in ("latency_ticks", "jitter_ticks"):
            value = getattr(self, name)
            if not (isinstance(value, int) and 0 <= value <= 1000):
                raise WifiConfigError(f"{name}: {value!r}; allowed: integer 0..1000")


@dataclass(frozen=True)
class WifiParams:
    default: LinkParams = LinkParams()
    per_team: Mapping[int, LinkParams] = field(default_factory=dict)
    per_link: Mapping[tuple[int, int, int], LinkParams] = field(default_factory=dict)  # (team, sender, receiver)
    max_bytes: int = 128       # rulebook: payload at most 128 bytes
    budget: int | None = 1200  # messages per team per game; None: unlimited

    def link(self, team: int, sender: int, receiver: int) -> LinkParams:
        return self.per_link.get((team, sender, receiver), self.per_team.get(team, self.default))


def message_budget(base: int | None, per_extra_minute: int, extra_minutes: float = 0.0) -> int | None:
    """A team's budget for a game with `extra_minutes` of extra time (rulebook: +60 a minute)."""
    if base is None:
        return None
    return base + int(per_extra_minute * max(0.0, extra_minutes))


class LinkCounters(msgspec.Struct):
    team: int
    sender: int
    receiver: int
    sent: int = 0
    delivered: int = 0     # handed to the receiver (sent - lost - delivered are in flight)
    lost: int = 0
    over_budget: int = 0


class TeamCounters(msgspec.Struct):
    team: int
    sent: int = 0          # messages handed to the radio
    counted: int = 0       # of those, counted against the budget (counted game states)
    oversize: int = 0      # longer than max_bytes: not delivered
    over_budget: int = 0   # counted beyond the budget
    budget: int | None = None

    @property
    def remaining(self) -> int | None:
        return None if self.budget is None else self.budget - self.counted


class WifiCounters(msgspec.Struct):
    teams: list[TeamCounters]
    links: list[LinkCounters]


class _Link:
    """One directed link with its own random stream and Gilbert-Elliott state."""

    def __init__(self, params: LinkParams, rng: np.random.Generator, counters: LinkCounters):
        self.params = params
        self.rng = rng
        self.counters = counters
        if params.loss_model == "gilbert":
            self.p_exit_bad = 1.0 / params.burst
            self.p_enter_bad = (1.0 if params.loss >= 1.0
                                else params.loss * self.p_exit_bad / (1.0 - params.loss))
            self.bad = bool(rng.random() < params.loss)  # start in the stationary distribution

    def lost(self) -> bool:
        p = self.params
        if p.loss_model == "none":
            return False
        if p.loss_model == "bernoulli":
            return bool(self.rng.random() < p.loss)
        u = self.rng.random()
        self.bad = (u >= self.p_exit_bad) if self.bad else (u < self.p_enter_bad)
        return self.bad

    def delay(self) -> int:
        p = self.params
        jitter = int(self.rng.integers(0, p.jitter_ticks + 1)) if p.jitter_ticks else 0
        return 1 + p.latency_ticks + jitter


class WifiEmulator:
    """Team messages in, per-receiver deliveries out; deterministic for one seed."""

    def __init__(self, params: WifiParams, members: Mapping[int, Sequence[int]], seed: int):
        self.params = params
        self.members = {team: tuple(sorted(numbers)) for team, numbers in members.items()}
        self.teams = {team: TeamCounters(team=team, budget=params.budget) for team in self.members}
        self.links: dict[tuple[int, int, int], _Link] = {}
        for team, numbers in self.members.items():
            for sender in numbers:
                for receiver in numbers:
                    if sender != receiver:
                        key = (team, sender, receiver)
                        rng = np.random.default_rng(
                            np.random.SeedSequence([seed, _WIFI_STREAM, team, sender, receiver]))
                        self.links[key] = _Link(params.link(*key), rng,
                                                LinkCounters(team=team, sender=sender, receiver=receiver))
        # due tick -> [(sender, order, team, receiver, payload)]
        self._queue: dict[int, list[tuple[int, int, int, int, bytes]]] = {}
        self._order = 0

    def send(self, tick: int, team: int, sender: int, payload: bytes, counted: bool = True
             ) -> list[tuple[int, str, int]]:
        """Radio one message of `sender` (sent with tick `tick`'s actuator frame). Returns
        its fate at each teammate: (receiver, "delivered" | "lost" | "over_budget" |
        "oversize", delay in ticks); an over-budget message is still delivered."""
        counters = self.teams[team]
        counters.sent += 1
        over = False
        if counted:
            counters.counted += 1
            if counters.budget is not None and counters.counted > counters.budget:
                counters.over_budget += 1
                over = True
        receivers = [r for r in self.members[team] if r != sender]
        if len(payload) > self.params.max_bytes:
            counters.oversize += 1
            return [(r, "oversize", 0) for r in receivers]
        fates = []
        for receiver in receivers:
            link = self.links[(team, sender, receiver)]
            link.counters.sent += 1
            link.counters.over_budget += int(over)
            if link.lost():
                link.counters.lost += 1
                fates.append((receiver, "lost", 0))
                continue
            delay = link.delay()
            self._order += 1
            self._queue.setdefault(tick + delay, []).append((sender, self._order, team, receiver, payload))
            fates.append((receiver, "over_budget" if over else "delivered", delay))
        return fates

    def set_link_params(self, params: LinkParams, team: int | None = None) -> None:
        """New loss and delay parameters for every link (of `team` only, when given) from
        now on; each link keeps its random stream and counters (a scenario's set_wifi)."""
        for key, link in self.links.items():
            if team is None or key[0] == team:
                self.links[key] = _Link(params, link.rng, link.counters)

    def due(self, tick: int) -> dict[tuple[int, int], list[bytes]]:
        """Messages arriving at tick `tick`, per (team, receiver), in a deterministic order
        (earlier due tick first, then sender number, then sending order)."""
        ready = sorted(t for t in self._queue if t <= tick)
        out: dict[tuple[int, int], list[bytes]] = {}
        for t in ready:
            for sender, _, team, receiver, payload in sorted(self._queue.pop(t)):
                out.setdefault((team, receiver), []).append(payload)
                self.links[(team, sender, receiver)].counters.delivered += 1
        return out

    def counters(self) -> WifiCounters:
        return WifiCounters(
            teams=[msgspec.structs.replace(c) for c in self.teams.values()],
            links=[msgspec.structs.replace(link.counters) for link in self.links.values()])
