"""A match log survives its writer being killed: read back to its last complete message."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap

import pytest

from match.recording.reader import read_log
from match.recording.schemas import (TOPIC_INFO, TOPIC_WORLD_STATE, MatchInfo, RobotEntry,
                                     TeamEntry, WorldStateFrame)
from match.recording.writer import MatchLogWriter
from match.messages import RobotState

WRITER_SCRIPT = textwrap.dedent("""
    import sys
    from match.recording.schemas import MatchInfo, TeamEntry, RobotEntry
    from match.messages import WorldState, RobotState
    from match.recording.writer import MatchLogWriter
    info = MatchInfo(match_id="killed", teams=[TeamEntry(0, 5, "A", "blue"), TeamEntry(1, 6, "B", "red")],
                     robots=[RobotEntry(0, 1)])
    w = MatchLogWriter(sys.argv[1], info)
    tick = 0
    while True:   # until killed
        w.world_state(WorldState(tick=tick, sim_time=tick * 0.01, qpos=[tick * 0.001] * 40,
                      ball_position=(tick * 0.001, 0.0, 0.05), ball_velocity=(0.1, 0.0, 0.0),
                      robots=[RobotState(0, 1, (0.0, 0.0, 0.0), False, True, False)]))
        print(tick, flush=True)
        tick += 1
""")


def test_log_of_a_writer_killed_with_sigkill_reads_to_its_last_complete_message(tmp_path):
    path = tmp_path / "killed.mcap"
    proc = subprocess.Popen([sys.executable, "-c", WRITER_SCRIPT, str(path)],
                            stdout=subprocess.PIPE, text=True)
    acknowledged = -1
    try:
        for line in proc.stdout:            # the writer reports each message it wrote
            acknowledged = int(line)
            if acknowledged >= 300:
                break
    finally:
        os.kill(proc.pid, signal.SIGKILL)   # mid-write: it keeps writing until this lands
        proc.wait(timeout=10)
    assert proc.returncode == -signal.SIGKILL
    log = read_log(path)
    assert not log.complete                 # no footer: the process never closed it
    states = [m.message for m in log.topic(TOPIC_WORLD_STATE)]
    ticks = [s.tick for s in states]
    # every message the writer had finished is there, in order, none missing
    assert len(ticks) >= acknowledged + 1
    assert ticks == list(range(len(ticks)))
    assert states[-1].ball_position[0] == pytest.approx(ticks[-1] * 0.001, abs=1e-9)
    assert log.info is not None and log.info.match_id == "killed"
    # and the summary can still be computed from what was logged
    summary = log.summary()
    assert summary.complete is False
    assert summary.message_counts[TOPIC_WORLD_STATE] == len(ticks)


def _write_small_log(path, n: int) -> list[int]:
    info = MatchInfo(match_id="cut", teams=[TeamEntry(0, 1, "A", "blue"), TeamEntry(1, 2, "B", "red")],
                     robots=[RobotEntry(0, 1)])
    with MatchLogWriter(path, info) as w:
        for tick in range(n):
            w.world_state(WorldStateFrame(tick=tick, sim_time=tick * 0.033, qpos=[0.5] * 8,
                                          ball_position=(tick * 0.1, 0.0, 0.05),
                                          ball_velocity=(0.0, 0.0, 0.0),
                                          robots=[RobotState(0, 1, (tick * 0.01, 0.0, 0.0),
                                                             False, True, False)]))
    return list(range(n))


def test_a_log_cut_at_any_byte_gives_a_prefix_of_its_messages(tmp_path):
    full_path = tmp_path / "full.mcap"
    ticks = _write_small_log(full_path, 6)
    data = full_path.read_bytes()
    full = read_log(full_path)
    assert full.complete and [m.message.tick for m in full.topic(TOPIC_WORLD_STATE)] == ticks
    cut_path = tmp_path / "cut.mcap"
    previous = 0
    counts = set()
    # the schema records fill the first part of the file: cut them coarsely, the
    # messages and the end finely
    first_message = data.index(b'{"tick":0')
    summary_start = data.index(b"summary.json")
    cuts = (list(range(0, first_message, 41)) + list(range(first_message - 20, summary_start, 2))
            + list(range(summary_start, len(data) + 1, 23)))
    for cut in cuts:
        cut_path.write_bytes(data[:cut])
        log = read_log(cut_path)
        got = [m.message.tick for m in log.topic(TOPIC_WORLD_STATE)]
        assert got == ticks[:len(got)]      # a prefix: nothing reordered, nothing invented
        assert len(got) >= previous         # more bytes never lose a message
        previous = len(got)
        counts.add(len(got))
        assert not log.errors               # a cut record is dropped, never half-decoded
    assert counts == set(range(len(ticks) + 1))  # every prefix length occurs


def test_a_clean_close_keeps_everything_and_the_info(tmp_path):
    path = tmp_path / "clean.mcap"
    ticks = _write_small_log(path, 40)
    log = read_log(path)
    assert log.complete
    assert [m.message.tick for m in log.topic(TOPIC_WORLD_STATE)] == ticks
    assert log.topic(TOPIC_INFO)[0].message.match_id == "cut"


COMPRESSED_WRITER_SCRIPT = textwrap.dedent("""
    import sys, time
    from match.recording.schemas import MatchInfo, TeamEntry, RobotEntry
    from match.messages import WorldState, RobotState
    from match.recording.writer import MatchLogWriter, WriterParams
    info = MatchInfo(match_id="killed", teams=[TeamEntry(0, 5, "A", "blue"), TeamEntry(1, 6, "B", "red")],
                     robots=[RobotEntry(0, 1)])
    w = MatchLogWriter(sys.argv[1], info, params=WriterParams(compression=sys.argv[2], chunk_seconds=0.2))
    tick = 0
    while True:   # until killed; each line: the tick written and the wall time after it
        w.world_state(WorldState(tick=tick, sim_time=tick * 0.01, qpos=[tick * 0.001] * 40,
                      ball_position=(tick * 0.001, 0.0, 0.05), ball_velocity=(0.1, 0.0, 0.0),
                      robots=[RobotState(0, 1, (0.0, 0.0, 0.0), False, True, False)]))
        print(tick, time.monotonic(), flush=True)
        tick += 1
