"""Random v1 mazes: an irregular grid, a random spanning tree, extra edges for loops.

The grid's columns and rows are spaced irregularly (each gap drawn between ``min_gap_cm``
and ``max_gap_cm``). A random spanning tree joins every grid node (so every dead end and
branch is reachable); a fraction ``loops`` of the remaining grid edges is added back to
make loops. Straight-through degree-2 nodes are merged away (a robot cannot see them).
The start is a dead end at one side, the goal the dead end farthest from it by path
length. The result always passes the format's validation.
"""

from __future__ import annotations

import random
from collections import deque
from pathlib import Path

from linefollow_sim.track.formats import maze_from_mapping
from linefollow_sim.track.model import Maze

MAX_GRID = 100  # 100 x 100 nodes is already a 30 m floor


def generate_mapping(
    cols: int,
    rows: int,
    loops: float,
    seed: int,
    min_gap_cm: float = 20.0,
    max_gap_cm: float = 45.0,
    curves: float = 0.0,
    angles: float = 0.0,
) -> dict:
    """The maze as a v1 file's table (cm), ready for ``maze_from_mapping`` or TOML; with
    ``curves`` above 0, a v2 table with that share of its bendable places bent (see
    :func:`add_curves`); with ``angles`` above 0, that share of its right angles taken
    out (lines at other angles, Y junctions, 45-degree branches: see
    :func:`linefollow_sim.track.angles.add_angles`), after the curves."""
    _check_sizes(cols, rows, loops, angles)
    rng = random.Random(seed)  # one stream, drawn in this order: the mazes are its seed's
    xs = _grid_lines(rng, cols, min_gap_cm, max_gap_cm)
    ys = _grid_lines(rng, rows, min_gap_cm, max_gap_cm)
    nodes = [(i, j) for i in range(cols) for j in range(rows)]
    adj, tree = _spanning_tree(rng, cols, rows)
    start, goal = _start_and_goal(adj, nodes, xs, ys)
    _add_loops(rng, adj, tree, loops, (start, goal))
    _merge_straight_through(adj, nodes, (start, goal))
    alive = [n for n in nodes if adj[n]]
    name = {n: f"P{n[0]}_{n[1]}" for n in alive}
    name[start], name[goal] = "S", "F"
    edge_list = sorted({tuple(sorted((name[a], name[b]))) for a in alive for b in adj[a]})
    command = f"linefollow-sim generate --cols {cols} --rows {rows} --loops {loops:g} --seed {seed}"
    extra = f" --curves {curves:g}" if curves > 0 else ""
    extra += f" --angles {angles:g}" if angles > 0 else ""
    data = {
        "name": f"generated-{cols}x{rows}-loops{loops:g}-seed{seed}"
        + (f"-curves{curves:g}" if curves > 0 else "")
        + (f"-angles{angles:g}" if angles > 0 else ""),
        "description": command + extra,
        "start": "S",
        "goal": "F",
        "edges": [list(e) for e in edge_list],
        "points": {name[n]: [xs[n[0]], ys[n[1]]] for n in alive},
    }
    if curves > 0:
        data = add_curves(data, curves, seed)
    if angles > 0:
        from linefollow_sim.track.angles import add_angles

        data = add_angles(data, angles, seed)
    return data


_Node = tuple[int, int]


def _check_sizes(cols: int, rows: int, loops: float, angles: float) -> None:
    if not 0.0 <= angles <= 1.0:
        raise ValueError("angles must be a fraction between 0 and 1")
    if cols < 2 or rows < 2:
        raise ValueError("a generated maze needs at least 2 columns and 2 rows")
    if cols > MAX_GRID or rows > MAX_GRID:
        raise ValueError(f"a generated maze has at most {MAX_GRID} columns and rows")
    if not 0.0 <= loops <= 1.0:
        raise ValueError("loops must be a fraction between 0 and 1")


def _grid_lines(rng: random.Random, n: int, min_gap_cm: float, max_gap_cm: float) -> list[float]:
    """The ``n`` grid lines of one axis (cm from the first), gaps drawn between the bounds."""
    at = [0.0]
    for _ in range(n - 1):
        at.append(at[-1] + round(rng.uniform(min_gap_cm, max_gap_cm)))
    return at


