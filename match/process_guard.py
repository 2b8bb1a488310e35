"""Children die with their parent: PR_SET_PDEATHSIG through ctypes (Linux).

Used as `preexec_fn` of every process the conductor starts (and by processes that start
their own), so no orphan survives the conductor even when it is killed with SIGKILL.
"""
from __future__ import annotations

import ctypes
import os
import signal
import threading

PR_SET_PDEATHSIG = 1  # linux/prctl.h


def die_with_parent(parent_pid: int, sig: int = signal.SIGTERM) -> None:
    """In the child: ask the kernel for `sig` when the parent dies; exit now if it already has."""
    libc = ctypes.CDLL(None, use_errno=True)
    if libc.prctl(PR_SET_PDEATHSIG, sig, 0, 0, 0) != 0:
        raise OSError(ctypes.get_errno(), "prctl(PR_SET_PDEATHSIG) failed")
    if os.getppid() != parent_pid:  # the parent died before prctl took effect
        os._exit(1)


def preexec_for(parent_pid: int, sig: int = signal.SIGTERM, nice: int = 0, batch: bool = False):
    """`preexec_fn` for a child: die with the parent; `nice` lowers its CPU priority;
    `batch` (SCHED_BATCH) stops it from preempting others when it wakes up."""
    def setup() -> None:
        die_with_parent(parent_pid, sig)
        if batch and hasattr(os, "SCHED_BATCH"):
            try:
                os.sched_setscheduler(0, os.SCHED_BATCH, os.sched_param(0))
            except OSError:   # not allowed here: the nice value alone still lowers it
                pass
        if nice:
            os.nice(nice)
    return setup


def batch_helper_threads() -> int:
    """SCHED_BATCH for every thread of this process but the calling one (zenoh's I/O and
    callback threads): their wake-ups, one per message, then wait for the running thread's
    slice instead of preempting it, so a robot is not thrown out of its caches in the middle
    of a tick by each answer that arrives here. Returns how many threads were changed."""
    if not hasattr(os, "SCHED_BATCH"):
        return 0
    me, changed = threading.get_native_id(), 0
    for name in os.listdir("/proc/self/task"):
        tid = int(name)
        if tid == me:
            continue
        try:
            os.sched_setscheduler(tid, os.SCHED_BATCH, os.sched_param(0))
            changed += 1
        except OSError:
            pass
    return changed
