"""Section III mapping, driven by an exact oracle of the maze and in a whole simulated run."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from linefollow_sim.controller.mapping import MappingNavigator, MappingParams, absolute
from linefollow_sim.controller.navigation import arrival
from linefollow_sim.controller.vocab import STOP_HERE
from linefollow_sim.evaluation.grading import true_ways
from linefollow_sim.track import load_maze
from linefollow_sim.track.model import DIRECTION_VECTORS
from tests.conftest import MAZES, report_builtin

FIG2_SEQUENCE = ["S", "A", "E", "D", "G", "D", "C", "A", "B", "A", "E", "F"]


def _oracle_run(maze, nav: MappingNavigator, max_events: int = 200) -> list[str]:
    """Drive ``nav`` through ``maze`` with perfect sensing; return the names visited.

    The robot calls its start heading north; the maze's start may face another way.
    """
    here = maze.start
    (heading,) = maze.directions_at(here)  # the maze-frame direction of the start's edge
    names = [here]
    for _ in range(max_events):
        nxt = maze.directions_at(here)[heading]
        length = maze.edge_length_m(here, nxt)
        here = nxt
        names.append(here)
        ways = frozenset(true_ways(maze, here, heading))
        at = arrival(0.0, 0.0, 0.0, 0.0, length, here == maze.goal)
        choice = nav.choose(ways, at)
        if choice == STOP_HERE:
            return names
        heading = absolute(heading, choice)
    raise AssertionError("the mapping did not finish")


def test_fig2_point_sequence_and_adjacency_with_perfect_sensing():
    maze = load_maze(MAZES / "paper_fig2.toml")
    nav = MappingNavigator()
    names = _oracle_run(maze, nav)
    assert names == FIG2_SEQUENCE
    ident = {}
    for name, pid in zip(names, nav.point):
        assert ident.setdefault(name, pid) == pid
    assert nav.type == [0, 3, 2, 2, 0, 1, 0, 0]  # S A E D G C B F: Fig. 3's Type row
    back = {v: k for k, v in ident.items()}
    assert [back[p] for p in nav.adjacency()[ident["A"]]] == ["S", "E", "C", "B"]
    assert nav.finished and not nav.incomplete()
    # Explored == Type everywhere at the end: every way of every point was driven.
    assert [nav.explored(n) for n in range(nav.total_points)] == nav.type


def test_coordinates_come_from_segment_lengths_and_directions():
    maze = load_maze(MAZES / "paper_fig2.toml")
    nav = MappingNavigator()
    names = _oracle_run(maze, nav)
    for name, pid in zip(names, nav.point):
        x, y = nav.coordinate[pid]
        assert (x, y) == pytest.approx(maze.points[name], abs=1e-9)
    assert DIRECTION_VECTORS[nav.leaving[0][1]] == (0, 1)  # S to A: north


def test_the_plan_is_the_shortest_path_on_the_map():
    maze = load_maze(MAZES / "paper_fig2.toml")
    nav = MappingNavigator()
    names = _oracle_run(maze, nav)
    ident = dict(zip(names, nav.point))
    path = nav.plan()
    assert path == [ident[n] for n in ("S", "A", "E", "F")]
    assert nav.plan_info["dijkstra_length_m"] == pytest.approx(nav.plan_info["astar_length_m"])
    assert nav.plan_info["length_m"] == pytest.approx(maze.shortest_path_length_m())


def test_old_point_is_a_coordinate_match_within_the_tolerance():
    with pytest.raises(ValueError):
        MappingParams(objective="fun")
    nav = MappingNavigator(MappingParams(tolerance_m=0.05))
    nav.coordinate += [(0.0, 0.8), (1.12, 0.8)]
    assert nav._locate((0.03, 0.79), 0) == 1  # 3.2 cm away: the same point
    assert nav._locate((0.0, 0.86), 0) is None  # 6 cm away: a new one
    assert nav._locate((1.1, 0.8), 0) == 2


def _cross_grid_nav(tolerance_m: float = 0.06) -> MappingNavigator:
    """A map that knows two crosses 12 cm apart: 1 at (0, 0.5), 2 at (0, 0.62)."""
    nav = MappingNavigator(MappingParams(tolerance_m=tolerance_m))
    cross = {1, 2, 3, 4}
    nav.coordinate += [(0.0, 0.5), (0.0, 0.62)]
    nav.ways += [set(cross), set(cross)]
    nav.type += [3, 3]
    nav.driven += [set(), set()]
    nav.leaving += [{}, {}]
    nav.neighbour += [{}, {}]
    return nav


def test_a_point_never_matches_the_one_just_left_nor_reaches_a_neighbour():
    """On a 12 cm grid, twice the 6 cm tolerance would reach the next cross."""
    nav = _cross_grid_nav()
    nav.direction = 2  # leaving 1 northwards
    # Arriving 11 cm north of 1 (a short measurement of the 12 cm edge): it is 2, not 1.
    assert nav._locate((0.0, 0.61), 1, {1, 2, 3, 4}) == 2
    # 2 cm from 1 and 10 cm from 2: never the point just left; 2 is out of reach.
    assert nav._locate((0.0, 0.52), 1, {1, 2, 3, 4}) is None
    # The wide reach for agreeing ways stops at 3/4 of the 12 cm point separation.
    assert nav._locate((0.0, 0.711), 0, {1, 2, 3, 4}) is None  # 9.1 cm from 2
    assert nav._locate((0.0, 0.709), 0, {1, 2, 3, 4}) == 2  # 8.9 cm from 2


def test_a_match_must_have_the_arrival_side_free():
    nav = _cross_grid_nav()
    nav.neighbour[2][4] = 1  # 2's south side leads to 1
    nav.direction = 2  # arriving heading north: from 2's south side
    assert nav._locate((0.0, 0.62), 0, {1, 2, 3, 4}) is None  # but we come from 0, not 1
    assert nav._locate((0.0, 0.62), 1, {1, 2, 3, 4}) == 2


@pytest.mark.parametrize("follower", ["pid", "bangbang", "paper"])
def test_fig2_in_simulation_maps_like_the_paper(follower):
    maze = load_maze(MAZES / "paper_fig2.toml")
    report = report_builtin(maze, 1, follower=follower)
    assert report["status"] == "ok", report["reason"]
    truth = report["truth"]
    names = [truth["matches"][str(p)] for p in report["explore"]["points"]]
    assert names == FIG2_SEQUENCE
    ids = {v: int(k) for k, v in truth["matches"].items()}
    adjacency = report["mapping"]["adjacency"][str(ids["A"])]
    assert [truth["matches"][str(p)] for p in adjacency] == ["S", "E", "C", "B"]
    assert truth["map_correct"] and truth["path_optimal"]
    assert truth["max_point_error_cm"] < 3.0
    assert report["fast_run"]["goal_reached"]
    assert report["plan"]["dijkstra_length_cm"] == pytest.approx(report["plan"]["astar_length_cm"])
    # networkx on the robot's adjacency list agrees with the robot's own Dijkstra.
    assert truth["networkx_shortest_cm"] == pytest.approx(report["plan"]["length_cm"], abs=1e-3)
    assert [p["id"] for p in report["map"]["points"]] == list(range(len(maze.points)))


@settings(max_examples=25, deadline=None)
@given(
    size=st.integers(2, 12),
    loops=st.floats(0.0, 0.5),
    seed=st.integers(0, 10_000),
)
def test_mapping_logic_maps_any_generated_maze(size, loops, seed):
    """Property, with perfect sensing: every point and edge found, the plan is the shortest."""
    from linefollow_sim.track.generate import generate

    maze = generate(size, size, loops, seed)  # up to 12 x 12: over 60 junctions
    nav = MappingNavigator()
    names = _oracle_run(maze, nav, max_events=20_000)
    ident: dict[str, int] = {}
    for name, pid in zip(names, nav.point):
        assert ident.setdefault(name, pid) == pid  # one map point per maze point
    assert set(ident) == set(maze.points) and nav.total_points == len(maze.points)
    back = {pid: name for name, pid in ident.items()}
    mapped = {frozenset((back[k // nav.stride], back[k % nav.stride])) for k in nav.edges}
    assert mapped == {frozenset(e) for e in maze.edges}
    nav.plan()
    assert nav.plan_info["length_m"] == pytest.approx(maze.shortest_path_length_m())
