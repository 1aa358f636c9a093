"""Grading a robot's map against the maze (simulator side).

The map is in the robot's frame (start at (0, 0), heading north); the maze frame is the
file's. The known start pose takes one to the other. Map point ids are matched to maze
points through the junction grading: the k-th entry of the Point array after the start is
the point of the k-th exploration event (entries the firmware lists in ``passed``, bends it
found it had rounded unseen, stand for no event).

A bend (a point where the line bends by less than :data:`BEND_MAX_TURN_DEG` and goes on, no
other way) is not a junction: a follower rounds it as it rounds a curve, or reads it as a
turn. The map may hold it or not; one it leaves out is graded as part of the edge that
joins its neighbours (its length the sum of the two), as a curve is.
"""

from __future__ import annotations

import math
from typing import Any

from linefollow_sim.track.model import Maze

# A point where the line turns by less than this (deg) and goes on is a bend: a follower
# may round it unseen. A right-angle corner is a turn the paper's firmware always reads.
BEND_MAX_TURN_DEG = 80.0


def to_maze_frame(maze: Maze, x_m: float, y_m: float) -> tuple[float, float]:
    """A point of the robot's frame in the maze's frame (m)."""
    sx, sy, heading = maze.start_pose()
    phi = heading - math.pi / 2
    c, s = math.cos(phi), math.sin(phi)
    return sx + x_m * c - y_m * s, sy + x_m * s + y_m * c


def grade_map(maze: Maze, mapping: dict, grading: dict, tolerance_m: float = 0.06) -> dict:
    """truth: matches, max_point_error_cm, map_correct, path_optimal (and why not).

    ``map_correct``: every maze point is one map point and every map point one maze point,
    the edges are the maze's, and every map point lies within ``tolerance_m`` of its maze
    point (the goal: of the end-zone square), in the maze's frame.
    """
    points = mapping["point"]
    matches, problems = _match_points(maze, points, grading, mapping.get("passed") or [])
    errors = _placement(maze, mapping, matches, tolerance_m, problems)
    import networkx as nx  # here only: a run that maps nothing never imports it

    graph, rounded = _graph_without_rounded_bends(maze, matches)
    _check_points_and_edges(graph, points, matches, problems)
    plan_true_m, path_optimal = _plan_on_the_maze(nx, maze, graph, mapping, matches)
    nx_length = _robot_graph_shortest_m(nx, mapping)
    return {
        "matches": {str(k): v for k, v in matches.items()},
        "networkx_shortest_cm": round(nx_length * 100, 3) if nx_length is not None else None,
        "max_point_error_cm": round(max(errors) * 100, 3) if errors else None,
        "map_correct": not problems,
        "problems": problems,
        "path_optimal": path_optimal,
        "plan_true_length_cm": round(plan_true_m * 100, 3) if plan_true_m is not None else None,
        "shortest_path_cm": round(maze.shortest_path_length_m() * 100, 3),
        "bends_rounded": rounded,
    }


def bends(maze: Maze) -> list[str]:
    """The maze's bends: points with two ways that turn the line by less than
    :data:`BEND_MAX_TURN_DEG` (not the start or the goal), sorted."""
    out = []
    for p in sorted(maze.points):
        ways = maze.ways_at(p)
        if len(ways) != 2 or p in (maze.start, maze.goal):
            continue
        apart = abs(ways[1][0] - ways[0][0])
        turn = math.pi - min(apart, 2 * math.pi - apart)
        if abs(turn) < math.radians(BEND_MAX_TURN_DEG):
            out.append(p)
    return out