def _grid_neighbours(n: _Node, cols: int, rows: int) -> list[_Node]:
    i, j = n
    return [
        (a, b)
        for a, b in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1))
        if 0 <= a < cols and 0 <= b < rows
    ]


def _spanning_tree(
    rng: random.Random, cols: int, rows: int
) -> tuple[dict[_Node, set[_Node]], set[frozenset]]:
    """A random spanning tree of the grid (randomised depth-first search: long corridors,
    many dead ends), from a random node of the bottom row: (adjacency, its edges)."""
    start_node = (rng.randrange(cols), 0)
    tree: set[frozenset] = set()
    seen = {start_node}
    stack = [start_node]
    while stack:
        n = stack[-1]
        fresh = [m for m in _grid_neighbours(n, cols, rows) if m not in seen]
        if not fresh:
            stack.pop()
            continue
        m = rng.choice(fresh)
        seen.add(m)
        tree.add(frozenset((n, m)))
        stack.append(m)
    adj: dict[_Node, set[_Node]] = {(i, j): set() for i in range(cols) for j in range(rows)}
    for e in tree:
        a, b = tuple(e)
        adj[a].add(b)
        adj[b].add(a)
    return adj, tree


def _start_and_goal(
    adj: dict[_Node, set[_Node]], nodes: list[_Node], xs: list[float], ys: list[float]
) -> tuple[_Node, _Node]:
    """The start: a dead end of the tree, on the bottom row if one is there; the goal: the
    dead end farthest from it along the tree."""
    leaves = [n for n in nodes if len(adj[n]) == 1]
    bottom = [n for n in leaves if n[1] == 0]
    start = bottom[0] if bottom else leaves[0]
    dist = {start: 0.0}
    queue = deque([start])
    while queue:
        n = queue.popleft()
        for m in adj[n]:
            if m not in dist:
                dist[m] = dist[n] + abs(xs[m[0]] - xs[n[0]]) + abs(ys[m[1]] - ys[n[1]])
                queue.append(m)
    return start, max((n for n in leaves if n != start), key=lambda n: dist[n])


def _add_loops(
    rng: random.Random,
    adj: dict[_Node, set[_Node]],
    tree: set[frozenset],
    loops: float,
    ends: tuple[_Node, _Node],
) -> None:
    """That share of the grid's edges outside the tree added, none touching the start or
    the goal (``ends``)."""
    nodes = list(adj)
    cols = 1 + max(n[0] for n in nodes)
    rows = 1 + max(n[1] for n in nodes)
    grid = {frozenset((n, m)) for n in nodes for m in _grid_neighbours(n, cols, rows)}
    others = sorted(
        (e for e in grid - tree if ends[0] not in e and ends[1] not in e),
        key=lambda e: sorted(e),
    )
    rng.shuffle(others)
    for e in others[: round(loops * len(others))]:
        a, b = tuple(e)
        adj[a].add(b)
        adj[b].add(a)


def _merge_straight_through(
    adj: dict[_Node, set[_Node]], nodes: list[_Node], ends: tuple[_Node, _Node]
) -> None:
    """Each node with two ways straight through it (not the start or goal) merged into
    one edge, in the nodes' order."""

    def straight(n: _Node) -> bool:
        if len(adj[n]) != 2 or n in ends:
            return False
        a, b = adj[n]
        return a[0] == b[0] == n[0] or a[1] == b[1] == n[1]

    for n in nodes:
        if straight(n):
            a, b = adj[n]
            adj[a].discard(n)
            adj[b].discard(n)
            adj[a].add(b)
            adj[b].add(a)
            adj[n] = set()


# S-bends the generator draws: a sideways step of at least this much, and this share of
# the run (the mapping tells an S-bend from a straight by how far it ends to the side:
# see MappingNavigator._side_step), on a run of at most MAX_SBEND_RUN_CM.
MIN_STEP_CM = 12.0
MIN_STEP_SHARE = 0.15
MAX_STEP_SHARE = 0.3  # steeper, and the followers arrive at the next junction askew
MAX_SBEND_RUN_CM = 90.0
MIN_CURVE_RADIUS_CM = 10.0  # the format allows 8 cm; the followers' margin


