"""Many runs: every maze x seed x parameter combination, on a process pool or Dask.

A job is one ``run`` (the built-in mapping by default, or the firmware and files the
batch names) with parameter overrides given as dotted keys: ``robot.motor.speed_mismatch``
(RobotParams), ``controller.follower`` (MissionParams), ``mapping.objective``
(MappingParams), ``sim.max_time_s`` (SimParams). Each finished job is written at once to
``DIR/runs/<job id>.json``, so an interrupted batch loses nothing and ``resume`` runs only
what is missing (or crashed). A run that fails, raises or whose worker dies is a row with
its error, never a lost batch. The summary (``summary.csv``, ``summary.json``) and the
aggregate table (success rate per maze and per parameter value) are rebuilt from the run
files.
"""

from __future__ import annotations

import csv
import hashlib
import itertools
import json
import time
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from linefollow_sim.errors import ParamsError
from linefollow_sim.options import OVERRIDE_ROOTS, RunOptions

SUMMARY_FIELDS = (
    "job",
    "maze",
    "seed",
    "params",
    "status",
    "reason",
    "error",
    "explore_time_s",
    "fast_time_s",
    "map_correct",
    "path_optimal",
    "max_point_error_cm",
    "wall_time_s",
)


@dataclass(frozen=True)
class Job:
    """One run of a batch: the batch's base options with this maze, seed and overrides."""

    options: RunOptions

    @property
    def maze(self) -> str:
        return str(self.options.maze)

    @property
    def seed(self) -> int:
        return self.options.seed

    @property
    def overrides(self) -> tuple[tuple[str, Any], ...]:
        return self.options.overrides

    @property
    def ident(self) -> str:
        o = self.options
        files = [
            str(v) if v else ""
            for v in (o.robot_file, o.controller_file, o.calibration_file, o.firmware_params_file)
        ]
        key = json.dumps(
            [
                self.maze,
                self.seed,
                list(self.overrides),
                o.firmware,
                o.navigator,
                files,
                list(o.settings),
            ],
            sort_keys=True,
        )
        return hashlib.sha1(key.encode()).hexdigest()[:12]


def parse_value(text: str) -> Any:
    """A --set value: integer, number, true/false, or text."""
    low = text.strip().lower()
    if low in ("true", "false"):
        return low == "true"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text.strip()


def parse_sets(items: Iterable[str]) -> list[tuple[str, list[Any]]]:
    """``key=v1,v2`` items into (key, values); keys must start robot., controller. or mapping."""
    out = []
    for item in items:
        key, sep, values = item.partition("=")
        key = key.strip()
        if not sep or not values:
            raise ParamsError(f"--set {item!r}: expected key=value[,value...]")
        if key.split(".")[0] not in OVERRIDE_ROOTS:
            raise ParamsError(
                f"--set {key!r}: keys start with {', '.join(r + '.' for r in OVERRIDE_ROOTS)}"
            )
        out.append((key, [parse_value(v) for v in values.split(",")]))
    return out


def make_jobs(
    mazes: list[Path],
    seeds: int,
    sets: list[tuple[str, list[Any]]],
    base: RunOptions | None = None,
) -> list[Job]:
    """The full product of mazes, seeds 0..seeds-1 and every --set combination."""
    base = base or RunOptions(maze=Path("."))
    keys = [k for k, _ in sets]
    combos = list(itertools.product(*(v for _, v in sets))) or [()]
    return [
        Job(replace(base, maze=Path(maze), seed=seed, overrides=tuple(zip(keys, combo))))
        for maze in mazes
        for combo in combos
        for seed in range(seeds)
    ]


def expand_mazes(paths: list[Path]) -> list[Path]:
    """Maze files, and the *.toml files of directories, sorted."""
    out: list[Path] = []
    for p in paths:
        if p.is_dir():
            out += sorted(p.glob("*.toml"))
        elif p.exists():
            out.append(p)
        else:
            raise ParamsError(f"{p}: no such maze file or directory")
    if not out:
        raise ParamsError("no maze files given")
    return out


def run_job(job: Job) -> dict[str, Any]:
    """Run one job; always returns a summary row (errors included). Worker side."""
    from linefollow_sim.evaluation.report import build_report
    from linefollow_sim.options import build_spec
    from linefollow_sim.sim.loop import simulate

    row: dict[str, Any] = {
        "job": job.ident,
        "maze": job.maze,
        "seed": job.seed,
        "params": dict(job.overrides),
    }
    t0 = time.perf_counter()
    try:
        spec = build_spec(job.options)
        row["maze"] = spec.maze.name
        result = simulate(spec)
        report = build_report(result)
        truth = report.get("truth") or {}
        row.update(
            status=report["status"],
            reason=report["reason"],
            error="",
            explore_time_s=report["explore"]["sim_time_s"],
            fast_time_s=(report.get("fast_run") or {}).get("sim_time_s"),
            map_correct=truth.get("map_correct"),
            path_optimal=truth.get("path_optimal"),
            max_point_error_cm=truth.get("max_point_error_cm"),
        )
    except Exception as exc:  # a failed run is a row, never a lost batch
        row.update(
            status="error",
            reason="",
            error=f"{type(exc).__name__}: {exc}",
            trace=traceback.format_exc(limit=3),
        )
    row["wall_time_s"] = round(time.perf_counter() - t0, 3)
    return row


