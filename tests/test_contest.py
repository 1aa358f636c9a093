"""Contest floors: start and stop boxes, gaps and decoy tape in track files (checked at
load, errors naming the file and the key), drawn on the raster; the stop box graded by
the true chassis outline; off-line time and distance in every run."""

from __future__ import annotations

import json
import math
import textwrap
import tomllib

import numpy as np
import pytest

from linefollow_sim.cli import main
from linefollow_sim.errors import MazeFormatError
from linefollow_sim.sim.offline import OffLineMeter, chassis_outline, judged, near_line_grid
from linefollow_sim.track import load_maze, maze_from_mapping
from linefollow_sim.track.boxes import Box, footprint, stop_box_verdict
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES, report_builtin

SMALL = """
version = 2
name = "small"
line_width = 1.9
start = "S"
goal = "T"
edges = [["S", "T"]]
{extra}
[[boxes]]
role = "start"
centre = [20, 30]
size = [25, 40]
heading = 0
[[boxes]]
role = "stop"
centre = [130, 30]
size = [25, 40]
heading = {stop_heading}
[points]
S = [10, 30]
T = [140, 30]
"""


def small(extra: str = "", stop_heading: float = 0, source: str = "small.toml"):
    text = SMALL.format(extra=extra, stop_heading=stop_heading)
    return maze_from_mapping(tomllib.loads(text), source)


def test_boxes_load_in_metres_and_radians():
    maze = small(stop_heading=180)
    start, stop = maze.box("start"), maze.stop_box
    assert (start.x_m, start.y_m, start.width_m, start.length_m) == pytest.approx(
        (0.20, 0.30, 0.25, 0.40)
    )
    assert stop.heading_rad == pytest.approx(math.pi)
    assert maze.in_end_zone(1.30, 0.30) and not maze.in_end_zone(1.05, 0.30)
    assert maze.end_zone_distance_m(1.60, 0.30) == pytest.approx(0.10)


BAD_BOXES = [
    ("size = [-25, 40]", "boxes[0].size[0]"),
    ("size = [25, nan]", "boxes[0].size[1]"),
    ("size = [25, 4000]", "boxes[0].size[1]"),
    ("size = [25]", "boxes[0].size"),
    ("centre = [inf, 30]", "boxes[0].centre[0]"),
    ("heading = 400", "boxes[0].heading"),
    ('role = "finish"', "boxes[0].role"),
    ("colour = 3", "boxes[0]': unknown key"),
    ("centre = [20, 300]", "off the floor"),
]


@pytest.mark.parametrize("line, key", BAD_BOXES)
def test_a_bad_box_is_an_input_error_naming_the_key(line, key):
    text = SMALL.format(extra="", stop_heading=0)
    name = line.split(" = ")[0]
    # Replace the start box's own line (or add one), leaving the rest of the file as is.
    head, rest = text.split("[[boxes]]\n", 1)
    first, second = rest.split("[[boxes]]", 1)
    lines = [s for s in first.splitlines() if not s.startswith(name + " ")] + [line]
    bad = head + "[[boxes]]\n" + "\n".join(lines) + "\n[[boxes]]" + second
    with pytest.raises(MazeFormatError) as err:
        maze_from_mapping(tomllib.loads(bad), "bad.toml")
    assert "bad.toml" in str(err.value) and key in str(err.value)


def test_box_counts_are_bounded():
    three = SMALL.format(extra="", stop_heading=0) + ""
    one_more = '\n[[boxes]]\nrole = "stop"\ncentre = [130, 30]\nsize = [25, 40]\n'
    head, points = three.split("[points]")
    with pytest.raises(MazeFormatError, match="at most 2"):
        maze_from_mapping(tomllib.loads(head + one_more + "[points]" + points), "x.toml")
    twice = head.replace('role = "stop"', 'role = "start"') + "[points]" + points
    with pytest.raises(MazeFormatError, match="a second start box"):
        maze_from_mapping(tomllib.loads(twice), "x.toml")


