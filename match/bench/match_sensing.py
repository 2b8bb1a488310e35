"""`python -m match.bench match_sensing --json`: what the robots believe in a real match,
against the world's truth, from the match's own recording.

One match per size (the full process set: world, GameController, one process per robot,
zenoh, WiFi with the given packet loss), recorded to MCAP. Every robot's debug stream
(10 Hz: its pose belief, its ball and the team ball, in the field frame) is compared with
the world state nearest in time (30 Hz). Per size: localisation position and heading
error (median, 95th percentile), the share of samples whose belief is nearer the mirrored
pose than the true one by more than 1 m ("mirrored"), ball and team-ball position error
while the robot reports one (ball: seen within the last second). Samples of robots that
are fallen, falling or getting up (the torso's heading has no meaning then), limp, or off
the carpet (penalised robots wait beside the pitch) are left out.
"""
from __future__ import annotations

import argparse
import bisect
import io
import json
import math
import os
import tempfile

import numpy as np

from field.frames import wrap_angle
from field.presets import preset
from match import config as mc
from match.conductor import Conductor
from match.recording.reader import read_log
from match.recording.schemas import DEBUG_TOPIC_PREFIX, TOPIC_WORLD_STATE
from match.zenoh_session import free_port

# Motions during which a pose has no meaning: the torso's forward axis, the truth's heading,
# points at the sky or the carpet while a robot falls, lies or gets up.
ON_THE_GROUND = frozenset({"falling", "fallen", "getup_back", "getup_front", "limp"})
MIRROR_MARGIN = 1.0   # m: a belief this much nearer the mirrored pose than the true one
BALL_FRESH = 1.0      # s: the robot's own ball counts while seen this recently



def _stats(values: list[float]) -> dict:
    if not values:
        return {"n": 0}
    v = np.asarray(values)
    return {"n": int(v.size), "median": round(float(np.median(v)), 3),
            "p95": round(float(np.percentile(v, 95)), 3)}


def compare(log, half_x: float, half_y: float) -> dict:
    """Belief against truth for every debug sample of the recording."""
    states = [m.message for m in log.topic(TOPIC_WORLD_STATE)]
    times = [s.sim_time for s in states]
    pos, head, ball, team_ball = [], [], [], []
    mirrored = samples = 0
    for topic in sorted(t for t in log.topics() if t.startswith(DEBUG_TOPIC_PREFIX)):
        for entry in log.topic(topic):
            d = entry.message
            if d.pose_field_belief is None or not states:
                continue
            i = bisect.bisect_left(times, d.sim_time)
            state = min(states[max(0, i - 1):i + 1], key=lambda s: abs(s.sim_time - d.sim_time))
            truth = next((r for r in state.robots if (r.team, r.number) == (d.team, d.number)), None)
            if truth is None or truth.fallen or truth.limp or not truth.alive or d.active_motion in ON_THE_GROUND:
                continue
            x, y, th = truth.pose_field
            if abs(x) > half_x or abs(y) > half_y:
                continue   # beside the pitch: penalised, waiting to come back
            bx, by, bth = d.pose_field_belief
            err = math.hypot(bx - x, by - y)
            samples += 1
            pos.append(err)
            head.append(abs(wrap_angle(bth - th)))
            if math.hypot(bx + x, by + y) + MIRROR_MARGIN < err:
                mirrored += 1
            bx_true, by_true = state.ball_position[0], state.ball_position[1]
            if d.ball_field_belief is not None and d.ball_age_s is not None and d.ball_age_s <= BALL_FRESH:
                ball.append(math.hypot(d.ball_field_belief[0] - bx_true, d.ball_field_belief[1] - by_true))
            if d.team_ball_field is not None:
                team_ball.append(math.hypot(d.team_ball_field[0] - bx_true, d.team_ball_field[1] - by_true))
    return {"samples": samples, "position_m": _stats(pos), "heading_deg": _stats([math.degrees(h) for h in head]),
            "mirrored_fraction": round(mirrored / samples, 4) if samples else None,
            "ball_m": _stats(ball), "team_ball_m": _stats(team_ball)}


def run_size(players: int, seconds: float, seed: int, packet_loss: float) -> dict:
    with tempfile.TemporaryDirectory(prefix="spl-sensing-") as tmp:
        path = os.path.join(tmp, "match.mcap")
        conf = mc.resolve({"match": {"id": f"sensing{players}", "players": players, "seed": seed,
                                     "max_sim_time": seconds, "half_length": 600.0},
                           "wifi": {"packet_loss": packet_loss}, "output": {"record": path},
                           "network": {"port": free_port()}})
        conductor = Conductor(conf, out=io.StringIO(), gc=True)
        res = conductor.run()
        conductor.cleanup()
        if res.error:
            raise RuntimeError(f"{players}v{players}: {res.error}")
        f = preset(conf.preset).field
        row = compare(read_log(path), f.half_length, f.half_width)
    return {"players_per_team": players, "sim_seconds": seconds, "packet_loss": packet_loss, **row}


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m match.bench match_sensing", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--json", action="store_true", help="one JSON object per size")
    p.add_argument("--sizes", default="2,5", help="players per team, comma-separated")
    p.add_argument("--seconds", type=float, default=60.0, help="simulated seconds per match")
    p.add_argument("--packet-loss", type=float, default=0.0)
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args(argv)
    for players in (int(x) for x in args.sizes.split(",")):
        row = run_size(players, args.seconds, args.seed, args.packet_loss)
        print(json.dumps(row) if args.json else row, flush=True)
    return 0
