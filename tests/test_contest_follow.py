"""``--algorithm follow``: one line from the start box to the stop box, as line-follower
contests define it (gaps bridged, fork stubs and fake parallel lines rejected), on the
contest floors and on small floors with one feature each."""

from __future__ import annotations

import json
import math
import textwrap
import tomllib

import cv2
import numpy as np
import pytest

from linefollow_sim.cli import main
from linefollow_sim.controller.mission.contest import ContestParams
from linefollow_sim.track import load_maze, maze_from_mapping
from tests.conftest import MAZES, run_builtin
from tests.test_contest import SMALL

CONTEST = MAZES / "contest"


def small(extra: str = ""):
    return maze_from_mapping(tomllib.loads(SMALL.format(extra=extra, stop_heading=0)), "s.toml")


def deviation_cm(result, x0_m: float, x1_m: float) -> float:
    """The true axle's largest distance from the small floor's line (y 30 cm) between
    x0 and x1."""
    log = result.log
    sel = (log.x_m > x0_m) & (log.x_m < x1_m)
    assert sel.any()
    return float(np.abs(log.y_m[sel] - 0.30).max() * 100)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_follow_runs_the_contest_floor_start_box_to_stop_box(seed):
    result = run_builtin(load_maze(CONTEST / "contest_19mm.toml"), seed, algorithm="follow")
    assert result.status == "ok", result.reason
    assert result.stop_box["inside"] and result.stop_box["speed_mps"] < 0.02
    assert result.off_line["time_s"] == 0.0
    follow = result.firmware["follow"]
    assert follow["box_edges"] == 2 and follow["stop_box_seen"]
    assert follow["longest_gap_cm"] > 3.0  # the 4 cm gap, bridged


@pytest.mark.slow
@pytest.mark.parametrize("name", ["contest_19mm", "contest_15mm", "contest_25mm"])
def test_follow_runs_every_contest_floor_over_seeds(name):
    maze = load_maze(CONTEST / f"{name}.toml")
    for seed in range(6):
        result = run_builtin(maze, seed, algorithm="follow")
        assert result.status == "ok", (seed, result.reason)


def test_the_cli_runs_follow_and_prints_the_off_line_time(tmp_path, capsys):
    out = tmp_path / "run"
    code = main(
        ["run", str(CONTEST / "contest_15mm.toml"), "--algorithm", "follow", "--out", str(out)]
    )
    line = capsys.readouterr().out
    report = json.loads((out / "report.json").read_text())
    assert code == 0 and report["status"] == "ok"
    assert "off the line 0.00 s, 0 cm" in line
    assert report["stop_box"]["box"]["size_cm"] == [25.0, 40.0]
    assert (out / "run.png").exists()


def test_a_40_mm_gap_is_bridged_on_the_encoder_heading():
    maze = small('gaps = [["S", "T", 50, 4]]')
    result = run_builtin(maze, 0, algorithm="follow")
    assert result.status == "ok", result.reason
    assert deviation_cm(result, 0.55, 0.75) < 0.8
    # Holding the heading for less than the gap loses the line there.
    short = run_builtin(maze, 0, algorithm="follow", contest=ContestParams(gap_m=0.02))
    assert short.status == "lost" and "no tape" in short.reason


def test_a_fork_stub_is_not_taken():
    # An 8 cm stub leaving the line at 35 degrees to its right, at x = 70 cm.
    a = math.radians(35)
    stub = f"decoys = [[[70, 30], [{70 + 8 * math.cos(a):.2f}, {30 - 8 * math.sin(a):.2f}]]]"
    maze = small(stub)
    result = run_builtin(maze, 0, algorithm="follow")
    assert result.status == "ok", result.reason
    kept = deviation_cm(result, 0.65, 0.85)
    # Steering by the centroid of all the tape under the array pulls towards the stub.
    plain = run_builtin(maze, 0, algorithm="follow", contest=ContestParams(keep_to_line=False))
    assert kept < 0.8 < deviation_cm(plain, 0.65, 0.85)


@pytest.mark.parametrize("width, clear", [(1.5, 2.5), (1.9, 3.0), (2.5, 4.0)])
def test_a_fake_parallel_line_is_not_taken(width, clear):
    y = 30 + width + clear  # its centre: a line width and the clear floor away
    text = SMALL.format(extra=f"decoys = [[[50, {y}], [90, {y}]]]", stop_heading=0)
    maze = maze_from_mapping(
        tomllib.loads(text.replace("line_width = 1.9", f"line_width = {width}")), "f.toml"
    )
    result = run_builtin(maze, 0, algorithm="follow", line_width_m=width / 100)
    assert result.status == "ok", result.reason
    kept = deviation_cm(result, 0.5, 0.9)
    plain = run_builtin(
        maze, 0, algorithm="follow", line_width_m=width / 100,
        contest=ContestParams(keep_to_line=False),
    )  # fmt: skip
    assert kept < 0.8, kept
    if width == 1.5:  # there the plain centroid sees both lines at once and is pulled
        assert deviation_cm(plain, 0.5, 0.9) > 1.2