@pytest.mark.parametrize(
    "extra, key",
    [
        ('gaps = [["S", "X", 10, 4]]', "no edge S-X"),
        ('gaps = [["S", "T", 10, 25]]', "gaps[0][3]"),
        ('gaps = [["S", "T", 128, 4]]', "does not lie on edge"),
        ("decoys = [[[50, 34], [50, 500]]]", "decoys[0][1]"),
        ("decoys = [[[50, 34]]]", "decoys[0]"),
    ],
)
def test_bad_gaps_and_decoys_are_input_errors(extra, key):
    with pytest.raises(MazeFormatError) as err:
        small(extra, source="bad.toml")
    assert "bad.toml" in str(err.value) and key in str(err.value)


def test_the_cli_exits_2_naming_the_file_and_the_key(tmp_path, capsys):
    path = tmp_path / "offfloor.toml"
    path.write_text(SMALL.format(extra="", stop_heading=0).replace("[130, 30]", "[130, 90]"))
    for argv in (
        ["show", str(path), "-o", str(tmp_path / "x.png")],
        ["check", str(path)],
        ["run", str(path), "--algorithm", "follow", "--out", str(tmp_path / "r")],
    ):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert str(path) in err and "boxes[1]" in err and "off the floor" in err
        assert "Traceback" not in err
    assert not (tmp_path / "x.png").exists()


def test_boxes_are_tape_outlines_gaps_cut_and_decoys_drawn():
    maze = small('gaps = [["S", "T", 50, 4]]\ndecoys = [[[50, 34.4], [90, 34.4]]]')
    floor = rasterise(maze)

    def cov(x_cm, y_cm):
        col, row = floor.world_to_pixel(x_cm / 100, y_cm / 100)
        return int(floor.coverage[int(row), int(col)])

    assert cov(40, 20) == 255 and cov(0, 40) == 255  # the start box's front and rear edges
    assert cov(20, 42.5) == 255 and cov(130, 17.5) == 255  # the sides
    assert cov(20, 36) == 0 and cov(130, 36) == 0  # outlines: the inside is floor
    assert cov(62, 30) == 0 and cov(57.5, 30) == 255 and cov(64.5, 30) == 255  # the gap
    assert cov(70, 34.4) == 255  # the decoy
    # No end-zone square at the goal: the stop box takes its place.
    assert cov(140, 25) == 0


def test_a_rotated_box_is_drawn_along_its_heading():
    text = SMALL.format(extra="", stop_heading=30)
    head, stop = text.rsplit("size = [25, 40]", 1)
    maze = maze_from_mapping(tomllib.loads(head + "size = [12, 16]" + stop), "rot.toml")
    floor = rasterise(maze)
    box = maze.stop_box
    for along, across in ((0.0, box.width_m / 2), (box.length_m / 2, 0.0)):
        x, y = box.world(along, across)
        col, row = floor.world_to_pixel(x, y)
        assert floor.coverage[int(row), int(col)] > 200


# -- grading by the true chassis outline ---------------------------------------------------


def test_the_chassis_inside_the_stop_box_and_stopped_is_ok():
    box = Box("stop", 1.0, 0.5, 0.25, 0.40, 0.0)
    outline = footprint((1.0, 0.5, 0.0), 0.045, 0.035, 0.046)
    ok, reason, detail = stop_box_verdict(box, outline, 0.0)
    assert ok and reason == "" and detail["inside"] and detail["outside_cm"] == 0.0


