"""The floor raster has tape exactly where the maze file says, and nowhere else."""

from __future__ import annotations

import numpy as np
import pytest

from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES


@pytest.fixture(scope="module")
def fig2():
    maze = load_maze(MAZES / "paper_fig2.toml")
    return maze, rasterise(maze)


def test_tape_along_every_edge(fig2):
    maze, floor = fig2
    half = maze.line_width_m / 2
    for a, b in maze.edges:
        (xa, ya), (xb, yb) = maze.points[a], maze.points[b]
        for f in (0.3, 0.5, 0.7):  # away from the end points, where other tapes meet
            x, y = xa + f * (xb - xa), ya + f * (yb - ya)
            if maze.in_end_zone(x, y):
                continue
            assert floor.reflectance_at(x, y) == pytest.approx(maze.tape_reflectance, abs=1e-6)
            # Across the tape: inside just within half a width, floor just beyond it.
            dx, dy = (0.0, 1.0) if ya == yb else (1.0, 0.0)
            inside = half - 0.0015
            outside = half + 0.0015
            assert floor.reflectance_at(x + dx * inside, y + dy * inside) == pytest.approx(
                maze.tape_reflectance, abs=1e-6
            )
            assert floor.reflectance_at(x + dx * outside, y + dy * outside) == pytest.approx(
                maze.floor_reflectance, abs=1e-6
            )


def test_floor_away_from_tape(fig2):
    maze, floor = fig2
    # The middle of the A-C-D-E loop is bare floor.
    assert floor.reflectance_at(0.56, 0.92) == pytest.approx(maze.floor_reflectance, abs=1e-6)
    # Outside the image: floor.
    assert floor.reflectance_at(-50.0, 50.0) == pytest.approx(maze.floor_reflectance, abs=1e-6)


def test_end_zone_is_a_filled_square_wider_than_the_array(fig2):
    maze, floor = fig2
    gx, gy = maze.points[maze.goal]
    half = maze.end_zone_size_m / 2
    assert maze.end_zone_size_m > 7 * 0.009525
    for fx in (-0.9, 0.0, 0.9):
        for fy in (-0.9, 0.0, 0.9):
            assert floor.reflectance_at(gx + fx * half, gy + fy * half) == pytest.approx(
                maze.tape_reflectance, abs=1e-6
            )
    assert floor.reflectance_at(gx + half + 0.003, gy) == pytest.approx(
        maze.floor_reflectance, abs=1e-6
    )


def test_world_pixel_round_trip(fig2):
    _, floor = fig2
    for x, y in ((0.0, 0.0), (0.123, -0.045), (1.1, 1.3)):
        col, row = floor.world_to_pixel(x, y)
        assert floor.pixel_to_world(col, row) == pytest.approx((x, y))
    # Rows run south: a point further north has a smaller row.
    assert floor.world_to_pixel(0.0, 0.5)[1] < floor.world_to_pixel(0.0, 0.1)[1]


def test_resolution_sets_the_pixel_size():
    maze = load_maze(MAZES / "corners.toml")
    fine, coarse = rasterise(maze, 0.001), rasterise(maze, 0.002)
    assert fine.shape[0] == pytest.approx(2 * coarse.shape[0], abs=2)
    assert fine.shape[1] == pytest.approx(2 * coarse.shape[1], abs=2)


def test_blur_keeps_the_tape_centre_dark_and_softens_the_edge(fig2):
    maze, floor = fig2
    blurred = floor.blurred(0.002)
    x, y = maze.points["S"][0], 0.3  # on S-A, a vertical tape
    col, row = floor.world_to_pixel(x, y)
    r, c = int(row), int(col)
    assert blurred[r, c] < 0.1
    edge_c = int(floor.world_to_pixel(x + maze.line_width_m / 2, y)[0])
    assert 0.2 < blurred[r, edge_c] < 0.7


def _line(length_cm: float, x_cm: float = 0.0, width_cm: float = 1.905) -> object:
    from linefollow_sim.track.formats import maze_from_mapping

    return maze_from_mapping(
        {
            "name": "line",
            "start": "S",
            "goal": "F",
            "line_width": width_cm,
            "edges": [["S", "A"], ["A", "F"]],
            "points": {"S": [x_cm, 0], "A": [x_cm, length_cm], "F": [x_cm + 40, length_cm]},
        }
    )


