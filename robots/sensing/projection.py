"""Percept angles -> robot-relative ground positions, through the robot's own forward
kinematics (joint encoders, robots.nao.kinematics) and its estimated torso tilt.

Robot-relative frame (DESIGN.md): x forward (the torso's heading), y left, z up, origin
on the ground midway between the soles. IMU error therefore shows up as position error,
as on a real Nao. Percept angles (robots.interface): in the camera frame (x along the
optical axis, y left, z up) a direction d has yaw = atan2(d_y, d_x) (left positive) and
pitch = atan2(-d_z, hypot(d_x, d_y)) (below the axis positive).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from robots.interface import TOP_CAMERA, Percepts
from robots.nao import kinematics
from robots.nao.joints import JOINT_INDEX
from robots.sensing.orientation import rot_x, rot_y

CAMERA_NAMES = {TOP_CAMERA: "top", 1: "bottom"}
_EYE4 = np.eye(4)

# Swappable for tests: torso -> camera (4x4) from 25 joint angles and "top"/"bottom".
CameraPoseFn = Callable[[np.ndarray, str], np.ndarray]
SolePoseFn = Callable[[np.ndarray, str], np.ndarray]


@dataclass(frozen=True)
class ProjectionParams:
    max_ground_distance: float = 12.0   # m, farther plane intersections are rejected
    min_depression: float = math.radians(1.0)  # rays flatter than this are not intersected
    ball_radius: float = 0.05           # m, current rules (100 mm ball)
    angle_std: float = 0.01             # rad, the robot's belief of its camera-angle error
    size_rel_std: float = 0.05          # relative error of the ball's apparent radius


@dataclass(frozen=True)
class BallObservation:
    ball_rel: tuple[float, float]
    distance: float
    camera: int


@dataclass(frozen=True)
class PostObservation:
    post_rel: tuple[float, float]
    side: int


ORIENTED_KINDS = ("L", "T", "X")   # line intersections whose percepts carry a direction


@dataclass(frozen=True)
class LineObservation:
    """A line feature on the ground, robot frame.

    segment: point_rel and point2_rel are its end points; orientation is the segment's
    direction, atan2 of point2 - point, modulo pi (in [0, pi)).
    L/T/X with a direction (the percept's second point differs from its first):
    point2_rel is the second ground point, 0.25 m from the corner along the feature's
    direction (L: the arms' bisector, between them; T: along the stem, away from the bar;
    X: along the halfway line, either sense); orientation is the direction from point_rel
    to point2_rel (rad, (-pi, pi]; for an X 2-fold ambiguous).
    Without a direction (an L/T/X whose second point was out of view or does not meet
    the ground, the circle, penalty marks): point2_rel is None, orientation NaN."""
    kind: str
    point_rel: tuple[float, float]
    point2_rel: tuple[float, float] | None
    orientation: float


@dataclass(frozen=True)
class RobotObservation:
    robot_rel: tuple[float, float]
    team: int


@dataclass(frozen=True)
class GroundPercepts:
    balls: list[BallObservation] = field(default_factory=list)
    posts: list[PostObservation] = field(default_factory=list)
    lines: list[LineObservation] = field(default_factory=list)
    robots: list[RobotObservation] = field(default_factory=list)
    camera_rel: tuple[float, float, float] = (0.0, 0.0, 0.5)  # top camera, robot frame (m)


def ray_from_angles(yaw: float, pitch: float) -> np.ndarray:
    cp = math.cos(pitch)
    return np.array([cp * math.cos(yaw), cp * math.sin(yaw), -math.sin(pitch)])


def angles_from_ray(d) -> tuple[float, float]:
    return math.atan2(d[1], d[0]), math.atan2(-d[2], math.hypot(d[0], d[1]))


# One motor drives both HipYawPitch joints: the right leg reads LHipYawPitch.
_LEG_JOINTS = {side: [JOINT_INDEX["LHipYawPitch"]] + [JOINT_INDEX[f"{p}{j}"] for j in (
    "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")]
    for side, p in (("left", "L"), ("right", "R"))}


def torso_to_sole(q: np.ndarray, side: str) -> np.ndarray:
    """torso -> sole (4x4) from the leg's six angles only (kinematics.leg_to_sole: the
    whole-body chain costs ten times as much and runs every tick here)."""
    return kinematics.leg_to_sole(side, *(float(q[i]) for i in _LEG_JOINTS[side]))


def robot_to_torso(q: np.ndarray, roll: float, pitch: float,
                   sole_pose: SolePoseFn = torso_to_sole) -> np.ndarray:
    """robot frame -> torso (4x4): the torso tilted by the IMU's roll and pitch, the lower
    sole on the ground, origin midway between the soles."""
    tilt = rot_y(pitch) @ rot_x(roll)
    lx, ly, lz = (tilt @ sole_pose(q, "left")[:3, 3]).tolist()
    rx, ry, rz = (tilt @ sole_pose(q, "right")[:3, 3]).tolist()
    t = _EYE4.copy()
    t[:3, :3] = tilt
    t[:3, 3] = (-((lx + rx) / 2), -((ly + ry) / 2), -min(lz, rz))   # minus the origin
    return t


def robot_to_camera(q: np.ndarray, roll: float, pitch: float, camera: int,
                    camera_pose: CameraPoseFn = kinematics.torso_to_camera,
                    sole_pose: SolePoseFn = torso_to_sole) -> np.ndarray:
    return robot_to_torso(q, roll, pitch, sole_pose) @ camera_pose(q, CAMERA_NAMES[camera])


def ground_point(cam: np.ndarray, yaw: float, pitch: float, height: float,
                 params: ProjectionParams = ProjectionParams()) -> tuple[float, float] | None:
    """Where the ray (yaw, pitch) of the camera at pose `cam` (robot frame) meets the
    plane z = height; None if it points too flat or too far."""
    return _ground_point(_camera_view(cam), yaw, pitch, height, params)


def _camera_view(cam: np.ndarray) -> tuple[np.ndarray, float, float, float]:
    """A camera pose as its rotation and its origin's x, y, z: taken apart once a frame."""
    ox, oy, oz = cam[:3, 3].tolist()
    return cam[:3, :3], ox, oy, oz


