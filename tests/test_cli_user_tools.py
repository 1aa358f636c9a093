"""What a user reaches for around a run: check, show, params, progress, the summary line,
where a failed run ended, batch sweeps with pictures and charts, help with defaults."""

from __future__ import annotations

import io
import json
import warnings
from pathlib import Path

import cv2
import numpy as np
import pytest

from linefollow_sim.cli import main
from linefollow_sim.cli.run import ProgressLine
from linefollow_sim.controller.distance import DistanceCalibration
from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.robot.params import RobotParams, load_robot_params
from linefollow_sim.toml_params import load_params
from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES, ROOT


def test_check_summarises_each_maze_and_names_a_bad_file(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\nstart = "S"\n')
    code = main(["check", str(MAZES / "paper_fig2.toml"), str(MAZES / "tree_deep.toml"), str(bad)])
    out, err = capsys.readouterr()
    assert code == 2  # one bad file: exit 2, the good ones still summarised
    assert "paper_fig2.toml: ok" in out and "tree_deep.toml: ok" in out
    assert "junctions: 3 (2 T, 1 cross)" in out  # Fig. 2: A and D are T, ... see below
    assert "loops: 1; outside Section II's class" in out
    assert "loops: 0; in Section II's class" in out
    assert "shortest path 208 cm" in out
    assert str(bad) in err and "Traceback" not in err


def test_check_json_matches_the_maze(capsys):
    assert main(["check", "--json", str(MAZES / "corners.toml")]) == 0
    s = json.loads(capsys.readouterr().out)
    maze = load_maze(MAZES / "corners.toml")
    assert s["points"] == len(maze.points) and s["edges"] == len(maze.edges)
    assert s["kinds"]["corner"] == 5 and s["kinds"]["dead_end"] == 2
    assert s["loops"] == 0 and s["section_ii_class"] is True
    assert s["shortest_path_cm"] == pytest.approx(maze.shortest_path_length_m() * 100, abs=0.1)


def test_show_draws_the_floor_with_marks_and_floor_only_is_the_raster(tmp_path):
    out = tmp_path / "maze.png"
    assert main(["show", str(MAZES / "paper_fig2.toml"), "-o", str(out)]) == 0
    img = cv2.imread(str(out))
    assert img is not None and img.shape[0] > 500
    red = (img[:, :, 2] > 180) & (img[:, :, 1] < 80) & (img[:, :, 0] < 80)
    green = (img[:, :, 1] > 140) & (img[:, :, 0] < 80) & (img[:, :, 2] < 80)
    assert red.sum() > 100 and green.sum() > 50  # end-zone square, start circle
    raw = tmp_path / "floor.png"
    assert main(["show", str(MAZES / "paper_fig2.toml"), "-o", str(raw), "--floor-only"]) == 0
    floor = rasterise(load_maze(MAZES / "paper_fig2.toml"))
    back = cv2.imread(str(raw), cv2.IMREAD_GRAYSCALE)
    assert np.array_equal(255 - back, floor.coverage)  # one pixel per raster cell, exact
    assert main(["show", str(MAZES / "paper_fig2.toml"), "-o", str(tmp_path / "m.jpg")]) == 2


def test_params_prints_toml_that_loads_back_with_units_and_sources(tmp_path, capsys):
    assert main(["params", "--only", "robot"]) == 0
    text = capsys.readouterr().out
    assert "wheel_diameter_m = 0.032  # m; wheel diameter" in text
    assert "Pololu 32x7 mm wheel" in text  # the part the default comes from
    assert "maze files are in cm" in text
    (tmp_path / "r.toml").write_text(text)
    assert load_robot_params(tmp_path / "r.toml") == RobotParams()
    assert main(["params", "--only", "controller"]) == 0
    (tmp_path / "c.toml").write_text(capsys.readouterr().out)
    assert load_params(MissionParams, tmp_path / "c.toml").as_dict() == MissionParams().as_dict()
    robot = ROOT / "robots" / "pololu-3pi-2040.toml"
    assert main(["params", "--only", "robot", "--robot", str(robot)]) == 0
    text = capsys.readouterr().out
    assert "count = 5" in text and "default 8" in text  # a changed value names its default


def test_a_calibration_for_another_follower_is_warned_about(tmp_path, capsys):
    cal = tmp_path / "cal.toml"
    cal.write_text('follower = "bangbang"\n')
    assert DistanceCalibration.from_dict({"follower": "bangbang"}).follower == "bangbang"
    args = ["run", str(MAZES / "corners.toml"), "--no-png", "--out", str(tmp_path / "o")]
    with warnings.catch_warnings():
        warnings.simplefilter("default")
        assert main([*args, "--calibration", str(cal)]) == 0
    err = capsys.readouterr().err
    assert "warning: the calibration was fitted with the bangbang follower" in err
    assert main([*args, "--calibration", str(cal), "--follower", "bangbang"]) == 0
    assert "warning" not in capsys.readouterr().err


def test_mapping_only_flags_are_refused_with_another_algorithm(tmp_path, capsys):
    code = main(
        ["run", str(MAZES / "tree_deep.toml"), "--algorithm", "preference", "--objective", "time",
         "--out", str(tmp_path / "o")]
    )  # fmt: skip
    assert code == 2
    assert "--objective: only for --algorithm mapping, not preference" in capsys.readouterr().err


def test_the_summary_line_has_the_competitions_numbers(tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["run", str(MAZES / "paper_fig2.toml"), "--no-png", "--out", str(out)]) == 0
    line = capsys.readouterr().out
    report = json.loads((out / "report.json").read_text())
    score = report["score"]
    fast, explore = report["fast_run"]["sim_time_s"], report["explore"]["sim_time_s"]
    assert score["fast_run_s"] == fast
    assert score["with_search_s"] == pytest.approx(fast + explore / 30, abs=1e-3)
    assert f"score {fast:.2f} s" in line and "with explore / 30" in line
    assert f"explore {explore:.1f} s" in line and "fast run" in line
    assert "8 points mapped" in line and "plan S-A-E-F" in line
    assert report["end"]["status"] == "ok" and report["end"]["stage"] == "fast"


def test_the_summary_names_a_race_or_a_follow_by_what_the_robot_did():
    from linefollow_sim.cli.run import summary_line

    base = {"maze": "m", "status": "ok", "reason": "", "explore": {"sim_time_s": 14.2,
            "distance_cm": 608.0}, "sim_time_s": 14.2, "wall_time_s": 0.2}  # fmt: skip
    for algorithm, label in (("follow", "follow"), ("race", "run"), ("mapping", "explore")):
        line = summary_line({**base, "algorithm": algorithm}, Path("o"))
        assert f"m: ok; {label} 14.2 s 608 cm" in line, (algorithm, line)


def test_a_failed_run_says_where_it_ended_in_the_line_the_report_and_the_png(tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["run", str(MAZES / "tree_deep.toml"), "--max-time", "5", "--out", str(out)]) == 1
    line = capsys.readouterr().out
    report = json.loads((out / "report.json").read_text())
    end = report["end"]
    assert end["status"] == "timeout" and end["stage"] == "explore" and end["t_s"] == 5.0
    a, b = end["edge"]
    maze = load_maze(MAZES / "tree_deep.toml")
    assert {a, b} <= set(maze.points) and end["off_line_cm"] < 2.0
    assert f"on edge {a}-{b}" in line and "ended 5.0 s in" in line
    assert report["score"] is None
    img = cv2.imread(str(out / "run.png"))
    red = (img[:, :, 2] > 180) & (img[:, :, 1] < 70) & (img[:, :, 0] < 70)
    # The cross: red pixels around the end pose (the end zone square is red too: far away).
    floor = rasterise(maze)
    col, row = floor.world_to_pixel(end["x_cm"] / 100, end["y_cm"] / 100)
    scale = min(1.0, 1600 / max(floor.shape))
    r0, c0 = int(row * scale) + 56, int(col * scale)  # the title band is 56 px
    assert red[r0 - 15 : r0 + 16, c0 - 15 : c0 + 16].sum() > 20


def test_progress_line_redraws_in_place_and_clears():
    stream = io.StringIO()
    progress = ProgressLine(stream, 1800.0)
    progress._last = -1.0  # draw now

    class Link:  # what the loop hands over: the firmware's link
        def points_mapped(self):
            return 7

    progress(12.5, "explore", Link())
    progress.close()
    text = stream.getvalue()
    assert text.startswith("\r  explore:    12.5 s simulated (limit 1800 s), 7 points mapped")
    assert "x real time" in text and text.endswith("\r")


def test_no_progress_line_off_a_terminal(tmp_path, capsys):
    main(["run", str(MAZES / "corners.toml"), "--no-png", "--out", str(tmp_path / "o")])
    assert "\r" not in capsys.readouterr().err


def test_help_shows_defaults_everywhere(capsys):
    for cmd, expect in [
        ("run", ["(default: 0)", "(default: 1800.0)"]),
        ("generate", ["(default: 5)", "seed of the maze's layout (default: 0)"]),
        ("batch", ["(default: 1)"]),
        ("distance-table", ["(default: 8)"]),
    ]:
        with pytest.raises(SystemExit):
            main([cmd, "--help"])
        text = " ".join(capsys.readouterr().out.split())
        for e in expect:
            assert e in text, (cmd, e)


def test_batch_sweeps_robots_keeps_pictures_and_charts_per_value(tmp_path, capsys):
    robot_3pi = ROOT / "robots" / "pololu-3pi-2040.toml"
    default = tmp_path / "default.toml"
    assert main(["params", "--only", "robot"]) == 0
    default.write_text(capsys.readouterr().out)
    out = tmp_path / "b"
    code = main(
        ["batch", str(MAZES / "corners.toml"), "--robot", str(robot_3pi), "--robot", str(default),
         "--set", "robot.motor.speed_mismatch=0,0.05", "--png", "--plots", "--no-progress",
         "--workers", "2", "--out", str(out)]
    )  # fmt: skip
    assert code == 0
    rows = json.loads((out / "summary.json").read_text())["runs"]
    assert len(rows) == 4
    assert {r["params"]["robot"] for r in rows} == {str(robot_3pi), str(default)}
    assert all(r["sim_time_s"] > 0 for r in rows)
    pngs = sorted(Path(out / "pngs").glob("*.png"))
    assert len(pngs) == 4 and all(p.read_bytes()[:4] == b"\x89PNG" for p in pngs)
    charts = {p.name for p in (out / "plots").glob("*.png")}
    assert {"robot_success.png", "robot_times.png"} <= charts
    assert {"robot.motor.speed_mismatch_success.png", "maze_times.png"} <= charts