def test_a_chassis_straddling_the_box_edge_is_wrong_stop_saying_how_far_out():
    box = Box("stop", 1.0, 0.5, 0.25, 0.40, 0.0)
    # The axle 19 cm past the centre: the front 4.5 cm reaches 3.5 cm past the far edge.
    outline = footprint((1.19, 0.5, 0.0), 0.045, 0.035, 0.046)
    ok, reason, detail = stop_box_verdict(box, outline, 0.0)
    assert not ok and detail["outside_cm"] == pytest.approx(3.5)
    assert "3.5 cm out" in reason
    # Turned across the box: the sides stick out though the axle is at its centre.
    across = footprint((1.0, 0.5, math.pi / 2), 0.045, 0.035, 0.21)
    assert not stop_box_verdict(box, across, 0.0)[0]
    # Inside, but still moving.
    inside = footprint((1.0, 0.5, 0.0), 0.045, 0.035, 0.046)
    ok, reason, _ = stop_box_verdict(box, inside, 0.3)
    assert not ok and "still moving" in reason


def test_the_chassis_outline_comes_from_the_robot_file():
    from linefollow_sim.robot.params import RobotParams
    from linefollow_sim.robot.world import World

    maze = small()
    world = World(RobotParams(), rasterise(maze), maze.start_pose(), np.random.default_rng(0))
    front, rear, half = chassis_outline(world)
    assert front == pytest.approx(0.04, abs=0.005)  # the array, 4 cm ahead
    assert rear == pytest.approx(0.035)  # the rear caster
    assert half == pytest.approx(0.085 / 2 + 0.0035, abs=0.003)  # wheels and tyres


# -- off-line time ----------------------------------------------------------------------


def test_the_line_grid_follows_the_graph_not_the_decoys():
    maze = small("decoys = [[[50, 45], [90, 45]]]")
    floor = rasterise(maze)
    meter = OffLineMeter(maze, floor, 0.002, 0.046, 1.0)
    assert meter.on_line(0.7, 0.30) and meter.on_line(0.7, 0.34)  # within 4.6 cm
    assert not meter.on_line(0.7, 0.45)  # on the decoy, 15 cm off the line
    assert not meter.on_line(-5.0, 0.30)  # off the floor
    grid = near_line_grid(maze, floor, 0.0)
    assert grid.sum() > 0


def test_off_line_spells_are_timed_and_fail_past_the_limit():
    maze = small()
    meter = OffLineMeter(maze, rasterise(maze), 0.1, 0.046, 1.0)
    assert not meter.tick(0.0, 0.5, 0.30)
    assert not any(meter.tick(0.1 * k, 0.5 + 0.01 * k, 0.5) for k in range(1, 11))
    assert meter.tick(1.1, 0.61, 0.5)  # the 11th tick off the line: over 1 s
    report = meter.report()
    assert report["spells"] == 1 and report["time_s"] == pytest.approx(1.1)
    # The move that left the line counts (0.5, 0.30) -> (0.51, 0.5), then 10 x 1 cm.
    assert report["distance_cm"] == pytest.approx(100 * (math.hypot(0.01, 0.2) + 0.1), abs=0.01)
    assert report["longest_from_s"] == pytest.approx(0.1)
    assert "from 0.10 s in" in meter.reason()


def test_which_tracks_judge_off_line_spells():
    assert judged(small())  # a contest floor
    assert not judged(load_maze(MAZES / "paper_fig2.toml"))  # a maze: measured only
    assert not judged(load_maze(MAZES / "circuit.toml"))  # a race: its judge's rules


def test_a_maze_run_reports_its_off_line_time():
    report = report_builtin(load_maze(MAZES / "corners.toml"), 0)
    assert report["status"] == "ok"
    off = report["off_line"]
    assert off["time_s"] == 0.0 and off["distance_cm"] == 0.0 and off["limit_s"] is None
    assert off["reach_cm"] == pytest.approx(4.6, abs=0.3)


STRAIGHT = '''
from linefollow_sim.controller import Command

class Straight:
    """Drives straight on, whatever the line does."""

    def __init__(self, geometry):
        self.done = False

    def step(self, frame):
        return Command(0.4, 0.4)
'''


def _straight(tmp_path) -> str:
    path = tmp_path / "straight.py"
    path.write_text(textwrap.dedent(STRAIGHT))
    return f"{path}:Straight"


