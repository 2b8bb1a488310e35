"""Get-up attempts in recorded matches: how each ended and what touched the robot while it
ran (issue 18: find out from the recordings why get-ups fail in a match), and the failed
attempts' starting states for the get-ups bench (`python -m match.bench getups --starts`).

    python -m match.recording.getup_attempts LOG.mcap... [--json] [--starts OUT.json]

An attempt starts when a robot's debug stream (10 Hz) shows its active motion turning to
a get-up (`getup_*`) and ends at the next motion: `ok` (the stance, a stand or a walk),
`fell_back` (the engine gave it up or it ended lying: `fallen`), or `cut` (anything else,
e.g. the referee's removal). Touches: every third world state (10 Hz) during the attempt
is put into the recorded model (mj_forward) and its contacts read; a body of another robot
touching this one is a touch by a `teammate` or an `opponent`, `standing` or `fallen` as the
world counts it (match/world/truth.py); a goal's post or crossbar a `goal post`, its net a
`goal net` (goalies down by their posts: docs/motion.md, Get-ups in matches). The start:
the robot's root (position and orientation quaternion, 7 values) and 25 joint angles from
the last world state before it.
"""
from __future__ import annotations

import argparse
import bisect
import collections
import json
import math
import sys
from dataclasses import asdict, dataclass

import mujoco
import numpy as np

from match.recording.reader import LogReadError, read_log
from match.recording.schemas import TOPIC_WORLD_STATE, is_debug_topic
from robots.nao.joints import JOINT_NAMES

UP_MOTIONS = frozenset({"to_stance", "stand", "walk"})
TOUCH_EVERY = 3          # world states (30 Hz) per contact check
START_BEFORE = 0.1       # s before the debug sample that showed the get-up


@dataclass(frozen=True)
class Attempt:
    robot: str                 # "team/number"
    motion: str                # getup_front, getup_back, ...
    start: float               # s, sim time of the debug sample
    duration: float            # s to the next motion
    outcome: str               # ok | fell_back | cut
    penalized: bool = False    # off the field (the debug stream's flag at the start)
    nearest_m: float | None = None          # to another robot's centre at the start
    touched_by: tuple[str, ...] = ()        # "teammate standing", "opponent fallen", ...
    root: tuple[float, ...] = ()            # x, y, z, qw, qx, qy, qz at the start (world frame)
    joints: tuple[float, ...] = ()          # 25, official order


def attempts(rows) -> list[Attempt]:
    """`rows`: (sim_time, robot, active_motion, penalized) in time order. Pure."""
    running: dict[str, tuple[str, float, bool]] = {}
    out: list[Attempt] = []
    for t, robot, motion, penalized in rows:
        if robot in running:
            name, t0, pen = running[robot]
            if motion == name:
                continue
            outcome = "ok" if motion in UP_MOTIONS else ("fell_back" if motion == "fallen" else "cut")
            out.append(Attempt(robot, name, t0, round(t - t0, 3), outcome, pen))
            del running[robot]
        if motion.startswith("getup"):
            running[robot] = (motion, t, penalized)
    return out


def goal_part(geom_name: str) -> str | None:
    """The touch a goal geom of field/pitch.py stands for ("goal post": the posts and the
    crossbar, "goal net": the net's boxes), None for any other geom. Pure."""
    if not geom_name.startswith("goal_"):
        return None
    return "goal net" if "_net_" in geom_name else "goal post"


def _touches(m, d, prefix: str, states, team: int) -> tuple[str, ...]:
    seen = set()
    for w in states:
        d.qpos[:] = w.qpos
        mujoco.mj_forward(m, d)
        fallen = {f"t{r.team}p{r.number}/": r.fallen for r in w.robots}
        for k in range(d.ncon):
            c = d.contact[k]
            a = m.body(m.geom_bodyid[c.geom1]).name
            b = m.body(m.geom_bodyid[c.geom2]).name
            if a.startswith(prefix) == b.startswith(prefix):
                continue                   # neither is this robot, or itself
            other, geom = (b, c.geom2) if a.startswith(prefix) else (a, c.geom1)
            head = other.split("/", 1)[0] + "/"
            if head not in fallen:
                part = goal_part(m.geom(geom).name)   # the goal frame, or the carpet or ball
                if part is not None:
                    seen.add(part)
                continue
            side = "teammate" if int(head[1]) == team else "opponent"
            seen.add(f"{side} {'fallen' if fallen[head] else 'standing'}")
    return tuple(sorted(seen))


