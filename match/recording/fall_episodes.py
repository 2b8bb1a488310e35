"""Falls in a recorded match as episodes, and how each ended (issue 18: in matches, at least
95 % of falls end standing within 20 s):

    python -m match.recording.fall_episodes LOG.mcap... [--json]

An episode starts when the world counts a robot fallen (match/world/truth.py is_fallen:
torso under 0.18 m or tilted over 50 deg) and ends at the start of the first 2 s it is not
fallen: a fall during a get-up, or a get-up that falls back, stays one episode (the way
docs/motion.md counts them). It ends one of four ways: `up` (standing; `up_within` when
within the referee's 20 s), `removed` (the 20 s fallen-robot rule, INACTIVE_PLAYER),
`penalized` (any other penalty took it off), or `open` (still down when the log ends).
An open episode shorter than 20 s cannot be judged and is left out of the share.
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
from dataclasses import asdict, dataclass

from gamecontroller.referee import RefereeParams
from match.recording.reader import LogReadError, read_log

UP_HOLD = 2.0            # s not fallen that end an episode (the get-ups bench uses it too)
FALLEN_LIMIT = RefereeParams().fallen_timeout   # s: the referee's fallen-robot rule
REMOVAL = "INACTIVE_PLAYER"


@dataclass(frozen=True)
class Episode:
    robot: str            # "team/number"
    start: float          # s, sim time
    end: float | None     # s: when it stood (or was taken off); None while open
    outcome: str          # up | removed | penalized | open

    @property
    def duration(self) -> float | None:
        return None if self.end is None else self.end - self.start


def episodes(states, penalties) -> list[Episode]:
    """`states`: (sim_time, {robot: fallen}) in time order; `penalties`: (sim_time, robot,
    penalty name) in time order, name "NONE" for an unpenalize. A penalized robot is out of
    play: its falls are not counted (one still down when it comes back starts an episode
    then). Pure: the recording's reading is `log_episodes`."""
    out: list[Episode] = []
    down: dict[str, float] = {}          # robot -> episode start
    up_since: dict[str, float] = {}      # robot -> first not-fallen time inside an episode
    penalized: set[str] = set()
    pens = list(penalties)
    k = 0
    last_t = 0.0
    for t, fallen in states:
        while k < len(pens) and pens[k][0] <= t:
            pt, robot, name = pens[k]
            k += 1
            if name == "NONE":
                penalized.discard(robot)
                continue
            penalized.add(robot)
            if robot in down:
                out.append(Episode(robot, down.pop(robot), pt, "removed" if name == REMOVAL else "penalized"))
                up_since.pop(robot, None)
        for robot, is_down in fallen.items():
            if robot in penalized:
                continue
            if is_down:
                if robot not in down:
                    down[robot] = t
                up_since.pop(robot, None)
            elif robot in down:
                since = up_since.setdefault(robot, t)
                if t - since >= UP_HOLD - 1e-9:
                    out.append(Episode(robot, down.pop(robot), since, "up"))
                    del up_since[robot]
        last_t = t
    for robot, start in down.items():
        since = up_since.get(robot)
        out.append(Episode(robot, start, since, "up") if since is not None and last_t - since >= UP_HOLD - 1e-9
                   else Episode(robot, start, None, "open"))
    out.sort(key=lambda e: (e.start, e.robot))
    return out


def figures(eps: list[Episode], log_end: float) -> dict:
    """Counts and the share of judged episodes that ended standing within 20 s."""
    judged = [e for e in eps if not (e.outcome == "open" and log_end - e.start < FALLEN_LIMIT)]
    up_within = [e for e in judged if e.outcome == "up" and e.duration <= FALLEN_LIMIT]
    times = sorted(e.duration for e in eps if e.outcome == "up")
    return {
        "episodes": len(eps), "judged": len(judged), "up_within_20s": len(up_within),
        "up_later": sum(1 for e in judged if e.outcome == "up" and e.duration > FALLEN_LIMIT),
        "removed": sum(1 for e in eps if e.outcome == "removed"),
        "penalized": sum(1 for e in eps if e.outcome == "penalized"),
        "open": sum(1 for e in eps if e.outcome == "open"),
        "share_up_within_20s": (len(up_within) / len(judged)) if judged else None,
        "up_time_median": statistics.median(times) if times else None,
        "up_time_p90": times[min(len(times) - 1, int(0.9 * len(times)))] if times else None,
    }


def log_episodes(path: str) -> tuple[list[Episode], float]:
    """The episodes of one recording and its last sim time."""
    log = read_log(path, lazy_topics=frozenset({"/world/state"}))
    states = []
    for w in log.topic("/world/state"):
        m = w.message
        states.append((m.sim_time, {f"{r.team}/{r.number}": bool(r.fallen) for r in m.robots}))
    pens = []
    for e in log.topic("/events"):
        m = e.message
        if m.kind in ("penalty", "unpenalize") and isinstance(m.data, dict) and "robot" in m.data:
            name = str(m.data.get("penalty", "")) if m.kind == "penalty" else "NONE"
            pens.append((m.sim_time, str(m.data["robot"]), name))
    pens.sort(key=lambda p: p[0])
    end = states[-1][0] if states else 0.0
    return episodes(states, pens), end


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.recording.fall_episodes",
                                 description="Fall episodes in recorded matches and how each ended "
                                             "(standing within 20 s, removed by the 20 s rule, ...).")
    ap.add_argument("logs", nargs="+", metavar="LOG.mcap")
    ap.add_argument("--json", action="store_true", help="one JSON object: per log and pooled")
    args = ap.parse_args(argv)
    per_log, pooled_eps, pooled = {}, [], []
    for path in args.logs:
        try:
            eps, end = log_episodes(path)
        except (OSError, LogReadError) as exc:
            print(f"fall_episodes: {path}: not a readable match log ({exc})", file=sys.stderr)
            return 2
        per_log[path] = figures(eps, end)
        pooled_eps.extend(eps)
        pooled.append((eps, end))
    judged = sum(f["judged"] for f in per_log.values())
    within = sum(f["up_within_20s"] for f in per_log.values())
    total = {k: sum(f[k] for f in per_log.values())
             for k in ("episodes", "judged", "up_within_20s", "up_later", "removed", "penalized", "open")}
    total["share_up_within_20s"] = within / judged if judged else None
    times = sorted(e.duration for e in pooled_eps if e.outcome == "up")
    total["up_time_median"] = statistics.median(times) if times else None
    if args.json:
        print(json.dumps({"logs": per_log, "total": total,
                          "episodes": {p: [asdict(e) for e in eps] for p, (eps, _) in zip(args.logs, pooled)}}))
        return 0
    for path, f in per_log.items():
        share = "-" if f["share_up_within_20s"] is None else f"{100 * f['share_up_within_20s']:.0f} %"
        print(f"{path}: {f['episodes']} episodes, {f['up_within_20s']} of {f['judged']} judged up within 20 s "
              f"({share}); removed {f['removed']}, other penalty {f['penalized']}, open {f['open']}")
    share = "-" if total["share_up_within_20s"] is None else f"{100 * total['share_up_within_20s']:.1f} %"
    print(f"total: {total['up_within_20s']} of {total['judged']} judged falls up within 20 s ({share}; "
          f"target 95 %); removed {total['removed']}, other penalty {total['penalized']}, open {total['open']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