def _unit(a: list, b: list) -> tuple[int, float]:
    """(direction number, length) of the axis-aligned vector a -> b (cm)."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    if abs(dx) >= abs(dy):
        return (1 if dx > 0 else 3), abs(dx)
    return (2 if dy > 0 else 4), abs(dy)


def _curve_candidates(data: dict) -> list[tuple]:
    """Ways to bend the maze's tape, each (kind, names...): ``corner`` C (a right-angle
    corner rounded into one curve), ``zigzag`` C1 C2 (two corners turning back to the
    first heading: one S-bend), ``stub`` B (a dead end moved sideways: its edge an
    S-bend). The edges within two points of the start, and the goal's, stay straight."""
    pts, edges = data["points"], [tuple(e) for e in data["edges"]]
    adj: dict[str, list[str]] = {n: [] for n in pts}
    for a, b in edges:
        adj[a].append(b)
        adj[b].append(a)
    # Straight near the start: the mapping turns a curve into its map by the frame the
    # straight segments before it showed (one alone cannot show the encoders' turn error).
    near_start = {data["start"]} | set(adj[data["start"]])
    near_start |= {m for n in near_start for m in adj[n]}
    keep = near_start | {data["goal"]} | set(adj[data["goal"]])
    out: list[tuple] = []
    for c in sorted(pts):
        if c in keep:
            continue
        if len(adj[c]) == 1:
            out.append(("stub", c))
        elif len(adj[c]) == 2:
            out.append(("corner", c))
            for d in sorted(adj[c]):
                if d not in keep and len(adj[d]) == 2 and c < d:
                    out.append(("zigzag", c, d))
    return out


def _bend(data: dict, cand: tuple, rng: random.Random) -> dict | None:
    """``data`` with one candidate bent (a new table), or None where it does not fit."""
    pts = {k: list(v) for k, v in data["points"].items()}
    edges = [list(e) for e in data["edges"]]
    curves = [list(c) for c in data.get("curves", [])]
    words = {1: "east", 2: "north", 3: "west", 4: "south"}

    def nbrs(n: str) -> list[str]:  # along straight edges and curves alike
        links = edges + [c[:2] for c in curves]
        return sorted([b for a, b in links if a == n] + [a for a, b in links if b == n])

    def drop(a: str, b: str) -> None:
        edges.remove([a, b] if [a, b] in edges else [b, a])

    kind = cand[0]
    if kind == "stub":
        (b,) = cand[1:]
        (a,) = nbrs(b)
        if [a, b] not in edges and [b, a] not in edges:
            return None  # its edge is a curve already
        way, run = _unit(pts[a], pts[b])
        # Sideways by the step; further on too where the run is too short for it.
        step = round(rng.uniform(MIN_STEP_CM, 1.5 * MIN_STEP_CM))
        longer = max(run, round(step / rng.uniform(MIN_STEP_SHARE, MAX_STEP_SHARE)))
        if longer > MAX_SBEND_RUN_CM:
            return None
        axis = 0 if way in (2, 4) else 1  # the sideways axis
        ux, uy = (1, 0) if way == 1 else (0, 1) if way == 2 else (-1, 0) if way == 3 else (0, -1)
        pts[b][0] += ux * (longer - run)
        pts[b][1] += uy * (longer - run)
        pts[b][axis] += step * rng.choice((-1, 1))
        drop(a, b)
        curves.append([a, b, words[way], words[way]])
    else:
        corners = cand[1:]
        ends = [n for c in corners for n in nbrs(c) if n not in corners]
        if len(ends) != 2 or ends[0] == ends[1] or sorted(ends) in (sorted(e) for e in edges):
            return None
        a, b = ends
        chain = [a, *corners, b] if nbrs(corners[0]).count(a) else [a, *corners[::-1], b]
        leave, _ = _unit(pts[chain[0]], pts[chain[1]])
        arrive, _ = _unit(pts[chain[-2]], pts[chain[-1]])
        if any([u, v] not in edges and [v, u] not in edges for u, v in zip(chain, chain[1:])):
            return None  # a link is a curve already
        if kind == "zigzag" and leave != arrive:
            return None  # a U or a staircase's turn: not an S-bend
        if kind == "corner":
            # The rounded corner's arc runs straight into the end of its shorter run: no
            # junction there (the robot reads a junction along a straight line).
            _, run_a = _unit(pts[a], pts[chain[1]])
            _, run_b = _unit(pts[chain[1]], pts[b])
            arc_ends = [a] if run_a < run_b else [b] if run_b < run_a else [a, b]
            if any(len(nbrs(n)) > 2 for n in arc_ends):
                return None
        if kind == "zigzag":
            _, step_cm = _unit(pts[chain[1]], pts[chain[2]])
            along = 1 if leave in (2, 4) else 0
            run = abs(pts[b][along] - pts[a][along])
            low = max(MIN_STEP_CM, MIN_STEP_SHARE * run)
            if not low <= step_cm <= MAX_STEP_SHARE * run or run > MAX_SBEND_RUN_CM:
                return None
        for u, v in zip(chain, chain[1:]):
            drop(u, v)
        for c in corners:
            del pts[c]
        curves.append([a, b, words[leave], words[arrive]])
    return {**data, "version": 2, "points": pts, "edges": edges, "curves": curves}


