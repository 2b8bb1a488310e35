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
