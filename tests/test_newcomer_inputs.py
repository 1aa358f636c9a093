"""A newcomer's own tracks: a typo in a key, an image track whose end zone is not in the
picture or covers the start, a points file whose header names its units, a closed line
listed from a corner. Each is a clear message (exit 2 naming the file, or a note from
`check`), never a silent wrong track."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from linefollow_sim.cli import main
from linefollow_sim.errors import MazeFormatError
from linefollow_sim.track import load_maze

MAZE = """name = "mine"
start = "S"
goal = "F"
edges = [["S", "A"], ["A", "B"], ["A", "C"], ["C", "F"]]

[points]
S = [0, 0]
A = [0, 40]
B = [-30, 40]
C = [40, 40]
F = [40, 80]
"""


def _write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ('goal = "F"', 'gaol = "F"', "unknown key(s): gaol (did you mean 'goal'?)"),
        ("[points]", "[pointz]", "unknown key(s): pointz (did you mean 'points'?)"),
        ('name = "mine"', 'name = "mine"\nline_widht = 1.9', "(did you mean 'line_width'?)"),
        ('name = "mine"', 'name = "mine"\nmm_per_px = 2', 'image = "FILE.png"'),
    ],
)
def test_a_misspelt_maze_key_names_the_key_it_resembles(
    tmp_path: Path, capsys: pytest.CaptureFixture, old: str, new: str, message: str
) -> None:
    path = _write(tmp_path, "mine.toml", MAZE.replace(old, new))
    with pytest.raises(MazeFormatError) as info:
        load_maze(path)
    assert message in str(info.value)
    assert main(["check", str(path)]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and message in err and "Traceback" not in err


def test_an_unrelated_unknown_key_gets_no_guess(tmp_path: Path) -> None:
    path = _write(tmp_path, "mine.toml", MAZE.replace('name = "mine"', 'name = "m"\ncolour = 3'))
    with pytest.raises(MazeFormatError, match=r"unknown key\(s\): colour$"):
        load_maze(path)


def _line_image(tmp_path: Path, end_zone: bool) -> Path:
    """A 60 x 80 cm board at 2 mm a pixel: a 19 mm line up the middle from y = 10 to 60 cm,
    with (or without) a 12 cm dark square round (30, 60) cm."""
    img = np.full((400, 300), 235, np.uint8)  # rows from the top: y = 80 cm at row 0
    img[100:350, 145:155] = 20  # x 29-31 cm, y 10-60 cm
    if end_zone:
        img[70:131, 120:181] = 20  # x 24-36 cm, y 54-66 cm: a square round (30, 60)
    png = tmp_path / "line.png"
    cv2.imwrite(str(png), img)
    return png


def _image_track(tmp_path: Path, finish: str, extra: str = "") -> Path:
    return _write(
        tmp_path,
        "track.toml",
        f'name = "drawn"\nimage = "line.png"\nmm_per_px = 2\nthreshold = 128\n'
        f"start = [30, 15, 90]\nfinish = {finish}\n{extra}",
    )


def test_an_image_track_key_typo_names_the_key_it_resembles(tmp_path: Path) -> None:
    _line_image(tmp_path, end_zone=True)
    path = _image_track(tmp_path, "[30, 60]", "end_zone_sise = 12\n")
    with pytest.raises(MazeFormatError, match=r"end_zone_sise \(did you mean 'end_zone_size'\?\)"):
        load_maze(path)


def test_check_notes_an_end_zone_the_picture_does_not_hold(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    _line_image(tmp_path, end_zone=False)
    path = _image_track(tmp_path, "[30, 60]")
    assert main(["check", str(path)]) == 0  # a note: a firmware of one's own may stop there
    out = capsys.readouterr().out
    assert "end zone:" in out and "draw the square into the image" in out
    assert main(["check", "--json", str(path)]) == 0
    note = json.loads(capsys.readouterr().out)["end_zone_check"]
    assert note["ok"] is False and note["tape_share"] < 0.5


def test_check_is_quiet_about_an_end_zone_drawn_in_the_picture(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    _line_image(tmp_path, end_zone=True)
    path = _image_track(tmp_path, "[30, 60]")
    assert main(["check", str(path)]) == 0
    assert "end zone:" not in capsys.readouterr().out
    assert main(["check", "--json", str(path)]) == 0
    assert json.loads(capsys.readouterr().out)["end_zone_check"]["ok"] is True


def test_an_end_zone_over_the_start_is_refused_naming_finish(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    _line_image(tmp_path, end_zone=False)
    path = _image_track(tmp_path, "[30, 19]")  # 4 cm from the start: its 12 cm zone holds it
    with pytest.raises(MazeFormatError, match=r"'finish' \(30, 19\) cm: its 12 cm end zone covers"):
        load_maze(path)
    assert main(["check", str(path)]) == 2
    assert "covers the start" in capsys.readouterr().err
    # a smaller zone, or a race's finish line, may lie there
    load_maze(_image_track(tmp_path, "[30, 19]", "end_zone_size = 6\n"))
    load_maze(_image_track(tmp_path, "[30, 19]", "end_zone_size = 12\nlaps = 2\n"))


def _import(tmp_path: Path, source: Path, *extra: str) -> tuple[int, Path]:
    out = tmp_path / "imported" / "t.toml"
    return main(["import", str(source), "--out", str(out), *extra]), out


def test_a_points_header_in_cm_is_read_in_cm(tmp_path: Path) -> None:
    src = _write(tmp_path, "course.csv", "x_cm, y_cm\n0, 0\n0, 50\n40, 50\n")
    code, out = _import(tmp_path, src)
    assert code == 0
    maze = load_maze(out)  # 90 cm of line, not 9
    assert maze.image is not None and maze.image.height_m > 0.5


@pytest.mark.parametrize(
    ("header", "flags", "message"),
    [
        ("x_cm,y_cm", ("--units", "mm"), "says cm, --units says mm"),
        ("x_mm y_mm", ("--units", "cm"), "says mm, --units says cm"),
        ("x (m), y (m)", (), "gives metres"),
    ],
)
def test_a_points_header_that_contradicts_the_units_is_an_error(
    tmp_path: Path, capsys: pytest.CaptureFixture, header: str, flags: tuple, message: str
) -> None:
    src = _write(tmp_path, "course.csv", f"{header}\n0, 0\n0, 500\n400, 500\n")
    code, out = _import(tmp_path, src, *flags)
    assert code == 2 and not out.exists()
    err = capsys.readouterr().err
    assert "course.csv" in err and message in err


def test_a_line_shorter_than_its_end_zone_is_refused_before_anything_is_written(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    src = _write(tmp_path, "short.csv", "0,0\n0,50\n")  # 5 cm, a 12 cm end zone at its end
    code, out = _import(tmp_path, src)
    assert code == 2 and not out.parent.exists()
    err = capsys.readouterr().err
    assert "short.csv" in err and "inside the 12 cm end zone" in err and "--end-zone-cm" in err


def test_a_closed_line_listed_from_a_corner_says_how_to_list_it(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    src = _write(tmp_path, "triangle.csv", "0,0\n0,500\n500,500\n0,0\n")  # starts at 45 deg
    code, out = _import(tmp_path, src)
    assert code == 2
    captured = capsys.readouterr()
    assert "linefollow-sim: error:" in captured.err and str(out) in captured.err
    assert "not along the line" in captured.err and "middle of a straight" in captured.err
    src = _write(tmp_path, "triangle2.csv", "0,250\n0,500\n500,500\n0,0\n0,250\n")
    assert _import(tmp_path, src)[0] == 0  # the same triangle from mid-side


def test_a_usage_error_is_its_line_not_the_whole_usage_block(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    maze = _write(tmp_path, "mine.toml", MAZE)
    with pytest.raises(SystemExit) as info:
        main(["run", str(maze), "--seed", "-1", "--out", str(tmp_path / "o")])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("linefollow-sim run: error: argument --seed: a seed is a whole number")
    assert "usage:" not in err and "linefollow-sim run --help" in err
    with pytest.raises(SystemExit):
        main(["nonsense"])  # the top level still lists the commands
    assert "usage: linefollow-sim" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("start = [30, 15]", "'start' must be a list of 3 numbers [x_cm, y_cm, heading_deg]"),
        ("end_zone_size = true", "'end_zone_size' must be a finite number, got true"),
        ("laps = -1", "'laps' must be from 0 to 1000, got -1\n"),
    ],
)
def test_image_track_errors_say_what_the_file_says_and_what_it_needs(
    tmp_path: Path, line: str, message: str
) -> None:
    _line_image(tmp_path, end_zone=True)
    body = _image_track(tmp_path, "[30, 60]").read_text()
    key = line.split(" ", 1)[0]
    body = "".join(ln + "\n" for ln in body.splitlines() if not ln.startswith(key + " "))
    path = _write(tmp_path, "track.toml", body + line + "\n")
    with pytest.raises(MazeFormatError) as info:
        load_maze(path)
    assert message in str(info.value) + "\n"
