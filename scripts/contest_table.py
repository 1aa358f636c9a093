"""The follow mode on the contest floors, over seeds: one row per floor.

    python scripts/contest_table.py [--seeds 16] [--stubs] [--follower pid,bangbang,paper]
        [--robot robots/ROBOT.toml] [--harsh] [--workers 2]

For each floor of mazes/contest/: how many runs ended ok (the chassis inside the stop box,
stopped), the mean and worst course time, the most off-line time of any run, and the
longest gap the firmware bridged (its own report, cm). ``--stubs``: a small floor with
one 8 cm fork stub, at 20-75 degrees to either side, over 3 seeds: runs ok, stubs backed
out of. ``--follower`` (a comma list) gives one table per follower; ``--robot`` a robot
file instead of the default robot; ``--harsh`` the harsh settings of docs/robustness.md
(8 % motor mismatch, IR noise 30 counts). docs/contest.md quotes these.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import tomllib
from concurrent.futures import Executor, ProcessPoolExecutor
from pathlib import Path

from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.robot.params import RobotParams, load_robot_params
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import FirmwareSpec, RunSpec
from linefollow_sim.track import load_maze, maze_from_mapping

FLOORS = Path(__file__).resolve().parent.parent / "mazes" / "contest"


STUB_FLOOR = """
version = 2
name = "stub"
start = "S"
goal = "T"
edges = [["S", "T"]]
decoys = [[[70, 30], [{x:.2f}, {y:.2f}]]]
[[boxes]]
role = "start"
centre = [20, 30]
size = [25, 40]
[[boxes]]
role = "stop"
centre = [130, 30]
size = [25, 40]
[points]
S = [10, 30]
T = [140, 30]
"""


def stubs() -> None:
    """The stub table (see the module's docstring)."""
    firmware = FirmwareSpec("builtin", MissionParams(algorithm="follow"))
    print("| stub angle | side | ok of 3 | backed out of |")
    print("| --- | --- | --- | --- |")
    for angle in (20, 30, 45, 60, 75):
        for side, name in ((1, "left"), (-1, "right")):
            a = math.radians(angle)
            text = STUB_FLOOR.format(x=70 + 8 * math.cos(a), y=30 + side * 8 * math.sin(a))
            maze = maze_from_mapping(tomllib.loads(text), "stub.toml")
            ok = backs = 0
            for seed in range(3):
                r = simulate(RunSpec(maze, robot=RobotParams(), firmware=firmware, seed=seed))
                ok += r.status == "ok"
                backs += r.firmware.get("follow", {}).get("stubs_backed_out", 0)
            print(f"| {angle} deg | {name} | {ok} | {backs} |")


def robot_for(path: str | None, harsh: bool) -> RobotParams:
    """The robot: a robot file's or the default, with the harsh settings if asked."""
    robot = load_robot_params(path) if path else RobotParams()
    if harsh:
        robot = dataclasses.replace(
            robot,
            motor=dataclasses.replace(robot.motor, speed_mismatch=0.08),
            ir=dataclasses.replace(robot.ir, noise_counts=30.0),
        )
    return robot


def _one(job: tuple[Path, str, RobotParams, int]) -> tuple[str, str, float, float, float]:
    """(status, reason, sim time s, off-line s, longest gap cm) of one follow-mode run."""
    path, follower, robot, seed = job
    firmware = FirmwareSpec("builtin", MissionParams(algorithm="follow", follower=follower))
    r = simulate(RunSpec(load_maze(path), robot=robot, firmware=firmware, seed=seed))
    off = r.off_line["time_s"] if r.off_line else 0.0
    gap = r.firmware.get("follow", {}).get("longest_gap_cm", 0.0)
    return r.status, r.reason, r.sim_time_s, off, gap


def floors(seeds: int, follower: str, robot: RobotParams, pool: Executor | None = None) -> int:
    """The floors' table for one follower; returns the runs ok."""
    print(f"follower {follower}:")
    print("| floor | ok | time, mean (worst) s | most off-line s | longest gap bridged cm |")
    print("| --- | --- | --- | --- | --- |")
    total = 0
    paths = sorted(FLOORS.glob("*.toml"))
    for path in paths:
        jobs = [(path, follower, robot, seed) for seed in range(seeds)]
        done = list(pool.map(_one, jobs)) if pool is not None else [_one(j) for j in jobs]
        ok, times, off, gaps = 0, [], 0.0, 0.0
        for seed, (status, reason, sim_s, off_s, gap) in enumerate(done):
            ok += status == "ok"
            if status != "ok":
                print(f"  seed {seed}: {status} ({reason})")
            times.append(sim_s)
            off = max(off, off_s)
            gaps = max(gaps, gap)
        total += ok
        mean = sum(times) / len(times)
        print(
            f"| {path.stem} | {ok} of {seeds} | {mean:.2f} ({max(times):.2f}) | "
            f"{off:.2f} | {gaps:.1f} |"
        )
    print(f"{follower}: {total} of {len(paths) * seeds} ok")
    return total


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=16, help="seeds 0..N-1 per floor")
    ap.add_argument("--stubs", action="store_true", help="the fork-stub table instead")
    ap.add_argument("--follower", default="pid", help="follower(s), a comma list")
    ap.add_argument("--robot", help="a robot file (default: the default robot)")
    ap.add_argument("--harsh", action="store_true", help="8 %% mismatch, IR noise 30")
    ap.add_argument("--workers", type=int, default=1, help="processes (default: 1)")
    args = ap.parse_args()
    if not 1 <= args.workers <= 64:
        raise SystemExit("--workers: 1 to 64")
    if args.stubs:
        stubs()
        return
    robot = robot_for(args.robot, args.harsh)
    pool = ProcessPoolExecutor(args.workers) if args.workers > 1 else None
    try:
        for follower in args.follower.split(","):
            floors(args.seeds, follower, robot, pool)
    finally:
        if pool is not None:
            pool.shutdown()


if __name__ == "__main__":
    main()
