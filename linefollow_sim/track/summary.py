"""What a maze file holds, in the numbers a robot's designer checks before a run."""

from __future__ import annotations

import math
from typing import Any

from linefollow_sim.track.model import Maze, PointKind


def loop_count(maze: Maze) -> int:
    """Independent loops (the graph's cycle rank: edges - points + connected parts)."""
    seen: set[str] = set()
    parts = 0
    for p in maze.points:
        if p in seen:
            continue
        parts += 1
        todo = [p]
        seen.add(p)
        while todo:
            for n in maze.neighbours(todo.pop()):
                if n not in seen:
                    seen.add(n)
                    todo.append(n)
    return len(maze.edges) - len(maze.points) + parts


def summarise(maze: Maze) -> dict[str, Any]:
    """Points, junctions by kind, lengths (cm), loops, and the solvers' classes.

    Section II's preference array solves loop-free mazes (a tree: every way leads back
    only the way it came); Section III's mapping also handles loops.
    """
    out = _image_summary(maze) if not maze.graph_known else _graph_summary(maze)
    if maze.boxes:  # a contest floor
        out["boxes"] = [b.as_dict() for b in maze.boxes]
    return out


def _graph_summary(maze: Maze) -> dict[str, Any]:
    kinds = {k.value: 0 for k in PointKind}
    for p in maze.points:
        kinds[maze.kind(p).value] += 1
    lengths = [(maze.edge_length_m(a, b), a, b) for a, b in maze.edges]
    shortest, sa, sb = min(lengths)
    loops = loop_count(maze)
    x0, y0, x1, y1 = maze.bounds_m()
    out: dict[str, Any] = {
        "name": maze.name,
        "file": maze.source,
        "points": len(maze.points),
        "edges": len(maze.edges),
        "junctions": kinds["t"] + kinds["cross"],
        "kinds": kinds,
        "tape_cm": round(sum(x[0] for x in lengths) * 100, 1),
        "shortest_path_cm": round(maze.shortest_path_length_m() * 100, 1),
        "smallest_edge": {"cm": round(shortest * 100, 1), "from": sa, "to": sb},
        "loops": loops,
        "section_ii_class": loops == 0,
        "size_cm": [round((x1 - x0) * 100, 1), round((y1 - y0) * 100, 1)],
        "start": maze.start,
        "goal": maze.goal,
        "end_zone_cm": round(maze.end_zone_size_m * 100, 1),
        "line_width_cm": round(maze.line_width_m * 100, 2),
    }
    if maze.angled:
        out["angled_points"] = sum(not maze.is_square(p) for p in maze.points)
        out["least_way_angle_deg"] = round(least_way_angle_deg(maze), 1)
    return out


def least_way_angle_deg(maze: Maze) -> float:
    """The closest two ways at any point of the maze (degrees; 360 with none)."""
    least = 360.0
    for p in maze.points:
        ways = [a for a, _ in maze.ways_at(p)]  # by angle: neighbours in cyclic order
        for k in range(len(ways) if len(ways) > 1 else 0):
            gap = math.degrees((ways[(k + 1) % len(ways)] - ways[k]) % (2 * math.pi))
            least = min(least, gap, 360.0 - gap)
    return least


def _image_summary(maze: Maze) -> dict[str, Any]:
    (sx, sy), (fx, fy) = maze.points[maze.start], maze.points[maze.goal]
    return {
        "name": maze.name,
        "file": maze.source,
        "image": maze.image.path if maze.image else None,
        "size_cm": [round(maze.image.width_m * 100, 1), round(maze.image.height_m * 100, 1)],
        "start_cm": [round(sx * 100, 1), round(sy * 100, 1)],
        "start_heading_deg": round(math.degrees(maze.start_heading_rad or 0.0), 1),
        "finish_cm": [round(fx * 100, 1), round(fy * 100, 1)],
        "end_zone_cm": round(maze.end_zone_size_m * 100, 1),
        "laps": maze.laps,
        "graph": False,
    }


def format_summary(s: dict[str, Any]) -> str:
    """The summary as a few lines of text."""
    return "\n".join([_format(s)] + [_box_line(b) for b in s.get("boxes", [])])


def _box_line(b: dict[str, Any]) -> str:
    w, length = b["size_cm"]
    x, y = b["centre_cm"]
    return (
        f"  {b['role']} box {w:g} x {length:g} cm at ({x:g}, {y:g}) cm, heading "
        f"{b['heading_deg']:g} deg (a contest floor: --algorithm follow)"
    )


def _format(s: dict[str, Any]) -> str:
    if s.get("graph") is False:
        race = f"; a race of {s['laps']} laps (run races it)" if s["laps"] else ""
        return "\n".join(
            [
                f"{s['file']}: ok, image track {s['name']!r} ({s['image']})",
                f"  {s['size_cm'][0]:g} x {s['size_cm'][1]:g} cm; start {s['start_cm']} cm heading "
                f"{s['start_heading_deg']:g} deg; finish {s['finish_cm']} cm (end zone "
                f"{s['end_zone_cm']:g} cm){race}",
                "  no graph beside the image: runs are graded by where they end, not by a map",
            ]
            + ([f"  start pose: {s['start_check']['text']}"] if "start_check" in s else [])
        )
    k = s["kinds"]
    e = s["smallest_edge"]
    roles = [b["role"] for b in s.get("boxes", [])]
    zone = "the stop box" if "stop" in roles else f"end zone {s['end_zone_cm']:g} cm"
    solvers = (
        "in Section II's class (loop-free): preference, hand rules and mapping all apply"
        if s["section_ii_class"]
        else "outside Section II's class (it has loops): use --algorithm mapping"
    )
    if "start" in roles:  # the maze algorithms read a box edge as a junction
        solvers = (
            "a contest floor: for --algorithm follow (run's default here), not the maze algorithms"
        )
    lines = [
        f"{s['file']}: ok, maze {s['name']!r}",
        f"  {s['points']} points, {s['edges']} edges, {s['tape_cm']:g} cm of tape, "
        f"{s['size_cm'][0]:g} x {s['size_cm'][1]:g} cm",
        f"  junctions: {s['junctions']} ({k['t']} T, {k['cross']} cross); {k['corner']} corners, "
        f"{k['dead_end']} dead ends",
        f"  start {s['start']}, goal {s['goal']} ({zone}); shortest "
        f"path {s['shortest_path_cm']:g} cm",
        f"  smallest edge {e['cm']:g} cm ({e['from']}-{e['to']}); line {s['line_width_cm']:g} cm",
        f"  loops: {s['loops']}; {solvers}",
    ]
    if "angled_points" in s:
        lines.append(
            f"  angles: {s['angled_points']} points with ways at other angles than 90 degrees, "
            f"the closest two ways {s['least_way_angle_deg']:g} degrees apart (the built-in "
            "firmware reads right angles only: docs/mapping.md)"
        )
    return "\n".join(lines)
