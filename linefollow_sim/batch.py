"""Many runs: every maze x seed x parameter combination, on worker processes or Dask.

A job is one ``run`` (the built-in mapping by default, or the firmware and files the
batch names) with parameter overrides given as dotted keys: ``robot.motor.speed_mismatch``
(RobotParams), ``controller.follower`` (MissionParams), ``mapping.objective``
(MappingParams), ``sim.max_time_s`` (SimParams).

- Every job is built and checked before any runs: a bad key or value, a firmware that
  does not load, a maze that does not validate is an exit 2 naming it, not a row per job.
  Values are stored as the parameter holds them (``0`` and ``0.0`` of a float are one
  value); a job listed twice runs once.
- Jobs run in worker processes, even with one worker: a job that kills its process (a
  native crash) becomes its own row ("worker process died"), the batch goes on. A worker
  rasterises each maze once and keeps the floor for the jobs that follow on it.
- Each finished job is written at once to ``DIR/runs/<job id>.json`` (its row) and, with
  ``keep_reports``, ``DIR/reports/<job id>.json``; an interrupted batch loses nothing and
  ``resume`` runs only what is missing (or crashed). The summary (``summary.csv``,
  ``summary.json``) and the aggregate table (success rate per maze and per parameter
  value) are rebuilt from the run files, after every batch and after an interruption.
"""

from __future__ import annotations

import csv
import hashlib
import importlib
import itertools
import json
import math
import time
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from linefollow_sim.errors import InputError, ParamsError
from linefollow_sim.options import OVERRIDE_ROOTS, RunOptions
from linefollow_sim.spec import BUILTIN, DEFAULT_TICK_BUDGET_S, SimParams

MAX_JOBS = 100_000  # a day of one-second runs on one core: more is a typo (--seeds 1e9)

SUMMARY_FIELDS = (
    "job",
    "maze",
    "maze_name",
    "seed",
    "params",
    "status",
    "reason",
    "error",
    "sim_time_s",
    "explore_time_s",
    "fast_time_s",
    "explore_distance_cm",
    "fast_distance_cm",
    "points_mapped",
    "map_correct",
    "path_optimal",
    "max_point_error_cm",
    "best_lap_s",
    "off_track_s",
    "wall_time_s",
)


@dataclass(frozen=True)
class Job:
    """One run of a batch: the batch's base options with this maze, seed and overrides."""

    options: RunOptions
    labels: tuple[
        tuple[str, str], ...
    ] = ()  # swept choices that are not parameters: robot, firmware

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
            ]
            + ([list(self.labels)] if self.labels else [])
            + (
                [o.isolation, o.tick_budget_s]
                if (o.isolation, o.tick_budget_s) != ("auto", DEFAULT_TICK_BUDGET_S)
                else []
            )
            # Only a batch's own time limit (--max-time) is named: older ids stay as they were.
            + ([o.sim.max_time_s] if o.sim != SimParams() else []),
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
    """``key=v1,v2`` items into (key, values); keys start robot., controller., mapping.
    or sim.; a key given twice is an error."""
    out: list[tuple[str, list[Any]]] = []
    for item in items:
        key, sep, values = item.partition("=")
        key = key.strip()
        if not sep or not values:
            raise ParamsError(f"--set {item!r}: expected key=value[,value...]")
        if key.split(".")[0] not in OVERRIDE_ROOTS or "." not in key:
            raise ParamsError(
                f"--set {key!r}: keys start with {', '.join(r + '.' for r in OVERRIDE_ROOTS)}"
            )
        if any(k == key for k, _ in out):
            raise ParamsError(f"--set {key!r} is given twice; list all its values in one --set")
        out.append((key, [parse_value(v) for v in values.split(",")]))
    return out


