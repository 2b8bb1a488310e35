"""Why a match has no goals: kicks, shots and where they ended, the striker's time per
skill step, where the ball was and how long it sat in a scrum, per match and team, from
the match log alone (world truth for the ball and the robots, the robots' debug stream for
what the behaviour decided). A benchmark-style tool: it prints JSON.

    python -m match.sweep.shot_analysis LOG.mcap [LOG.mcap ...] [--pretty]

Definitions (world frame; a team attacks +x in the first half when it is team 0):
- a touch: the ball's velocity changes between two world states (30 Hz) by more than
  TOUCH_DV beyond the carpet's rolling deceleration, with a robot's centre within
  TOUCH_RADIUS; the nearest robot touched it. Touches by one robot within MERGE_S are one.
  A change with no robot near is a frame touch (post, net) within FRAME_REACH of a goal
  line, and none elsewhere (the ball landing after a kick); a referee's ball placement
  is none.
- a kick (world): a touch that leaves the ball at KICK_SPEED or more; blocked at the ball
  when the next touch is an opponent's within BLOCK_AT_BALL of where it was kicked.
  a kick decision (behaviour): the robot's debug `skill` turning to "kick"; a kick motion:
  its active motion turning to a kick. A field player's kick (world) is `contested` when
  an opponent's centre was within CONTESTED of the ball at that robot's last kick decision
  up to DECISION_TO_KICK before it (`kicks_contested`: [kicks, blocked at the ball]; the
  request to the foot at the ball takes about 2.2 s).
- a shot: a touch by a team in its attacking half leaving the ball at SHOT_SPEED or more
  towards the opponent goal line, its straight path crossing that line within SHOT_AIM_Y of the goal centre.
  It ends at the next touch, the ball crossing a line, the ball stopping, or a goal:
  goal | goal_deflected (an opponent touched it, then it went in) | saved (the opponent
  goalie touched it) | blocked (another opponent) |
  teammate | wide (over the goal line outside the posts) | out (a touchline) |
  short (stopped before the goal line) | frame (no robot near: post or net).
  `on_target`: the straight path crosses the goal line between the posts; `reaches`: with
  the carpet's deceleration it would get there.
- the striker's time: its debug samples (10 Hz) in PLAYING with role striker, by
  sub-state, and for `strike` by the skill's step (approach, align, kick, dribble) and
  whether the shot target was a dodge (key dodge_* / dribble_*); of its approach, the share
  with its centre within APPROACH_NEAR of the ball and its mean ground speed there.
- ball thirds: of PLAYING time, the ball in the team's attacking third (|x| beyond
  length/6 on the side it attacks), middle, defending third.
- a scrum: PLAYING time with at least one robot of each team within SCRUM_RADIUS of the
  ball.
"""
from __future__ import annotations

import argparse
import bisect
import json
import math
import statistics
import sys
from dataclasses import dataclass, field
from pathlib import Path

from field import zones
from field.presets import preset as rule_preset
from field.units import ROLLING_DECELERATION as BALL_DECELERATION
from match.recording.event_view import view_event
from match.recording.reader import LogReadError, read_log
from match.recording.schemas import TOPIC_EVENTS, TOPIC_GC, TOPIC_WORLD_STATE, is_debug_topic

TOUCH_DV = 0.25          # m/s velocity change in one world state beyond rolling: a contact
TOUCH_RADIUS = 0.50      # m robot centre to ball: the robot touched it (a fallen robot reaches 0.5 m)
MERGE_S = 0.5            # s: one robot's touches this close are one
KICK_SPEED = 1.0         # m/s after the touch: a kick (the kick gives 1.85-2.0 m/s, a dribble < 0.6)
SHOT_SPEED = 0.5         # m/s: a shot, not a nudge
APPROACH_NEAR = 0.8      # m robot centre to ball: the striker's approach is near the ball
SHOT_AIM_Y = 1.5         # m from the goal centre where the path crosses the goal line
STOP_SPEED = 0.05        # m/s: the ball stopped
SCRUM_RADIUS = 0.5       # m
FRAME_REACH = 0.5        # m inside a goal line: a touch with no robot near can be the goal frame
BLOCK_AT_BALL = 0.5      # m from the kick: the next touch an opponent's there is a kick blocked at the ball
GOALIE = 1
CONTESTED = 0.5          # m ball to the nearest opponent's centre at the kick decision
DECISION_TO_KICK = 3.0   # s: the decision a kick (world) came from is at most this old


