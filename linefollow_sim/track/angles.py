"""Angled lines for generated mazes (format v2): straights at any angle, Y junctions and
45-degree branches, made from a generated axis maze.

Three ways to take a right angle out of the maze, each a candidate place:

- ``chamfer`` C: a corner's two straights replaced by one straight between their far ends
  (a line at whatever angle the two runs give, between two junctions or corners);
- ``swing`` B: a dead end's straight turned 45 degrees about its other end, either way
  (a 45-degree branch where that end is a junction);
- ``fork`` J: a T junction whose two arms run on in one line moved back along its stem by
  between a third and the whole of its shorter arm (the arms then leave it as a Y).

A share of the candidates is tried in a seeded random order; each change is kept only if
the maze still validates (:mod:`linefollow_sim.track.formats.maze`: ways at least
``min_way_angle_deg`` apart, tapes clear of each other, edges long enough). The straights
within two points of the start and the goal's stay as they were (as ``--curves`` keeps
them): the robot's frame is set up on them.
"""

from __future__ import annotations

import math
import random

Point = list[float]


def _links(data: dict) -> dict[str, list[str]]:
    """Neighbours along straight edges and curves alike."""
    adj: dict[str, list[str]] = {n: [] for n in data["points"]}
    for a, b in [tuple(e) for e in data["edges"]] + [tuple(c[:2]) for c in data.get("curves", [])]:
        adj[a].append(b)
        adj[b].append(a)
    return adj


def _candidates(data: dict) -> list[tuple[str, str]]:
    """(kind, point) for every place an angle could go, in a fixed order."""
    pts = data["points"]
    adj = _links(data)
    straight = {frozenset(e) for e in data["edges"]}
    near_start = {data["start"]} | set(adj[data["start"]])
    near_start |= {m for n in near_start for m in adj[n]}
    keep = near_start | {data["goal"]} | set(adj[data["goal"]])
    out: list[tuple[str, str]] = []
    for p in sorted(pts):
        nbrs = adj[p]
        if p in keep or not all(frozenset((p, n)) in straight for n in nbrs):
            continue
        if len(nbrs) == 1:
            out.append(("swing", p))
        elif len(nbrs) == 2 and not set(nbrs) & keep:
            out.append(("chamfer", p))
        elif len(nbrs) == 3:
            out.append(("fork", p))
    return out


def _replace(edges: list[list[str]], old: tuple[str, str], new: tuple[str, str]) -> None:
    edges.remove([*old] if [*old] in edges else [old[1], old[0]])
    edges.append([*new])


def _angled(data: dict, kind: str, p: str, rng: random.Random) -> dict | None:
    """``data`` with one place angled (a new table), or None where it does not apply."""
    pts: dict[str, Point] = {k: list(v) for k, v in data["points"].items()}
    edges = [list(e) for e in data["edges"]]
    adj = _links(data)
    x, y = pts[p]
    if kind == "swing":
        (a,) = adj[p]
        ax, ay = pts[a]
        turn = math.radians(45.0) * rng.choice((-1, 1))
        c, s = math.cos(turn), math.sin(turn)
        dx, dy = x - ax, y - ay
        pts[p] = [round(ax + c * dx - s * dy, 1), round(ay + s * dx + c * dy, 1)]
    elif kind == "chamfer":
        a, b = sorted(adj[p])
        if [a, b] in edges or [b, a] in edges:
            return None
        edges.remove([a, p] if [a, p] in edges else [p, a])
        _replace(edges, (p, b), (a, b))
        del pts[p]
    else:
        arms = [n for n in adj[p] if _opposite(pts, p, n, adj[p])]
        if len(arms) != 2:
            return None  # no two arms in one line (or a cross)
        (stem,) = set(adj[p]) - set(arms)
        sx, sy = pts[stem][0] - x, pts[stem][1] - y
        run = math.hypot(sx, sy)
        shortest = min(math.hypot(pts[n][0] - x, pts[n][1] - y) for n in arms)
        back = min(rng.uniform(shortest / 3, shortest), run / 2)
        pts[p] = [round(x + sx / run * back, 1), round(y + sy / run * back, 1)]
    return {**data, "version": 2, "points": pts, "edges": edges}


def _opposite(pts: dict[str, Point], p: str, n: str, nbrs: list[str]) -> bool:
    """Whether another neighbour of ``p`` lies straight across it from ``n``."""
    (x, y), (nx_, ny_) = pts[p], pts[n]
    ux, uy = nx_ - x, ny_ - y
    for m in nbrs:
        vx, vy = pts[m][0] - x, pts[m][1] - y
        if m != n and abs(ux * vy - uy * vx) < 1e-9 and ux * vx + uy * vy < 0:
            return True
    return False


def add_angles(data: dict, share: float, seed: int) -> dict:
    """Angle a ``share`` (0..1) of the maze's candidate places (see the module's list);
    each change kept only where the maze still validates. Deterministic for a seed."""
    from linefollow_sim.errors import MazeFormatError
    from linefollow_sim.track.formats import maze_from_mapping

    if not 0.0 <= share <= 1.0:
        raise ValueError("angles must be a fraction between 0 and 1")
    rng = random.Random(seed * 6271 + 29)
    cands = _candidates(data)
    rng.shuffle(cands)
    want = round(share * len(cands))
    done, used = 0, set[str]()
    for kind, p in cands:
        if done >= want:
            break
        near = {p, *_links(data).get(p, [])}
        if p not in data["points"] or used & near:
            continue  # gone in a chamfer, or beside a place already angled
        changed = _angled(data, kind, p, rng)
        if changed is None:
            continue
        try:
            maze_from_mapping(changed, "<generated>")
        except MazeFormatError:
            continue
        data = changed
        used |= near
        done += 1
    return data
