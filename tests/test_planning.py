"""On-board planning: Dijkstra and A* agree with networkx; the time cost charges turns."""

from __future__ import annotations

import math
import random

import networkx as nx
import pytest

from linefollow_sim.controller.directions import relative_turn
from linefollow_sim.controller.planning import (
    TimeModel,
    astar,
    dijkstra,
    fastest_path,
    nearest,
)


def _lists(graph: dict) -> dict:
    """The planner's graph form (neighbour lists) of {a: {b: length}}."""
    return {a: list(nbrs.items()) for a, nbrs in graph.items()}


def _grid(seed: int, n: int = 6) -> tuple[dict, dict, dict]:
    """A random connected grid graph with coordinates and leaving directions."""
    rng = random.Random(seed)
    xs = sorted(rng.sample(range(0, 400, 10), n))
    ys = sorted(rng.sample(range(0, 400, 10), n))
    coords, graph, heading = {}, {}, {}
    ident = {}
    for i in range(n):
        for j in range(n):
            k = len(coords)
            ident[(i, j)] = k
            coords[k] = (xs[i] / 100, ys[j] / 100)
            graph[k] = {}
    for (i, j), k in ident.items():
        for di, dj, d in ((1, 0, 1), (0, 1, 2)):
            if (i + di, j + dj) in ident and rng.random() < 0.8:
                m = ident[(i + di, j + dj)]
                length = math.dist(coords[k], coords[m])
                graph[k][m] = graph[m][k] = length
                heading[(k, m)] = d
                heading[(m, k)] = (d + 1) % 4 + 1
    return graph, coords, heading


@pytest.mark.parametrize("seed", range(8))
def test_dijkstra_and_astar_agree_with_networkx(seed):
    graph, coords, _ = _grid(seed)
    g = nx.Graph()
    for a, nbrs in graph.items():
        for b, w in nbrs.items():
            g.add_edge(a, b, weight=w)
    goal = max(graph)
    if not nx.has_path(g, 0, goal):
        pytest.skip("this random grid is disconnected")
    want = nx.shortest_path_length(g, 0, goal, weight="weight")
    path, length = dijkstra(_lists(graph), 0, goal)
    a_path, a_length = astar(_lists(graph), 0, goal, [coords[k] for k in sorted(coords)])
    assert length == pytest.approx(want) and a_length == pytest.approx(want)
    assert path[0] == 0 and path[-1] == goal
    assert sum(graph[a][b] for a, b in zip(path, path[1:])) == pytest.approx(want)


def test_nearest_finds_the_closest_wanted_point():
    graph = {0: {1: 1.0, 2: 5.0}, 1: {0: 1.0, 3: 1.0}, 2: {0: 5.0}, 3: {1: 1.0}}
    assert nearest(_lists(graph), 0, {2, 3}) == ([0, 1, 3], 2.0)
    assert nearest(_lists(graph), 0, set()) == ([], math.inf)


def test_relative_turns():
    assert relative_turn(2, 2) == "straight"
    assert relative_turn(2, 3) == "left"  # north to west
    assert relative_turn(2, 1) == "right"
    assert relative_turn(1, 3) == "back"


def test_fastest_path_avoids_turns_a_shorter_path_pays_for():
    # 0 -> 5 straight north, 3.0 m; or a staircase 0 -> 1 -> 2 -> 3 -> 4 -> 5 of 2.6 m with
    # four turns. At 0.5 m/s and 0.6 s a turn the straight line wins by time.
    graph = {n: {} for n in range(6)}
    heading = {n: {} for n in range(6)}

    def edge(a, b, length, d):
        graph[a][b] = graph[b][a] = length
        heading[a][b] = d
        heading[b][a] = (d + 1) % 4 + 1

    edge(0, 5, 3.0, 2)
    edge(0, 1, 0.65, 1)
    edge(1, 2, 0.65, 2)
    edge(2, 3, 0.65, 3)
    edge(3, 4, 0.65, 2)
    edge(4, 5, 0.0001, 1)
    model = TimeModel()
    model.cruise_mps, model.pass_s = 0.5, 0.1
    model.turn_s = {"left": 0.6, "right": 0.6, "back": 1.0}
    short, _ = dijkstra(_lists(graph), 0, 5)
    fast, seconds = fastest_path(_lists(graph), heading, 0, 2, 5, model)
    assert short == [0, 1, 2, 3, 4, 5]
    assert fast == [0, 5]
    assert seconds == pytest.approx(3.0 / 0.5)


def test_time_model_averages_what_it_measures():
    model = TimeModel()
    model.add_cruise(1.0, 2.0)
    model.add_cruise(1.0, 3.0)
    assert model.cruise_mps == pytest.approx(0.4)
    model.add_turn("left", 0.5)
    model.add_turn("left", 0.7)
    model.add_turn("straight", 0.05)
    assert model.turn_cost_s("left") == pytest.approx(0.6)
    assert model.turn_cost_s("straight") == pytest.approx(0.05)