@dataclass
class _Frame:
    t: float
    ball: tuple[float, float]
    vel: tuple[float, float]
    robots: dict[tuple[int, int], tuple[float, float]]


@dataclass
class _Match:
    frames: list[_Frame] = field(default_factory=list)
    playing: list[tuple[float, float]] = field(default_factory=list)   # open play (PLAYING, any set play)
    half_time: float | None = None
    goals: list[tuple[float, int, bool]] = field(default_factory=list)
    placements: list[float] = field(default_factory=list)
    debug: dict[tuple[int, int], list] = field(default_factory=dict)


def _load(path: Path) -> tuple[_Match, object]:
    log = read_log(path, lazy_topics=frozenset({TOPIC_WORLD_STATE}))
    m = _Match()
    since = None
    first_half = True
    for msg in log.messages:
        if msg.topic == TOPIC_WORLD_STATE:
            w = msg.message
            m.frames.append(_Frame(w.sim_time, (w.ball_position[0], w.ball_position[1]),
                                   (w.ball_velocity[0], w.ball_velocity[1]),
                                   {(r.team, r.number): (r.pose_field[0], r.pose_field[1])
                                    for r in w.robots if r.alive}))
        elif msg.topic == TOPIC_GC:
            d = msg.message.decoded
            if d is None:
                continue
            t = msg.message.sim_time
            if first_half and d.get("first_half") is False and m.half_time is None:
                m.half_time = t
            first_half = d.get("first_half", first_half)
            if d.get("state") == "PLAYING" and since is None:
                since = t
            elif d.get("state") != "PLAYING" and since is not None:
                m.playing.append((since, t))
                since = None
        elif msg.topic == TOPIC_EVENTS:
            e = view_event(msg.message)
            if e.kind == "goal" and e.team is not None:
                m.goals.append((e.sim_time, e.team, "own goal" in e.reason))
            elif e.kind == "ball_placement":
                m.placements.append(e.sim_time)
        elif is_debug_topic(msg.topic):
            d = msg.message
            m.debug.setdefault((d.team, d.number), []).append(
                (d.sim_time, d.role, d.behaviour_state, d.sub_state, str(d.decision.get("skill", "")),
                 str(d.decision.get("shot", "")), d.active_motion, d.fallen, d.penalized))
    if since is not None and m.frames:
        m.playing.append((since, m.frames[-1].t))
    return m, log.info


def _attack_sign(team: int, t: float, half_time: float | None) -> int:
    sign = 1 if team == 0 else -1
    return -sign if half_time is not None and t >= half_time else sign


def _in(intervals, t: float) -> bool:
    return any(a <= t < b for a, b in intervals)


