"""Children of the conductor: robots run at a lower priority than the world, and at
SCHED_BATCH so that a robot woken by its sensor frame does not preempt the world."""
import os
import subprocess
import sys

from match.process_guard import preexec_for

PROBE = "import os; print(os.sched_getscheduler(0), os.nice(0))"


def test_a_batch_child_runs_at_sched_batch_and_its_nice_value():
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True,
                         preexec_fn=preexec_for(os.getpid(), nice=19, batch=True)).stdout.split()
    assert int(out[0]) == os.SCHED_BATCH and int(out[1]) == min(19, os.nice(0) + 19)


def test_a_plain_child_keeps_the_normal_policy():
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True,
                         preexec_fn=preexec_for(os.getpid())).stdout.split()
    assert int(out[0]) == os.sched_getscheduler(0) and int(out[1]) == os.nice(0)


def test_batch_helper_threads_changes_every_thread_but_the_caller():
    # in a child, so this test process keeps its own policies
    code = ("import os, threading\n"
            "from match.process_guard import batch_helper_threads\n"
            "stop = threading.Event(); tids = []\n"
            "def helper():\n"
            "    tids.append(threading.get_native_id()); stop.wait()\n"
            "threads = [threading.Thread(target=helper) for _ in range(3)]\n"
            "[t.start() for t in threads]\n"
            "while len(tids) < 3: pass\n"
            "n = batch_helper_threads()\n"
            "print(n, os.sched_getscheduler(0), *[os.sched_getscheduler(t) for t in tids])\n"
            "stop.set(); [t.join() for t in threads]\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    changed, main, *helpers = map(int, out)
    assert changed >= 3
    assert main == os.SCHED_OTHER
    assert helpers == [os.SCHED_BATCH] * 3
