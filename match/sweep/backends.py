"""Where a sweep's matches run: `LocalBackend` (worker processes on this machine) or
`RayBackend` (one Ray task per match, on a local Ray or a cluster). Both take the tasks
still to play and hand each finished match's row to `on_row` in the calling thread, as
it ends; a match interrupted by a stop gives no row (it stays missing for --resume)."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
from collections.abc import Callable, Iterable
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

from match.process_guard import preexec_for
from match.sweep.player import crash_row, play_safely
from match.sweep.worker import ROW_PREFIX

OnRow = Callable[[dict], None]
PROJECT_ROOT = str(Path(__file__).resolve().parents[2])   # the folder holding match/


def default_jobs(cpus_per_match: int) -> int:
    """Matches at once on this machine: its cores over the CPUs a match declares."""
    return max(1, (os.cpu_count() or 1) // max(1, cpus_per_match))


class LocalBackend:
    """`jobs` worker processes at once, each playing one match (`python -m
    match.sweep.worker`) with its own process set; a worker that dies is a crash row."""

    def __init__(self, jobs: int, worker: list[str] | None = None) -> None:
        if jobs < 1:
            raise ValueError(f"--jobs: {jobs!r}; allowed: 1 or more")
        self.jobs = jobs
        self.worker = worker or [sys.executable, "-m", "match.sweep.worker"]
        self._procs: set[subprocess.Popen] = set()
        self._lock = threading.Lock()
        self._stopping = threading.Event()

    def _drive(self, task: dict, logs_dir: str | None) -> dict | None:
        if self._stopping.is_set():
            return None
        argv = [*self.worker, *(["--logs", logs_dir] if logs_dir else [])]
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(
            p for p in (PROJECT_ROOT, os.environ.get("PYTHONPATH", "")) if p)}
        proc = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, env=env,
                                preexec_fn=preexec_for(os.getpid()))   # dies with the sweep
        with self._lock:
            self._procs.add(proc)
        try:
            out, err = proc.communicate(json.dumps(task).encode())
        finally:
            with self._lock:
                self._procs.discard(proc)
        for line in reversed(out.decode(errors="replace").splitlines()):
            if line.startswith(ROW_PREFIX):
                return json.loads(line[len(ROW_PREFIX):])
        if self._stopping.is_set():
            return None
        tail = " | ".join(err.decode(errors="replace").strip().splitlines()[-5:])
        return crash_row(task, f"worker exited with {proc.returncode}: {tail or 'no output'}")

    def stop(self) -> None:
        self._stopping.set()
        with self._lock:
            for proc in self._procs:
                try:
                    proc.send_signal(signal.SIGTERM)
                except ProcessLookupError:
                    pass

    def run(self, tasks: Iterable[dict], logs_dir: str | None, on_row: OnRow) -> None:
        pool = ThreadPoolExecutor(max_workers=self.jobs, thread_name_prefix="sweep-match")
        try:
            futures = [pool.submit(self._drive, t, logs_dir) for t in tasks]
            for fut in as_completed(futures):
                row = fut.result()
                if row is not None:
                    on_row(row)
        except KeyboardInterrupt:
            self.stop()
            raise
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


def _ray_play(task: dict, logs_dir: str | None) -> dict | None:
    if logs_dir:
        os.makedirs(logs_dir, exist_ok=True)
    return play_safely(task, logs_dir)


class RayBackend:
    """Each match a Ray task declaring `cpus_per_match` CPUs, so Ray runs as many at once
    as the cluster's CPUs allow. `address`: a running cluster ("auto", "ray://HOST:10001",
    HOST:6379); None starts a local Ray with `num_cpus` (None: all cores). Every node
    needs the project installed (the same Python packages); PROJECT_ROOT is put on the
    workers' PYTHONPATH so a checkout at the same path is used."""

    def __init__(self, cpus_per_match: int, address: str | None = None,
                 num_cpus: int | None = None) -> None:
        self.cpus_per_match = cpus_per_match
        self.address = address
        self.num_cpus = num_cpus

    def run(self, tasks: Iterable[dict], logs_dir: str | None, on_row: OnRow) -> None:
        import ray

        started = False
        if not ray.is_initialized():
            kwargs = dict(include_dashboard=False, log_to_driver=False,
                          runtime_env={"env_vars": {"PYTHONPATH": PROJECT_ROOT}})
            if self.address:
                ray.init(address=self.address, **kwargs)
            else:
                ray.init(num_cpus=self.num_cpus, **kwargs)
            started = True
        remote = ray.remote(num_cpus=self.cpus_per_match, max_retries=0)(_ray_play)
        refs: dict = {}
        try:
            refs = {remote.remote(t, logs_dir): t for t in tasks}
            while refs:
                done, _ = ray.wait(list(refs), num_returns=1)
                for ref in done:
                    task = refs.pop(ref)
                    try:
                        row = ray.get(ref)
                    except Exception as exc:   # noqa: BLE001 - the worker died: a crash row
                        row = crash_row(task, f"ray task failed: {type(exc).__name__}: {exc}"[:2000])
                    if row is not None:
                        on_row(row)
        except KeyboardInterrupt:
            for ref in refs:
                ray.cancel(ref, force=True)
            raise
        finally:
            if started:
                ray.shutdown()
