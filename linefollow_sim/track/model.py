"""The maze model: named points joined by tape: straight segments (along an axis, or in a
v2 maze at any angle) and v2 curves.

The ways out of a point are the directions its edges leave it in (:meth:`Maze.ways_at`,
radians counter-clockwise from east); in a maze whose ways all run along the axes they
are also the paper's absolute direction numbers (:meth:`Maze.directions_at`). Section III
numbers ways only so that they increase in cyclic order ("Values can be different, but
increment must be in a cyclic order"): ways at any angle are numbered by angle.

All lengths are metres (the file's centimetres are converted on load). x points east,
y north. A Maze is immutable and carries only what the file says; it is the simulator's
truth and is never shown to the controller.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # imported where a graph is built: a run that grades no map never needs it
    import networkx as nx

#: Unit vectors of the four axis directions, keyed by the paper's absolute numbers
#: (Section III: east = 1, north = 2, west = 3, south = 4).
DIRECTION_VECTORS: dict[int, tuple[int, int]] = {1: (1, 0), 2: (0, 1), 3: (-1, 0), 4: (0, -1)}


class PointKind(StrEnum):
    """What a robot meets at a point, from the number of its ways (Section III's Type is
    that number less one): a T is any three ways (a Y junction, a 45-degree branch), a
    cross any four."""

    DEAD_END = "dead_end"
    CORNER = "corner"
    T = "t"
    CROSS = "cross"


def direction_number(dx: float, dy: float) -> int:
    """Absolute direction (1 east, 2 north, 3 west, 4 south) of an axis-aligned vector
    (any other vector: the axis nearest it)."""
    if abs(dx) >= abs(dy):
        return 1 if dx > 0 else 3
    return 2 if dy > 0 else 4


def direction_angle(direction: int) -> float:
    """The heading (rad, counter-clockwise from east) of absolute direction 1..4."""
    return (direction - 1) * math.pi / 2


def wrap_angle(angle_rad: float) -> float:
    """An angle in (-pi, pi]."""
    a = math.fmod(angle_rad, 2 * math.pi)
    if a > math.pi:
        a -= 2 * math.pi
    elif a <= -math.pi:
        a += 2 * math.pi
    return a


@dataclass(frozen=True)
class Maze:
    """A validated v1 maze. Build it with :func:`linefollow_sim.track.load_maze`."""

    name: str
    points: dict[str, tuple[float, float]]  # name -> (x_m, y_m)
    edges: tuple[tuple[str, str], ...]
    start: str
    goal: str
    description: str = ""
    source: str = "<memory>"
    line_width_m: float = 0.019
    end_zone_size_m: float = 0.12
    floor_reflectance: float = 0.85
    tape_reflectance: float = 0.05
    imperfections: Any = None  # defects.FloorImperfections, or None: a perfect floor
    image: Any = None  # track_image.TrackImage: the floor is this image (no tape drawn)
    start_heading_rad: float | None = None  # None: along the start point's only edge
    laps: int = 0  # a closed circuit raced for this many laps (0: not a race)
    finish_heading_rad: float | None = None  # the race's direction at the finish line
    # v2: curved edges, (a, b) -> (leave direction at a, arrive direction at b)
    curves: dict = field(default_factory=dict, compare=False)
    # Contest floors (track/formats/extras.py): start and stop boxes, gaps cut into edges
    # ((a, b, from_m, length_m)), decoy tape that is not the line (polylines, m).
    boxes: tuple = ()
    gaps: tuple = ()
    decoys: tuple = ()
    # The validated file table (cm) the maze was built from: a run spec carries it, so a
    # report reproduces its run even when the file has moved or changed.
    data: dict | None = field(default=None, compare=False, repr=False)
    _adjacency: dict[str, tuple[str, ...]] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        adj: dict[str, list[str]] = {p: [] for p in self.points}
        for a, b in self.edges:
            adj[a].append(b)
            adj[b].append(a)
        object.__setattr__(self, "_adjacency", {p: tuple(n) for p, n in adj.items()})

    def neighbours(self, point: str) -> tuple[str, ...]:
        """Points joined to ``point`` by an edge, in file order."""
        return self._adjacency[point]

    def directions_at(self, point: str) -> dict[int, str]:
        """Absolute direction number -> neighbour, for every edge leaving ``point`` (a
        curve: the direction it leaves in). Only for points whose ways all run along the
        axes (:meth:`is_square`); ValueError for one with a way at another angle."""
        if not self.is_square(point):
            raise ValueError(f"point '{point}' has a way at an angle: use ways_at")
        x, y = self.points[point]
        out = {}
        for n in self._adjacency[point]:
            if (point, n) in self.curves:
                out[self.curves[(point, n)][0]] = n
            elif (n, point) in self.curves:
                out[(self.curves[(n, point)][1] + 1) % 4 + 1] = n
            else:
                nx_, ny_ = self.points[n]
                out[direction_number(nx_ - x, ny_ - y)] = n
        return out

    def way_angle(self, point: str, n: str) -> float:
        """The heading (rad, counter-clockwise from east, in [0, 2 pi)) the edge from
        ``point`` to neighbour ``n`` leaves in (a curve: its end tangent)."""
        if (point, n) in self.curves:
            return direction_angle(self.curves[(point, n)][0])
        if (n, point) in self.curves:
            return direction_angle((self.curves[(n, point)][1] + 1) % 4 + 1)
        (x, y), (nx_, ny_) = self.points[point], self.points[n]
        return math.atan2(ny_ - y, nx_ - x) % (2 * math.pi)

    def ways_at(self, point: str) -> tuple[tuple[float, str], ...]:
        """(heading rad, neighbour) of every way out of ``point``, by heading from east
        counter-clockwise: the ways numbered by angle in cyclic order."""
        return tuple(sorted((self.way_angle(point, n), n) for n in self._adjacency[point]))

    def is_square(self, point: str) -> bool:
        """Whether every way out of ``point`` runs along an axis (v1's right angles)."""
        quarter = math.pi / 2
        return all(abs(a / quarter - round(a / quarter)) < 1e-9 for a, _ in self.ways_at(point))

    @property
    def angled(self) -> bool:
        """Whether some way runs at another angle than along an axis (v2)."""
        return not all(self.is_square(p) for p in self.points)

    def edge_polyline(self, a: str, b: str) -> list[tuple[float, float]]:
        """The tape's centre line from ``a`` to ``b`` (two points, or a curve's)."""
        from linefollow_sim.track.curves import polyline

        if (a, b) in self.curves:
            return polyline(self.points[a], self.points[b], *self.curves[(a, b)])
        if (b, a) in self.curves:
            return polyline(self.points[b], self.points[a], *self.curves[(b, a)])[::-1]
        return [self.points[a], self.points[b]]

    def kind(self, point: str) -> PointKind:
        """The point's kind as a robot would classify it."""
        dirs = self._adjacency[point]  # validation: no two leave the same way
        if len(dirs) == 1:
            return PointKind.DEAD_END
        if len(dirs) == 2:
            return PointKind.CORNER  # validation guarantees degree-2 points are corners
        return PointKind.T if len(dirs) == 3 else PointKind.CROSS

    def edge_length_m(self, a: str, b: str) -> float:
        if (a, b) in self.curves or (b, a) in self.curves:
            from linefollow_sim.track.curves import length

            k = (a, b) if (a, b) in self.curves else (b, a)
            return length(self.points[k[0]], self.points[k[1]], *self.curves[k])
        (xa, ya), (xb, yb) = self.points[a], self.points[b]
        return math.hypot(xb - xa, yb - ya)

    @property
    def graph_known(self) -> bool:
        """False for an image track without a graph: nothing to grade a map against."""
        return bool(self.edges)

    def nearest_edge(self, x_m: float, y_m: float) -> tuple[str, str, float] | None:
        """The edge (a, b) whose tape centre line passes nearest (x_m, y_m), and how far
        (None without a graph)."""
        best: tuple[str, str, float] | None = None
        for a, b in self.edges:
            line = self.edge_polyline(a, b) if self.curves else [self.points[a], self.points[b]]
            for (xa, ya), (xb, yb) in zip(line, line[1:]):
                dx, dy = xb - xa, yb - ya
                t = ((x_m - xa) * dx + (y_m - ya) * dy) / (dx * dx + dy * dy)
                t = min(1.0, max(0.0, t))
                d = math.hypot(x_m - (xa + t * dx), y_m - (ya + t * dy))
                if best is None or d < best[2]:
                    best = (a, b, d)
        return best

    def start_pose(self) -> tuple[float, float, float]:
        """(x_m, y_m, heading_rad): on the start point, facing along its only edge (or the
        heading an image track gives)."""
        x, y = self.points[self.start]
        if self.start_heading_rad is not None:
            return x, y, self.start_heading_rad
        if self.curves and self.is_square(self.start):  # a curve: along its first tangent
            (way,) = self.directions_at(self.start)
            ux, uy = DIRECTION_VECTORS[way]
            return x, y, math.atan2(uy, ux)
        nx_, ny_ = self.points[self.neighbours(self.start)[0]]
        return x, y, math.atan2(ny_ - y, nx_ - x)

    def bounds_m(self, margin_m: float = 0.0) -> tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) of all points and the end zone, grown by margin (an
        image track: the image, and no margin: the floor ends where the picture does)."""
        if self.image is not None:
            return 0.0, 0.0, self.image.width_m, self.image.height_m
        xs = [p[0] for p in self.points.values()]
        ys = [p[1] for p in self.points.values()]
        gx, gy = self.points[self.goal]
        half = self.end_zone_size_m / 2
        return (
            min(min(xs), gx - half) - margin_m,
            min(min(ys), gy - half) - margin_m,
            max(max(xs), gx + half) + margin_m,
            max(max(ys), gy + half) + margin_m,
        )

    def box(self, role: str) -> Any:
        """The floor's ``start`` or ``stop`` box (a :class:`~.boxes.Box`), or None."""
        return next((b for b in self.boxes if b.role == role), None)

    @property
    def stop_box(self) -> Any:
        """The stop box, or None: then the end zone is where a run ends."""
        return self.box("stop")

    def end_zone_box_m(self) -> tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) of the end-zone square (with a stop box: the
        box's bounding box)."""
        if self.stop_box is not None:
            return self.stop_box.bounds_m()
        gx, gy = self.points[self.goal]
        half = self.end_zone_size_m / 2
        return gx - half, gy - half, gx + half, gy + half

    def in_end_zone(self, x_m: float, y_m: float) -> bool:
        """True when world point (x, y) lies inside the end-zone square (or the stop box)."""
        if self.stop_box is not None:
            return bool(self.stop_box.contains(x_m, y_m))
        x0, y0, x1, y1 = self.end_zone_box_m()
        return x0 <= x_m <= x1 and y0 <= y_m <= y1

    def end_zone_distance_m(self, x_m: float, y_m: float) -> float:
        """How far world point (x, y) lies outside the end-zone square (or the stop box;
        0 inside)."""
        if self.stop_box is not None:
            return float(self.stop_box.outside_m(x_m, y_m))
        x0, y0, x1, y1 = self.end_zone_box_m()
        dx = max(x0 - x_m, 0.0, x_m - x1)
        dy = max(y0 - y_m, 0.0, y_m - y1)
        return math.hypot(dx, dy)

    def graph(self) -> nx.Graph:
        """The true maze as a weighted graph (edge attribute ``length_m``)."""
        import networkx as nx

        g = nx.Graph()
        for p, xy in self.points.items():
            g.add_node(p, pos=xy, kind=self.kind(p).value)
        for a, b in self.edges:
            g.add_edge(a, b, length_m=self.edge_length_m(a, b))
        return g

    def shortest_path_length_m(self) -> float:
        """Length of the shortest start-to-goal path on the true maze (NaN: no graph)."""
        if not self.edges:
            return math.nan
        import networkx as nx

        try:
            return float(
                nx.shortest_path_length(self.graph(), self.start, self.goal, weight="length_m")
            )
        except nx.NetworkXNoPath:
            return math.nan
