"""``run.png``: the floor, the true trajectory by stage, and the robot's map over the maze.

Drawn with OpenCV from the Floor, the Maze, the RunLog and the report only. The true
trajectory is coloured by stage (exploration blue, return orange, fast run red, fading
from light to dark with time); the robot's map (its points and edges, moved into the
maze's frame) is drawn in green over the true maze, each point joined to the maze point it
was matched to and labelled with its error. A race (the report has ``race``) is coloured
by lap instead, the start/finish line drawn where the race official (``sim/race.py``)
has it. A legend band above the floor says what every colour is.
"""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np

from linefollow_sim.sim.race import LINE_HALF_WIDTH_M
from linefollow_sim.sim.runlog import RunLog
from linefollow_sim.track.model import Maze
from linefollow_sim.track.raster import Floor

MAX_SIDE_PX = 1600  # large mazes are drawn smaller
FONT = cv2.FONT_HERSHEY_SIMPLEX
STAGE_BGR = {"explore": (200, 110, 20), "return": (20, 140, 240), "fast": (40, 40, 210)}
OTHER_STAGE_BGR = (120, 60, 160)  # a firmware's own stage names
STAGE_LABEL = {"explore": "explore", "return": "return", "fast": "fast run"}
# Laps of a race, one colour each (BGR); the run up to the first crossing and anything
# after the last lap in grey.
LAP_BGR = (
    (180, 119, 31),
    (14, 127, 255),
    (44, 160, 44),
    (40, 39, 214),
    (189, 103, 148),
    (75, 86, 140),
    (194, 119, 227),
    (34, 189, 188),
    (207, 190, 23),
)
OFF_LAP_BGR = (150, 150, 150)
MAP_BGR = (40, 160, 40)
START_BGR = (40, 170, 40)
END_ZONE_BGR = (40, 40, 220)
BOX_BGR = {"start": (40, 170, 40), "stop": (40, 40, 220)}  # the contest's boxes
FAILURE_BGR = (30, 30, 220)


def stage_bgr(stage: str) -> tuple[int, int, int]:
    return STAGE_BGR.get(stage, OTHER_STAGE_BGR)


class Canvas:
    """The floor as a BGR image and the world -> pixel transform of that image."""

    def __init__(self, floor: Floor, max_side_px: int = MAX_SIDE_PX) -> None:
        img = (np.clip(floor.image, 0, 1) * 255).astype(np.uint8)
        img = (img.astype(np.float32) * 0.75 + 50).astype(np.uint8)  # grey floor, dark tape
        rows, cols = img.shape
        self.scale = min(1.0, max_side_px / max(rows, cols))
        if self.scale < 1.0:
            size = (round(cols * self.scale), round(rows * self.scale))
            img = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
        self.image = cv2.cvtColor(img, cv2.COLOR_GRAY2BGR)
        self.floor = floor

    def px(self, x: np.ndarray | float, y: np.ndarray | float) -> np.ndarray:
        """Integer pixel coordinates (col, row) of world points (arrays)."""
        col, row = self.floor.world_to_pixel(np.asarray(x), np.asarray(y))
        return np.round(np.stack([col * self.scale, row * self.scale], axis=-1)).astype(np.int32)

    def pt(self, x: float, y: float) -> tuple[int, int]:
        """Integer pixel coordinates of one world point (plain floats: no numpy per point)."""
        col, row = self.floor.world_to_pixel(x, y)
        return round(col * self.scale), round(row * self.scale)


def _label(
    img: np.ndarray, text: str, org: tuple[int, int], colour=(110, 40, 20), size=0.5
) -> None:
    cv2.putText(img, text, org, FONT, size, (255, 255, 255), 4, cv2.LINE_AA)  # halo
    cv2.putText(img, text, org, FONT, size, colour, 1, cv2.LINE_AA)


def draw_maze_marks(canvas: Canvas, maze: Maze, thick: int) -> None:
    """Point names, the start circle and the end-zone square."""
    img = canvas.image
    start_r = max(8, round(25 * canvas.scale))
    for name, (x, y) in maze.points.items():
        cx, cy = canvas.pt(x, y)
        gap = start_r + 4 if name == maze.start else 8  # the start's name clears its circle
        _label(img, name, (cx + gap, cy - gap))
    sx, sy = maze.points[maze.start]
    cv2.circle(img, canvas.pt(sx, sy), start_r, START_BGR, thick, cv2.LINE_AA)
    draw_boxes(canvas, maze, thick)
    gx, gy = maze.points[maze.goal]
    half = maze.end_zone_size_m / 2
    if half > 0 and maze.stop_box is None:  # a stop box takes the end zone's place
        cv2.rectangle(
            img,
            canvas.pt(gx - half, gy + half),
            canvas.pt(gx + half, gy - half),
            END_ZONE_BGR,
            thick,
        )


