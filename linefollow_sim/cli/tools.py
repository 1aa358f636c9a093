"""``generate`` (random mazes) and ``batch`` (many runs)."""

from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

from linefollow_sim.cli.common import (
    EXIT_FAILED,
    EXIT_OK,
    HelpFormatter,
    add_builtin_options,
    add_firmware_options,
    add_robot_options,
    bounded_float,
    builtin_settings,
    positive_int,
    seed,
)
from linefollow_sim.errors import ParamsError
from linefollow_sim.options import RunOptions
from linefollow_sim.spec import SimParams


def add_generate(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "generate",
        help="write a random valid maze file (loops, dead ends)",
        formatter_class=HelpFormatter,
    )
    p.add_argument("--cols", type=positive_int, default=5, help="grid columns (at least 2)")
    p.add_argument("--rows", type=positive_int, default=5, help="grid rows (at least 2)")
    p.add_argument(
        "--loops",
        type=bounded_float(0.0, 1.0, "--loops"),
        default=0.2,
        help="fraction of the non-tree grid edges added back as loops, 0..1",
    )
    p.add_argument(
        "--curves",
        type=bounded_float(0.0, 1.0, "--curves"),
        default=0.0,
        help="share of the bendable places bent (corners rounded into curves, S-bends: a "
        "format v2 file), 0..1",
    )
    p.add_argument(
        "--angles",
        type=bounded_float(0.0, 1.0, "--angles"),
        default=0.0,
        help="share of the right angles taken out (corners cut into lines at other angles, "
        "dead ends swung 45 degrees, T junctions made Y junctions: a format v2 file), 0..1",
    )
    p.add_argument("--seed", type=seed, default=0, help="seed of the maze's layout")
    p.add_argument("-o", "--out", type=Path, required=True, help="maze file to write")


def cmd_generate(args: argparse.Namespace) -> int:
    from linefollow_sim.track import load_maze
    from linefollow_sim.track.generate import generate_mapping, junction_count, write_maze_toml

    try:
        data = generate_mapping(
            args.cols, args.rows, args.loops, args.seed, curves=args.curves, angles=args.angles
        )
    except ValueError as exc:
        raise ParamsError(str(exc)) from None
    write_maze_toml(args.out, data)
    maze = load_maze(args.out)  # what we wrote must load and validate
    angled = sum(1 for p in maze.points if not maze.is_square(p)) if args.angles > 0 else 0
    print(
        f"{args.out}: {len(maze.points)} points ({junction_count(maze)} junctions"
        + (f", {angled} with ways at other angles than 90 degrees" if angled else "")
        + "), "
        f"{len(maze.edges)} edges ({len(maze.curves)} curved), "
        f"shortest path {maze.shortest_path_length_m() * 100:.0f} cm"
    )
    return EXIT_OK


MAX_WORKERS = 256  # processes, even with --force-workers


def add_batch(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "batch",
        help="run every maze x seed x parameter combination",
        formatter_class=HelpFormatter,
    )
    p.add_argument("mazes", nargs="+", type=Path, help="maze files or directories of them")
    p.add_argument("--seeds", type=positive_int, default=1, help="seeds 0..N-1 per combination")
    p.add_argument(
        "--set",
        dest="sets",
        action="append",
        default=[],
        metavar="KEY=V1,V2",
        help="sweep a parameter, e.g. robot.motor.speed_mismatch=0,0.02,0.05 "
        "(robot.*, controller.*, mapping.*, sim.*); repeat for a product",
    )
    p.add_argument(
        "--workers",
        type=positive_int,
        default=1,
        help="local worker processes (at most the CPU count, and the number of jobs)",
    )
    p.add_argument(
        "--force-workers",
        action="store_true",
        help=f"start --workers processes even beyond the CPU count (up to {MAX_WORKERS})",
    )
    p.add_argument(
        "--max-time",
        type=bounded_float(0.01, 1e6, "--max-time"),
        default=SimParams().max_time_s,
        help="simulated-time limit per run, s: a run still going then ends with status timeout",
    )
    p.add_argument("--scheduler", help="address of a Dask distributed scheduler to run on")
    p.add_argument("--resume", action="store_true", help="skip the runs already in DIR/runs")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument(
        "--keep-reports", action="store_true", help="also keep each run's report: DIR/reports/"
    )
    p.add_argument("--png", action="store_true", help="also draw each run: DIR/pngs/JOB.png")
    p.add_argument(
        "--html",
        action="store_true",
        help="also write each run's viewer, DIR/html/JOB.html, and DIR/index.html: the runs "
        "in a sortable table linked to their viewers, with the charts",
    )
    p.add_argument(
        "--plots",
        action="store_true",
        help="chart success rate and mean times per value of each swept parameter (and per "
        "maze): DIR/plots/KEY_success.png, KEY_times.png, each with an SVG",
    )
    p.add_argument("--out", type=Path, required=True, help="output folder")
    add_robot_options(p, many=True)
    add_builtin_options(p)
    add_firmware_options(p, many=True)


