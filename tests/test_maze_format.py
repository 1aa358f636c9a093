"""Maze format v1: the bundled mazes load, and every validation rule gives a clear error."""

from __future__ import annotations

import math

import pytest

from linefollow_sim.errors import MazeFormatError
from linefollow_sim.track import PointKind, load_maze
from tests.conftest import MAZES

VALID = """
name = "t"
start = "S"
goal = "F"
edges = [["S", "A"], ["A", "F"]]
[points]
S = [0, 0]
A = [0, 40]
F = [40, 40]
"""


def test_bundled_mazes_load_and_validate():
    names = {p.stem for p in MAZES.glob("*.toml")}
    assert {"corners", "paper_fig1", "paper_fig2"} <= names
    for path in MAZES.glob("*.toml"):
        maze = load_maze(path)
        assert maze.start in maze.points and maze.goal in maze.points


def test_units_and_scale_are_applied():
    maze = load_maze(MAZES / "paper_fig2.toml")
    # Fig. 2's A is (0, 10) paper units; scale 8 -> 80 cm -> 0.8 m.
    assert maze.points["A"] == pytest.approx((0.0, 0.8))
    assert maze.line_width_m == pytest.approx(0.019)
    shortest = min(maze.edge_length_m(a, b) for a, b in maze.edges)
    assert shortest >= 0.12


def test_fig2_point_kinds_match_the_paper_types():
    maze = load_maze(MAZES / "paper_fig2.toml")
    # Fig. 3's Type row: S 0, A 3, E 2, D 2, G 0, C 1, B 0, F 0 (ways out minus one).
    types = {"dead_end": 0, "corner": 1, "t": 2, "cross": 3}
    expected = {"S": 0, "A": 3, "E": 2, "D": 2, "G": 0, "C": 1, "B": 0, "F": 0}
    assert {p: types[maze.kind(p).value] for p in maze.points} == expected


def test_start_pose_faces_along_the_start_edge(write_maze):
    maze = load_maze(write_maze(VALID))
    assert maze.start_pose() == pytest.approx((0.0, 0.0, math.pi / 2))
    assert maze.kind("A") is PointKind.CORNER


def _error(write_maze, text: str) -> str:
    path = write_maze(text)
    with pytest.raises(MazeFormatError) as info:
        load_maze(path)
    message = str(info.value)
    assert str(path) in message, "the error must name the file"
    return message


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        (('name = "t"', 'name = "t"\ncolour = 3'), "unknown key(s): colour"),
        (('goal = "F"\n', ""), "missing required key(s): goal"),
        (('["A", "F"]]', '["A", "Q"]]'), "edge A-Q names unknown point 'Q'"),
        (('["A", "F"]]', '["A", "F"], ["F", "A"]]'), "edge F-A is listed twice"),
        (('["A", "F"]]', '["A", "F"], ["A", "A"]]'), "edge A-A joins a point to itself"),
        (("F = [40, 40]", "F = [40, 60]"), "edge A-F is not axis-aligned"),
    ],
)
def test_edge_rules(write_maze, change, expected):
    text = VALID.replace(*change)
    assert expected in _error(write_maze, text)


def test_crossing_edges(write_maze):
    text = """
    name = "x"
    start = "S"
    goal = "F"
    edges = [["S", "A"], ["A", "B"], ["B", "C"], ["C", "F"], ["A", "D"]]
    [points]
    S = [0, 0]
    A = [0, 40]
    B = [40, 40]
    C = [40, 80]
    F = [-40, 80]
    D = [0, 120]
    """
    # A-D runs north through C-F (y = 80) at x = 0: a crossing without a shared point.
    assert "edges C-F and A-D cross or touch" in _error(write_maze, text)


