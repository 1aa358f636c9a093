"""The Table I experiment and the calibrate command, on short real runs."""

from __future__ import annotations

import json
import tomllib

import pytest

from linefollow_sim.cli import main
from linefollow_sim.controller.distance import DistanceCalibration
from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.experiments.distance import (
    distance_table,
    free_run_speed_ratio,
    line_maze,
    measure_line,
)
from linefollow_sim.robot.params import MotorParams, RobotParams


def test_free_run_speed_ratio_is_the_motor_mismatch():
    robot = RobotParams(motor=MotorParams(speed_mismatch=0.04))
    assert free_run_speed_ratio(robot) == pytest.approx(1.04, abs=0.003)


def test_a_calibration_line_gives_one_segment_with_the_zigzag_in_it():
    length = 0.4
    assert line_maze(length).edge_length_m("S", "F") == pytest.approx(length)
    seg = measure_line(length, 3, RobotParams(), MissionParams(follower="bangbang"))
    assert seg.start_event == -1 and seg.end_event == 0
    assert seg.n_right + seg.n_left >= 4  # the bang-bang follower zigzagged
    assert len(seg.left_rotations) + len(seg.right_rotations) >= 4
    # The raw encoder distance exceeds the line: zigzag and rotations add path.
    assert seg.raw_m > length


def test_on_a_short_run_odometry_beats_raw_encoder_distance():
    # Uncalibrated but for the end-of-tape lag: both see the same segments.
    mission = MissionParams(follower="bangbang")
    result = distance_table((0.3, 0.5), 2, RobotParams(), mission)
    err = result["mean_abs_error_pct"]
    assert err["odometry"] < err["raw"]
    assert 0.2 < err["raw"] < 3.0  # the zigzag's excess, of the paper's order
    row = result["rows"][0]
    for key in ("actual_cm", "raw_cm", "eq2_cm", "eq8_cm", "odometry_cm", "raw_sd_cm"):
        assert key in row


def test_calibrate_then_distance_table_commands(tmp_path, capsys):
    cal_path = tmp_path / "cal.toml"
    assert (
        main(
            [
                "calibrate",
                "--follower",
                "pid",
                "--lengths",
                "20,40,60",
                "--trials",
                "1",
                "--out",
                str(cal_path),
            ]
        )
        == 0
    )
    data = tomllib.loads(cal_path.read_text())
    assert set(data) == {p.name for p in DistanceCalibration.FIELDS}
    assert 0.98 < data["odometry_scale"] < 1.02 and 1.0 < data["speed_ratio"] < 1.06
    out_json = tmp_path / "table.json"
    assert (
        main(
            [
                "distance-table",
                "--follower",
                "pid",
                "--lengths",
                "25,45",
                "--trials",
                "2",
                "--calibration",
                str(cal_path),
                "--json",
                str(out_json),
            ]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert "Actual length" in text and "Length from eq. (8)" in text
    table = json.loads(out_json.read_text())
    assert [r["actual_cm"] for r in table["rows"]] == [25.0, 45.0]
    assert set(table["mean_abs_error_pct"]) >= {"raw", "eq2", "eq8", "odometry"}
    assert table["calibration"]["odometry_scale"] == pytest.approx(data["odometry_scale"])


def test_bad_lengths_are_a_usage_error(capsys):
    with pytest.raises(SystemExit) as info:
        main(["distance-table", "--lengths", "10,abc"])
    assert info.value.code == 2
    assert "argument --lengths: expected a number, got 'abc'" in capsys.readouterr().err
