"""The conductor: starts a match's processes, watches them and stops them all.

World first (it listens; it says "ready" on its stdout), then the GameController (when
gamecontroller/process.py exists), the robots and, when asked, the recorder and the
spectator. The world reports progress, deaths and the result as JSON lines on its stdout.
A robot the world declares dead is killed (if it still runs) and restarted when
`restart = true`. At the end, on Ctrl-C or on any fatal error every child is stopped;
each child is in its own process group (killed as a group) and has PR_SET_PDEATHSIG, so
none survives the conductor even when the conductor itself is killed.
"""
from __future__ import annotations

import importlib.util
import json
import os
import queue
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from typing import IO

import msgspec

from match.config import MatchConfig, to_json
from match.process_guard import preexec_for
from match.zenoh_session import free_port, port_free

STOP_GRACE = 5.0   # s a child gets between SIGTERM and SIGKILL
# The recorder's close writes the log's summary section, the summary attachment and
# <log>.summary.json: on a loaded machine a long match's close took more than STOP_GRACE,
# and the SIGKILL left a log without its footer and no summary file beside it.
RECORDER_STOP_GRACE = 120.0
STAGE_TIMES_GRACE = 2.0   # s a dead-declared robot gets to print its stage table (--stage-times)
# Robots run at a lower CPU priority than the world: in lockstep the world's tick is the
# critical path, and with more robot processes than cores the scheduler would otherwise
# give the world only its 1/N share while the robots compute. SCHED_BATCH as well: each
# sensor frame the world puts wakes a robot, and a woken normal task preempts the world
# (measured: a put took 55 us of wall for 11 us of CPU; docs/performance.md).
ROBOT_NICE = 19
SPECTATOR_PORT = 8080
RESULT_WAIT = 20.0  # s the world gets to finish its tick and report after an interrupt


class PortInUse(ValueError):
    pass


class MatchFailed(RuntimeError):
    pass


def module_exists(name: str) -> bool:
    try:
        return importlib.util.find_spec(name) is not None
    except ModuleNotFoundError:
        return False


@dataclass
class Child:
    name: str
    argv: list[str]
    log_path: str
    proc: subprocess.Popen | None = None
    restarts: int = 0
    stdout: bool = False   # read its stdout as JSON lines (the world)
    nice: int = 0
    batch: bool = False    # SCHED_BATCH: its wake-ups do not preempt a running process
    grace: float = STOP_GRACE  # s between SIGTERM and SIGKILL when the match stops


@dataclass
class MatchResult:
    result: dict = field(default_factory=dict)
    restarts: int = 0
    interrupted: bool = False
    event_log: str = ""
    error: str = ""


def choose_port(conf: MatchConfig) -> MatchConfig:
    """The config with a port that is free now: a busy port given explicitly is an error,
    a busy default port is replaced by a free one."""
    if port_free(conf.port):
        return conf
    if conf.port_given:
        raise PortInUse(f"port: {conf.port} is in use on 127.0.0.1; allowed: a free port "
                        "(or leave --port out and a free one is chosen)")
    return msgspec.structs.replace(conf, port=free_port())


