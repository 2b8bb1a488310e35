"""What a scenario run prints and writes: one line per scenario as it finishes, a summary
table, and a JSON report of every seed's verdicts."""
from __future__ import annotations

import json
from collections.abc import Sequence

from match.scenario.runner import ScenarioResult


def scenario_line(r: ScenarioResult) -> str:
    passed = sum(s.passed for s in r.seeds)
    head = (f"{'PASS' if r.ok else 'FAIL'} {passed}/{len(r.seeds)} seeds ({r.pass_rate:.0%}, needs "
            f"{r.pass_rate_required:.0%})  {r.wall_s:6.1f} s  {r.name}  [{r.path}]")
    lines = [head]
    for s in r.seeds:
        if s.error:
            lines.append(f"    seed {s.seed}: run failed: {s.error}")
        for f in s.failures:
            lines.append(f"    {f.line()}")
        if s.record:
            lines.append(f"    seed {s.seed}: recorded {s.record}")
    return "\n".join(lines)


def summary_table(results: Sequence[ScenarioResult], wall_s: float, jobs: int) -> str:
    width = max([len(r.name) for r in results] + [8])
    rows = [f"{'scenario':<{width}}  {'pass':>5}  {'needs':>5}  {'wall s':>7}  verdict"]
    for r in results:
        rows.append(f"{r.name:<{width}}  {r.pass_rate:5.0%}  {r.pass_rate_required:5.0%}  {r.wall_s:7.1f}  "
                    f"{'ok' if r.ok else 'MISSED'}")
    ok = sum(r.ok for r in results)
    seeds = [s for r in results for s in r.seeds]
    rows.append(f"{ok}/{len(results)} scenarios met their pass rate; {sum(s.passed for s in seeds)}/{len(seeds)} "
                f"runs passed; {wall_s:.1f} s wall with --jobs {jobs}")
    return "\n".join(rows)


def report_json(results: Sequence[ScenarioResult], wall_s: float, jobs: int) -> str:
    return json.dumps({
        "wall_s": round(wall_s, 3), "jobs": jobs,
        "scenarios_ok": sum(r.ok for r in results), "scenarios": len(results),
        "results": [{
            "path": r.path, "name": r.name, "pass_rate": r.pass_rate, "pass_rate_required": r.pass_rate_required,
            "ok": r.ok, "wall_s": round(r.wall_s, 3),
            "seeds": [{"seed": s.seed, "passed": s.passed, "wall_s": round(s.wall_s, 3),
                       "start_up_s": round(s.start_up_s, 3), "sim_time": s.sim_time, "error": s.error,
                       "record": s.record,
                       "failures": [{"expectation": f.expectation, "time": f.time, "value": f.value}
                                    for f in s.failures]} for s in r.seeds]}
            for r in results]}, indent=2)
