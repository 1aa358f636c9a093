"""Format v2's straights at any angle: Y junctions and 45-degree branches load, are drawn,
generated and graded; what the array could not read, or tapes that cross, is refused."""

from __future__ import annotations

import math

import pytest

from linefollow_sim.cli import main
from linefollow_sim.errors import MazeFormatError
from linefollow_sim.evaluation.grading import true_ways, true_ways_angled
from linefollow_sim.evaluation.map_grading import grade_map
from linefollow_sim.track import load_maze
from linefollow_sim.track.formats import maze_from_mapping
from linefollow_sim.track.formats.maze import (
    ARRAY_HALF_SPAN_CM,
    _segment_distance,
    min_way_angle_deg,
)
from linefollow_sim.track.generate import generate, generate_mapping
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES as MAZES_DIR
from tests.conftest import driven_map

# S north to a Y junction A (ways out at 45 and 135 degrees), B a 45-degree corner, D a
# T with a 45-degree branch to the goal G.
Y_MAZE = """
version = {version}
name = "y"
start = "S"
goal = "G"
edges = [["S", "A"], ["A", "B"], ["A", "C"], ["B", "D"], ["D", "E"], ["D", "G"]]
[points]
S = [0, 0]
A = [0, 30]
B = [25, 55]
C = [-25, 55]
D = [25, 85]
E = [25, 115]
G = [55, 115]
"""


def _table(**points: list[float]) -> dict:
    table: dict[str, list[float]] = {"S": [0, 0], "A": [0, 30], "B": [30, 60], "G": [-30, 60]}
    table.update(points)
    return {
        "version": 2,
        "name": "t",
        "start": "S",
        "goal": "G",
        "edges": [["S", "A"], ["A", "B"], ["A", "G"]],
        "points": table,
    }


def test_a_y_junction_and_a_45_degree_branch_load_with_their_ways_by_angle(write_maze):
    maze = load_maze(write_maze(Y_MAZE.format(version=2)))
    assert maze.angled and not maze.is_square("A") and maze.is_square("S")
    degrees = {p: [round(math.degrees(a)) for a, _ in maze.ways_at(p)] for p in maze.points}
    assert degrees["A"] == [45, 135, 270]  # numbered by angle, counter-clockwise from east
    assert degrees["D"] == [45, 90, 270]
    assert [n for _, n in maze.ways_at("A")] == ["B", "C", "S"]
    assert maze.kind("A").value == "t" and maze.kind("B").value == "corner"
    assert maze.edge_length_m("A", "B") == pytest.approx(math.hypot(0.25, 0.25))
    with pytest.raises(ValueError, match="ways_at"):
        maze.directions_at("A")


def test_an_axis_maze_is_square_and_keeps_its_direction_numbers():
    from tests.conftest import MAZES

    maze = load_maze(MAZES / "paper_fig2.toml")
    assert not maze.angled and all(maze.is_square(p) for p in maze.points)
    assert maze.directions_at("A") == {1: "E", 2: "C", 3: "B", 4: "S"}
    assert [round(math.degrees(a)) for a, _ in maze.ways_at("A")] == [0, 90, 180, 270]


def test_v1_refuses_an_angled_edge_and_names_version_2(write_maze):
    with pytest.raises(MazeFormatError, match=r"A-B is not axis-aligned.*version = 2"):
        load_maze(write_maze(Y_MAZE.format(version=1)))


def test_the_least_angle_between_ways_is_derived_from_the_array_and_the_tape():
    from linefollow_sim.robot.params import IRArrayParams, NominalParams

    # The format's half-span is the default robot's: outermost sensor centres.
    half_span_cm = (IRArrayParams().count - 1) / 2 * NominalParams().sensor_pitch_m * 100
    assert pytest.approx(half_span_cm) == ARRAY_HALF_SPAN_CM
    w = 1.9
    assert min_way_angle_deg(w) == pytest.approx(
        math.degrees(2 * math.asin(w / (2 * half_span_cm)))
    )
    assert 30 < min_way_angle_deg(1.9) < 45  # a 45-degree branch allowed, a 30-degree not
    assert min_way_angle_deg(1.0) < min_way_angle_deg(2.5)  # wider tape: ways farther apart


def test_ways_closer_than_the_least_angle_are_refused_naming_file_and_edges():
    maze_from_mapping(_table(B=[20, 50]), "ok.toml")  # A-B 45 degrees, A-G 135
    maze_from_mapping(_table(B=[17.3, 60]), "ok.toml")  # A-B 60 degrees
    close = _table(B=[30, 60], G=[8, 60])  # A-B 45 degrees, A-G 75: 30 apart
    with pytest.raises(
        MazeFormatError,
        match=r"close\.toml: edges A-B and A-G leave point 'A' only 30\.\d degrees apart; "
        r"at least 33\.1",
    ):
        maze_from_mapping(close, "close.toml")


