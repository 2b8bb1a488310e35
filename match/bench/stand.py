"""Measure the Nao model alone: mass, standing stability and physics speed on a plane.

    python -m match.bench stand --json [--seconds 10]

One robot in STAND with full stiffness on a flat floor, 2 ms implicitfast (the model's own
option defaults), the motor torque-speed line applied each step as the world does; then the
same number of steps again inside MuJoCo alone (`steps_per_s`, the physics cost). Prints one
JSON object. A script, not a test: the speed depends on the machine and its load.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time

import mujoco
import numpy as np

from robots.nao.joints import JOINT_NAMES
from robots.nao.model import (ACTUATOR_FULL_FORCE, ACTUATOR_MAX_SPEED, PUBLISHED_TOTAL_MASS,
                              motor_force_range, nao_spec)
from robots.nao.poses import STAND, TORSO_HEIGHT_STAND


def _standing_robot():
    spec = nao_spec()
    spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[3, 3, 0.1], friction=[1.0, 0.005, 0.0001])
    model = spec.compile()
    data = mujoco.MjData(model)
    data.qpos[model.joint("root").qposadr[0] + 2] = TORSO_HEIGHT_STAND
    for name, q in zip(JOINT_NAMES, STAND):
        data.qpos[model.joint(name).qposadr[0]] = q
        data.ctrl[model.actuator(name).id] = q
    data.qpos[model.joint("RHipYawPitch").qposadr[0]] = STAND[JOINT_NAMES.index("LHipYawPitch")]
    mujoco.mj_forward(model, data)
    return model, data


def measure(seconds: float) -> dict:
    model, data = _standing_robot()
    torso = model.body("torso").id
    dofs = model.jnt_dofadr[model.actuator_trnid[:, 0]]
    peak = np.array([ACTUATOR_FULL_FORCE[model.actuator(i).name] for i in range(model.nu)])
    speed = np.array([ACTUATOR_MAX_SPEED[model.actuator(i).name] for i in range(model.nu)])
    steps = int(round(seconds / model.opt.timestep))
    max_tilt, min_height = 0.0, math.inf
    start = time.perf_counter()
    for _ in range(steps):
        lower, upper = motor_force_range(peak, data.qvel[dofs], speed)
        model.actuator_forcerange[:, 0], model.actuator_forcerange[:, 1] = lower, upper
        mujoco.mj_step(model, data)
        max_tilt = max(max_tilt, math.acos(min(1.0, float(data.xmat[torso][8]))))
        min_height = min(min_height, float(data.xpos[torso][2]))
    wall = time.perf_counter() - start
    # the physics alone: the settled robot stepped inside MuJoCo, no Python per step
    start = time.perf_counter()
    mujoco.mj_step(model, data, nstep=steps)
    physics_wall = time.perf_counter() - start
    mass = float(model.body_mass.sum())
    return {
        "mass_kg": round(mass, 5),
        "published_mass_kg": PUBLISHED_TOTAL_MASS,
        "mass_error_pct": round(100.0 * (mass - PUBLISHED_TOTAL_MASS) / PUBLISHED_TOTAL_MASS, 2),
        "sim_seconds": seconds,
        "stand_max_tilt_deg": round(math.degrees(max_tilt), 3),
        "stand_min_torso_height_m": round(min_height, 4),
        "timestep": model.opt.timestep,
        "steps_per_s": round(steps / physics_wall),
        "rtf": round(steps * model.opt.timestep / physics_wall, 1),
        "steps_per_s_with_python_speed_limit": round(steps / wall),
        "contacts": int(data.ncon),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m match.bench stand", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print JSON (the only output format)")
    parser.add_argument("--seconds", type=float, default=10.0, help="simulated seconds (default 10)")
    args = parser.parse_args(argv)
    if not (0.0 < args.seconds <= 600.0):
        parser.error(f"--seconds: {args.seconds}; allowed: 0 < seconds <= 600")
    print(json.dumps(measure(args.seconds)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
