"""Batch runs: product of mazes x seeds x --set values, process pool, Dask, resume, errors."""

from __future__ import annotations

import json

import pytest

from linefollow_sim import batch
from linefollow_sim.cli import main
from linefollow_sim.errors import ParamsError
from tests.conftest import MAZES


def test_parse_sets_and_the_job_product():
    sets = batch.parse_sets(
        ["robot.motor.speed_mismatch=0,0.02,0.05", "controller.follower=pid,bangbang"]
    )
    assert sets == [
        ("robot.motor.speed_mismatch", [0, 0.02, 0.05]),
        ("controller.follower", ["pid", "bangbang"]),
    ]
    jobs = batch.make_jobs([MAZES / "corners.toml", MAZES / "paper_fig1.toml"], 3, sets)
    assert len(jobs) == 2 * 3 * 3 * 2
    assert len({j.ident for j in jobs}) == len(jobs)  # every job has its own id
    with pytest.raises(ParamsError, match="keys start with"):
        batch.parse_sets(["motor.speed=1"])
    with pytest.raises(ParamsError, match="expected key=value"):
        batch.parse_sets(["robot.motor.speed_mismatch"])


def test_local_pool_batch_writes_summaries_and_a_failed_run_is_a_row(tmp_path):
    out = tmp_path / "b"
    code = main(
        [
            "batch",
            str(MAZES / "corners.toml"),
            "--seeds",
            "2",
            "--workers",
            "2",
            "--set",
            "robot.motor.speed_mismatch=0.01,0.04",
            "--set",
            "robot.chassis.mass_kg=0.12,-1",
            "--no-progress",
            "--out",
            str(out),
        ]
    )
    assert code == 1  # the negative mass cannot run
    summary = json.loads((out / "summary.json").read_text())
    rows = summary["runs"]
    assert len(rows) == 2 * 2 * 2
    bad = [r for r in rows if r["params"]["robot.chassis.mass_kg"] == -1]
    assert all(r["status"] == "error" and "mass_kg" in r["error"] for r in bad)
    good = [r for r in rows if r["params"]["robot.chassis.mass_kg"] == 0.12]
    assert all(r["status"] == "ok" and r["map_correct"] for r in good)
    agg = summary["aggregate"]
    assert agg["robot.chassis.mass_kg"]["-1"]["success_rate"] == 0.0
    assert agg["robot.chassis.mass_kg"]["0.12"]["success_rate"] == 1.0
    header = (out / "summary.csv").read_text().splitlines()[0]
    assert header.startswith("job,maze,seed,params,status")
    assert "success" not in header and (out / "aggregate.txt").exists()


def test_resume_runs_only_what_is_missing(tmp_path, monkeypatch):
    jobs = batch.make_jobs([MAZES / "corners.toml"], 3, [])
    out = tmp_path / "r"
    first = batch.run_batch(jobs, out, progress=False)
    assert [r["status"] for r in first] == ["ok"] * 3
    (out / "runs" / f"{jobs[1].ident}.json").unlink()  # as if interrupted
    calls = []
    real = batch.run_job
    monkeypatch.setattr(batch, "run_job", lambda job: calls.append(job) or real(job))
    again = batch.run_batch(jobs, out, resume=True, progress=False)
    assert calls == [jobs[1]]
    assert [r["job"] for r in again] == [j.ident for j in jobs]


def test_dask_local_cluster_runs_the_same_jobs(tmp_path):
    distributed = pytest.importorskip("distributed")
    jobs = batch.make_jobs([MAZES / "corners.toml"], 2, [("controller.follower", ["pid"])])
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None
    ) as cluster:
        rows = batch.run_batch(
            jobs, tmp_path / "d", scheduler=cluster.scheduler_address, progress=False
        )
    local = batch.run_batch(jobs, tmp_path / "l", progress=False)
    assert [r["status"] for r in rows] == ["ok", "ok"]

    def strip(row):
        return {k: v for k, v in row.items() if k != "wall_time_s"}

    assert [strip(r) for r in rows] == [strip(r) for r in local]  # deterministic anywhere


def test_unreachable_scheduler_is_a_clear_error(tmp_path, capsys):
    pytest.importorskip("distributed")
    code = main(
        [
            "batch",
            str(MAZES / "corners.toml"),
            "--scheduler",
            "tcp://127.0.0.1:1",
            "--no-progress",
            "--out",
            str(tmp_path),
        ]
    )
    assert code == 2
    assert "cannot reach the Dask scheduler" in capsys.readouterr().err


def test_batch_runs_a_firmware_of_ones_own_over_mazes_and_seeds(tmp_path):
    import shutil

    from tests.conftest import ROOT

    shutil.copy(ROOT / "examples" / "left_hand_maze.py", tmp_path / "lh.py")
    out = tmp_path / "b"
    code = main(
        [
            "batch",
            str(MAZES / "corners.toml"),
            str(MAZES / "paper_fig1.toml"),
            "--seeds",
            "2",
            "--firmware",
            f"{tmp_path / 'lh.py'}:LeftHandSolver",
            "--set",
            "robot.motor.speed_mismatch=0,0.04",
            "--no-progress",
            "--out",
            str(out),
        ]
    )
    rows = json.loads((out / "summary.json").read_text())["runs"]
    assert code == 0 and len(rows) == 2 * 2 * 2
    assert all(r["status"] == "ok" for r in rows)


def test_batch_refuses_built_in_keys_with_another_firmware(tmp_path, capsys):
    import shutil

    from tests.conftest import ROOT

    shutil.copy(ROOT / "examples" / "line_follower.py", tmp_path / "lf.py")
    code = main(
        [
            "batch",
            str(MAZES / "corners.toml"),
            "--firmware",
            f"{tmp_path / 'lf.py'}:LineFollower",
            "--set",
            "controller.follower=pid,bangbang",
            "--no-progress",
            "--out",
            str(tmp_path / "b"),
        ]
    )
    rows = json.loads((tmp_path / "b" / "summary.json").read_text())["runs"]
    assert code == 1
    assert all("only for the built-in firmware" in r["error"] for r in rows)
