"""The world's inbox: what the robots publish, in arrival order, handed to the world's main
thread in batches.

Each wake-up of a thread costs about 25 us of CPU on this machine, and a woken world (a normal
task) preempts the robot running on that core, which then finds its caches cold
(docs/performance.md). So zenoh's callback only appends, and wakes the main thread once the
number of actuator frames it waits for is in (or, before the match, on any message).
"""
from __future__ import annotations

import threading
import time
from collections import deque

ACTUATORS_SUFFIX = "/actuators"


class Inbox:
    def __init__(self) -> None:
        self._items: deque[tuple[str, bytes]] = deque()
        self._cv = threading.Condition(threading.Lock())
        self._frames = 0          # actuator frames among _items
        self._want: int | None = None   # frames the reader waits for (0: any message); None: nobody waits

    def put(self, key: str, payload: bytes) -> None:
        """From zenoh's callback thread."""
        with self._cv:
            self._items.append((key, payload))
            if key.endswith(ACTUATORS_SUFFIX):
                self._frames += 1
            if self._want is not None and (self._want == 0 or self._frames >= self._want):
                self._cv.notify()

    def take(self, frames: int, timeout: float) -> list[tuple[str, bytes]]:
        """Everything that came since the last take, once `frames` actuator frames are among
        it (frames 0: once anything came) or after `timeout` s, whatever there is then."""
        deadline = time.monotonic() + timeout
        with self._cv:
            self._want = frames
            try:
                while not (self._items if frames == 0 else self._frames >= frames):
                    remaining = deadline - time.monotonic()
                    if remaining <= 0:
                        break
                    self._cv.wait(remaining)
            finally:
                self._want = None
            items = list(self._items)
            self._items.clear()
            self._frames = 0
            return items
