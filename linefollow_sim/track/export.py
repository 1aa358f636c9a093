"""A track's centre line as points: a maze's start-to-goal path, or an image circuit's
line traced from its picture. ``linefollow-sim export MAZE --points out.csv`` writes it in
the points format :mod:`linefollow_sim.track.centreline` reads (mm, a header, a closed
line's first point repeated at its end).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from linefollow_sim.errors import InputError
from linefollow_sim.track.model import Maze
from linefollow_sim.track.raster import Floor

TRACE_STEP_M = 0.002
MAX_TRACE_STEPS = 200_000  # 400 m of line: a trace that has not closed by then stops


def path_centre_line(maze: Maze) -> list[tuple[float, float]]:
    """The centre line (m) of the shortest start-to-goal path of a maze with a graph."""
    import networkx as nx

    try:
        names = nx.shortest_path(maze.graph(), maze.start, maze.goal, weight="length_m")
    except nx.NetworkXNoPath:
        raise InputError(f"{maze.source}: no path from the start to the goal") from None
    out: list[tuple[float, float]] = [maze.points[names[0]]]
    for a, b in zip(names, names[1:]):
        out.extend(maze.edge_polyline(a, b)[1:])
    return out


def trace_centre_line(maze: Maze, floor: Floor) -> tuple[list[tuple[float, float]], bool]:
    """The line under an image track's start, followed along its heading (m): each step
    ahead is pulled onto the centroid of the tape across the direction of travel (the
    stretch of tape under the step, not a neighbour's); where that stretch is wider than
    the line (a crossing, a junction) the heading is held. Returns the points and whether
    the trace came round to the start (closed)."""
    x, y, h = maze.start_pose()
    width = maze.line_width_m
    offsets = np.linspace(-1.5 * width, 1.5 * width, 61)
    spacing = float(offsets[1] - offsets[0])
    mid = len(offsets) // 2
    pts = [(x, y)]
    travelled = 0.0
    for _ in range(MAX_TRACE_STEPS):
        px, py = x + TRACE_STEP_M * math.cos(h), y + TRACE_STEP_M * math.sin(h)
        nx_, ny_ = -math.sin(h), math.cos(h)
        w = _profile(floor, px + offsets * nx_, py + offsets * ny_)
        lo, hi = _stretch(w, mid)
        if lo < 0:  # no tape under the step: the line ended
            return pts, False
        part = w[lo : hi + 1]
        held = (hi - lo + 1) * spacing > 1.5 * width or lo == 0 or hi == len(w) - 1
        shift = 0.0 if held else float((part * offsets[lo : hi + 1]).sum() / part.sum())
        x, y = px + shift * nx_, py + shift * ny_
        pts.append((x, y))
        if not held and len(pts) > 5:  # the heading over the last 1 cm: less pixel noise
            bx, by = pts[-6]
            h = math.atan2(y - by, x - bx)
        travelled += TRACE_STEP_M
        if travelled > 0.2 and math.dist((x, y), pts[0]) < 3 * TRACE_STEP_M:
            return pts[:-1], True
    return pts, False


def _profile(floor: Floor, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """Coverage (0..255) under world points, 0 off the image."""
    cols, rows = floor.world_to_pixel(xs, ys)
    r, c = np.floor(rows).astype(int), np.floor(cols).astype(int)
    inside = (r >= 0) & (r < floor.shape[0]) & (c >= 0) & (c < floor.shape[1])
    w = np.zeros(len(xs))
    w[inside] = floor.coverage[r[inside], c[inside]]
    return w


def _stretch(w: np.ndarray, mid: int) -> tuple[int, int]:
    """The run of samples with tape nearest the middle sample ((-1, -1): none)."""
    on = np.flatnonzero(w > 0)
    if not len(on):
        return -1, -1
    k = int(on[np.argmin(np.abs(on - mid))])
    lo = hi = k
    while lo > 0 and w[lo - 1] > 0:
        lo -= 1
    while hi < len(w) - 1 and w[hi + 1] > 0:
        hi += 1
    return lo, hi


def centre_line(maze: Maze, floor: Floor | None = None) -> tuple[list[tuple[float, float]], bool]:
    """A maze's start-to-goal path (open), or an image track's traced line."""
    if maze.graph_known:
        return path_centre_line(maze), False
    from linefollow_sim.track.raster import rasterise

    return trace_centre_line(maze, floor if floor is not None else rasterise(maze))


def write_points(path: Path, pts: list[tuple[float, float]], closed: bool) -> None:
    """``x_mm,y_mm`` a line; a closed line's first point again at its end."""
    rows = pts + [pts[0]] if closed else pts
    text = "x_mm,y_mm\n" + "".join(f"{x * 1000:.6f},{y * 1000:.6f}\n" for x, y in rows)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
