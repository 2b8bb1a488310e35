"""Get-ups from the starting conditions that failed in matches, printed as JSON
(docs/motion.md, Get-ups in matches).

python -m match.bench getups --json [--trials N] [--cases a,b] [--other-way]

Single robot on a plane (robots/motion/sim_harness.py, the world's 2.5 ms physics step), the
MotionEngine through the robot's own body-state estimate. Each trial starts lying (placed on
the front or back with a random heading, limp for 1 s) and counts as a
success when the robot stands in the walk's stance within the referee's 20 s fallen-robot
rule (gamecontroller/referee.py fallen_timeout) and is still standing 1 s later. Cases:

- `still`: the head held by the get-up (the motion bench's own case);
- `head_scan_runtime`: a behaviour's head request during the whole episode (the localise
  scan the recordings show: pitch 12 deg, yaw +-70 deg over 2.7 s), applied as the robot
  runtime applies it, only while the motion leaves the head free (MotionOutput.head_free);
- `head_scan_always`: the same request applied on every tick, as the runtime did before the
  get-ups owned the head (the matches' failure);
- `robot_beside`, `robot_at_feet`: a lying robot (a 0.45 x 0.30 x 0.12 m box fixed to the
  ground) beside the robot's left side or beyond its feet, `gap` m from it (robots lying on
  each other after a collision: 30 of the 47 removed robots of six matches had another
  within 0.3 m);
- `nao_lying_left`, `nao_lying_right`, `nao_lying_feet`: a second Nao, limp, lying against
  the robot: on the same side and parallel to it beside its left or right arm (torsos
  0.33 m apart, the arms touch), or across beyond its feet on its back (torso 0.45 m from
  the robot's torso);
- `post_beside`, `post_at_head`, `post_at_feet`, `net_beside`: a goal post (field/pitch.py's
  capsule and contact) beside the robot's torso, beyond its head or beyond its feet, or a
  goal's side net along its side, `GAP` m from it (goalies down by their posts in matches);
- `nao_standing_left`, `nao_standing_right`, `nao_standing_feet`: a second Nao standing in
  the walk's stance with its motors holding it (no balance), facing the robot, its torso
  0.27 m beside the robot's torso axis (its toes at the robot's arm) or 0.45 m beyond the
  robot's torso at its feet.

`--other-way`: a get-up that has fallen back takes another way at the next attempt
(`MotionEngine(getup_other_way=True)`, robots/motion/engine.py); by default the same get-up
runs again, as in a match.

Each trial gives two times from the start: `t_up`, standing in the walk's stance (the bench's
success); and `t_world_up`, the start of the first 2 s the world no longer counts the robot
fallen (match/world/truth.py is_fallen: torso 0.18 m up and within 50 deg): the referee's
20 s rule and the match figures' episodes (docs/motion.md, Get-ups in matches) use it.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time

import mujoco
import numpy as np

from robots.interface import CONTROL_DT
from robots.motion.engine import MotionEngine
from robots.motion.request import MotionRequest
from robots.motion.sim_harness import EngineRunner, SimHarness
from match.bench.output import print_result
from match.recording.fall_episodes import FALLEN_LIMIT, UP_HOLD
from match.world.truth import is_fallen
from field.pitch import PitchParams
from field.presets import CURRENT
from robots.nao import kinematics as kin
from robots.nao.joints import JOINT_NAMES
from robots.nao.model import nao_spec
from match.bench.cli_args import at_least_one, comma_choices

DT = CONTROL_DT
WORLD_TIMESTEP = 0.0025        # s, the world's physics step (docs/architecture.md, Time)
FALLEN_TIMEOUT = FALLEN_LIMIT  # s, the referee's fallen-robot rule
SCAN_PITCH = math.radians(12.0)    # the localise scan's head pitch and yaw (match recordings)
SCAN_YAW = math.radians(70.0)
SCAN_PERIOD = 2.7              # s
LYING_ROBOT = (0.45, 0.30, 0.12)   # m, a lying Nao's footprint and height
GAP = 0.05                     # m between the lying robot and the obstacle robot
NAO_CASES = tuple(f"nao_{pose}_{where}" for pose in ("lying", "standing") for where in ("left", "right", "feet"))
GOAL_CASES = ("post_beside", "post_at_head", "post_at_feet", "net_beside")
CASES = ("still", "head_scan_runtime", "head_scan_always", "robot_beside", "robot_at_feet") + NAO_CASES + GOAL_CASES
HALF_WIDTH = 0.15        # m from a lying robot's torso axis to its side (arms at the side)
TO_HEAD = 0.25           # m from a lying robot's torso centre to the top of its head
TO_FEET = 0.30           # m from it to the soles
LYING_BESIDE = 0.33      # m between the torsos of two robots lying side by side (arms touching)
STANDING_BESIDE = 0.27   # m from the lying robot's torso axis to a standing robot's torso
AT_FEET = 0.45           # m from the lying robot's torso to the other's, beyond its feet
WORLD_UP_HOLD = UP_HOLD  # s not fallen that end an episode (docs/motion.md, Get-ups in matches)


def _obstacle(case: str, side: str, yaw: float):
    """extra_bodies for SimHarness: what lies or stands next to the robot lying at the
    origin with heading `yaw` (at yaw 0 on the back its feet point to +x, on the front to
    -x; its body is about 0.15 m to each side of the x axis): the box of a lying robot, or a
    goal's post or side net (field/pitch.py's geometry and contact, `GAP` m from the robot)."""
    feet = 1.0 if side == "back" else -1.0
    length, width, height = LYING_ROBOT
    pr = CURRENT.field.post_diameter / 2
    post_z = CURRENT.field.goal_height + pr
    params = PitchParams()
    nt = params.net_thickness / 2
    if case == "robot_beside":
        pos, half, kind = (0.0, HALF_WIDTH + GAP + width / 2), (length / 2, width / 2, height / 2), "box"
    elif case == "robot_at_feet":
        pos, half, kind = (feet * (TO_FEET + GAP + width / 2), 0.0), (width / 2, length / 2, height / 2), "box"
    elif case == "post_beside":
        pos, kind = (0.0, HALF_WIDTH + GAP + pr), "post"
    elif case == "post_at_head":
        pos, kind = (-feet * (TO_HEAD + GAP + pr), 0.0), "post"
    elif case == "post_at_feet":
        pos, kind = (feet * (TO_FEET + GAP + pr), 0.0), "post"
    elif case == "net_beside":    # a goal's side net: 0.6 m deep along the robot's side
        pos, half, kind = (0.0, HALF_WIDTH + GAP + nt), (0.3, nt, post_z / 2), "net"
    else:
        return None

    c, s = math.cos(yaw), math.sin(yaw)
    pos = (c * pos[0] - s * pos[1], s * pos[0] + c * pos[1])

    def add(world: mujoco.MjSpec) -> None:
        quat = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
        if kind == "box":
            b = world.worldbody.add_body(name="lying_robot", pos=(pos[0], pos[1], half[2]), quat=quat)
            b.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=half)
        elif kind == "post":
            world.worldbody.add_geom(name="goal_post", type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                                     fromto=[pos[0], pos[1], 0.0, pos[0], pos[1], post_z], size=[pr, 0, 0],
                                     priority=3, solref=list(params.post_solref), condim=3)
        else:
            b = world.worldbody.add_body(name="goal_net", pos=(pos[0], pos[1], half[2]), quat=quat)
            b.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=half, priority=3, solref=list(params.net_solref),
                       condim=3, friction=[1.0, 0.005, 0.0001])
    return add


def _add_nao(world: mujoco.MjSpec) -> None:
    world.attach(nao_spec(), frame=world.worldbody.add_frame(pos=(0.0, 0.0, 0.0)), prefix="o/")


def _place_nao(h: SimHarness, case: str, side: str, yaw: float, stance: np.ndarray) -> None:
    """Puts the second Nao of a `nao_*` case where the case says (see the module doc),
    limp when lying, holding the stance when standing."""
    _, pose, where = case.split("_")
    feet = np.array([math.cos(yaw), math.sin(yaw)]) * (1.0 if side == "back" else -1.0)
    left = np.array([-math.sin(yaw), math.cos(yaw)])
    m, d = h.model, h.data
    act = np.array([m.actuator(f"o/{n}").id for n in JOINT_NAMES])
    qadr = np.array([m.jnt_qposadr[m.joint(f"o/{n}").id] for n in JOINT_NAMES])
    if pose == "lying":
        xy = {"left": LYING_BESIDE * left, "right": -LYING_BESIDE * left, "feet": AT_FEET * feet}[where]
        other_side = side if where != "feet" else "back"
        other_yaw = yaw if where != "feet" else yaw + math.pi / 2
        joints = np.zeros(len(JOINT_NAMES))
        z = 0.07
        pitch = math.pi / 2 if other_side == "front" else -math.pi / 2
        quat = np.zeros(4)
        mujoco.mju_mulQuat(quat, np.array([math.cos(other_yaw / 2), 0.0, 0.0, math.sin(other_yaw / 2)]),
                           np.array([math.cos(pitch / 2), 0.0, math.sin(pitch / 2), 0.0]))
        m.actuator_forcerange[act, :] = 0.0      # limp
    else:
        toward = {"left": -left, "right": left, "feet": -feet}[where]   # facing the lying robot
        xy = -STANDING_BESIDE * toward if where != "feet" else AT_FEET * feet
        joints = np.asarray(stance, float)
        z = kin.torso_height_above_soles(joints) + 0.002
        heading = math.atan2(toward[1], toward[0])
        quat = np.array([math.cos(heading / 2), 0.0, 0.0, math.sin(heading / 2)])
    d.qpos[qadr] = joints
    d.qpos[m.jnt_qposadr[m.joint("o/RHipYawPitch").id]] = joints[JOINT_NAMES.index("LHipYawPitch")]
    root = m.jnt_qposadr[m.joint("o/root").id]
    d.qpos[root:root + 3] = (xy[0], xy[1], z)
    d.qpos[root + 3:root + 7] = quat
    d.ctrl[act] = joints
    mujoco.mj_forward(m, d)


def trial(case: str, side: str, rng: np.random.Generator, other_way: bool = False) -> dict:
    stance = MotionEngine().stance()
    # the heading matters: the carpet's pyramidal friction cone is not round
    yaw = float(rng.uniform(-math.pi, math.pi))
    nao = case in NAO_CASES
    h = SimHarness(pose=stance, lying=side, yaw=yaw, timestep=WORLD_TIMESTEP,
                   extra_bodies=_add_nao if nao else _obstacle(case, side, yaw))
    if nao:
        _place_nao(h, case, side, yaw, stance)
    pose = stance + rng.normal(0.0, 0.05, len(stance))
    for _ in range(100):
        h.step_tick(pose, np.zeros(len(pose)))     # limp: settle as it fell
    return {**_episode(h, case, rng, other_way), "yaw": yaw}


def start_trial(start: dict, rng: np.random.Generator, other_way: bool = False) -> dict:
    """A recorded start (match/recording/getup_attempts.py --starts): the robot alone on the
    carpet at the origin, its recorded orientation and joints (0.01 rad of noise), limp
    for 0.1-0.4 s, then the engine as in a match."""
    stance = MotionEngine().stance()
    h = SimHarness(pose=stance, lying="front", timestep=WORLD_TIMESTEP)
    m, d = h.model, h.data
    q = np.asarray(start["joints"], float) + rng.normal(0.0, 0.01, len(JOINT_NAMES))
    d.qpos[h.qadr] = q
    d.qpos[h.rhyp_qadr] = q[JOINT_NAMES.index("LHipYawPitch")]
    root = start["root"]
    d.qpos[h.root_q:h.root_q + 3] = (0.0, 0.0, root[2] + 0.003)
    d.qpos[h.root_q + 3:h.root_q + 7] = root[3:7]
    d.qvel[:] = 0.0
    mujoco.mj_forward(m, d)
    for _ in range(int(rng.integers(10, 40))):
        h.step_tick(q, np.zeros(len(q)))
    return _episode(h, "still", rng, other_way)


def _episode(h: SimHarness, case: str, rng: np.random.Generator, other_way: bool) -> dict:
    """The engine asked to stand until up or the referee's 20 s have passed (+ the up-hold)."""
    r = EngineRunner(h, MotionEngine(getup_other_way=other_way))
    phase = float(rng.uniform(0.0, SCAN_PERIOD))
    getups, t_up, prev = 0, None, None
    t_world, up_since = None, None
    for i in range(int((FALLEN_TIMEOUT + WORLD_UP_HOLD + 1.0) / DT)):
        sf = h.sensor_frame()
        body = r.estimator.step(sf, DT)
        out = r.engine.step(MotionRequest("stand"), sf, body, DT)
        targets = list(out.joint_target)
        if case == "head_scan_always" or (case == "head_scan_runtime" and out.head_free):
            targets[0] = SCAN_YAW * math.sin(2.0 * math.pi * (i * DT + phase) / SCAN_PERIOD)
            targets[1] = SCAN_PITCH
        h.step_tick(targets, out.joint_stiffness)
        if out.active_motion.startswith("getup") and out.active_motion != prev:
            getups += 1
        prev = out.active_motion
        t = (i + 1) * DT
        if is_fallen(h.tilt(), float(h.torso_pos[2])):
            up_since = None
        elif up_since is None:
            up_since = t
        if t_world is None and up_since is not None and t - up_since >= WORLD_UP_HOLD - 1e-9:
            t_world = up_since
        if t_up is None and h.upright() and out.active_motion == "stand" and getups:
            t_up = t
        if t_up is not None and t_world is not None:
            break
    ok = t_up is not None and t_up <= FALLEN_TIMEOUT
    if ok:
        r.run(MotionRequest("stand"), 1.0)
        ok = h.upright()
    world_ok = t_world is not None and t_world <= FALLEN_TIMEOUT
    return {"ok": ok, "t_up": t_up, "world_ok": world_ok, "t_world_up": t_world, "getups": int(getups),
            "aborted": r.engine.getups_aborted}