def canonical_value(key: str, value: Any) -> Any:
    """The value as the parameter holds it (``0`` for a float field is ``0.0``); a bad key
    or value is a ParamsError naming it."""
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.robot.params import RobotParams
    from linefollow_sim.spec import SimParams
    from linefollow_sim.toml_params import replace_path

    head, _, rest = key.partition(".")
    if head == "maze":
        from linefollow_sim.toml_params import from_mapping
        from linefollow_sim.track.defects import FloorImperfections

        table, _, name = rest.partition(".")
        if table != "imperfections" or not name:
            raise ParamsError(f"--set {key}: only maze.imperfections.KEY can be swept")
        try:
            return getattr(
                from_mapping(FloorImperfections, {name: value}, "--set", "maze.imperfections"), name
            )
        except ParamsError as exc:
            raise ParamsError(f"--set {key}={value!r}: {exc}") from None
    root: Any = {"robot": RobotParams, "sim": SimParams}.get(head, MissionParams)()
    path = key if head == "mapping" else rest
    try:
        changed = replace_path(root, path, value)
    except ParamsError as exc:
        raise ParamsError(f"--set {key}={value!r}: {exc}") from None
    for part in path.split("."):
        changed = getattr(changed, part)
    return changed


def make_jobs(
    mazes: list[Path],
    seeds: int,
    sets: list[tuple[str, list[Any]]],
    base: RunOptions | None = None,
    labels: tuple[tuple[str, str], ...] = (),
) -> list[Job]:
    """The product of mazes, seeds 0..seeds-1 and every --set combination, each job once,
    values as the parameters hold them."""
    base = base or RunOptions(maze=Path("."))
    keys = [k for k, _ in sets]
    values = []
    for key, vals in sets:
        canonical: list[Any] = []
        for v in vals:
            c = canonical_value(key, v)
            if c not in canonical:
                canonical.append(c)
        values.append(canonical)
    combos = math.prod(len(v) for v in values)
    check_job_count(
        len(mazes) * combos * seeds,
        f"{len(mazes)} maze(s) x {combos} --set combination(s) x {seeds} seed(s)",
    )
    jobs: list[Job] = []
    seen: set[str] = set()
    for maze in mazes:
        for combo in itertools.product(*values):
            for seed in range(seeds):
                job = Job(
                    replace(base, maze=Path(maze), seed=seed, overrides=tuple(zip(keys, combo))),
                    labels,
                )
                if job.ident not in seen:
                    seen.add(job.ident)
                    jobs.append(job)
    return jobs


def check_job_count(count: int, what: str) -> None:
    """Refuse, before listing them, more than ``MAX_JOBS`` jobs (naming the count)."""
    if count > MAX_JOBS:
        raise ParamsError(
            f"batch: {count:,} jobs ({what}), more than {MAX_JOBS:,}; "
            "fewer seeds or values, or split the batch"
        )


def check_jobs(jobs: list[Job]) -> None:
    """Build every job's spec before anything runs: the first bad one is a ParamsError.
    Jobs that differ only by seed are checked once (a seed makes no spec invalid)."""
    from linefollow_sim.options import build_spec
    from linefollow_sim.track import load_maze

    mazes = {}
    checked: set[RunOptions] = set()
    for job in jobs:
        unseeded = replace(job.options, seed=0)
        if unseeded in checked:
            continue
        checked.add(unseeded)
        if job.maze not in mazes:
            mazes[job.maze] = load_maze(job.maze)
        try:
            build_spec(replace(job.options, maze=mazes[job.maze]))
        except InputError as exc:
            raise type(exc)(f"batch job {job.maze} seed {job.seed}: {exc}") from None


def expand_mazes(paths: list[Path]) -> list[Path]:
    """Maze files, and the *.toml files of directories, sorted; each file once."""
    out: list[Path] = []
    for p in paths:
        if p.is_dir():
            found = sorted(p.glob("*.toml"))
        elif p.exists():
            found = [p]
        else:
            raise ParamsError(f"{p}: no such maze file or directory")
        out += [f for f in found if f not in out]
    if not out:
        raise ParamsError("no maze files given")
    return out