@pytest.mark.parametrize("x_cm", [0.0, 0.0137, 0.05, 0.0731])
def test_tape_is_as_wide_as_the_file_says_wherever_it_lies(x_cm):
    """Area coverage: across the tape the coverage sums to the line width (3/4 inch:
    19.05 mm, not 19 or 20), and its centroid is the tape's centre, to far under 0.1 mm."""
    maze = _line(30.0, x_cm)
    floor = rasterise(maze)
    res = floor.resolution_m
    _, row = floor.world_to_pixel(0.0, 0.15)
    across = floor.coverage[int(row)].astype(float) / 255
    width = across.sum() * res
    assert width == pytest.approx(0.01905, abs=2e-6)
    centres = floor.x0_m + (np.arange(across.size) + 0.5) * res
    centre = (across * centres).sum() / across.sum()
    assert centre == pytest.approx(x_cm / 100, abs=2e-6)


@pytest.mark.parametrize("length_cm", [8.0, 10.03, 14.0, 30.011])
def test_the_tape_of_a_line_is_exactly_as_long_as_the_file_says(length_cm):
    """A calibration line's tape runs half a width past both of its points: the coverage
    summed along the tape's axis is its length plus one width, to 0.004 mm (the uint8
    coverage of its two end pixels)."""
    from linefollow_sim.experiments.distance import line_maze

    maze = line_maze(length_cm / 100)
    floor = rasterise(maze)
    col, _ = floor.world_to_pixel(0.0, 0.0)
    along = floor.coverage[:, int(col)].astype(float) / 255
    assert along.sum() * floor.resolution_m == pytest.approx(
        length_cm / 100 + maze.line_width_m, abs=4.5e-6
    )


def test_reflectance_mixes_floor_and_tape_by_coverage():
    maze = _line(30.0, 0.05)  # the tape's edge lies in the middle of a pixel
    floor = rasterise(maze)
    edge_x = 0.0005 + 0.01905 / 2
    value = floor.reflectance_at(edge_x, 0.15)
    assert maze.tape_reflectance < value < maze.floor_reflectance
    assert floor.image.dtype == np.float32 and floor.coverage.dtype == np.uint8


def _whole_rows_blur(floor, sigma_m: float) -> np.ndarray:
    """The blur strip by strip over whole rows (the pieces the tape reaches switched off)."""
    import linefollow_sim.track.raster as raster

    keep = raster._bare_blur
    raster._bare_blur = lambda *args: None
    try:
        return floor.blurred(sigma_m)
    finally:
        raster._bare_blur = keep


@pytest.mark.parametrize("name", ["corners", "paper_fig2_curved", "tree_deep", "grid_12cm"])
@pytest.mark.parametrize("sigma_mm", [0.5, 2.0, 3.0])
def test_blurring_only_where_the_tape_reaches_gives_the_whole_rows_bits(name, sigma_mm):
    from linefollow_sim.track.raster import sensor_floor

    maze = load_maze(MAZES / f"{name}.toml")
    floor = rasterise(maze)
    whole = _whole_rows_blur(floor, sigma_mm / 1000)
    assert np.array_equal(floor.blurred(sigma_mm / 1000), whole)
    assert np.array_equal(sensor_floor(maze, sigma_mm / 1000).seen, whole)
    # and it is a blur: bare floor far from the tape, the tape's centre dark
    assert whole[0, 0] == pytest.approx(floor.floor_reflectance, abs=1e-6)
    assert whole.min() < floor.floor_reflectance / 2


def test_blurring_where_the_tape_reaches_keeps_the_bits_at_the_floors_edges():
    # Tape up to the floor's very edges (an image track has no margin): a piece ending
    # where the row ends must leave OpenCV's scalar code the row's own last columns.
    from dataclasses import replace

    rng = np.random.default_rng(5)
    base = rasterise(load_maze(MAZES / "corners.toml"))
    for trial in range(40):
        rows, cols = int(rng.integers(1, 300)), int(rng.integers(20, 700))
        cov = np.zeros((rows, cols), np.uint8)
        for _ in range(int(rng.integers(1, 5))):
            c0 = int(rng.integers(0, cols))
            cov[:, c0 : c0 + int(rng.integers(1, 30))] = 255  # a line, maybe at an edge
        cov[:, cols - int(rng.integers(1, 8)) :] = rng.integers(0, 256)  # the right edge
        floor = replace(base, coverage=cov)
        for sigma_mm in (0.3, 2.0, 5.0):
            whole = _whole_rows_blur(floor, sigma_mm / 1000)
            assert np.array_equal(floor.blurred(sigma_mm / 1000), whole), (trial, sigma_mm)