""")


@pytest.mark.parametrize("compression", ["zstd", "lz4"])
def test_a_compressed_log_killed_loses_at_most_its_open_chunk(tmp_path, compression):
    """Chunks are closed every chunk_seconds of wall time: a SIGKILL loses only the
    messages written within the last chunk_seconds (plus the timer's quarter period)."""
    path = tmp_path / "killed.mcap"
    proc = subprocess.Popen([sys.executable, "-c", COMPRESSED_WRITER_SCRIPT, str(path), compression],
                            stdout=subprocess.PIPE, text=True)
    written: list[tuple[int, float]] = []
    try:
        for line in proc.stdout:
            tick, at = line.split()
            written.append((int(tick), float(at)))
            if written[-1][1] - written[0][1] >= 1.0 and len(written) >= 50:
                break
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        killed_at = written[-1][1]
        proc.wait(timeout=10)
    log = read_log(path)
    assert not log.complete
    ticks = [m.message.tick for m in log.topic(TOPIC_WORLD_STATE)]
    assert ticks == list(range(len(ticks)))        # a prefix, in order
    assert len(ticks) > 0                          # closed chunks are on disk
    lost = [at for tick, at in written if tick >= len(ticks)]
    # every message written more than a chunk's life (0.2 s + the timer's 0.05 s) before
    # the kill is in the log; a generous bound for a loaded machine's scheduling
    assert all(killed_at - at <= 0.2 + 0.05 + 0.5 for at in lost)
    assert log.info is not None and log.info.match_id == "killed"


def test_a_compressed_log_closed_cleanly_reads_back_whole_and_smaller(tmp_path):
    plain, packed = tmp_path / "plain.mcap", tmp_path / "packed.mcap"
    info = MatchInfo(match_id="zip", teams=[TeamEntry(0, 1, "A", "blue"), TeamEntry(1, 2, "B", "red")],
                     robots=[RobotEntry(0, 1)])
    from match.recording.writer import WriterParams
    for path, compression in ((plain, "none"), (packed, "zstd")):
        with MatchLogWriter(path, info, params=WriterParams(compression=compression)) as w:
            for tick in range(500):
                w.world_state(WorldStateFrame(tick=tick, sim_time=tick * 0.033, qpos=[0.5 + tick * 1e-4] * 40,
                                              ball_position=(tick * 0.1, 0.0, 0.05),
                                              ball_velocity=(0.0, 0.0, 0.0),
                                              robots=[RobotState(0, 1, (tick * 0.01, 0.0, 0.0),
                                                                 False, True, False)]))
    a, b = read_log(plain), read_log(packed)
    assert b.complete and b.summary().message_counts == a.summary().message_counts
    assert [m.message for m in b.topic(TOPIC_WORLD_STATE)] == [m.message for m in a.topic(TOPIC_WORLD_STATE)]
    assert packed.stat().st_size * 3 < plain.stat().st_size
