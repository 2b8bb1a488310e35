"""The world's link to the GameController's referee: `referee/view` for tick k out (the
referee thinks while the robots do), the `referee/decision` for tick k awaited, its
placements applied by the world's hands (match/world/hands.py; between physics steps, as a
referee's hands), its events recorded, and its packet kept for the next tick's input
streams (10 ms of network latency, as a real GameController has). Without a GameController
(or once it is dead) the robots play and nothing ends the match but the clock."""
from __future__ import annotations

import queue
import time
from typing import Any

import msgspec
import zenoh

from gamecontroller import wire
from gamecontroller.referee_view import DECISION_DECODER, VIEW_ENCODER, RefereeView, RobotView, TeamWifi, parse_robot_key
from match.keys import Keys
from match.messages import Event
from match.world.ids import RobotId
from match.world.observer_link import ObserverLink
from robots.nao.poses import STAND

_STANDING = list(STAND)   # the pose the referee's hands stand a robot in


class RefereeLink:
    def __init__(self, enabled: bool, keys: Keys, session: zenoh.Session, world: Any, wifi: Any,
                 observers: ObserverLink, dead_timeout: float, half_length: float) -> None:
        self.enabled = enabled
        self.alive = True
        self.state = "PLAYING"       # without a GameController robots play
        self.first_half = True
        self.secs_remaining = 0
        self.score: tuple[int, int] = (0, 0)
        self.world = world
        self.wifi = wifi
        self.observers = observers
        self.dead_timeout = dead_timeout
        self.half_length = half_length
        self._ball_contacts = getattr(world, "ball_contacts", None)
        self._decisions: queue.SimpleQueue = queue.SimpleQueue()
        self._pub_view = session.declare_publisher(keys.referee_view, congestion_control=zenoh.CongestionControl.BLOCK,
                                                   express=True)
        self._sub_decision = session.declare_subscriber(
            keys.referee_decision, lambda s: self._decisions.put(s.payload.to_bytes()))

    def subscribed(self) -> bool:
        """The GameController subscribes to `referee/view` now."""
        return bool(self._pub_view.matching_status.matching)

    def close(self) -> None:
        self._sub_decision.undeclare()

    def view(self, k: int, truths: dict, robots: Any) -> None:
        """Show the referee tick k (its decision is awaited before the world steps), with
        each robot's liveness and the GameController returns from `robots`
        (match/world/robot_link.py RobotLink)."""
        ball = self.world.ball_truth()
        views = []
        for rid, slot in robots.sorted_slots:
            t = truths[rid]   # tuples of floats and a bool already (match/world/truth.py)
            views.append(RobotView(rid.team, rid.number, t.pose_field, (t.torso_vel[0], t.torso_vel[1]),
                                   t.fallen, slot.alive))
        contacts = [(a.key, b.key) for a, b in self.world.robot_contacts()]
        ball_contacts = [r.key for r in self._ball_contacts()] if self._ball_contacts is not None else []
        wifi = [TeamWifi(team=c.team, messages_sent=c.counted, oversize_messages=c.oversize)
                for c in self.wifi.teams.values()]
        view = RefereeView(tick=k, sim_time=self.world.sim_time, ball_position=ball.position,
                           ball_velocity=ball.velocity, robots=views, contacts=contacts,
                           ball_contacts=ball_contacts, wifi=wifi, gc_returns=robots.gc_returns)
        robots.gc_returns = []
        self._pub_view.put(VIEW_ENCODER.encode(view))

    def decision(self, k: int) -> bytes | None:
        """The referee's decision for tick k: placements applied now (between physics
        steps, as a referee's hands), events recorded; its packet is returned to ride
        the next tick's input streams."""
        emit, sim_time = self.observers.emit, self.world.sim_time
        deadline = time.monotonic() + max(self.dead_timeout, 5.0)
        decision = None
        while decision is None:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                self.alive = False
                emit(Event(tick=k, sim_time=sim_time, kind="gc_dead",
                           data={"reason": "no referee/decision in time; the match goes on without"}))
                return None
            try:
                d = DECISION_DECODER.decode(self._decisions.get(timeout=remaining))
            except queue.Empty:
                continue
            except (msgspec.DecodeError, msgspec.ValidationError) as exc:
                emit(Event(tick=k, sim_time=sim_time, kind="decision_rejected", data={"reason": str(exc)}))
                continue
            if d.tick == k:
                decision = d
        apply_placements(self.world, decision.placements, lambda kind, data: emit(
            Event(tick=k, sim_time=sim_time, kind=kind, data=data)))
        for e in decision.events:
            emit(Event(tick=k, sim_time=sim_time, kind=e.kind, data={"reason": e.reason, **dict(e.data)}))
        for p in decision.penalties:
            emit(Event(tick=k, sim_time=sim_time, kind="penalty_notice",
                       data={"robot": p.robot, "penalty": p.penalty, "seconds": p.seconds, "reason": p.reason}))
        if decision.state:
            self.state = decision.state
        self.score = tuple(decision.score)
        if decision.packet:
            try:
                data = wire.decode_game_control_data(decision.packet)
                self.first_half, self.secs_remaining = data.first_half, data.secs_remaining
            except ValueError:
                pass
        return decision.packet or None

    def game_clock(self) -> dict:
        """Which half and how much of the game is played, from the GameController's clock."""
        if not self.enabled:
            return {}
        half = 1 if self.first_half else 2
        played = (half - 1) * self.half_length + max(0.0, self.half_length - self.secs_remaining)
        if self.state == "FINISHED":
            played = half * self.half_length
        return {"half": half, "secs_remaining": self.secs_remaining,
                "game_fraction": min(1.0, played / (2 * self.half_length))}

    def finished(self) -> bool:
        return self.enabled and self.alive and self.state == "FINISHED" and not self.first_half


def apply_placements(world: Any, placements, emit) -> None:
    """The referee's hands: each Placement applied to `world` (the ball, or a robot put
    down standing: a lying one placed with its joints kept folds up on the carpet, docs/
    motion.md, Get-ups in matches); one the world refuses is `emit("placement_rejected",
    data)` and the rest go on."""
    for placement in placements:
        try:
            if placement.robot == "":
                world.place_ball(tuple(placement.pose_field[:2]))
            else:
                team, number = parse_robot_key(placement.robot)
                world.place_robot(RobotId(team, number), tuple(placement.pose_field),
                                  joint_positions=_STANDING)
        except ValueError as exc:  # the referee asked for the impossible: say so, go on
            emit("placement_rejected", {"robot": placement.robot, "reason": str(exc)})
