"""Helpers for tests that run real matches: real processes, real zenoh sessions."""
from __future__ import annotations

import io
import json
import os
import queue
import socket
import subprocess
import sys
import threading
import time

import msgspec

from match import config as mc
from match.conductor import Conductor, MatchResult
from match.keys import Keys
from match.messages import Event, WorldState
from match.zenoh_session import free_port, open_session


def make_config(tmp_path, match_id: str, **sections) -> mc.MatchConfig:
    # a robot silent for dead_timeout s of wall time is dead: 5 s was too short beside two
    # 5v5 matches and the suite (the robots run at nice 19 and starved; the 3v3 WiFi test
    # ended without a result on 22 December); tests of the dead robot set their own
    raw = {"match": {"id": match_id, "dead_timeout": 30.0, "startup_timeout": 120.0},
           "network": {"port": free_port()},
           "output": {"event_log": str(tmp_path / f"{match_id}.events.jsonl")}}
    for section, table in sections.items():
        raw.setdefault(section, {}).update(table)
    return mc.resolve(raw)


class MatchThread:
    """A conductor running a match in a background thread (children are its own)."""

    def __init__(self, conf: mc.MatchConfig, gc: bool | None = False):
        self.out = io.StringIO()
        self.conductor = Conductor(conf, out=self.out, gc=gc)
        self.result: MatchResult | None = None
        self.thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        try:
            self.result = self.conductor.run()
        finally:
            self.conductor.cleanup()  # the processes' logs; the event log lives in tmp_path

    def start(self) -> "MatchThread":
        self.thread.start()
        return self

    def join(self, timeout: float) -> MatchResult:
        self.thread.join(timeout)
        assert not self.thread.is_alive(), f"match did not end within {timeout} s:\n{self.out.getvalue()}"
        assert self.result is not None
        return self.result

    def all_children_exited(self) -> bool:
        return all(ch.proc is None or ch.proc.poll() is not None for ch in self.conductor.children.values())


def _wait_until_listening(port: int, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
            return
        except OSError:
            time.sleep(0.02)
    raise AssertionError(f"nothing listens on 127.0.0.1:{port} within {timeout} s")


class Observer:
    """A test's own zenoh session on the match: events and world states as they come."""

    def __init__(self, conf: mc.MatchConfig, extra_keys: tuple[str, ...] = ()):
        self.keys = Keys(conf.match_id)
        # Connect only once the world listens: a zenoh client that finds nobody retries
        # with a growing back-off and may join after the match has started, missing its
        # first events and team messages. The robots start after the world listens and
        # take about a second to import, so the test is subscribed before tick 0.
        _wait_until_listening(conf.port, timeout=120.0)
        self.session = open_session(connect=[conf.loopback_endpoint])
        self.events: queue.SimpleQueue = queue.SimpleQueue()
        self.states: list[WorldState] = []
        self.samples: dict[str, list[tuple[str, bytes]]] = {k: [] for k in extra_keys}
        ev, st = msgspec.msgpack.Decoder(Event), msgspec.msgpack.Decoder(WorldState)
        self._subs = [
            self.session.declare_subscriber(self.keys.events, lambda s: self.events.put(ev.decode(s.payload.to_bytes()))),
            self.session.declare_subscriber(self.keys.world_state, lambda s: self.states.append(st.decode(s.payload.to_bytes()))),
        ]
        for k in extra_keys:
            self._subs.append(self.session.declare_subscriber(
                f"{self.keys.root}/{k}", lambda s, k=k: self.samples[k].append((str(s.key_expr), s.payload.to_bytes()))))

    def wait_event(self, kind: str, timeout: float, **match) -> Event:
        deadline = time.monotonic() + timeout
        while True:
            try:
                e = self.events.get(timeout=max(0.01, deadline - time.monotonic()))
            except queue.Empty:
                raise AssertionError(f"no {kind!r} event within {timeout} s") from None
            if e.kind == kind and all(getattr(e, f) == v for f, v in match.items()):
                return e

    def close(self) -> None:
        for s in self._subs:
            s.undeclare()
        self.session.close()


def read_events(path: str) -> list[dict]:
    with open(path) as f:
        return [json.loads(line) for line in f]


def descendants(pid: int) -> set[int]:
    children: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
        except (OSError, IndexError, ValueError):
            continue
        children.setdefault(ppid, []).append(int(entry))
    out, todo = set(), [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            if c not in out:
                out.add(c)
                todo.append(c)
    return out


def alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def start_cli_match(tmp_path, match_id: str, **popen) -> tuple[subprocess.Popen, "os.PathLike"]:
    """`spl-match run` of a long 1v1 match as a user starts it (TOML config, own process),
    returned once its world has logged `match_start`; the caller stops it."""
    log = tmp_path / f"{match_id}.events.jsonl"
    toml = tmp_path / f"{match_id}.toml"
    toml.write_text(f"[match]\nid = '{match_id}'\nplayers = 1\nmax_sim_time = 600.0\n"
                    f"[network]\nport = {free_port()}\n[output]\nevent_log = '{log}'\n")
    proc = subprocess.Popen([sys.executable, "-m", "match.cli", "run", "--config", str(toml)], **popen)
    deadline = time.monotonic() + 120
    while not (log.exists() and "match_start" in log.read_text()):
        if time.monotonic() > deadline or proc.poll() is not None:
            proc.kill()
            raise AssertionError(f"{match_id}: no match_start within 120 s (exit {proc.poll()})")
        time.sleep(0.1)
    return proc, log