def _graph_without_rounded_bends(maze: Maze, matches: dict[int, str | None]) -> tuple[Any, list]:
    """The maze graph with each bend the map does not hold joined into one edge between
    its neighbours (length the sum; a bend whose neighbours are joined already, or are one
    point, stays), and the names of those bends."""
    g = maze.graph()
    named = {n for n in matches.values() if n is not None}
    rounded = []
    for p in bends(maze):
        if p in named:
            continue
        a, b = list(g.neighbors(p))[:2] if g.degree(p) == 2 else (None, None)
        if a is None or a == b or g.has_edge(a, b):
            continue
        length_m = g[a][p]["length_m"] + g[p][b]["length_m"]
        g.remove_node(p)
        g.add_edge(a, b, length_m=length_m)
        rounded.append(p)
    return g, rounded


def _match_points(
    maze: Maze, points: list[int], grading: dict, passed_at: list[int] | None = None
) -> tuple[dict[int, str | None], list[str]]:
    """Each map point's maze point (None: it stood for none or several), and the problems."""
    events = [e for e in grading["events"] if e["stage"] in ("explore", "return")]
    seen: dict[int, set[str | None]] = {0: {maze.start}}
    bent = set(bends(maze))
    passed = {i for i in passed_at or [] if isinstance(i, int)}
    e = 0
    for k, pid in enumerate(points[1:]):
        if k + 1 in passed:
            continue  # a bend the firmware says it rounded: no event stands for it
        truth = events[e]["point"] if e < len(events) else None
        e += 1
        if (truth is None or truth in bent) and pid == points[k]:
            # The point just left, named again (the firmware's reading of it once more
            # past a sharp corner or after a turn, or of a bend inside an edge it drove
            # before): no map point, no edge.
            continue
        seen.setdefault(pid, set()).add(truth)
    matches: dict[int, str | None] = {}
    problems: list[str] = []
    for pid, names in sorted(seen.items()):
        if len(names) == 1 and None not in names:
            matches[pid] = next(iter(names))
        else:
            matches[pid] = None
            problems.append(f"map point {pid} is {sorted(n or '?' for n in names)}")
    named = [n for n in matches.values() if n is not None]
    if len(set(named)) != len(named):
        problems.append("two map points are one maze point")
    # A point the firmware says it passed unseen must be a bend (a follower rounds no
    # junction and no right-angle turn without a reading).
    unbent = sorted({str(matches.get(points[i])) for i in passed if 0 < i < len(points)} - bent)
    if unbent:
        problems.append(f"passed unseen but not bends: {', '.join(unbent)}")
    return matches, problems


def _placement(
    maze: Maze,
    mapping: dict,
    matches: dict[int, str | None],
    tolerance_m: float,
    problems: list[str],
) -> list[float]:
    """Each matched map point's distance from its maze point (m); those farther than
    ``tolerance_m`` (the goal: from the end-zone square) added to ``problems``."""
    errors = []
    misplaced = []
    for pid, name in matches.items():
        if name is not None:
            x, y = to_maze_frame(maze, *mapping["coordinate"][pid])
            px, py = maze.points[name]
            errors.append(math.hypot(x - px, y - py))
            off = maze.end_zone_distance_m(x, y) if name == maze.goal else errors[-1]
            if off > tolerance_m:
                misplaced.append(f"{name} {off * 100:.1f} cm")
    if misplaced:
        problems.append(
            f"map points farther than {tolerance_m * 100:g} cm from the maze's: "
            + ", ".join(misplaced[:8])
        )
    return errors


def _check_points_and_edges(
    graph: Any, points: list[int], matches: dict[int, str | None], problems: list[str]
) -> None:
    """The maze points the map lacks, and whether its edges (consecutive Point-array
    entries) are the maze's (``graph``: the maze's, bends the map rounded joined), added
    to ``problems``."""
    map_edges = set()
    for a, b in zip(points, points[1:]):
        if a != b:
            ma, mb = matches.get(a), matches.get(b)
            map_edges.add(frozenset((ma or f"?{a}", mb or f"?{b}")))
    true_edges = {frozenset(e) for e in graph.edges}
    named = [n for n in matches.values() if n is not None]
    if set(named) != set(graph.nodes):
        missing = sorted(set(graph.nodes) - set(named))
        if missing:
            problems.append(f"maze points not on the map: {', '.join(missing)}")
    if map_edges != true_edges:
        extra, missing_edges = len(map_edges - true_edges), len(true_edges - map_edges)
        problems.append(f"edges differ: {extra} extra, {missing_edges} missing")


