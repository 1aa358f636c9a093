"""What a user can say about a run, on the command line or in a batch, and the spec it makes.

:class:`RunOptions` holds the run's files and choices as given (paths, names, dotted
overrides); :func:`build_spec` loads and checks them and returns the :class:`RunSpec`.
The CLI's ``run``, ``batch``, the experiments and the tests all go through here, so a run
is assembled in one place and every default lives in one place (the parameter classes).
"""

from __future__ import annotations

import copy
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from linefollow_sim.controller.distance import DistanceCalibration
from linefollow_sim.controller.mission.params import MissionParams
from linefollow_sim.errors import InputError, ParamsError
from linefollow_sim.robot.params import RobotParams, load_robot_params
from linefollow_sim.sim.firmware import check_reference, load_class
from linefollow_sim.spec import BUILTIN, DEFAULT_TICK_BUDGET_S, FirmwareSpec, RunSpec, SimParams
from linefollow_sim.toml_params import from_mapping, load_params, read_toml, replace_path
from linefollow_sim.track import load_maze
from linefollow_sim.track.formats import maze_from_mapping
from linefollow_sim.track.model import Maze

# Built-in firmware settings a command-line flag may set: flag name -> MissionParams path.
BUILTIN_SETTINGS = {
    "algorithm": "algorithm",
    "follower": "follower",
    "preference": "preference",
    "objective": "mapping.objective",
    "tolerance_m": "mapping.tolerance_m",
    "return_to_start": "mapping.return_to_start",
    "distance": "distance_estimator",
}
OVERRIDE_ROOTS = ("robot", "controller", "mapping", "sim", "maze")


@dataclass(frozen=True)
class RunOptions:
    """A run as the user describes it. Paths are files to load; ``None`` is the default."""

    maze: Path | Maze
    seed: int = 0
    robot_file: Path | None = None
    controller_file: Path | None = None  # the built-in firmware's parameters (TOML)
    calibration_file: Path | None = None  # Section V constants (from `calibrate`)
    firmware: str = BUILTIN  # or path/to/file.py:Class, or package.module:Class
    firmware_params_file: Path | None = None  # a firmware's own parameters (TOML)
    navigator: str = ""  # built-in only: a path/to/file.py:Class navigator
    isolation: str = "auto"  # a firmware of one's own: auto | process | in-process
    tick_budget_s: float = DEFAULT_TICK_BUDGET_S  # ... in a process: wall-clock budget a tick
    settings: tuple[tuple[str, Any], ...] = ()  # (BUILTIN_SETTINGS key, value)
    overrides: tuple[
        tuple[str, Any], ...
    ] = ()  # (robot.x.y | controller.x | mapping.x | sim.x, value)
    sim: SimParams = field(default_factory=SimParams)


def _maze(options: RunOptions) -> Maze:
    return options.maze if isinstance(options.maze, Maze) else load_maze(options.maze)


def floor_algorithm(maze: Maze) -> str | None:
    """The algorithm a floor calls for when the user names none: ``race`` on a circuit (a
    track with ``laps``), ``follow`` on a contest floor (a stop box), ``None`` (the
    parameters' default, mapping) on a maze."""
    if maze.laps:
        return "race"
    if maze.box("stop") is not None:
        return "follow"
    return None


def floor_settings(maze: Maze) -> dict[str, Any]:
    """The built-in firmware's settings a floor calls for, as an operator sets them for
    the course in front of the robot (the firmware itself never sees the floor): its
    algorithm (:func:`floor_algorithm`), and the angled-junction reading on a maze whose
    ways meet at other angles than right angles."""
    out: dict[str, Any] = {}
    algorithm = floor_algorithm(maze)
    if algorithm is not None:
        out["algorithm"] = algorithm
    if maze.graph_known and maze.angled:
        out["angled_ways"] = True
    return out