class FloorCache:
    """A worker's floors, one per maze, each with its sensors' blur (the raster and the
    blur are the costly part of a short run's start, and the same for every job on the
    maze): built on first use, kept for the jobs that follow, the oldest let go beyond
    ``size`` floors or ``max_mb`` of them (a large maze's blur is 4 bytes a pixel). Also
    the maze files as loaded (:meth:`options`), ``size`` of them."""

    def __init__(self, size: int = 16, max_mb: float = 600.0) -> None:
        self.size = size
        self.max_mb = max_mb
        self._floors: dict[tuple[str, float], Any] = {}
        self._mazes: dict[tuple[str, int, int], Any] = {}

    def options(self, options: RunOptions) -> RunOptions:
        """``options`` with its maze file loaded, once per file for all its jobs (a file
        changed since is loaded again): an image track's decoding and a maze's checks
        are the same for each job on it."""
        if not isinstance(options.maze, Path):
            return options
        from linefollow_sim.track import load_maze

        try:
            st = options.maze.stat()
        except OSError:
            return options  # the run's own load names the file
        key = (str(options.maze), st.st_mtime_ns, st.st_size)
        maze = self._mazes.get(key)
        if maze is None:
            if len(self._mazes) >= self.size:
                self._mazes.pop(next(iter(self._mazes)))
            maze = self._mazes[key] = load_maze(options.maze)
        return replace(options, maze=maze)

    def floor(self, spec: Any) -> Any:
        from linefollow_sim.track.raster import kept, rasterise

        key = (json.dumps(spec.maze.data, sort_keys=True), spec.sim.raster_resolution_m)
        floor = self._floors.pop(key, None)
        if floor is None:
            floor = kept(
                rasterise(spec.maze, spec.sim.raster_resolution_m, max_mb=spec.sim.max_raster_mb)
            )
        need_mb = floor.coverage.nbytes * 5 / 1e6  # with the float32 blur its run makes
        while self._floors and (
            len(self._floors) >= self.size or self.held_mb() + need_mb > self.max_mb
        ):
            self._floors.pop(next(iter(self._floors)))
        self._floors[key] = floor  # the most recently used last
        return floor

    def held_mb(self) -> float:
        return sum(f.nbytes for f in self._floors.values()) / 1e6


_WORKER_FLOORS: FloorCache | None = None  # this worker process's floors (see FloorCache)


def run_job(
    job: Job, keep_report: bool = False, keep_png: bool = False, keep_html: bool = False
) -> dict[str, Any]:
    """Run one job; always returns a summary row (errors included). Worker side.

    ``keep_report`` / ``keep_png`` / ``keep_html``: the row also carries the run's report /
    its picture (PNG bytes) / its viewer page (UTF-8 bytes), which the parent writes to
    DIR/reports/, DIR/pngs/ and DIR/html/.
    """
    global _WORKER_FLOORS
    from linefollow_sim.evaluation.report import build_report
    from linefollow_sim.options import build_spec
    from linefollow_sim.sim.loop import simulate

    row = _base_row(job)
    t0 = time.perf_counter()
    try:
        if _WORKER_FLOORS is None:
            _WORKER_FLOORS = FloorCache()
        spec = build_spec(_WORKER_FLOORS.options(job.options))
        row["maze_name"] = spec.maze.name
        result = simulate(spec, floor=_WORKER_FLOORS.floor(spec))
        report = build_report(result)
        truth = report.get("truth") or {}
        fast = report.get("fast_run") or {}
        row.update(
            status=report["status"],
            reason=report["reason"],
            error="",
            sim_time_s=report["sim_time_s"],
            explore_time_s=report["explore"]["sim_time_s"],
            fast_time_s=fast.get("sim_time_s"),
            explore_distance_cm=report["explore"]["distance_cm"],
            fast_distance_cm=fast.get("distance_cm"),
            points_mapped=len((report.get("map") or {}).get("points", [])) or None,
            map_correct=truth.get("map_correct"),
            path_optimal=truth.get("path_optimal"),
            max_point_error_cm=truth.get("max_point_error_cm"),
            best_lap_s=(report.get("race") or {}).get("best_lap_s"),
            off_track_s=(report.get("race") or {}).get("off_track_s"),
        )
        if keep_report:
            json.dumps(report, allow_nan=False)  # strict JSON, or this row is an error
            row["report"] = report
        if keep_png:
            from linefollow_sim.render.png import run_png_bytes, run_title

            row["png"] = run_png_bytes(
                spec.maze, result.floor, result.log, run_title(report), report
            )
        if keep_html:
            from linefollow_sim.render.html import run_html

            row["html"] = run_html(spec.maze, result.floor, result.log, report).encode("utf-8")
    except Exception as exc:  # a failed run is a row, never a lost batch
        row.update(
            status="error",
            reason="",
            error=f"{type(exc).__name__}: {exc}",
            trace=traceback.format_exc(limit=3),
        )
    row["wall_time_s"] = round(time.perf_counter() - t0, 3)
    return row


