"""The command line: outputs, report fields, and exit codes 0 / 1 / 2."""

from __future__ import annotations

import json
import subprocess
import sys

from linefollow_sim.cli import main
from tests.conftest import MAZES


def test_run_writes_report_and_png_and_exits_0(tmp_path):
    out = tmp_path / "out"
    assert main(["run", str(MAZES / "corners.toml"), "--out", str(out), "--seed", "3"]) == 0
    report = json.loads((out / "report.json").read_text())
    for key in (
        "schema_version",
        "maze",
        "seed",
        "algorithm",
        "follower",
        "status",
        "goal_reached",
        "sim_time_s",
        "wall_time_s",
        "steps",
        "explore",
    ):
        assert key in report
    assert report["maze"] == "corners" and report["seed"] == 3
    assert report["status"] == "ok" and report["goal_reached"] is True
    assert set(report["explore"]) >= {"sim_time_s", "distance_cm"}
    assert report["steps"] == round(report["sim_time_s"] / 0.001)
    png = (out / "run.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_failed_mission_still_writes_its_report_and_exits_1(tmp_path):
    out = tmp_path / "out"
    code = main(
        ["run", str(MAZES / "corners.toml"), "--out", str(out), "--max-time", "2", "--no-png"]
    )
    assert code == 1
    report = json.loads((out / "report.json").read_text())
    assert report["status"] == "timeout" and report["goal_reached"] is False
    assert report["sim_time_s"] <= 2.01


def test_malformed_maze_exits_2_with_a_message_and_no_traceback(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\nstart = "S"\n')
    proc = subprocess.run(
        [sys.executable, "-m", "linefollow_sim", "run", str(bad), "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2
    assert "bad.toml" in proc.stderr and "missing required key(s)" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "o").exists()


def test_bad_robot_file_and_missing_maze_exit_2(tmp_path, capsys):
    robot = tmp_path / "robot.toml"
    robot.write_text("[motor]\nspeed = 1\n")
    assert (
        main(["run", str(MAZES / "corners.toml"), "--out", str(tmp_path), "--robot", str(robot)])
        == 2
    )
    assert "robot.toml: [motor] unknown key(s) speed" in capsys.readouterr().err
    assert main(["run", str(tmp_path / "none.toml"), "--out", str(tmp_path)]) == 2
    assert "no such file" in capsys.readouterr().err


def test_preference_run_reports_the_array_fast_run_and_junction_grading(tmp_path):
    out = tmp_path / "fig1"
    code = main(
        [
            "run",
            str(MAZES / "paper_fig1.toml"),
            "--out",
            str(out),
            "--no-png",
            "--algorithm",
            "preference",
            "--preference",
            "right",
        ]
    )
    assert code == 0
    report = json.loads((out / "report.json").read_text())
    assert report["algorithm"] == "preference"
    assert report["preference"]["sequence"] == "Right-Front-Left-Down"
    assert report["preference"]["array"] == [3, 1, 1]
    fast = report["fast_run"]
    assert fast["goal_reached"] is True
    assert fast["distance_cm"] < report["explore"]["distance_cm"]
    grading = report["explore"]["junction_grading"]
    assert grading["true"] == grading["detected"] > 0
    assert grading["missed"] == grading["false"] == grading["wrong_type"] == 0
    kinds = [j["kind"] for j in report["explore"]["junctions"]]
    assert kinds.count("dead_end") == 1 and "t" in kinds  # the dead end east of A
    verdicts = [j["truth"]["verdict"] for j in report["explore"]["junctions"]]
    assert verdicts[-1] == "goal" and set(verdicts[:-1]) == {"ok"}


def test_large_loop_is_outside_class_and_exits_1(tmp_path):
    out = tmp_path / "loop"
    code = main(
        [
            "run",
            str(MAZES / "large_loop.toml"),
            "--out",
            str(out),
            "--no-png",
            "--algorithm",
            "preference",
        ]
    )
    assert code == 1
    report = json.loads((out / "report.json").read_text())
    assert report["status"] == "outside_class"
    assert "fast_run" not in report


def test_table_prints_the_fig3_arrays(tmp_path, capsys):
    code = main(
        ["run", str(MAZES / "paper_fig2.toml"), "--out", str(tmp_path), "--no-png", "--table"]
    )
    assert code == 0
    text = capsys.readouterr().out
    lines = {line.split()[0]: line.split()[1:] for line in text.splitlines() if line.strip()}
    assert lines["Point"] == ["0", "1", "2", "3", "4", "3", "5", "1", "6", "1", "2", "7"]
    assert lines["Type"] == ["0", "3", "2", "2", "0", "2", "1", "3", "0", "3", "2", "0"]
    assert "1 -> 0, 2, 5, 6" in text  # A -> S, E, C, B


def test_run_sets_single_parameters_and_refuses_a_list_or_a_bad_key(tmp_path, capsys):
    out = tmp_path / "r"
    argv = ["run", str(MAZES / "corners.toml"), "--out", str(out), "--quiet", "--no-png"]
    sets = ["--set", "robot.motor.speed_mismatch=0.08", "--set", "controller.follower=bangbang"]
    assert main(argv + sets) == 0
    report = json.loads((out / "report.json").read_text())
    assert report["spec"]["robot"]["motor"]["speed_mismatch"] == 0.08
    assert report["follower"] == "bangbang"
    assert main(argv + ["--set", "robot.motor.speed_mismatch=0.08,0.1"]) == 2
    assert "run takes one value" in capsys.readouterr().err
    assert main(argv + ["--set", "robot.motor.nope=1"]) == 2
    assert "unknown parameter 'nope'" in capsys.readouterr().err


def _commands(p) -> set[str]:
    import argparse

    (sub,) = [a for a in p._actions if isinstance(a, argparse._SubParsersAction)]
    return set(sub.choices)


def test_a_command_line_builds_only_its_commands_parser_and_parses_the_same():
    from linefollow_sim.cli import COMMANDS, parser

    assert _commands(parser([])) == set(COMMANDS)  # --help lists them all
    assert _commands(parser(["nonsense"])) == set(COMMANDS)  # and so does the usage error
    for argv in (
        ["run", "mazes/corners.toml", "--seed", "3", "--no-png", "--out", "o"],
        ["batch", "mazes/corners.toml", "--seeds", "4", "--out", "o"],
        ["check", "mazes/corners.toml"],
    ):
        assert _commands(parser(argv)) == {argv[0]}
        assert parser(argv).parse_args(argv) == parser([]).parse_args(argv)


def test_a_usage_error_at_the_top_level_names_every_command(capsys):
    import pytest

    from linefollow_sim.cli import COMMANDS, parser

    with pytest.raises(SystemExit):
        argv = ["run", "x.toml", "--out", "o", "--bogus"]
        parser(argv).parse_args(argv)
    err = capsys.readouterr().err
    assert "unrecognized arguments: --bogus" in err
    assert all(name in err for name in COMMANDS), err