def test_touching_edges(write_maze):
    # C-E ends on the middle of S-A: the tapes touch where the file has no point.
    text = """
    name = "x"
    start = "S"
    goal = "F"
    edges = [["S", "A"], ["A", "B"], ["B", "F"], ["B", "C"], ["C", "E"]]
    [points]
    S = [0, 0]
    A = [0, 60]
    B = [60, 60]
    F = [60, 120]
    C = [60, 30]
    E = [0, 30]
    """
    assert "point 'E' lies on edge S-A but does not end it" in _error(write_maze, text)


def test_edges_too_close_would_merge(write_maze):
    text = """
    name = "x"
    start = "S"
    goal = "F"
    edges = [["S", "A"], ["A", "B"], ["B", "F"]]
    [points]
    S = [0, 0]
    A = [0, 40]
    B = [3, 40]
    F = [3, 0]
    """
    # F is the goal; its end zone would also cover S. Check the merge message first by
    # giving the goal room: B-F runs 3 cm beside S-A.
    text = text.replace("F = [3, 0]", "F = [3, -40]")
    assert "closer than twice the line width" in _error(write_maze, text)


def test_point_lying_on_an_edge_it_does_not_end(write_maze):
    text = VALID.replace(
        'edges = [["S", "A"], ["A", "F"]]', 'edges = [["S", "A"], ["A", "F"], ["M", "N"]]'
    )
    text = text.replace("F = [40, 40]", "F = [40, 40]\nM = [20, 40]\nN = [20, 80]")
    assert "point 'M' lies on edge A-F but does not end it" in _error(write_maze, text)


def test_two_edges_leaving_in_the_same_direction(write_maze):
    text = """
    name = "x"
    start = "S"
    goal = "F"
    edges = [["S", "A"], ["A", "F"], ["A", "B"]]
    [points]
    S = [0, 0]
    A = [0, 40]
    F = [40, 40]
    B = [80, 40]
    """
    message = _error(write_maze, text)
    assert "leave point 'A' in the same direction" in message or "lies on edge" in message


def test_straight_through_point_is_invisible(write_maze):
    text = VALID.replace("F = [40, 40]", "F = [0, 80]")
    assert "point 'A' joins two edges in a straight line" in _error(write_maze, text)


def test_start_and_goal_must_be_dead_ends(write_maze):
    assert "start point 'A' must be a dead end" in _error(
        write_maze, VALID.replace('start = "S"', 'start = "A"')
    )
    # A two-edge goal may be a pass-through end zone, but only on a straight line.
    assert "goal point 'A' has two edges at an angle" in _error(
        write_maze, VALID.replace('goal = "F"', 'goal = "A"')
    )
    assert "'goal' names unknown point 'Z'" in _error(
        write_maze, VALID.replace('goal = "F"', 'goal = "Z"')
    )


def test_every_point_connected_to_the_start(write_maze):
    text = VALID.replace("F = [40, 40]", "F = [40, 40]\nLONE = [200, 200]")
    assert "not connected to the start: LONE" in _error(write_maze, text)


def test_end_zone_must_hold_only_the_goal_edge(write_maze):
    text = VALID.replace("F = [40, 40]", "F = [5, 40]")
    assert "reaches point 'A'" in _error(write_maze, text)
    other = """
    name = "z"
    start = "S"
    goal = "F"
    edges = [["S", "A"], ["A", "F"], ["A", "C"], ["C", "D"], ["D", "E"]]
    [points]
    S = [0, 0]
    A = [0, 60]
    F = [60, 60]
    C = [0, 100]
    D = [56, 100]
    E = [56, 73]
    """
    load_maze(write_maze(other))  # E is 7 cm from the 12 cm zone around F: fine
    crowded = other.replace("E = [56, 73]", "E = [56, 67]")
    assert "edge D-E runs through or next to the end zone" in _error(write_maze, crowded)


def test_toml_syntax_error_reports_the_line(write_maze):
    text = VALID.replace("A = [0, 40]", "A = [0, 40")
    message = _error(write_maze, text)
    assert "TOML syntax error" in message and "line" in message