def add_curves(data: dict, share: float, seed: int) -> dict:
    """Bend a ``share`` (0..1) of the maze's bendable places (see _curve_candidates) into
    curves and S-bends; each bend is kept only if the maze still validates and its curves
    bend no tighter than ``MIN_CURVE_RADIUS_CM``. Deterministic for a seed."""
    from linefollow_sim.errors import MazeFormatError
    from linefollow_sim.track.curves import DIRECTION_WORDS, min_radius

    if not 0.0 <= share <= 1.0:
        raise ValueError("curves must be a fraction between 0 and 1")
    rng = random.Random(seed * 7919 + 17)
    cands = _curve_candidates(data)
    rng.shuffle(cands)
    want = round(share * len(cands))
    done, used = 0, set[str]()
    for cand in cands:
        if done >= want:
            break
        if used & set(cand[1:]):
            continue  # a point already bent away, or moved
        bent = _bend(data, cand, rng)
        if bent is None:
            continue
        a, b, lw, aw = bent["curves"][-1]
        pa, pb = bent["points"][a], bent["points"][b]
        leave, arrive = DIRECTION_WORDS[lw], DIRECTION_WORDS[aw]
        try:
            if min_radius(tuple(pa), tuple(pb), leave, arrive) < MIN_CURVE_RADIUS_CM:
                continue
            maze_from_mapping(bent, "<generated>")
        except (MazeFormatError, ValueError, ZeroDivisionError):
            continue
        data = bent
        used |= set(cand[1:]) | {a, b}
        done += 1
    return data


def generate(
    cols: int, rows: int, loops: float, seed: int, curves: float = 0.0, angles: float = 0.0
) -> Maze:
    """A validated random maze (``curves``: the share of bendable places bent; ``angles``:
    the share of right angles taken out)."""
    data = generate_mapping(cols, rows, loops, seed, curves=curves, angles=angles)
    return maze_from_mapping(data, f"<{data['name']}>")


def junction_count(maze: Maze) -> int:
    """Points with three or four ways."""
    return sum(1 for p in maze.points if len(maze.neighbours(p)) >= 3)


def write_maze_toml(path: Path, data: dict) -> None:
    """Write a generated maze as a v1 file (v2 with curves)."""
    lines = [f"# {data['description']}"]
    if data.get("version", 1) != 1:
        lines.append(f"version = {data['version']}")
    lines += [
        f'name = "{data["name"]}"',
        f'description = "{data["description"]}"',
        f'start = "{data["start"]}"',
        f'goal = "{data["goal"]}"',
        "edges = [",
    ]
    lines += [f'  ["{a}", "{b}"],' for a, b in data["edges"]]
    lines += ["]"]
    if data.get("curves"):
        lines += ["curves = [   # from, to, leaving heading, arriving heading"]
        lines += [f'  ["{a}", "{b}", "{lw}", "{aw}"],' for a, b, lw, aw in data["curves"]]
        lines += ["]"]
    lines += ["", "[points]   # cm"]
    lines += [f"{n} = [{x:g}, {y:g}]" for n, (x, y) in data["points"].items()]
    if data.get("imperfections"):
        from linefollow_sim.toml_params import toml_value

        lines += ["", "[imperfections]"]
        lines += [f"{k} = {toml_value(v)}" for k, v in data["imperfections"].items()]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")