def build_mission(options: RunOptions, maze: Maze | None = None) -> MissionParams:
    """The built-in firmware's parameters: file, then calibration, settings, overrides.

    Given the ``maze``, what the file leaves unset takes the floor's own settings
    (:func:`floor_settings`): a circuit is raced, a contest floor followed to its stop
    box, a maze with angled ways read by angle. Flags and overrides, applied after, win
    over both.
    """
    table: dict[str, Any] = {}
    mission: Any = MissionParams()
    if options.controller_file:
        table = read_toml(options.controller_file)
        mission = from_mapping(MissionParams, table, str(options.controller_file))
    floor = floor_settings(maze) if maze is not None else {}
    chosen = {k: v for k, v in floor.items() if k not in table}
    if chosen:
        mission = mission.replace(**chosen)
    if options.calibration_file:
        mission = mission.replace(
            distance=load_params(DistanceCalibration, options.calibration_file)
        )
    for key, value in options.settings:
        mission = replace_path(mission, BUILTIN_SETTINGS[key], value)
    for key, value in options.overrides:
        head, _, rest = key.partition(".")
        if head == "controller":
            mission = replace_path(mission, rest, value)
        elif head == "mapping":
            mission = replace_path(mission, key, value)
    return mission


MAPPING_ONLY = {"objective": "--objective", "return_to_start": "--return", "distance": "--distance"}
MAPPING_ONLY_KEYS = {"tolerance_m": "--tolerance"}


def with_imperfection(maze: Maze, key: str, value: Any) -> Maze:
    """``maze`` with one ``imperfections.KEY`` of its floor changed (``maze.imperfections.*``
    overrides): the table is changed and the maze rebuilt, so a report's spec carries it."""
    field, _, rest = key.partition(".")
    if field != "imperfections" or not rest or "." in rest:
        raise ParamsError(f"maze.{key}: only maze.imperfections.KEY can be set")
    data = copy.deepcopy(maze.data) if maze.data is not None else None
    if data is None:
        raise ParamsError(f"maze.{key}: this maze has no file table to change")
    table = data.setdefault("imperfections", {})
    if not isinstance(table, dict):
        raise ParamsError(f"maze.{key}: the maze's [imperfections] is not a table")
    table[rest] = value
    try:
        return maze_from_mapping(data, maze.source)
    except InputError as exc:
        raise ParamsError(f"maze.{key}={value!r}: {exc}") from None


class CalibrationMismatch(UserWarning):
    """A calibration made with one follower, used with another."""


def _check_builtin_settings(options: RunOptions) -> None:
    """Mapping-only flags with another algorithm are refused, not silently ignored."""
    settings = dict(options.settings)
    algorithm = settings.get("algorithm", "mapping")
    if algorithm == "mapping":
        return
    given = [flag for key, flag in {**MAPPING_ONLY, **MAPPING_ONLY_KEYS}.items() if key in settings]
    given += [k for k, _ in options.overrides if k.startswith("mapping.")]
    if given:
        raise ParamsError(
            f"{', '.join(given)}: only for --algorithm mapping, not {algorithm} (its Section II "
            "and hand-rule solvers keep no map)"
        )


def _warn_calibration_follower(mission: MissionParams) -> None:
    made_for = mission.distance.follower
    if made_for and made_for != mission.follower:
        warnings.warn(
            f"the calibration was fitted with the {made_for} follower, and this run uses "
            f"{mission.follower}: its constants hold that follower's rotations, and the "
            "estimates are off with another; calibrate with "
            f"--follower {mission.follower}",
            CalibrationMismatch,
            stacklevel=3,
        )


MAX_PARAMS_DEPTH = 16
MAX_PARAMS_ABS = 1e15


def check_plain_data(value: Any, where: str, key: str = "", depth: int = 0) -> None:
    """A firmware's parameters: tables, arrays, strings, booleans and finite numbers only
    (a TOML date or time is not something the firmware could be handed); errors name the
    file and the key."""
    if depth > MAX_PARAMS_DEPTH:
        raise ParamsError(f"{where}: {key or 'the table'} is nested deeper than {MAX_PARAMS_DEPTH}")
    if isinstance(value, dict):
        for k, v in value.items():
            check_plain_data(v, where, f"{key}.{k}" if key else str(k), depth + 1)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            check_plain_data(v, where, f"{key}[{i}]", depth + 1)
    elif isinstance(value, bool | str):
        return
    elif isinstance(value, int | float):
        # An int first: a huge one does not convert to float (math.isfinite would raise).
        big = abs(value) > MAX_PARAMS_ABS if isinstance(value, int) else not math.isfinite(value)
        if big or abs(value) > MAX_PARAMS_ABS:
            shown = f"{value:.3g}" if isinstance(value, float) else f"{str(value)[:20]}..."
            raise ParamsError(
                f"{where}: {key}: must be a finite number, at most {MAX_PARAMS_ABS:g} in size "
                f"(got {shown})"
            )
    else:
        raise ParamsError(
            f"{where}: {key} is a {type(value).__name__}: a firmware's parameters are tables, "
            "arrays, strings, booleans and numbers"
        )