def log_attempts(path: str) -> list[Attempt]:
    """The get-up attempts of one recording, with touches and starting states."""
    log = read_log(path, lazy_topics=frozenset({TOPIC_WORLD_STATE}))
    model = log.model()
    if model is None:
        raise LogReadError(f"match log {path!r}: no world model attached")
    worlds = [msg.message for msg in log.messages if msg.topic == TOPIC_WORLD_STATE]
    times = [w.sim_time for w in worlds]
    rows = [(d.sim_time, f"{d.team}/{d.number}", d.active_motion, d.penalized)
            for d in (msg.message for msg in log.messages if is_debug_topic(msg.topic))]
    if not worlds:
        return attempts(rows)
    data = mujoco.MjData(model)
    out = []
    for a in attempts(rows):
        team, number = (int(v) for v in a.robot.split("/"))
        prefix = f"t{team}p{number}/"
        i = max(0, bisect.bisect_right(times, a.start - START_BEFORE) - 1)
        w = worlds[i]
        q = w.qpos
        root = model.jnt_qposadr[model.joint(prefix + "root").id]
        joints = tuple(float(q[model.jnt_qposadr[model.joint(prefix + n).id]]) for n in JOINT_NAMES)
        me = next(r for r in w.robots if (r.team, r.number) == (team, number))
        near = [math.dist(me.pose_field[:2], r.pose_field[:2]) for r in w.robots
                if (r.team, r.number) != (team, number) and r.alive]
        j = bisect.bisect_left(times, a.start + a.duration)
        touched = _touches(model, data, prefix, worlds[i:j:TOUCH_EVERY], team)
        out.append(Attempt(a.robot, a.motion, a.start, a.duration, a.outcome, a.penalized,
                           round(min(near), 3) if near else None, touched,
                           tuple(float(v) for v in q[root:root + 7]), joints))
    return out


def figures(atts: list[Attempt]) -> dict:
    """Attempts and failures (fell back) by what touched the robot."""
    ended = [a for a in atts if a.outcome in ("ok", "fell_back")]
    by = collections.defaultdict(lambda: [0, 0])
    for a in ended:
        key = ", ".join(a.touched_by) if a.touched_by else "nothing"
        if a.penalized:
            key += " (penalized, off the field)"
        by[key][0] += 1
        by[key][1] += a.outcome == "fell_back"
    failed = sum(a.outcome == "fell_back" for a in ended)
    return {"attempts": len(atts), "ended": len(ended), "fell_back": failed,
            "fell_back_share": failed / len(ended) if ended else None,
            "by_touch": {k: {"attempts": v[0], "fell_back": v[1]} for k, v in sorted(by.items())}}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.recording.getup_attempts",
                                 description="Get-up attempts in recorded matches: how each ended and what touched it.")
    ap.add_argument("logs", nargs="+", metavar="LOG.mcap")
    ap.add_argument("--json", action="store_true", help="one JSON object: pooled figures and every attempt")
    ap.add_argument("--starts", metavar="OUT.json",
                    help="write the failed attempts' starting states for `python -m match.bench getups --starts`")
    args = ap.parse_args(argv)
    pooled: list[Attempt] = []
    starts = []
    for path in args.logs:
        try:
            atts = log_attempts(path)
        except (OSError, LogReadError) as exc:
            print(f"getup_attempts: {path}: not a readable match log ({exc})", file=sys.stderr)
            return 2
        pooled.extend(atts)
        starts.extend({"log": path, **asdict(a)} for a in atts if a.outcome == "fell_back" and a.joints)
        if not args.json:
            f = figures(atts)
            print(f"{path}: {f['ended']} get-ups ended, {f['fell_back']} fell back")
    total = figures(pooled)
    if args.starts:
        with open(args.starts, "w") as f:
            json.dump({"starts": starts}, f)
    if args.json:
        print(json.dumps({"total": total, "attempts": [asdict(a) for a in pooled]}))
    else:
        print(f"total: {total['ended']} get-ups ended, {total['fell_back']} fell back "
              f"({100 * (total['fell_back_share'] or 0):.0f} %)")
        for k, v in total["by_touch"].items():
            print(f"  touched by {k}: {v['fell_back']} of {v['attempts']} fell back")
    return 0


if __name__ == "__main__":
    sys.exit(main())
