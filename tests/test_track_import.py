"""Import a centre line (points, SVG, DXF) as an image track; export a maze's path as points;
check's start-pose check; bad sources as clear errors (exit 2, naming the file)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from linefollow_sim.cli import main
from linefollow_sim.track import load_maze
from linefollow_sim.track.centreline import TrackSourceError, read_centre_line
from linefollow_sim.track.export import centre_line, path_centre_line
from linefollow_sim.track.model import Maze
from linefollow_sim.track.raster import Floor, rasterise

MAZES = Path(__file__).resolve().parent.parent / "mazes"


def _in_source_frame(floor: Floor, shift: tuple[float, float]) -> tuple[int, int]:
    """(col, row) in whole pixels of the floor's top-left corner, in the source's frame."""
    res = floor.resolution_m
    return round((floor.x0_m - shift[0]) / res), round((shift[1] - floor.y1_m) / res)


def _union(a: Floor, sa: tuple[float, float], b: Floor, sb: tuple[float, float]):
    """Both coverages pasted on one canvas in the source's frame."""
    (ca, ra), (cb, rb) = _in_source_frame(a, sa), _in_source_frame(b, sb)
    c0, r0 = min(ca, cb), min(ra, rb)
    rows = max(ra + a.shape[0], rb + b.shape[0]) - r0
    cols = max(ca + a.shape[1], cb + b.shape[1]) - c0
    out = []
    for f, c, r in ((a, ca, ra), (b, cb, rb)):
        canvas = np.zeros((rows, cols), np.int16)
        canvas[r - r0 : r - r0 + f.shape[0], c - c0 : c - c0 + f.shape[1]] = f.coverage
        out.append(canvas)
    return out


def _path_maze(maze: Maze) -> Maze:
    """The maze's start-to-goal path alone (its tape and end zone)."""
    import networkx as nx

    names = nx.shortest_path(maze.graph(), maze.start, maze.goal, weight="length_m")
    return Maze(
        name="path",
        points={p: maze.points[p] for p in names},
        edges=tuple(zip(names, names[1:])),
        start=maze.start,
        goal=maze.goal,
        line_width_m=maze.line_width_m,
        end_zone_size_m=maze.end_zone_size_m,
    )