def draw_boxes(canvas: Canvas, maze: Maze, thick: int) -> None:
    """A contest floor's start and stop boxes: their outlines (over the tape's centre
    lines) in green and red, each labelled."""
    for box in maze.boxes:
        pts = np.array([canvas.pt(x, y) for x, y in box.corners()], np.int32)
        colour = BOX_BGR.get(box.role, (0, 0, 0))
        cv2.polylines(canvas.image, [pts], True, colour, max(1, thick - 1), cv2.LINE_AA)
        x, y = box.world(-box.length_m / 2, box.width_m / 2)
        cx, cy = canvas.pt(x, y)
        _label(canvas.image, f"{box.role} box", (cx + 4, cy - 6), colour)


def draw_start_arrow(canvas: Canvas, maze: Maze, thick: int) -> None:
    """The start heading: an arrow 8 cm long from the start point."""
    x, y, h = maze.start_pose()
    tip = canvas.pt(x + 0.08 * math.cos(h), y + 0.08 * math.sin(h))
    cv2.arrowedLine(canvas.image, canvas.pt(x, y), tip, START_BGR, thick, cv2.LINE_AA, 0, 0.3)


def finish_line_m(maze: Maze) -> tuple[tuple[float, float], tuple[float, float]]:
    """The race's start/finish line (world m): through the goal point, across the finish
    heading, as far either side as the race official looks (``LINE_HALF_WIDTH_M``)."""
    fx, fy = maze.points[maze.goal]
    heading = maze.finish_heading_rad
    if heading is None:
        heading = maze.start_pose()[2]
    nx, ny = -math.sin(heading), math.cos(heading)  # across the direction of travel
    h = LINE_HALF_WIDTH_M
    return (fx - h * nx, fy - h * ny), (fx + h * nx, fy + h * ny)


def draw_finish_line(canvas: Canvas, maze: Maze, thick: int) -> None:
    """The start/finish line: black and white dashes, with an arrow for the race's way."""
    (ax, ay), (bx, by) = finish_line_m(maze)
    n = 8
    for k in range(n):
        p = canvas.pt(ax + (bx - ax) * k / n, ay + (by - ay) * k / n)
        q = canvas.pt(ax + (bx - ax) * (k + 1) / n, ay + (by - ay) * (k + 1) / n)
        colour = (0, 0, 0) if k % 2 == 0 else (255, 255, 255)
        cv2.line(canvas.image, p, q, colour, thick + 1, cv2.LINE_AA)
    fx, fy = maze.points[maze.goal]
    heading = maze.finish_heading_rad
    if heading is None:
        heading = maze.start_pose()[2]
    tip = canvas.pt(fx + 0.06 * math.cos(heading), fy + 0.06 * math.sin(heading))
    cv2.arrowedLine(canvas.image, canvas.pt(fx, fy), tip, (0, 0, 0), thick, cv2.LINE_AA)
    _label(canvas.image, "finish", canvas.pt(bx, by), (0, 0, 0), 0.5)


def lap_bgr(lap: int) -> tuple[int, int, int]:
    """Lap 1, 2, ...: its colour; lap 0 (to the first crossing) and -1 (after the race)
    grey."""
    return LAP_BGR[(lap - 1) % len(LAP_BGR)] if lap > 0 else OFF_LAP_BGR


def lap_crossings_s(race: dict) -> list[float]:
    """The times of the finish-line crossings that bound the timed laps."""
    first = race.get("first_crossing_s")
    if first is None:
        return []
    times = [float(first)]
    for lap_s in race.get("lap_times_s") or []:
        times.append(times[-1] + float(lap_s))
    return times


def lap_of_rows(t_s: np.ndarray, race: dict) -> np.ndarray:
    """Per log row, the lap it belongs to: 1.. for the timed laps, 0 before the first
    crossing, -1 after the last lap's."""
    crossings = lap_crossings_s(race)
    if not crossings:
        return np.zeros(len(t_s), np.int64)
    laps = np.searchsorted(np.asarray(crossings), t_s, side="right").astype(np.int64)
    laps[laps >= len(crossings)] = -1 if len(crossings) > 1 else 0
    return laps


