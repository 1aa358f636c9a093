"""Command line: ``linefollow-sim run MAZE --out DIR ...``.

Exit codes: 0 mission succeeded; 1 mission failed (the report says why); 2 bad input
(a message on stderr naming the file and the problem, never a traceback).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

from linefollow_sim import __version__
from linefollow_sim.controller.distance import ESTIMATORS, DistanceCalibration
from linefollow_sim.controller.mapping import MappingNavigator, MappingParams
from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.controller.navigation import HandRuleNavigator, Navigator
from linefollow_sim.controller.preference import PreferenceNavigator
from linefollow_sim.errors import InputError, ParamsError
from linefollow_sim.evaluation.map_grading import fig3_table
from linefollow_sim.evaluation.report import build_report, write_json
from linefollow_sim.experiments.distance import (
    CALIBRATION_LENGTHS_M,
    calibrate,
    distance_table,
    format_table,
    write_calibration_toml,
)
from linefollow_sim.maze import load_maze
from linefollow_sim.maze.generate import generate_mapping, junction_count, write_maze_toml
from linefollow_sim.robot.params import RobotParams, load_robot_params
from linefollow_sim.sim.loop import SimParams, simulate
from linefollow_sim.toml_params import load_params

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
ALGORITHMS = ("mapping", "preference", "left-hand", "right-hand")


def _navigator(args: argparse.Namespace) -> Navigator:
    if args.algorithm == "mapping":
        return MappingNavigator(
            MappingParams(
                tolerance_m=args.tolerance / 100,
                objective=args.objective,
                return_to_start=args.return_to_start,
            )
        )
    if args.algorithm == "preference":
        return PreferenceNavigator(args.preference)
    return HandRuleNavigator(args.algorithm.split("-")[0])


def _add_run(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="simulate one mission on a maze file and write its report")
    p.add_argument("maze", type=Path, help="maze file (TOML, format v1)")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--seed", type=int, default=0, help="seed of the run's random generator")
    p.add_argument(
        "--follower",
        choices=("pid", "bangbang"),
        default=None,
        help="line follower (default: pid, or the controller file's)",
    )
    p.add_argument(
        "--algorithm",
        choices=ALGORITHMS,
        default="mapping",
        help="how the robot explores: Section III mapping (any maze), the Section II "
        "preference array, or a wall-follower with Pololu's path reduction",
    )
    p.add_argument(
        "--return",
        dest="return_to_start",
        choices=("place", "drive"),
        default="place",
        help="mapping: after exploring, put the robot back on the start (competition "
        "style), or let it drive back on its own map",
    )
    p.add_argument(
        "--objective",
        choices=("distance", "time"),
        default="distance",
        help="mapping: plan the shortest path or the shortest-time path",
    )
    p.add_argument(
        "--distance",
        choices=ESTIMATORS,
        default=None,
        help="mapping: segment length estimator (default odometry)",
    )
    p.add_argument(
        "--tolerance",
        type=float,
        default=6.0,
        help="mapping: coordinate match tolerance for an old point, cm",
    )
    p.add_argument(
        "--table",
        action="store_true",
        help="mapping: print the Point/Type/Explored/Coordinate arrays (Fig. 3)",
    )
    p.add_argument(
        "--preference",
        choices=("left", "right"),
        default="left",
        help="Section II sequence: Left-Front-Right-Down or Right-Front-Left-Down",
    )
    p.add_argument("--robot", type=Path, help="robot parameter file (TOML)")
    p.add_argument("--controller", type=Path, help="controller parameter file (TOML)")
    p.add_argument("--calibration", type=Path, help="distance calibration file (from `calibrate`)")
    p.add_argument("--max-time", type=float, default=None, help="simulated-time limit, s")
    p.add_argument("--no-png", action="store_true", help="do not draw run.png")
    p.add_argument("--video", action="store_true", help="also film the run: DIR/run.mp4 (H.264)")
    p.add_argument(
        "--video-speed",
        type=float,
        default=4.0,
        help="simulated seconds per video second (default 4)",
    )
    p.add_argument(
        "--plots",
        action="store_true",
        help="also draw DIR/segments.png: each estimator's error on every segment",
    )
    p.add_argument(
        "--telemetry",
        action="store_true",
        help="also write DIR/telemetry.csv (true and estimated pose, sensors, duties)",
    )
    p.add_argument(
        "--telemetry-every",
        type=_positive_int,
        default=1,
        help="telemetry: one row every K control ticks (default 1: every tick)",
    )


def _lengths(text: str) -> tuple[float, ...]:
    try:
        values = tuple(float(v) / 100 for v in text.split(",") if v.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected comma-separated lengths in cm, got {text!r}"
        ) from None
    if not values or any(v <= 0 for v in values):
        raise argparse.ArgumentTypeError(f"lengths must be positive, got {text!r}")
    return values


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def _add_robot_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--robot", type=Path, help="robot parameter file (TOML)")
    p.add_argument("--controller", type=Path, help="controller parameter file (TOML)")
    p.add_argument(
        "--follower",
        choices=("pid", "bangbang"),
        default=None,
        help="line follower (default: the controller file's, or pid)",
    )


def _add_calibrate(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "calibrate",
        help="fit the Section V distance constants on straight lines of known length",
    )
    _add_robot_options(p)
    p.add_argument(
        "--lengths",
        type=_lengths,
        default=None,
        help="calibration line lengths in cm, comma-separated (default 12,20,35,50,70,90,120)",
    )
    p.add_argument("--trials", type=_positive_int, default=3, help="runs per length")
    p.add_argument("--out", type=Path, required=True, help="calibration file to write (TOML)")


def _add_distance_table(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("distance-table", help="the paper's Table I experiment")
    _add_robot_options(p)
    p.add_argument(
        "--lengths",
        type=_lengths,
        default=_lengths("10,14,8,30,60,120"),
        help="line lengths in cm, comma-separated (default 10,14,8,30,60,120)",
    )
    p.add_argument(
        "--trials", type=_positive_int, default=5, help="runs per length, distinct seeds"
    )
    p.add_argument(
        "--calibration",
        type=Path,
        help="calibration file from `calibrate` (default: calibrate first)",
    )
    p.add_argument("--json", type=Path, help="also write the table as JSON")
    p.add_argument("--png", type=Path, help="also draw the errors as a bar chart (PNG)")


def _add_generate(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("generate", help="write a random valid v1 maze (loops, dead ends)")
    p.add_argument("--cols", type=_positive_int, default=5, help="grid columns (at least 2)")
    p.add_argument("--rows", type=_positive_int, default=5, help="grid rows (at least 2)")
    p.add_argument(
        "--loops",
        type=float,
        default=0.2,
        help="fraction of the non-tree grid edges added back as loops, 0..1",
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("-o", "--out", type=Path, required=True, help="maze file to write")


def cmd_generate(args: argparse.Namespace) -> int:
    try:
        data = generate_mapping(args.cols, args.rows, args.loops, args.seed)
    except ValueError as exc:
        raise ParamsError(str(exc)) from None
    write_maze_toml(args.out, data)
    maze = load_maze(args.out)  # what we wrote must load and validate
    print(
        f"{args.out}: {len(maze.points)} points ({junction_count(maze)} junctions), "
        f"{len(maze.edges)} edges, shortest path {maze.shortest_path_length_m() * 100:.0f} cm"
    )
    return EXIT_OK


def _add_batch(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("batch", help="run every maze x seed x parameter combination (mapping)")
    p.add_argument("mazes", nargs="+", type=Path, help="maze files or directories of them")
    p.add_argument("--seeds", type=_positive_int, default=1, help="seeds 0..N-1 per combination")
    p.add_argument(
        "--set",
        dest="sets",
        action="append",
        default=[],
        metavar="KEY=V1,V2",
        help="sweep a parameter, e.g. robot.motor.speed_mismatch=0,0.02,0.05 "
        "(robot.*, controller.*, mapping.*); repeat for a product",
    )
    p.add_argument("--workers", type=_positive_int, default=1, help="local worker processes")
    p.add_argument("--scheduler", help="address of a Dask distributed scheduler to run on")
    p.add_argument("--resume", action="store_true", help="skip the runs already in DIR/runs")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--out", type=Path, required=True, help="output folder")


def cmd_batch(args: argparse.Namespace) -> int:
    from linefollow_sim import batch  # noqa: PLC0415

    jobs = batch.make_jobs(batch.expand_mazes(args.mazes), args.seeds, batch.parse_sets(args.sets))
    rows = batch.run_batch(
        jobs, args.out, args.workers, args.scheduler, args.resume, progress=not args.no_progress
    )
    print(batch.format_aggregate(batch.aggregate(rows)))
    ok = sum(r["status"] == "ok" for r in rows)
    print(f"{ok} of {len(rows)} runs ok; summary in {args.out / 'summary.csv'}")
    return EXIT_OK if ok == len(rows) == len(jobs) else EXIT_FAILED


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="linefollow-sim",
        description="Simulate a line-maze robot (Sakib et al.'s algorithms) in 2D physics.",
    )
    parser.add_argument("--version", action="version", version=f"linefollow-sim {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    _add_run(sub)
    _add_calibrate(sub)
    _add_distance_table(sub)
    _add_generate(sub)
    _add_batch(sub)
    return parser


def _robot_and_mission(args: argparse.Namespace) -> tuple[RobotParams, MissionParams]:
    robot = load_robot_params(args.robot) if args.robot else RobotParams()
    mission = load_params(MissionParams, args.controller) if args.controller else MissionParams()
    if args.follower:
        mission = replace(mission, follower=args.follower)
    if getattr(args, "calibration", None):
        mission = replace(mission, distance=load_params(DistanceCalibration, args.calibration))
    return robot, mission


def cmd_calibrate(args: argparse.Namespace) -> int:
    robot, mission = _robot_and_mission(args)
    lengths = args.lengths or CALIBRATION_LENGTHS_M
    cal = calibrate(robot, mission, lengths, args.trials)
    note = (
        f"Section V distance calibration, linefollow-sim {__version__}\n"
        f"{mission.follower} follower; lines {', '.join(f'{v * 100:g}' for v in lengths)} cm, "
        f"{args.trials} runs each"
    )
    write_calibration_toml(args.out, cal, note)
    for name in cal.__slots__:
        print(f"{name:>16} = {getattr(cal, name):.6g}")
    print(f"calibration written to {args.out}")
    return EXIT_OK


def cmd_distance_table(args: argparse.Namespace) -> int:
    robot, mission = _robot_and_mission(args)
    if not args.calibration:
        print("no --calibration given: calibrating first (seeds apart from the table's)")
        mission = replace(mission, distance=calibrate(robot, mission))
    result = distance_table(args.lengths, args.trials, robot, mission)
    print(format_table(result))
    if args.json:
        write_json(args.json, result)
        print(f"table written to {args.json}")
    if args.png:
        from linefollow_sim.render.plots import distance_table_png  # noqa: PLC0415

        distance_table_png(args.png, result, ("raw", "eq2", "eq8", "odometry"))
        print(f"chart written to {args.png}")
    return EXIT_OK


def cmd_run(args: argparse.Namespace) -> int:
    maze = load_maze(args.maze)
    robot, mission = _robot_and_mission(args)
    sim = SimParams()
    if args.telemetry:
        sim = replace(sim, log_period_s=sim.control_period_s * args.telemetry_every)
    if not args.video_speed > 0:
        raise ParamsError(f"--video-speed must be > 0, got {args.video_speed:g}")
    if args.max_time is not None:
        if not args.max_time > 0:
            raise ParamsError(f"--max-time must be > 0, got {args.max_time:g}")
        sim = replace(sim, max_time_s=args.max_time)
    if args.distance:
        mission = replace(mission, distance_estimator=args.distance)
    if not args.tolerance > 0:
        raise ParamsError(f"--tolerance must be > 0 cm, got {args.tolerance:g}")
    result = simulate(maze, robot, mission, _navigator(args), args.seed, sim)
    report = build_report(result, maze, args.seed, robot, mission, sim)
    out: Path = args.out
    write_json(out / "report.json", report)
    if not args.no_png:
        from linefollow_sim.render.png import render_run_png  # noqa: PLC0415 - only when drawing

        title = (
            f"{maze.name}  seed {args.seed}  {mission.follower}  {report['algorithm']}  "
            f"{result.status}  {result.sim_time_s:.1f} s  {report['explore']['distance_cm']:.0f} cm"
        )
        render_run_png(out / "run.png", maze, result.floor, result.log, title, report)
    if args.plots:
        from linefollow_sim.render.plots import segment_errors_png  # noqa: PLC0415

        segment_errors_png(
            out / "segments.png",
            report["segments"],
            f"{maze.name}: length error per segment, by estimator",
        )
    if args.telemetry:
        from linefollow_sim.render.telemetry import write_telemetry_csv  # noqa: PLC0415

        write_telemetry_csv(out / "telemetry.csv", maze, result.log)
    if args.video:
        from linefollow_sim.render.video import render_run_video  # noqa: PLC0415

        render_run_video(
            out / "run.mp4", maze, result.floor, result.log, robot, report, speed=args.video_speed
        )
    if args.table and "mapping" in report:
        print(fig3_table(report["mapping"]))
    line = f"{maze.name}: {result.status}"
    if result.reason:
        line += f" ({result.reason})"
    print(
        f"{line}; {result.sim_time_s:.2f} s simulated in {result.wall_time_s:.2f} s; "
        f"report in {out / 'report.json'}"
    )
    return EXIT_OK if result.status == "ok" else EXIT_FAILED


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        commands = {
            "run": cmd_run,
            "calibrate": cmd_calibrate,
            "distance-table": cmd_distance_table,
            "generate": cmd_generate,
            "batch": cmd_batch,
        }
        return commands[args.command](args)
    except InputError as exc:
        print(f"linefollow-sim: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as exc:
        print(f"linefollow-sim: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
