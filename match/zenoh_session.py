"""Zenoh sessions of a match: on loopback, no multicast or gossip scouting.

The world listens as a peer (on tcp/127.0.0.1:<port>, beyond loopback only when the user
asks with --listen); every other process connects to it as a client. Measured here
(zenoh 1.10): with gossip off a peer does not forward between two other peers connected
to it, so a spectator or a test connected to the world as a peer never sees what the
robots publish; as clients of the world's peer they do (the world routes), and nothing
else changes: one session still reaches one subscriber in order.
"""
from __future__ import annotations

import json
import re
import socket

import zenoh

_ENDPOINT = re.compile(r"^tcp/(?P<host>\[[0-9a-fA-F:]+\]|[A-Za-z0-9_.-]+):(?P<port>\d{1,5})$")


class EndpointError(ValueError):
    pass


def check_endpoint(endpoint: str, flag: str = "endpoint") -> str:
    m = _ENDPOINT.match(endpoint or "")
    if not m or not (0 < int(m.group("port")) < 65536):
        raise EndpointError(f"{flag}: {endpoint!r}; allowed: tcp/HOST:PORT with PORT 1..65535")
    return endpoint


CONNECT_TIMEOUT_MS = 30000  # a client waits this long for the world to answer
# zenoh's receive task keeps rx buffer_size / batch_size (default 65535 / 65535: one) batch
# buffers and allocates a fresh zeroed 64 KiB one whenever that one is still held, as it
# often is in a robot process (docs/performance.md). With four, one is always free.
RX_BUFFER_BYTES = 4 * 65535


def config(listen: list[str] = (), connect: list[str] = ()) -> zenoh.Config:
    """Peer when it listens (the world), client of the world otherwise."""
    conf = {
        "mode": "peer" if listen else "client",
        "listen": {"endpoints": [check_endpoint(e, "listen") for e in listen]},
        "connect": {"endpoints": [check_endpoint(e, "connect") for e in connect],
                    "timeout_ms": {"router": -1, "peer": -1, "client": CONNECT_TIMEOUT_MS}},
        "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
        "transport": {"unicast": {"lowlatency": True, "qos": {"enabled": False}},
                      "link": {"rx": {"buffer_size": RX_BUFFER_BYTES}}},
    }
    return zenoh.Config.from_json5(json.dumps(conf))


def open_session(listen: list[str] = (), connect: list[str] = ()) -> zenoh.Session:
    return zenoh.open(config(listen, connect))


def port_free(port: int, host: str = "127.0.0.1") -> bool:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind((host, port))
        except OSError:
            return False
    return True


def free_port(host: str = "127.0.0.1") -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        return s.getsockname()[1]