def _touches(m: _Match, dims=None) -> list[dict]:
    """Every touch (see the module docstring), merged per robot within MERGE_S. With `dims`
    (the field), a velocity change with no robot near is a touch only within FRAME_REACH of
    a goal line: elsewhere nothing but a robot can touch the ball, and the change is the
    ball landing after a kick lifted it (in the check matches on cc44be8 two blocked shots
    read as `frame` for it: a landing 0.2 s after the kick, the defender's block 0.6 s later)."""
    out: list[dict] = []
    placements = m.placements
    for prev, cur in zip(m.frames, m.frames[1:]):
        dt = cur.t - prev.t
        if dt <= 0 or dt > 0.2:
            continue
        if any(prev.t - 0.1 <= p <= cur.t + 0.1 for p in placements) or \
                math.dist(prev.ball, cur.ball) > 0.5:
            continue                      # the referee placed the ball
        sp = math.hypot(*prev.vel)
        k = max(0.0, sp - BALL_DECELERATION * dt) / sp if sp > 1e-9 else 0.0
        pred = (prev.vel[0] * k, prev.vel[1] * k)
        dv = math.hypot(cur.vel[0] - pred[0], cur.vel[1] - pred[1])
        if dv < TOUCH_DV:
            continue
        near = sorted((math.dist(xy, cur.ball), key) for key, xy in cur.robots.items())
        who = near[0][1] if near and near[0][0] <= TOUCH_RADIUS else None
        if who is None and dims is not None and abs(cur.ball[0]) < dims.half_length - FRAME_REACH:
            continue                      # the ball landing in the open, not a post or net
        speed = math.hypot(*cur.vel)
        last = out[-1] if out else None
        if last is not None and last["who"] == who and cur.t - last["t_end"] <= MERGE_S:
            last["t_end"] = cur.t
            if speed > last["speed"]:
                last.update(speed=speed, vel=cur.vel, ball=cur.ball, t_fast=cur.t)
            continue
        out.append(dict(t=cur.t, t_end=cur.t, t_fast=cur.t, who=who, speed=speed, vel=cur.vel,
                        ball=cur.ball))
    return out


def _shot_outcome(m: _Match, shot: dict, nxt: dict | None, nxt2: dict | None, team: int, sign: int,
                  dims) -> str:
    """Where a shot ended (module docstring)."""
    t0 = shot["t_fast"]
    t1 = nxt["t"] if nxt is not None else math.inf
    post_y = dims.goal_inner_width / 2.0
    for gt, gteam, _own in m.goals:
        if t0 <= gt <= min(t1, t0 + 15.0) + 0.5 and gteam == team:
            return "goal"
    i = bisect.bisect_left([f.t for f in m.frames], t0)
    for f in m.frames[i:]:
        if f.t >= t1:
            break
        x, y = f.ball
        if x * sign > dims.half_length:
            return "goal_line_inside" if abs(y) <= post_y else "wide"
        if abs(y) > dims.half_width or x * -sign > dims.half_length:
            return "out"
        if math.hypot(*f.vel) < STOP_SPEED:
            return "short"
    if nxt is None:
        return "short"
    who = nxt["who"]
    if who is None:
        return "frame"
    if who[0] == team:
        return "teammate"
    t2 = nxt2["t"] if nxt2 is not None else t1 + 15.0   # an opponent's touch, then the goal before another
    if any(t1 <= gt <= t2 + 0.5 and gteam == team for gt, gteam, _own in m.goals):
        return "goal_deflected"
    return "saved" if who[1] == GOALIE else "blocked"


def _nearest(m: _Match, t: float, ball, team: int) -> float:
    """The distance (m) from `ball` to the nearest robot of `team` in the world state at t."""
    i = min(bisect.bisect_left([f.t for f in m.frames], t), len(m.frames) - 1)
    d = [math.dist(xy, ball) for key, xy in m.frames[i].robots.items() if key[0] == team]
    return min(d) if d else math.inf


def _contested_at_decision(m: _Match, kick: dict, team: int) -> bool:
    """Whether an opponent's centre was within CONTESTED of the ball at the kicking robot's
    last kick decision at most DECISION_TO_KICK before the kick (module docstring)."""
    last = None
    for row in m.debug.get(kick["who"], ()):
        if row[0] > kick["t"]:
            break
        if row[4] == "kick" and kick["t"] - row[0] <= DECISION_TO_KICK:
            if last is None or row[0] - last[1] > 0.15:      # a new decision (debug at 10 Hz)
                last = (row[0], row[0])
            else:
                last = (last[0], row[0])
    if last is None:
        return False
    frames = m.frames
    i = min(bisect.bisect_left([f.t for f in frames], last[0]), len(frames) - 1)
    return _nearest(m, last[0], frames[i].ball, 1 - team) < CONTESTED