def run_jobs(
    jobs: list[Job], keep_report: bool = False, keep_png: bool = False, keep_html: bool = False
) -> list[dict[str, Any]]:
    """:func:`run_job` for each of ``jobs`` in turn, in one worker (see :func:`_tasks`)."""
    return [run_job(job, keep_report, keep_png, keep_html) for job in jobs]


def _tasks(jobs: list[Job], workers: int) -> list[list[Job]]:
    """The jobs as a pool's tasks: consecutive jobs on one maze go together (up to a
    quarter of a worker's share, so the workers still finish close together), so one
    worker builds that maze's floor and keeps it for all of them; one job at a time, each
    maze's floor was built by every worker that happened to draw one of its jobs."""
    size = max(1, math.ceil(len(jobs) / (4 * max(1, workers))))
    tasks: list[list[Job]] = []
    for job in jobs:
        if tasks and tasks[-1][0].maze == job.maze and len(tasks[-1]) < size:
            tasks[-1].append(job)
        else:
            tasks.append([job])
    return tasks


def _preload(jobs: list[Job]) -> None:
    """The run's modules imported here, once: workers forked from this process start
    with them (their pages shared), where fork is the start method. OpenCV blurs every
    graph floor; networkx grades the built-in firmware's maps (0.4 G instructions, each
    worker's own import otherwise)."""
    for name in ("linefollow_sim.sim.loop", "linefollow_sim.evaluation.report", "cv2"):
        importlib.import_module(name)
    if any(job.options.firmware == BUILTIN for job in jobs):
        importlib.import_module("networkx")


def _write_row(out: Path, row: dict[str, Any]) -> dict[str, Any]:
    """Write a finished job's files; returns its row as DIR/runs/<job>.json reads back."""
    from linefollow_sim.evaluation.report import write_json

    report = row.pop("report", None)
    if report is not None:
        write_json(out / "reports" / f"{row['job']}.json", report)
    png = row.pop("png", None)
    if png is not None:
        (out / "pngs").mkdir(parents=True, exist_ok=True)
        (out / "pngs" / f"{row['job']}.png").write_bytes(png)
    page = row.pop("html", None)
    if page is not None:
        (out / "html").mkdir(parents=True, exist_ok=True)
        (out / "html" / f"{row['job']}.html").write_bytes(page)
    write_json(out / "runs" / f"{row['job']}.json", row)
    return json.loads(json.dumps(row, allow_nan=False))  # tuples as lists, as in the file


def _done_rows(runs_dir: Path) -> dict[str, dict[str, Any]]:
    """The rows in DIR/runs; a file that is not one (half-written, edited, foreign) is
    skipped, and its job runs again."""
    from linefollow_sim.input_limits import loads_strict_json, read_regular_file

    rows = {}
    for p in runs_dir.glob("*.json"):
        try:
            row = loads_strict_json(
                read_regular_file(p, 10_000_000, ParamsError).decode("utf-8"), str(p), ParamsError
            )
        except (ParamsError, UnicodeDecodeError):
            continue
        if (
            isinstance(row, dict)
            and row.get("job") == p.stem
            and isinstance(row.get("status"), str)
            and isinstance(row.get("maze"), str)
            and isinstance(row.get("params"), dict)
        ):
            rows[p.stem] = row
    return rows