def test_the_box_outlines_do_not_steer_the_follower():
    """Crossing the start box's exit and the stop box's entry, the robot holds its line:
    within 3 mm of it, heading along it within 3 degrees, from
    the array's reaching the edge to the axle's passing it."""
    result = run_builtin(small(), 0, algorithm="follow")
    assert result.status == "ok", result.reason
    log = result.log
    for edge_x in (0.40, 1.10):
        near = (log.x_m > edge_x - 0.05) & (log.x_m < edge_x + 0.02)
        assert np.abs(log.y_m[near] - 0.30).max() < 0.003
        heading = np.degrees(np.abs(np.angle(np.exp(1j * log.heading_rad[near]))))
        assert heading.max() < 3.0, (edge_x, heading.max())
    # Counting the edges is what stops it in the stop box: told the start box's exit is
    # the stop box's entry, and not to look past a bar, it stops in between; looking
    # past it, it sees the line go on (a crossing, as far as it knows) and finishes.
    told = ContestParams(start_edges=0, check_far_side=False)
    early = run_builtin(small(), 0, algorithm="follow", contest=told)
    assert early.status == "wrong_stop" and "cm out" in early.reason
    looked = run_builtin(small(), 0, algorithm="follow", contest=ContestParams(start_edges=0))
    assert looked.status == "ok" and looked.firmware["follow"]["crossings"] == 1


def _image_track(tmp_path, bend: bool = False):
    """A straight 19 mm line on a 160 x 60 cm image, a 12 cm end zone at its end."""
    img = np.full((600, 1600), 255, np.uint8)
    cv2.rectangle(img, (50, 600 - 310), (1200, 600 - 291), 0, -1)
    cv2.rectangle(img, (1200, 600 - 360), (1320, 600 - 240), 0, -1)
    cv2.imwrite(str(tmp_path / "line.png"), img)
    path = tmp_path / "line.toml"
    path.write_text(
        textwrap.dedent(
            """
            name = "line"
            image = "line.png"
            mm_per_px = 1.0
            start = [15, 30, 0]
            finish = [126, 30]
            """
        )
    )
    return path


def test_an_image_track_run_is_ok_only_on_the_line(tmp_path):
    path = _image_track(tmp_path)
    result = run_builtin(load_maze(path), 0, algorithm="follow")
    assert result.status == "ok", result.reason  # stopped in the end zone, on the line
    assert result.off_line["time_s"] == 0.0 and result.off_line["limit_s"] == 1.0
    straight = tmp_path / "straight.py"
    straight.write_text(
        "from linefollow_sim.controller import Command\n"
        "class Straight:\n"
        "    def __init__(self, geometry):\n"
        "        self.done = False\n"
        "    def step(self, frame):\n"
        "        return Command(0.4, 0.4)\n"
    )
    out = tmp_path / "off"
    code = main(
        ["run", str(path), "--firmware", f"{straight}:Straight", "--in-process", "--out",
         str(out), "--no-png"]
    )  # fmt: skip
    report = json.loads((out / "report.json").read_text())
    assert code == 1 and report["status"] in ("off_line", "lost")
    assert report["off_line"]["time_s"] > 0.0


def test_follow_on_an_image_track_with_its_boxes_found_in_the_picture(tmp_path):
    from tests.test_contest import _floor_image

    path, _, _ = _floor_image(tmp_path, small('gaps = [["S", "T", 50, 4]]'))
    result = run_builtin(load_maze(path), 0, algorithm="follow")
    assert result.status == "ok", result.reason
    assert result.stop_box["inside"] and result.off_line["limit_s"] == 1.0


def test_a_fork_stub_taken_is_backed_out_of():
    """A 30 degree stub to the left: on seed 0 the robot takes it (deterministically);
    the tape ends, it backs out to before the fork, turns to the other tape and goes on."""
    a = math.radians(30)
    stub = f"decoys = [[[70, 30], [{70 + 8 * math.cos(a):.2f}, {30 + 8 * math.sin(a):.2f}]]]"
    result = run_builtin(small(stub), 0, algorithm="follow")
    assert result.status == "ok", result.reason
    assert result.firmware["follow"]["stubs_backed_out"] == 1
    # Without backing out (no stub length), the same run ends lost at the stub's end.
    stuck = run_builtin(small(stub), 0, algorithm="follow", contest=ContestParams(stub_m=0.0))
    assert stuck.status == "lost"


# Seeds 0-11 on the default robot (every drivetrain imperfection on): the bang-bang
# follower takes the stub on 4, 5 and 7-11; it backs out and finishes on all but 5 (lost
# after backing out: not yet analysed). On the ideal drivetrain it took it on 3 and 4.
@pytest.mark.parametrize("follower, seed", [("bangbang", 4), ("bangbang", 7)])
def test_a_stub_taken_on_the_contest_floor_is_backed_out_of_onto_the_line(follower, seed):
    """The bang-bang follower takes the 15 mm floor's fork stub on these seeds. Backing
    straight out along the stub took it past the fork, 3-8 cm beside the line, where it
    found no tape (lost); backed out by the odometry to the line before the fork, along
    the line's heading there, it takes the line and finishes."""
    maze = load_maze(CONTEST / "contest_15mm.toml")
    result = run_builtin(maze, seed, algorithm="follow", follower=follower)
    assert result.status == "ok", result.reason
    assert result.firmware["follow"]["stubs_backed_out"] == 1
    # Backed out onto the line (x = 115 cm on this straight north), not beside it: where
    # the back-out reversed deepest (the lowest y after the stub was taken), the axle is
    # within 2 cm of it.
    log = result.log
    taken = result.off_line["longest_from_s"]
    sel = (log.t_s > taken) & (log.t_s < taken + 3.0)
    deepest = np.argmin(np.where(sel, log.y_m, np.inf))
    assert 0.60 < log.y_m[deepest] < 0.72
    assert abs(log.x_m[deepest] - 1.15) < 0.02, log.x_m[deepest]