def _near_ball_walk(m: _Match, frame_t: list[float], key, t: float) -> float | None:
    """The ground distance (m) robot `key` covered in the 0.1 s from `t`, if it was within
    APPROACH_NEAR of the ball at `t` (world truth), else None."""
    i = bisect.bisect_left(frame_t, t)
    j = bisect.bisect_left(frame_t, t + 0.1)
    if j >= len(frame_t) or j <= i:
        return None
    a, b = m.frames[i], m.frames[j]
    if key not in a.robots or key not in b.robots or math.dist(a.robots[key], a.ball) >= APPROACH_NEAR:
        return None
    return math.dist(a.robots[key], b.robots[key]) * 0.1 / (b.t - a.t)


def _shares(samples: dict[str, float]) -> dict[str, float]:
    total = sum(samples.values())
    return {k: round(v / total, 3) for k, v in sorted(samples.items(), key=lambda kv: -kv[1])} if total else {}


def analyse(path: Path) -> dict:
    m, info = _load(path)
    dims = rule_preset(info.preset if info is not None else "current").field
    playing = m.playing
    touches = [t for t in _touches(m, dims) if _in(playing, t["t"])]
    post_y = dims.goal_inner_width / 2.0
    teams: dict[int, dict] = {}
    frame_t = [f.t for f in m.frames]
    for team in (0, 1):
        own = [t for t in touches if t["who"] is not None and t["who"][0] == team]
        shots = []
        for i, t in enumerate(touches):
            if t["who"] is None or t["who"][0] != team or t["speed"] < SHOT_SPEED:
                continue
            sign = _attack_sign(team, t["t"], m.half_time)
            cross = zones.ball_path_at_goal_line(dims, t["ball"], t["vel"], sign)
            if cross is None or abs(cross[0]) > SHOT_AIM_Y or t["ball"][0] * sign < 0.0:
                continue
            nxt = touches[i + 1] if i + 1 < len(touches) else None
            nxt2 = touches[i + 2] if i + 2 < len(touches) else None
            outcome = _shot_outcome(m, t, nxt, nxt2, team, sign, dims)
            shot = dict(t=round(t["t"], 2), robot=t["who"][1], x=round(t["ball"][0], 2),
                        y=round(t["ball"][1], 2), speed=round(t["speed"], 2),
                        y_at_line=round(cross[0], 2), on_target=abs(cross[0]) <= post_y,
                        reaches=t["speed"] ** 2 / (2 * BALL_DECELERATION) >= cross[1],
                        outcome=outcome, opponent_near=round(_nearest(m, t["t"], t["ball"], 1 - team), 2))
            if outcome in ("blocked", "saved", "teammate") and nxt is not None:
                shot.update(by=nxt["who"][1], after_m=round(math.dist(t["ball"], nxt["ball"]), 2),
                            after_s=round(nxt["t"] - t["t"], 2))
            shots.append(shot)
        # every kick of the team: the next touch an opponent's within BLOCK_AT_BALL m of it
        kicks_blocked = 0
        contested = [0, 0]
        for i, t in enumerate(touches):
            if t["who"] is None or t["who"][0] != team or t["speed"] < KICK_SPEED or i + 1 >= len(touches):
                continue
            nxt = touches[i + 1]
            blocked = (nxt["who"] is not None and nxt["who"][0] != team
                       and math.dist(t["ball"], nxt["ball"]) <= BLOCK_AT_BALL)
            kicks_blocked += blocked
            if t["who"][1] != GOALIE and _contested_at_decision(m, t, team):
                contested[0] += 1
                contested[1] += blocked
        outcomes: dict[str, int] = {}
        for s in shots:
            outcomes[s["outcome"]] = outcomes.get(s["outcome"], 0) + 1
        # the behaviour's kicks and the striker's time
        decisions = motions = 0
        striker_time: dict[str, float] = {}
        dodge = strike_total = 0.0
        near_s = near_m = 0.0          # the approach within APPROACH_NEAR of the ball: time, path
        for (tm, num), rows in m.debug.items():
            if tm != team:
                continue
            prev_skill = prev_motion = ""
            for t, role, state, sub, skill, shot_key, motion, fallen, penalized in rows:
                playing_now = state == "playing" and _in(playing, t)
                if playing_now and skill == "kick" and prev_skill != "kick":
                    decisions += 1
                if playing_now and motion.startswith("kick") and not prev_motion.startswith("kick"):
                    motions += 1
                prev_skill, prev_motion = skill, motion
                if not playing_now or role != "striker":
                    continue
                key = ("fallen" if fallen else "penalized" if penalized
                       else f"strike:{skill or '?'}" if sub == "strike" else sub)
                striker_time[key] = striker_time.get(key, 0.0) + 0.1
                if sub == "strike":
                    strike_total += 0.1
                    if shot_key.startswith(("dodge_", "dribble_")):
                        dodge += 0.1
                    if skill == "approach" and not fallen:
                        walked = _near_ball_walk(m, frame_t, (tm, num), t)
                        if walked is not None:
                            near_s += 0.1
                            near_m += walked
        teams[team] = dict(
            team=team,
            goals=sum(1 for _, g, _ in m.goals if g == team),
            # sim times (s) of the team's first kick and first goal, None: none (a scenario's
            # time to kick, docs/team.md "Going round the ball")
            first_kick_t=next((round(t["t"], 2) for t in own if t["speed"] >= KICK_SPEED), None),
            first_goal_t=next((round(gt, 2) for gt, g, _ in m.goals if g == team), None),
            own_goals_conceded=sum(1 for _, g, o in m.goals if g != team and o),
            touches=len(own), kicks_world=sum(1 for t in own if t["speed"] >= KICK_SPEED),
            kicks_blocked_at_ball=kicks_blocked, kicks_contested=contested,
            kick_decisions=decisions, kick_motions=motions,
            shots=len(shots), shots_on_target=sum(1 for s in shots if s["on_target"]),
            shots_reaching=sum(1 for s in shots if s["reaches"]),
            shot_outcomes=dict(sorted(outcomes.items())), shot_list=shots,
            striker_time_s=round(sum(striker_time.values()), 1), striker_time_share=_shares(striker_time),
            strike_dodge_share=round(dodge / strike_total, 3) if strike_total else 0.0,
            # of the striker's approach: the share within APPROACH_NEAR of the ball, and its
            # mean ground speed there (m/s)
            approach_near_share=round(near_s / (striker_time.get("strike:approach", 0.0) or 1.0), 3),
            approach_near_speed=round(near_m / near_s, 3) if near_s else None)
    # ball thirds and scrums over PLAYING time
    third = dims.length / 6.0
    thirds = {0: {"attacking": 0.0, "middle": 0.0, "defending": 0.0}, 1: {"attacking": 0.0, "middle": 0.0, "defending": 0.0}}
    scrum = 0.0
    scrum_runs: list[float] = []
    run = 0.0
    total = 0.0
    for prev, cur in zip(m.frames, m.frames[1:]):
        dt = cur.t - prev.t
        if dt <= 0 or dt > 0.2 or not _in(playing, prev.t):
            if run:
                scrum_runs.append(run)
                run = 0.0
            continue
        total += dt
        for team in (0, 1):
            x = prev.ball[0] * _attack_sign(team, prev.t, m.half_time)
            thirds[team]["attacking" if x > third else "defending" if x < -third else "middle"] += dt
        near = {key[0] for key, xy in prev.robots.items() if math.dist(xy, prev.ball) <= SCRUM_RADIUS}
        if near == {0, 1}:
            scrum += dt
            run += dt
        elif run:
            scrum_runs.append(run)
            run = 0.0
    if run:
        scrum_runs.append(run)
    for team in (0, 1):
        teams[team]["ball_zone_share"] = {k: round(v / total, 3) if total else 0.0 for k, v in thirds[team].items()}
    return dict(
        log=str(path), playing_s=round(total, 1), score=[teams[0]["goals"], teams[1]["goals"]],
        frame_touches=sum(1 for t in touches if t["who"] is None),
        scrum_s=round(scrum, 1), scrum_share=round(scrum / total, 3) if total else 0.0,
        scrum_episodes=len(scrum_runs),
        scrum_median_s=round(statistics.median(scrum_runs), 2) if scrum_runs else 0.0,
        scrum_longest_s=round(max(scrum_runs), 1) if scrum_runs else 0.0,
        teams=[teams[0], teams[1]])