def run_batch(
    jobs: list[Job],
    out: Path,
    workers: int = 1,
    scheduler: str | None = None,
    resume: bool = False,
    progress: bool = True,
    keep_reports: bool = False,
    keep_pngs: bool = False,
    keep_html: bool = False,
) -> list[dict[str, Any]]:
    """Run ``jobs`` (skipping finished ones with ``resume``); write the summaries, also
    when interrupted (Ctrl-C then propagates)."""
    runs_dir = out / "runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    done = _done_rows(runs_dir) if resume else {}
    todo = [j for j in jobs if j.ident not in done or done[j.ident]["status"] == "error"]
    bar = _progress(len(jobs), len(jobs) - len(todo), progress)

    by_id = {j.ident: j for j in todo}

    # Every row as its file holds it (the summaries are built from these, not re-read).
    rows_by_id = dict(done)

    def finished(row: dict[str, Any]) -> None:
        try:
            rows_by_id[row["job"]] = _write_row(out, row)
        except (ValueError, TypeError) as exc:  # not strict JSON (NaN): an error row
            row = _crash_row(by_id[row["job"]], f"the run's row or report is not JSON: {exc}")
            rows_by_id[row["job"]] = _write_row(out, row)
        bar(row)

    try:
        if scheduler:
            _run_dask(todo, scheduler, finished, (keep_reports, keep_pngs, keep_html))
        else:
            _run_pool(todo, workers, finished, (keep_reports, keep_pngs, keep_html))
    finally:
        if any(j.ident not in rows_by_id for j in jobs):  # interrupted: what the folder has
            for ident, row in _done_rows(runs_dir).items():
                rows_by_id.setdefault(ident, row)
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
        bar.set_postfix_str(f"{Path(row['maze']).stem} seed {row['seed']}: {row['status']}")
        bar.update(1)
        if bar.n >= total:
            bar.close()

    return update


def _run_pool(
    jobs: list[Job],
    workers: int,
    finished: Callable[[dict[str, Any]], None],
    keep: tuple[bool, bool, bool],
) -> None:
    """Worker processes, at most ``workers`` jobs in flight. When a worker dies, the jobs
    that were in flight are run again one at a time, each alone in a fresh process: the
    one that kills its process gets the crash row, the others their results."""
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool

    _preload(jobs)
    pending = _tasks(jobs, workers)
    suspects: list[Job] = []
    while pending or suspects:
        if suspects:
            job = suspects.pop(0)
            with ProcessPoolExecutor(max_workers=1) as alone:
                try:
                    finished(alone.submit(run_job, job, *keep).result())
                except BrokenProcessPool:
                    finished(_crash_row(job, "worker process died (a native crash in this run)"))
            continue
        with ProcessPoolExecutor(max_workers=workers) as pool:
            flying: dict[Any, list[Job]] = {}
            try:
                while pending or flying:
                    while pending and len(flying) < workers:
                        task = pending.pop(0)
                        flying[pool.submit(run_jobs, task, *keep)] = task
                    done, _ = wait(flying, return_when=FIRST_COMPLETED)
                    for fut in done:
                        rows = fut.result()  # BrokenProcessPool when a worker died
                        del flying[fut]
                        for row in rows:
                            finished(row)
            except BrokenProcessPool:
                suspects = [job for task in flying.values() for job in task]


def _run_dask(
    jobs: list[Job],
    address: str,
    finished: Callable[[dict[str, Any]], None],
    keep: tuple[bool, bool, bool],
) -> None:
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
        futures = client.map(
            run_job, jobs, keep_report=keep[0], keep_png=keep[1], keep_html=keep[2], pure=False
        )
        job_of = dict(zip(futures, jobs))
        for fut in as_completed(futures):
            try:
                finished(fut.result())
            except Exception as exc:  # worker lost, or the task itself killed
                finished(_crash_row(job_of[fut], f"{type(exc).__name__}: {exc}"))


def _base_row(job: Job) -> dict[str, Any]:
    """What every row says, a crashed job's too: its maze, seed, labels (robot, firmware)
    and swept parameters."""
    return {
        "job": job.ident,
        "maze": job.maze,
        "seed": job.seed,
        "params": {**dict(job.labels), **dict(job.overrides)},
    }


def _crash_row(job: Job, error: str) -> dict[str, Any]:
    return {
        **_base_row(job),
        "status": "error",
        "reason": "",
        "error": error,
        "wall_time_s": None,
    }


def aggregate(rows: list[dict[str, Any]]) -> dict[str, dict[str, dict[str, float]]]:
    """Success rate (status ok) per maze file and per value of every parameter."""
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
