"""Map every bundled maze with a robot file, as the regression suite checks a run.

    python scripts/bundled_mazes.py [--robot FILE] [--followers pid,bangbang,paper]
                                    [--seeds 0,1,2] [--mazes corners,paper_fig2] [--workers 2]
                                    [--set robot.motor.speed_mismatch=0.08 ...]

Each run: the built-in firmware (mapping) with that follower and seed; it passes when it
ends ok with the map correct, the plan optimal, the fast run at the goal and every map
point within 5 cm (tests/regression/test_mapping_runs.py's checks, less the fast run's
length). ``--set KEY=VALUE`` (repeatable) changes one robot (``robot.*``) or firmware
(``controller.*``) parameter for every run, as ``batch --set`` does with one value (the
README's harsh settings: ``--set robot.motor.speed_mismatch=0.08 --set
robot.ir.noise_counts=30``). Prints each failure, then the count that passed per follower.
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


Job = tuple[str, str, str, int, tuple[tuple[str, object], ...]]


def _one(job: Job) -> tuple[str, str, int, bool, str]:
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.evaluation.report import build_report
    from linefollow_sim.robot.params import RobotParams, load_robot_params
    from linefollow_sim.sim.loop import simulate
    from linefollow_sim.spec import FirmwareSpec, RunSpec
    from linefollow_sim.toml_params import replace_path
    from linefollow_sim.track import load_maze

    robot_file, maze_name, follower, seed, sets = job
    robot = load_robot_params(robot_file) if robot_file else RobotParams()
    mission = MissionParams(follower=follower)
    for key, value in sets:
        head, _, rest = key.partition(".")
        if head == "robot":
            robot = replace_path(robot, rest, value)
        else:
            mission = replace_path(mission, rest, value)
    maze = load_maze(ROOT / "mazes" / f"{maze_name}.toml")
    spec = RunSpec(
        maze,
        robot=robot,
        firmware=FirmwareSpec("builtin", mission),
        seed=seed,
    )
    report = build_report(simulate(spec))
    truth = report.get("truth") or {}
    ok = (
        report["status"] == "ok"
        and bool(truth.get("map_correct"))
        and bool(truth.get("path_optimal"))
        and bool((report.get("fast_run") or {}).get("goal_reached"))
        and (truth.get("max_point_error_cm") or 99.0) < 5.0
    )
    why = report["reason"] or "; ".join(str(p) for p in truth.get("problems") or [])
    if not why and ok is False:
        why = f"max point error {truth.get('max_point_error_cm')} cm"
    return maze_name, follower, seed, ok, why[:120]


def main() -> None:
    from linefollow_sim.batch import parse_value
    from linefollow_sim.track import load_maze

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="", help="robot file (default: the default robot)")
    ap.add_argument("--followers", default="pid,bangbang,paper")
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--mazes", default="", help="maze names (default: every bundled maze)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="robot.* or controller.* parameter for every run (repeatable)",
    )
    args = ap.parse_args()
    sets = []
    for item in args.set:
        key, sep, value = item.partition("=")
        if not sep or key.split(".")[0] not in ("robot", "controller") or "." not in key:
            ap.error(f"--set {item!r}: expected robot.KEY=VALUE or controller.KEY=VALUE")
        sets.append((key.strip(), parse_value(value)))
    names = (
        args.mazes.split(",")
        if args.mazes
        else sorted(p.stem for p in (ROOT / "mazes").glob("*.toml") if load_maze(p).graph_known)
    )
    followers = args.followers.split(",")
    jobs = [
        (args.robot, m, f, int(s), tuple(sets))
        for m in names
        for f in followers
        for s in args.seeds.split(",")
    ]
    passed = dict.fromkeys(followers, 0)
    runs = dict.fromkeys(followers, 0)
    with ProcessPoolExecutor(max(1, args.workers)) as pool:
        for maze_name, follower, seed, ok, why in pool.map(_one, jobs):
            runs[follower] += 1
            passed[follower] += ok
            if not ok:
                print(f"FAIL {maze_name} {follower} seed {seed}: {why}", flush=True)
    for f in followers:
        print(f"{f:9s} {passed[f]:3d} of {runs[f]:3d} pass")
    print(f"{'all':9s} {sum(passed.values()):3d} of {len(jobs):3d} pass")


if __name__ == "__main__":
    main()
