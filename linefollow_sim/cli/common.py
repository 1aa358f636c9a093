"""What the subcommands share: exit codes, value parsers, option groups declared once."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from linefollow_sim.controller.distance import ESTIMATORS
from linefollow_sim.controller.mission.params import ALGORITHMS, FOLLOWERS

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
EXIT_INTERRUPTED = 130  # Ctrl-C, as shells report SIGINT


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Help that shows every default (flags without one say nothing)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        # Identity, not ==: a default of 0 is worth showing (0 == False).
        if any(action.default is v for v in (None, False, argparse.SUPPRESS)) or (
            "%(default)" in text
        ):
            return text
        return text + " (default: %(default)s)"


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if not 0 <= value < 2**63:
        raise argparse.ArgumentTypeError(
            f"a seed is a whole number from 0 to 2**63 - 1, got {value}"
        )
    return value


def bounded_float(lo: float, hi: float, what: str = "value"):
    """A parser for a finite number in [lo, hi]."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        if not math.isfinite(value) or not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{what} must be from {lo:g} to {hi:g}, got {text}")
        return value

    return parse


def lengths_cm(text: str) -> tuple[float, ...]:
    """Comma-separated lengths in cm (each 5 to 500) -> metres."""
    parse = bounded_float(5.0, 500.0, "a line length in cm")
    values = tuple(parse(v) / 100 for v in text.split(",") if v.strip())
    if not values:
        raise argparse.ArgumentTypeError(f"expected comma-separated lengths in cm, got {text!r}")
    return values


def add_robot_options(p: argparse.ArgumentParser, many: bool = False) -> None:
    """--robot (physics, and the nominal figures the firmware is told); ``many``: it may
    be given several times (a sweep)."""
    if many:
        p.add_argument(
            "--robot",
            type=Path,
            action="append",
            help="robot file (TOML, SI units: m, s, rad; see `params`); repeat to sweep robots",
        )
        return
    p.add_argument(
        "--robot", type=Path, help="robot file (TOML, SI units: m, s, rad; see `params`)"
    )


def add_builtin_options(p: argparse.ArgumentParser, mapping: bool = True) -> None:
    """The built-in firmware's choices (refused with --firmware)."""
    g = p.add_argument_group("built-in firmware")
    g.add_argument(
        "--controller", type=Path, help="built-in firmware parameters (TOML; see `params`)"
    )
    g.add_argument(
        "--calibration", type=Path, help="Section V distance constants (from `calibrate`)"
    )
    g.add_argument(
        "--follower", choices=FOLLOWERS, default=None, help="line follower (default: pid)"
    )
    if not mapping:
        return
    g.add_argument(
        "--algorithm",
        choices=[a for a in ALGORITHMS if a != "measure-line"],
        default=None,
        help="how the robot explores: Section III mapping (any maze), the Section II "
        "preference array, or a wall follower with Pololu's path reduction "
        "(default: race on a circuit, follow on a contest floor, else mapping)",
    )
    g.add_argument(
        "--navigator",
        metavar="FILE.py:CLASS",
        default="",
        help="a navigator of your own in place of the built-in one",
    )
    g.add_argument(
        "--preference",
        choices=("left", "right"),
        default=None,
        help="Section II sequence: Left-Front-Right-Down or Right-Front-Left-Down (default: left)",
    )
    g.add_argument(
        "--objective",
        choices=("distance", "time"),
        default=None,
        help="mapping: plan the shortest path or the shortest-time path (default: distance)",
    )
    g.add_argument(
        "--return",
        dest="return_to_start",
        choices=("place", "drive"),
        default=None,
        help="mapping: after exploring, put the robot back on the start (competition "
        "style), or let it drive back on its own map (default: place)",
    )
    g.add_argument(
        "--distance",
        choices=ESTIMATORS,
        default=None,
        help="mapping: segment length estimator (default: odometry)",
    )
    g.add_argument(
        "--tolerance",
        type=bounded_float(0.1, 100.0, "--tolerance"),
        default=None,
        help="mapping: coordinate match tolerance for an old point, cm (default: 6)",
    )


def add_firmware_options(p: argparse.ArgumentParser, many: bool = False) -> None:
    g = p.add_argument_group("your own firmware")
    if many:
        g.add_argument(
            "--firmware",
            metavar="FILE.py:CLASS",
            action="append",
            help="the firmware to run: builtin, path/to/file.py:ClassName, "
            "package.module:Class or cmd:PROGRAM (any program speaking the wire protocol); "
            "repeat to sweep firmwares (default: builtin)",
        )
    else:
        g.add_argument(
            "--firmware",
            metavar="FILE.py:CLASS",
            default="builtin",
            help="the firmware to run: builtin, path/to/file.py:ClassName, "
            "package.module:Class or cmd:PROGRAM (any program speaking the wire protocol)",
        )
    g.add_argument(
        "--in-process",
        action="store_true",
        help="call your Python firmware in the simulator's own process (trusted code, for "
        "speed; by default it runs in a process of its own, behind the wire protocol)",
    )
    g.add_argument(
        "--tick-budget-ms",
        type=bounded_float(0.1, 60000.0, "--tick-budget-ms"),
        default=200.0,
        help="wall-clock budget of a firmware in its own process for each tick, ms: over "
        "it the run ends firmware_timeout",
    )
    g.add_argument(
        "--firmware-params",
        type=Path,
        metavar="FILE.toml",
        help="parameters handed to your firmware's constructor (as a dict)",
    )


def builtin_settings(args: argparse.Namespace) -> tuple[tuple[str, object], ...]:
    """The built-in firmware flags the user gave, as RunOptions settings."""
    out: list[tuple[str, object]] = []
    for flag in ("algorithm", "follower", "preference", "objective", "return_to_start", "distance"):
        value = getattr(args, flag, None)
        if value is not None:
            out.append((flag, value))
    tolerance = getattr(args, "tolerance", None)
    if tolerance is not None:
        out.append(("tolerance_m", tolerance / 100))
    return tuple(out)
