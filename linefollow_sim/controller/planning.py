"""Section IV on the robot: its map as a graph, shortest path and shortest-time path.

Plain Python (``heapq``): the controller plans on board. The simulator side checks the
answers against networkx.

- A graph is ``{node: [(neighbour, length_m), ...]}``, undirected (each edge listed at
  both ends), neighbours in the order the edges were found: lists, not dicts, because
  MicroPython's dicts do not keep insertion order and the search must break ties the
  same way on the robot as in the simulator.
- ``dijkstra`` / ``astar``: shortest path by length; A* uses the straight-line distance
  between the nodes' coordinates, which never overestimates, so both give the same length.
- ``fastest_path``: the paper names a "shortest time path" but does not define it. Time is
  not length: every stop-and-turn at a point costs seconds, and passing a junction
  straight on costs the slow-down of crossing it. So the search runs over states
  (point, heading on arrival) and charges, on top of ``length / cruise speed``, the turn the
  robot must make at each point (none, left, right or round), with figures the robot
  measured itself while exploring (:class:`TimeModel`).
"""

import heapq
import math
from array import array

from linefollow_sim.controller.directions import length, relative_turn
from linefollow_sim.controller.vocab import BACK, LEFT, RIGHT, STRAIGHT


class TimeModel:
    """Figures the robot measures while it explores, for time costs. Seconds and m/s.

    Defaults are used until something has been measured.
    """

    def __init__(self) -> None:
        self.cruise_mps = 0.4
        self.turn_s = {LEFT: 0.6, RIGHT: 0.6, BACK: 0.9}
        self.pass_s = 0.1  # time lost crossing a junction straight on, over cruising
        self._samples: dict = {}
        self._cruise = [0.0, 0.0]

    def add_cruise(self, distance_m: float, seconds: float) -> None:
        self._cruise[0] += distance_m
        self._cruise[1] += seconds
        if self._cruise[1] > 0:
            self.cruise_mps = self._cruise[0] / self._cruise[1]

    def add_turn(self, turn: str, seconds: float) -> None:
        # The values themselves in one buffer (a double holds MicroPython's single float
        # exactly): a list would keep every sample's float object, each made wherever the
        # heap had a hole at the turn's end, to the end of the run.
        samples = self._samples.setdefault(turn, array("d"))
        samples.append(seconds)
        mean = sum(samples) / len(samples)
        if turn == STRAIGHT:
            self.pass_s = mean
        else:
            self.turn_s[turn] = mean

    def turn_cost_s(self, turn: str) -> float:
        if turn == STRAIGHT:
            return self.pass_s
        cost = self.turn_s.get(turn)
        if cost is not None:
            return cost
        # A turn at another angle, not measured as such: charged by its angle.
        from linefollow_sim.controller.way_angles import angled_turn_cost_s, way_angle

        side = self.turn_s[LEFT] if way_angle(turn) > 0 else self.turn_s[RIGHT]
        return angled_turn_cost_s(turn, side, self.turn_s[BACK])

    def as_dict(self) -> dict:
        samples = {}
        for k in self._samples:
            samples[k] = len(self._samples[k])
        return {
            "cruise_mps": self.cruise_mps,
            "turn_s": dict(self.turn_s),
            "pass_s": self.pass_s,
            "samples": samples,
        }


def edge_length(graph: dict, a: int, b: int) -> float:
    """Length of edge a-b (KeyError if the graph has none)."""
    for m, w in graph[a]:
        if m == b:
            return w
    raise KeyError((a, b))


def _path(prev: dict, goal: object) -> list:
    out = [goal]
    while out[-1] in prev:
        out.append(prev[out[-1]])
    out.reverse()
    return out


def dijkstra(graph: dict, start: int, goal: int) -> tuple:
    """Shortest path by length: (points, length_m); ([], inf) if unreachable."""
    return astar(graph, start, goal, None)


def astar(graph: dict, start: int, goal: int, coords: list | None) -> tuple:
    """A* with the straight-line heuristic (Dijkstra when ``coords`` is None).

    ``coords[n]`` is node n's (x, y).
    """

    def h(n: int) -> float:
        if coords is None:
            return 0.0
        (x, y), (gx, gy) = coords[n], coords[goal]
        return length(gx - x, gy - y)

    best = {start: 0.0}
    prev: dict = {}
    queue = [(h(start), 0.0, start)]
    done: set = set()
    while queue:
        _, d, n = heapq.heappop(queue)
        if n in done:
            continue
        if n == goal:
            return _path(prev, goal), d
        done.add(n)
        for m, w in graph.get(n, ()):
            nd = d + w
            if nd < best.get(m, math.inf):
                best[m] = nd
                prev[m] = n
                heapq.heappush(queue, (nd + h(m), nd, m))
    return [], math.inf


def nearest(graph: dict, start: int, wanted: set) -> tuple:
    """Shortest path from ``start`` to the nearest point of ``wanted`` (by length)."""
    best = {start: 0.0}
    prev: dict = {}
    queue = [(0.0, start)]
    done: set = set()
    while queue:
        d, n = heapq.heappop(queue)
        if n in done:
            continue
        if n in wanted:
            return _path(prev, n), d
        done.add(n)
        for m, w in graph.get(n, ()):
            if d + w < best.get(m, math.inf):
                best[m] = d + w
                prev[m] = n
                heapq.heappush(queue, (d + w, m))
    return [], math.inf


def fastest_path(
    graph: dict,
    headings: list | dict,
    start: int,
    start_heading: int,
    goal: int,
    model: TimeModel,
) -> tuple:
    """Shortest-time path over (point, arrival heading) states: (points, seconds).

    ``headings[a][b]`` is the absolute direction in which one leaves a for b (by point:
    the mapping's ``leaving``). At every point but the start the robot pays the turn from
    its arrival heading to its leaving one.
    """
    best = {(start, start_heading): 0.0}
    prev: dict = {}
    queue = [(0.0, start, start_heading)]
    done: set = set()
    while queue:
        t, n, hd = heapq.heappop(queue)
        state = (n, hd)
        if state in done:
            continue
        if n == goal:
            return [p for p, _ in _path(prev, state)], t
        done.add(state)
        for m, edge_m in graph.get(n, ()):
            out = headings[n][m]
            at_start = state == (start, start_heading)  # facing along the start's edge
            turn = 0.0 if at_start else model.turn_cost_s(relative_turn(hd, out))
            nt = t + turn + edge_m / model.cruise_mps
            back = headings[m].get(n)
            nxt = (m, out if back is None else (back + 1) % 4 + 1)  # arriving: a curve turns
            if nt < best.get(nxt, math.inf):
                best[nxt] = nt
                prev[nxt] = state
                heapq.heappush(queue, (nt, m, out))
    return [], math.inf


def route_time_s(path: list, graph: dict, headings: list | dict, model: TimeModel) -> float:
    """Expected seconds to drive ``path`` with ``model`` (the same costs and keys as
    fastest_path)."""
    total = 0.0
    heading = 2  # the robot starts heading north
    for i in range(len(path) - 1):
        a, b = path[i], path[i + 1]
        out = headings[a][b]
        if i > 0:
            total += model.turn_cost_s(relative_turn(heading, out))
        total += edge_length(graph, a, b) / model.cruise_mps
        back = headings[b].get(a)
        heading = out if back is None else (back + 1) % 4 + 1  # the arrival heading
    return total
