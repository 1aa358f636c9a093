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
