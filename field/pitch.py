"""The pitch as a MuJoCo spec: carpet, line markings, goals with nets, border, the ball.

Built by code from a rule preset (field/presets.py) and the marking geometry
(field/markings.py). The world attaches robots to it (match/world/world.py).

Contact design (MuJoCo mixes two geoms' contact parameters by `priority`, the higher wins):
- carpet (priority 1, over the robots' 0): friction and stiffness of the ground for the
  robots' feet and bodies (PitchParams.carpet_*).
- ball (priority 2): its own sliding/torsional/rolling friction against carpet and robots,
  condim 6, so the carpet's rolling deceleration is set on the ball alone.
- posts and crossbar (priority 3): an under-damped contact, so the ball bounces.
- nets and border boards (priority 3): over-damped and soft: the ball is caught.
Lines are visual only (no collision), as painted or taped lines are to a rolling ball.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco

from field.markings import (centre_circle_radius, goal_back_x, goal_posts, line_segments,
                            penalty_marks)
from field.presets import RulePreset
from field.units import GRAVITY, ROLLING_DECELERATION


# Measured (2 m/s roll, mujoco 4.0.1, 2 and 5 ms steps; `python -m match.bench ball`): the
# elliptic cone reproduces the rigid-body formula (stops at 1.004 x v^2/2a); the pyramidal
# cone's rolling friction holds less (1.09 x with mu_r unscaled, 0.95 x scaled by 1.166),
# so its mu_r is scaled by the interpolated 1.10.
ROLLING_CALIBRATION = {"pyramidal": 1.10, "elliptic": 1.0}
CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}

# Solid sphere (the rulebook ball is foam throughout): I = k m r^2, k = 2/5.
BALL_INERTIA_FACTOR = 0.4


@dataclass(frozen=True)
class PitchParams:
    """Tunables of the pitch model (contact and look, not the rules' dimensions)."""
    carpet_friction: tuple[float, float, float] = (1.0, 0.005, 0.0001)   # slide, torsion, roll
    # twice as stiff as MuJoCo's default (0.02, 1): half the feet's peak penetration when
    # robots stamp and fall, at no cost in speed (docs/performance.md, Contact settings)
    carpet_solref: tuple[float, float] = (0.01, 1.0)
    carpet_solimp: tuple[float, float, float, float, float] = (0.9, 0.95, 0.001, 0.5, 2.0)
    ball_slide_friction: float = 0.6       # foam on artificial turf
    ball_torsion_friction: float = 0.002   # m; spin about the vertical decays quickly
    # Factor on mu_r from the rigid-body formula to hit the wanted deceleration; None: the
    # measured value for the friction cone (ROLLING_CALIBRATION).
    ball_rolling_calibration: float | None = None
    ball_solref: tuple[float, float] = (0.02, 1.0)
    # under-damped: the ball rebounds off a post at about 0.45 of its speed, at any step
    # from 1 to 5 ms (stiffer settings gain energy in discrete time: measured 3x at 2 ms
    # for (0.005, 0.15); `python -m match.bench physics_settings` prints post_restitution)
    post_solref: tuple[float, float] = (0.02, 0.3)
    net_solref: tuple[float, float] = (0.03, 2.0)     # soft and over-damped: catches
    net_thickness: float = 0.02
    border_height: float = 0.10            # boards around the carpet keep the ball near
    border_thickness: float = 0.05
    line_height: float = 0.001             # visual lines float just above the carpet
    circle_segments: int = 48


def ball_rolling_friction(deceleration: float, ball_radius: float) -> float:
    """MuJoCo rolling-friction coefficient (a length) that gives a ball rolling without
    slipping the constant deceleration `deceleration`: the torque mu_r N dissipates
    mu_r m g v / r, the kinetic energy is (1 + k) m v^2 / 2, so a = mu_r g / (r (1 + k))."""
    return deceleration * ball_radius * (1.0 + BALL_INERTIA_FACTOR) / GRAVITY


def _visual_box(body, name: str, pos, size, rgba, zrot: float = 0.0) -> None:
    body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX, pos=pos, size=size, rgba=rgba,
                  quat=[math.cos(zrot / 2), 0.0, 0.0, math.sin(zrot / 2)],
                  contype=0, conaffinity=0, group=1, mass=0.0)


