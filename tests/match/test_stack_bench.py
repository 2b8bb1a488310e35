"""`python -m match.bench stack`: in PLAYING the robots walk (the motion stage is the walk's),
and --cold evicts caches outside the timed stages."""
import json

from match.bench import stack
from gamecontroller.wire import GameState
from robots.runtime import RobotRuntime


def test_playing_robots_walk_and_cold_keeps_the_keys(capsys, monkeypatch):
    motions = set()
    step = RobotRuntime.step

    def spy(self, *args):
        out = step(self, *args)
        motions.add((self.board.game.state, self.board.active_motion))
        return out
    monkeypatch.setattr(RobotRuntime, "step", spy)
    assert stack.main(["--json", "--sizes", "1", "--ticks", "120", "--state", "playing", "--cold"]) == 0
    (row,) = [json.loads(line) for line in capsys.readouterr().out.splitlines() if line.startswith("{")]
    assert row["state"] == "playing" and row["cold"] is True
    assert (GameState.PLAYING, "walk") in motions
    assert row["robot_ms_per_tick"] > 0 and row["world_senses_ms_per_robot_tick"] > 0
    assert "motion" in row["stages"] and "localisation.update" in row["stages"]


def test_the_evictor_is_seeded():
    assert stack.CacheEvictor(3)() == stack.CacheEvictor(3)()
