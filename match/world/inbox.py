"""The world's inbox: what the robots publish, in arrival order, handed to the world's main
thread in batches.

Each wake-up of a thread costs about 25 us of CPU on this machine, and a woken world (a normal
task) preempts the robot running on that core, which then finds its caches cold
(docs/performance.md). So zenoh's callback only appends, and wakes the main thread once the
number of actuator frames it waits for is in (or, before the match, on any message).
"""
from __future__ import annotations

import threading

ACTUATORS_SUFFIX = "/actuators"


class Inbox:
    """Two raw locks instead of a threading.Condition: a Condition's wait and notify are
    Python code (a new lock and a waiter list per wait), this runs a dozen times a tick."""

    def __init__(self) -> None:
        self._items: list[tuple[str, bytes]] = []
        self._lock = threading.Lock()
        self._frames = 0          # actuator frames among _items
        self._want: int | None = None   # frames the reader waits for (0: any message); None: nobody waits
        self._wake = threading.Lock()   # held while nobody is to be woken; released to wake the reader
        self._wake.acquire()

    def put(self, key: str, payload: bytes) -> None:
        """From zenoh's callback thread."""
        with self._lock:
            self._items.append((key, payload))
            if key.endswith(ACTUATORS_SUFFIX):
                self._frames += 1
            want = self._want
            if want is not None and (want == 0 or self._frames >= want):
                self._want = None
                self._wake.release()

    def take(self, frames: int, timeout: float) -> list[tuple[str, bytes]]:
        """Everything that came since the last take, once `frames` actuator frames are among
        it (frames 0: once anything came) or after `timeout` s, whatever there is then."""
        with self._lock:
            ready = bool(self._items) if frames == 0 else self._frames >= frames
            if not ready:
                self._want = frames
        if not ready and not self._wake.acquire(timeout=max(0.0, timeout)):
            with self._lock:
                if self._want is None:     # put woke us just after the timeout: take the
                    self._wake.acquire()   # release back, so the lock is held again
                self._want = None
        with self._lock:
            items, self._items = self._items, []
            self._frames = 0
            return items
