"""A reviewer's contest floors: malformed or contradictory boxes and gaps refused at load
(an input error naming the file and the key, never a traceback), and a stop box too small
for the robot refused before the run."""

from __future__ import annotations

import tomllib

import pytest

from linefollow_sim.cli import main
from linefollow_sim.errors import MazeFormatError
from linefollow_sim.track import maze_from_mapping
from tests.conftest import MAZES
from tests.test_contest import SMALL

START = 'role = "start"\ncentre = [20, 30]'
STOP = 'role = "stop"\ncentre = [130, 30]'


def text(start: str = START, stop: str = STOP, extra: str = "") -> str:
    out = SMALL.format(extra=extra, stop_heading=0)
    return out.replace(START, start).replace(STOP, stop)


def load(t: str):
    return maze_from_mapping(tomllib.loads(t), "bad.toml")


def contest() -> dict:
    return tomllib.loads((MAZES / "contest" / "contest_19mm.toml").read_text())


@pytest.mark.parametrize(
    "boxes, key",
    [
        (3, "'boxes' must be an array"),
        ("find", "'boxes' must be an array"),
        ([1, 2], "'boxes[0]' must be a table"),
        (
            [{"role": ["start"], "centre": [20, 30], "size": [25, 40]}],
            "'boxes[0].role' must be start or stop",
        ),
        ("stops", "a second stop box"),
    ],
)
def test_boxes_are_checked_before_the_line_s_shape(boxes, key):
    # The contest floor's line runs straight through points, which only a floor with a
    # start box may: a bad box must be named, not the line's shape (nor a traceback).
    data = contest()
    data["boxes"] = [data["boxes"][1], data["boxes"][1]] if boxes == "stops" else boxes
    with pytest.raises(MazeFormatError) as err:
        maze_from_mapping(data, "bad.toml")
    assert "bad.toml" in str(err.value) and key in str(err.value)


def test_a_start_box_must_hold_the_start():
    with pytest.raises(MazeFormatError) as err:
        load(text(start='role = "start"\ncentre = [70, 30]'))
    assert "'boxes[0]'" in str(err.value) and "start" in str(err.value)


@pytest.mark.parametrize("centre", ["[20, 30]", "[40, 30]", "[60, 30]"])  # [60, 30]: an edge shared
def test_boxes_must_not_overlap(centre):
    with pytest.raises(MazeFormatError) as err:
        load(text(stop=f'role = "stop"\ncentre = {centre}'))
    assert "'boxes[1]'" in str(err.value) and "overlap" in str(err.value)


def test_the_stop_box_must_hold_some_of_the_line():
    data = contest()
    data["boxes"][1]["centre"] = [440, 140]  # on the floor, 90 cm from the line's end
    with pytest.raises(MazeFormatError) as err:
        maze_from_mapping(data, "bad.toml")
    assert "'boxes[1]'" in str(err.value) and "line" in str(err.value)


@pytest.mark.parametrize(
    "gaps",
    [
        '[["S", "T", 40, 4], ["S", "T", 42, 4]]',  # overlapping
        '[["S", "T", 40, 4], ["S", "T", 40, 4]]',  # the same gap twice
        '[["S", "T", 40, 20], ["S", "T", 60, 20]]',  # end to end: 40 cm without tape
        '[["S", "T", 40, 4], ["T", "S", 86, 4]]',  # the other way round: 86-90 from T
    ],
)
def test_gaps_on_an_edge_must_not_overlap_or_touch(gaps):
    with pytest.raises(MazeFormatError) as err:
        load(text(extra=f"gaps = {gaps}"))
    assert "'gaps[1]'" in str(err.value) and "gaps[0]" in str(err.value)


def test_gaps_apart_on_an_edge_load():
    maze = load(text(extra='gaps = [["S", "T", 40, 4], ["T", "S", 40, 4]]'))
    assert len(maze.gaps) == 2