def test_a_corner_bending_less_than_the_least_angle_is_refused():
    data = _table()
    data["edges"] = [["S", "A"], ["A", "G"]]
    data["points"] = {"S": [0, 0], "A": [0, 30], "G": [8, 70]}  # 11.3 degrees off north
    with pytest.raises(MazeFormatError, match=r"point 'A' bends its line by only 11\.3 degrees"):
        maze_from_mapping(data, "bend.toml")


def test_angled_edges_that_cross_are_refused():
    data = {
        "version": 2,
        "name": "x",
        "start": "S",
        "goal": "G",
        "edges": [["S", "A"], ["A", "B"], ["B", "C"], ["C", "D"], ["D", "G"]],
        "points": {
            "S": [0, 0],
            "A": [0, 40],
            "B": [40, 0],
            "C": [40, 40],
            "D": [10, 5],
            "G": [10, -40],
        },
    }
    with pytest.raises(MazeFormatError, match=r"cross\.toml: edges A-B and C-D cross or touch"):
        maze_from_mapping(data, "cross.toml")


def test_an_angled_edge_is_measured_exactly_against_the_end_zone_and_other_tapes():
    """Its bounding box would reach the zone and the other tape; its line does not."""
    data = {
        "version": 2,
        "name": "diag",
        "start": "S",
        "goal": "G",
        "edges": [["S", "A"], ["A", "B"], ["B", "G"]],
        "points": {"S": [0, 0], "A": [0, 30], "B": [60, 90], "G": [60, 30]},
    }
    maze_from_mapping(data, "diag.toml")
    # The goal 5.7 cm beside A-B's line: its 12 cm zone reaches over the tape.
    data["points"].update(G=[48, 70], C=[68, 70])
    data["edges"] = [["S", "A"], ["A", "B"], ["B", "C"], ["C", "G"]]
    with pytest.raises(MazeFormatError, match="A-B runs through or next to the end zone"):
        maze_from_mapping(data, "zone.toml")