def _workers(args: argparse.Namespace, jobs: int) -> int:
    """--workers, capped to the jobs and (unless --force-workers) to the CPU count."""
    cpus = os.cpu_count() or 1
    if args.force_workers:
        if args.workers > MAX_WORKERS:
            raise ParamsError(f"--workers {args.workers}: at most {MAX_WORKERS}, even forced")
        return min(args.workers, jobs)
    if args.workers > cpus:
        print(
            f"linefollow-sim: --workers {args.workers}: this machine has {cpus} CPU(s); using "
            f"{cpus} (--force-workers to start more)",
            file=sys.stderr,
        )
    return max(1, min(args.workers, cpus, jobs))


def cmd_batch(args: argparse.Namespace) -> int:
    from linefollow_sim import batch

    robots = args.robot or [None]
    firmwares = args.firmware or ["builtin"]
    mazes = batch.expand_mazes(args.mazes)
    sets = batch.parse_sets(args.sets)
    combos = math.prod(len(set(map(str, values))) for _, values in sets)
    batch.check_job_count(
        len(robots) * len(firmwares) * len(mazes) * combos * args.seeds,
        f"{len(robots)} robot(s) x {len(firmwares)} firmware(s) x {len(mazes)} maze(s) x "
        f"{combos} --set combination(s) x {args.seeds} seed(s)",
    )
    jobs = []
    for robot in robots:
        for firmware in firmwares:
            labels: list[tuple[str, str]] = []
            if len(robots) > 1:
                labels.append(("robot", str(robot)))
            if len(firmwares) > 1:
                labels.append(("firmware", firmware))
            base = RunOptions(
                maze=Path("."),
                robot_file=robot,
                controller_file=args.controller,
                calibration_file=args.calibration,
                firmware=firmware,
                firmware_params_file=args.firmware_params,
                navigator=args.navigator,
                isolation="in-process" if args.in_process else "auto",
                tick_budget_s=args.tick_budget_ms / 1000,
                settings=builtin_settings(args),
                sim=SimParams(max_time_s=args.max_time),
            )
            jobs += batch.make_jobs(mazes, args.seeds, sets, base, tuple(labels))
    batch.check_jobs(jobs)  # every job checked before any runs
    rows = batch.run_batch(
        jobs,
        args.out,
        _workers(args, len(jobs)),
        args.scheduler,
        args.resume,
        progress=not args.no_progress,
        keep_reports=args.keep_reports,
        keep_pngs=args.png,
        keep_html=args.html,
    )
    print(batch.format_aggregate(batch.aggregate(rows)))
    if args.plots:
        from linefollow_sim.render.plots import batch_plots

        paths = batch_plots(args.out / "plots", rows)
        print(f"{len(paths) // 2} charts (PNG and SVG) in {args.out / 'plots'}")
    if args.html:
        from linefollow_sim.render.html import write_batch_index

        index = write_batch_index(args.out, rows)
        print(f"viewer of the batch: {index}")
    ok = sum(r["status"] == "ok" for r in rows)
    print(f"{ok} of {len(rows)} runs ok; summary in {args.out / 'summary.csv'}")
    return EXIT_OK if ok == len(rows) == len(jobs) else EXIT_FAILED