def _round_trip(
    tmp_path: Path, maze_file: str, whole: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """The imported floor and the maze's (its path's, or ``whole``) in one frame."""
    csv = tmp_path / "line.csv"
    assert main(["export", str(MAZES / maze_file), "--points", str(csv)]) == 0
    out = tmp_path / "imported.toml"
    assert main(["import", str(csv), "--out", str(out), "--width-mm", "19"]) == 0
    imported = load_maze(out)
    maze = load_maze(MAZES / maze_file)
    # The imported track's start is the source's first point, moved onto the image.
    sx, sy = imported.points[imported.start]
    ox, oy = maze.points[maze.start]
    shift = (sx - ox, sy - oy)
    original = rasterise(maze if whole else _path_maze(maze))
    a, b = _union(rasterise(imported), shift, original, (0.0, 0.0))
    return a, b


@pytest.mark.parametrize("maze_file", ["corners.toml", "paper_fig2.toml", "tree_deep.toml"])
def test_a_maze_exported_as_points_and_imported_again_gives_the_same_floor(
    tmp_path: Path, maze_file: str
) -> None:
    imported, original = _round_trip(tmp_path, maze_file)
    assert original.max() == 255
    assert np.abs(imported - original).max() <= 1  # the same pixels, to rounding
    # Tape on the same pixels: they differ only where an edge halves a pixel (127 or 128).
    differ = (imported > 127) != (original > 127)
    assert set(np.unique(original[differ]).tolist()) <= {127, 128}


def test_corners_whole_floor_round_trips(tmp_path: Path) -> None:
    """corners.toml is one path: its whole floor comes back, not only the path's tape."""
    imported, whole = _round_trip(tmp_path, "corners.toml", whole=True)
    assert np.abs(imported - whole).max() <= 1


def test_export_path_follows_the_shortest_path() -> None:
    maze = load_maze(MAZES / "paper_fig2.toml")
    pts = path_centre_line(maze)
    assert pts[0] == maze.points[maze.start] and pts[-1] == maze.points[maze.goal]
    length = sum(math.dist(p, q) for p, q in zip(pts, pts[1:]))
    assert length == pytest.approx(maze.shortest_path_length_m())


@pytest.mark.parametrize(
    ("name", "lap_m"),
    [("circuit", 3.877), ("circuits/circuit_white", 4.027)],  # their scripts' laps
)
def test_a_circuit_exported_by_tracing_closes_on_its_tape(name: str, lap_m: float) -> None:
    """circuit_white's straights cross at right angles: the trace goes straight over."""
    maze = load_maze(MAZES / f"{name}.toml")
    floor = rasterise(maze)
    pts, closed = centre_line(maze, floor)
    assert closed
    px = [floor.world_to_pixel(x, y) for x, y in pts]
    cov = np.array([floor.coverage[math.floor(r), math.floor(c)] for c, r in px])
    assert cov.min() > 200  # every traced point on the tape
    lap = sum(math.dist(p, q) for p, q in zip(pts + pts[:1], pts[1:] + pts[:1]))
    assert lap == pytest.approx(lap_m, rel=0.01)


def _import(tmp_path: Path, source: Path, *extra: str) -> tuple[int, Path]:
    out = tmp_path / "t.toml"
    return main(["import", str(source), "--out", str(out), *extra]), out


def test_points_in_cm_with_spaces_and_a_header(tmp_path: Path) -> None:
    src = tmp_path / "line.txt"
    src.write_text('# a line\nx y\n0 0\n50 0   # corner\n"50";"40"\n')
    assert _import(tmp_path, src, "--units", "cm")[0] == 0
    line = read_centre_line(src, "cm")
    assert line.points == ((0.0, 0.0), (0.5, 0.0), (0.5, 0.4)) and not line.closed
    maze = load_maze(tmp_path / "t.toml")
    x, y, h = maze.start_pose()
    assert h == 0.0  # heading along the first piece (east)
    fx, fy = maze.points[maze.goal]
    assert (fx - x, fy - y) == pytest.approx((0.5, 0.4))


def _square_svg(tmp_path: Path, body: str) -> Path:
    src = tmp_path / "line.svg"
    src.write_text(
        '<svg xmlns="http://www.w3.org/2000/svg" width="400mm" height="300mm" '
        f'viewBox="0 0 400 300">{body}</svg>'
    )
    return src


def test_an_svg_path_in_mm_is_read_closed_with_its_arcs_sampled(tmp_path: Path) -> None:
    src = _square_svg(
        tmp_path,
        '<path d="M 50 250 L 300 250 A 50 50 0 0 0 300 150 L 50 150 Z" '
        'fill="none" stroke="black"/>',
    )
    line = read_centre_line(src)
    assert line.closed
    # 250 mm straights, a half circle of 50 mm radius, the closing 100 mm: y runs north.
    assert line.length_m() == pytest.approx(0.25 + 0.25 + 0.05 * math.pi + 0.1, rel=1e-3)
    assert line.points[0] == pytest.approx((0.05, -0.25))
    assert _import(tmp_path, src, "--laps", "2")[0] == 0
    maze = load_maze(tmp_path / "t.toml")
    assert maze.laps == 2 and maze.end_zone_size_m == 0


def test_a_dxf_polyline_is_read_in_its_units(tmp_path: Path) -> None:
    import ezdxf

    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 5  # cm
    doc.modelspace().add_lwpolyline([(0, 0), (60, 0), (60, 30)])
    src = tmp_path / "line.dxf"
    doc.saveas(src)
    line = read_centre_line(src)
    assert [c for p in line.points for c in p] == pytest.approx([0.0, 0.0, 0.6, 0.0, 0.6, 0.3])
    assert _import(tmp_path, src)[0] == 0


@pytest.mark.parametrize(
    ("name", "text", "message"),
    [
        ("bad.csv", "x,y\n0,0\n10,zz\n", r"bad\.csv:3: 'zz' is not a number"),
        ("three.csv", "0,0\n1,2,3\n", r"three\.csv:2: a point is two numbers"),
        ("empty.csv", "# nothing\n", r"empty\.csv: no points"),
        ("one.csv", "5,5\n5,5\n", r"one\.csv: a centre line needs at least two"),
        ("nopath.svg", '<svg xmlns="http://www.w3.org/2000/svg"><text>hi</text></svg>', "no path"),
        ("broken.svg", "<svg", r"broken\.svg: not an SVG"),
        ("far.csv", "0,0\n0,1e297\n", r"far\.csv:2: point \(0, 1e297\) is more than 100 m"),
    ],
)
def test_bad_sources_are_clear_errors_naming_the_file(
    tmp_path: Path, capsys: pytest.CaptureFixture, name: str, text: str, message: str
) -> None:
    src = tmp_path / name
    src.write_text(text)
    with pytest.raises(TrackSourceError, match=message):
        read_centre_line(src)
    assert _import(tmp_path, src)[0] == 2
    err = capsys.readouterr().err
    assert name in err and "Traceback" not in err


def test_a_dxf_without_a_polyline_is_an_error(tmp_path: Path) -> None:
    import ezdxf

    doc = ezdxf.new()
    doc.modelspace().add_circle((0, 0), 10)
    src = tmp_path / "circle.dxf"
    doc.saveas(src)
    with pytest.raises(TrackSourceError, match=r"circle\.dxf: no polyline"):
        read_centre_line(src)
    assert _import(tmp_path, src)[0] == 2


def _circuit_with(tmp_path: Path, start: str) -> Path:
    text = (MAZES / "circuit.toml").read_text().replace("start = [70, 35, 0]", start)
    assert start in text
    out = tmp_path / "circuit.toml"
    out.write_text(text.replace('image = "circuit.png"', f'image = "{MAZES / "circuit.png"}"'))
    return out


def test_check_verifies_the_start_pose(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["check", str(MAZES / "circuit.toml")]) == 0
    assert "start pose: the start heading 0 deg is along the line" in capsys.readouterr().out
    off = _circuit_with(tmp_path, "start = [70, 41, 0]")  # 6 cm north of the line's centre
    assert main(["check", str(off)]) == 2
    err = capsys.readouterr().err
    assert str(off) in err and "off the line: the nearest tape is 5.1 cm away" in err
    across = _circuit_with(tmp_path, "start = [70, 35, 30]")
    assert main(["check", str(across)]) == 2
    err = capsys.readouterr().err
    assert re.search(r"not along the line: (29|30|31)\.\d deg off its direction", err)
    # run refuses the same start before any tick: exit 2 naming the file, no report
    out = tmp_path / "o"
    assert main(["run", str(across), "--algorithm", "race", "--no-png", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert str(across) in err and "not along the line" in err and "Traceback" not in err
    assert not (out / "report.json").exists()


def test_show_draws_the_start_arrow_and_the_finish_line(tmp_path: Path) -> None:
    import cv2

    from linefollow_sim.render.png import START_BGR, Canvas

    out = tmp_path / "show.png"
    assert main(["show", str(MAZES / "circuit.toml"), "-o", str(out)]) == 0
    img = cv2.imread(str(out))[34:]  # below the title band
    maze = load_maze(MAZES / "circuit.toml")
    canvas = Canvas(rasterise(maze))  # the drawing's scale (large floors are drawn smaller)
    x, y, h = maze.start_pose()
    col, row = canvas.pt(x + 0.06 * math.cos(h), y + 0.06 * math.sin(h))
    assert tuple(int(v) for v in img[row, col]) == START_BGR  # on the arrow's shaft
    fx, fy = maze.points[maze.goal]
    dashes = {int(img[canvas.pt(fx, fy + d)[::-1]].max()) for d in (0.04, 0.06, 0.08, 0.1)}
    assert dashes & {0} and dashes & {255}  # black and white dashes across the line


def test_a_closed_white_line_with_side_markers(tmp_path: Path) -> None:
    src = tmp_path / "loop.csv"
    src.write_text("0,0\n800,0\n800,500\n0,500\n")  # mm, an open list made closed by --closed
    code, out = _import(
        tmp_path, src, "--closed", "--laps", "2", "--white-on-black", "--marker", "right:20"
    )
    assert code == 0
    maze = load_maze(out)
    assert maze.laps == 2 and (maze.floor_reflectance, maze.tape_reflectance) == (0.05, 0.85)
    floor = rasterise(maze)
    x, y, h = maze.start_pose()
    assert h == 0.0
    assert floor.reflectance_at(x + 0.2, y - 0.05) == pytest.approx(0.85)  # the marker, right
    assert floor.reflectance_at(x + 0.2, y + 0.05) == pytest.approx(0.05)  # nothing on the left
    assert floor.reflectance_at(x + 0.4, y - 0.05) == pytest.approx(0.05)  # only where asked
    # The closing side (0, 500) -> (0, 0) is drawn: the line comes round.
    assert floor.reflectance_at(x, y + 0.25) == pytest.approx(0.85)


def test_a_dxf_polyline_far_out_is_refused_before_it_is_sampled(tmp_path: Path) -> None:
    import ezdxf

    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 6  # m
    doc.modelspace().add_lwpolyline([(0, 0, 0, 0, 1.0), (5000, 0)])  # a 2.5 km half circle
    src = tmp_path / "far.dxf"
    doc.saveas(src)
    with pytest.raises(TrackSourceError, match=r"far\.dxf: the polyline reaches beyond 100 m"):
        read_centre_line(src)


@pytest.mark.parametrize(
    ("b", "f", "curve"),
    [((0.4, 0.8), (1.0, 0.8), (2, 1)), ((0.3, 1.0), (0.3, 1.4), (2, 2))],
    ids=["rounded-corner", "s-bend"],
)
def test_a_curved_path_round_trips_too(
    tmp_path: Path, b: tuple[float, float], f: tuple[float, float], curve: tuple[int, int]
) -> None:
    from linefollow_sim.track.export import write_points
    from linefollow_sim.track.importer import ImportOptions, draw_track

    maze = Maze(
        name="curved",
        points={"S": (0.0, 0.0), "A": (0.0, 0.4), "B": b, "F": f},
        edges=(("S", "A"), ("A", "B"), ("B", "F")),
        start="S",
        goal="F",
        curves={("A", "B"): curve},
    )
    csv = tmp_path / "curved.csv"
    write_points(csv, path_centre_line(maze), False)
    track = draw_track(read_centre_line(csv), ImportOptions())
    imported, original = _union(track.floor, track.shift_m, rasterise(maze), (0.0, 0.0))
    assert (original > 127).sum() > 40_000
    assert np.abs(imported - original).max() <= 1


@pytest.mark.parametrize(
    ("name", "extra"), [("circuit", []), ("circuits/circuit_white", ["--white-on-black"])]
)
def test_a_circuit_exported_by_tracing_and_imported_again_lies_on_its_tape(
    tmp_path: Path, name: str, extra: list[str]
) -> None:
    csv, out = tmp_path / "circuit.csv", tmp_path / "again.toml"
    assert main(["export", str(MAZES / f"{name}.toml"), "--points", str(csv)]) == 0
    assert main(["import", str(csv), "--out", str(out), *extra]) == 0
    again, circuit = load_maze(out), load_maze(MAZES / f"{name}.toml")
    assert again.laps == 3 and again.end_zone_size_m == 0
    (ax, ay), (cx, cy) = again.points[again.start], circuit.points[circuit.start]
    imported, original = _union(rasterise(again), (ax - cx, ay - cy), rasterise(circuit), (0, 0))
    a, b = imported > 127, original > 127
    assert (a & b).sum() / (a | b).sum() > 0.97  # the trace is within a pixel of the centre


def test_odd_names_make_a_valid_track_file(tmp_path: Path) -> None:
    src = tmp_path / 'od"d\nname.csv'
    src.write_text("0,0\n500,0\n")
    out = tmp_path / "t.toml"
    assert main(["import", str(src), "--out", str(out), "--name", 'a "b"\\c']) == 0
    maze = load_maze(out)
    assert maze.name == 'a "b"\\c' and maze.description == 'imported from od"d\nname.csv'


def test_svg_transforms_and_bare_user_units_are_applied(tmp_path: Path) -> None:
    grouped = _square_svg(
        tmp_path,
        '<g transform="translate(10,0) scale(2)"><polyline points="0,100 50,100 50,60" '
        'fill="none"/></g>',
    )
    line = read_centre_line(grouped)
    assert [c for p in line.points for c in p] == pytest.approx(
        [0.01, -0.2, 0.11, -0.2, 0.11, -0.12]
    )
    bare = tmp_path / "px.svg"  # no width: user units are CSS pixels, 96 to the inch
    bare.write_text('<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 H 96"/></svg>')
    assert read_centre_line(bare).length_m() == pytest.approx(0.0254)


@settings(max_examples=60, deadline=None)
@given(
    st.lists(
        st.one_of(
            st.text(alphabet="0123456789.,;-+eE \t#xy\"'nainf", max_size=30),
            st.text(max_size=12),
        ),
        max_size=8,
    )
)
def test_any_points_text_reads_or_is_a_clear_error(lines: list[str]) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "fuzz.csv"
        src.write_text("\n".join(lines), encoding="utf-8", errors="surrogatepass")
        try:
            line = read_centre_line(src)
        except TrackSourceError as exc:
            assert "fuzz.csv" in str(exc)
            return
        assert len(line.points) >= 2
        assert all(abs(v) <= 100 for p in line.points for v in p)
