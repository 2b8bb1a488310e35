"""The world's inbox hands over batches: all actuator frames of a tick in one wake-up."""
import threading
import time

from match.world.inbox import Inbox


def test_take_returns_once_the_frames_are_in_with_everything_in_order():
    inbox = Inbox()
    woke = []

    def reader():
        woke.append(inbox.take(3, timeout=5.0))
    t = threading.Thread(target=reader)
    t.start()
    time.sleep(0.05)
    inbox.put("robot/0/1/out/team", b"t")
    inbox.put("robot/0/1/out/actuators", b"a1")
    inbox.put("robot/0/2/out/actuators", b"a2")
    time.sleep(0.05)
    assert woke == []                      # two of three frames: the reader still sleeps
    inbox.put("robot/1/1/out/actuators", b"a3")
    t.join(timeout=5.0)
    assert [p for _, p in woke[0]] == [b"t", b"a1", b"a2", b"a3"]


def test_take_times_out_with_what_came_and_keeps_nothing_twice():
    inbox = Inbox()
    inbox.put("robot/0/1/out/actuators", b"a1")
    t0 = time.monotonic()
    got = inbox.take(2, timeout=0.1)
    assert 0.09 <= time.monotonic() - t0 < 2.0
    assert got == [("robot/0/1/out/actuators", b"a1")]
    assert inbox.take(1, timeout=0.01) == []


def test_take_zero_frames_returns_on_any_message():
    inbox = Inbox()
    threading.Timer(0.05, lambda: inbox.put("robot/0/1/out/hello", b"h")).start()
    t0 = time.monotonic()
    assert inbox.take(0, timeout=5.0) == [("robot/0/1/out/hello", b"h")]
    assert time.monotonic() - t0 < 2.0


def test_frames_already_in_return_at_once():
    inbox = Inbox()
    for n in range(3):
        inbox.put(f"robot/0/{n}/out/actuators", b"a")
    t0 = time.monotonic()
    assert len(inbox.take(3, timeout=5.0)) == 3
    assert time.monotonic() - t0 < 0.5


def test_a_timed_out_take_leaves_the_inbox_ready_for_the_next_wake_up():
    inbox = Inbox()
    for _ in range(3):
        assert inbox.take(1, timeout=0.01) == []    # nothing came: each wait times out
    threading.Timer(0.05, lambda: inbox.put("robot/0/1/out/actuators", b"a")).start()
    t0 = time.monotonic()
    assert inbox.take(1, timeout=5.0) == [("robot/0/1/out/actuators", b"a")]
    assert time.monotonic() - t0 < 2.0               # woken by the frame, not the timeout
    inbox.put("robot/0/2/out/actuators", b"b")       # nobody waits: no wake-up is kept
    assert inbox.take(1, timeout=5.0) == [("robot/0/2/out/actuators", b"b")]
    threading.Timer(0.05, lambda: inbox.put("robot/0/3/out/team", b"t")).start()
    t0 = time.monotonic()
    assert inbox.take(1, timeout=0.3) == [("robot/0/3/out/team", b"t")]   # not a frame: no wake
    assert time.monotonic() - t0 >= 0.25
