"""`python tests/behaviours/team/biased_ball_bench.py two|four LOSS BIAS SEEDS SECONDS`: the
kinematic team harness (behaviours/team/kinematic_sim.py, the team-of-four run of
match/bench/handoff.py: the ball sent to a random spot every 6-12 s) with each robot's
ball estimate off by its own error: BIAS m in a direction drawn per robot every 4-8 s
(seeded), so two robots' ball estimates differ as in the two-striker conflict of issue 14.
Scored by behaviours/team/metrics.py; prints one JSON line. A benchmark, not a test."""
import json
import math
import os
import random
import sys

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
if REPO not in sys.path:
    sys.path.insert(0, REPO)   # this checkout's code, also when run as a script

from behaviours.team.kinematic_sim import KinematicTeam  # noqa: E402
from match.bench.handoff import TEAM_POSES, team_play  # noqa: E402
from robots.representations import BallModel, Estimate, TeamBallModel  # noqa: E402

POSES = {"two": {2: (-1.0, 0.5, 0.0), 3: (-2.0, -1.5, 0.0)},
         "four": TEAM_POSES}


class BiasedBallTeam(KinematicTeam):
    """KinematicTeam whose robots each see the ball off by their own error."""

    def __init__(self, *args, bias: float = 0.8, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.bias_rng = random.Random(kwargs.get("seed", 1) * 31 + 7)
        self.bias = bias
        self.offsets: dict[int, tuple[float, float]] = {}
        self.redraw: dict[int, float] = {}

    def _estimate(self, r):
        n = r.number
        if self.now >= self.redraw.get(n, -1.0):
            a = self.bias_rng.uniform(-math.pi, math.pi)
            self.offsets[n] = (self.bias * math.cos(a), self.bias * math.sin(a))
            self.redraw[n] = self.now + self.bias_rng.uniform(4.0, 8.0)
        est = super()._estimate(r)
        if est.ball.team is None:
            return est
        bx, by = est.ball.team[0] + self.offsets[n][0], est.ball.team[1] + self.offsets[n][1]
        x, y, th = r.pose
        dx, dy = bx - x, by - y
        c, s = math.cos(th), math.sin(th)
        ball = BallModel(valid=True, seen=True, rel=(c * dx + s * dy, -s * dx + c * dy), team=(bx, by),
                         velocity_team=est.ball.velocity_team, age=0.0)
        return Estimate(fallen=est.fallen, pose=est.pose, ball=ball,
                        team_ball=TeamBallModel(team=(bx, by), balls_visible_to_team=2))


def run(poses, loss: float, seed: int, seconds: float, bias: float) -> dict:
    sim = BiasedBallTeam(poses, (0.0, 0.0), loss=loss, seed=seed, bias=bias)
    m = team_play(sim, seed, seconds)
    return {"two_strikers": m.multi_striker_share, "no_striker": m.no_striker_share, "handoffs": m.handoffs,
            "messages": sim.result.messages_sent}


def main() -> None:
    if len(sys.argv) != 6 or sys.argv[1] not in POSES:
        print(__doc__)
        sys.exit(2)
    which, loss, bias, seeds, seconds = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), \
        float(sys.argv[5])
    rows = [run(POSES[which], loss, s, seconds, bias) for s in range(1, seeds + 1)]
    mean = {k: round(sum(r[k] for r in rows) / len(rows), 4) for k in rows[0]}
    print(json.dumps({"repo": REPO, "players": which, "loss": loss, "bias_m": bias, "seeds": seeds,
                      "seconds": seconds, "mean": mean, "per_seed": rows}))


if __name__ == "__main__":
    main()
