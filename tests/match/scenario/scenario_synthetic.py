"""Synthetic recordings for expectation tests: world states, events and robot debug
streams written as a real MCAP log with match/recording/writer.py."""
from __future__ import annotations

from pathlib import Path

from field.presets import preset as rule_preset
from match.messages import Event, RobotState, WorldState
from match.recording.reader import read_log
from match.recording.schemas import BehaviourChange, MatchInfo, RobotDebug
from match.recording.writer import MatchLogWriter, WriterParams
from match.scenario.expectations import ExpectContext, build
from match.scenario.timeline import Timeline, timeline_of

RATE = 30.0   # Hz of world states, as the world publishes them


class Recording:
    """Build a log: `world(t, ball, robots)`, `event(...)`, `debug(...)`; `timeline()`."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.writer = MatchLogWriter(path, MatchInfo(match_id="synthetic", teams=[], robots=[]),
                                     params=WriterParams(write_summary_json=False))

    def world(self, t: float, ball=(0.0, 0.0), robots: dict | None = None) -> None:
        """`robots`: {(team, number): (x, y, theta) world frame, or (pose, fallen)}."""
        states = []
        for (team, number), value in (robots or {}).items():
            pose, fallen = (value, False) if len(value) == 3 else value
            states.append(RobotState(team=team, number=number, pose_field=tuple(pose), fallen=fallen,
                                     alive=True, limp=False))
        self.writer.world_state(WorldState(tick=round(t * 100), sim_time=t, qpos=[],
                                           ball_position=(ball[0], ball[1], 0.05), ball_velocity=(0.0, 0.0, 0.0),
                                           robots=states), round_qpos=False)

    def track(self, start: float, stop: float, ball, robots=None) -> None:
        """World states at 30 Hz over [start, stop] with `ball(t)` and `robots(t)`."""
        n = int(round((stop - start) * RATE))
        for i in range(n + 1):
            t = start + i / RATE
            self.world(t, ball(t), robots(t) if robots else None)

    def event(self, t: float, kind: str, robot_team=None, robot_number=None, **data) -> None:
        self.writer.event(Event(tick=round(t * 100), sim_time=t, kind=kind, team=robot_team, number=robot_number,
                                data=data))

    def debug(self, t: float, team: int, number: int, role: str = "", state: str = "", sub_state: str = "",
              head_action: str = "", changes: list | None = None) -> None:
        changes = [c if isinstance(c, BehaviourChange) else BehaviourChange(**c) for c in changes or []]
        self.writer.robot_debug(RobotDebug(sim_time=t, team=team, number=number, role=role, behaviour_state=state,
                                           sub_state=sub_state, head_action=head_action, changes=changes))

    def timeline(self, frame_team: int = 0) -> Timeline:
        self.writer.close()
        return timeline_of(read_log(self.path), rule_preset("current"), frame_team)


ROBOTS = frozenset({"home/1", "home/2", "home/3", "away/1", "away/2"})


def expectation(table: dict, duration: float = 10.0):
    return build(table, ExpectContext("test.toml", "expect[0]", ROBOTS, duration, rule_preset("current").field))
