"""Maze file format v1 (TOML): loading and validation.

A v1 maze is the paper's class: straight tape segments meeting at right angles. Every
rule below gives an error that names the file and the offending key, point or edge.
Lengths in the file are centimetres (point coordinates times ``scale``); the model is SI.
"""

from __future__ import annotations

import copy
import math
from collections import deque
from pathlib import Path
from typing import Any

from linefollow_sim.errors import MazeFormatError
from linefollow_sim.maze.model import Maze, direction_number
from linefollow_sim.toml_params import read_toml

REQUIRED_KEYS = ("name", "start", "goal", "edges", "points")
OPTIONAL_KEYS = {
    # key: (default, minimum exclusive, maximum inclusive or None)
    "scale": (1.0, 0.0, None),
    "line_width": (1.9, 0.0, None),  # cm; 3/4 inch electrical tape
    "end_zone_size": (12.0, 0.0, None),  # cm; side of the filled end-zone square
    "floor_reflectance": (0.85, 0.0, 1.0),  # white melamine / paper, 0..1
    "tape_reflectance": (0.05, -1e-12, 1.0),  # black vinyl tape, 0..1
}
_EPS_CM = 1e-6


def _number(data: dict[str, Any], key: str, where: str) -> float:
    value = data[key]
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise MazeFormatError(f"{where}: '{key}' must be a number, got {value!r}")
    return float(value)


def _seg_distance(
    a: tuple[float, float], b: tuple[float, float], c: tuple[float, float], d: tuple[float, float]
) -> float:
    """Shortest distance between axis-aligned segments ab and cd (cm)."""
    # Axis-aligned segments are boxes; the distance between two boxes is per-axis gaps.
    ax0, ax1 = sorted((a[0], b[0]))
    ay0, ay1 = sorted((a[1], b[1]))
    cx0, cx1 = sorted((c[0], d[0]))
    cy0, cy1 = sorted((c[1], d[1]))
    gx = max(0.0, cx0 - ax1, ax0 - cx1)
    gy = max(0.0, cy0 - ay1, ay0 - cy1)
    return math.hypot(gx, gy)


