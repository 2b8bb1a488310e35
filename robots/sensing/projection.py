"""Percept angles -> robot-relative ground positions, through the robot's own forward
kinematics (joint encoders, robots.nao.kinematics) and its estimated torso tilt.

Robot-relative frame (docs/architecture.md): x forward (the torso's heading), y left, z up, origin
on the ground midway between the soles. IMU error therefore shows up as position error,
as on a real Nao. Percept angles (robots.interface): in the camera frame (x along the
optical axis, y left, z up) a direction d has yaw = atan2(d_y, d_x) (left positive) and
pitch = atan2(-d_z, hypot(d_x, d_y)) (below the axis positive).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from operator import itemgetter
from typing import Callable

import msgspec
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


# The observation types below are frozen Structs, not frozen dataclasses: made every camera
# frame, and built several times faster (no object.__setattr__ per field).
class BallObservation(msgspec.Struct, frozen=True):
    ball_rel: tuple[float, float]
    distance: float
    camera: int


class PostObservation(msgspec.Struct, frozen=True):
    post_rel: tuple[float, float]
    side: int


ORIENTED_KINDS = ("L", "T", "X")   # line intersections whose percepts carry a direction


class LineObservation(msgspec.Struct, frozen=True):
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


class RobotObservation(msgspec.Struct, frozen=True):
    robot_rel: tuple[float, float]
    team: int
    camera: int = -1      # the image it was seen in (-1: not known); a robot shows once per image
    fallen: bool = False  # the percept's: lying on the carpet (told within the team range)


class GroundPercepts(msgspec.Struct, frozen=True):
    balls: list[BallObservation] = msgspec.field(default_factory=list)
    posts: list[PostObservation] = msgspec.field(default_factory=list)
    lines: list[LineObservation] = msgspec.field(default_factory=list)
    robots: list[RobotObservation] = msgspec.field(default_factory=list)
    camera_rel: tuple[float, float, float] = (0.0, 0.0, 0.5)  # top camera, robot frame (m)


def ray_from_angles(yaw: float, pitch: float) -> np.ndarray:
    return np.array(_ray_components(yaw, pitch))


def _ray_components(yaw: float, pitch: float) -> tuple[float, float, float]:
    cp = math.cos(pitch)
    return cp * math.cos(yaw), cp * math.sin(yaw), -math.sin(pitch)


def _frame_rays(percepts: Percepts, views: dict) -> dict:
    """Every ray of a frame's percepts in the robot frame, per camera an iterator over them
    in percept order (balls, posts, lines: both points, robots). One stacked product of
    the camera's rotation with all its rays (numpy computes each the same way as one
    rotation @ ray) instead of ~10 small products a frame."""
    angles: dict = {c: [] for c in views}
    for b in percepts.balls:
        angles[b.camera].append(_ray_components(b.yaw, b.pitch))
    for post in percepts.posts:
        angles[post.camera].append(_ray_components(post.yaw, post.pitch))
    for line in percepts.lines:
        rays = angles[line.camera]
        rays.append(_ray_components(line.yaw, line.pitch))
        rays.append(_ray_components(line.yaw2, line.pitch2))
    for r in percepts.robots:
        angles[r.camera].append(_ray_components(r.yaw, r.pitch))
    out = {}
    for c, rays in angles.items():
        if rays:
            out[c] = iter(np.matmul(views[c][0], np.array(rays)[:, :, None])[:, :, 0].tolist())
    return out


def point_in_view(point_rel: tuple[float, float, float], camera: np.ndarray, fov_fraction: float,
                  fov: tuple[float, float] = kinematics.CAMERA_FOV) -> bool:
    """Is a robot-frame point in front of the camera (4x4 camera pose in the robot frame:
    x forward, y left, z up) within `fov_fraction` of its half field of view each way?"""
    t = camera[:3, 3]
    d = camera[:3, :3].T @ (np.asarray(point_rel, dtype=float) - t)
    if d[0] <= 1e-6:
        return False
    return (abs(math.atan2(d[1], d[0])) < fov_fraction * fov[0] / 2.0
            and abs(math.atan2(d[2], d[0])) < fov_fraction * fov[1] / 2.0)


def angles_from_ray(d) -> tuple[float, float]:
    return math.atan2(d[1], d[0]), math.atan2(-d[2], math.hypot(d[0], d[1]))


# One motor drives both HipYawPitch joints: the right leg reads LHipYawPitch.
_LEG_JOINTS = {side: [JOINT_INDEX["LHipYawPitch"]] + [JOINT_INDEX[f"{p}{j}"] for j in (
    "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")]
    for side, p in (("left", "L"), ("right", "R"))}


_LEG_ANGLES = {side: itemgetter(*joints) for side, joints in _LEG_JOINTS.items()}   # q -> the six angles


def torso_to_sole(q: np.ndarray, side: str) -> np.ndarray:
    """torso -> sole (4x4) from the leg's six angles only (kinematics.leg_to_sole: the
    whole-body chain costs ten times as much and runs every tick here)."""
    return kinematics.leg_to_sole(side, *map(float, _LEG_ANGLES[side](q)))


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


# The chain torso -> Neck (HeadYaw) -> Head (HeadPitch) as kinematics.link_transform walks
# it: (joint, unit axis, offset) per link.
_HEAD_CHAIN = tuple((link.joint, kinematics._UNIT_AXIS[link.joint], link.offset)
                    for link in kinematics.LINKS if link.name in ("Neck", "Head"))
_HEAD_YAW, _HEAD_PITCH = JOINT_INDEX["HeadYaw"], JOINT_INDEX["HeadPitch"]
_HEAD_TO_CAMERAS = np.stack([kinematics.HEAD_TO_TOP_CAMERA, kinematics.HEAD_TO_BOTTOM_CAMERA])   # top, bottom


def torso_to_head(head_yaw: float, head_pitch: float) -> np.ndarray:
    """kinematics.link_transform(q, "Head") from the two head angles alone: the same
    products in the same order, without its table of all 25 angles (every camera frame)."""
    (_, yaw_axis, yaw_offset), (_, pitch_axis, pitch_offset) = _HEAD_CHAIN
    return (_EYE4 @ kinematics._joint_transform(yaw_axis, head_yaw, yaw_offset)
            @ kinematics._joint_transform(pitch_axis, head_pitch, pitch_offset))


def robot_to_camera(q: np.ndarray, roll: float, pitch: float, camera: int,
                    camera_pose: CameraPoseFn = kinematics.torso_to_camera,
                    sole_pose: SolePoseFn = torso_to_sole) -> np.ndarray:
    return robot_to_torso(q, roll, pitch, sole_pose) @ camera_pose(q, CAMERA_NAMES[camera])


def ground_point(cam: np.ndarray, yaw: float, pitch: float, height: float,
                 params: ProjectionParams = ProjectionParams()) -> tuple[float, float] | None:
    """Where the ray (yaw, pitch) of the camera at pose `cam` (robot frame) meets the
    plane z = height; None if it points too flat or too far."""
    return _ground_point(_camera_view(cam), yaw, pitch, height, params)


def _ray_rel(view: tuple[np.ndarray, float, float, float], yaw: float, pitch: float) -> list[float]:
    """The ray (yaw, pitch) of a camera taken apart by _camera_view, in the robot frame."""
    return (view[0] @ ray_from_angles(yaw, pitch)).tolist()


def _camera_view(cam: np.ndarray) -> tuple[np.ndarray, float, float, float]:
    """A camera pose as its rotation and its origin's x, y, z: taken apart once a frame."""
    ox, oy, oz = cam[:3, 3].tolist()
    return cam[:3, :3], ox, oy, oz