def pitch_spec(preset: RulePreset, rolling_deceleration: float = ROLLING_DECELERATION,
               params: PitchParams = PitchParams(), cone: str = "pyramidal") -> mujoco.MjSpec:
    """A spec of the pitch of `preset` with the ball body `ball` (free joint) at the centre.

    `rolling_deceleration` (m/s^2): the carpet's rolling deceleration of the ball; the seed
    measured about 0.4 (seed 5.7.1). `cone`: the friction cone the model is simulated with
    (set in the spec's options; the ball's rolling friction is calibrated for it)."""
    if not (0.0 < rolling_deceleration <= 5.0):
        raise ValueError(f"rolling_deceleration: {rolling_deceleration!r}; allowed: 0 < value <= 5 m/s^2")
    if cone not in CONES:
        raise ValueError(f"cone: {cone!r}; allowed: {sorted(CONES)}")
    d = preset.field
    spec = mujoco.MjSpec()
    spec.modelname = f"spl_pitch_{preset.name}"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    spec.option.cone = CONES[cone]
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    world = spec.worldbody

    spec.visual.headlight.ambient = [0.4, 0.4, 0.4]
    world.add_light(name="sun", pos=[0.0, 0.0, 6.0], dir=[0.0, 0.0, -1.0],
                    diffuse=[0.6, 0.6, 0.6], castshadow=False)

    # Carpet: an infinite collision plane, drawn at the carpet's size.
    world.add_geom(name="carpet", type=mujoco.mjtGeom.mjGEOM_PLANE,
                   size=[d.carpet_length / 2, d.carpet_width / 2, 0.05],
                   rgba=[0.18, 0.55, 0.2, 1.0], friction=list(params.carpet_friction),
                   solref=list(params.carpet_solref), solimp=list(params.carpet_solimp),
                   condim=3, priority=1, group=0)

    white = [1.0, 1.0, 1.0, 1.0]
    lh = params.line_height / 2
    lw2 = d.line_width / 2
    for seg in line_segments(d):
        cx, cy = (seg.start[0] + seg.end[0]) / 2, (seg.start[1] + seg.end[1]) / 2
        ang = math.atan2(seg.end[1] - seg.start[1], seg.end[0] - seg.start[0])
        _visual_box(world, f"line_{seg.name}", [cx, cy, lh], [seg.length / 2 + lw2, lw2, lh],
                    white, ang)
    r = centre_circle_radius(d)
    n = params.circle_segments
    half_chord = r * math.tan(math.pi / n) + 0.002
    for i in range(n):
        a = 2 * math.pi * (i + 0.5) / n
        _visual_box(world, f"line_circle_{i}", [r * math.cos(a), r * math.sin(a), lh],
                    [lw2, half_chord, lh], white, a)
    marks = [("penalty_mark_pos", penalty_marks(d)[0]), ("penalty_mark_neg", penalty_marks(d)[1]),
             ("centre_mark", (0.0, 0.0))]
    for name, (mx, my) in marks:
        _visual_box(world, f"{name}_a", [mx, my, lh], [d.penalty_mark_size / 2, lw2, lh], white)
        if name != "centre_mark":  # the centre mark is a dash across the halfway line
            _visual_box(world, f"{name}_b", [mx, my, lh], [lw2, d.penalty_mark_size / 2, lh], white)

    _add_goals(spec, preset, params)
    _add_border(spec, preset, params)
    calibration = (params.ball_rolling_calibration if params.ball_rolling_calibration is not None
                   else ROLLING_CALIBRATION[cone])
    _add_ball(spec, preset, rolling_deceleration * calibration, params)
    return spec


