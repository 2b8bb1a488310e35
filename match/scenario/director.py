"""The test director's hands, inside the world process: a scenario's timed actions applied
between ticks through the world's one teleport API (place_ball, place_robot, kick_ball,
push_robot), the WiFi emulator and the GameController's operator interface
(`gc/operator`, as `spl-match gc` sends it). Each action is logged as a "director" event
with its reason, like a referee's decision. The robots still move only through their
actuators; these hands are the one exception the design allows (docs/architecture.md)."""
from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from match.scenario.plan import PlannedAction, ScenarioPlan
from match.world.wifi import LinkParams
from match.world.ids import RobotId

OPERATOR_WAIT = 20.0   # s of wall time the GameController gets to answer at start-up


class DirectorError(RuntimeError):
    """An action the world or the GameController refused: names it and why."""


class Director:
    """`start()` once before the first tick, `before_tick(k)` before every tick.
    `operator(fields) -> (ok, message)` sends one operator command (None: no
    GameController); `emit(kind, robot, data)` logs an event; `kill(robot, reason)`
    declares a robot dead (the world's own path: limp, the conductor stops the process)."""

    def __init__(self, plan: ScenarioPlan, world: Any, wifi: Any,
                 operator: Callable[[dict], tuple[bool, str]] | None,
                 emit: Callable[[str, RobotId | None, dict], None],
                 kill: Callable[[RobotId, str], None]) -> None:
        self.plan, self.world, self.wifi = plan, world, wifi
        self.operator, self.emit, self.kill = operator, emit, kill
        self._actions = sorted(plan.actions, key=lambda a: a.tick)
        self._next = 0

    def start(self) -> None:
        vx, vy = self.plan.ball_velocity
        if vx or vy:
            self.world.kick_ball((vx, vy))
            self.emit("director", None, {"action": "ball_velocity", "vx": vx, "vy": vy,
                                         "reason": f"scenario {self.plan.name!r}: start"})
        for fields in self.plan.gc_start:
            self._operate(fields, "start", wait=OPERATOR_WAIT)

    def before_tick(self, tick: int) -> None:
        while self._next < len(self._actions) and self._actions[self._next].tick <= tick:
            action = self._actions[self._next]
            self._next += 1
            self._apply(action)

    # ------------------------------------------------------------------ actions
    def _apply(self, a: PlannedAction) -> None:
        rid = RobotId(*a.robot) if a.robot is not None else None
        data: dict = {"action": a.kind, "at": a.at,
                      "reason": f"scenario {self.plan.name!r}: {a.kind} at {a.at} s"}
        if a.kind == "kick_ball":
            self.world.kick_ball(a.xy)
            data.update(vx=a.xy[0], vy=a.xy[1])
        elif a.kind == "place_ball":
            where = self.world.place_ball(a.xy, a.velocity or (0.0, 0.0))
            data.update(x=where[0], y=where[1])
        elif a.kind == "place_robot":
            where = self.world.place_robot(rid, a.pose)
            data.update(x=where[0], y=where[1], theta=where[2])
        elif a.kind == "push_robot":
            self.world.push_robot(rid, a.xy)
            data.update(vx=a.xy[0], vy=a.xy[1])
        elif a.kind == "kill_robot":
            self.emit("director", rid, data)
            self.kill(rid, data["reason"])
            return
        elif a.kind == "set_wifi":
            self.wifi.set_link_params(LinkParams(**a.wifi), a.team)
            data.update(a.wifi, team=a.team)
        elif a.operator is not None:   # penalize, unpenalize, set_state, set_play
            data["ok"], data["answer"] = self._operate(a.operator, f"{a.kind} at {a.at} s")
        else:
            raise DirectorError(f"action {a.kind!r}: no hands for it")
        self.emit("director", rid, data)

    def _operate(self, fields: dict, what: str, wait: float = 5.0) -> tuple[bool, str]:
        """One operator command, retried until a GameController answers (it may still be
        declaring its queryable at the start); its refusal is logged, not fatal."""
        if self.operator is None:
            raise DirectorError(f"scenario {self.plan.name!r}: {what} needs a GameController")
        deadline = time.monotonic() + wait
        fields = {**fields, "reason": f"scenario {self.plan.name!r}: {what}"}
        while True:
            try:
                ok, message = self.operator(fields)
                break
            except LookupError as exc:     # nobody answered yet
                if time.monotonic() >= deadline:
                    raise DirectorError(f"scenario {self.plan.name!r}: {what}: {exc}") from None
                time.sleep(0.05)
        if not ok:
            self.emit("director_refused", None, {"command": fields, "answer": message,
                                                 "reason": fields["reason"]})
        return ok, message
