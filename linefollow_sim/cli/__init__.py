"""Command line: ``linefollow-sim SUBCOMMAND ...``, one module per group of subcommands.

Exit codes: 0 mission succeeded; 1 mission failed (the report says why); 2 bad input
(a message on stderr naming the file and the problem, never a traceback).
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import os
import sys
import warnings
from typing import NoReturn

from linefollow_sim import __version__
from linefollow_sim.cli import maze_tools, params_cmd, run, section_v, tools, track_io
from linefollow_sim.cli.common import EXIT_BAD_INPUT, EXIT_INTERRUPTED, EXIT_OK
from linefollow_sim.errors import InputError

COMMANDS = {
    "run": run.cmd_run,
    "rerun": run.cmd_rerun,
    "calibrate": section_v.cmd_calibrate,
    "distance-table": section_v.cmd_distance_table,
    "generate": tools.cmd_generate,
    "batch": tools.cmd_batch,
    "check": maze_tools.cmd_check,
    "show": maze_tools.cmd_show,
    "import": track_io.cmd_import,
    "export": track_io.cmd_export,
    "params": params_cmd.cmd_params,
}


def _version() -> str:
    from linefollow_sim.controller_build import controller_build
    from linefollow_sim.robot.world import chosen_tick_core

    try:
        core = chosen_tick_core()
    except InputError as exc:
        core = f"unusable: {exc}"
    return f"linefollow-sim {__version__} ({core} tick core, {controller_build()} controller)"


class _VersionAction(argparse.Action):
    """``--version``, worked out only when asked (it imports the physics to name the core)."""

    def __call__(self, parser, namespace, values, option_string=None):  # noqa: ANN001
        print(_version())
        parser.exit()


class _Parser(argparse.ArgumentParser):
    """A subcommand's usage error is its one line and where to read on: argparse would
    print the whole usage block first (19 lines for ``run``), the error under it."""

    every = True  # the top level with every command's parser (see parser())

    def error(self, message: str) -> NoReturn:
        if self._subparsers is not None:  # the top level: its usage names the commands
            if not self.every:
                self.usage = parser([]).format_usage().removeprefix("usage: ").rstrip()
            super().error(message)
        self.exit(2, f"{self.prog}: error: {message}\n(`{self.prog} --help` lists the options)\n")


# Each command's arguments, added to the parser by its module.
_ADD = {
    "run": run.add_run,
    "rerun": run.add_rerun,
    "calibrate": section_v.add_calibrate,
    "distance-table": section_v.add_distance_table,
    "generate": tools.add_generate,
    "batch": tools.add_batch,
    "check": maze_tools.add_check,
    "show": maze_tools.add_show,
    "import": track_io.add_import,
    "export": track_io.add_export,
    "params": params_cmd.add_params,
}


def parser(argv: list[str] | None = None) -> argparse.ArgumentParser:
    """The command line's parser. Given the arguments and their first names a command,
    only that command's arguments are added (all eleven cost a run 8 ms); otherwise
    (``--help``, ``--version``, a usage error) every command's."""
    p = _Parser(
        prog="linefollow-sim",
        description="Simulate a line-maze robot (Sakib et al.'s algorithms) in 2D physics.",
    )
    p.add_argument("--version", action=_VersionAction, nargs=0, help="show the version and exit")
    sub = p.add_subparsers(dest="command", required=True)
    first = argv[0] if argv else ""
    p.every = first not in _ADD
    for name in _ADD if p.every else (first,):
        _ADD[name](sub)
    return p


def _show_warning(
    message: Warning | str,
    category: type[Warning],
    filename: str,
    lineno: int,
    file: object = None,
    line: str | None = None,
) -> None:
    print(f"linefollow-sim: warning: {message}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    warnings.showwarning = _show_warning
    args = sys.argv[1:] if argv is None else argv
    return _dispatch(parser(args).parse_args(args))


def _dispatch(args: argparse.Namespace) -> int:
    try:
        return COMMANDS[args.command](args)
    except BrokenPipeError:  # `... | head`: the reader has what it wanted
        sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - for the interpreter's last flush
        return EXIT_OK
    except KeyboardInterrupt:
        print("linefollow-sim: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except InputError as exc:
        print(f"linefollow-sim: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as exc:
        print(f"linefollow-sim: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT


# Commands whose clean-up the interpreter's shutdown does (a worker pool's, a Dask
# cluster's atexit hooks): they end through sys.exit, the others without the shutdown.
_NORMAL_EXIT = frozenset({"batch"})


def _collect_less() -> None:
    """The collector tuned for a command's process: what the command line's imports
    made (numpy's, pymunk's and ours: modules, classes, functions, some 27,000 objects,
    alive to the end) frozen out of its sight, so no collection walks them again (OpenCV
    and networkx, imported later where a run needs them, stay in its view), and a young
    generation of 10,000 objects instead of 700: a run's loop makes no cyclic garbage
    (its frames and commands are freed by their counts), only the log's rows, which live
    until their chunk is packed. An 8x8 run's collections: 141 young, 13 middle and 1 full
    (32-58 ms) become 57 and 5 (20-28 ms)."""
    gc.freeze()
    gc.set_threshold(10_000, 10, 10)


def entry() -> None:
    """The ``linefollow-sim`` script: :func:`main`, then, once stdout and stderr are
    flushed, the process ends at once (``os._exit``, the exit status kept): the
    interpreter's shutdown (freeing every object, about 0.05 s) does nothing a run needs.
    Every file a command writes is closed before it returns."""
    warnings.showwarning = _show_warning
    argv = sys.argv[1:]
    args = parser(argv).parse_args(argv)  # --help, --version, a usage error: SystemExit
    _collect_less()
    code = _dispatch(args)
    if args.command in _NORMAL_EXIT:
        sys.exit(code)
    for stream in (sys.stdout, sys.stderr):
        # A closed pipe, a closed stream: nothing more can be said on it.
        with contextlib.suppress(OSError, ValueError):
            stream.flush()
    os._exit(code)
