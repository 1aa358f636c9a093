"""Sweeps: a worker keeps each maze's floor with its blur for every job on it, and the
summaries come from the rows as written, not from the folder read again."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from linefollow_sim import batch
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.options import build_spec
from linefollow_sim.robot.params import RobotParams
from linefollow_sim.sim.loop import simulate
from tests.conftest import MAZES


def test_a_workers_floor_keeps_its_blur_read_only_and_runs_the_same(tmp_path: Path) -> None:
    cache = batch.FloorCache()
    jobs = batch.make_jobs([MAZES / "corners.toml"], 2, [("sim.max_time_s", [1.0])])
    specs = [build_spec(j.options) for j in jobs]
    first = cache.floor(specs[0])
    assert cache.floor(specs[1]) is first  # one floor per maze
    sigma = RobotParams().ir.footprint_sigma_m
    seen = first.blurred(sigma)
    assert first.blurred(sigma) is seen and not seen.flags.writeable
    for spec in specs:  # the kept blur runs bit for bit as a fresh floor does
        a, b = build_report(simulate(spec, floor=cache.floor(spec))), build_report(simulate(spec))
        a.pop("wall_time_s"), b.pop("wall_time_s")
        assert a == b


def test_the_cache_lets_the_oldest_floor_go_past_its_memory_budget() -> None:
    mazes = [MAZES / "corners.toml", MAZES / "paper_fig1.toml", MAZES / "small_loop.toml"]
    specs = [build_spec(j.options) for j in batch.make_jobs(mazes, 1, [])]
    sigma = RobotParams().ir.footprint_sigma_m
    one = batch.FloorCache().floor(specs[0])
    one.blurred(sigma)
    cache = batch.FloorCache(max_mb=one.nbytes * 2.5 / 1e6)
    for spec in specs:
        cache.floor(spec).blurred(sigma)
    assert cache.held_mb() <= cache.max_mb + one.nbytes * 1.5 / 1e6
    assert cache.floor(specs[0]) is not one  # let go, built again


def test_the_summary_rows_are_the_run_files_rows(tmp_path: Path) -> None:
    jobs = batch.make_jobs([MAZES / "corners.toml"], 2, [("sim.max_time_s", [0.3])])
    rows = batch.run_batch(jobs, tmp_path, workers=1, progress=False)
    on_disk = [json.loads((tmp_path / "runs" / f"{j.ident}.json").read_text()) for j in jobs]
    assert rows == on_disk
    assert json.loads((tmp_path / "summary.json").read_text())["runs"] == on_disk
    assert np.isfinite([r["wall_time_s"] for r in rows]).all()


def test_a_kept_floor_computes_its_derived_values_once_and_runs_the_same() -> None:
    # The circuit: the race judge's course squares and traced centre line and the
    # off-line meter's grid are computed from the floor, once per kept floor.
    cache = batch.FloorCache()
    jobs = batch.make_jobs([MAZES / "circuit.toml"], 2, [("sim.max_time_s", [3.0])])
    specs = [build_spec(cache.options(j.options)) for j in jobs]
    floor = cache.floor(specs[0])
    reports = [build_report(simulate(spec, floor=cache.floor(spec))) for spec in specs]
    assert {"course_cells", "near_line"} <= {
        k if isinstance(k, str) else k[0] for k in floor.derived
    }
    assert any(isinstance(k, tuple) and k[0] == "centre_line" for k in floor.derived)
    held = dict(floor.derived)
    build_report(simulate(specs[0], floor=floor))
    assert all(floor.derived[k] is v for k, v in held.items())  # reused, not made again
    for spec, kept_report in zip(specs, reports):  # bit for bit as a fresh floor runs
        fresh = build_report(simulate(spec))
        fresh.pop("wall_time_s"), kept_report.pop("wall_time_s")
        assert kept_report == fresh
    calls = []
    assert floor.memo("x", lambda: calls.append(1) or 5) == floor.memo("x", lambda: 6) == 5
    assert calls == [1]


def test_a_worker_loads_each_maze_file_once_and_again_when_it_changes(tmp_path: Path) -> None:
    path = tmp_path / "corners.toml"
    path.write_text((MAZES / "corners.toml").read_text())
    cache = batch.FloorCache()
    jobs = batch.make_jobs([path], 2, [])
    a, b = (cache.options(j.options) for j in jobs)
    assert a.maze is b.maze and a.seed != b.seed  # one load for both jobs
    assert build_spec(a).maze == build_spec(jobs[0].options).maze
    path.write_text((MAZES / "corners.toml").read_text() + "\n# edited\n")
    assert cache.options(jobs[0].options).maze is not a.maze  # the file changed: loaded again
    missing = batch.make_jobs([path], 1, [])[0].options
    path.unlink()
    assert cache.options(missing) is missing  # the run's own load names the file
