"""Benchmarks: figures printed, never asserted in tests (machines here are shared and noisy).

    python scripts/bench.py [--only rtf,batch,scaling] [--quick]

- ``rtf``: real-time factor (simulated seconds per wall second) of whole runs, 1 ms physics
  step and 500 Hz control, on ``corners.toml`` and a generated mapping run.
- ``batch``: batch throughput (robot-seconds per wall second) with 1 and 2 workers.
- ``scaling``: mapping runs on generated mazes of about 10, 30, 100 and 300 junctions, each
  in a fresh process: wall time, steps per second, peak memory (max RSS), raster size.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SIZES = {10: (5, 5, 0.3), 30: (8, 8, 0.3), 100: (14, 14, 0.35), 300: (24, 24, 0.35)}

_CHILD = r"""
import json, resource, sys, time
from linefollow_sim.maze.generate import generate, junction_count
from linefollow_sim.floor import rasterise
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import RunSpec
cols, rows, loops = (float(v) for v in sys.argv[1:4])
maze = generate(int(cols), int(rows), loops, 1)
t0 = time.perf_counter()
floor = rasterise(maze)
result = simulate(RunSpec(maze, seed=1), floor=floor)
wall = time.perf_counter() - t0
print(json.dumps({
    "junctions": junction_count(maze), "points": len(maze.points), "status": result.status,
    "sim_s": result.sim_time_s, "wall_s": wall, "steps_per_s": result.steps / wall,
    "raster_mpx": floor.coverage.size / 1e6,
    "max_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
}))
"""


def bench_rtf(repeat: int) -> None:
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.floor import rasterise
    from linefollow_sim.maze import load_maze
    from linefollow_sim.maze.generate import generate
    from linefollow_sim.sim.loop import simulate
    from linefollow_sim.spec import FirmwareSpec, RunSpec

    cases = [
        ("corners.toml, bang-bang", load_maze(ROOT / "mazes" / "corners.toml"), "bangbang"),
        ("corners.toml, pid", load_maze(ROOT / "mazes" / "corners.toml"), "pid"),
        ("generated 7x7 mapping, pid", generate(7, 7, 0.3, 1), "pid"),
    ]
    print("== real-time factor (1 ms physics step, 2 ms control) ==")
    for name, maze, follower in cases:
        floor = rasterise(maze)
        best = 0.0
        for seed in range(repeat):
            t0 = time.perf_counter()
            spec = RunSpec(maze, firmware=FirmwareSpec(params=MissionParams(follower=follower)))
            r = simulate(spec.replace(seed=seed), floor=floor)
            wall = time.perf_counter() - t0
            best = max(best, r.sim_time_s / wall)
        print(
            f"{name:<30} {r.sim_time_s:7.1f} s simulated: best {best:5.0f}x real time "
            f"({best:.0f} k physics steps/s)"
        )


def bench_batch(jobs_per_run: int) -> None:
    from linefollow_sim import batch

    mazes = [ROOT / "mazes" / "paper_fig2.toml", ROOT / "mazes" / "tree_goal_deep.toml"]
    jobs = batch.make_jobs(mazes, jobs_per_run, [])
    print("== batch throughput ==")
    rates = {}
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            rows = batch.run_batch(jobs, Path(tmp), workers=workers, progress=False)
            wall = time.perf_counter() - t0
        robot_s = sum((r.get("explore_time_s") or 0) + (r.get("fast_time_s") or 0) for r in rows)
        rates[workers] = robot_s / wall
        print(
            f"{workers} worker(s): {len(rows)} runs, {robot_s:.0f} robot-s in {wall:.1f} s "
            f"-> {rates[workers]:.0f} robot-seconds per wall second"
        )
    print(f"2 workers / 1 worker: {rates[2] / rates[1]:.2f}x")


def bench_scaling(quick: bool) -> None:
    print("== scaling with maze size (mapping, one fresh process each) ==")
    print(
        f"{'target':>6} {'junct':>6} {'points':>6} {'sim s':>7} {'wall s':>7} "
        f"{'k steps/s':>9} {'raster Mpx':>10} {'max RSS MB':>10} status"
    )
    for target, (cols, rows, loops) in SIZES.items():
        if quick and target > 30:
            continue
        out = subprocess.run(
            [sys.executable, "-c", _CHILD, str(cols), str(rows), str(loops)],
            capture_output=True,
            text=True,
            check=True,
        )
        d = json.loads(out.stdout.strip().splitlines()[-1])
        print(
            f"{target:>6} {d['junctions']:>6} {d['points']:>6} {d['sim_s']:>7.0f} "
            f"{d['wall_s']:>7.1f} {d['steps_per_s'] / 1000:>9.0f} {d['raster_mpx']:>10.1f} "
            f"{d['max_rss_mb']:>10.0f} {d['status']}",
            flush=True,
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default="rtf,batch,scaling")
    ap.add_argument("--quick", action="store_true", help="fewer repeats, no 100/300 junctions")
    args = ap.parse_args()
    parts = args.only.split(",")
    if "rtf" in parts:
        bench_rtf(2 if args.quick else 3)
    if "batch" in parts:
        bench_batch(2 if args.quick else 4)
    if "scaling" in parts:
        bench_scaling(args.quick)


if __name__ == "__main__":
    main()
