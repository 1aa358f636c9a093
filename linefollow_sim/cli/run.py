"""``run``: one mission on a maze; ``rerun``: a report's run again, from its spec."""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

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
from linefollow_sim.errors import InputError, ParamsError
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.options import RunOptions, build_spec
from linefollow_sim.render.outputs import write_outputs
from linefollow_sim.sim.loop import RunResult, simulate
from linefollow_sim.spec import RunSpec, SimParams


def _add_output_options(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("outputs")
    g.add_argument("--out", type=Path, required=True, help="output folder")
    g.add_argument("--no-png", action="store_true", help="do not draw run.png")
    g.add_argument(
        "--quiet", action="store_true", help="no progress line (there is none off a terminal)"
    )
    g.add_argument("--video", action="store_true", help="also film the run: DIR/run.mp4 (H.264)")
    g.add_argument(
        "--html",
        action="store_true",
        help="also write DIR/run.html: an interactive replay of the run in one file",
    )
    g.add_argument(
        "--video-speed",
        type=bounded_float(0.1, 1000.0, "--video-speed"),
        default=4.0,
        help="simulated seconds per video second",
    )
    g.add_argument(
        "--plots",
        action="store_true",
        help="also draw DIR/segments.png (and .svg): each estimator's error on every segment",
    )
    g.add_argument(
        "--telemetry",
        action="store_true",
        help="also write DIR/telemetry.csv (true and estimated pose, sensors, duties)",
    )
    g.add_argument(
        "--telemetry-every",
        type=positive_int,
        default=1,
        help="telemetry: one row every K control ticks",
    )
    g.add_argument(
        "--table",
        action="store_true",
        help="mapping: print the Point/Type/Explored/Coordinate arrays (Fig. 3)",
    )


def add_run(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "run",
        help="simulate one mission on a maze file and write its report",
        formatter_class=HelpFormatter,
    )
    p.add_argument("maze", type=Path, help="maze file (TOML, cm)")
    p.add_argument("--seed", type=seed, default=0, help="seed of the run's random generator")
    p.add_argument(
        "--max-time",
        type=bounded_float(0.01, 1e6, "--max-time"),
        default=SimParams().max_time_s,
        help="simulated-time limit, s: a run still going then ends with status timeout",
    )
    p.add_argument(
        "--set",
        dest="sets",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="set one parameter, e.g. robot.motor.speed_mismatch=0.08 (robot.*, controller.*, "
        "mapping.*, sim.*, maze.imperfections.*; repeat for more; batch sweeps lists)",
    )
    add_robot_options(p)
    add_builtin_options(p)
    add_firmware_options(p)
    _add_output_options(p)


def _overrides(items: list[str]) -> tuple[tuple[str, object], ...]:
    """``--set KEY=VALUE`` items as the run's dotted overrides, one value each, checked as
    batch checks its sweeps (a bad key or value names it)."""
    if not items:
        return ()
    from linefollow_sim.batch import canonical_value, parse_sets

    out = []
    for key, values in parse_sets(items):
        if len(values) != 1:
            raise ParamsError(f"--set {key}: run takes one value (batch sweeps a list)")
        out.append((key, canonical_value(key, values[0])))
    return tuple(out)


def add_rerun(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "rerun",
        help="run a report's run again from the spec it carries (bit for bit)",
        formatter_class=HelpFormatter,
    )
    p.add_argument("report", type=Path, help="a report.json written by run, rerun or batch")
    p.add_argument(
        "--allow-changed",
        action="store_true",
        help="run even if a file the run read (firmware, image, maze, robot...) has changed "
        "since; the report then lists them (rerun.changed_inputs)",
    )
    _add_output_options(p)


def options_from_args(args: argparse.Namespace) -> RunOptions:
    sim = SimParams(max_time_s=args.max_time)
    if args.telemetry:
        try:
            sim = replace(sim, log_period_s=sim.control_period_s * args.telemetry_every)
        except ValueError as exc:  # one row every K ticks: at most the log's longest period
            raise ParamsError(f"--telemetry-every {args.telemetry_every}: {exc}") from None
    return RunOptions(
        maze=args.maze,
        seed=args.seed,
        robot_file=args.robot,
        controller_file=args.controller,
        calibration_file=args.calibration,
        firmware=args.firmware,
        firmware_params_file=args.firmware_params,
        navigator=args.navigator,
        isolation="in-process" if args.in_process else "auto",
        tick_budget_s=args.tick_budget_ms / 1000,
        settings=builtin_settings(args),
        overrides=_overrides(getattr(args, "sets", [])),
        sim=sim,
    )


MAX_VIDEO_FRAMES = 30_000  # 25 minutes of film at 20 fps


def check_outputs(args: argparse.Namespace, max_time_s: float) -> None:
    """Find problems with the output folder and the film before simulating, not after."""
    out: Path = args.out
    if out.exists() and not out.is_dir():
        raise ParamsError(f"--out {out}: exists and is not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".linefollow-write-test"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise ParamsError(f"--out {out}: cannot write there ({exc.strerror or exc})") from None
    if args.video:
        frames = max_time_s / args.video_speed * 20
        if frames > MAX_VIDEO_FRAMES:
            raise ParamsError(
                f"--video-speed {args.video_speed:g}: a run of up to {max_time_s:g} s would be "
                f"{frames:,.0f} frames (at most {MAX_VIDEO_FRAMES:,}); raise --video-speed or "
                "lower --max-time"
            )


def write_run_outputs(result: RunResult, report: dict[str, Any], args: argparse.Namespace) -> None:
    """The files the flags ask for (see :func:`linefollow_sim.render.outputs.write_outputs`),
    then the Fig. 3 table if asked."""
    write_outputs(
        result,
        args.out,
        png=not args.no_png,
        video=args.video,
        html=args.html,
        telemetry=args.telemetry,
        plots=args.plots,
        report=report,
        video_speed=args.video_speed,
    )
    if args.table and "mapping" in report:
        from linefollow_sim.evaluation.map_grading import fig3_table

        print(fig3_table(report["mapping"]))


def summary_line(report: dict[str, Any], out: Path) -> str:
    """One line with the competition's numbers, or where and why the run failed."""
    parts = [f"{report['maze']}: {report['status']}"]
    if report["reason"]:
        parts[0] += f" ({report['reason']})"
    if report["status"] != "ok":
        end = report["end"]
        where = f"ended {end['t_s']:.1f} s in, {end['stage']} stage, at ({end['x_cm']:.1f}, "
        where += f"{end['y_cm']:.1f}) cm"
        if end["edge"]:
            a, b = end["edge"]
            where += f" on edge {a}-{b} ({end['off_line_cm']:.1f} cm off its line)"
        parts.append(where)
    ex = report["explore"]
    # The report's "explore" stage is the whole run for a race or a follow: say which.
    label = {"race": "run", "follow": "follow"}.get(report.get("algorithm", ""), "explore")
    stages = [f"{label} {ex['sim_time_s']:.1f} s {ex['distance_cm']:.0f} cm"]
    fast = report.get("fast_run")
    if fast:
        stages.append(f"fast run {fast['sim_time_s']:.1f} s {fast['distance_cm']:.0f} cm")
    parts.append(", ".join(stages))
    if report.get("map"):
        parts.append(f"{len(report['map']['points'])} points mapped")
    plan = report.get("plan")
    if plan and plan.get("path"):
        # The robot's point numbers, named as the maze names the points they matched.
        names = (report.get("truth") or {}).get("matches", {})
        path = "-".join(str(names.get(str(p), p)) for p in plan["path"])
        parts.append(f"plan {path} {plan['length_cm']:.0f} cm")
    race = report.get("race")
    if race:
        laps = ", ".join(f"{v:.2f}" for v in race["lap_times_s"])
        times = f" ({laps} s)" if laps else ""
        best = f", best {race['best_lap_s']:.2f} s" if race["best_lap_s"] is not None else ""
        limit = race.get("limit")
        if limit and race["best_lap_s"] is not None:
            ratio = race["best_lap_s"] / limit["limit_lap_s"]
            best += f" ({ratio:.2f} x the limit of {limit['limit_lap_s']:.2f} s)"
        parts.append(
            f"race: {race['laps_done']} of {race['laps']} laps{times}{best}, "
            f"{race['off_track_s']:.2f} s with no sensor over the tape"
        )
    off = report.get("off_line")
    if off is not None:
        parts.append(f"off the line {off['time_s']:.2f} s, {off['distance_cm']:.0f} cm")
    score = report.get("score")
    if score:
        parts.append(
            f"score {score['fast_run_s']:.2f} s ({score['with_search_s']:.2f} s with explore / 30)"
        )
    parts.append(
        f"{report['sim_time_s']:.2f} s simulated in {report['wall_time_s']:.2f} s; "
        f"report in {out / 'report.json'}"
    )
    return "; ".join(parts)


class ProgressLine:
    """A one-line progress display on a terminal: stage, simulated time, points mapped,
    real-time factor; redrawn at most five times a second, cleared at the end."""

    def __init__(self, stream: Any, max_time_s: float) -> None:
        self.stream = stream
        self.max_time_s = max_time_s
        self._t0 = time.perf_counter()
        self._last = 0.0
        self._shown = False

    def __call__(self, t_s: float, stage: str, firmware: Any) -> None:  # firmware: its link
        now = time.perf_counter()
        if now - self._last < 0.2:
            return
        self._last = now
        wall = max(now - self._t0, 1e-9)
        text = f"  {stage}: {t_s:7.1f} s simulated (limit {self.max_time_s:g} s)"
        points = firmware.points_mapped()
        if points is not None:
            text += f", {points} points mapped"
        text += f", {t_s / wall:.0f}x real time"
        self.stream.write("\r" + text + " " * 4)
        self.stream.flush()
        self._shown = True

    def close(self) -> None:
        if self._shown:
            self.stream.write("\r" + " " * 100 + "\r")
            self.stream.flush()


def _finish(spec: RunSpec, args: argparse.Namespace, extra: dict[str, Any] | None = None) -> int:
    check_outputs(args, spec.sim.max_time_s)
    progress = None
    if not getattr(args, "quiet", False) and sys.stderr.isatty():
        progress = ProgressLine(sys.stderr, spec.sim.max_time_s)
    try:
        result = simulate(spec, progress=progress)
    finally:
        if progress is not None:
            progress.close()
    report = build_report(result)
    report.update(extra or {})
    write_run_outputs(result, report, args)
    print(summary_line(report, args.out))
    output = report.get("firmware_output")
    if output and not getattr(args, "quiet", False):
        print(firmware_output_text(output), file=sys.stderr)
    return EXIT_OK if result.status == "ok" else EXIT_FAILED


SHOWN_OUTPUT_LINES = 40


def firmware_output_text(output: dict[str, Any]) -> str:
    """A firmware's own output (its print, in its own process) for the terminal: the
    last ``SHOWN_OUTPUT_LINES`` lines, headed by how much there was and where the rest is."""
    lines = output["tail"].splitlines()
    shown = lines[-SHOWN_OUTPUT_LINES:]
    more = len(lines) - len(shown)
    kept = " (the last 8 KB in the report's firmware_output)" if output["bytes"] > 8192 else ""
    head = f"firmware output, {output['bytes']} bytes{kept}"
    head += f"; its last {len(shown)} lines:" if more or kept else ":"
    return "\n".join([head, *("  " + line for line in shown)])


def cmd_run(args: argparse.Namespace) -> int:
    return _finish(build_spec(options_from_args(args)), args)


def cmd_rerun(args: argparse.Namespace) -> int:
    try:
        spec, extra = _rerun_spec(args.report, args.allow_changed)
        return _finish(spec, args, extra)
    except InputError as exc:  # the report is the input: every refusal names it
        if str(args.report) in str(exc):
            raise
        raise type(exc)(f"{args.report}: {exc}") from None


def _rerun_spec(path: Path, allow_changed: bool) -> tuple[RunSpec, dict[str, Any] | None]:
    """The spec a report carries, checked, and what the rerun's report must add."""
    from linefollow_sim.inputs import changed, current, describe_changes, inputs_from_list
    from linefollow_sim.options import check_algorithm_fits
    from linefollow_sim.report_input import check_spec_dict, load_report
    from linefollow_sim.spec import SPEC_VERSION

    data = load_report(path)
    check_spec_dict(data["spec"], str(path), SPEC_VERSION)
    # The files the run read, before anything reads them again (the image, the firmware).
    changes = changed(inputs_from_list(data["spec"].get("inputs"), str(path)))
    if changes and not allow_changed:
        raise ParamsError(describe_changes(changes, str(path)))
    spec = RunSpec.from_dict(data["spec"], str(path))
    check_algorithm_fits(spec.maze, spec.firmware)
    if not changes:
        return spec, None
    # --allow-changed: the report says this is not the run it came from.
    spec = spec.replace(inputs=current(spec.inputs))
    return spec, {"rerun": {"report": str(path), "changed_inputs": changes}}