def run_starts(path: str, trials: int, seed: int = 1, other_way: bool = False) -> dict:
    """The failed get-ups' recorded starts replayed alone on the carpet, `trials` each."""
    with open(path) as f:
        starts = json.load(f)["starts"]
    rng = np.random.default_rng(seed)
    rows = [[start_trial(s, rng, other_way) for _ in range(trials)] for s in starts]
    first = [int(sum(r["getups"] == 1 and r["ok"] for r in rs)) for rs in rows]
    out = {"starts_file": path, "starts": len(starts), "starts_trials": trials,
           "starts_success_20s": sum(r["ok"] for rs in rows for r in rs) / (len(starts) * trials),
           "starts_first_attempt_up": sum(first) / (len(starts) * trials),
           "starts_up_in_every_trial": sum(all(r["ok"] and r["getups"] == 1 for r in rs) for rs in rows),
           "starts_failing_every_first_attempt": sum(f == 0 for f in first)}
    by = {}
    for s, f in zip(starts, first):
        key = ", ".join(s.get("touched_by") or ()) or "nothing"
        if s.get("penalized"):
            key += " (penalized)"
        n, k = by.get(key, (0, 0))
        by[key] = (n + 1, k + (f == trials))
    out["starts_up_first_in_every_trial_by_match_touch"] = {k: f"{v[1]} of {v[0]}" for k, v in sorted(by.items())}
    return out