def test_a_stop_box_smaller_than_the_robot_exits_2_before_the_run(tmp_path, capsys):
    path = tmp_path / "tiny.toml"
    path.write_text(
        text(stop='role = "stop"\ncentre = [135, 30]').replace(
            "size = [25, 40]\nheading = 0\n[points]", "size = [6, 8]\nheading = 0\n[points]"
        )
    )
    out = tmp_path / "r"
    assert main(["run", str(path), "--algorithm", "follow", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and "stop box" in err and "chassis" in err
    assert "Traceback" not in err


def test_the_follow_mode_is_done_only_once_the_wheels_stand_still():
    # Seed 21, the bang-bang follower: the firmware was done while its speed window still
    # read under 0.02 m/s and the true robot moved at 0.021: wrong_stop in the stop box.
    from linefollow_sim.track import load_maze
    from tests.conftest import run_builtin

    maze = load_maze(MAZES / "contest" / "contest_25mm.toml")
    result = run_builtin(maze, 21, algorithm="follow", follower="bangbang")
    assert result.status == "ok", result.reason
    assert result.stop_box["speed_mps"] < 0.01


def test_a_stub_at_the_3pi_s_outer_sensor_is_no_box_edge():
    # The 3pi+ 2040's five sensors: a 19 mm line darkens the middle three, and the fork
    # stub the outer right one: "all but one end sensor", read as the stop box's entry
    # (the robot stopped 3 m short). A box edge darkens all five at some point.
    from linefollow_sim.robot.params import load_robot_params
    from linefollow_sim.track import load_maze
    from tests.conftest import run_builtin

    robot = load_robot_params(MAZES.parent / "robots" / "pololu-3pi-2040.toml")
    maze = load_maze(MAZES / "contest" / "contest_19mm.toml")
    result = run_builtin(maze, 0, robot, algorithm="follow")
    assert result.status == "ok", result.reason
    assert result.firmware["follow"]["box_edges"] == 2


def test_check_does_not_offer_the_maze_algorithms_on_a_contest_floor(capsys):
    assert main(["check", str(MAZES / "contest" / "contest_19mm.toml")]) == 0
    out = capsys.readouterr().out
    assert "all apply" not in out and "end zone" not in out
    assert "goal T (the stop box)" in out and "for --algorithm follow (run's default here)" in out


@pytest.mark.parametrize("algorithm", ["mapping", "preference", "left-hand"])
def test_the_maze_algorithms_are_refused_on_a_contest_floor(algorithm, tmp_path, capsys):
    # A maze algorithm turned onto the start box's edge and failed off_line 3.5 s in, with
    # no word of why. (Naming none, the floor's own is taken: tests/test_floor_algorithm.py.)
    argv = ["run", str(MAZES / "contest" / "contest_19mm.toml"), "--out", str(tmp_path / "r")]
    assert main(argv + ["--algorithm", algorithm]) == 2
    err = capsys.readouterr().err
    assert "contest_19mm.toml" in err and "use --algorithm follow" in err
    assert not (tmp_path / "r" / "report.json").exists()


def test_the_stop_box_line_test_is_exact_and_one_step_a_segment():
    from linefollow_sim.track.boxes import Box
    from linefollow_sim.track.formats.extras import holds_line

    box = Box("stop", 0.0, 0.0, 0.25, 0.40, 0.5)
    across = [[(-500.0, -0.1), (500.0, 0.1)]]  # 1 km, both ends far outside
    beside = [[(-500.0, 0.5), (500.0, 0.5)]]
    corner = box.corners()[2]
    grazing = [[(corner[0] - 1.0, corner[1] + 1e-9), (corner[0] + 1.0, corner[1] + 1e-9)]]
    assert holds_line(box, across) and not holds_line(box, beside)
    assert not holds_line(box, grazing)


def test_the_follow_mode_on_a_floor_without_a_stop_box_is_refused(tmp_path, capsys):
    argv = ["run", str(MAZES / "corners.toml"), "--algorithm", "follow", "--out", str(tmp_path)]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "corners.toml" in err and "stop box" in err and "Traceback" not in err
