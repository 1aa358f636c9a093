"""Maze file formats v1 and v2 (TOML): loading and validation.

A v1 maze is the paper's class: straight tape segments meeting at right angles. A v2 maze
may also bend its tape (``curves``) and run a straight edge at any angle, so that ways
meet at other angles than 90 degrees (Y junctions, 45-degree branches): there no two ways
at a point may be closer than :func:`min_way_angle_deg` (derived from the array's
half-span and the tape's width), nor may a corner turn by less. Every
rule below gives an error that names the file and the offending key, point or edge.
Lengths in the file are centimetres (point coordinates times ``scale``); the model is SI.

Rules, in the order they are checked: known keys only, every number finite and in range;
points are [x, y] numbers within a kilometre and distinct; edges join two known points,
once, along an axis (v2: at any angle); edges cross or touch only at a shared point, a
point lies on no edge it does not end, tapes stay twice their width apart; no two edges
leave a point the same way (v2: nor closer than the least angle), no point joins two edges
in a straight line (v2: nor bends by less than that angle); start and goal are different dead ends
(the goal may instead lie in the middle of a straight line: a pass-through end zone);
every point is connected to the start; the end zone holds only the goal's own edge; every
edge is at least ``MIN_EDGE_CM`` long and any two points at least ``MIN_SEPARATION_CM``
apart (the robot tells points apart by where they are: closer ones merge in its map).
Near-pair checks go through a spatial grid: a 60 x 60 maze validates in well under a
second.
"""

from __future__ import annotations

import copy
import math
from collections import deque
from typing import Any

from linefollow_sim.errors import MazeFormatError
from linefollow_sim.track.formats.keys import unknown_keys_text
from linefollow_sim.track.model import Maze, direction_number
from linefollow_sim.track.spatial import SpatialGrid

REQUIRED_KEYS = ("name", "start", "goal", "edges", "points")
OPTIONAL_KEYS = {
    # key: (default, low, high, low exclusive); all in cm or 0..1
    "scale": (1.0, 0.0, 1000.0, True),
    "line_width": (1.9, 0.3, 6.0, False),  # cm; 3/4 inch electrical tape
    "end_zone_size": (12.0, 0.0, 100.0, True),  # cm; side of the filled end-zone square
    "floor_reflectance": (0.85, 0.0, 1.0, True),  # white melamine / paper, 0..1
    "tape_reflectance": (0.05, 0.0, 1.0, False),  # black vinyl tape, 0..1
}
MIN_EDGE_CM = 12.0  # the shortest edge the robot maps (its map merges closer points)
MIN_SEPARATION_CM = 12.0  # the closest two points may be
MAX_COORD_CM = 1e5  # a kilometre: larger is a typo (and no raster would hold it)
MAX_POINTS = 20_000
_EPS_CM = 1e-6
# The array's half-span: the default robot's QTR-8A, 8 sensors at 9.525 mm (0.375 in), its
# outermost sensor centres 3.5 pitches from the middle (robot/params.py; the format knows
# no robot, tests/test_maze_angles.py checks the two agree).
ARRAY_HALF_SPAN_CM = 3.5 * 0.9525
MIN_WAY_ANGLE_RULE = (
    "two tapes leaving a point must be a tape width apart, centre to centre, within the "
    "array's half-span H of it: 2 asin(w / 2H), H = 3.33 cm"
)


def min_way_angle_deg(line_width_cm: float) -> float:
    """The least angle between two ways at a point (degrees): two tapes of width ``w``
    leaving a point at angle a have centre lines 2 r sin(a / 2) apart at r from it; the
    array (half-span H) sees them as two only if they part by a tape width within its
    reach, r = H: a >= 2 asin(w / 2H). 1.9 cm tape: 33.1 degrees (a 45-degree branch is
    allowed, a 30-degree one not)."""
    ratio = min(1.0, line_width_cm / (2.0 * ARRAY_HALF_SPAN_CM))
    return math.degrees(2.0 * math.asin(ratio))


Point = tuple[float, float]


def _number(data: dict[str, Any], key: str, where: str) -> float:
    value = data[key]
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise MazeFormatError(f"{where}: '{key}' must be a number, got {value!r}")
    try:
        number = float(value)
    except OverflowError:
        raise MazeFormatError(
            f"{where}: '{key}' is far too large ({len(str(value))} digits)"
        ) from None
    if not math.isfinite(number):
        raise MazeFormatError(f"{where}: '{key}' must be a finite number, got {value!r}")
    return number


