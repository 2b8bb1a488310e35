"""`spl-match gc` on a real running match (conductor, world, GameController and robot
processes): every manual decision reaches `spl/<id>/events` with the operator's reason,
forwarded by the world like the automatic ones, and a manual goal counts in the result."""
from __future__ import annotations

import queue
import time

from match_harness import MatchThread, Observer, make_config

from match.cli import main

REASON = "e2e ref"


def test_manual_decisions_reach_the_events_of_a_running_match(tmp_path, capsys):
    # pace 1: the automatic operator leaves STANDBY after 1 s of game time; as fast as
    # possible (RTF 2.5 for 1v1) that can pass before the observer's subscription is live
    conf = make_config(tmp_path, "opev", match={"players": 1, "max_sim_time": 8.0, "seed": 3, "pace": 1.0})
    match = MatchThread(conf, gc=True).start()
    observer = None
    try:
        observer = Observer(conf)
        first = observer.wait_event("state", timeout=120.0)   # the GameController is on
        assert first.data["state"] == "standby"
        gc = ["gc", "--match-id", "opev", "--connect", conf.loopback_endpoint,
              "--reason", REASON, "--timeout", "10"]
        # pause first: the automatic operator then waits while the person clicks. It may
        # have left STANDBY already (1 s of game time at pace 1, while the command's own
        # session opens on a busy machine): the state buttons go on from where it stands
        assert main(gc + ["pause"]) == 0, capsys.readouterr()
        paused_in = capsys.readouterr().out.split("(state ")[-1].split(",")[0].lower()
        steps = ["standby", "ready", "set", "playing"]
        assert paused_in in steps[:-1], f"paused in {paused_in!r}: no state button left to press"
        for command in (["penalize", "away", "1", "--penalty", "manual"],
                        *(["state", st] for st in steps[steps.index(paused_in) + 1:]),
                        ["goal", "home"], ["resume"]):
            assert main(gc + command) == 0, (command, capsys.readouterr())
        seen: list = []
        deadline = time.monotonic() + 60.0
        while time.monotonic() < deadline and not any(e.kind == "match_end" for e in seen):
            try:
                seen.append(observer.events.get(timeout=1.0))
            except queue.Empty:   # the match is still running
                continue
    finally:
        result = match.join(timeout=180.0)
        if observer is not None:
            observer.close()
    manual = [(e.kind, e.data.get("reason")) for e in seen if REASON in str(e.data.get("reason"))]
    for action in ("pause", "penalize", "state", "goal", "resume"):
        assert ("action", f"{REASON}: {action}") in manual, manual
    assert ("penalty", f"{REASON}: penalize") in manual
    assert ("goal", f"{REASON}: goal") in manual
    goal = next(e for e in seen if e.kind == "goal")
    assert goal.data["team"] == 0
    assert result.result["score"] == [1, 0]