def test_a_bad_angled_file_exits_2_naming_the_file(write_maze, capsys):
    path = write_maze(Y_MAZE.format(version=2).replace("C = [-25, 55]", "C = [12, 50]"))
    assert main(["check", str(path)]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and "leave point 'A' only" in err and "Traceback" not in err


def test_the_raster_draws_an_angled_tape_along_its_line(write_maze):
    maze = load_maze(write_maze(Y_MAZE.format(version=2)))
    floor = rasterise(maze)
    dark, light = maze.tape_reflectance, maze.floor_reflectance
    for t in (0.3, 0.5, 0.7):  # along A-B, on its centre line and 2 cm beside it
        x, y = 0.25 * t, 0.30 + 0.25 * t
        assert floor.reflectance_at(x, y) == pytest.approx(dark, abs=0.02)
        assert floor.reflectance_at(x + 0.014, y - 0.014) == pytest.approx(light, abs=0.02)
    # half a tape across the line: the tape's edge (half covered)
    edge = floor.reflectance_at(0.125 + 0.0095 / math.sqrt(2), 0.425 - 0.0095 / math.sqrt(2))
    assert dark < edge < light


def test_generate_angles_is_seeded_valid_and_makes_y_junctions_and_45_degree_branches():
    assert generate_mapping(5, 5, 0.2, 3, angles=0.5) == generate_mapping(5, 5, 0.2, 3, angles=0.5)
    assert generate_mapping(5, 5, 0.2, 3) == generate_mapping(5, 5, 0.2, 3, angles=0.0)
    kinds = set()
    for seed in range(12):
        maze = generate(5, 5, 0.2, seed, angles=0.5)  # validated on the way
        assert maze.kind(maze.start).value == "dead_end" and maze.is_square(maze.start)
        for p in maze.points:
            ways = [a for a, _ in maze.ways_at(p)]
            if len(ways) < 3 or maze.is_square(p):
                continue
            gaps = sorted(
                round(math.degrees((ways[(i + 1) % 3] - ways[i]) % (2 * math.pi))) for i in range(3)
            )
            if 180 not in gaps and gaps[0] >= 90 and gaps[1] < 180:
                kinds.add("y")  # no way straight on from another: a Y
            if 45 in gaps:
                kinds.add("45")
    assert kinds == {"y", "45"}
    assert any(generate(5, 5, 0.2, s, angles=0.5).angled for s in range(3))
    with pytest.raises(ValueError, match="angles"):
        generate_mapping(3, 3, 0.2, 0, angles=1.5)


def test_generate_angles_on_the_command_line(tmp_path, capsys):
    out = tmp_path / "a.toml"
    assert main(["generate", "--angles", "0.5", "--seed", "2", "-o", str(out)]) == 0
    assert "with ways at other angles than 90 degrees" in capsys.readouterr().out
    assert load_maze(out).angled
    assert "version = 2" in out.read_text()


def test_true_ways_at_an_angled_point_name_the_quarters():
    maze = maze_from_mapping(_table(), "t.toml")  # A: S behind, B at 45, G at 135 degrees
    assert true_ways_angled(maze, "A", math.pi / 2) == ("left", "right")
    assert true_ways(maze, "A", 2) == ("left", "right")
    assert true_ways_angled(maze, "A", math.pi / 4) == ("left", "straight")  # coming up B's line


def _y_mapping(g_xy: tuple[float, float]) -> tuple[dict, dict]:
    """A perfect robot map of Y_MAZE (robot frame = maze frame: start heading north)."""
    names = ["S", "A", "C", "B", "D", "E", "G"]
    xy = {
        "S": (0, 0),
        "A": (0, 30),
        "C": (-25, 55),
        "B": (25, 55),
        "D": (25, 85),
        "E": (25, 115),
        "G": g_xy,
    }
    order = ["S", "A", "C", "A", "B", "D", "E", "D", "G"]
    return driven_map(names, order, xy, ["S", "A", "B", "D", "G"])


def test_grading_a_map_with_angled_edges(write_maze):
    maze = load_maze(write_maze(Y_MAZE.format(version=2)))
    truth = grade_map(maze, *_y_mapping((55, 115)))
    assert truth["map_correct"] and truth["path_optimal"], truth["problems"]
    assert truth["max_point_error_cm"] == pytest.approx(0.0, abs=1e-9)
    # The 45-degree branch drawn the other way round (to the north-west): not the maze.
    wrong = grade_map(maze, *_y_mapping((-5, 115)))
    assert not wrong["map_correct"]
    assert any("farther than 6 cm" in p for p in wrong["problems"])


def test_check_says_how_many_points_are_angled_and_how_close_their_ways(write_maze, capsys):
    from linefollow_sim.track.summary import summarise

    path = write_maze(Y_MAZE.format(version=2))
    summary = summarise(load_maze(path))
    assert summary["angled_points"] == 5  # S and E are square: S-A and D-E run north
    assert summary["least_way_angle_deg"] == pytest.approx(45.0)  # at D: north and north-east
    assert main(["check", str(path)]) == 0
    assert "5 points with ways at other angles than 90 degrees" in capsys.readouterr().out
    square = summarise(load_maze(MAZES_DIR / "paper_fig2.toml"))
    assert "angled_points" not in square  # a right-angle maze's summary is as it was


def test_random_angled_tables_load_or_give_a_format_error_never_a_traceback():
    """Points scattered at random, joined at random: every table either validates (and
    then rasterises) or is refused with a MazeFormatError."""
    import random

    rng = random.Random(21)
    loaded = 0
    for k in range(300):
        n = rng.randint(3, 7)
        pts = {f"P{i}": [rng.uniform(-60, 60), rng.uniform(-60, 60)] for i in range(n)}
        names = sorted(pts)
        edges = [[names[i], names[i + 1]] for i in range(n - 1)]  # a chain: start to goal
        if rng.random() < 0.5:
            a, b = rng.sample(names[1:-1] or names, 2) if n > 3 else (names[0], names[2])
            if [a, b] not in edges and [b, a] not in edges:
                edges.append([a, b])
        data = {
            "version": 2,
            "name": f"r{k}",
            "start": names[0],
            "goal": names[-1],
            "edges": edges,
            "points": pts,
        }
        try:
            maze = maze_from_mapping(data, f"r{k}.toml")
        except MazeFormatError as exc:
            assert f"r{k}.toml" in str(exc)
            continue
        loaded += 1
        least = math.radians(min_way_angle_deg(1.9))
        for p in maze.points:  # what validation promises: ways apart, tapes clear
            ways = [a for a, _ in maze.ways_at(p)]
            for i, a in enumerate(ways):
                for b in ways[i + 1 :]:
                    apart = min(b - a, 2 * math.pi - (b - a))
                    square = all(
                        abs(w / (math.pi / 2) - round(w / (math.pi / 2))) < 1e-9 for w in (a, b)
                    )
                    assert square or apart >= least - 1e-9
        for i, (a, b) in enumerate(maze.edges):
            for c, d in maze.edges[i + 1 :]:
                if not {a, b} & {c, d}:
                    ends = [[v * 100 for v in maze.points[q]] for q in (a, b, c, d)]
                    assert _segment_distance(*map(tuple, ends)) >= 2 * 1.9 - 1e-6
        rasterise(maze)
    assert loaded > 0  # some random layouts are valid mazes


def test_the_start_pose_runs_along_an_angled_start_edge_beside_curves():
    data = {
        "version": 2,
        "name": "c",
        "start": "S",
        "goal": "G",
        "edges": [["S", "A"], ["A", "B"], ["B", "G"]],
        "curves": [["A", "C", "north", "east"]],
        "points": {"S": [-20, 10], "A": [0, 30], "B": [30, 30], "C": [20, 70], "G": [30, 0]},
    }
    maze = maze_from_mapping(data, "c.toml")
    assert maze.curves and not maze.is_square("S")
    assert maze.start_pose()[2] == pytest.approx(math.radians(45))