def run(cases: tuple[str, ...], trials: int, seed: int = 1, other_way: bool = False) -> dict:
    rng = np.random.default_rng(seed)
    out: dict = {"getup_trials": trials, "getup_other_way": other_way}
    for case in cases:
        for side in ("front", "back"):
            rows = [trial(case, side, rng, other_way) for _ in range(trials)]
            times = [r["t_up"] for r in rows if r["ok"]]
            key = f"getup_{case}_{side}"
            out[f"{key}_success_20s"] = sum(r["ok"] for r in rows) / trials
            out[f"{key}_world_up_20s"] = sum(r["world_ok"] for r in rows) / trials
            world = [r["t_world_up"] for r in rows if r["world_ok"]]
            out[f"{key}_world_up_time_s_mean"] = float(np.mean(world)) if world else None
            out[f"{key}_time_s_mean"] = float(np.mean(times)) if times else None
            out[f"{key}_time_s_sd"] = float(np.std(times)) if len(times) > 1 else None
            out[f"{key}_attempts_mean"] = float(np.mean([r["getups"] for r in rows]))
            out[f"{key}_aborted_mean"] = float(np.mean([r["aborted"] for r in rows]))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m match.bench getups", description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    ap.add_argument("--trials", type=int, default=5, help="trials per case and side (default 5)")
    ap.add_argument("--cases", default=",".join(CASES), help=f"comma-separated, of {', '.join(CASES)}")
    ap.add_argument("--starts", metavar="FILE",
                    help="replay recorded starts instead of the cases (python -m match.recording.getup_attempts --starts)")
    ap.add_argument("--other-way", action="store_true",
                    help="a failed get-up takes another way at the next attempt (MotionEngine getup_other_way)")
    args = ap.parse_args(argv)
    cases = comma_choices(ap, "--cases", args.cases, CASES)
    at_least_one(ap, "--trials", args.trials)
    t0 = time.time()
    res = (run_starts(args.starts, args.trials, other_way=args.other_way) if args.starts
           else run(cases, args.trials, other_way=args.other_way))
    res["bench_wall_s"] = round(time.time() - t0, 1)
    print_result(res, args.json, 45, digits=4)
    return 0


if __name__ == "__main__":
    sys.exit(main())
