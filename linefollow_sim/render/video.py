"""``run.mp4``: a top-down film of the run, drawn from the log after the run.

H.264 in yuv420p (plays in browsers) through the ffmpeg that imageio-ffmpeg ships. Frames
come at a fixed rate of simulated time: ``speed`` simulated seconds per video second at
``fps`` frames per video second. Each frame: the floor, the true trail so far (by stage),
the robot to scale (chassis, wheels, the IR sensors lit by their readings), the robot's map
as it grows, and a heads-up line (stage, phase, sim time, points mapped).
"""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np

from linefollow_sim.render.png import Canvas, draw_maze_marks, stage_bgr
from linefollow_sim.sim.runlog import RunLog
from linefollow_sim.track.model import Maze

FONT = cv2.FONT_HERSHEY_SIMPLEX
MAX_SIDE_PX = 720
CHASSIS_RADIUS_M = 0.0485  # 3pi+: 97 mm across


def _even(n: int) -> int:
    return n + (n % 16 and 16 - n % 16)


def _map_timeline(
    report: dict,
) -> tuple[list[tuple[float, float]], list[float], list[tuple[int, int, float]]]:
    """Map points (maze frame, m), the time each first appears, and edges with their time."""
    m = report.get("map")
    if not m:
        return [], [], []
    pos = [(p["x"] / 100, p["y"] / 100) for p in m["points"]]
    events = report["explore"].get("junctions", []) + (report.get("return") or {}).get(
        "junctions", []
    )
    times = [0.0] + [e["t_s"] for e in events]
    first = [math.inf] * len(pos)
    edges = []
    points = report["explore"]["points"]
    for k, pid in enumerate(points):
        t = times[k] if k < len(times) else math.inf
        first[pid] = min(first[pid], t)
        if k:
            edges.append((points[k - 1], pid, t))
    return pos, first, edges


