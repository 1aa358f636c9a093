"""The line's direction the crossing holds, against the truth, on the bundled mazes.

    python scripts/line_axis_curves.py [--seeds 16] [--harsh] [--follower pid,bangbang,paper]

At every ``LineAxis.hold`` (a junction's crossing, a tape gap) of every run on the bundled
mazes with a graph (their lines meet junctions along the axes), prints per follower: how
many holds, the worst error of the held direction against the line's true direction (the
nearest quarter turn, in the true frame: the odometry's drift since the start taken out
with the true heading), the worst error where the curve correction applied, and the
window's mean there (what was held before the correction), and the
largest turn over three 5 cm blocks, one way step by step, where it did not (the
followers' swing on straight lines, against ``CURVE_TURN_RAD``'s 15 degrees; see
:class:`~linefollow_sim.controller.mission.motion.LineAxis`). ``--harsh``: motor mismatch
8 %, IR noise 30 counts. Runs the controller's source (``LFS_PURE_CONTROLLER=1``), whose
hold it wraps; a few minutes for 16 seeds.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
MAZES = (
    "comb_12cm",
    "corners",
    "grid_12cm",
    "large_loop",
    "paper_fig1",
    "paper_fig2",
    "paper_fig2_curved",
    "small_loop",
    "time_vs_distance",
    "tree_deep",
    "tree_goal_deep",
)


def _turn(axis: Any, s_m: float) -> float:
    """The three blocks' turn as ``hold`` reads it (0 where they do not turn one way)."""
    b = axis._blocks
    k = len(b) - 1 if axis._mark_s > s_m - axis.SKIP_M else len(b)
    if k < 3:
        return 0.0
    turn = float(b[k - 1] - b[k - 3])
    one_way = (b[k - 2] - b[k - 3]) * turn > 0.0 and (b[k - 1] - b[k - 2]) * turn > 0.0
    return turn if one_way else 0.0


def _off_axis(direction_rad: float) -> float:
    """Degrees from the nearest quarter turn."""
    e = math.degrees(direction_rad) % 90.0
    return abs(e - 90.0 if e > 45.0 else e)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, default=16)
    ap.add_argument("--harsh", action="store_true")
    ap.add_argument("--follower", default="pid,bangbang,paper")
    args = ap.parse_args(argv)
    os.environ["LFS_PURE_CONTROLLER"] = "1"  # the source's LineAxis, to wrap its hold
    sys.path.insert(0, str(ROOT))
    import numpy as np

    from linefollow_sim.controller.mission import MissionParams, motion
    from linefollow_sim.controller.mission import mission as mission_module
    from linefollow_sim.robot.params import RobotParams
    from linefollow_sim.sim.loop import simulate
    from linefollow_sim.spec import FirmwareSpec, RunSpec
    from linefollow_sim.track import load_maze

    holds: list[tuple[float, float, float, float, float]] = []  # t, held, mean, rotation, turn
    now = {"t": 0.0, "rot": 0.0}
    hold, step = motion.LineAxis.hold, mission_module.Mission.step

    def wrapped_hold(self: Any, s_m: float, fallback_rad: float) -> None:
        turn = _turn(self, s_m)
        mean = self.mean(s_m, fallback_rad)
        hold(self, s_m, fallback_rad)
        holds.append((now["t"], self.held_rad, mean, now["rot"], turn))

    def wrapped_step(self: Any, frame: Any) -> Any:
        now["t"], now["rot"] = frame.t_s, self.odo.rotation_rad
        return step(self, frame)

    motion.LineAxis.hold = wrapped_hold  # type: ignore[method-assign]
    mission_module.Mission.step = wrapped_step  # type: ignore[method-assign]
    robot = RobotParams()
    if args.harsh:
        motor = dataclasses.replace(robot.motor, speed_mismatch=0.08)
        robot = dataclasses.replace(robot, motor=motor)
        robot = dataclasses.replace(robot, ir=dataclasses.replace(robot.ir, noise_counts=30.0))
    limit = motion.CURVE_TURN_RAD
    print(
        f"{'follower':10s} {'holds':>6s} {'worst':>7s} {'curved':>7s} {'worst curved':>13s}"
        f" {'its mean':>9s} {'largest straight turn':>22s}  (degrees)"
    )
    for follower in args.follower.split(","):
        worst = worst_curved = mean_curved = straight_turn = 0.0
        n = curved = 0
        for name in MAZES:
            maze = load_maze(ROOT / "mazes" / f"{name}.toml")
            for seed in range(args.seeds):
                holds.clear()
                params = MissionParams(follower=follower)
                result = simulate(
                    RunSpec(maze, robot=robot, seed=seed, firmware=FirmwareSpec(params=params))
                )
                log = result.log
                h0 = log.heading_rad[0]
                for t, held, mean, rot, turn in holds:
                    i = min(int(np.searchsorted(log.t_s, t)), len(log.t_s) - 1)
                    frame = h0 - (rot - (log.heading_rad[i] - h0))  # odometry to true
                    err = _off_axis(held + frame)
                    n += 1
                    worst = max(worst, err)
                    if abs(turn) > limit:
                        curved += 1
                        worst_curved = max(worst_curved, err)
                        mean_curved = max(mean_curved, _off_axis(mean + frame))
                    else:
                        straight_turn = max(straight_turn, abs(math.degrees(turn)))
        print(
            f"{follower:10s} {n:6d} {worst:7.1f} {curved:7d} {worst_curved:13.1f}"
            f" {mean_curved:9.1f} {straight_turn:22.1f}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
