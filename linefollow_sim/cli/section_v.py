"""``calibrate`` and ``distance-table``: the paper's Section V on simulated lines."""

from __future__ import annotations

import argparse
from pathlib import Path

from linefollow_sim import __version__
from linefollow_sim.cli.common import (
    EXIT_OK,
    HelpFormatter,
    add_builtin_options,
    add_robot_options,
    lengths_cm,
    positive_int,
)
from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.evaluation.report import write_json
from linefollow_sim.experiments.distance import (
    CALIBRATION_LENGTHS_M,
    calibrate,
    distance_table,
    format_table,
    write_calibration_toml,
)
from linefollow_sim.options import RunOptions, build_mission
from linefollow_sim.robot.params import RobotParams, load_robot_params


def _robot_and_mission(args: argparse.Namespace) -> tuple[RobotParams, MissionParams]:
    from linefollow_sim.cli.common import builtin_settings

    robot = load_robot_params(args.robot) if args.robot else RobotParams()
    options = RunOptions(
        maze=Path("."),
        controller_file=args.controller,
        calibration_file=getattr(args, "calibration", None),
        settings=builtin_settings(args),
    )
    return robot, build_mission(options)


def add_calibrate(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "calibrate",
        help="fit the Section V distance constants on straight lines of known length",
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
    p.add_argument("--out", type=Path, required=True, help="calibration file to write (TOML)")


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
    p.add_argument("--trials", type=positive_int, default=5, help="runs per length, distinct seeds")
    p.add_argument("--json", type=Path, help="also write the table as JSON")
    p.add_argument("--png", type=Path, help="also draw the errors as a bar chart (PNG)")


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
    for name, value in cal.as_dict().items():
        print(f"{name:>16} = {value:.6g}")
    print(f"calibration written to {args.out}")
    return EXIT_OK


def cmd_distance_table(args: argparse.Namespace) -> int:
    robot, mission = _robot_and_mission(args)
    if not args.calibration:
        print("no --calibration given: calibrating first (seeds apart from the table's)")
        mission = mission.replace(distance=calibrate(robot, mission))
    result = distance_table(args.lengths, args.trials, robot, mission)
    print(format_table(result))
    if args.json:
        write_json(args.json, result)
        print(f"table written to {args.json}")
    if args.png:
        from linefollow_sim.render.plots import distance_table_png

        distance_table_png(args.png, result, ("raw", "eq2", "eq8", "odometry"))
        print(f"chart written to {args.png}")
    return EXIT_OK