def _ground_point(view: tuple[np.ndarray, float, float, float], yaw: float, pitch: float, height: float,
                  params: ProjectionParams) -> tuple[float, float] | None:
    """ground_point of a camera taken apart by _camera_view."""
    rot, ox, oy, oz = view
    dx, dy, dz = (rot @ ray_from_angles(yaw, pitch)).tolist()
    # In scalars from here (the same IEEE operations as on the numpy vectors, without
    # their per-call cost: ~10 rays a frame).
    drop = oz - height
    if dz >= -math.sin(params.min_depression) or drop <= 0.0:
        return None
    s = drop / -dz
    px, py = ox + s * dx, oy + s * dy
    if math.hypot(px, py) > params.max_ground_distance:
        return None
    return px, py


class Projector:
    """Turns one camera frame's Percepts into GroundPercepts."""

    def __init__(self, params: ProjectionParams = ProjectionParams(),
                 camera_pose: CameraPoseFn = kinematics.torso_to_camera,
                 sole_pose: SolePoseFn = torso_to_sole) -> None:
        self.params = params
        self._camera_pose = camera_pose
        self._sole_pose = sole_pose

    def _ball(self, cam: np.ndarray, b) -> tuple[float, float] | None:
        """Ground position of a ball percept: the ray's bearing, and a range fusing the
        ray's ground intersection (error ~ d^2/h * angle error) with the apparent size
        (error ~ d * relative size error) by their variances. Choosing one of the two by a
        distance threshold would select the noise and bias far balls."""
        p = self.params
        d = cam[:3, :3] @ ray_from_angles(b.yaw, b.pitch)
        origin = cam[:3, 3]
        horiz = math.hypot(d[0], d[1])
        if horiz < 1e-9:
            return None
        bearing = (d[0] / horiz, d[1] / horiz)
        estimates = []
        plane = ground_point(cam, b.yaw, b.pitch, p.ball_radius, p)
        if plane is not None:
            r_plane = math.hypot(plane[0] - origin[0], plane[1] - origin[1])
            drop = max(origin[2] - p.ball_radius, 1e-3)
            sd = p.angle_std * (r_plane * r_plane + drop * drop) / drop
            estimates.append((r_plane, sd))
        if b.radius_angle > 1e-4:
            dist3 = p.ball_radius / math.sin(min(b.radius_angle, 1.5))
            r_size = math.sqrt(max(dist3 * dist3 - (origin[2] - p.ball_radius) ** 2, 0.0))
            estimates.append((r_size, max(p.size_rel_std * dist3, 1e-3)))
        if not estimates:
            return None
        w = [1.0 / (sd * sd) for _, sd in estimates]
        r = sum(wi * ri for wi, (ri, _) in zip(w, estimates)) / sum(w)
        if r > p.max_ground_distance:
            return None
        return float(origin[0] + r * bearing[0]), float(origin[1] + r * bearing[1])

    def camera_poses(self, joint_position, head_angles, roll: float, pitch: float) -> dict[int, np.ndarray]:
        q = np.array(joint_position, dtype=float)
        # The head angles the frame was taken at, not the encoders' latest reading.
        q[JOINT_INDEX["HeadYaw"]], q[JOINT_INDEX["HeadPitch"]] = head_angles
        torso = robot_to_torso(q, roll, pitch, self._sole_pose)
        if self._camera_pose is kinematics.torso_to_camera:
            # the head once for both cameras, its chain only (torso @ head is what both
            # products start with)
            torso_head = torso @ kinematics.link_transform(q, "Head")
            return {TOP_CAMERA: torso_head @ kinematics.HEAD_TO_TOP_CAMERA,
                    1: torso_head @ kinematics.HEAD_TO_BOTTOM_CAMERA}
        return {c: torso @ self._camera_pose(q, name) for c, name in CAMERA_NAMES.items()}

    def project(self, percepts: Percepts, joint_position, head_angles,
                roll: float, pitch: float) -> GroundPercepts:
        return self.project_with(percepts, self.camera_poses(joint_position, head_angles, roll, pitch))

    def project_with(self, percepts: Percepts, cams: dict[int, np.ndarray]) -> GroundPercepts:
        """As project, with the camera poses (robot frame) already computed."""
        p = self.params
        views = {c: _camera_view(cam) for c, cam in cams.items()}
        _, tx, ty, tz = views[TOP_CAMERA]
        out = GroundPercepts(camera_rel=(tx, ty, tz))
        for b in percepts.balls:
            ball = self._ball(cams[b.camera], b)
            if ball is not None:
                out.balls.append(BallObservation(ball, math.hypot(*ball), b.camera))
        for post in percepts.posts:
            pt = _ground_point(views[post.camera], post.yaw, post.pitch, 0.0, p)
            if pt is not None:
                out.posts.append(PostObservation(pt, post.side))
        for line in percepts.lines:
            view = views[line.camera]
            pt = _ground_point(view, line.yaw, line.pitch, 0.0, p)
            if pt is None:
                continue
            pt2, orientation = None, math.nan
            if line.kind == "segment":
                pt2 = _ground_point(view, line.yaw2, line.pitch2, 0.0, p)
                if pt2 is None:
                    continue
                orientation = math.atan2(pt2[1] - pt[1], pt2[0] - pt[0]) % math.pi
            elif line.kind in ORIENTED_KINDS and (line.yaw2 != line.yaw or line.pitch2 != line.pitch):
                pt2 = _ground_point(view, line.yaw2, line.pitch2, 0.0, p)
                if pt2 is not None:
                    orientation = math.atan2(pt2[1] - pt[1], pt2[0] - pt[0])
            out.lines.append(LineObservation(line.kind, pt, pt2, orientation))
        for r in percepts.robots:
            pt = _ground_point(views[r.camera], r.yaw, r.pitch, 0.0, p)
            if pt is not None:
                out.robots.append(RobotObservation(pt, r.team))
        return out
