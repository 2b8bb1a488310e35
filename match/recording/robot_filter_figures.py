"""How well the robots' robot filters saw the robots near the ball, from a match log alone.

Each RobotDebug (10 Hz) carries the filter's tracks robot-relative (`robots_rel`); they are
placed on the field through the robot's true pose (the nearest world state), so the
figures judge the filter and not the localisation. Per observing robot:

- false share: samples with a track within NEAR_BALL of the true ball and no real robot
  (other than the observer) within MATCH_DIST of it;
- miss share: of the samples where a real robot stands within NEAR_BALL of the ball and
  within SEE_RANGE of the observer, those with no track within MATCH_DIST of it;
- duplicate samples: samples with two tracks within MATCH_DIST of one real robot (a split);
- false samples by the phantom's side: "unknown" (no team votes: false detections alone)
  or a team (the track had real detections with team colour: a real robot's track that
  moved onto false detections);
- track error: for each real robot near the ball and within SEE_RANGE, the nearest track
  within MATCH_DIST minus the robot's true foot point (between its soles), split into
  the observer's radial (+: the track farther than the robot) and lateral (+: to the
  observer's left) parts, and its distance to the ball against the true one (mean and
  median over the samples, m).

`python -m match.recording.robot_filter_figures LOG...` prints one JSON object.
"""
from __future__ import annotations

import bisect
import json
import math
import sys
from pathlib import Path

from field import frames
from match.recording.reader import read_log
from match.recording.schemas import DEBUG_TOPIC_PREFIX, TOPIC_WORLD_STATE

NEAR_BALL = 1.0    # m, a track or robot this close to the ball is "near the ball"
MATCH_DIST = 0.5   # m, a track this close to a real robot is that robot
SEE_RANGE = 3.0    # m, a real robot farther from the observer is not counted as missed


def figures(path: str | Path) -> dict:
    log = read_log(path, lazy_topics=frozenset({TOPIC_WORLD_STATE}))
    states = [m.message for m in log.topic(TOPIC_WORLD_STATE)]
    times = [s.sim_time for s in states]
    per_robot: dict[str, dict] = {}
    for m in log.messages:
        if not m.topic.startswith(DEBUG_TOPIC_PREFIX):
            continue
        d = m.message
        if not hasattr(d, "robots_rel") or not states:
            continue
        i = bisect.bisect_left(times, d.sim_time)
        i = min(range(max(0, i - 1), min(len(states), i + 1)), key=lambda j: abs(times[j] - d.sim_time))
        s = states[i]
        me = next((r for r in s.robots if r.team == d.team and r.number == d.number), None)
        if me is None or me.fallen or d.penalized:
            continue
        others = [r.pose_field[:2] for r in s.robots if (r.team, r.number) != (d.team, d.number) and r.alive]
        ball = s.ball_position[:2]
        tracks = [frames.point_rel_to_field((x, y), me.pose_field) for x, y, _side, _age in d.robots_rel]
        f = per_robot.setdefault(f"{d.team}/{d.number}", {
            "samples": 0, "false_samples": 0, "near_samples": 0, "miss_samples": 0,
            "duplicate_samples": 0, "false_by_side": {}, "false_tracks": [], "_err": []})
        if any(sum(math.dist(t, o) < MATCH_DIST for t in tracks) >= 2 for o in others):
            f["duplicate_samples"] += 1
        f["samples"] += 1
        false_here = [t for t in tracks if math.dist(t, ball) < NEAR_BALL
                      and all(math.dist(t, o) >= MATCH_DIST for o in others)]
        if false_here:
            f["false_samples"] += 1
            side = next(sd for t, (_x, _y, sd, _a) in zip(tracks, d.robots_rel) if t in false_here)
            f["false_by_side"][side] = f["false_by_side"].get(side, 0) + 1
            for t, (x, y, side, age) in zip(tracks, d.robots_rel):
                if t in false_here:
                    f["false_tracks"].append({
                        "t": round(d.sim_time, 2), "field": [round(t[0], 2), round(t[1], 2)],
                        "to_ball": round(math.dist(t, ball), 2), "range": round(math.hypot(x, y), 2),
                        "side": side, "age": round(age, 2)})
        for o in others:
            if math.dist(o, ball) < NEAR_BALL and math.dist(o, me.pose_field[:2]) < SEE_RANGE:
                f["near_samples"] += 1
                if all(math.dist(t, o) >= MATCH_DIST for t in tracks):
                    f["miss_samples"] += 1
                else:
                    f["_err"].append(_track_error(min(tracks, key=lambda t: math.dist(t, o)), o,
                                                  me.pose_field[:2], ball))
    for f in per_robot.values():
        f["false_share"] = round(f["false_samples"] / max(1, f["samples"]), 3)
        f["miss_share"] = round(f["miss_samples"] / max(1, f["near_samples"]), 3)
        f["track_error"] = _error_figures(f.pop("_err"))
    return per_robot


def _track_error(track, robot, observer, ball) -> tuple[float, float, float, float]:
    """(radial, lateral, |error|, track-to-ball minus robot-to-ball), m."""
    ex, ey = track[0] - robot[0], track[1] - robot[1]
    ux, uy = robot[0] - observer[0], robot[1] - observer[1]
    n = math.hypot(ux, uy) or 1.0
    ux, uy = ux / n, uy / n
    return (ex * ux + ey * uy, -ex * uy + ey * ux, math.hypot(ex, ey),
            math.dist(track, ball) - math.dist(robot, ball))


def _error_figures(errors: list[tuple[float, float, float, float]]) -> dict:
    if not errors:
        return {"samples": 0}
    out: dict = {"samples": len(errors)}
    for k, name in enumerate(("radial", "lateral", "abs", "to_ball")):
        values = sorted(e[k] for e in errors)
        out[f"{name}_mean_m"] = round(sum(values) / len(values), 3)
        out[f"{name}_median_m"] = round(values[len(values) // 2], 3)
    return out


def main(argv: list[str] | None = None) -> int:
    paths = (argv if argv is not None else sys.argv[1:])
    full = "--tracks" in paths
    paths = [p for p in paths if p != "--tracks"]
    out = {}
    for p in paths:
        fig = figures(p)
        if not full:
            for f in fig.values():
                f["false_tracks"] = f["false_tracks"][:5]
        out[str(p)] = fig
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