def _write_row(runs_dir: Path, row: dict[str, Any]) -> None:
    from linefollow_sim.evaluation.report import write_json

    write_json(runs_dir / f"{row['job']}.json", row)


def _done_rows(runs_dir: Path) -> dict[str, dict[str, Any]]:
    rows = {}
    for p in runs_dir.glob("*.json"):
        try:
            row = json.loads(p.read_text())
        except (OSError, json.JSONDecodeError):
            continue  # a half-written file: run it again
        rows[row["job"]] = row
    return rows


def run_batch(
    jobs: list[Job],
    out: Path,
    workers: int = 1,
    scheduler: str | None = None,
    resume: bool = False,
    progress: bool = True,
) -> list[dict[str, Any]]:
    """Run ``jobs`` (skipping finished ones with ``resume``); write the summaries."""
    runs_dir = out / "runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    done = _done_rows(runs_dir) if resume else {}
    todo = [j for j in jobs if j.ident not in done or done[j.ident]["status"] == "error"]
    bar = _progress(len(jobs), len(jobs) - len(todo), progress)

    def finished(row: dict[str, Any]) -> None:
        _write_row(runs_dir, row)
        bar(row)

    if scheduler:
        _run_dask(todo, scheduler, finished)
    elif workers > 1:
        _run_pool(todo, workers, finished)
    else:
        for job in todo:
            finished(run_job(job))
    rows_by_id = _done_rows(runs_dir)
    rows = [rows_by_id[j.ident] for j in jobs if j.ident in rows_by_id]
    write_summaries(out, rows)
    return rows


def _progress(total: int, already: int, show: bool) -> Callable[[dict[str, Any]], None]:
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency
        tqdm = None
    if not show or tqdm is None:
        return lambda row: None
    bar = tqdm(total=total, initial=already, unit="run", dynamic_ncols=True)

    def update(row: dict[str, Any]) -> None:
        bar.set_postfix_str(f"{row['maze']} seed {row['seed']}: {row['status']}")
        bar.update(1)
        if bar.n >= total:
            bar.close()

    return update


def _run_pool(jobs: list[Job], workers: int, finished: Callable[[dict[str, Any]], None]) -> None:
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool

    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(run_job, j): j for j in jobs}
        for fut in as_completed(futures):
            job = futures[fut]
            try:
                finished(fut.result())
            except BrokenProcessPool as exc:  # a worker died: this job's row says so
                finished(_crash_row(job, f"worker process died: {exc}"))


def _run_dask(jobs: list[Job], address: str, finished: Callable[[dict[str, Any]], None]) -> None:
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise ParamsError(
            "--scheduler needs dask's distributed package: pip install 'linefollow-sim[dask]'"
        ) from None
    try:
        client = Client(address, timeout=5)
    except (OSError, TimeoutError) as exc:
        raise ParamsError(
            f"--scheduler {address}: cannot reach the Dask scheduler ({exc})"
        ) from None
    with client:
        futures = client.map(run_job, jobs, pure=False)
        job_of = dict(zip(futures, jobs))
        for fut in as_completed(futures):
            try:
                finished(fut.result())
            except Exception as exc:  # worker lost, or the task itself killed
                finished(_crash_row(job_of[fut], f"{type(exc).__name__}: {exc}"))


def _crash_row(job: Job, error: str) -> dict[str, Any]:
    return {
        "job": job.ident,
        "maze": job.maze,
        "seed": job.seed,
        "params": dict(job.overrides),
        "status": "error",
        "reason": "",
        "error": error,
        "wall_time_s": None,
    }


def aggregate(rows: list[dict[str, Any]]) -> dict[str, dict[str, dict[str, float]]]:
    """Success rate (status ok) per maze and per value of every parameter."""
    groups: dict[str, dict[str, list[bool]]] = {"maze": {}}
    for row in rows:
        ok = row["status"] == "ok"
        groups["maze"].setdefault(row["maze"], []).append(ok)
        for key, value in row["params"].items():
            groups.setdefault(key, {}).setdefault(str(value), []).append(ok)
    return {
        name: {
            v: {"runs": len(oks), "success_rate": sum(oks) / len(oks)} for v, oks in vals.items()
        }
        for name, vals in groups.items()
    }


def format_aggregate(agg: dict[str, dict[str, dict[str, float]]]) -> str:
    lines = []
    for name, vals in agg.items():
        lines.append(f"{name}:")
        for value, stats in vals.items():
            lines.append(f"  {value:<32} {stats['success_rate'] * 100:6.1f} % of {stats['runs']}")
    return "\n".join(lines)


def write_summaries(out: Path, rows: list[dict[str, Any]]) -> None:
    from linefollow_sim.evaluation.report import write_json

    agg = aggregate(rows)
    write_json(out / "summary.json", {"runs": rows, "aggregate": agg})
    with open(out / "summary.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=SUMMARY_FIELDS, extrasaction="ignore")
        w.writeheader()
        for row in rows:
            w.writerow({**row, "params": json.dumps(row["params"], sort_keys=True)})
    (out / "aggregate.txt").write_text(format_aggregate(agg) + "\n")