def _on_segment(p: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> bool:
    return _seg_distance(p, p, a, b) <= _EPS_CM


def _check_end_zone(
    where: str,
    points: dict[str, tuple[float, float]],
    edges: list[tuple[str, str]],
    goal: str,
    opts: dict[str, float],
) -> None:
    """The end-zone square may hold only the last stretch of the goal's own edge."""
    half = opts["end_zone_size"] / 2
    gx, gy = points[goal]
    lo, hi = (gx - half, gy - half), (gx + half, gy + half)
    # The goal's own edge first: its other end inside the zone is the likelier mistake.
    for a, b in sorted(edges, key=lambda e: goal not in e):
        if goal in (a, b):
            other = b if a == goal else a
            if _seg_distance(points[other], points[other], lo, hi) < opts["line_width"]:
                raise MazeFormatError(
                    f"{where}: the end zone at goal '{goal}' ({opts['end_zone_size']:g} cm square) "
                    f"reaches point '{other}'; lengthen edge {a}-{b} or shrink 'end_zone_size'"
                )
        elif _seg_distance(points[a], points[b], lo, hi) < opts["line_width"]:
            raise MazeFormatError(
                f"{where}: edge {a}-{b} runs through or next to the end zone at goal '{goal}'"
            )


def maze_from_mapping(data: dict[str, Any], source: str = "<memory>") -> Maze:
    """Validate a parsed v1 maze table and build the :class:`Maze` (SI units)."""
    where = source
    unknown = sorted(set(data) - set(REQUIRED_KEYS) - set(OPTIONAL_KEYS) - {"description"})
    if unknown:
        raise MazeFormatError(f"{where}: unknown key(s): {', '.join(unknown)}")
    missing = [k for k in REQUIRED_KEYS if k not in data]
    if missing:
        raise MazeFormatError(f"{where}: missing required key(s): {', '.join(missing)}")

    name = data["name"]
    if not isinstance(name, str) or not name:
        raise MazeFormatError(f"{where}: 'name' must be a non-empty string")
    description = data.get("description", "")
    if not isinstance(description, str):
        raise MazeFormatError(f"{where}: 'description' must be a string")
    opts: dict[str, float] = {}
    for key, (default, lo, hi) in OPTIONAL_KEYS.items():
        value = _number(data, key, where) if key in data else default
        if value <= lo or (hi is not None and value > hi):
            bound = f"> {lo:g}" + (f" and <= {hi:g}" if hi is not None else "")
            raise MazeFormatError(f"{where}: '{key}' must be {bound}, got {value:g}")
        opts[key] = value
    if opts["tape_reflectance"] >= opts["floor_reflectance"]:
        raise MazeFormatError(f"{where}: 'tape_reflectance' must be below 'floor_reflectance'")

    raw_points = data["points"]
    if not isinstance(raw_points, dict) or not raw_points:
        raise MazeFormatError(f"{where}: [points] must be a table of name = [x, y]")
    points: dict[str, tuple[float, float]] = {}
    for pname, xy in raw_points.items():
        if (
            not isinstance(xy, list)
            or len(xy) != 2
            or any(isinstance(v, bool) or not isinstance(v, int | float) for v in xy)
        ):
            raise MazeFormatError(f"{where}: point '{pname}' must be [x, y] numbers, got {xy!r}")
        points[pname] = (float(xy[0]) * opts["scale"], float(xy[1]) * opts["scale"])
    seen_xy: dict[tuple[float, float], str] = {}
    for pname, xy in points.items():
        if xy in seen_xy:
            raise MazeFormatError(f"{where}: points '{seen_xy[xy]}' and '{pname}' coincide")
        seen_xy[xy] = pname

    raw_edges = data["edges"]
    if not isinstance(raw_edges, list) or not raw_edges:
        raise MazeFormatError(f"{where}: 'edges' must be a non-empty array of [a, b] pairs")
    edges: list[tuple[str, str]] = []
    seen_edges: set[frozenset[str]] = set()
    for i, e in enumerate(raw_edges):
        if not isinstance(e, list) or len(e) != 2 or not all(isinstance(v, str) for v in e):
            raise MazeFormatError(f"{where}: edges[{i}] must be a pair of point names, got {e!r}")
        a, b = e
        for p in (a, b):
            if p not in points:
                raise MazeFormatError(f"{where}: edge {a}-{b} names unknown point '{p}'")
        if a == b:
            raise MazeFormatError(f"{where}: edge {a}-{b} joins a point to itself")
        pair = frozenset((a, b))
        if pair in seen_edges:
            raise MazeFormatError(f"{where}: edge {a}-{b} is listed twice")
        seen_edges.add(pair)
        (xa, ya), (xb, yb) = points[a], points[b]
        if abs(xa - xb) > _EPS_CM and abs(ya - yb) > _EPS_CM:
            raise MazeFormatError(
                f"{where}: edge {a}-{b} is not axis-aligned "
                f"({a}=({xa:g}, {ya:g}) cm, {b}=({xb:g}, {yb:g}) cm); v1 mazes have right angles"
            )
        edges.append((a, b))

    # Geometry: edges may meet only at a shared end point; tapes must not merge.
    clearance_cm = 2.0 * opts["line_width"]
    for i, (a, b) in enumerate(edges):
        for p, xy in points.items():
            if p not in (a, b) and _on_segment(xy, points[a], points[b]):
                raise MazeFormatError(
                    f"{where}: point '{p}' lies on edge {a}-{b} but does not end it"
                )
        for c, d in edges[i + 1 :]:
            shared = {a, b} & {c, d}
            dist = _seg_distance(points[a], points[b], points[c], points[d])
            if shared:
                continue  # they meet at their shared point; direction rule below
            if dist <= _EPS_CM:
                raise MazeFormatError(f"{where}: edges {a}-{b} and {c}-{d} cross or touch")
            if dist < clearance_cm:
                raise MazeFormatError(
                    f"{where}: edges {a}-{b} and {c}-{d} are {dist:.2f} cm apart, closer than "
                    f"twice the line width ({clearance_cm:.2f} cm): their tapes would merge"
                )

    adjacency: dict[str, list[str]] = {p: [] for p in points}
    for a, b in edges:
        adjacency[a].append(b)
        adjacency[b].append(a)
    for p, nbrs in adjacency.items():
        x, y = points[p]
        dirs: dict[int, str] = {}
        for n in nbrs:
            way = direction_number(points[n][0] - x, points[n][1] - y)
            if way in dirs:
                raise MazeFormatError(
                    f"{where}: edges {p}-{dirs[way]} and {p}-{n} leave point '{p}' "
                    "in the same direction"
                )
            dirs[way] = n
        if len(dirs) == 2 and (set(dirs) == {1, 3} or set(dirs) == {2, 4}):
            raise MazeFormatError(
                f"{where}: point '{p}' joins two edges in a straight line; a robot cannot see it "
                "(merge the edges, or add a branch)"
            )

    for role in ("start", "goal"):
        p = data[role]
        if not isinstance(p, str) or p not in points:
            raise MazeFormatError(f"{where}: '{role}' names unknown point {p!r}")
        if len(adjacency[p]) != 1:
            raise MazeFormatError(
                f"{where}: {role} point '{p}' must be a dead end (one edge), "
                f"it has {len(adjacency[p])}"
            )
    if data["start"] == data["goal"]:
        raise MazeFormatError(f"{where}: start and goal are the same point")

    reached = {data["start"]}
    queue = deque([data["start"]])
    while queue:
        for n in adjacency[queue.popleft()]:
            if n not in reached:
                reached.add(n)
                queue.append(n)
    unreached = [p for p in points if p not in reached]
    if unreached:
        raise MazeFormatError(
            f"{where}: point(s) not connected to the start: {', '.join(unreached)}"
        )

    _check_end_zone(where, points, edges, data["goal"], opts)

    cm = 0.01
    return Maze(
        name=name,
        description=description,
        source=source,
        points={p: (x * cm, y * cm) for p, (x, y) in points.items()},
        edges=tuple(edges),
        start=data["start"],
        goal=data["goal"],
        line_width_m=opts["line_width"] * cm,
        end_zone_size_m=opts["end_zone_size"] * cm,
        floor_reflectance=opts["floor_reflectance"],
        tape_reflectance=opts["tape_reflectance"],
        data=copy.deepcopy(data),
    )


def load_maze(path: str | Path) -> Maze:
    """Load and validate a v1 maze file. Raises :class:`MazeFormatError` naming the file."""
    path = Path(path)
    return maze_from_mapping(read_toml(path, MazeFormatError), str(path))
