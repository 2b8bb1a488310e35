"""Per-robot overlays a coach wants, each switchable: role and behaviour state, the
robot's belief of its pose (a translucent ghost, with a line to its true pose), the ball
it believes in, the team ball, its camera's field of view on the ground, and team
messages as they are delivered (green) or lost (red) or over budget (orange)."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import viser

from match.spectator.scene import WorldScene, team_rgb
from match.spectator.state import Snapshot

OVERLAYS = ("role", "belief", "ball", "team_ball", "fov", "messages")
OVERLAY_LABELS = {
    "role": "Role and behaviour state",
    "belief": "Believed pose (ghost)",
    "ball": "Believed ball",
    "team_ball": "Team ball",
    "fov": "Field of view",
    "messages": "Team messages",
}
CAMERA_HFOV = math.radians(56.3)   # docs/reference.md: V6 OV5640, 56.3 deg horizontal
FOV_RANGE = 3.0                    # m drawn on the ground (ball detection range is about this)
FOV_SEGMENTS = 8
GHOST_SIZE = (0.12, 0.24, 0.5)     # m, about a Nao's torso-and-legs box
ROLE_LABEL_HEIGHT = 0.8            # m
FATE_COLOURS = {"delivered": (0, 230, 0), "lost": (255, 0, 0),
                "over_budget": (255, 140, 0), "oversize": (170, 0, 255)}
MESSAGE_HEIGHT = 0.45              # m: message lines fly at chest height
MESSAGE_SIDE_OFFSET = 0.05         # m: to the right of the line from sender to receiver
MESSAGE_THICKNESS = 0.04           # m


def yaw_quat(theta: float) -> tuple[float, float, float, float]:
    return (math.cos(theta / 2), 0.0, 0.0, math.sin(theta / 2))


def fov_wedge(half_angle: float = CAMERA_HFOV / 2, reach: float = FOV_RANGE,
              segments: int = FOV_SEGMENTS):
    verts = [(0.0, 0.0, 0.0)]
    for i in range(segments + 1):
        a = -half_angle + 2 * half_angle * i / segments
        verts.append((reach * math.cos(a), reach * math.sin(a), 0.0))
    faces = [(0, i, i + 1) for i in range(1, segments + 1)]
    return np.array(verts, dtype=np.float32), np.array(faces, dtype=np.uint32)


@dataclass
class _RobotNodes:
    role: viser.LabelHandle
    ghost: viser.BoxHandle
    ghost_line: viser.LineSegmentsHandle | None
    ball: viser.IcosphereHandle
    team_ball: viser.IcosphereHandle
    fov: viser.MeshHandle
    role_text: str = ""


@dataclass
class OverlayParams:
    enabled: dict[str, bool] = field(default_factory=lambda: {k: k in ("role", "messages")
                                                              for k in OVERLAYS})


class Overlays:
    def __init__(self, server: viser.ViserServer, scene: WorldScene,
                 params: OverlayParams | None = None) -> None:
        self.server = server
        self.scene = scene
        self.params = params or OverlayParams()
        self.robot_filter: tuple[int, int] | None = None   # None: every robot
        self._nodes: dict[tuple[int, int], _RobotNodes] = {}
        self._messages_node: viser.LineSegmentsHandle | None = None
        self._messages_key: tuple = ()
        for r in scene.layout.robots:
            self._nodes[r.key] = self._make(r.team, r.number)

    def _make(self, team: int, number: int) -> _RobotNodes:
        s = self.server.scene
        colour = team_rgb(self.scene.params.team_colours[team] if team < 2 else "gray")
        base = f"/overlays/t{team}p{number}"
        verts, faces = fov_wedge()
        return _RobotNodes(
            role=s.add_label(f"{base}/role", text="", position=(0, 0, ROLE_LABEL_HEIGHT),
                             anchor="bottom-center", visible=False),
            ghost=s.add_box(f"{base}/ghost", color=colour, dimensions=GHOST_SIZE, opacity=0.3,
                            cast_shadow=False, visible=False),
            ghost_line=None,
            ball=s.add_icosphere(f"{base}/ball", radius=0.05, color=colour, opacity=0.55,
                                 subdivisions=2, visible=False),
            team_ball=s.add_icosphere(f"{base}/team_ball", radius=0.075, color=colour,
                                      wireframe=True, subdivisions=1, visible=False),
            fov=s.add_mesh_simple(f"{base}/fov", verts, faces, color=colour, opacity=0.15,
                                  side="double", cast_shadow=False, receive_shadow=False,
                                  visible=False))

    def set_enabled(self, name: str, on: bool) -> None:
        if name not in OVERLAYS:
            raise ValueError(f"overlay {name!r}: unknown; allowed: {list(OVERLAYS)}")
        self.params.enabled[name] = on

    def _wanted(self, key: tuple[int, int], name: str) -> bool:
        return self.params.enabled.get(name, False) and self.robot_filter in (None, key)

    def show(self, snap: Snapshot) -> None:
        frame = snap.world
        poses = {(r.team, r.number): r.pose_field for r in frame.robots} if frame else {}
        with self.server.atomic():
            for key, nodes in self._nodes.items():
                debug = snap.debug.get(key)
                pose = poses.get(key)
                self._show_role(key, nodes, debug, pose)
                self._show_belief(key, nodes, debug, pose)
                self._show_balls(key, nodes, debug)
                self._show_fov(key, nodes, pose)
            self._show_messages(snap, poses)

    def _show_role(self, key, nodes: _RobotNodes, debug, pose) -> None:
        """The robot's role, behaviour state (sub-state) and head action above it."""
        on = self._wanted(key, "role") and debug is not None and pose is not None
        number_label = self.scene.robot_markers[key][1] if key in self.scene.robot_markers else None
        if number_label is not None and number_label.visible == on:
            number_label.visible = not on     # the role label carries the number
        if on:
            text = role_label(key[1], debug)
            if text != nodes.role_text:
                nodes.role.text = text
                nodes.role_text = text
            nodes.role.position = (pose[0], pose[1], ROLE_LABEL_HEIGHT)
        if nodes.role.visible != on:
            nodes.role.visible = on

    def _show_belief(self, key, nodes: _RobotNodes, debug, pose) -> None:
        belief = debug.pose_field_belief if debug is not None else None
        on = self._wanted(key, "belief") and belief is not None
        if on:
            x, y, th = belief
            nodes.ghost.position = (x, y, GHOST_SIZE[2] / 2)
            nodes.ghost.wxyz = yaw_quat(th)
            if pose is not None:
                pts = np.array([[[pose[0], pose[1], 0.02], [x, y, 0.02]]], dtype=np.float32)
                if nodes.ghost_line is not None:
                    nodes.ghost_line.points = pts
                else:
                    nodes.ghost_line = self.server.scene.add_line_segments(
                        f"/overlays/t{key[0]}p{key[1]}/ghost_line", pts, (250, 250, 250),
                        thickness=0.015)
        if nodes.ghost.visible != on:
            nodes.ghost.visible = on
        if nodes.ghost_line is not None and nodes.ghost_line.visible != (on and pose is not None):
            nodes.ghost_line.visible = on and pose is not None

    def _show_balls(self, key, nodes: _RobotNodes, debug) -> None:
        ball = debug.ball_field_belief if debug is not None else None
        team_ball = debug.team_ball_field if debug is not None else None
        self._show_point(nodes.ball, ball, self._wanted(key, "ball"), 0.05)
        self._show_point(nodes.team_ball, team_ball, self._wanted(key, "team_ball"), 0.075)

    @staticmethod
    def _show_point(node, xy, wanted: bool, z: float) -> None:
        on = wanted and xy is not None
        if on:
            node.position = (xy[0], xy[1], z)
        if node.visible != on:
            node.visible = on

    def _camera_yaw(self, key, pose) -> tuple[float, float, float] | None:
        site = self.scene.site_pose(f"t{key[0]}p{key[1]}/CameraTop")
        if site is not None:
            pos, rot = site
            return float(pos[0]), float(pos[1]), math.atan2(rot[1, 0], rot[0, 0])
        if pose is not None:
            return pose[0], pose[1], pose[2]
        return None

    def _show_fov(self, key, nodes: _RobotNodes, pose) -> None:
        cam = self._camera_yaw(key, pose) if self._wanted(key, "fov") else None
        on = cam is not None
        if on:
            nodes.fov.position = (cam[0], cam[1], 0.008)
            nodes.fov.wxyz = yaw_quat(cam[2])
        if nodes.fov.visible != on:
            nodes.fov.visible = on

    def _show_messages(self, snap: Snapshot, poses) -> None:
        segments, colours = [], []
        if self.params.enabled.get("messages", False):
            for m in snap.messages:
                if self.robot_filter not in (None, (m.team, m.sender)):
                    continue
                src = poses.get((m.team, m.sender))
                for d in m.deliveries:
                    dst = poses.get((m.team, d.receiver))
                    if src is None or dst is None:
                        continue
                    # each direction of a link on its own side, so both fates show
                    dx, dy = dst[0] - src[0], dst[1] - src[1]
                    norm = math.hypot(dx, dy) or 1.0
                    ox, oy = -dy / norm * MESSAGE_SIDE_OFFSET, dx / norm * MESSAGE_SIDE_OFFSET
                    segments.append([[src[0] + ox, src[1] + oy, MESSAGE_HEIGHT],
                                     [dst[0] + ox, dst[1] + oy, MESSAGE_HEIGHT]])
                    colours.append([FATE_COLOURS.get(d.fate, (200, 200, 200))] * 2)
        key = tuple(map(tuple, np.round(np.array(segments), 2).reshape(-1, 6))) if segments else ()
        if key == self._messages_key:
            return
        self._messages_key = key
        if not segments:
            if self._messages_node is not None:
                self._messages_node.visible = False
            return
        pts = np.array(segments, dtype=np.float32)
        cols = np.array(colours, dtype=np.uint8)
        # re-created rather than updated: points and colours must change together
        if self._messages_node is not None:
            self._messages_node.remove()
        self._messages_node = self.server.scene.add_line_segments(
            "/overlays/messages", pts, cols, thickness=MESSAGE_THICKNESS)


def role_label(number: int, debug) -> str:
    """"3 goalie · Dive/DiveLeft · track_ball": jersey, role, state (sub-state), head action;
    a field player's striker claim (the team behaviour's `claims` decision value) follows the
    role: "2 striker [claims] · ...", and one that does not claim names the striker it
    believes in: "4 supporter [striker 2] · ..." (two claims at once show as two [claims])."""
    state = debug.behaviour_state or "?"
    if debug.sub_state:
        state = f"{state}/{debug.sub_state}"
    text = f"{number} {debug.role or '?'}{claim_tag(number, debug.decision)} · {state}"
    return f"{text} · {debug.head_action}" if debug.head_action else text


def claim_tag(number: int, decision: dict) -> str:
    """" [claims]", " [striker N]" or "" (no claim values: the goalie, other behaviours)."""
    if not decision or "claims" not in decision:
        return ""
    if decision.get("claims"):
        return " [claims]"
    striker = decision.get("striker")
    if isinstance(striker, int) and striker > 0 and striker != number:
        return f" [striker {striker}]"
    return ""