class Conductor:
    def __init__(self, conf: MatchConfig, out: IO[str] = sys.stdout, gc: bool | None = None,
                 workdir: str | None = None, python: str = sys.executable,
                 world_args: tuple[str, ...] = ()):
        """`world_args`: extra arguments of the world process (a scenario's
        `--scenario PLAN.json`, match/scenario/)."""
        self.conf = choose_port(conf)
        self.world_args = tuple(world_args)
        self.out = out
        self.gc = module_exists("gamecontroller.process") if gc is None else gc
        self.python = python
        self._own_workdir = workdir is None
        self.workdir = workdir or tempfile.mkdtemp(prefix=f"spl-{self.conf.match_id}-")
        self.children: dict[str, Child] = {}
        self._lines: queue.SimpleQueue = queue.SimpleQueue()
        self._tty = hasattr(out, "isatty") and out.isatty()
        self.event_log = self.conf.event_log or os.path.join(self.workdir, "events.jsonl")

    # ------------------------------------------------------------------ processes
    def _spawn(self, child: Child) -> None:
        log = open(child.log_path, "ab")
        child.proc = subprocess.Popen(
            child.argv, stdout=subprocess.PIPE if child.stdout else log, stderr=log,
            stdin=subprocess.DEVNULL, process_group=0,
            preexec_fn=preexec_for(os.getpid(), nice=child.nice, batch=child.batch),
            env={**os.environ, "PYTHONUNBUFFERED": "1"}, cwd=os.getcwd())
        log.close()
        if child.stdout:
            threading.Thread(target=self._read_lines, args=(child.proc,), daemon=True).start()

    def _read_lines(self, proc: subprocess.Popen) -> None:
        for raw in proc.stdout:
            try:
                self._lines.put(json.loads(raw))
            except ValueError:
                self._lines.put({"text": raw.decode(errors="replace").rstrip()})
        self._lines.put({"eof": True})

    def _add(self, name: str, argv: list[str], stdout: bool = False, nice: int = 0,
             batch: bool = False) -> Child:
        child = Child(name, argv, os.path.join(self.workdir, f"{name}.log"), stdout=stdout, nice=nice,
                      batch=batch)
        self.children[name] = child
        self._spawn(child)
        return child

    def robot_argv(self, team: int, number: int) -> list[str]:
        c = self.conf
        game_time = 2 * c.half_length
        budget = c.team_budget()
        return [self.python, "-m", "match.robot_process", "--match-id", c.match_id,
                "--team", str(team), "--number", str(number), "--connect", c.connect_endpoint,
                "--seed", str(c.seed), "--team-number", str(c.team(team).team_number),
                "--players", str(c.players), "--preset", c.preset,
                "--team-message-interval", str(c.team_message_interval),
                "--budget", str(-1 if budget is None else budget), "--game-time", str(game_time),
                "--stack", c.stack, *(["--stage-times"] if c.stage_times else []),
                *self.behaviour_argv(team, number)]

    def behaviour_argv(self, team: int, number: int) -> list[str]:
        """The robot's behaviour and its team's parameters; a fixed line-up's (a scenario's)
        robot has its own behaviour, role, script arguments (JSON) and the pose it believes
        it starts at (team frame)."""
        c = self.conf
        team_conf = c.team(team)
        spot = next((s for s in c.lineup if (s.team, s.number) == (team, number)), None)
        name = spot.behaviour if spot is not None and spot.behaviour else team_conf.behaviour
        args = ["--behaviour", name, "--behaviour-params", json.dumps(team_conf.behaviour_params),
                "--teammate-timeout", str(c.teammate_timeout)]
        if spot is None:
            return args
        args += [*(["--role", spot.role] if spot.role else []),
                 *(["--script", spot.script] if spot.script else [])]
        if spot.belief_team is not None:
            # one token: a leading minus must not read as an option
            args.append("--start-pose=" + ",".join(repr(float(v)) for v in spot.belief_team))
        return args

    def robots(self) -> list[tuple[int, int]]:
        """(team, number) of every robot of the match: the line-up's, or 1..players a team."""
        if self.conf.lineup:
            return sorted((s.team, s.number) for s in self.conf.lineup)
        return [(team, n) for team in (0, 1) for n in range(1, self.conf.players + 1)]

    @staticmethod
    def _stop(child: Child, sig: int = signal.SIGTERM) -> None:
        proc = child.proc
        if proc is None or proc.poll() is not None:
            return
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            pass

    def _stop_all(self) -> None:
        """SIGTERM to every child, then each gets its own grace (all waited at once, so a
        slow one does not eat another's) before SIGKILL."""
        for child in self.children.values():
            self._stop(child)
        start = time.monotonic()
        waiting = [c for c in self.children.values() if c.proc is not None]
        while waiting:
            now = time.monotonic()
            for child in list(waiting):
                if child.proc.poll() is not None:
                    waiting.remove(child)
                elif now >= start + child.grace:
                    self._stop(child, signal.SIGKILL)
                    child.proc.wait()
                    waiting.remove(child)
            if waiting:
                time.sleep(0.02)   # polling the children's exit, bounded by their graces
        for child in self.children.values():
            if child.proc is None:
                continue
            try:  # the group may hold grandchildren
                os.killpg(child.proc.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass

    # ------------------------------------------------------------------ the match
    def run(self) -> MatchResult:
        c = self.conf
        res = MatchResult(event_log=self.event_log)
        if c.record:   # the log's folder, before any process starts
            try:
                os.makedirs(os.path.dirname(os.path.abspath(c.record)), exist_ok=True)
            except OSError as exc:
                res.error = f"--record: {c.record!r}: cannot create its folder ({exc.strerror}); allowed: a writable path"
                self._say(res.error)
                return res
        config_path = os.path.join(self.workdir, "match.json")
        with open(config_path, "wb") as f:
            f.write(to_json(c))
        try:
            world = self._add("world", [self.python, "-m", "match.world.server", "--config", config_path,
                                        "--event-log", self.event_log, *(["--gc"] if self.gc else []),
                                        *self.world_args],
                              stdout=True)
            self._await_ready(world)
            if self.gc:
                self._add("gc", [self.python, "-m", "gamecontroller.process", "--match-id", c.match_id,
                                 "--connect", c.connect_endpoint, "--config", config_path,
                                 *(["--udp"] if c.gc_udp else [])],
                          batch=True)   # it answers within the tick; no need to preempt a robot
            for team, number in self.robots():
                if (team, number) in c.remote:
                    self._say_remote(team, number)
                else:
                    self._add(f"robot-t{team}p{number}", self.robot_argv(team, number),
                              nice=ROBOT_NICE, batch=True)
            self._start_optional(config_path)
            res.result = self._watch(world, res)
        except KeyboardInterrupt:
            res.interrupted = True
            self._say("\ninterrupted: stopping the match")
            if "world" in self.children:
                self._stop(self.children["world"])
            res.result = self._drain_result(timeout=RESULT_WAIT)
        except MatchFailed as exc:
            res.error = str(exc)
        finally:
            self._stop_all()
        if c.stage_times:
            self._write_stage_times()
        res.restarts = sum(ch.restarts for ch in self.children.values())
        if res.result and "ticks" in res.result:
            self._say(format_result(c, res.result, self.gc))
        elif res.error:
            self._say(f"match failed: {res.error}")
        return res

    def _write_stage_times(self) -> None:
        """The robots' stage tables (their logs live in the work dir, which goes) beside the
        match log: match/stage_times.py."""
        from match import stage_times
        logs = [ch.log_path for name, ch in sorted(self.children.items()) if name.startswith("robot-")]
        table = stage_times.collect(logs)
        path = stage_times.output_path(self.conf.record, self.conf.match_id)
        try:
            with open(path, "w") as f:
                json.dump(table, f, indent=1)
        except OSError as exc:
            self._say(f"stage times: cannot write {path!r} ({exc.strerror})")
            return
        self._say(f"{stage_times.headline(table)}; every robot's table: {path}")

    def request_stop(self) -> None:
        """End the match now (from another thread): the world finishes the tick, reports
        its result and exits; then everything else is stopped."""
        world = self.children.get("world")
        if world is not None:
            self._stop(world)

    def cleanup(self) -> None:
        if self._own_workdir:
            shutil.rmtree(self.workdir, ignore_errors=True)

    def _await_ready(self, world: Child) -> None:
        deadline = time.monotonic() + self.conf.startup_timeout
        while True:
            try:
                line = self._lines.get(timeout=max(0.05, deadline - time.monotonic()))
            except queue.Empty:
                raise MatchFailed(f"world: not ready within {self.conf.startup_timeout} s "
                                  f"(log: {world.log_path})") from None
            if "ready" in line:
                return
            if "error" in line:
                raise MatchFailed(f"world: {line['error']}")
            if "eof" in line:
                raise MatchFailed(f"world: exited at start-up ({_tail(world.log_path)})")

    def _start_optional(self, config_path: str) -> None:
        """The recorder (--record) and the live spectator (--view), when their modules exist."""
        c = self.conf
        if c.record:
            if not module_exists("match.recording.recorder"):
                raise MatchFailed("--record: the recorder (match/recording/recorder.py) is not installed")
            recorder = self._add("recorder", [self.python, "-m", "match.recording.recorder",
                                              "--match-id", c.match_id, "--connect", c.connect_endpoint,
                                              "--output", c.record, "--config", config_path])
            recorder.grace = RECORDER_STOP_GRACE
        if c.view:
            if not module_exists("match.spectator.server"):
                raise MatchFailed("--view: the spectator (match/spectator/server.py) is not installed")
            port = SPECTATOR_PORT if port_free(SPECTATOR_PORT) else free_port()
            self._add("spectator", [self.python, "-m", "match.spectator.server", "--match-id", c.match_id,
                                    "--connect", c.connect_endpoint, "--port", str(port),
                                    "--config", config_path])
            self._say(f"spectator: http://127.0.0.1:{port}/")

    def _watch(self, world: Child, res: MatchResult) -> dict:
        result: dict = {}
        started = False
        while True:
            try:
                line = self._lines.get(timeout=0.5)
            except queue.Empty:
                if world.proc.poll() is not None and self._lines.empty():
                    break
                if not started:
                    self._check_start_up()
                continue
            if "started" in line:
                started = True
            elif "progress" in line:
                self._progress(line["progress"])
            elif "dead" in line:
                self._robot_died(line["dead"])
            elif "result" in line:
                result = line["result"]
            elif "error" in line:
                raise MatchFailed(f"world: {line['error']}")
            elif "eof" in line:
                break
        world.proc.wait()
        if not result:
            raise MatchFailed(f"world: exited with {world.proc.returncode} without a result "
                              f"({_tail(world.log_path)})")
        if self._tty:
            self.out.write("\n")
        return result

    def _check_start_up(self) -> None:
        """Before the first tick a process that exits is a failed start: say which and why."""
        for name, child in self.children.items():
            if name != "world" and child.proc is not None and child.proc.poll() is not None:
                raise MatchFailed(f"{name}: exited with {child.proc.returncode} during start-up "
                                  f"({_tail(child.log_path)})")

    def _drain_result(self, timeout: float) -> dict:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                line = self._lines.get(timeout=0.1)
            except queue.Empty:
                continue
            except KeyboardInterrupt:
                break
            if "result" in line:
                return line["result"]
            if "eof" in line:
                break
        return {}

    def _say_remote(self, team: int, number: int) -> None:
        """A robot another host runs: the command that joins it to this match. The world
        waits for it (startup_timeout) like for the local ones; it is not restarted here."""
        argv = self.robot_argv(team, number)[3:]          # without python -m match.robot_process
        endpoint = self.conf.listen[0] if self.conf.listen else self.conf.connect_endpoint
        argv[argv.index("--connect") + 1] = endpoint
        self._say(f"robot-t{team}p{number}: remote; on its host run (0.0.0.0 replaced by this "
                  f"host's address):\n  spl-match robot {shlex.join(argv)}")

    def _robot_died(self, dead: dict) -> None:
        name = f"robot-t{dead['team']}p{dead['number']}"
        child = self.children.get(name)
        if child is None:
            return
        self._say(f"{name}: declared dead by the world" + ("; restarting" if self.conf.restart else ""))
        if self.conf.stage_times and child.proc is not None:
            # a robot too slow to answer usually still runs: SIGTERM lets it print its
            # stage table (match/stage_times.py) before the SIGKILL
            self._stop(child, signal.SIGTERM)
            try:
                child.proc.wait(timeout=STAGE_TIMES_GRACE)
            except subprocess.TimeoutExpired:
                pass
        self._stop(child, signal.SIGKILL)
        if child.proc is not None:
            child.proc.wait()
        if self.conf.restart:
            child.restarts += 1
            self._spawn(child)

    def _progress(self, p: dict) -> None:
        t, limit = p["sim_time"], p["limit"]
        score = p.get("score", [0, 0])
        if "half" in p:  # the GameController's clock
            fraction = p["game_fraction"]
            text = (f"{t:7.1f} s  half {p['half']}, {p['secs_remaining']:3d} s left  "
                    f"{p.get('state', '')}  {score[0]}:{score[1]}")
        else:
            fraction = min(1.0, t / limit) if limit > 0 else 0.0
            text = f"{t:7.1f} / {limit:.0f} s  {p.get('state', '')}  {score[0]}:{score[1]}"
        if self._tty:
            width = 30
            done = int(width * fraction)
            self.out.write(f"\r[{'#' * done}{'.' * (width - done)}] {text}   ")
            self.out.flush()
        else:
            self._last_print = getattr(self, "_last_print", -1e9)
            if time.monotonic() - self._last_print >= 5.0:
                self._last_print = time.monotonic()
                self._say(f"match time {text}")

    def _say(self, text: str) -> None:
        self.out.write(text + "\n")
        self.out.flush()


def format_result(conf: MatchConfig, r: dict, gc: bool) -> str:
    home, away = conf.home, conf.away
    score = r.get("score", [0, 0])
    lines = [f"result: home (team {home.team_number}, {home.color}) {score[0]} : {score[1]} "
             f"away (team {away.team_number}, {away.color})"
             + ("" if gc else "  [no GameController: no goals counted]"),
             f"  {r['sim_time']:.1f} s simulated in {r['wall_time']:.1f} s wall "
             f"(real-time factor {r['rtf']:.2f}), {r['ticks']} ticks, state {r.get('state', '')}",
             f"  robot deaths {r.get('deaths', 0)}, rejected frames {r.get('rejected_total', 0)}"]
    for t in r.get("wifi", {}).get("teams", []):
        lines.append(f"  team messages {'home' if t['team'] == 0 else 'away'}: sent {t['sent']}, "
                     f"counted {t['counted']} of budget {t['budget']}, over budget {t['over_budget']}, "
                     f"oversize {t['oversize']}")
    return "\n".join(lines)


def _tail(path: str, lines: int = 5) -> str:
    try:
        with open(path, "rb") as f:
            text = f.read().decode(errors="replace").strip().splitlines()
    except OSError:
        return "no log"
    return " | ".join(text[-lines:]) or "empty log"