def test_a_run_that_leaves_the_line_fails_off_line_with_when_and_how_long(tmp_path, capsys):
    out = tmp_path / "run"
    code = main(
        [
            "run",
            str(MAZES / "contest" / "contest_19mm.toml"),
            "--firmware",
            _straight(tmp_path),
            "--in-process",
            "--out",
            str(out),
            "--no-png",
        ]
    )
    report = json.loads((out / "report.json").read_text())
    assert code == 1 and report["status"] == "off_line"
    assert "off the line for more than 1 s (from" in report["reason"]
    off = report["off_line"]
    assert off["longest_s"] > 1.0 and off["distance_cm"] > 10
    # The robot left the line where it curves north at A (x 90 cm), driving on east.
    assert 0.9 < report["end"]["x_cm"] / 100 < 1.6
    line = capsys.readouterr().out
    assert "off_line" in line and "off the line 1.0" in line


def test_off_the_line_in_a_maze_is_measured_not_judged(tmp_path):
    from linefollow_sim.evaluation.report import build_report
    from linefollow_sim.sim.loop import simulate
    from linefollow_sim.spec import FirmwareSpec, RunSpec, SimParams

    maze = load_maze(MAZES / "corners.toml")
    spec = RunSpec(
        maze,
        firmware=FirmwareSpec(_straight(tmp_path), isolation="in-process"),
        sim=SimParams(max_time_s=20.0),
    )
    report = build_report(simulate(spec))
    assert report["status"] != "off_line"
    assert report["off_line"]["time_s"] > 0.5 and report["off_line"]["limit_s"] is None


def _floor_image(tmp_path, maze, boxes: str = 'boxes = "find"'):
    """The maze's floor written as an image track (1 mm per pixel), the same start."""
    from linefollow_sim.render.png import write_floor_png

    floor = rasterise(maze)
    write_floor_png(tmp_path / "floor.png", floor)
    x0, y0, _, _ = floor.extent_m
    sx, sy, _ = maze.start_pose()
    gx, gy = maze.points[maze.goal]
    path = tmp_path / "image.toml"
    path.write_text(
        f'name = "image"\nimage = "floor.png"\nmm_per_px = 1.0\n'
        f"start = [{(sx - x0) * 100:.2f}, {(sy - y0) * 100:.2f}, 0]\n"
        f"finish = [{(gx - x0) * 100:.2f}, {(gy - y0) * 100:.2f}]\n{boxes}\n"
    )
    return path, x0, y0


def test_an_image_track_s_boxes_are_found_in_its_picture(tmp_path):
    maze = small('gaps = [["S", "T", 50, 4]]')
    path, x0, y0 = _floor_image(tmp_path, maze)
    found = load_maze(path)
    for role in ("start", "stop"):
        a, b = maze.box(role), found.box(role)
        assert b.x_m + x0 == pytest.approx(a.x_m, abs=0.002)
        assert b.y_m + y0 == pytest.approx(a.y_m, abs=0.002)
        assert (b.width_m, b.length_m) == pytest.approx((a.width_m, a.length_m), abs=0.002)
        assert math.cos(b.heading_rad - a.heading_rad) == pytest.approx(1.0, abs=1e-4)


def test_no_boxes_in_the_picture_is_an_input_error(tmp_path, capsys):
    maze = load_maze(MAZES / "corners.toml")
    path, _, _ = _floor_image(tmp_path, maze)
    assert main(["check", str(path)]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and "'boxes' = \"find\": found 0 box(es)" in err


def test_check_lists_the_boxes(capsys):
    assert main(["check", str(MAZES / "contest" / "contest_19mm.toml")]) == 0
    out = capsys.readouterr().out
    assert "start box 25 x 40 cm at (20, 30) cm" in out
    assert "stop box 25 x 40 cm at (440, 50) cm" in out
