"""The GameController process: a thin lockstep shell around the Referee on zenoh.

`python -m gamecontroller.process --match-id ID --connect tcp/127.0.0.1:PORT
[--config match.json] [--preset current] [--udp] [--udp-host H] [--udp-port P]
[--udp-return-port P]`

- subscribes `spl/<id>/referee/view` (one view per tick from the world), answers each
  with one `spl/<id>/referee/decision` (the same tick) and publishes the packet on
  `spl/<id>/gc/data` whenever the decision carries one (2 Hz and on changes);
- serves operator commands as a queryable on `spl/<id>/gc/operator` (JSON
  OperatorCommand in, JSON OperatorResult back), applied between ticks;
- optionally bridges the packets to UDP (3838 out, 3939 in) for real SPL tools.
Session: a client of the world's peer (peer only when it listens), multicast and gossip scouting off
(docs/architecture.md, Processes).
"""
from __future__ import annotations

import argparse
import json
import re
import signal
import sys
import threading

import msgspec
import zenoh

from gamecontroller.config import GameConfig, TeamSetup
from gamecontroller.operator import (OperatorError, OperatorResult, execute, parse_command,
                                     refuse)
from gamecontroller.referee import Referee, RefereeParams
from gamecontroller.referee_view import VIEW_DECODER, RefereeDecision
from gamecontroller.udp_bridge import UdpBridge, UdpBridgeParams
from gamecontroller.wire import TeamColour

_ENDPOINT = re.compile(r"^tcp/[A-Za-z0-9_.\-\[\]:]+:\d{1,5}$")
_MATCH_ID = re.compile(r"^[A-Za-z0-9_-]{1,64}$")
_DECISION_ENCODER = msgspec.msgpack.Encoder()


def keys(match_id: str) -> dict[str, str]:
    if not _MATCH_ID.match(match_id or ""):
        raise ValueError(f"match_id: {match_id!r}; allowed: 1-64 of A-Z a-z 0-9 _ -")
    root = f"spl/{match_id}"
    return {"view": f"{root}/referee/view", "decision": f"{root}/referee/decision",
            "gc_data": f"{root}/gc/data", "operator": f"{root}/gc/operator"}


def session_config(connect: list[str] = (), listen: list[str] = ()) -> zenoh.Config:
    for e in (*connect, *listen):
        if not _ENDPOINT.match(e):
            raise ValueError(f"endpoint: {e!r}; allowed: tcp/HOST:PORT")
    # a client of the world's peer when it only connects: with gossip off a peer does not
    # forward between two other peers (measured, match/zenoh_session.py), so the world
    # must route the GameController's gc/data and operator traffic
    conf = {"mode": "peer" if listen else "client", "listen": {"endpoints": list(listen)},
            "connect": {"endpoints": list(connect)},
            "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
            "transport": {"unicast": {"lowlatency": True, "qos": {"enabled": False}}}}
    return zenoh.Config.from_json5(json.dumps(conf))


class GcProcess:
    """The shell: bytes in, bytes out, the Referee in between under one lock."""

    def __init__(self, session: zenoh.Session, match_id: str, referee: Referee,
                 bridge: UdpBridge | None = None) -> None:
        self.keys = keys(match_id)
        self.referee = referee
        self.bridge = bridge
        self.views_rejected = 0
        self.decisions_sent = 0
        self._lock = threading.Lock()
        self.error: BaseException | None = None   # a crash of the referee, raised by run()
        self._failed = threading.Event()
        block = zenoh.CongestionControl.BLOCK
        self._pub_decision = session.declare_publisher(self.keys["decision"],
                                                       congestion_control=block, express=True)
        self._pub_gc_data = session.declare_publisher(self.keys["gc_data"],
                                                      congestion_control=block, express=True)
        # The referee steps in the subscriber's callback: no hand-over to another thread,
        # whose wake-up every tick would cost more than the step (docs/performance.md).
        self._sub = session.declare_subscriber(
            self.keys["view"], lambda sample: self._on_view(sample.payload.to_bytes()))
        self._queryable = session.declare_queryable(self.keys["operator"], self._on_operator)

    def handle_view(self, payload: bytes) -> RefereeDecision | None:
        """One tick: decode the view, step the referee, publish the decision."""
        try:
            view = VIEW_DECODER.decode(payload)
        except (msgspec.DecodeError, msgspec.ValidationError):
            self.views_rejected += 1
            return None
        if self.bridge is not None:
            extra = self.bridge.poll()
            if extra:
                view = msgspec.structs.replace(view, gc_returns=[*view.gc_returns, *extra])
        with self._lock:
            decision = self.referee.step(view)
        self._pub_decision.put(_DECISION_ENCODER.encode(decision))
        self.decisions_sent += 1
        if decision.packet is not None:
            self._pub_gc_data.put(decision.packet)
            if self.bridge is not None:
                self.bridge.send(decision.packet)
        return decision

    def _on_view(self, payload: bytes) -> None:
        if self._failed.is_set():
            return
        try:
            self.handle_view(payload)
        except BaseException as exc:   # the process ends with it (run raises it)
            self.error = exc
            self._failed.set()

    def _on_operator(self, query: zenoh.Query) -> None:
        try:
            payload = query.payload.to_bytes() if query.payload is not None else b""
            command = parse_command(payload)
            with self._lock:
                result = execute(self.referee, command)
        except OperatorError as exc:
            with self._lock:
                refuse(self.referee, None, str(exc))
            result = OperatorResult(False, str(exc))
        query.reply(query.key_expr, msgspec.json.encode(result))

    def run(self, stop: threading.Event) -> None:
        """Until `stop`; the views are handled as they arrive (_on_view)."""
        while not stop.wait(0.1):
            if self._failed.is_set():
                raise self.error

    def close(self) -> None:
        self._sub.undeclare()
        self._queryable.undeclare()
        self._pub_decision.undeclare()
        self._pub_gc_data.undeclare()
        if self.bridge is not None:
            self.bridge.close()


