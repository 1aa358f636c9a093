"""Memory: the floor blurred strip by strip, its coverage let go during a run, the same
floors and reports either way."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from linefollow_sim.robot.params import RobotParams
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import RunSpec, SimParams
from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import BLUR_STRIP_ROWS, rasterise

ROOT = Path(__file__).resolve().parent.parent


def test_the_strip_blur_is_the_whole_floors_blur_bit_for_bit() -> None:
    floor = rasterise(load_maze(ROOT / "mazes" / "paper_fig2.toml"))
    assert floor.coverage.shape[0] > 3 * BLUR_STRIP_ROWS  # several strips, seams between
    sigma_m = RobotParams().ir.footprint_sigma_m
    sigma_px = sigma_m / floor.resolution_m
    whole = cv2.GaussianBlur(
        floor.image, (0, 0), sigmaX=sigma_px, sigmaY=sigma_px, borderType=cv2.BORDER_REPLICATE
    )
    strips = floor.blurred(sigma_m)
    assert strips.dtype == np.float32
    assert np.array_equal(strips.view(np.uint32), whole.view(np.uint32))


def test_a_run_lets_its_coverage_go_and_draws_it_again_for_renders() -> None:
    maze = load_maze(ROOT / "mazes" / "corners.toml")
    result = simulate(RunSpec(maze, seed=1, sim=SimParams(max_time_s=0.2)))
    assert result.kept_floor is None  # not held through the run
    again = result.floor
    assert np.array_equal(again.coverage, rasterise(maze).coverage)
    assert result.floor is again  # drawn once


def test_a_floor_handed_in_is_kept_and_the_report_is_the_same() -> None:
    from linefollow_sim.evaluation.report import build_report

    maze = load_maze(ROOT / "mazes" / "corners.toml")
    spec = RunSpec(maze, seed=3, sim=SimParams(max_time_s=1.0))
    floor = rasterise(maze)
    kept = simulate(spec, floor=floor)
    assert kept.kept_floor is floor
    released = simulate(spec)
    a, b = build_report(kept), build_report(released)
    for r in (a, b):
        r.pop("wall_time_s")
    assert a == b


IMPERFECT = """name = "worn"
start = "S"
goal = "F"
edges = [["S", "A"], ["A", "B"], ["B", "F"]]
[points]
S = [0, 0]
A = [0, 80]
B = [60, 80]
F = [60, 20]
[imperfections]
seed = 3
gaps_per_m = 2
worn_edge_cm = 0.4
patches_per_m2 = 20
height_sd_mm = 1.0
"""


def _same_blur(maze) -> None:  # noqa: ANN001
    from linefollow_sim.track.raster import sensor_floor

    sigma_m = RobotParams().ir.footprint_sigma_m
    floor = rasterise(maze)
    seen = sensor_floor(maze, sigma_m)
    assert seen.extent_m == floor.extent_m and seen.shape == floor.shape
    expected = floor.blurred(sigma_m)
    assert np.array_equal(seen.blurred(sigma_m).view(np.uint32), expected.view(np.uint32))


def test_the_sensor_floor_blurs_in_its_own_memory_bit_for_bit() -> None:
    _same_blur(load_maze(ROOT / "mazes" / "paper_fig2.toml"))
    _same_blur(load_maze(ROOT / "mazes" / "paper_fig2_curved.toml"))  # curves: cv2 drawn


def test_the_sensor_floor_of_an_imperfect_floor_is_the_same(tmp_path: Path) -> None:
    path = tmp_path / "worn.toml"
    path.write_text(IMPERFECT)
    _same_blur(load_maze(path))
