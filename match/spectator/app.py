"""The spectator page: one viser server with the world scene, overlays, scoreboard and
controls (pause/resume, playback speed, camera presets, overlay switches, and in replay
a timeline to seek). Live and replay feed it Snapshots; it never waits on the match."""
from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import viser

from match.recording.schemas import MatchInfo
from match.spectator.camera import CAMERA_PRESETS, camera_pose
from match.spectator.overlays import OVERLAY_LABELS, OVERLAYS, Overlays
from match.spectator.scene import SceneParams, WorldScene
from match.spectator.scoreboard import Scoreboard
from match.spectator.state import Snapshot

SPEEDS = ("0.25", "0.5", "1", "2", "4", "8")
TIMELINE_STEP = 0.05      # s
TIMELINE_UPDATE_EVERY = 0.2   # s of wall time between programmatic slider moves


@dataclass(frozen=True)
class SpectatorParams:
    host: str = "127.0.0.1"     # loopback only unless the user asks (--listen)
    port: int = 8080
    title: str = "SPL match"


class Spectator:
    def __init__(self, model: mujoco.MjModel, info: MatchInfo | None,
                 params: SpectatorParams = SpectatorParams(),
                 timeline: tuple[float, float] | None = None) -> None:
        self.info = info
        self.params = params
        self.server = viser.ViserServer(host=params.host, port=params.port, label=params.title,
                                        verbose=False)
        self.server.gui.configure_theme(control_width="large", show_share_button=False,
                                        show_logo=False)
        self.server.gui.main_panel.dock_right()   # the scoreboard beside the pitch, not over it
        colours = tuple(t.color for t in sorted(info.teams, key=lambda t: t.index)) \
            if info is not None and len(info.teams) == 2 else ("blue", "red")
        self.field_length = info.field_length_m if info else 9.0
        self.field_width = info.field_width_m if info else 6.0
        self.scene = WorldScene(self.server, model, SceneParams(team_colours=colours))  # type: ignore[arg-type]
        self.overlays = Overlays(self.server, self.scene)
        self.scoreboard = Scoreboard(self.server, info)
        self.paused = False
        self.speed = 1.0
        self.camera_preset = "broadcast"
        self.follow_robot: tuple[int, int] | None = None
        self.on_seek: Callable[[float], None] | None = None
        self.last_snapshot: Snapshot | None = None
        self._lock = threading.Lock()
        self._last_slider_move = 0.0
        self._build_controls(timeline)
        pos, look = camera_pose("broadcast", self.field_length, self.field_width)
        self.server.initial_camera.position = pos
        self.server.initial_camera.look_at = look
        self.server.initial_camera.up = (0.0, 0.0, 1.0)
        self.server.on_client_connect(lambda client: self._apply_camera(force=True))

    @property
    def url(self) -> str:
        return f"http://localhost:{self.server.get_port()}"

    # ------------------------------------------------------------------ controls
    def _robot_names(self) -> list[str]:
        return [f"t{r.team}p{r.number}" for r in self.scene.layout.robots]

    def _build_controls(self, timeline: tuple[float, float] | None) -> None:
        gui = self.server.gui
        with gui.add_folder("Playback", order=1):
            self.pause_button = gui.add_button("Pause", icon=None)
            self.pause_button.on_click(lambda _: self.set_paused(not self.paused))
            self.speed_dropdown = gui.add_dropdown("Speed", SPEEDS, initial_value="1",
                                                   visible=timeline is not None)
            self.speed_dropdown.on_update(lambda _: setattr(self, "speed", float(self.speed_dropdown.value)))
            self.timeline_slider = None
            if timeline is not None:
                start, end = timeline
                self.timeline_slider = gui.add_slider(
                    "Time (s)", min=round(start, 2), max=max(round(end, 2), round(start, 2) + TIMELINE_STEP),
                    step=TIMELINE_STEP, initial_value=round(start, 2))
                self.timeline_slider.on_update(self._slider_moved)
        robots = self._robot_names()
        with gui.add_folder("Camera", order=2):
            self.camera_dropdown = gui.add_dropdown("View", CAMERA_PRESETS, initial_value="broadcast")
            self.camera_dropdown.on_update(lambda _: self.set_camera(self.camera_dropdown.value))
            self.robot_dropdown = gui.add_dropdown("Robot", robots or ["none"],
                                                   initial_value=(robots or ["none"])[0])
            self.robot_dropdown.on_update(lambda _: self.set_camera(self.camera_preset))
        with gui.add_folder("Overlays", order=3, expand_by_default=False):
            self.overlay_target = gui.add_dropdown("Robots", ["all"] + robots, initial_value="all")
            self.overlay_target.on_update(lambda _: self._set_overlay_target(self.overlay_target.value))
            self.overlay_boxes = {}
            for name in OVERLAYS:
                box = gui.add_checkbox(OVERLAY_LABELS[name], self.overlays.params.enabled[name])
                box.on_update(lambda ev, n=name: self._toggle_overlay(n, ev.target.value))
                self.overlay_boxes[name] = box

    def _set_overlay_target(self, value: str) -> None:
        self.overlays.robot_filter = None if value == "all" else self._parse_robot(value)
        self._redraw()

    def _toggle_overlay(self, name: str, on: bool) -> None:
        self.overlays.set_enabled(name, bool(on))
        self._redraw()

    @staticmethod
    def _parse_robot(name: str) -> tuple[int, int] | None:
        if not name.startswith("t") or "p" not in name:
            return None
        team, number = name[1:].split("p", 1)
        return int(team), int(number)

    def set_paused(self, paused: bool) -> None:
        self.paused = paused
        self.pause_button.label = "Resume" if paused else "Pause"

    def set_speed(self, speed: float) -> None:
        self.speed = float(speed)

    def set_camera(self, preset: str) -> None:
        camera_pose(preset, self.field_length, self.field_width)  # validates the name
        self.camera_preset = preset
        self.camera_dropdown.value = preset   # a no-op when the dropdown chose it
        self.follow_robot = self._parse_robot(self.robot_dropdown.value)
        self._apply_camera(force=True)

    def _slider_moved(self, event) -> None:
        if event.client is None:      # our own playback moved it: not a seek
            return
        if self.on_seek is not None:
            self.on_seek(float(self.timeline_slider.value))  # type: ignore[union-attr]

    def move_slider(self, t: float, now: float, force: bool = False) -> None:
        """Show playback progress on the timeline (throttled; never triggers a seek)."""
        if self.timeline_slider is None:
            return
        if force or now - self._last_slider_move >= TIMELINE_UPDATE_EVERY:
            self._last_slider_move = now
            self.timeline_slider.value = round(t / TIMELINE_STEP) * TIMELINE_STEP

    # ------------------------------------------------------------------ drawing
    def _apply_camera(self, force: bool = False) -> None:
        follow = self.camera_preset.startswith("follow")
        if not (force or follow):
            return
        snap = self.last_snapshot
        ball_xy = robot_pose = None
        if snap is not None and snap.world is not None:
            ball_xy = snap.world.ball_position[:2]
            for r in snap.world.robots:
                if (r.team, r.number) == self.follow_robot:
                    robot_pose = r.pose_field
        pos, look = camera_pose(self.camera_preset, self.field_length, self.field_width,
                                ball_xy=ball_xy, robot_pose=robot_pose)
        for client in self.server.get_clients().values():
            with client.atomic():
                client.camera.up_direction = (0.0, 0.0, 1.0)
                client.camera.position = pos
                client.camera.look_at = look

    def _redraw(self) -> None:
        if self.last_snapshot is not None:
            self.show(self.last_snapshot)

    def show(self, snap: Snapshot) -> None:
        """Draw one snapshot (called by the playback or live loop, and on redraws)."""
        with self._lock:
            self.last_snapshot = snap
            if snap.world is not None:
                self.scene.show(snap.world)
            self.overlays.show(snap)
            self.scoreboard.show(snap)
            self._apply_camera()

    def stop(self) -> None:
        self.server.stop()