# ---------------------------------------------------------------- configuration

COLOURS = {c.name.lower(): c for c in TeamColour} | {"grey": TeamColour.GRAY,
                                                     "cyan": TeamColour.BLUE,
                                                     "pink": TeamColour.RED,
                                                     "magenta": TeamColour.RED,
                                                     "violet": TeamColour.PURPLE}
# a goalkeeper jersey that differs from the field players' (the rules require it)
_KEEPER_COLOUR = {TeamColour.BLUE: TeamColour.YELLOW, TeamColour.RED: TeamColour.BLACK}


def colour(name: str, field_name: str) -> TeamColour:
    try:
        return COLOURS[str(name).lower()]
    except KeyError:
        raise ValueError(f"{field_name}: {name!r}; allowed: {', '.join(sorted(COLOURS))}") from None


def config_from_match(match: dict, preset: str | None = None) -> GameConfig:
    """The GameConfig of a match config file (the conductor's match.json): preset, players
    per team, half length and break, message budget, team numbers and colours."""
    name = preset or match.get("preset", "current")
    overrides: dict = {}
    if "players" in match:
        overrides["players_per_team"] = int(match["players"])
    if "half_length" in match:
        overrides["half_duration"] = float(match["half_length"])
    if "half_time_break" in match:
        overrides["half_time_break"] = float(match["half_time_break"])
    if int(match.get("budget", -1)) >= 0:
        overrides["message_budget"] = int(match["budget"])
    teams = []
    for side in ("home", "away"):
        spec = match.get(side)
        if spec is None:
            break
        fp = colour(spec.get("color", "blue"), f"{side}.color")
        keeper = _KEEPER_COLOUR.get(fp, TeamColour.YELLOW if fp != TeamColour.YELLOW
                                    else TeamColour.BLACK)
        teams.append(TeamSetup(number=int(spec["team_number"]), field_player_colour=fp,
                               goalkeeper_colour=keeper))
    if len(teams) == 2:
        overrides["teams"] = tuple(teams)
    return GameConfig.from_preset(name, **overrides)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="gamecontroller.process", description=__doc__.split("\n")[0])
    p.add_argument("--match-id", required=True)
    p.add_argument("--connect", action="append", default=[], help="tcp/HOST:PORT of the world")
    p.add_argument("--listen", action="append", default=[])
    p.add_argument("--config", help="match config JSON (the conductor's match.json)")
    p.add_argument("--preset", help="rules preset (overrides the config file's)")
    p.add_argument("--udp", action="store_true", help="bridge the packets to UDP 3838/3939")
    p.add_argument("--udp-host", default="127.0.0.1")
    p.add_argument("--udp-port", type=int, default=3838)
    p.add_argument("--udp-return-port", type=int, default=3939)
    args = p.parse_args(argv)
    try:
        match = {}
        if args.config:
            with open(args.config, "rb") as f:
                match = json.loads(f.read())
        config = config_from_match(match, args.preset)
        k = keys(args.match_id)
        conf = session_config(args.connect, args.listen)
        bridge = UdpBridge(UdpBridgeParams(host=args.udp_host, data_port=args.udp_port,
                                           return_port=args.udp_return_port)) if args.udp else None
    except (ValueError, OSError) as exc:
        print(f"gamecontroller: error: {exc}", file=sys.stderr)
        return 2
    session = zenoh.open(conf)
    shell = GcProcess(session, args.match_id, Referee(config=config, params=RefereeParams()),
                      bridge)
    stop = threading.Event()
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, lambda *_: stop.set())
    print(json.dumps({"ready": {"view": k["view"], "operator": k["operator"]}}), flush=True)
    try:
        shell.run(stop)
    finally:
        shell.close()
        session.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