def _plan_on_the_maze(
    nx: Any, maze: Maze, g: Any, mapping: dict, matches: dict[int, str | None]
) -> tuple[float | None, bool]:
    """(the plan's length on the true maze ``g``, m, or None where it is not a maze path;
    whether it runs start to goal as short as the maze's shortest path)."""
    path = (mapping.get("plan") or {}).get("path") or []
    names = [matches.get(p) for p in path]
    if not path or None in names or not all(g.has_edge(a, b) for a, b in zip(names, names[1:])):
        return None, False
    true_m = sum(g[a][b]["length_m"] for a, b in zip(names, names[1:]))
    ends_right = names[0] == maze.start and names[-1] == maze.goal
    shortest = nx.shortest_path_length(g, maze.start, maze.goal, weight="length_m")
    return true_m, ends_right and abs(true_m - shortest) < 1e-9


def _robot_graph_shortest_m(nx: Any, mapping: dict) -> float | None:
    """Section IV on the simulator side: the robot's adjacency list (read off its Point
    array) as a networkx graph with lengths from its coordinates; networkx's Dijkstra must
    find the length the robot's own planner found (None: no goal on the map)."""
    robot_graph = nx.Graph()
    coords = mapping["coordinate"]
    for k, nbrs in mapping["adjacency"].items():
        for m in nbrs:
            a, b = int(k), int(m)
            robot_graph.add_edge(a, b, length_m=math.dist(coords[a], coords[b]))
    if mapping.get("goal") is None or not robot_graph.has_node(mapping["goal"]):
        return None
    length: float = nx.shortest_path_length(robot_graph, 0, mapping["goal"], weight="length_m")
    return length


def map_in_maze_frame(maze: Maze, mapping: dict) -> dict:
    """The report's ``map``: points and edges in the maze frame, cm."""
    pts = []
    for pid, (x, y) in enumerate(mapping["coordinate"]):
        mx, my = to_maze_frame(maze, x, y)
        pts.append(
            {
                "id": pid,
                "x": round(mx * 100, 3),
                "y": round(my * 100, 3),
                "type": mapping["type"][pid],
                "explored": mapping["explored"][pid],
            }
        )
    edges = []
    done = set()
    coords = mapping["coordinate"]
    for a, b in zip(mapping["point"], mapping["point"][1:]):
        key = (min(a, b), max(a, b))
        if a != b and key not in done:
            done.add(key)
            (xa, ya), (xb, yb) = coords[key[0]], coords[key[1]]
            edges.append([key[0], key[1], round(math.hypot(xb - xa, yb - ya) * 100, 3)])
    return {"points": pts, "edges": edges}


def fig3_table(mapping: dict) -> str:
    """The Point/Type/Explored/Coordinate arrays laid out like the paper's Fig. 3 (cm)."""
    points = mapping["point"]
    rows = {
        "Point": [str(p) for p in points],
        "Type": [str(mapping["type"][p]) for p in points],
        "Explored": [str(mapping["explored"][p]) for p in points],
        "CoOr_X": [f"{mapping['coordinate'][p][0] * 100:.1f}" for p in points],
        "CoOr_Y": [f"{mapping['coordinate'][p][1] * 100:.1f}" for p in points],
    }
    width = max(6, *(len(v) for vals in rows.values() for v in vals)) + 1
    lines = [f"{name:<9}" + "".join(f"{v:>{width}}" for v in vals) for name, vals in rows.items()]
    adj = mapping["adjacency"]
    lines.append("")
    lines += [f"{k} -> {', '.join(str(v) for v in vs)}" for k, vs in adj.items()]
    return "\n".join(lines)