def _seg_distance(a: Point, b: Point, c: Point, d: Point) -> float:
    """Shortest distance between axis-aligned segments ab and cd (cm)."""
    # Axis-aligned segments are boxes; the distance between two boxes is per-axis gaps.
    ax0, ax1 = sorted((a[0], b[0]))
    ay0, ay1 = sorted((a[1], b[1]))
    cx0, cx1 = sorted((c[0], d[0]))
    cy0, cy1 = sorted((c[1], d[1]))
    gx = max(0.0, cx0 - ax1, ax0 - cx1)
    gy = max(0.0, cy0 - ay1, ay0 - cy1)
    return math.hypot(gx, gy)


def _axis(a: Point, b: Point) -> bool:
    """Whether segment a-b runs along an axis (cm)."""
    return abs(a[0] - b[0]) <= _EPS_CM or abs(a[1] - b[1]) <= _EPS_CM


def _point_segment(p: Point, a: Point, b: Point) -> float:
    """Distance from point p to segment a-b (cm)."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    n = dx * dx + dy * dy
    t = 0.0 if n == 0 else min(1.0, max(0.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / n))
    return math.hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy))


def _cross(o: Point, a: Point, b: Point) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _segment_distance(a: Point, b: Point, c: Point, d: Point) -> float:
    """Exact shortest distance between segments ab and cd at any angle (cm): 0 where they
    cross, else the nearest of an end point to the other segment."""
    d1, d2 = _cross(c, d, a), _cross(c, d, b)
    d3, d4 = _cross(a, b, c), _cross(a, b, d)
    if ((d1 > 0 > d2) or (d1 < 0 < d2)) and ((d3 > 0 > d4) or (d3 < 0 < d4)):
        return 0.0
    return min(
        _point_segment(a, c, d),
        _point_segment(b, c, d),
        _point_segment(c, a, b),
        _point_segment(d, a, b),
    )


def _tape_distance(a: Point, b: Point, c: Point, d: Point) -> float:
    """Distance between two straight tapes' centre lines: the axis-aligned boxes' per-axis
    gaps when both run along an axis (v1, as it always was), else exact."""
    if _axis(a, b) and _axis(c, d):
        return _seg_distance(a, b, c, d)
    return _segment_distance(a, b, c, d)


def _segment_box(a: Point, b: Point, lo: Point, hi: Point) -> float:
    """Distance from segment a-b to the box lo-hi (cm; 0 where they meet)."""
    if _axis(a, b):
        return _seg_distance(a, b, lo, hi)
    inside = [lo[0] <= p[0] <= hi[0] and lo[1] <= p[1] <= hi[1] for p in (a, b)]
    if any(inside):
        return 0.0
    corners = [lo, (hi[0], lo[1]), hi, (lo[0], hi[1])]
    return min(_segment_distance(a, b, p, q) for p, q in zip(corners, corners[1:] + corners[:1]))


def _options(data: dict[str, Any], where: str) -> dict[str, float]:
    opts: dict[str, float] = {}
    for key, (default, lo, hi, lo_open) in OPTIONAL_KEYS.items():
        value = _number(data, key, where) if key in data else default
        if (value <= lo if lo_open else value < lo) or value > hi:
            low = f"> {lo:g}" if lo_open else f">= {lo:g}"
            raise MazeFormatError(f"{where}: '{key}' must be {low} and <= {hi:g}, got {value:g}")
        opts[key] = value
    # Either polarity: black tape on a white board, or a white line on a black one.
    if opts["tape_reflectance"] == opts["floor_reflectance"]:
        raise MazeFormatError(
            f"{where}: 'tape_reflectance' must differ from 'floor_reflectance' (no line to see)"
        )
    return opts


def _points(data: dict[str, Any], scale: float, where: str) -> dict[str, Point]:
    raw_points = data["points"]
    if not isinstance(raw_points, dict) or not raw_points:
        raise MazeFormatError(f"{where}: [points] must be a table of name = [x, y]")
    if len(raw_points) > MAX_POINTS:
        raise MazeFormatError(f"{where}: {len(raw_points)} points, more than {MAX_POINTS}")
    points: dict[str, Point] = {}
    for pname, xy in raw_points.items():
        if (
            not isinstance(xy, list)
            or len(xy) != 2
            or any(isinstance(v, bool) or not isinstance(v, int | float) for v in xy)
        ):
            raise MazeFormatError(f"{where}: point '{pname}' must be [x, y] numbers, got {xy!r}")
        try:
            x, y = float(xy[0]) * scale, float(xy[1]) * scale
        except OverflowError:
            raise MazeFormatError(
                f"{where}: point '{pname}' has a far too large coordinate"
            ) from None
        if not (abs(x) <= MAX_COORD_CM and abs(y) <= MAX_COORD_CM):  # NaN fails this too
            raise MazeFormatError(
                f"{where}: point '{pname}' = {xy!r}: coordinates must be finite and within "
                f"{MAX_COORD_CM / 100:g} m of the origin (after scale)"
            )
        points[pname] = (x, y)
    seen_xy: dict[Point, str] = {}
    for pname, xy in points.items():
        if xy in seen_xy:
            raise MazeFormatError(f"{where}: points '{seen_xy[xy]}' and '{pname}' coincide")
        seen_xy[xy] = pname
    return points


def _edges(
    data: dict[str, Any], points: dict[str, Point], where: str, angled: bool = False
) -> list[tuple[str, str]]:
    """The ``edges`` pairs, checked; ``angled`` (v2): a straight edge may run at any
    angle, else along an axis."""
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
        if not angled and abs(xa - xb) > _EPS_CM and abs(ya - yb) > _EPS_CM:
            raise MazeFormatError(
                f"{where}: edge {a}-{b} is not axis-aligned "
                f"({a}=({xa:g}, {ya:g}) cm, {b}=({xb:g}, {yb:g}) cm); v1 mazes have right "
                "angles (version = 2 allows lines at any angle)"
            )
        edges.append((a, b))
    return edges


def _box(a: Point, b: Point, grow: float) -> tuple[float, float, float, float]:
    return (
        min(a[0], b[0]) - grow,
        min(a[1], b[1]) - grow,
        max(a[0], b[0]) + grow,
        max(a[1], b[1]) + grow,
    )


def _check_geometry(
    where: str, points: dict[str, Point], edges: list[tuple[str, str]], clearance_cm: float
) -> None:
    """Edges meet only at a shared end point; a point lies on no edge it does not end;
    tapes stay ``clearance_cm`` apart. The first violation in file order is reported."""
    names = list(points)
    ends = [(points[a], points[b]) for a, b in edges]
    cell = max(4.0 * clearance_cm, 10.0)
    grid = SpatialGrid(cell)
    for i, (pa, pb) in enumerate(ends):
        grid.add_box(i, *_box(pa, pb, clearance_cm / 2))
    on_edge: list[tuple[int, int]] = []  # (edge, point index)
    point_grid = SpatialGrid(cell)
    for k, name in enumerate(names):
        x, y = points[name]
        point_grid.add_box(k, x, y, x, y)
    for i, ((a, b), (pa, pb)) in enumerate(zip(edges, ends)):
        for k in point_grid.near_box(*_box(pa, pb, _EPS_CM)):
            if (
                names[k] not in (a, b)
                and _tape_distance(points[names[k]], points[names[k]], pa, pb) <= _EPS_CM
            ):
                on_edge.append((i, k))
    if on_edge:
        i, k = min(on_edge)
        a, b = edges[i]
        raise MazeFormatError(
            f"{where}: point '{names[k]}' lies on edge {a}-{b} but does not end it"
        )
    bad: list[tuple[int, int, float]] = []
    for i, j in grid.pairs():
        (a, b), (c, d) = edges[i], edges[j]
        if {a, b} & {c, d}:
            continue  # they meet at their shared point; direction rule below
        dist = _tape_distance(ends[i][0], ends[i][1], ends[j][0], ends[j][1])
        if dist < clearance_cm:
            bad.append((i, j, dist))
    if bad:
        i, j, dist = min(bad)
        (a, b), (c, d) = edges[i], edges[j]
        if dist <= _EPS_CM:
            raise MazeFormatError(f"{where}: edges {a}-{b} and {c}-{d} cross or touch")
        raise MazeFormatError(
            f"{where}: edges {a}-{b} and {c}-{d} are {dist:.2f} cm apart, closer than "
            f"twice the line width ({clearance_cm:.2f} cm): their tapes would merge"
        )


def _check_directions(
    where: str,
    points: dict[str, Point],
    adjacency: dict[str, list[str]],
    curves: dict[tuple[str, str], tuple[int, int]] | None = None,
    straight_ok: bool = False,
    goal: str | None = None,
    line_width_cm: float = 1.9,
) -> None:
    """No two edges leave a point the same way, nor closer than :func:`min_way_angle_deg`
    (the array would see one tape); no point but a pass-through goal (its end zone makes
    it visible) joins two edges in a straight line, nor bends by less than that angle (a
    robot cannot see the corner)."""
    curves = curves or {}
    least = min_way_angle_deg(line_width_cm)
    for p, nbrs in adjacency.items():
        ways: list[tuple[float, str]] = []  # (leaving angle, degrees counter-clockwise from east)
        for n in nbrs:
            angle = _way_angle_deg(p, n, points, curves)
            for other, m in ways:
                apart = _angle_apart(angle, other)
                if apart < 1e-6:
                    raise MazeFormatError(
                        f"{where}: edges {p}-{m} and {p}-{n} leave point '{p}' "
                        "in the same direction"
                    )
                if apart < least and not (_square(angle) and _square(other)):
                    raise MazeFormatError(
                        f"{where}: edges {p}-{m} and {p}-{n} leave point '{p}' only "
                        f"{apart:.1f} degrees apart; at least {least:.1f} (the array cannot "
                        f"tell closer ways apart: {MIN_WAY_ANGLE_RULE})"
                    )
            ways.append((angle, n))
        turn = 180.0 - _angle_apart(ways[0][0], ways[1][0]) if len(ways) == 2 else 180.0
        straight = turn < 1e-6
        if straight and not straight_ok and p != goal:
            raise MazeFormatError(
                f"{where}: point '{p}' joins two edges in a straight line; a robot cannot see it "
                "(merge the edges, or add a branch)"
            )
        square = all(_square(a) for a, _ in ways)
        if not straight and turn < least and not straight_ok and not square:
            raise MazeFormatError(
                f"{where}: point '{p}' bends its line by only {turn:.1f} degrees; at least "
                f"{least:.1f} or the robot cannot see it ({MIN_WAY_ANGLE_RULE})"
            )
        if p == goal and not straight_ok and len(ways) == 2 and not straight:
            raise MazeFormatError(
                f"{where}: goal point '{p}' has two edges at an angle; a goal is a dead end "
                "or lies in the middle of a straight line (a pass-through end zone)"
            )


def _square(angle_deg: float) -> bool:
    """Whether a way runs along an axis: the ways of a v1 maze meet at right angles, read
    by a whole half of the array going dark (whatever the tape's width), and are not held
    to the angle rule."""
    return abs(angle_deg / 90.0 - round(angle_deg / 90.0)) < 1e-9


def _angle_apart(a_deg: float, b_deg: float) -> float:
    """The angle between two directions (degrees, 0..180)."""
    d = abs(a_deg - b_deg) % 360.0
    return 360.0 - d if d > 180.0 else d


def _way_angle_deg(
    p: str, n: str, points: dict[str, Point], curves: dict[tuple[str, str], tuple[int, int]]
) -> float:
    """The direction an edge leaves ``p`` towards ``n`` (degrees counter-clockwise from
    east, 0..360; a curve: its axis end tangent)."""
    if (p, n) in curves or (n, p) in curves:
        return (_tangent(p, n, points, curves) - 1) * 90.0
    x, y = points[p]
    return math.degrees(math.atan2(points[n][1] - y, points[n][0] - x)) % 360.0


def _tangent(
    p: str, n: str, points: dict[str, Point], curves: dict[tuple[str, str], tuple[int, int]]
) -> int:
    """The direction an edge leaves ``p`` towards ``n`` (a curve's end tangent)."""
    if (p, n) in curves:
        return curves[(p, n)][0]
    if (n, p) in curves:
        return (curves[(n, p)][1] + 1) % 4 + 1  # opposite of the arrival heading
    x, y = points[p]
    return direction_number(points[n][0] - x, points[n][1] - y)


def _curves(
    data: dict[str, Any], points: dict[str, Point], edges: list[tuple[str, str]], where: str
) -> dict[tuple[str, str], tuple[int, int]]:
    """v2 ``curves = [[A, B, leave, arrive], ...]``: checked names, directions, shape."""
    from linefollow_sim.track.curves import DIRECTION_WORDS, UNIT, min_radius

    raw = data.get("curves", [])
    if not isinstance(raw, list):
        raise MazeFormatError(f"{where}: 'curves' must be an array of [a, b, leave, arrive]")
    taken = {frozenset(e) for e in edges}
    out: dict[tuple[str, str], tuple[int, int]] = {}
    for i, c in enumerate(raw):
        if not isinstance(c, list) or len(c) != 4 or not all(isinstance(v, str) for v in c):
            raise MazeFormatError(
                f"{where}: curves[{i}] must be [a, b, leave, arrive] (names, and directions "
                f"east/north/west/south), got {c!r}"
            )
        a, b, lw, aw = c
        for p in (a, b):
            if p not in points:
                raise MazeFormatError(f"{where}: curve {a}-{b} names unknown point '{p}'")
        if a == b or frozenset((a, b)) in taken:
            raise MazeFormatError(
                f"{where}: curve {a}-{b} joins a point to itself or repeats an edge"
            )
        taken.add(frozenset((a, b)))
        dirs = []
        for w in (lw, aw):
            if w.lower() not in DIRECTION_WORDS:
                raise MazeFormatError(
                    f"{where}: curve {a}-{b}: {w!r} is not east, north, west or south"
                )
            dirs.append(DIRECTION_WORDS[w.lower()])
        leave, arrive = dirs
        (xa, ya), (xb, yb) = points[a], points[b]
        dx, dy = xb - xa, yb - ya
        (ux, uy), (vx, vy) = UNIT[leave], UNIT[arrive]
        if ux * vx + uy * vy < 0:
            raise MazeFormatError(f"{where}: curve {a}-{b} turns back on itself ({lw} to {aw})")
        if dx * ux + dy * uy <= 1.0 or dx * vx + dy * vy <= 1.0:
            raise MazeFormatError(
                f"{where}: curve {a}-{b}: {b} must lie ahead of {a} along both {lw} and {aw}"
            )
        if leave == arrive and abs(dx * uy - dy * ux) < 1.0:
            raise MazeFormatError(
                f"{where}: curve {a}-{b} is an S-bend with no sideways step: make it an edge"
            )
        r = min_radius(points[a], points[b], leave, arrive)
        if r < 8.0 - 1e-6:  # an 8 cm arc measures 7.999999 on its polyline: allowed
            raise MazeFormatError(
                f"{where}: curve {a}-{b} bends to a {r:.1f} cm radius; at least 8 cm (the "
                "array must keep the tape in view)"
            )
        out[(a, b)] = (leave, arrive)
    return out


def _curve_lines(
    points: dict[str, Point], curves: dict[tuple[str, str], tuple[int, int]], step: float
) -> dict[tuple[str, str], list[Point]]:
    """Each curve's polyline, no piece longer than ``step``."""
    from linefollow_sim.track.curves import polyline, resample

    return {
        k: resample(polyline(points[k[0]], points[k[1]], *v, 48), step) for k, v in curves.items()
    }


def _check_curve_geometry(
    where: str,
    points: dict[str, Point],
    edges: list[tuple[str, str]],
    curves: dict[tuple[str, str], tuple[int, int]],
    clearance_cm: float,
) -> None:
    """A curve's tape stays ``clearance_cm`` from every tape it does not meet at a point
    (checked on its polyline, away from its own ends). The pieces of every tape go into a
    spatial grid: each piece is compared only with those near it (near-linear; pair by
    pair, 100 curves took 53 s). The first violation in file order is reported."""
    lines: list[tuple[tuple[str, str], list[Point]]] = [
        (e, [points[e[0]], points[e[1]]]) for e in edges
    ]
    lines += list(_curve_lines(points, curves, clearance_cm / 2).items())
    near_cm = 2 * clearance_cm

    def near_shared(q: Point, shared: set[str]) -> bool:
        return min(math.hypot(q[0] - points[s][0], q[1] - points[s][1]) for s in shared) < near_cm

    grid = SpatialGrid(max(4.0 * clearance_cm, 10.0))
    pieces: list[tuple[int, int]] = []  # (line, piece index)
    for li, (_, pts) in enumerate(lines):
        for pi, (r, t) in enumerate(zip(pts, pts[1:])):
            grid.add_box(len(pieces), *_box(r, t, clearance_cm / 2))
            pieces.append((li, pi))
    for ci in range(len(edges), len(lines)):
        (a, b), pts = lines[ci]
        bad: list[tuple[int, int, int, float]] = []  # (line, piece, other piece, distance)
        for pi, (p, q) in enumerate(zip(pts, pts[1:])):
            for k in grid.near_box(*_box(p, q, clearance_cm / 2)):
                li, ri = pieces[k]
                if li == ci:
                    continue
                (c, d), other = lines[li]
                shared = {a, b} & {c, d}
                r, t = other[ri], other[ri + 1]
                if shared and (
                    near_shared(p, shared) or (near_shared(r, shared) and near_shared(t, shared))
                ):
                    continue
                # (a curve's short pieces by their boxes, as always; an angled edge's long
                # piece exactly: its box would reach far off its tape)
                far = li < len(edges) and not _axis(r, t)
                dist = _segment_distance(p, q, r, t) if far else _seg_distance(p, q, r, t)
                if dist < clearance_cm:
                    bad.append((li, pi, ri, dist))
        if bad:
            li, _, _, dist = min(bad)
            c, d = lines[li][0]
            raise MazeFormatError(
                f"{where}: curve {a}-{b} comes {dist:.2f} cm from {c}-{d}, closer "
                f"than twice the line width ({clearance_cm:.2f} cm)"
            )


def _check_start_goal(
    where: str, data: dict[str, Any], points: dict[str, Point], adjacency: dict[str, list[str]]
) -> None:
    for role in ("start", "goal"):
        p = data[role]
        if not isinstance(p, str) or p not in points:
            raise MazeFormatError(f"{where}: '{role}' names unknown point {p!r}")
        if role == "goal" and len(adjacency[p]) == 2:
            continue  # a pass-through end zone; its line is checked with the directions
        if len(adjacency[p]) != 1:
            also = " or in the middle of a straight line (two edges)" if role == "goal" else ""
            raise MazeFormatError(
                f"{where}: {role} point '{p}' must be a dead end (one edge){also}, "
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
        shown = ", ".join(unreached[:10]) + (
            f" and {len(unreached) - 10} more" if len(unreached) > 10 else ""
        )
        raise MazeFormatError(f"{where}: point(s) not connected to the start: {shown}")


def _check_end_zone(
    where: str,
    points: dict[str, Point],
    edges: list[tuple[str, str]],
    goal: str,
    opts: dict[str, float],
    curves: dict[tuple[str, str], tuple[int, int]] | None = None,
) -> None:
    """The end-zone square may hold only the last stretch of the goal's own edge (a curve
    measured along its tape, not its bounding box)."""
    half = opts["end_zone_size"] / 2
    gx, gy = points[goal]
    through = [e for e in edges if goal in e]
    if len(through) == 2:
        # A pass-through zone: the robot crosses it to look for the line on its far side,
        # then follows that line on; it needs a shortest edge's worth of it past the zone.
        for a, b in through:
            other = b if a == goal else a
            d = math.hypot(points[other][0] - gx, points[other][1] - gy)
            if d < half + MIN_EDGE_CM - _EPS_CM:
                raise MazeFormatError(
                    f"{where}: edge {a}-{b} through the end zone at goal '{goal}' is "
                    f"{d:.1f} cm long; a pass-through goal's edges must be at least "
                    f"{half + MIN_EDGE_CM:g} cm (half the zone and the {MIN_EDGE_CM:g} cm "
                    "shortest edge)"
                )
    lo, hi = (gx - half, gy - half), (gx + half, gy + half)
    width = opts["line_width"]
    lines = _curve_lines(points, curves or {}, width / 2)
    # The goal's own edge first: its other end inside the zone is the likelier mistake.
    for a, b in edges:
        if goal in (a, b):
            other = b if a == goal else a
            if _seg_distance(points[other], points[other], lo, hi) < width:
                raise MazeFormatError(
                    f"{where}: the end zone at goal '{goal}' ({opts['end_zone_size']:g} cm square) "
                    f"reaches point '{other}'; lengthen edge {a}-{b} or shrink 'end_zone_size'"
                )
    for a, b in edges:
        if goal in (a, b):
            continue
        line = lines.get((a, b), [points[a], points[b]])
        if (a, b) not in lines:  # a straight edge, at an angle or along an axis
            if _segment_box(line[0], line[-1], lo, hi) < width:
                raise MazeFormatError(
                    f"{where}: edge {a}-{b} runs through or next to the end zone at goal '{goal}'"
                )
            continue
        if _seg_distance(line[0], line[-1], lo, hi) >= width:
            continue  # its whole box is clear of the zone
        if any(_seg_distance(p, q, lo, hi) < width for p, q in zip(line, line[1:])):
            raise MazeFormatError(
                f"{where}: edge {a}-{b} runs through or next to the end zone at goal '{goal}'"
            )


def _check_lengths(
    where: str,
    points: dict[str, Point],
    edges: list[tuple[str, str]],
    curves: dict[tuple[str, str], tuple[int, int]] | None = None,
) -> None:
    """Edges at least MIN_EDGE_CM, any two points at least MIN_SEPARATION_CM apart."""
    from linefollow_sim.track.curves import length as curve_length

    curves = curves or {}
    for a, b in edges:
        (xa, ya), (xb, yb) = points[a], points[b]
        if (a, b) in curves:
            length = curve_length(points[a], points[b], *curves[(a, b)])
        else:
            length = math.hypot(xb - xa, yb - ya)
        if length < MIN_EDGE_CM - _EPS_CM:
            raise MazeFormatError(
                f"{where}: edge {a}-{b} is {length:.1f} cm long; the shortest edge the robot "
                f"maps is {MIN_EDGE_CM:g} cm (closer points merge in its map)"
            )
    names = list(points)
    grid = SpatialGrid(MIN_SEPARATION_CM)
    for k, name in enumerate(names):
        x, y = points[name]
        grid.add_box(k, x, y, x, y)
    close: list[tuple[int, int, float]] = []
    sep = MIN_SEPARATION_CM - _EPS_CM
    for k, name in enumerate(names):
        x, y = points[name]
        for m in grid.near_box(x - sep, y - sep, x + sep, y + sep):
            if m > k:
                d = math.hypot(points[names[m]][0] - x, points[names[m]][1] - y)
                if d < sep:
                    close.append((k, m, d))
    if close:
        k, m, d = min(close)
        raise MazeFormatError(
            f"{where}: points '{names[k]}' and '{names[m]}' are {d:.1f} cm apart; any two points "
            f"must be at least {MIN_SEPARATION_CM:g} cm apart (the robot tells points apart by "
            "where they are)"
        )


def graph_maze_from_mapping(data: dict[str, Any], source: str = "<memory>") -> Maze:
    """Validate a parsed v1/v2 maze table (points, edges, curves) and build the
    :class:`Maze` (SI units)."""
    where = source
    known = (
        set(REQUIRED_KEYS)
        | set(OPTIONAL_KEYS)
        | {"description", "imperfections", "version", "curves", "boxes", "gaps", "decoys"}
    )
    unknown = sorted(set(data) - known)
    if unknown:
        from linefollow_sim.track.formats.image import KEYS as IMAGE_KEYS

        hint = ""
        if set(unknown) & (IMAGE_KEYS - known):  # mm_per_px, threshold, ... without image
            hint = ' (an image track names its picture: image = "FILE.png")'
        raise MazeFormatError(f"{where}: unknown key(s): {unknown_keys_text(unknown, known)}{hint}")
    missing = [k for k in REQUIRED_KEYS if k not in data]
    if missing:
        raise MazeFormatError(f"{where}: missing required key(s): {', '.join(missing)}")
    name = data["name"]
    if not isinstance(name, str) or not name:
        raise MazeFormatError(f"{where}: 'name' must be a non-empty string")
    description = data.get("description", "")
    if not isinstance(description, str):
        raise MazeFormatError(f"{where}: 'description' must be a string")
    opts = _options(data, where)
    version = data.get("version", 1)
    if version not in (1, 2) or isinstance(version, bool):
        raise MazeFormatError(f"{where}: 'version' must be 1 or 2, got {version!r}")
    if "curves" in data and version != 2:
        raise MazeFormatError(f"{where}: 'curves' needs version = 2 (a v1 maze is straight)")
    points = _points(data, opts["scale"], where)
    edges = _edges(data, points, where, version == 2) if version == 1 or data["edges"] != [] else []
    curves = _curves(data, points, edges, where) if version == 2 else {}
    _check_geometry(where, points, edges, 2.0 * opts["line_width"])
    if curves:
        _check_curve_geometry(where, points, edges, curves, 2.0 * opts["line_width"])
        edges = edges + list(curves)
    adjacency: dict[str, list[str]] = {p: [] for p in points}
    for a, b in edges:
        adjacency[a].append(b)
        adjacency[b].append(a)
    # A contest floor (one with a start box) is followed, not mapped: its line may run
    # straight on through a point (a straight into a curve, a curve into the next).
    from linefollow_sim.track.formats.extras import box_roles

    roles = box_roles(data, where)  # its shape checked first: it sets the floor's kind
    _check_directions(
        where, points, adjacency, curves, "start" in roles, data["goal"], opts["line_width"]
    )
    _check_start_goal(where, data, points, adjacency)
    if "stop" not in roles:
        # (a stop box takes the end zone's place: no square is drawn at the goal)
        _check_end_zone(where, points, edges, data["goal"], opts, curves)
    _check_lengths(where, points, edges, curves)

    imperfections = imperfections_table(data, where)
    if imperfections is not None and imperfections.worn_edge_cm >= opts["line_width"] / 2:
        raise MazeFormatError(
            f"{where}: [imperfections] worn_edge_cm {imperfections.worn_edge_cm:g} must be below "
            f"half the line width ({opts['line_width'] / 2:g} cm): the tape would vanish"
        )
    cm = 0.01
    maze = Maze(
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
        imperfections=imperfections,
        curves={k: v for k, v in curves.items()},
        data=copy.deepcopy(data),
    )
    return _with_extras(maze, data, where, points, opts["line_width"])


def _with_extras(
    maze: Maze, data: dict[str, Any], where: str, points: dict[str, Point], line_cm: float
) -> Maze:
    """The maze with its contest extras (boxes, gaps, decoys: see :mod:`.extras`); the
    floor they must lie on is the points' extent grown by the raster's margin."""
    if not any(k in data for k in ("boxes", "gaps", "decoys")):
        return maze
    import dataclasses

    from linefollow_sim.track.formats.extras import (
        FLOOR_MARGIN_CM,
        boxes_from,
        decoys_from,
        gaps_apart,
        gaps_from,
        holds_line,
    )

    margin = FLOOR_MARGIN_CM
    xs = [p[0] for p in points.values()]
    ys = [p[1] for p in points.values()]
    floor = (min(xs) - margin, min(ys) - margin, max(xs) + margin, max(ys) + margin)
    text = f"the maze's points +- {margin:g} cm: ({floor[0]:g}, {floor[1]:g})-({floor[2]:g}, "
    text += f"{floor[3]:g}) cm"
    lengths: dict[tuple[str, str], float] = {}
    for a, b in maze.edges:
        lengths[(a, b)] = lengths[(b, a)] = maze.edge_length_m(a, b) * 100
    gaps = []
    for a, b, at, length in gaps_from(data, where, lengths):
        if (a, b) not in maze.edges:  # stored along the edge's own direction
            at = lengths[(a, b)] / 100 - at - length
            a, b = b, a
        gaps.append((a, b, at, length))
    gaps_apart(gaps, where)
    boxes = boxes_from(data, where, floor, line_cm, text, points[maze.start])
    stop = next((i for i, b in enumerate(boxes) if b.role == "stop"), None)
    if stop is not None and not holds_line(
        boxes[stop], [maze.edge_polyline(a, b) for a, b in maze.edges]
    ):
        raise MazeFormatError(
            f"{where}: 'boxes[{stop}]' (the stop box) holds none of the line: the robot "
            "follows the line into its stop box"
        )
    return dataclasses.replace(
        maze, boxes=boxes, gaps=tuple(gaps), decoys=decoys_from(data, where, floor)
    )


def imperfections_table(data: dict[str, Any], where: str) -> Any:
    """The maze file's ``[imperfections]`` (None without one), checked, errors naming the
    file and key (see :mod:`linefollow_sim.track.defects`)."""
    if "imperfections" not in data:
        return None
    from linefollow_sim.errors import ParamsError
    from linefollow_sim.toml_params import from_mapping
    from linefollow_sim.track.defects import FloorImperfections

    try:
        return from_mapping(FloorImperfections, data["imperfections"], where, "imperfections")
    except ParamsError as exc:
        raise MazeFormatError(str(exc)) from None


def graph_part(data: dict[str, Any], where: str) -> tuple[dict[str, Point], list[tuple[str, str]]]:
    """An image track's graph, as a maze file's ``points`` and ``edges`` (cm): checked as
    they are (names, numbers, edges between known points), not for the maze class."""
    for key in ("points", "edges"):
        if key not in data:
            raise MazeFormatError(f"{where}: a graph beside the image needs '{key}' too")
    points = _points(data, 1.0, where)
    return points, _edges(data, points, where)