def totals(matches: list[dict]) -> dict:
    """Sums over the matches and teams (every team's shots together)."""
    out: dict = dict(matches=len(matches), goals=0, touches=0, kicks_world=0, kicks_blocked_at_ball=0,
                     kicks_contested=[0, 0], kick_decisions=0,
                     kick_motions=0, shots=0, shots_on_target=0, shots_reaching=0, shot_outcomes={},
                     playing_s=0.0, scrum_s=0.0)
    striker: dict[str, float] = {}
    attacking = near_s = near_m = 0.0
    for mt in matches:
        out["playing_s"] += mt["playing_s"]
        out["scrum_s"] += mt["scrum_s"]
        for t in mt["teams"]:
            for k in ("goals", "touches", "kicks_world", "kicks_blocked_at_ball", "kick_decisions", "kick_motions", "shots",
                      "shots_on_target", "shots_reaching"):
                out[k] += t[k]
            out["kicks_contested"] = [a + b for a, b in zip(out["kicks_contested"], t.get("kicks_contested", (0, 0)))]
            for k, v in t["shot_outcomes"].items():
                out["shot_outcomes"][k] = out["shot_outcomes"].get(k, 0) + v
            for k, v in t["striker_time_share"].items():
                striker[k] = striker.get(k, 0.0) + v * t["striker_time_s"]
            attacking += t["ball_zone_share"]["attacking"] * mt["playing_s"]
            approach = t["striker_time_share"].get("strike:approach", 0.0) * t["striker_time_s"]
            near_s += t.get("approach_near_share", 0.0) * approach
            near_m += (t.get("approach_near_speed") or 0.0) * t.get("approach_near_share", 0.0) * approach
    out["striker_time_share"] = _shares(striker)
    approach = striker.get("strike:approach", 0.0)
    out["approach_near_share"] = round(near_s / approach, 3) if approach else 0.0
    out["approach_near_speed"] = round(near_m / near_s, 3) if near_s else None
    out["scrum_share"] = round(out["scrum_s"] / out["playing_s"], 3) if out["playing_s"] else 0.0
    out["ball_in_attacking_third_share"] = (round(attacking / (2 * out["playing_s"]), 3)
                                            if out["playing_s"] else 0.0)
    out["playing_s"] = round(out["playing_s"], 1)
    out["scrum_s"] = round(out["scrum_s"], 1)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.sweep.shot_analysis", description=__doc__.split("\n\n")[0])
    ap.add_argument("logs", nargs="+", help="match logs (.mcap)")
    ap.add_argument("--pretty", action="store_true", help="indented JSON")
    args = ap.parse_args(argv)
    matches = []
    for name in args.logs:
        try:
            matches.append(analyse(Path(name)))
        except LogReadError as exc:
            print(f"shot_analysis: {exc}", file=sys.stderr)
            return 2
    print(json.dumps(dict(matches=matches, totals=totals(matches)), indent=2 if args.pretty else None))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