def build_spec(options: RunOptions) -> RunSpec:
    """Load every file the options name, apply the settings and overrides, check them all."""
    builtin = options.firmware == BUILTIN
    if not builtin:
        given = [
            name
            for name, v in (
                ("--controller", options.controller_file),
                ("--calibration", options.calibration_file),
                ("--navigator", options.navigator),
            )
            if v
        ]
        given += [f"--{k.replace('_', '-')}" for k, _ in options.settings]
        given += [k for k, _ in options.overrides if k.split(".")[0] in ("controller", "mapping")]
        if given:
            raise ParamsError(
                f"{', '.join(given)}: only for the built-in firmware, not {options.firmware}"
            )
    elif options.firmware_params_file:
        raise ParamsError("--firmware-params is for a firmware of your own (--firmware FILE:CLASS)")
    robot = load_robot_params(options.robot_file) if options.robot_file else RobotParams()
    sim = options.sim
    maze = _maze(options)
    for key, value in options.overrides:
        head, _, rest = key.partition(".")
        if head not in OVERRIDE_ROOTS or not rest:
            raise ParamsError(
                f"{key!r}: keys start with {', '.join(r + '.' for r in OVERRIDE_ROOTS)}"
            )
        if head == "robot":
            robot = replace_path(robot, rest, value)
        elif head == "sim":
            sim = replace_path(sim, rest, value)
        elif head == "maze":
            maze = with_imperfection(maze, rest, value)
    if builtin:
        _check_builtin_settings(options)
        if options.navigator:
            load_class(options.navigator, "navigator")  # a bad reference: now, not mid-run
        mission = build_mission(options, maze)
        _warn_calibration_follower(mission)
        firmware = FirmwareSpec(BUILTIN, mission, options.navigator)
    else:
        check_reference(options.firmware)
        params = None
        if options.firmware_params_file:
            params = read_toml(options.firmware_params_file)
            check_plain_data(params, str(options.firmware_params_file))
        firmware = FirmwareSpec(
            options.firmware,
            params,
            isolation=options.isolation,
            tick_budget_s=options.tick_budget_s,
        )
    check_algorithm_fits(maze, firmware)
    return RunSpec(maze, robot, firmware, None, sim, options.seed, run_inputs(options, maze))


def check_algorithm_fits(maze: Maze, firmware: FirmwareSpec) -> None:
    """The built-in race needs a circuit (a track with ``laps``): refused on anything else,
    where it could never finish; a contest floor (a start box) needs the follow mode: the
    maze algorithms read its box edges as junctions; and the follow mode needs a stop box
    to stop in."""
    algorithm = firmware.mission_params().algorithm if firmware.builtin else None
    if algorithm not in (None, "follow") and maze.box("start") is not None:
        raise ParamsError(
            f"{maze.source}: a contest floor (a start box): --algorithm {algorithm} reads its "
            "box edges as junctions and cannot follow it; use --algorithm follow"
        )
    if algorithm == "follow" and maze.box("stop") is None:
        raise ParamsError(
            f"{maze.source}: --algorithm follow follows a contest's line to its stop box; "
            "this floor has none (a [[boxes]] table with role = 'stop'): for a maze use "
            "mapping, preference, left-hand or right-hand"
        )
    if algorithm == "race" and not maze.laps:
        raise ParamsError(
            f"{maze.source}: --algorithm race needs a race circuit (a track file with "
            "'laps'); this one has none: use mapping, preference, left-hand or right-hand"
        )


def run_inputs(options: RunOptions, maze: Maze) -> tuple[tuple[str, str, str], ...]:
    """The files this run reads, with their sha256 (see :mod:`linefollow_sim.inputs`)."""
    from linefollow_sim.inputs import command_files, digests, source_file

    return digests(
        [
            ("maze", options.maze if isinstance(options.maze, Path) else None),
            ("image", maze.image.path if maze.image is not None else None),
            ("robot", options.robot_file),
            ("controller", options.controller_file),
            ("calibration", options.calibration_file),
            ("firmware_params", options.firmware_params_file),
            ("firmware", source_file(options.firmware)),
            *[("firmware", f) for f in command_files(options.firmware)],
            ("navigator", source_file(options.navigator)),
        ]
    )