def draw_trajectory(
    canvas: Canvas, log: RunLog, thick: int, upto: int | None = None, race: dict | None = None
) -> None:
    """The true trail, by stage (by lap for a ``race``: the report's), light (early) to
    dark (late)."""
    n = len(log) if upto is None else upto
    if n < 2:
        return
    pts = canvas.px(log.x_m[:n], log.y_m[:n])
    stages = log.stage[:n]
    t = log.t_s[:n]
    laps = lap_of_rows(t, race) if race is not None else None
    n_laps = len((race or {}).get("lap_times_s") or [])
    span = max(float(t[-1] - t[0]), 1e-9)
    jumps = np.hypot(np.diff(log.x_m[:n]), np.diff(log.y_m[:n])) > 0.05  # put back on the start
    for i in range(n - 1):
        if jumps[i]:
            continue
        width = thick
        if laps is not None:
            base = np.array(lap_bgr(int(laps[i])), dtype=np.float32)
            fade = 1.0  # each lap has its own colour: no fading needed
            # Laps run over each other: each is drawn thinner than the one before, so the
            # earlier ones still show as a border around the later ones.
            if laps[i] > 0:
                width = thick + 2 * (n_laps - int(laps[i]))
        else:
            base = np.array(stage_bgr(log.stages[int(stages[i])]), dtype=np.float32)
            fade = 0.45 + 0.55 * float(t[i] - t[0]) / span  # 0.45 .. 1: lighter early
        colour = tuple(int(v) for v in 255 - (255 - base) * fade)
        cv2.line(canvas.image, tuple(pts[i]), tuple(pts[i + 1]), colour, width, cv2.LINE_AA)