def test_bad_values(write_maze):
    assert "'scale' must be > 0" in _error(write_maze, "scale = -1\n" + VALID)
    assert "'line_width' must be a number" in _error(write_maze, 'line_width = "wide"\n' + VALID)
    assert "point 'A' must be [x, y] numbers" in _error(
        write_maze, VALID.replace("A = [0, 40]", "A = [0]")
    )


def test_missing_file_is_a_clear_error(tmp_path):
    with pytest.raises(MazeFormatError, match="no such file"):
        load_maze(tmp_path / "nope.toml")


def test_edges_shorter_than_the_robot_can_map_are_refused(write_maze):
    text = VALID.replace("A = [0, 40]", "A = [0, 8]").replace("F = [40, 40]", "F = [40, 8]")
    assert "edge S-A is 8.0 cm long; the shortest edge the robot maps is 12 cm" in _error(
        write_maze, text
    )
    load_maze(
        write_maze(
            VALID.replace("A = [0, 40]", "A = [0, 12]").replace("F = [40, 40]", "F = [40, 12]")
        )
    )


def test_two_dead_ends_8_cm_apart_are_too_close(write_maze):
    text = """
    name = "x"
    start = "S"
    goal = "F"
    edges = [["S", "A"], ["A", "B"], ["A", "C"], ["C", "D"], ["D", "E"], ["A", "F"]]
    [points]
    S = [0, 0]
    A = [0, 40]
    B = [30, 40]
    C = [0, 80]
    D = [36, 80]
    E = [36, 46]
    F = [-40, 40]
    """
    assert "points 'B' and 'E' are 8.5 cm apart; any two points must be at least 12 cm" in (
        _error(write_maze, text)
    )


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("line_width = nan", "'line_width' must be a finite number"),
        ("scale = inf", "'scale' must be a finite number"),
        ("floor_reflectance = nan", "'floor_reflectance' must be a finite number"),
        ("line_width = 0.1", "'line_width' must be >= 0.3 and <= 6"),
        ("scale = 1" + "0" * 400, "'scale' is far too large (401 digits)"),
    ],
)
def test_every_number_is_finite_and_in_range(write_maze, line, message):
    assert message in _error(write_maze, line + "\n" + VALID)


@pytest.mark.parametrize(
    ("point", "message"),
    [
        ("A = [0, nan]", "coordinates must be finite"),
        ("A = [0, inf]", "coordinates must be finite"),
        ("A = [0, 1" + "0" * 400 + "]", "far too large coordinate"),
        ("A = [0, 200000]", "within 1000 m of the origin"),
    ],
)
def test_coordinates_are_finite_and_bounded(write_maze, point, message):
    assert message in _error(write_maze, VALID.replace("A = [0, 40]", point))


def test_files_that_are_not_maze_text_are_clear_errors(tmp_path):
    bad = tmp_path / "latin1.toml"
    bad.write_bytes(b'name = "caf\xe9"\n')
    with pytest.raises(MazeFormatError, match="not UTF-8 text"):
        load_maze(bad)
    with pytest.raises(MazeFormatError, match="not a regular file"):
        load_maze(tmp_path)
    with pytest.raises(MazeFormatError, match="not a regular file"):
        load_maze("/dev/zero")
    import os

    fifo = tmp_path / "pipe.toml"
    os.mkfifo(fifo)
    with pytest.raises(MazeFormatError, match="not a regular file"):
        load_maze(fifo)  # and does not hang waiting for a writer
    big = tmp_path / "big.toml"
    big.write_text("# " + "x" * 1_100_000)
    with pytest.raises(MazeFormatError, match="larger than 1000 kB"):
        load_maze(big)


def test_a_60_by_60_maze_validates(tmp_path):
    from linefollow_sim.track.formats import maze_from_mapping
    from linefollow_sim.track.generate import generate_mapping

    data = generate_mapping(60, 60, 0.3, 1)
    maze = maze_from_mapping(data)  # the speed is measured by scripts/bench.py
    assert len(maze.points) > 2000