def _ground_point(view: tuple[np.ndarray, float, float, float], yaw: float, pitch: float, height: float,
                  params: ProjectionParams) -> tuple[float, float] | None:
    """ground_point of a camera taken apart by _camera_view."""
    dx, dy, dz = _ray_rel(view, yaw, pitch)
    return _ray_ground(view, dx, dy, dz, height, params)


def _ray_ground(view: tuple[np.ndarray, float, float, float], dx: float, dy: float, dz: float,
                height: float, params: ProjectionParams) -> tuple[float, float] | None:
    """_ground_point of the ray (dx, dy, dz), robot frame."""
    _, ox, oy, oz = view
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

    def _ball(self, view: tuple[np.ndarray, float, float, float], b,
              ray: list[float]) -> tuple[float, float] | None:
        """Ground position of a ball percept: the ray's bearing, and a range fusing the
        ray's ground intersection (error ~ d^2/h * angle error) with the apparent size
        (error ~ d * relative size error) by their variances. Choosing one of the two by a
        distance threshold would select the noise and bias far balls."""
        p = self.params
        _, ox, oy, oz = view
        dx, dy, dz = ray   # the percept's ray, robot frame
        horiz = math.hypot(dx, dy)
        if horiz < 1e-9:
            return None
        bearing = (dx / horiz, dy / horiz)
        estimates = []
        plane = _ray_ground(view, dx, dy, dz, p.ball_radius, p)
        if plane is not None:
            r_plane = math.hypot(plane[0] - ox, plane[1] - oy)
            drop = max(oz - p.ball_radius, 1e-3)
            sd = p.angle_std * (r_plane * r_plane + drop * drop) / drop
            estimates.append((r_plane, sd))
        if b.radius_angle > 1e-4:
            dist3 = p.ball_radius / math.sin(min(b.radius_angle, 1.5))
            r_size = math.sqrt(max(dist3 * dist3 - (oz - p.ball_radius) ** 2, 0.0))
            estimates.append((r_size, max(p.size_rel_std * dist3, 1e-3)))
        if not estimates:
            return None
        w = [1.0 / (sd * sd) for _, sd in estimates]
        r = sum(wi * ri for wi, (ri, _) in zip(w, estimates)) / sum(w)
        if r > p.max_ground_distance:
            return None
        return float(ox + r * bearing[0]), float(oy + r * bearing[1])

    def camera_poses(self, joint_position, head_angles, roll: float, pitch: float) -> dict[int, np.ndarray]:
        # The head angles the frame was taken at, not the encoders' latest reading.
        head_yaw, head_pitch = head_angles
        if self._sole_pose is torso_to_sole:
            # it reads the leg angles only (the encoders): no 25-vector needed
            torso = robot_to_torso(joint_position, roll, pitch)
            q = None
        else:
            q = np.array(joint_position, dtype=float)
            q[_HEAD_YAW], q[_HEAD_PITCH] = head_yaw, head_pitch
            torso = robot_to_torso(q, roll, pitch, self._sole_pose)
        if self._camera_pose is kinematics.torso_to_camera:
            # the head once for both cameras, its chain only (torso @ head is what both
            # products start with)
            # (one stacked product for both: numpy computes each as the single one)
            top, bottom = np.matmul(torso @ torso_to_head(head_yaw, head_pitch), _HEAD_TO_CAMERAS)
            return {TOP_CAMERA: top, 1: bottom}
        if q is None:
            q = np.array(joint_position, dtype=float)
            q[_HEAD_YAW], q[_HEAD_PITCH] = head_yaw, head_pitch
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
        rays = _frame_rays(percepts, views)   # consumed below in the same order
        for b in percepts.balls:
            ball = self._ball(views[b.camera], b, next(rays[b.camera]))
            if ball is not None:
                out.balls.append(BallObservation(ball, math.hypot(*ball), b.camera))
        for post in percepts.posts:
            pt = _ray_ground(views[post.camera], *next(rays[post.camera]), 0.0, p)
            if pt is not None:
                out.posts.append(PostObservation(pt, post.side))
        for line in percepts.lines:
            view, camera_rays = views[line.camera], rays[line.camera]
            ray, ray2 = next(camera_rays), next(camera_rays)
            pt = _ray_ground(view, *ray, 0.0, p)
            if pt is None:
                continue
            pt2, orientation = None, math.nan
            if line.kind == "segment":
                pt2 = _ray_ground(view, *ray2, 0.0, p)
                if pt2 is None:
                    continue
                orientation = math.atan2(pt2[1] - pt[1], pt2[0] - pt[0]) % math.pi
            elif line.kind in ORIENTED_KINDS and (line.yaw2 != line.yaw or line.pitch2 != line.pitch):
                pt2 = _ray_ground(view, *ray2, 0.0, p)
                if pt2 is not None:
                    orientation = math.atan2(pt2[1] - pt[1], pt2[0] - pt[0])
            out.lines.append(LineObservation(line.kind, pt, pt2, orientation))
        for r in percepts.robots:
            pt = _ray_ground(views[r.camera], *next(rays[r.camera]), 0.0, p)
            if pt is not None:
                out.robots.append(RobotObservation(pt, r.team, r.camera, r.fallen))
        return out
