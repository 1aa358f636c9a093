"""Bad command-line input: a clear exit 2 found before the simulation, nothing stale left."""

from __future__ import annotations

import json
import os

import pytest

from linefollow_sim.cli import main
from tests.conftest import MAZES

CORNERS = str(MAZES / "corners.toml")


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["run", CORNERS, "--seed", "-1"], "a seed is a whole number from 0"),
        (["run", CORNERS, "--max-time", "inf"], "--max-time must be from"),
        (["run", CORNERS, "--max-time", "nan"], "--max-time must be from"),
        (["run", CORNERS, "--video-speed", "1e-4"], "--video-speed must be from"),
        (["run", CORNERS, "--tolerance", "0"], "--tolerance must be from"),
        (["calibrate", "--lengths", "nan"], "a line length in cm must be from 5 to 500"),
        (["calibrate", "--lengths", "inf"], "a line length in cm must be from 5 to 500"),
        (["calibrate", "--lengths", "0.5"], "a line length in cm must be from 5 to 500"),
        (["generate", "--loops", "2"], "--loops must be from 0 to 1"),
    ],
)
def test_bad_values_are_usage_errors(tmp_path, capsys, args, message):
    with pytest.raises(SystemExit) as info:
        main([*args, "--out", str(tmp_path / "o")])
    assert info.value.code == 2
    assert message in capsys.readouterr().err


def test_generate_refuses_a_giant_grid(tmp_path, capsys):
    code = main(["generate", "--cols", "10000", "--rows", "3", "-o", str(tmp_path / "m.toml")])
    assert code == 2
    assert "at most 100 columns and rows" in capsys.readouterr().err
    assert not (tmp_path / "m.toml").exists()


def test_out_problems_are_found_before_the_run(tmp_path, capsys):
    taken = tmp_path / "file"
    taken.write_text("x")
    assert main(["run", CORNERS, "--out", str(taken)]) == 2
    assert "exists and is not a folder" in capsys.readouterr().err
    locked = tmp_path / "locked"
    locked.mkdir()
    os.chmod(locked, 0o500)
    try:
        if os.access(locked, os.W_OK):
            pytest.skip("running as a user who can write anywhere")
        assert main(["run", CORNERS, "--out", str(locked / "o")]) == 2
        assert "cannot write there" in capsys.readouterr().err
    finally:
        os.chmod(locked, 0o700)


def test_a_film_too_long_to_make_is_refused_up_front(tmp_path, capsys):
    code = main(["run", CORNERS, "--video", "--video-speed", "0.1", "--out", str(tmp_path / "o")])
    assert code == 2
    err = capsys.readouterr().err
    assert "frames (at most 30,000)" in err
    assert not (tmp_path / "o" / "report.json").exists()


def test_a_reused_out_keeps_nothing_of_the_last_run(tmp_path):
    out = tmp_path / "o"
    assert main(["run", CORNERS, "--out", str(out), "--plots", "--telemetry"]) == 0
    assert (out / "segments.png").exists() and (out / "telemetry.csv").exists()
    assert main(["run", CORNERS, "--out", str(out), "--no-png", "--seed", "1"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["report.json"]
    assert json.loads((out / "report.json").read_text())["seed"] == 1
    assert (out / "report.json").stat().st_mode & 0o777 == 0o644


def test_a_maze_too_large_to_raster_is_refused_with_the_figure(write_maze, capsys, tmp_path):
    path = write_maze(
        """
        name = "huge"
        start = "S"
        goal = "F"
        edges = [["S", "A"], ["A", "F"]]
        [points]
        S = [0, 0]
        A = [0, 2000]
        F = [2000, 2000]
        """
    )
    assert main(["run", str(path), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "the floor raster would take 2,0" in err and "MB" in err and "budget" in err


def test_ctrl_c_ends_cleanly(monkeypatch, capsys, tmp_path):
    import linefollow_sim.cli.run as run_cmd

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(run_cmd, "simulate", interrupted)
    assert main(["run", CORNERS, "--out", str(tmp_path / "o")]) == 130
    assert capsys.readouterr().err.strip() == "linefollow-sim: interrupted"


def test_a_robot_that_cannot_follow_a_line_cannot_be_calibrated(tmp_path, capsys):
    robot = tmp_path / "robot.toml"
    robot.write_text("[ir]\nspan_counts = 1.0\n")  # the array cannot tell tape from floor
    code = main(
        [
            "calibrate",
            "--robot",
            str(robot),
            "--lengths",
            "20",
            "--trials",
            "1",
            "--out",
            str(tmp_path / "cal.toml"),
        ]
    )
    assert code == 2
    assert "cannot follow a plain line" in capsys.readouterr().err