def _add_goals(spec: mujoco.MjSpec, preset: RulePreset, params: PitchParams) -> None:
    d = preset.field
    world = spec.worldbody
    post_rgba = [1.0, 1.0, 1.0, 1.0]
    net_rgba = [0.6, 0.6, 0.6, 0.35]
    pr = d.post_diameter / 2
    bar_z = d.goal_height + pr            # the crossbar's lower edge at goal_height
    contact = dict(priority=3, solref=list(params.post_solref), condim=3, group=0)
    for post in goal_posts(d):
        g, s = post.goal_sign, post.side_sign
        x, y = post.centre
        world.add_geom(name=f"goal_{'pos' if g > 0 else 'neg'}_post_{'left' if s > 0 else 'right'}",
                       type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=[x, y, 0.0, x, y, bar_z],
                       size=[pr, 0, 0], rgba=post_rgba, **contact)
    nt = params.net_thickness / 2
    net = dict(priority=3, solref=list(params.net_solref), condim=3, group=0,
               friction=[1.0, 0.005, 0.0001], rgba=net_rgba)
    post_y = d.goal_inner_width / 2 + pr
    for g in (1, -1):
        end = "pos" if g > 0 else "neg"
        xp = goal_posts(d)[0].centre[0] * g   # post x at this end
        xb = g * goal_back_x(d)
        world.add_geom(name=f"goal_{end}_crossbar", type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                       fromto=[xp, -post_y, bar_z, xp, post_y, bar_z], size=[pr, 0, 0],
                       rgba=post_rgba, **contact)
        h = bar_z / 2
        xm, depth = (xp + xb) / 2, abs(xb - xp) / 2
        world.add_geom(name=f"goal_{end}_net_back", type=mujoco.mjtGeom.mjGEOM_BOX,
                       pos=[xb + g * nt, 0.0, h], size=[nt, post_y + pr, h], **net)
        for s, side in ((1, "left"), (-1, "right")):
            world.add_geom(name=f"goal_{end}_net_{side}", type=mujoco.mjtGeom.mjGEOM_BOX,
                           pos=[xm + g * nt, s * (post_y + nt), h], size=[depth + nt, nt, h], **net)
        world.add_geom(name=f"goal_{end}_net_top", type=mujoco.mjtGeom.mjGEOM_BOX,
                       pos=[xm + g * nt, 0.0, bar_z + nt], size=[depth + nt, post_y + pr, nt], **net)


def _add_border(spec: mujoco.MjSpec, preset: RulePreset, params: PitchParams) -> None:
    d = preset.field
    hx, hy = d.carpet_length / 2, d.carpet_width / 2
    t, h = params.border_thickness / 2, params.border_height / 2
    rgba = [0.25, 0.25, 0.25, 1.0]
    world = spec.worldbody
    for name, pos, size in (
            ("border_pos_x", [hx + t, 0, h], [t, hy + 2 * t, h]),
            ("border_neg_x", [-hx - t, 0, h], [t, hy + 2 * t, h]),
            ("border_left", [0, hy + t, h], [hx, t, h]),
            ("border_right", [0, -hy - t, h], [hx, t, h])):
        world.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX, pos=pos, size=size, rgba=rgba,
                       priority=3, solref=list(params.net_solref), condim=3, group=0)


def _add_ball(spec: mujoco.MjSpec, preset: RulePreset, rolling_deceleration: float,
              params: PitchParams) -> None:
    d = preset.field
    r = d.ball_radius
    ball = spec.worldbody.add_body(name="ball", pos=[0.0, 0.0, r])
    ball.add_freejoint(name="ball")
    mu_roll = ball_rolling_friction(rolling_deceleration, r)
    ball.add_geom(name="ball", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[r, 0, 0],
                  mass=d.ball_mass, rgba=[0.95, 0.95, 0.95, 1.0], condim=6, priority=2,
                  friction=[params.ball_slide_friction, params.ball_torsion_friction, mu_roll],
                  solref=list(params.ball_solref), group=0)
    # a few black patches so the ball's rolling is visible (visual only)
    for i, (px, py, pz) in enumerate(((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1))):
        ball.add_geom(name=f"ball_patch_{i}", type=mujoco.mjtGeom.mjGEOM_SPHERE,
                      size=[r * 0.3, 0, 0], pos=[px * r * 0.78, py * r * 0.78, pz * r * 0.78],
                      rgba=[0.05, 0.05, 0.05, 1.0], contype=0, conaffinity=0, group=1, mass=0.0)