class _Film:
    """The film's layers and the robot's true figures; :meth:`frame` draws one frame."""

    HUD_PX = 28  # the heads-up band above the floor

    def __init__(self, maze: Maze, floor, log: RunLog, report: dict) -> None:  # noqa: ANN001
        self.maze, self.log = maze, log
        self.canvas = canvas = Canvas(floor, MAX_SIDE_PX)
        h, w = canvas.image.shape[:2]
        self.size = (_even(w), _even(h + self.HUD_PX))
        base = np.full((self.size[1], self.size[0], 3), 255, np.uint8)
        draw_maze_marks(canvas, maze, 2)
        base[self.HUD_PX : self.HUD_PX + h, :w] = canvas.image
        self.trail = base.copy()  # the persistent layer: the trail and the map so far
        self.scale_px = canvas.scale / floor.resolution_m  # pixels per metre
        self.pos, self.first, self.edges = _map_timeline(report)
        self.edges.sort(key=lambda e: e[2])
        self.order = sorted(range(len(self.pos)), key=lambda k: self.first[k])
        body = report["robot_truth"]  # the simulated robot as it truly is
        count = log.sensor_count
        self.lateral = [
            body["sensor_lateral_m"] + ((count - 1) / 2 - i) * body["sensor_pitch_m"]
            for i in range(count)
        ]
        self.forward = body["sensor_offset_m"]
        self.half_b = body["wheel_base_m"] / 2
        self.wheel_r = (body["left_wheel_diameter_m"] + body["right_wheel_diameter_m"]) / 4
        self.i = self.drawn = self.next_edge = self.next_point = 0

    def to_px(self, x: float, y: float) -> tuple[int, int]:
        col, row = self.canvas.pt(x, y)
        return col, row + self.HUD_PX  # below the heads-up band

    def _extend_trail(self) -> None:
        """The persistent trail up to the current row, coloured by stage."""
        log = self.log
        while self.drawn < self.i:
            a, b = self.drawn, self.drawn + 1
            if math.hypot(log.x_m[b] - log.x_m[a], log.y_m[b] - log.y_m[a]) < 0.05:
                colour = stage_bgr(log.stages[int(log.stage[a])])
                pa, pb = self.to_px(log.x_m[a], log.y_m[a]), self.to_px(log.x_m[b], log.y_m[b])
                cv2.line(self.trail, pa, pb, colour, 2, cv2.LINE_AA)
            self.drawn += 1

    def _grow_map(self, t: float) -> None:
        """The map's edges and points that appeared by ``t``, on the persistent layer."""
        edges, pos = self.edges, self.pos
        while self.next_edge < len(edges) and edges[self.next_edge][2] <= t:
            a, b, _ = edges[self.next_edge]
            if a != b:
                pa, pb = self.to_px(*pos[a]), self.to_px(*pos[b])
                cv2.line(self.trail, pa, pb, (60, 180, 60), 1, cv2.LINE_AA)
            self.next_edge += 1
        order = self.order
        while self.next_point < len(order) and self.first[order[self.next_point]] <= t:
            centre = self.to_px(*pos[order[self.next_point]])
            cv2.circle(self.trail, centre, 3, (40, 160, 40), -1, cv2.LINE_AA)
            self.next_point += 1

    def _draw_robot(self, frame: np.ndarray) -> None:
        """The robot to scale at the current row: chassis, wheels, sensors lit."""
        log, i = self.log, self.i
        x, y, hd = float(log.x_m[i]), float(log.y_m[i]), float(log.heading_rad[i])
        c, s = math.cos(hd), math.sin(hd)
        radius = max(3, round(CHASSIS_RADIUS_M * self.scale_px))
        cv2.circle(frame, self.to_px(x, y), radius, (90, 90, 90), 2, cv2.LINE_AA)
        wheel_r = self.wheel_r
        for side in (1, -1):  # wheels: 32 x 7 mm rectangles on the axle
            wx, wy = x - side * self.half_b * s, y + side * self.half_b * c
            corners = [
                (wx + dx * wheel_r * c - dy * 0.0035 * s, wy + dx * wheel_r * s + dy * 0.0035 * c)
                for dx, dy in ((1, 1), (1, -1), (-1, -1), (-1, 1))
            ]
            poly = np.array([self.to_px(*p) for p in corners], np.int32)
            cv2.fillConvexPoly(frame, poly, (30, 30, 30))
        raw = log.ir_raw[i]
        for k, lat in enumerate(self.lateral):
            sx = x + self.forward * c - lat * s
            sy = y + self.forward * s + lat * c
            lit = min(1.0, max(0.0, (int(raw[k]) - 150) / 700))  # dark reads high
            cv2.circle(frame, self.to_px(sx, sy), 3, (40, 40, int(80 + 175 * lit)), -1, cv2.LINE_AA)

    def frame(self, t: float) -> np.ndarray:
        """The frame at simulated time ``t`` (BGR)."""
        log = self.log
        n = len(log)
        while self.i + 1 < n and log.t_s[self.i + 1] <= t:
            self.i += 1
        self._extend_trail()
        self._grow_map(t)
        frame = self.trail.copy()
        if n:
            self._draw_robot(frame)
        stage = log.stages[int(log.stage[self.i])] if n else "explore"
        phase = log.phases[int(log.phase[self.i])] if n else ""
        text = (
            f"{self.maze.name}   {stage} / {phase}   t = {t:6.2f} s   "
            f"points mapped: {self.next_point}"
        )
        cv2.putText(frame, text, (8, 19), FONT, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
        return frame


def render_run_video(
    path: Path,
    maze: Maze,
    floor,  # noqa: ANN001
    log: RunLog,
    report: dict,
    speed: float = 4.0,
    fps: int = 20,
) -> int:
    """Write the film; return the number of frames."""
    import imageio_ffmpeg  # only when a video is asked for

    film = _Film(maze, floor, log, report)
    n = len(log)
    t_end = float(log.t_s[-1]) if n else 0.0
    frames = max(1, int(t_end / speed * fps) + 1)
    path.parent.mkdir(parents=True, exist_ok=True)
    writer = imageio_ffmpeg.write_frames(
        str(path),
        film.size,
        fps=fps,
        codec="libx264",
        pix_fmt_out="yuv420p",
        macro_block_size=1,
        quality=6,
        ffmpeg_log_level="error",
        output_params=["-preset", "ultrafast", "-tune", "animation"],
    )
    writer.send(None)
    for f in range(frames):
        frame = film.frame(f * speed / fps)
        writer.send(cv2.cvtColor(frame, cv2.COLOR_BGR2RGB).tobytes())
    writer.close()
    return frames
