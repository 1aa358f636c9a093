"""Maze format v2: curved segments between right-angled junctions, drawn, validated and
mapped (the curved variant of Fig. 2)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from linefollow_sim.controller.mapping import MappingNavigator
from linefollow_sim.controller.navigation import arrival
from linefollow_sim.errors import MazeFormatError
from linefollow_sim.track import load_maze
from linefollow_sim.track.curves import length, min_radius, polyline
from linefollow_sim.track.formats import maze_from_mapping
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES, report_builtin

CORNER = {
    "version": 2,
    "name": "c",
    "start": "S",
    "goal": "F",
    "edges": [["S", "A"], ["B", "F"]],
    "curves": [["A", "B", "east", "north"]],
    "points": {"S": [0, 0], "A": [0, 30], "B": [40, 60], "F": [70, 60]},
}


def _maze(**changes):
    data = {**CORNER, **changes}
    return maze_from_mapping(data, "v2.toml")


def test_a_rounded_corner_is_a_straight_then_the_widest_quarter_circle():
    # East 40 cm and north 30 cm: 10 cm straight east, then a 30 cm radius quarter arc.
    assert length((0, 30), (40, 60), 1, 2) == pytest.approx(10 + math.pi / 2 * 30, rel=1e-4)
    assert min_radius((0, 30), (40, 60), 1, 2) == pytest.approx(30, rel=1e-3)
    pts = polyline((0, 30), (40, 60), 1, 2)
    assert pts[0] == (0, 30) and pts[-1] == (40, 60)
    maze = _maze()
    assert maze.edge_length_m("A", "B") == pytest.approx(0.5712, abs=1e-3)
    assert maze.directions_at("A") == {4: "S", 1: "B"}  # the curve leaves A heading east
    assert maze.directions_at("B") == {4: "A", 1: "F"}  # and arrives at B heading north


def test_the_curve_is_drawn_as_19_mm_of_tape_along_its_centre_line():
    maze = _maze()
    floor = rasterise(maze)
    cx, cy = 0.10, 0.60  # the arc's centre (m)
    for deg in (-80, -45, -10):  # across the arc, radially
        a = math.radians(deg)
        ux, uy = math.cos(a), math.sin(a)
        total = 0.0
        for k in range(-200, 201):
            r = 0.30 + k * 0.0001
            col, row = floor.world_to_pixel(cx + r * ux, cy + r * uy)
            total += floor.coverage[int(row), int(col)] / 255 * 0.0001
        assert total == pytest.approx(0.019, abs=0.0015)
        col, row = floor.world_to_pixel(cx + 0.30 * ux, cy + 0.30 * uy)
        assert floor.coverage[int(row), int(col)] == 255


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"version": 1}, "'curves' needs version = 2"),
        ({"version": 3}, "'version' must be 1 or 2"),
        ({"curves": [["A", "B", "up", "east"]]}, "not east, north, west or south"),
        ({"curves": [["A", "B", "east", "west"]]}, "turns back on itself"),
        ({"curves": [["A", "B", "west", "north"]]}, "must lie ahead"),
        ({"points": {"S": [0, 0], "A": [0, 30], "B": [5, 60], "F": [70, 60]}}, "radius"),
        ({"curves": [["A", "X", "east", "north"]]}, "unknown point 'X'"),
        ({"curves": [["A", "B", "east"]]}, r"curves\[0\] must be"),
    ],
)
def test_bad_curves_are_named(changes, message):
    with pytest.raises(MazeFormatError, match=message):
        _maze(**changes)


def test_a_curve_too_close_to_another_tape_is_refused():
    data = {
        **CORNER,
        "edges": [["S", "A"], ["B", "F"], ["C", "D"]],
        "points": {**CORNER["points"], "C": [30, 45], "D": [30, 15]},
    }
    with pytest.raises(MazeFormatError, match="curve A-B comes .* from C-D"):
        maze_from_mapping(data, "v2.toml")


def test_v1_files_load_unchanged():
    v1 = load_maze(MAZES / "paper_fig2.toml")
    assert v1.curves == {} and len(v1.edges) == 8


def test_a_curve_arrival_turns_the_mapping_and_places_the_point_by_its_chord():
    nav = MappingNavigator()
    # S -> A straight north 0.8 m (the odometry frame 2 degrees off the map's).
    off = math.radians(2)
    nav.choose(
        frozenset({"left", "right", "straight"}),
        arrival(0.0, 0.8, math.pi / 2 + off, 0.8, 0.8, False, None,
                -0.8 * math.sin(off), 0.8 * math.cos(off), math.pi / 2 + off, math.pi / 2 + off),
    )  # fmt: skip
    assert nav._frame_rad == pytest.approx(off)
    nav.direction = 2  # leaves A north, along a curve to B (1.12 m east, 0.24 m north)
    dx, dy = 1.12, 0.24
    c, s = math.cos(off), math.sin(off)
    n = nav._arrive(
        frozenset({"left", "right"}),
        arrival(0, 0, 0.0, 0, 1.26, False, None, dx * c - dy * s, dx * s + dy * c,
                math.pi / 2 + off, 0.3 + off),
    )  # fmt: skip
    assert nav.direction == 1  # arrived heading east: a quarter turn right
    x, y = nav.coordinate[n]
    assert x == pytest.approx(1.12, abs=1e-9) and y == pytest.approx(0.8 + 0.24, abs=1e-9)
    assert nav.leaving[1][n] == 2 and nav.leaving[n][1] == 3  # left north, back west
    assert nav.graph()[1][-1][1] == pytest.approx(1.26)  # its cost is the driven length


@pytest.mark.parametrize("follower", ["pid", "bangbang", "paper"])
def test_the_curved_fig2_maps_correctly_with_the_fig2_trace(follower):
    maze = load_maze(MAZES / "paper_fig2_curved.toml")
    report = report_builtin(maze, 1, follower=follower)
    assert report["status"] == "ok", report["reason"]
    truth = report["truth"]
    assert truth["map_correct"], truth["problems"]
    assert truth["path_optimal"]
    names = truth["matches"]
    trace = [names[str(p)] for p in report["explore"]["points"]]
    # Fig. 2's Point sequence S A E D G D C A B A E F, with the corner C now a curve.
    assert trace == ["S", "A", "E", "D", "G", "D", "A", "B", "A", "E", "F"]
    assert np.isclose(report["plan"]["length_cm"], truth["plan_true_length_cm"], atol=6)
