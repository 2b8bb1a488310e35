"""Stopping a match: each child gets its own grace between SIGTERM and SIGKILL, so the
recorder (whose close writes the log's footer and summary) is not killed with the others."""
import os
import subprocess
import sys
import types

from match.conductor import RECORDER_STOP_GRACE, STOP_GRACE, Child, Conductor

STUBBORN = "import signal, threading; signal.signal(signal.SIGTERM, signal.SIG_IGN); print('ready', flush=True); threading.Event().wait()"
# on SIGTERM: wait until the stubborn child is gone (it is killed after its own grace), then
# write the file, as a recorder finishing its log after the others have stopped
SLOW_CLOSE = """
import os, signal, sys, threading, time
stop = threading.Event()
signal.signal(signal.SIGTERM, lambda *_: stop.set())
print("ready", flush=True)
stop.wait()
pid, out = int(sys.argv[1]), sys.argv[2]
while True:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        break
    with open(f"/proc/{pid}/stat") as f:
        if f.read().split(")")[-1].split()[0] == "Z":
            break
    time.sleep(0.01)
open(out, "w").write("closed")
"""


def _child(name: str, argv: list[str], grace: float) -> Child:
    child = Child(name, argv, os.devnull, grace=grace)
    child.proc = subprocess.Popen(argv, start_new_session=True, stdout=subprocess.PIPE, text=True)
    return child


def test_the_recorder_gets_longer_than_the_others():
    assert RECORDER_STOP_GRACE > STOP_GRACE


def test_a_child_with_a_long_grace_finishes_after_a_stubborn_one_is_killed(tmp_path):
    out = tmp_path / "closed"
    stubborn = _child("stubborn", [sys.executable, "-c", STUBBORN], grace=0.3)
    slow = _child("slow", [sys.executable, "-c", SLOW_CLOSE, str(stubborn.proc.pid), str(out)], grace=60.0)
    for child in (stubborn, slow):   # each one's SIGTERM handler is installed
        assert child.proc.stdout.readline().strip() == "ready"
    # the slow one first: its wait must not hold back the stubborn one's kill
    fake = types.SimpleNamespace(children={"slow": slow, "stubborn": stubborn}, _stop=Conductor._stop)
    Conductor._stop_all(fake)
    assert stubborn.proc.returncode == -9
    assert slow.proc.returncode == 0
    assert out.read_text() == "closed"
