"""The slow reference of match/world/cameras.py: one robot, one camera, one point at a
time, every ray cast with mj_ray in the world model itself. Perception level `perfect`
only (no noise, misses or false positives): what the batched cameras compute from the
geometry, which this restates from the camera model's definition:

- the points: the ball's centre; each other robot's foot point (midway between its soles,
  on the ground; its ray goes to the torso, any geom of that robot counting as the robot);
  the goal posts' feet (rays 0.3 m up the post); the line intersections and penalty marks
  (an L/T/X with a second point ORIENTATION_ARM along its direction); centre circle
  samples; line samples every segment_spacing;
- in view: inside the camera's field of view (x the optical axis) and within the kind's
  range (ground distance from the camera); never the camera's own robot;
- visible: in view and not hidden: mj_ray from the camera (its own head excluded) hits
  nothing, or nothing but the carpet or the target itself, before the target less the
  occlusion tolerance (a second point needs only to be in view);
- percepts: the visible targets at their angles; the centre circle where enough samples
  are visible and its centre is below the optical axis; each unbroken run of visible line
  samples on one line at least segment_min_length long, by its end samples.
"""
from __future__ import annotations

import math

import mujoco
import numpy as np

from field import markings
from match.world.camera_geometry import ORIENTATION_ARM, feature_directions, line_samples
from match.world.perception_config import PerceptionConfig
from robots.interface import BallPercept, LinePercept, Percepts, PostPercept, RobotPercept
from robots.nao.kinematics import CAMERA_FOV
from robots.sensing.field_features import field_features

_GROUPS = np.array([1, 0, 0, 1, 0, 0], dtype=np.uint8)   # pitch, goals, ball; robot collision geoms
_SITES = ("CameraTop", "CameraBottom")                    # camera 0 (top), 1 (bottom)


def _angles(p_cam) -> tuple[float, float]:
    x, y, z = p_cam
    return math.atan2(y, x), math.atan2(-z, math.sqrt(x * x + y * y))


class ReferenceCameras:
    def __init__(self, world, config: PerceptionConfig) -> None:
        assert config.perfect, "the reference has no noise: perception level perfect only"
        self.world, self.config = world, config
        m = world.model
        self.dims = world.preset.field
        self.robot_ids = list(world.robot_ids)
        self.carpet = m.geom("carpet").id
        self.ball_geom = m.geom("ball").id
        root = m.body_rootid[m.geom_bodyid]
        torso = {rid: m.body(rid.prefix + "torso").id for rid in self.robot_ids}
        self.robot_of_geom = {g: rid for g in range(m.ngeom) for rid in self.robot_ids if root[g] == torso[rid]}

    def percepts(self, rid) -> Percepts:
        out = Percepts(balls=[], posts=[], lines=[], robots=[])
        for camera, site in enumerate(_SITES):
            self._camera(rid, camera, site, out)
        return out

    def _camera(self, me, camera: int, site: str, out: Percepts) -> None:
        cfg, m, d, dims = self.config, self.world.model, self.world.data, self.dims
        s = m.site(me.prefix + site).id
        pos, rot = d.site_xpos[s].copy(), d.site_xmat[s].reshape(3, 3).copy()
        head = m.body(me.prefix + "Head").id

        def in_view(p, max_range) -> bool:
            x, y, z = rot.T @ (np.asarray(p, float) - pos)
            ground = math.hypot(p[0] - pos[0], p[1] - pos[1])
            return (abs(y) < math.tan(CAMERA_FOV[0] / 2) * x and abs(z) < math.tan(CAMERA_FOV[1] / 2) * x
                    and ground <= max_range)

        def clear(target, own_geom=-1, own_robot=None) -> bool:
            vec = np.asarray(target, float) - pos
            dist = float(np.linalg.norm(vec))
            geom = np.zeros(1, dtype=np.int32)
            hit = mujoco.mj_ray(m, d, pos, vec / dist, _GROUPS, 1, head, geom)
            g = int(geom[0])
            return (g < 0 or hit < 0 or hit >= dist - cfg.occlusion_tolerance or g == self.carpet
                    or g == own_geom or (own_robot is not None and self.robot_of_geom.get(g) == own_robot))

        def angles(p):
            return _angles(rot.T @ (np.asarray(p, float) - pos))

        ball = d.qpos[m.joint("ball").qposadr[0]:][:3].copy()
        if in_view(ball, cfg.ball.max_range) and clear(ball, self.ball_geom):
            radius = math.asin(min(1.0, dims.ball_radius / float(np.linalg.norm(ball - pos))))
            out.balls.append(BallPercept(camera, *angles(ball), max(radius, 1e-4)))
        for other in self.robot_ids:
            if other == me:
                continue
            feet = (d.site_xpos[m.site(other.prefix + "LSole").id] + d.site_xpos[m.site(other.prefix + "RSole").id]) / 2
            feet[2] = 0.0
            if in_view(feet, cfg.robot.max_range) and clear(d.xpos[m.body(other.prefix + "torso").id], own_robot=other):
                out.robots.append(RobotPercept(camera, *angles(feet), other.team))
        posts = []
        for post in markings.goal_posts(dims):
            name = f"goal_{'pos' if post.goal_sign > 0 else 'neg'}_post_{'left' if post.side_sign > 0 else 'right'}"
            foot = np.array([post.centre[0], post.centre[1], 0.0])
            if in_view(foot, cfg.post.max_range) and clear(foot + [0.0, 0.0, 0.3], m.geom(name).id):
                posts.append((*angles(foot), post.goal_sign))
        for yaw, pitch, goal in posts:
            pair = [q for q in posts if q[2] == goal]
            side = -1 if len(pair) != 2 else (0 if yaw == max(q[0] for q in pair) else 1)
            out.posts.append(PostPercept(camera, yaw, pitch, side))
        features = field_features(dims)
        directions = feature_directions(dims)
        for kind, points in features.points.items():
            if kind == "circle":
                continue
            for j, (x, y) in enumerate(points.tolist()):
                p = np.array([x, y, 0.0])
                if not (in_view(p, cfg.point.max_range) and clear(p)):
                    continue
                y1, p1 = angles(p)
                y2, p2 = y1, p1
                if kind in directions:
                    second = p + ORIENTATION_ARM * np.array([*directions[kind][j], 0.0])
                    if in_view(second, math.inf):
                        y2, p2 = angles(second)
                out.lines.append(LinePercept(camera, kind, y1, p1, y2, p2))
        r = features.circle_radius
        circle = [np.array([r * math.cos(a), r * math.sin(a), 0.0])
                  for a in np.linspace(0, 2 * math.pi, cfg.circle_samples, endpoint=False)]
        seen = sum(in_view(q, cfg.circle.max_range) and clear(q) for q in circle)
        yaw, pitch = angles(np.zeros(3))
        if seen >= cfg.circle_min_visible and pitch > 0.0:
            out.lines.append(LinePercept(camera, "circle", yaw, pitch, yaw, pitch))
        samples = line_samples(dims, cfg.segment_spacing)
        for line in np.unique(samples.line).tolist():
            pts = samples.points[samples.line == line]
            run: list[np.ndarray] = []
            for q in [*pts, None]:
                if q is not None and in_view(q, cfg.segment.max_range) and clear(q):
                    run.append(q)
                    continue
                if run and math.hypot(*(run[-1][:2] - pts[0][:2])) - math.hypot(*(run[0][:2] - pts[0][:2])) \
                        >= cfg.segment_min_length:
                    out.lines.append(LinePercept(camera, "segment", *angles(run[0]), *angles(run[-1])))
                run = []
