"""Running scenarios: each seed one real match through the conductor (world with the
test director, GameController, one process per robot, recorder), then every expectation
judged from the run's MCAP log.

`run_seed(scenario, seed) -> SeedResult`; `run_all(scenarios, seeds, jobs) -> [ScenarioResult]`
(seeds of all scenarios spread over `jobs` concurrent matches)."""
from __future__ import annotations

import io
import itertools
import os
import shutil
import tempfile
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from field.presets import preset as rule_preset
from match.conductor import Conductor
from match.recording.reader import LogReadError, read_log
from match.scenario.plan import plan_to_json
from match.scenario.spec import Scenario
from match.scenario.timeline import timeline_of
from match.zenoh_session import free_port

_ids = itertools.count(1)
_ids_lock = threading.Lock()


@dataclass(frozen=True)
class Failure:
    expectation: str       # "expect[2] ball_outside(region=own_goal_area, by=15.0)"
    seed: int
    time: float | None     # s of simulated time, when known
    value: str

    def line(self) -> str:
        when = f"at {self.time:.2f} s" if self.time is not None else "overall"
        return f"{self.expectation}: seed {self.seed}, {when}: {self.value}"


@dataclass
class SeedResult:
    seed: int
    passed: bool
    wall_s: float
    failures: list[Failure] = field(default_factory=list)
    error: str = ""              # the run itself failed (no judgement possible)
    record: str = ""             # the MCAP, when kept
    sim_time: float = 0.0
    start_up_s: float = 0.0      # wall seconds from the first process to the first tick


@dataclass
class ScenarioResult:
    path: str
    name: str
    pass_rate_required: float
    seeds: list[SeedResult]

    @property
    def pass_rate(self) -> float:
        return sum(s.passed for s in self.seeds) / max(1, len(self.seeds))

    @property
    def ok(self) -> bool:
        return self.pass_rate + 1e-9 >= self.pass_rate_required

    @property
    def wall_s(self) -> float:
        return sum(s.wall_s for s in self.seeds)


class _Quiet(io.StringIO):
    """The conductor's output, kept (a failed run shows its tail), lines with the
    spectator's address echoed (--view)."""

    def __init__(self, echo: Callable[[str], None] | None) -> None:
        super().__init__()
        self.echo = echo

    def write(self, text: str) -> int:
        if self.echo is not None and "spectator:" in text:
            self.echo(text.strip())
        return super().write(text)


def run_seed(scenario: Scenario, seed: int, record_dir: str | None = None, view: bool = False,
             echo: Callable[[str], None] | None = None) -> SeedResult:
    with _ids_lock:
        run_id = f"sc{os.getpid()}_{next(_ids)}"
    workdir = tempfile.mkdtemp(prefix=f"spl-{run_id}-")
    if record_dir:
        Path(record_dir).mkdir(parents=True, exist_ok=True)
        record = str(Path(record_dir) / f"{scenario.slug}-seed{seed}.mcap")
    else:
        record = os.path.join(workdir, "run.mcap")
    plan_path = os.path.join(workdir, "plan.json")
    with open(plan_path, "wb") as f:
        f.write(plan_to_json(scenario.plan))
    conf = scenario.match_config(seed, run_id, record=record, view=view, port=free_port())
    started = time.monotonic()
    out = _Quiet(echo)
    conductor = Conductor(conf, out=out, workdir=os.path.join(workdir, "logs"),
                          world_args=("--scenario", plan_path))
    os.makedirs(conductor.workdir, exist_ok=True)
    result = conductor.run()
    wall = time.monotonic() - started
    res = SeedResult(seed=seed, passed=False, wall_s=wall, record=record if record_dir else "",
                     sim_time=float(result.result.get("sim_time", 0.0)))
    timing = result.result.get("wall_time")
    if timing is not None:
        res.start_up_s = max(0.0, wall - float(timing))
    if result.error or result.interrupted or not result.result:
        res.error = result.error or ("interrupted" if result.interrupted else "no result") + \
            f" (logs: {conductor.workdir})"
        return res
    try:
        log = read_log(record)
    except LogReadError as exc:
        res.error = f"recording: {exc}"
        return res
    tl = timeline_of(log, rule_preset(scenario.preset), scenario.frame_team)
    for i, expectation in enumerate(scenario.expectations):
        verdict = expectation.judge(tl)
        if not verdict.ok:
            res.failures.append(Failure(f"expect[{i}] {expectation.describe()}", seed, verdict.time, verdict.value))
    res.passed = not res.failures
    shutil.rmtree(workdir, ignore_errors=True)
    return res


def run_all(scenarios: Sequence[Scenario], seeds: Sequence[int] | None = None, jobs: int = 1,
            record_dir: str | None = None, view: bool = False,
            on_done: Callable[[ScenarioResult], None] | None = None,
            echo: Callable[[str], None] | None = None) -> list[ScenarioResult]:
    """Every scenario over its seeds (or `seeds` for all), `jobs` matches at a time;
    `on_done` is called as each scenario's last seed finishes (in completion order)."""
    tasks = [(i, s, seed) for i, s in enumerate(scenarios) for seed in (seeds or s.seeds)]
    results = [ScenarioResult(s.path, s.name, s.pass_rate, []) for s in scenarios]
    left = {i: len(seeds or s.seeds) for i, s in enumerate(scenarios)}
    lock = threading.Lock()

    def one(task) -> None:
        i, scenario, seed = task
        r = run_seed(scenario, seed, record_dir, view, echo)
        with lock:
            results[i].seeds.append(r)
            left[i] -= 1
            done = left[i] == 0
        if done:
            results[i].seeds.sort(key=lambda s: s.seed)
            if on_done is not None:
                on_done(results[i])

    if jobs <= 1:
        for task in tasks:
            one(task)
    else:
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            for f in [pool.submit(one, t) for t in tasks]:
                f.result()
    return results
