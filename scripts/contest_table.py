"""The follow mode on the contest floors, over seeds: one row per floor.

    python scripts/contest_table.py [--seeds 16]

For each floor of mazes/contest/: how many runs ended ok (the chassis inside the stop box,
stopped), the mean and worst course time, the most off-line time of any run, and the
longest gap the firmware bridged (its own report, cm). docs/contest.md quotes it.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.robot.params import RobotParams
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import FirmwareSpec, RunSpec
from linefollow_sim.track import load_maze

FLOORS = Path(__file__).resolve().parent.parent / "mazes" / "contest"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=16, help="seeds 0..N-1 per floor")
    args = ap.parse_args()
    print("| floor | ok | time, mean (worst) s | most off-line s | longest gap bridged cm |")
    print("| --- | --- | --- | --- | --- |")
    for path in sorted(FLOORS.glob("*.toml")):
        maze = load_maze(path)
        firmware = FirmwareSpec("builtin", MissionParams(algorithm="follow"))
        ok, times, off, gaps = 0, [], 0.0, 0.0
        for seed in range(args.seeds):
            r = simulate(RunSpec(maze, robot=RobotParams(), firmware=firmware, seed=seed))
            ok += r.status == "ok"
            times.append(r.sim_time_s)
            off = max(off, r.off_line["time_s"] if r.off_line else 0.0)
            gaps = max(gaps, r.firmware.get("follow", {}).get("longest_gap_cm", 0.0))
        mean = sum(times) / len(times)
        print(
            f"| {path.stem} | {ok} of {args.seeds} | {mean:.2f} ({max(times):.2f}) | "
            f"{off:.2f} | {gaps:.1f} |"
        )


if __name__ == "__main__":
    main()
