"""The recorder process: a running match's zenoh streams into an MCAP log.

`python -m match.recording.recorder --match-id ID --connect tcp/127.0.0.1:PORT
--output match.mcap [--config resolved.json]` (the conductor starts it for
`spl-match run --record`). It joins as a client of the world (match.zenoh_session: the
world routes the robots' streams to its clients; a second peer would not get them all). It records world/state, gc/data (timestamped with the last
clock tick), robot/*/*/debug, events and team/messages as they arrive; SIGTERM or SIGINT
closes the log with its summary. A frame that does not decode is counted and skipped,
never written. The world model is attached at the start: from --config, or asked of the
world (waiting up to --model-wait s; without it the log records but cannot be replayed).
"""
from __future__ import annotations

import argparse
import signal
import sys
import threading

import zenoh

from match.messages import Clock
from match.recording.bus import (BusError, fetch_info, fetch_model, info_from_config, key,
                                 load_config, model_from_config)
from match.recording.schemas import (
    Event,
    FrameDecodeError,
    MatchInfo,
    RobotDebug,
    TeamMessageRecord,
    WorldStateFrame,
    decode_msgpack,
)
from match.recording.writer import COMPRESSIONS, LogClosedError, MatchLogWriter, WriterParams
from match.zenoh_session import open_session

MODEL_WAIT = 10.0    # s to wait for the world's model before recording starts without it
# zstd chunks closed each second: a 2 x 10 min 5v5 stays well under 100 MB, and a killed
# recorder loses about its last second (writer.py)
COMPRESSION = "zstd"


class ZenohRecorder:
    def __init__(self, match_id: str, connect: list[str], output: str,
                 config_path: str | None = None, model_wait: float = MODEL_WAIT,
                 compression: str = COMPRESSION) -> None:
        self.session = open_session(connect=connect)
        self.sim_time = 0.0
        self.rejected: dict[str, int] = {}
        self.last_error = ""
        self.done = threading.Event()
        self._gc_lock = threading.Lock()
        self._last_gc: bytes | None = None
        conf = load_config(config_path) if config_path else None
        info = info_from_config(conf) if conf is not None else \
            fetch_info(self.session, match_id) or MatchInfo(match_id=match_id, teams=[], robots=[])
        self.writer = w = MatchLogWriter(output, info, params=WriterParams(compression=compression))
        # subscribe first: the match does not wait for the recorder
        self._subs = [
            self.session.declare_subscriber(key(match_id, "clock"), self._on_clock),
            self.session.declare_subscriber(key(match_id, "world/state"), self._typed(
                "world/state", WorldStateFrame, w.world_state)),
            self.session.declare_subscriber(key(match_id, "gc/data"), self._on_gc),
            self.session.declare_subscriber(key(match_id, "robot/*/*/debug"), self._typed(
                "debug", RobotDebug, w.robot_debug)),
            self.session.declare_subscriber(key(match_id, "events"), self._typed(
                "events", Event, w.event)),
            self.session.declare_subscriber(key(match_id, "team/messages"), self._typed(
                "team/messages", TeamMessageRecord, w.team_message)),
        ]
        # the model comes while recording: built from the config, or asked of the world
        self._from_config = conf is not None
        self._model_thread = threading.Thread(
            target=self._attach_model, args=(match_id, conf, model_wait), daemon=True)
        self._model_thread.start()

    def _attach_model(self, match_id: str, conf, wait: float) -> None:
        model = model_from_config(conf) if conf is not None else \
            fetch_model(self.session, match_id, wait, stop=self.done)
        if model is not None:
            try:
                self.writer.attach_model(model)
            except LogClosedError:   # the match ended first
                pass

    @property
    def has_model(self) -> bool:
        return self.writer.has_model

    def _reject(self, kind: str, exc: Exception) -> None:
        self.rejected[kind] = self.rejected.get(kind, 0) + 1
        self.last_error = f"{kind}: {exc}"

    def _typed(self, kind: str, struct_type: type, write):
        def on_sample(sample: zenoh.Sample) -> None:
            try:
                message = decode_msgpack(sample.payload.to_bytes(), struct_type)
            except FrameDecodeError as exc:
                self._reject(kind, exc)
                return
            if isinstance(message, WorldStateFrame):
                self.sim_time = max(self.sim_time, message.sim_time)
            try:
                write(message)
            except LogClosedError:   # a sample in flight while the recorder closes
                pass
        return on_sample

    def _on_clock(self, sample: zenoh.Sample) -> None:
        try:
            self.sim_time = decode_msgpack(sample.payload.to_bytes(), Clock).sim_time
        except FrameDecodeError as exc:
            self._reject("clock", exc)

    def _on_gc(self, sample: zenoh.Sample) -> None:
        packet = sample.payload.to_bytes()
        with self._gc_lock:
            # the GameController alone publishes gc/data; a packet equal to the last one
            # (same packet number) is a repeat of it, not a new packet
            if packet == self._last_gc:
                return
            self._last_gc = packet
        try:
            self.writer.gc_packet(self.sim_time, packet)
        except LogClosedError:
            pass

    def close(self):
        for s in self._subs:
            s.undeclare()
        if self._from_config:     # a model being built from the config still goes in
            self._model_thread.join(timeout=30.0)
        self.done.set()           # stop asking the world
        self._model_thread.join(timeout=5.0)
        summary = self.writer.close()
        self.session.close()
        return summary


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m match.recording.recorder")
    p.add_argument("--match-id", required=True)
    p.add_argument("--connect", action="append", required=True, metavar="ENDPOINT")
    p.add_argument("--output", required=True, metavar="FILE.mcap")
    p.add_argument("--config", default=None, help="resolved MatchConfig JSON (builds the model)")
    p.add_argument("--model-wait", type=float, default=MODEL_WAIT)
    p.add_argument("--compression", choices=tuple(COMPRESSIONS), default=COMPRESSION,
                   help="MCAP chunk compression (none: unchunked, nothing lost on a kill)")
    args = p.parse_args(argv)
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    try:
        recorder = ZenohRecorder(args.match_id, args.connect, args.output, args.config,
                                 args.model_wait, args.compression)
    except (BusError, OSError, ValueError, zenoh.ZError) as exc:
        print(f"recorder: error: {exc}", file=sys.stderr)
        return 2
    print(f"recording match {args.match_id} to {args.output}", flush=True)
    while not stop.wait(0.5):
        pass
    summary = recorder.close()
    if not recorder.has_model:
        print("recorder: no world model came (world/model queryable or --config): the log "
              "cannot be replayed", file=sys.stderr)
    if recorder.rejected:
        print(f"recorder: skipped undecodable frames {recorder.rejected} "
              f"(last: {recorder.last_error})", file=sys.stderr)
    print(f"recorded {sum(summary.message_counts.values())} messages; score "
          f"{summary.score[0]}:{summary.score[1]}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