def draw_map(canvas: Canvas, maze: Maze, report: dict, thick: int, labels: bool = True) -> None:
    """The robot's map in green, each point tied to its true point with its error."""
    m = report.get("map")
    if not m:
        return
    img = canvas.image
    pos = {p["id"]: (p["x"] / 100, p["y"] / 100) for p in m["points"]}
    for a, b, _ in m["edges"]:
        cv2.line(
            img,
            canvas.pt(*pos[a]),
            canvas.pt(*pos[b]),
            (60, 180, 60),
            max(1, thick // 2),
            cv2.LINE_AA,
        )
    matches = (report.get("truth") or {}).get("matches", {})
    for pid, (x, y) in pos.items():
        p = canvas.pt(x, y)
        cv2.circle(img, p, max(3, thick + 1), MAP_BGR, -1, cv2.LINE_AA)
        name = matches.get(str(pid))
        if name and labels:
            tx, ty = maze.points[name]
            err_cm = ((tx - x) ** 2 + (ty - y) ** 2) ** 0.5 * 100
            cv2.line(img, p, canvas.pt(tx, ty), (0, 0, 0), 1, cv2.LINE_AA)
            _label(img, f"{err_cm:.1f}", (p[0] + 6, p[1] + 16), (0, 90, 0), 0.42)


def draw_end(canvas: Canvas, end: dict, thick: int) -> None:
    """Where a failed run ended: a red cross at the true pose, a heading tick, and why."""
    img = canvas.image
    x, y = end["x_cm"] / 100, end["y_cm"] / 100
    c = canvas.pt(x, y)
    r = max(7, round(18 * canvas.scale))
    red = FAILURE_BGR
    cv2.line(img, (c[0] - r, c[1] - r), (c[0] + r, c[1] + r), red, thick + 1, cv2.LINE_AA)
    cv2.line(img, (c[0] - r, c[1] + r), (c[0] + r, c[1] - r), red, thick + 1, cv2.LINE_AA)
    h = math.radians(end["heading_deg"])
    tip = canvas.pt(x + 0.05 * math.cos(h), y + 0.05 * math.sin(h))
    cv2.arrowedLine(img, c, tip, red, max(1, thick - 1), cv2.LINE_AA, tipLength=0.3)
    why = end["status"] + (": " + end["reason"] if end["reason"] else "")
    if len(why) > 70:
        why = why[:67] + "..."
    when = f"t = {end['t_s']:.1f} s"
    if end["edge"]:
        when += f", edge {end['edge'][0]}-{end['edge'][1]}"
    width = max(cv2.getTextSize(t, FONT, 0.5, 1)[0][0] for t in (why, when))
    lx = c[0] + r + 4
    if lx + width > img.shape[1] - 4:  # no room on the right: write it on the left
        lx = max(2, c[0] - r - 4 - width)
    ly = c[1] - r - 22 if c[1] - r - 22 > 16 else c[1] + r + 16
    _label(img, why, (lx, ly), red, 0.5)
    _label(img, when, (lx, ly + 18), red, 0.45)


def run_title(report: dict) -> str:
    """The title line of a run's picture, from its report."""
    return (
        f"{report['maze']}  seed {report['seed']}  {report['follower'] or ''}  "
        f"{report['algorithm']}  {report['status']}  {report['sim_time_s']:.1f} s  "
        f"{report['explore']['distance_cm']:.0f} cm"
    )


STAGE_TIME_KEY = {"explore": "explore", "return": "return", "fast": "fast_run"}


def legend_items(log: RunLog, report: dict | None, maze: Maze) -> list[tuple[str, tuple, str]]:
    """What the picture's colours are: (kind, BGR, text) with kind one of line, dot,
    circle, square, cross, finish, text (a note without a glyph). A race lists its laps
    with their times; other runs their stages with theirs."""
    items: list[tuple[str, tuple, str]] = []
    race = (report or {}).get("race")
    if race is not None and len(log):
        laps = set(np.unique(lap_of_rows(log.t_s, race)).tolist())
        if 0 in laps:
            items.append(("line", lap_bgr(0), "to the first crossing"))
        for k, lap_s in enumerate(race.get("lap_times_s") or [], start=1):
            best = (
                " (best)"
                if lap_s == race.get("best_lap_s") and len(race["lap_times_s"]) > 1
                else ""
            )
            items.append(("line", lap_bgr(k), f"lap {k}: {lap_s:.2f} s{best}"))
        if -1 in laps:
            items.append(("line", lap_bgr(-1), "after the last lap"))
        items.append(("finish", (0, 0, 0), "start/finish line"))
    elif len(log):
        present = {log.stages[int(v)] for v in np.unique(log.stage)}
        for stage in log.stages:
            if stage not in present:
                continue
            text = STAGE_LABEL.get(stage, stage)
            if stage == "explore" and (report or {}).get("algorithm") == "follow":
                text = "follow"  # the whole run: a contest floor's line, start to stop box
            part = (report or {}).get(STAGE_TIME_KEY.get(stage, ""))
            if isinstance(part, dict) and part.get("sim_time_s") is not None:
                text += f": {part['sim_time_s']:.1f} s"
            items.append(("line", stage_bgr(stage), text))
        if items:
            items.append(("text", (0, 0, 0), "(each trail light early, dark late)"))
    if report and report.get("map"):
        items.append(("dot", MAP_BGR, "robot's map (error, cm)"))
    items.append(("circle", START_BGR, "start"))
    for box in maze.boxes:
        items.append(("square", BOX_BGR.get(box.role, (0, 0, 0)), f"{box.role} box"))
    if maze.end_zone_size_m > 0 and maze.stop_box is None:
        items.append(("square", END_ZONE_BGR, "end zone"))
    if report and report.get("status") != "ok" and report.get("end"):
        items.append(("cross", FAILURE_BGR, "where it ended"))
    return items


def _legend_glyph(band: np.ndarray, kind: str, bgr: tuple, x: int, y: int) -> None:
    if kind == "text":
        return
    if kind == "line":
        cv2.line(band, (x, y), (x + 30, y), bgr, 4, cv2.LINE_AA)
    elif kind == "dot":
        cv2.circle(band, (x + 15, y), 5, bgr, -1, cv2.LINE_AA)
    elif kind == "circle":
        cv2.circle(band, (x + 15, y), 7, bgr, 2, cv2.LINE_AA)
    elif kind == "square":
        cv2.rectangle(band, (x + 8, y - 7), (x + 22, y + 7), bgr, 2)
    elif kind == "cross":
        cv2.line(band, (x + 9, y - 6), (x + 21, y + 6), bgr, 2, cv2.LINE_AA)
        cv2.line(band, (x + 9, y + 6), (x + 21, y - 6), bgr, 2, cv2.LINE_AA)
    else:  # finish: black and white dashes
        for k in range(4):
            colour = (0, 0, 0) if k % 2 == 0 else (160, 160, 160)
            cv2.line(band, (x + 8 * k, y), (x + 8 * k + 8, y), colour, 5)


def legend_band(title: str, items: list[tuple[str, tuple, str]], width: int) -> np.ndarray:
    """The title line and the legend below it, wrapped onto as many rows as it needs."""
    rows: list[list[tuple[int, tuple[str, tuple, str]]]] = [[]]
    x = 10
    for item in items:
        glyph = 0 if item[0] == "text" else 38
        w = glyph + 6 + cv2.getTextSize(item[2], FONT, 0.45, 1)[0][0]
        if x + w > width - 10 and rows[-1]:
            rows.append([])
            x = 10
        rows[-1].append((x, item))
        x += w + 16
    band = np.full((36 + 22 * len(rows), width, 3), 255, np.uint8)
    cv2.putText(band, title, (10, 22), FONT, 0.55, (0, 0, 0), 1, cv2.LINE_AA)
    for r, row in enumerate(rows):
        y = 40 + 22 * r
        for x, (kind, bgr, text) in row:
            _legend_glyph(band, kind, bgr, x, y)
            tx = x if kind == "text" else x + 38
            cv2.putText(band, text, (tx, y + 5), FONT, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    return band


def run_image(
    maze: Maze, floor: Floor, log: RunLog, title: str, report: dict | None = None
) -> np.ndarray:
    """The run drawn as a BGR image (see the module docstring)."""
    canvas = Canvas(floor)
    thick = max(2, round(3 * canvas.scale))
    race = (report or {}).get("race")
    draw_trajectory(canvas, log, thick, race=race)
    if report:
        draw_map(canvas, maze, report, thick)
    draw_maze_marks(canvas, maze, thick)
    if race is not None:
        draw_finish_line(canvas, maze, thick)
    if report and report.get("status") != "ok" and report.get("end"):
        draw_end(canvas, report["end"], thick)
    band = legend_band(title, legend_items(log, report, maze), canvas.image.shape[1])
    return np.vstack([band, canvas.image])


def run_png_bytes(
    maze: Maze, floor: Floor, log: RunLog, title: str, report: dict | None = None
) -> bytes:
    """The run drawn and encoded as PNG (for a worker to hand back)."""
    ok, data = cv2.imencode(".png", run_image(maze, floor, log, title, report))
    if not ok:
        raise OSError("could not encode the run as PNG")
    return bytes(data)


def render_run_png(
    path: Path, maze: Maze, floor: Floor, log: RunLog, title: str, report: dict | None = None
) -> None:
    """Draw the run and write it as PNG to ``path``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), run_image(maze, floor, log, title, report)):
        raise OSError(f"could not write {path}")


def draw_grid(canvas: Canvas, maze: Maze, step_m: float = 0.1) -> None:
    """A light grid every ``step_m`` (10 cm), labelled in cm at the image's edges."""
    img = canvas.image
    x_lo, y_lo, x_hi, y_hi = canvas.floor.extent_m
    rows, cols = img.shape[:2]
    first_x = math.ceil(x_lo / step_m)
    for i in range(first_x, math.floor(x_hi / step_m) + 1):
        c, _ = canvas.pt(i * step_m, y_hi)
        cv2.line(img, (c, 0), (c, rows - 1), (205, 205, 205), 1)
        _label(img, f"{i * step_m * 100:.0f}", (c + 2, rows - 6), (90, 90, 90), 0.38)
    for j in range(math.ceil(y_lo / step_m), math.floor(y_hi / step_m) + 1):
        _, r = canvas.pt(x_lo, j * step_m)
        cv2.line(img, (0, r), (cols - 1, r), (205, 205, 205), 1)
        _label(img, f"{j * step_m * 100:.0f}", (3, r - 3), (90, 90, 90), 0.38)


def render_maze_png(path: Path, maze: Maze, floor: Floor, title: str) -> None:
    """The floor as rasterised for the sensors (tape dark on a grey floor), a 10 cm grid
    labelled in cm, the point names, the start circle and heading arrow, the end-zone
    square (or a contest's start and stop boxes) and a race's start/finish line."""
    canvas = Canvas(floor)
    thick = max(2, round(3 * canvas.scale))
    draw_grid(canvas, maze)
    # The grid goes under the tape: redraw the tape (dark, or a white line) on top.
    tape = cv2.resize(floor.coverage, canvas.image.shape[1::-1], interpolation=cv2.INTER_AREA)
    dark = tape > 127
    canvas.image[dark] = np.uint8(np.clip(floor.tape_reflectance, 0, 1) * 255 * 0.75 + 50)
    draw_maze_marks(canvas, maze, thick)
    draw_start_arrow(canvas, maze, thick)
    if maze.laps:
        draw_finish_line(canvas, maze, thick)
    w = canvas.image.shape[1]
    band = np.full((34, w, 3), 255, np.uint8)
    cv2.putText(band, title, (10, 22), FONT, 0.55, (0, 0, 0), 1, cv2.LINE_AA)
    out = np.vstack([band, canvas.image])
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), out):
        raise OSError(f"could not write {path}")


def write_floor_png(path: Path, floor: Floor) -> None:
    """The floor raster as it is, one pixel per raster cell: tape coverage as darkness
    (255 white floor, 0 full tape), no marks. Greyscale PNG."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), 255 - floor.coverage):
        raise OSError(f"could not write {path}")
