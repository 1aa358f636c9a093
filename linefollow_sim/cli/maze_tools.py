"""``check``: validate maze files and summarise them; ``show``: draw one as a PNG."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from linefollow_sim.cli.common import EXIT_BAD_INPUT, EXIT_OK, HelpFormatter
from linefollow_sim.errors import InputError

if TYPE_CHECKING:
    from linefollow_sim.track.model import Maze


def add_check(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "check",
        help="validate maze files and print what each holds (before running them)",
        description="Validate each maze file (every rule of the format, clear errors) and "
        "print its summary: points, junctions by kind, shortest path, smallest edge, loops, "
        "and whether Section II's preference solver applies; for an image track, whether "
        "its start is on the line, heading along it (within 20 degrees). Exit 2 if any file "
        "is bad.",
        formatter_class=HelpFormatter,
    )
    p.add_argument("mazes", type=Path, nargs="+", help="maze files (TOML, cm)")
    p.add_argument("--json", action="store_true", help="print the summaries as JSON lines")


def cmd_check(args: argparse.Namespace) -> int:
    from linefollow_sim.track import load_maze
    from linefollow_sim.track.raster import check_raster_budget
    from linefollow_sim.track.summary import format_summary, summarise

    bad = 0
    for path in args.mazes:
        try:
            maze = load_maze(path)
            check_raster_budget(maze)  # as a run would, before it simulates
            summary = summarise(maze)
            if not maze.graph_known:  # the file states the start pose: is it on the line?
                _check_start_pose(maze, summary)
        except InputError as exc:
            bad += 1
            print(f"linefollow-sim: error: {exc}", file=sys.stderr)
            continue
        text = format_summary(summary)
        if "end_zone_check" in summary and not summary["end_zone_check"]["ok"]:
            text += f"\n  end zone: {summary['end_zone_check']['text']}"
        print(json.dumps(summary) if args.json else text)
    return EXIT_BAD_INPUT if bad else EXIT_OK


def _check_start_pose(maze: Maze, summary: dict) -> None:
    """Add the start-pose check to ``summary``; a start off the line or heading across
    it is bad input (InputError naming the file). Add the end-zone check too."""
    from linefollow_sim.track.raster import rasterise
    from linefollow_sim.track.start_check import check_start

    floor = rasterise(maze)
    start = check_start(maze, floor)
    summary["start_check"] = start.as_dict() | {"text": start.text()}
    if not start.ok:
        x, y, _ = maze.start_pose()
        raise InputError(f"{maze.source}: 'start' ({x * 100:g}, {y * 100:g}) cm: {start.text()}")
    _check_end_zone_drawn(maze, floor, summary)


END_ZONE_MIN_TAPE = 0.5  # of the square's area: less, and the picture holds no end zone


def _check_end_zone_drawn(maze: Maze, floor: Any, summary: dict) -> None:
    """An image track's end zone is the picture's, not drawn by the simulator: say so
    (``summary["end_zone_check"]``) when under half of its square is tape. The built-in
    firmware finds the end zone by the whole array seeing line, so it never stops there;
    a firmware of one's own may still stop in the square, so this is a note, not an error."""
    if maze.laps or maze.stop_box is not None or maze.end_zone_size_m <= 0:
        return
    x0, y0, x1, y1 = maze.end_zone_box_m()
    c0, r0 = floor.world_to_pixel(x0, y1)
    c1, r1 = floor.world_to_pixel(x1, y0)
    rows, cols = floor.shape
    c0, c1 = max(0, int(c0)), min(cols, int(c1))
    r0, r1 = max(0, int(r0)), min(rows, int(r1))
    square = floor.coverage[r0:r1, c0:c1]
    share = float((square > 127).mean()) if square.size else 0.0
    ok = share >= END_ZONE_MIN_TAPE
    gx, gy = maze.points[maze.goal]
    text = (
        f"{share:.0%} of the {maze.end_zone_size_m * 100:g} cm square at ({gx * 100:g}, "
        f"{gy * 100:g}) cm ('finish') is line in the picture"
    )
    if not ok:
        text += (
            ": the built-in firmware finds an end zone by its whole array seeing line, and "
            "will not stop there (it ends goal_not_found); draw the square into the image, "
            "or move 'finish' onto it"
        )
    summary["end_zone_check"] = {"ok": ok, "tape_share": round(share, 3), "text": text}


def add_show(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "show",
        help="draw a maze file as a PNG: the floor, a cm grid, points, the start and its "
        "heading, the end zone, a race's finish line",
        formatter_class=HelpFormatter,
    )
    p.add_argument("maze", type=Path, help="maze file (TOML, cm)")
    p.add_argument("-o", "--out", type=Path, required=True, help="PNG file to write")
    p.add_argument(
        "--floor-only",
        action="store_true",
        help="write the bare floor raster instead (1 pixel = 1 mm, tape black on white): "
        "an image a track file can name",
    )


def cmd_show(args: argparse.Namespace) -> int:
    from linefollow_sim.track import load_maze
    from linefollow_sim.track.raster import rasterise
    from linefollow_sim.track.summary import summarise

    maze = load_maze(args.maze)
    out: Path = args.out
    if out.suffix.lower() != ".png":
        raise InputError(f"-o {out}: the picture is a PNG; name it .png")
    if out.is_dir():
        raise InputError(f"-o {out}: is a folder; give a file name")
    floor = rasterise(maze)
    if args.floor_only:
        from linefollow_sim.render.png import write_floor_png

        write_floor_png(out, floor)
    else:
        from linefollow_sim.render.png import render_maze_png

        s = summarise(maze)
        if maze.graph_known:
            title = (
                f"{maze.name}: {s['points']} points, {s['junctions']} junctions, "
                f"{s['loops']} loops, shortest path {s['shortest_path_cm']:g} cm (grid 10 cm)"
            )
        else:
            laps = f", a race of {s['laps']} laps" if s["laps"] else ""
            w, h = s["size_cm"]
            title = f"{maze.name}: image track {w:g} x {h:g} cm{laps} (grid 10 cm)"
        render_maze_png(out, maze, floor, title)
    print(f"{out}: {maze.name}, {floor.shape[1]} x {floor.shape[0]} px floor")
    return EXIT_OK
