"""Generated mazes: always valid v1 mazes with loops, dead ends and irregular spacing."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from linefollow_sim.cli import main
from linefollow_sim.track import load_maze
from linefollow_sim.track.generate import generate, junction_count


@settings(max_examples=40, deadline=None)
@given(
    cols=st.integers(2, 12),
    rows=st.integers(2, 12),
    loops=st.floats(0.0, 0.6),
    seed=st.integers(0, 10_000),
)
def test_generated_mazes_are_valid(cols, rows, loops, seed):
    maze = generate(cols, rows, loops, seed)  # validation raises on any broken rule
    assert maze.kind(maze.start).value == "dead_end" and maze.kind(maze.goal).value == "dead_end"
    assert maze.shortest_path_length_m() > 0


def test_loops_fraction_adds_loops_and_spacing_is_irregular():
    tree = generate(8, 8, 0.0, 3)
    loopy = generate(8, 8, 0.4, 3)
    # A tree has one edge fewer than points; loops add edges.
    assert len(tree.edges) == len(tree.points) - 1
    assert len(loopy.edges) > len(loopy.points) - 1 + 5
    xs = sorted({x for x, _ in loopy.points.values()})
    gaps = {round(b - a, 3) for a, b in zip(xs, xs[1:])}
    assert len(gaps) > 2
    assert junction_count(generate(12, 12, 0.3, 1)) >= 60


def test_generate_command_writes_a_loadable_file(tmp_path, capsys):
    out = tmp_path / "g.toml"
    assert (
        main(
            [
                "generate",
                "--cols",
                "5",
                "--rows",
                "4",
                "--loops",
                "0.3",
                "--seed",
                "7",
                "-o",
                str(out),
            ]
        )
        == 0
    )
    maze = load_maze(out)
    assert maze.name == "generated-5x4-loops0.3-seed7"
    assert "junctions" in capsys.readouterr().out
    assert main(["generate", "--cols", "1", "-o", str(out)]) == 2


@settings(max_examples=15, deadline=None)
@given(
    size=st.integers(3, 7),
    curves=st.floats(0.1, 1.0),
    seed=st.integers(0, 10_000),
)
def test_generated_mazes_with_curves_are_valid_and_bent(size, curves, seed):
    from linefollow_sim.track.generate import (
        MAX_STEP_SHARE,
        MIN_STEP_CM,
        MIN_STEP_SHARE,
        generate_mapping,
    )

    data = generate_mapping(size, size, 0.25, seed, curves=curves)
    maze = generate(size, size, 0.25, seed, curves=curves)  # validation raises on a bad rule
    assert len(maze.curves) == len(data.get("curves", []))
    for (a, b), (leave, arrive) in maze.curves.items():
        assert a != maze.start and b != maze.start
        if leave == arrive:  # an S-bend: a clear step the mapping tells from a straight
            (xa, ya), (xb, yb) = maze.points[a], maze.points[b]
            run, step = (
                (abs(yb - ya), abs(xb - xa)) if leave in (2, 4) else (abs(xb - xa), abs(yb - ya))
            )
            assert step * 100 >= MIN_STEP_CM - 1e-6
            assert MIN_STEP_SHARE - 0.01 <= step / run <= MAX_STEP_SHARE + 0.01


def test_curves_bend_corners_and_make_s_bends_deterministically():
    from linefollow_sim.track.generate import generate_mapping

    a = generate_mapping(5, 5, 0.25, 3, curves=0.5)
    assert a == generate_mapping(5, 5, 0.25, 3, curves=0.5)
    assert a["version"] == 2
    kinds = {leave == arrive for _, _, leave, arrive in a["curves"]}
    assert kinds == {True, False}
    straight = generate_mapping(5, 5, 0.25, 3)
    assert "curves" not in straight and len(a["points"]) < len(straight["points"])


def test_generate_command_curves_flag_writes_a_v2_file(tmp_path, capsys):
    out = tmp_path / "c.toml"
    args = ["generate", "--cols", "5", "--rows", "5", "--seed", "3", "--curves", "0.5"]
    assert main([*args, "-o", str(out)]) == 0
    text = out.read_text()
    assert "version = 2" in text and "curves = [" in text
    maze = load_maze(out)
    assert maze.curves and "curved" in capsys.readouterr().out
    from linefollow_sim.track.raster import rasterise

    floor = rasterise(maze, resolution_m=0.002)  # it draws: tape along every curve
    for a, b in maze.curves:
        line = maze.edge_polyline(a, b)
        x, y = line[len(line) // 2]
        assert floor.reflectance_at(x, y) < 0.5 * maze.floor_reflectance
    with pytest.raises(SystemExit) as info:  # a share above 1 is refused (exit 2)
        main([*args[:-1], "1.5", "-o", str(out)])
    assert info.value.code == 2
