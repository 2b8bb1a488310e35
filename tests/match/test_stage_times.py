"""The robots' stage-time tables reach the match's output: match/stage_times.py and the
conductor writing them beside the log (`spl-match run --stage-times`)."""
import io
import json

from match import config as match_config
from match import stage_times
from match.cli import build_parser
from match.commands.run import overrides
from match.conductor import Child, Conductor


def _line(robot, behaviour_ms, ticks=1000):
    return json.dumps({"robot": robot, "ticks": ticks, "step_cpu_ms_per_tick": 1.0,
                       "process_cpu_ms_per_tick": 2.0,
                       "stages": {"behaviour": {"ms_per_tick": behaviour_ms / 3, "ms_per_call": behaviour_ms,
                                                "calls": ticks // 3},
                                  "motion": {"ms_per_tick": 0.2, "ms_per_call": 0.2, "calls": ticks}}})


def test_a_robots_runs_are_found_and_summed():
    text = "\n".join(["zenoh: connected", '{"robot": "0/1", "ticks": 5}',   # no stages: not it
                      _line("0/1", 0.5, ticks=300), "Traceback? no", _line("0/1", 0.1, ticks=600),
                      _line("0/1", 0.0, ticks=0), "{not json"])
    rows = stage_times.robot_stage_lines(text)
    assert len(rows) == 3
    merged = stage_times.merge_runs(rows)
    # 100 calls at 0.5 ms and 200 at 0.1 ms; the run that never ticked adds nothing
    assert merged["ticks"] == 900 and merged["runs"] == 2
    assert merged["stages"]["behaviour"]["calls"] == 300
    assert abs(merged["stages"]["behaviour"]["ms_per_call"] - (50.0 + 20.0) / 300) < 1e-4
    assert stage_times.robot_stage_lines("no json here\n{\"a\": 1}") == []
    assert stage_times.merge_runs([json.loads(_line("0/1", 0.1, ticks=0))]) is None


def test_medians_over_robots_per_stage():
    rows = [json.loads(_line(f"0/{n}", ms)) for n, ms in ((1, 0.05), (2, 0.09), (3, 0.30))]
    med = stage_times.medians(rows)
    assert med["behaviour"]["ms_per_call_median"] == 0.09 and med["behaviour"]["robots"] == 3
    assert med["motion"]["ms_per_tick_median"] == 0.2


def test_output_path_beside_the_log_or_here(tmp_path, monkeypatch):
    assert stage_times.output_path(str(tmp_path / "m" / "match.mcap"), "x") == \
        str(tmp_path / "m" / "match.stage_times.json")
    monkeypatch.chdir(tmp_path)
    assert stage_times.output_path("", "m42") == str(tmp_path / "m42.stage_times.json")


def test_the_conductor_writes_every_robots_table_beside_the_log(tmp_path):
    record = tmp_path / "out" / "match.mcap"
    record.parent.mkdir()
    conf = match_config.resolve({"robots": {"stage_times": True}, "output": {"record": str(record)}})
    out = io.StringIO()
    conductor = Conductor(conf, out=out, workdir=str(tmp_path / "work"))
    (tmp_path / "work").mkdir()
    for name, text in (("robot-t0p1", _line("0/1", 0.06)), ("robot-t1p1", _line("1/1", 0.08)),
                       ("world", _line("9/9", 5.0))):            # only robots count
        log = tmp_path / "work" / f"{name}.log"
        log.write_text("start\n" + text + "\n")
        conductor.children[name] = Child(name, [], str(log))
    conductor._write_stage_times()
    table = json.loads((tmp_path / "out" / "match.stage_times.json").read_text())
    assert [r["robot"] for r in table["robots"]] == ["0/1", "1/1"]
    assert table["median"]["behaviour"]["ms_per_call_median"] == 0.07
    assert "behaviour 0.0700" in out.getvalue() and "match.stage_times.json" in out.getvalue()


def test_run_flag_turns_stage_times_on():
    args = build_parser().parse_args(["run", "--stage-times"])
    assert match_config.resolve({}, overrides(args)).stage_times is True
    args = build_parser().parse_args(["run"])
    assert match_config.resolve({}, overrides(args)).stage_times is False


def test_a_robot_declared_dead_gets_to_print_its_table_first(tmp_path):
    import os
    import sys
    conf = match_config.resolve({"robots": {"stage_times": True}, "match": {"restart": False},
                                 "output": {"record": str(tmp_path / "m.mcap")}})
    conductor = Conductor(conf, out=io.StringIO(), workdir=str(tmp_path))
    ready = tmp_path / "ready"
    os.mkfifo(ready)
    # a stand-in robot: on SIGTERM it prints its summary line and exits; it opens the FIFO
    # once its handler is set, which is what the test waits for (no timing)
    script = ("import signal, sys, time\n"
              "def bye(*_):\n"
              f"    print({_line('0/2', 0.05)!r}, flush=True); sys.exit(0)\n"
              "signal.signal(signal.SIGTERM, bye)\n"
              f"open({str(ready)!r}, 'w').close()\n"
              "while True: time.sleep(0.05)\n")
    log = tmp_path / "robot-t0p2.log"
    child = Child("robot-t0p2", [sys.executable, "-c", script], str(log))
    conductor.children[child.name] = child
    conductor._spawn(child)
    with open(ready) as f:                    # blocks until the stand-in has opened it
        f.read()
    conductor._robot_died({"team": 0, "number": 2})
    conductor._stop_all()
    table = stage_times.collect([str(log)])
    assert [r["robot"] for r in table["robots"]] == ["0/2"]
    assert table["median"]["behaviour"]["ms_per_call_median"] == 0.05


def test_call_histograms_merge_over_runs_and_pool_over_robots():
    from robots.stage_timer import bin_of

    def line(robot, hist):
        calls = sum(hist.values())
        return {"robot": robot, "ticks": 3 * calls,
                "stages": {"behaviour": {"ms_per_tick": 0.01, "ms_per_call": 0.2, "calls": calls,
                                         "hist": {str(k): n for k, n in hist.items()}}}}
    cheap, dear = bin_of(6e-5), bin_of(8e-4)
    merged = stage_times.merge_runs([line("0/2", {cheap: 60}), line("0/2", {dear: 40})])
    assert merged["stages"]["behaviour"]["hist"] == {cheap: 60, dear: 40}
    assert abs(merged["stages"]["behaviour"]["ms_per_call_p50"] - 0.06) < 0.006
    other = stage_times.merge_runs([line("0/3", {dear: 100})])
    med = stage_times.medians([merged, other])["behaviour"]
    assert abs(med["pooled_p50"] - 0.8) < 0.08          # 140 of 200 calls are dear
    assert abs(med["p50_median"] - (0.06 + 0.8) / 2) < 0.05
    assert "median call" in stage_times.headline({"robots": [merged, other],
                                                  "median": stage_times.medians([merged, other])})
