"""``import``: a centre line (points, SVG, DXF) to an image track; ``export``: a track's
centre line to points."""

from __future__ import annotations

import argparse
import dataclasses
import math
import re
from pathlib import Path

from linefollow_sim.cli.common import EXIT_OK, HelpFormatter, bounded_float
from linefollow_sim.errors import InputError


def _marker(text: str) -> tuple[str, float]:
    side, _, dist = text.partition(":")
    try:
        cm = float(dist)
    except ValueError:
        cm = float("nan")
    if side not in ("left", "right") or not 0 <= cm <= 1e5:
        raise argparse.ArgumentTypeError(
            f"a marker is left:CM or right:CM (cm along the line from its start), got {text!r}"
        )
    return side, cm / 100


def add_import(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "import",
        help="draw a centre line (points, SVG path, DXF polyline) as an image track",
        description="Read a centre line, draw it by area coverage at its width (1 mm per "
        "pixel) and write the track file and its PNG beside it. The start is the line's "
        "first point, heading along it; an open line ends in an end zone at its last point, "
        "a closed one is raced for --laps. Points files: x, y a line (CSV or spaces), in "
        "--units; SVG and DXF carry their own units.",
        formatter_class=HelpFormatter,
    )
    p.add_argument("source", type=Path, help="points (.csv, .txt), .svg or .dxf file")
    p.add_argument("--out", type=Path, required=True, help="track file to write (.toml)")
    p.add_argument("--width-mm", type=bounded_float(3, 60, "--width-mm"), default=19.0)
    p.add_argument(
        "--units",
        choices=("mm", "cm"),
        default=None,
        help="of a points file (default: its header's, x_mm or x_cm, else mm; DXF: if the "
        "drawing says none)",
    )
    p.add_argument("--closed", action="store_true", help="join the last point to the first")
    p.add_argument("--laps", type=int, default=None, help="closed lines: laps (default 3)")
    p.add_argument("--end-zone-cm", type=bounded_float(0, 100, "--end-zone-cm"), default=12.0)
    p.add_argument(
        "--finish-ahead-cm",
        type=bounded_float(0, 1e4, "--finish-ahead-cm"),
        default=30.0,
        help="closed lines: the start/finish line this far along from the start",
    )
    p.add_argument("--margin-cm", type=bounded_float(0, 100, "--margin-cm"), default=15.0)
    p.add_argument("--white-on-black", action="store_true", help="a white line on a black board")
    p.add_argument(
        "--marker",
        type=_marker,
        action="append",
        default=[],
        help="a side marker, left:CM or right:CM along the line (repeat)",
    )
    p.add_argument("--name", default=None, help="the track's name (default: the file's stem)")


_HEADER_UNIT = re.compile(r"(?:^|[_(\[])(mm|cm|m)[)\]]?$")


def _points_units(source: Path, given: str | None) -> str:
    """The units of a points file: ``--units``, else its header's (``x_cm, y_cm``), else
    mm. A header naming other units than ``--units`` is an error: one of them is wrong."""
    header: str | None = None
    if source.suffix.lower() not in (".svg", ".dxf") and source.is_file():
        try:
            with source.open(encoding="utf-8-sig") as fh:
                for _ in range(1000):  # comments first, then the header or a point
                    body = fh.readline(4096).split("#", 1)[0].strip()
                    if body:
                        header = None if any(c.isdigit() for c in body) else body
                        break
        except (OSError, UnicodeDecodeError):
            header = None  # the reader says what is wrong with the file
    units = set()
    for field in re.split(r"[,;\s]+", header or ""):
        found = _HEADER_UNIT.search(field.strip().strip("\"'").lower())
        if found:
            units.add(found.group(1))
    if len(units) != 1:
        return given or "mm"
    said = units.pop()
    if said == "m":
        raise InputError(
            f"{source}: its header ({header!r}) gives metres; import reads mm or cm "
            "(--units): write the points in mm or cm"
        )
    if given is not None and given != said:
        raise InputError(
            f"{source}: its header ({header!r}) says {said}, --units says {given}: drop "
            "--units or correct the header"
        )
    return said


def cmd_import(args: argparse.Namespace) -> int:
    from linefollow_sim.track import load_maze
    from linefollow_sim.track.centreline import read_centre_line
    from linefollow_sim.track.importer import ImportOptions, write_track
    from linefollow_sim.track.raster import rasterise
    from linefollow_sim.track.start_check import check_start

    out: Path = args.out
    if out.suffix.lower() != ".toml":
        raise InputError(f"--out {out}: a track file is TOML; name it .toml")
    args.units = _points_units(args.source, args.units)
    line = read_centre_line(args.source, args.units)
    if args.closed and not line.closed:
        line = dataclasses.replace(line, closed=True)
    laps = args.laps if args.laps is not None else (3 if line.closed else 0)
    opt = ImportOptions(
        width_m=args.width_mm / 1000,
        margin_m=args.margin_cm / 100,
        end_zone_m=args.end_zone_cm / 100,
        laps=laps,
        finish_ahead_m=args.finish_ahead_cm / 100,
        light_line=args.white_on_black,
        markers=tuple(args.marker),
    )
    if not line.closed and opt.end_zone_m > 0:
        (x0, y0), (x1, y1) = line.points[0], line.points[-1]
        if max(abs(x1 - x0), abs(y1 - y0)) <= opt.end_zone_m / 2:
            raise InputError(
                f"{args.source}: the line's first point lies inside the {args.end_zone_cm:g} cm "
                f"end zone drawn at its last point ({math.dist((x0, y0), (x1, y1)) * 100:.1f} cm "
                "away): the robot would start in it; give a longer line, a smaller "
                "--end-zone-cm, or --closed for a circuit (check --units: now "
                f"{args.units})"
            )
    png, track = write_track(line, out, opt, args.name)
    maze = load_maze(out)  # what a run will read: the file as written
    start = check_start(maze, rasterise(maze))
    rows, cols = track.floor.shape
    kind = f"closed, {laps} laps" if line.closed else "open, end zone at its end"
    print(
        f"{out}: {len(track.points)} points, {line.length_m() * 100:.1f} cm ({kind}); "
        f"{png.name} {cols} x {rows} px; {start.text()}"
    )
    if not start.ok:
        where = (
            "a closed line starts on its first point: list the points from the middle of a "
            "straight, not from a corner"
            if line.closed
            else "the start is the line's first point, heading along its first centimetre"
        )
        raise InputError(
            f"{out}: written, but its start fails the check: {start.text()} ({where}; or "
            f"set 'start' in {out.name} by hand)"
        )
    return EXIT_OK


def add_export(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "export",
        help="write a track's centre line as points (a maze's start-to-goal path, or a "
        "circuit's line)",
        description="Write the centre line of a maze's shortest start-to-goal path, or of "
        "an image track's line (traced from its picture, from the start along its heading), "
        "as x_mm,y_mm points: what `import` reads.",
        formatter_class=HelpFormatter,
    )
    p.add_argument("maze", type=Path, help="maze or track file")
    p.add_argument("--points", type=Path, required=True, help="points file to write (.csv)")


def cmd_export(args: argparse.Namespace) -> int:
    from linefollow_sim.track import load_maze
    from linefollow_sim.track.export import centre_line, write_points

    maze = load_maze(args.maze)
    pts, closed = centre_line(maze)
    if len(pts) < 2:
        raise InputError(f"{args.maze}: no line under the start to export")
    write_points(args.points, pts, closed)
    kind = "closed" if closed else "open"
    print(f"{args.points}: {len(pts)} points ({kind}) of {maze.name}")
    return EXIT_OK
