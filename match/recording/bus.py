"""What the recorder and the spectator need from a running match's zenoh network, beyond
the streams: the world model (MJB) and the match info. The world process answers them
with `declare_spectator_queryables`; where it does not, a `--config` file (the resolved
MatchConfig JSON the conductor hands the world) lets them build both themselves."""
from __future__ import annotations

import json
import threading
import time
from pathlib import Path

import mujoco
import zenoh

from field.presets import preset as rule_preset
from match.recording.model_blob import model_from_bytes, model_to_bytes
from match.recording.schemas import MatchInfo, RobotEntry, TeamEntry, decode_msgpack, encode_msgpack

MODEL_KEY = "world/model"
INFO_KEY = "match/info"
QUERY_TIMEOUT = 2.0     # s per query


class BusError(ValueError):
    pass


def key(match_id: str, suffix: str) -> str:
    return f"spl/{match_id}/{suffix}"


def peer_config(connect: list[str], listen: list[str] | None = None) -> zenoh.Config:
    """Peer mode, multicast scouting off (docs/architecture.md)."""
    for endpoint in connect + (listen or []):
        if not isinstance(endpoint, str) or "/" not in endpoint:
            raise BusError(f"zenoh endpoint {endpoint!r}: not allowed; allowed: "
                           f"PROTOCOL/HOST:PORT such as tcp/127.0.0.1:7447")
    return zenoh.Config.from_json5(json.dumps({
        "mode": "peer",
        "listen": {"endpoints": listen or []},
        "connect": {"endpoints": connect},
        "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
    }))


def declare_spectator_queryables(session: zenoh.Session, match_id: str,
                                 model: mujoco.MjModel, info: MatchInfo | None = None) -> list:
    """For the world process: answer `spl/<id>/world/model` (MJB bytes) and
    `spl/<id>/match/info` (MatchInfo msgpack). Keep the handles while the match runs."""
    blob = model_to_bytes(model)
    handles = [session.declare_queryable(key(match_id, MODEL_KEY),
                                         lambda q: q.reply(q.key_expr, blob))]
    if info is not None:
        info_bytes = encode_msgpack(info)
        handles.append(session.declare_queryable(key(match_id, INFO_KEY),
                                                 lambda q: q.reply(q.key_expr, info_bytes)))
    return handles


def query_once(session: zenoh.Session, selector: str) -> bytes | None:
    for reply in session.get(selector, timeout=QUERY_TIMEOUT):
        if reply.ok is not None:
            return reply.ok.payload.to_bytes()
    return None


def fetch_model(session: zenoh.Session, match_id: str, wait: float,
                stop: threading.Event | None = None) -> mujoco.MjModel | None:
    """The world's model, asking until `wait` s have passed (or `stop` is set); None if
    nobody answered."""
    deadline = time.monotonic() + wait
    while True:
        blob = query_once(session, key(match_id, MODEL_KEY))
        if blob is not None:
            return model_from_bytes(blob)
        if time.monotonic() >= deadline or (stop is not None and stop.wait(0.2)):
            return None
        if stop is None:
            time.sleep(0.2)


def fetch_info(session: zenoh.Session, match_id: str) -> MatchInfo | None:
    blob = query_once(session, key(match_id, INFO_KEY))
    return decode_msgpack(blob, MatchInfo) if blob is not None else None


def info_from_config(conf) -> MatchInfo:
    """MatchInfo of a match.config.MatchConfig."""
    dims = rule_preset(conf.preset).field
    teams = [TeamEntry(index=i, team_number=t.team_number,
                       name=f"{t.color.capitalize()} (team {t.team_number})", color=t.color)
             for i, t in enumerate((conf.home, conf.away))]
    robots = ([RobotEntry(s.team, s.number) for s in sorted(conf.lineup, key=lambda s: (s.team, s.number))]
              if getattr(conf, "lineup", ()) else
              [RobotEntry(team, n) for team in (0, 1) for n in range(1, conf.players + 1)])
    return MatchInfo(match_id=conf.match_id, teams=teams, robots=robots, preset=conf.preset,
                     seed=conf.seed, half_duration_s=conf.half_length,
                     message_budget=conf.team_budget(), field_length_m=dims.length,
                     field_width_m=dims.width)


def load_config(path: str | Path):
    """The resolved MatchConfig of a JSON file (as the conductor writes it for the world)."""
    from match.config import from_json
    p = Path(path)
    if not p.is_file():
        raise BusError(f"--config {str(p)!r}: no such file")
    try:
        return from_json(p.read_bytes())
    except ValueError as exc:
        raise BusError(f"--config {str(p)!r}: not a resolved match config ({exc})") from None


def model_from_config(conf) -> mujoco.MjModel:
    """The world model of a MatchConfig, built as the world process builds it."""
    from match.world.server import build_world
    return build_world(conf).model


def from_config_file(path: str | Path) -> tuple[mujoco.MjModel, MatchInfo]:
    """Model and info built from a resolved MatchConfig JSON file, as the world builds them."""
    conf = load_config(path)
    return model_from_config(conf), info_from_config(conf)
