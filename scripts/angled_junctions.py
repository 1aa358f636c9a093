"""Mapping hand-made mazes with a Y junction, a 45-degree corner and a 45-degree branch,
all three followers, over seeds (docs/mapping.md).

    python scripts/angled_junctions.py [--seeds 4] [--harsh] [--workers 2] [--robot FILE]

The mazes are the ones tests/test_angled_junctions.py maps: ``y`` (a Y junction, its ways
45 degrees either side, one arm turning north at a 45-degree corner to the goal),
``y_goal`` (a Y, the goal at the end of one arm: the end zone met along a 45-degree line)
and ``branch`` (a 45-degree branch off a straight line to the goal). Each is mapped with
the built-in firmware through ``batch`` (seeds 0..N-1) with the PID, bang-bang and paper
followers; printed per maze and follower: the runs that end ``ok`` with a correct map,
and the worst map point error over all runs. ``--harsh``: motor mismatch 8 % and IR
noise 30 counts; ``--robot`` a robot file (``robots/ideal.toml``: the drivetrain without
friction, backlash or tyre slip, where the angled reading was first measured).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from linefollow_sim import batch
from linefollow_sim.options import RunOptions

FOLLOWERS = ("pid", "bangbang", "paper")
HARSH = ["robot.motor.speed_mismatch=0.08", "robot.ir.noise_counts=30"]

_HEAD = 'version = 2\nname = "{name}"\nstart = "S"\ngoal = "{goal}"\n'
MAZES = {
    "y": _HEAD.format(name="y", goal="G")
    + 'edges = [["S", "A"], ["A", "B"], ["A", "C"], ["B", "G"]]\n'
    + "[points]\nS = [0, 0]\nA = [0, 40]\nB = [30, 70]\nC = [-30, 70]\nG = [30, 100]\n",
    "y_goal": _HEAD.format(name="y_goal", goal="B")
    + 'edges = [["S", "A"], ["A", "B"], ["A", "C"]]\n'
    + "[points]\nS = [0, 0]\nA = [0, 40]\nB = [30, 70]\nC = [-30, 70]\n",
    "branch": _HEAD.format(name="branch", goal="B")
    + 'edges = [["S", "A"], ["A", "B"], ["A", "C"]]\n'
    + "[points]\nS = [0, 0]\nA = [0, 40]\nB = [0, 80]\nC = [-30, 70]\n",
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--harsh", action="store_true")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--robot", type=Path, help="a robot file (e.g. robots/ideal.toml)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        paths = []
        for name, text in MAZES.items():
            path = Path(tmp) / f"{name}.toml"
            path.write_text(text)
            paths.append(path)
        follower = "controller.follower=" + ",".join(FOLLOWERS)
        sets = batch.parse_sets([*(HARSH if args.harsh else []), follower])
        base = RunOptions(maze=Path("."), robot_file=args.robot)
        jobs = batch.make_jobs(paths, args.seeds, sets, base=base)
        rows = batch.run_batch(jobs, Path(tmp) / "out", workers=args.workers, progress=False)
    setting = "harsh (motor mismatch 8 %, IR noise 30)" if args.harsh else "default"
    if args.robot:
        setting += f", {args.robot}"
    print(f"3 hand-made angled mazes, seeds 0-{args.seeds - 1}, {setting}")
    print(f"{'maze':<8} {'follower':<10} {'ok, map correct':>16} {'worst point cm':>15}")
    for name in MAZES:
        for f in FOLLOWERS:
            mine = [
                r
                for r in rows
                if Path(r["maze"]).stem == name and r["params"]["controller.follower"] == f
            ]
            good = [r for r in mine if r["status"] == "ok" and r["map_correct"]]
            errors = [r["max_point_error_cm"] for r in mine if r["max_point_error_cm"] is not None]
            worst = f"{max(errors):.2f}" if errors else "-"
            print(f"{name:<8} {f:<10} {f'{len(good)} of {len(mine)}':>16} {worst:>15}")
    good_all = sum(r["status"] == "ok" and bool(r["map_correct"]) for r in rows)
    print(f"{'all':<19} {f'{good_all} of {len(rows)}':>16} ({100 * good_all / len(rows):.1f} %)")
    for r in [r for r in rows if not (r["status"] == "ok" and r["map_correct"])][:8]:
        print(
            f"   failed: {Path(r['maze']).stem} {r['params']['controller.follower']} seed "
            f"{r['seed']}: {r['status']} {r['reason'][:80]}"
        )


if __name__ == "__main__":
    main()
