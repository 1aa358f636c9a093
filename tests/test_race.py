"""Race mode on a closed circuit: laps timed from the true robot, the line kept."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from linefollow_sim.cli import main
from linefollow_sim.sim.race import CELL_M, RaceJudge, course_cells
from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES


def test_the_circuit_is_lapped_with_lap_times_in_the_report(tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["run", str(MAZES / "circuit.toml"), "--algorithm", "race", "--out", str(out)]) == 0
    report = json.loads((out / "report.json").read_text())
    race = report["race"]
    assert report["status"] == "ok" and race["finished"]
    assert race["laps"] == race["laps_done"] == 3 == len(race["lap_times_s"])
    first, second, third = race["lap_times_s"]
    # The first lap learns the course at a safe duty, the second runs most of it on the
    # profile (its start is learnt again past the first curve), the third all of it.
    assert first > 1.4 * third and first > second > third
    assert race["best_lap_s"] == third
    assert race["off_track_s"] == 0.0  # the tuned follower never leaves the line
    lap_m = 3.84  # scripts/make_circuit.py
    assert 0.5 < lap_m / third < 1.5  # m/s: a real 3pi+ pace
    assert report["firmware"]["race"]["mode"] == "profile"
    assert "race: 3 of 3 laps" in capsys.readouterr().out


def test_the_judge_counts_forward_crossings_of_the_finish_line_only():
    maze = load_maze(MAZES / "circuit.toml")
    floor = rasterise(maze)
    fx, fy = maze.points[maze.goal]
    judge = RaceJudge(maze, floor, [(0.0, 0.0)], 0.002)
    t = 0.0

    def drive(x0, x1, y, steps=50):
        nonlocal t
        for x in np.linspace(x0, x1, steps):
            t += 0.1
            judge.tick(t, float(x), y, 0.0)

    def go_round():
        """Over every checkpoint square of the course (the truth's own cells)."""
        nonlocal t
        cells, x0, y1 = course_cells(floor)
        for r, c in zip(*np.nonzero(cells)):
            t += 0.01
            judge.tick(t, x0 + (c + 0.5) * CELL_M, y1 - (r + 0.5) * CELL_M, 0.0)

    drive(fx - 0.3, fx + 0.3, fy)  # lap timing starts
    drive(fx + 0.3, fx - 0.3, fy)  # backwards: not a lap
    drive(fx - 0.3, fx + 0.3, fy + 0.5)  # beside the line, not through it
    assert len(judge.crossings) == 1
    drive(fx + 0.3, fx - 0.3, fy + 0.5)
    drive(fx - 0.3, fx + 0.3, fy)  # forwards over the line again, but not round the course
    assert len(judge.crossings) == 1 and judge.report()["crossings_refused"] == 1
    drive(fx + 0.3, fx - 0.3, fy + 0.5)
    t0 = t
    go_round()
    drive(fx - 0.3, fx + 0.3, fy)
    assert len(judge.crossings) == 2 and judge.report()["laps_done"] == 1
    assert judge.report()["lap_times_s"][0] > t0 - judge.crossings[0]


def test_off_track_time_counts_ticks_with_no_sensor_over_tape():
    maze = load_maze(MAZES / "circuit.toml")
    floor = rasterise(maze)
    fx, fy = maze.points[maze.goal]
    judge = RaceJudge(maze, floor, [(0.0, 0.0)], 0.002)
    judge.tick(0.0, fx - 0.1, fy, 0.0)  # behind the line: armed
    judge.tick(0.002, fx + 0.01, fy, 0.0)  # the first crossing: timed from here
    for k in range(100):
        judge.tick(0.004 + k * 0.002, fx + 0.2, fy + 0.3, math.pi / 2)  # off the tape
    assert judge.report()["off_track_s"] == pytest.approx(0.2)


def test_a_race_on_a_line_that_ends_stops_lost(tmp_path):
    import cv2

    # A "circuit" whose tape is one straight that ends: the racer runs off its end.
    floor = np.full((100, 300), 255, np.uint8)
    floor[47:53, 10:200] = 0  # 1.9 cm wide at 3 mm per pixel, rows run south
    cv2.imwrite(str(tmp_path / "line.png"), floor)
    track = tmp_path / "line.toml"
    track.write_text(
        'name = "line"\nimage = "line.png"\nmm_per_px = 3.0\nstart = [10, 15, 0]\n'
        "finish = [40, 15]\nend_zone_size = 0\nlaps = 1\n"
    )
    # The fixed-duty follower (the learning lap's PID may follow the tape's end round and
    # back along the line instead: a line that ends is no circuit).
    fixed = tmp_path / "fixed.toml"
    fixed.write_text('race_mode = "fixed"\n')
    out = tmp_path / "o"
    args = ["run", str(track), "--algorithm", "race", "--controller", str(fixed)]
    code = main(args + ["--no-png", "--out", str(out)])
    assert code == 1
    report = json.loads((out / "report.json").read_text())
    # It backs up to the line and tries again, more slowly, then ends lost (on this narrow
    # floor it drifts off it once the line has run out under it).
    assert report["status"] == "lost", report["reason"]
    assert report["firmware"]["race"]["recoveries"] >= 1


def test_a_robot_started_on_the_line_is_timed_from_when_it_next_comes_round():
    maze = load_maze(MAZES / "circuit.toml")
    floor = rasterise(maze)
    fx, fy = maze.points[maze.goal]
    judge = RaceJudge(maze, floor, [(0.0, 0.0)], 0.002)
    judge.tick(0.0, fx - 0.001, fy, 0.0)  # on the line at the start
    judge.tick(0.1, fx + 0.05, fy, 0.0)  # rolls over it: not a timed crossing
    assert judge.crossings == []
    judge.tick(4.0, fx - 0.2, fy, 0.0)  # back round, behind the line
    judge.tick(4.1, fx + 0.01, fy, 0.0)
    assert judge.crossings == [4.1]


def test_show_draws_an_image_track(tmp_path):
    out = tmp_path / "c.png"
    assert main(["show", str(MAZES / "circuit.toml"), "-o", str(out)]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"


def test_the_circuits_limit_is_a_point_mass_on_its_true_centre_line():
    from linefollow_sim.robot.params import RobotParams, WheelParams
    from linefollow_sim.sim.race_limit import (
        curvatures,
        limit_lap,
        smooth_closed,
        trace_centre_line,
    )

    maze = load_maze(MAZES / "circuit.toml")
    floor = rasterise(maze)
    pts = trace_centre_line(floor, maze.start_pose(), maze.line_width_m)
    assert math.dist(pts[0], pts[-1]) < 0.01  # round, closed
    ds, kappa = curvatures(smooth_closed(pts))
    assert float(ds.sum()) == pytest.approx(3.84, rel=0.01)  # scripts/make_circuit.py's course
    assert 1 / kappa.max() == pytest.approx(0.15, abs=0.01)  # its tightest arc: 15 cm
    robot = RobotParams()
    limit = limit_lap(pts, robot)
    fast = limit_lap(pts, dataclasses.replace(robot, wheel=WheelParams(grip_mu=3.0)))
    assert fast["limit_lap_s"] < limit["limit_lap_s"]  # more grip, a faster limit
    assert limit["limit_lap_s"] > float(ds.sum()) / limit["v_top_mps"]  # the curves cost
    # The motors' force falls from the stall force (not from the grip) towards top speed.
    assert limit["motor_mps2"] > 3 * limit["drive_mps2"]
    # A differential drive's outer wheel at top speed holds its centre below it in a
    # curve: that costs 9 % here (for comparison; the limit is the point mass's).
    assert limit["wheels_limit_lap_s"] == pytest.approx(1.09 * limit["limit_lap_s"], rel=0.01)


def test_a_race_report_gives_each_laps_ratio_to_the_limit(tmp_path):
    out = tmp_path / "r"
    main(["run", str(MAZES / "circuit.toml"), "--algorithm", "race", "--no-png", "--out", str(out)])
    race = json.loads((out / "report.json").read_text())["race"]
    limit = race["limit"]["limit_lap_s"]
    assert race["lap_ratio"] == [round(t / limit, 4) for t in race["lap_times_s"]]
    assert all(r > 1.0 for r in race["lap_ratio"])  # no line follower beats the point mass


def test_a_race_that_loses_the_line_backs_up_rejoins_it_and_slows_down(tmp_path):
    """8 cm corners at the fixed follower's default race duty: the array overshoots; the
    firmware backs up to the line, goes on more slowly, and finishes its laps (it used to
    stop lost)."""
    r, w, h = 8.0, 100.0, 60.0
    pts = [(x, 0.0) for x in np.arange(r, w - r, 2.0)]
    for (cx, cy), a0, run in (
        ((w - r, r), -90, [(w, y) for y in np.arange(r + 2, h - r, 2.0)]),
        ((w - r, h - r), 0, [(x, h) for x in np.arange(w - r - 2, r, -2.0)]),
        ((r, h - r), 90, [(0.0, y) for y in np.arange(h - r - 2, r, -2.0)]),
        ((r, r), 180, []),
    ):
        pts += [
            (cx + r * math.cos(math.radians(a0 + t)), cy + r * math.sin(math.radians(a0 + t)))
            for t in range(0, 91, 5)
        ]
        pts += run
    src = tmp_path / "tight.csv"
    src.write_text("\n".join(f"{x + 20:.3f},{y + 20:.3f}" for x, y in pts))
    track = tmp_path / "tight" / "tight.toml"
    assert main(["import", str(src), "--units", "cm", "--closed", "--out", str(track)]) == 0
    out = tmp_path / "o"
    fixed = tmp_path / "fixed.toml"
    fixed.write_text('race_mode = "fixed"\n')
    args = ["run", str(track), "--algorithm", "race", "--controller", str(fixed)]
    code = main(args + ["--no-png", "--out", str(out)])
    report = json.loads((out / "report.json").read_text())
    assert code == 0 and report["race"]["laps_done"] == 3
    assert report["firmware"]["race"]["recoveries"] >= 1
    assert report["firmware"]["race"]["pace"] < 1.0
    assert report["race"]["off_track_s"] > 0  # the official counted the time off the line
