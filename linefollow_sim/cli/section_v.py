"""``calibrate`` and ``distance-table``: the paper's Section V on simulated lines."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from linefollow_sim import __version__
from linefollow_sim.cli.common import (
    EXIT_OK,
    HelpFormatter,
    add_builtin_options,
    add_robot_options,
    bounded_float,
    lengths_cm,
    positive_int,
    seed,
)
from linefollow_sim.errors import InputError

if TYPE_CHECKING:  # the experiments' modules load with the command that runs them
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.experiments.distance import Placement
    from linefollow_sim.robot.params import RobotParams


def _robot_and_mission(args: argparse.Namespace) -> tuple[RobotParams, MissionParams]:
    from linefollow_sim.cli.common import builtin_settings
    from linefollow_sim.options import RunOptions, build_mission
    from linefollow_sim.robot.params import RobotParams, load_robot_params

    robot = load_robot_params(args.robot) if args.robot else RobotParams()
    options = RunOptions(
        maze=Path("."),
        controller_file=args.controller,
        calibration_file=getattr(args, "calibration", None),
        settings=builtin_settings(args),
    )
    return robot, build_mission(options)


def _add_placement(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("placement on the start (every trial drawn anew, uniformly)")
    g.add_argument(
        "--place-heading-deg",
        type=bounded_float(0.0, 20.0, "a heading spread in degrees"),
        default=4.0,
        help="heading within +- this of the line (a careful person: 4)",
    )
    g.add_argument(
        "--place-lateral-mm",
        type=bounded_float(0.0, 20.0, "a lateral spread in mm"),
        default=2.0,
        help="axle within +- this of the line (a careful person: 2)",
    )


def _placement(args: argparse.Namespace) -> Placement:
    from linefollow_sim.experiments.distance import Placement

    return Placement(math.radians(args.place_heading_deg), args.place_lateral_mm / 1000)


def add_calibrate(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "calibrate",
        help="fit the Section V distance constants and UMBmark's E_d, E_b on tape of known length",
        formatter_class=HelpFormatter,
    )
    add_robot_options(p)
    add_builtin_options(p, mapping=False)
    p.add_argument(
        "--lengths",
        type=lengths_cm,
        default=None,
        help="calibration line lengths in cm, comma-separated (default 12,20,35,50,70,90,120)",
    )
    p.add_argument("--trials", type=positive_int, default=3, help="runs per length")
    p.add_argument(
        "--square-runs",
        type=int,
        choices=range(0, 11),
        metavar="0..10",
        default=2,
        help="UMBmark square runs each way round (two laps each; 0: skip E_d, E_b)",
    )
    p.add_argument(
        "--robot-seed",
        type=seed,
        default=1,
        help="which robot off the line: its manufacturing errors, drawn within the robot "
        "file's [tolerance] (figures in [actual] stay)",
    )
    _add_placement(p)
    p.add_argument("--out", type=Path, required=True, help="calibration file to write (TOML)")
    p.add_argument(
        "--robot-out",
        type=Path,
        help="also write that robot, its figures pinned in [actual], for `run --robot`",
    )


def add_distance_table(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "distance-table", help="the paper's Table I experiment", formatter_class=HelpFormatter
    )
    add_robot_options(p)
    add_builtin_options(p, mapping=False)
    p.add_argument(
        "--lengths",
        type=lengths_cm,
        default=lengths_cm("10,14,8,30,60,120"),
        help="line lengths in cm, comma-separated (default 10,14,8,30,60,120)",
    )
    p.add_argument(
        "--trials", type=positive_int, default=8, help="runs per length and robot, distinct seeds"
    )
    p.add_argument(
        "--robots",
        type=int,
        choices=range(0, 101),
        metavar="0..100",
        default=None,
        help="robots off the line, each calibrated on its own (default 4; 0: the robot file "
        "as it is, with --calibration or one calibration)",
    )
    p.add_argument(
        "--robot-seed", type=seed, default=1, help="the first robot's seed (then +1, +2, ...)"
    )
    _add_placement(p)
    p.add_argument("--json", type=Path, help="also write the table as JSON")
    p.add_argument(
        "--png",
        type=Path,
        help="also chart the errors against length: FILE as PNG and an SVG beside it",
    )


def cmd_calibrate(args: argparse.Namespace) -> int:
    from linefollow_sim.experiments.distance import (
        CALIBRATION_LENGTHS_M,
        calibrate,
        robot_instance,
        write_calibration_toml,
    )
    from linefollow_sim.robot.params import write_robot_toml

    robot, mission = _robot_and_mission(args)
    robot = robot_instance(robot, args.robot_seed)
    lengths = args.lengths or CALIBRATION_LENGTHS_M
    cal = calibrate(robot, mission, lengths, args.trials, _placement(args), args.square_runs)
    note = (
        f"Section V distance calibration, linefollow-sim {__version__}\n"
        f"{mission.follower} follower; lines {', '.join(f'{v * 100:g}' for v in lengths)} cm, "
        f"{args.trials} runs each; UMBmark square {args.square_runs} runs each way\n"
        f"robot: seed {args.robot_seed} off the line"
        + (f" (written to {args.robot_out})" if args.robot_out else "")
    )
    write_calibration_toml(args.out, cal, note)
    for name, value in cal.as_dict().items():
        print(f"{name:>16} = {value:.6g}" if isinstance(value, float) else f"{name:>16} = {value}")
    print(f"calibration written to {args.out}")
    if args.robot_out:
        write_robot_toml(args.robot_out, robot, f"robot seed {args.robot_seed}, pinned")
        print(f"robot written to {args.robot_out}")
    return EXIT_OK


def cmd_distance_table(args: argparse.Namespace) -> int:
    from linefollow_sim.evaluation.report import write_json
    from linefollow_sim.experiments.distance import calibrate, distance_table, format_table

    robot, mission = _robot_and_mission(args)
    robots = args.robots
    if robots is None:
        robots = 0 if args.calibration else 4
    if robots and args.calibration:
        raise InputError("--calibration is one robot's: use it with --robots 0")
    placement = _placement(args)
    if not robots and not args.calibration:
        print("no --calibration given: calibrating first (seeds apart from the table's)")
        mission = mission.replace(distance=calibrate(robot, mission, placement=placement))
    result = distance_table(
        args.lengths,
        args.trials,
        robot,
        mission,
        placement,
        robots=robots,
        robot_seed=args.robot_seed,
        progress=lambda msg: print(msg, file=sys.stderr),
    )
    print(format_table(result))
    if args.json:
        write_json(args.json, result)
        print(f"table written to {args.json}")
    if args.png:
        from linefollow_sim.render.plots import distance_table_png

        paths = distance_table_png(args.png, result, ("raw", "eq1", "eq2", "eq_mean", "odometry"))
        print(f"chart written to {' and '.join(str(p) for p in paths)}")
    return EXIT_OK
