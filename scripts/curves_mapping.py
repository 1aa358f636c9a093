"""Mapping generated mazes with curves, S-bends and angled lines, all three followers
(docs/mapping.md).

    python scripts/curves_mapping.py [--mazes 10] [--cols 5] [--rows 5] [--curves 0.5]
                                     [--angles 0] [--harsh] [--workers 2]

Generates ``--mazes`` random mazes with loops and bends (``linefollow-sim generate --cols 5
--rows 5 --loops 0.25 --curves 0.5 --seed K``, K = 0..N-1: corners rounded into curves,
zigzags and dead-end stubs turned into S-bends), maps each with the built-in firmware
through ``batch`` (one seed per maze) with the PID, bang-bang and paper followers, and
prints per follower the runs that end ``ok`` with a correct map and the worst map point
error over them. ``--angles SHARE``: also take that share of each maze's right angles out
(``generate --angles``: straights at other angles, Y junctions, 45-degree branches); the
count of points whose ways meet at other angles is printed. ``--harsh``: motor mismatch
8 % and IR noise 30 counts.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from linefollow_sim import batch
from linefollow_sim.track import load_maze
from linefollow_sim.track.generate import generate_mapping, write_maze_toml

FOLLOWERS = ("pid", "bangbang", "paper")
HARSH = ["robot.motor.speed_mismatch=0.08", "robot.ir.noise_counts=30"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mazes", type=int, default=10)
    ap.add_argument("--cols", type=int, default=5)
    ap.add_argument("--rows", type=int, default=5)
    ap.add_argument("--curves", type=float, default=0.5)
    ap.add_argument("--angles", type=float, default=0.0)
    ap.add_argument("--harsh", action="store_true")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        mazes, bends = [], {"curve": 0, "s_bend": 0}
        angled = 0
        for k in range(args.mazes):
            path = Path(tmp) / f"g{k:02d}.toml"
            data = generate_mapping(
                args.cols, args.rows, 0.25, k, curves=args.curves, angles=args.angles
            )
            for _, _, leave, arrive in data.get("curves", []):
                bends["s_bend" if leave == arrive else "curve"] += 1
            write_maze_toml(path, data)
            maze = load_maze(path)
            angled += sum(not maze.is_square(p) for p in maze.points)
            mazes.append(path)
        follower = "controller.follower=" + ",".join(FOLLOWERS)
        sets = batch.parse_sets([*(HARSH if args.harsh else []), follower])
        jobs = batch.make_jobs(mazes, 1, sets)
        rows = batch.run_batch(jobs, Path(tmp) / "out", workers=args.workers, progress=False)
    setting = "harsh (motor mismatch 8 %, IR noise 30)" if args.harsh else "default"
    angles = f", angles {args.angles:g} ({angled} angled points)" if args.angles else ""
    print(
        f"{args.mazes} generated {args.cols}x{args.rows} mazes, loops 0.25, curves "
        f"{args.curves:g} ({bends['curve']} curves, {bends['s_bend']} S-bends){angles}, "
        f"{setting}"
    )
    print(f"{'follower':<10} {'ok, map correct':>16} {'worst point cm':>15}")
    for f in FOLLOWERS:
        mine = [r for r in rows if r["params"]["controller.follower"] == f]
        good = [r for r in mine if r["status"] == "ok" and r["map_correct"]]
        errors = [r["max_point_error_cm"] for r in mine if r["max_point_error_cm"] is not None]
        worst = f"{max(errors):.2f}" if errors else "-"
        print(f"{f:<10} {f'{len(good)} of {len(mine)}':>16} {worst:>15}")
    good_all = sum(r["status"] == "ok" and bool(r["map_correct"]) for r in rows)
    print(f"{'all':<10} {f'{good_all} of {len(rows)}':>16} ({100 * good_all / len(rows):.1f} %)")
    for r in [r for r in rows if not (r["status"] == "ok" and r["map_correct"])][:8]:
        print(
            f"   failed: {Path(r['maze']).name} {r['params']['controller.follower']}: "
            f"{r['status']} {r['reason'][:80]}"
        )


if __name__ == "__main__":
    main()
