"""How well the encoders tell the direction of a straight segment in the map's frame: the
error behind the mapping's heading check on angled mazes (docs/mapping.md).

    python scripts/heading_check.py [--mazes 10] [--angles 0]

Maps ``--mazes`` generated 5x5 mazes (``generate --cols 5 --rows 5 --loops 0.25 --seed K
--angles A``, curves 0) with the built-in firmware, PID, bang-bang and paper followers, seed
0, and at every arrival after a straight segment of 10 cm or more takes the direction the
mapping would measure for it (``way_angles.measured_direction``: the segment's chord in
the odometry frame less the frame's fitted drift, as the fit stood before the segment)
against the true direction of the maze's edge in the map's frame. Prints the median, the
95th percentile and the largest error (segments more than 20 degrees off are left out and
counted: those ran along a wrong edge, or another way than the map's). Right-angle mazes
(``--angles 0``, the default) measure the encoders alone: there every reading is exact.
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

from linefollow_sim.controller import mapping
from linefollow_sim.controller.way_angles import measured_direction, value_angle
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.options import RunOptions, build_spec
from linefollow_sim.sim.loop import simulate
from linefollow_sim.track.generate import generate_mapping, write_maze_toml

FOLLOWERS = ("pid", "bangbang", "paper")


def _errors(path: Path, follower: str) -> tuple[list[float], int]:
    """(|error| deg of each straight segment's measured direction, segments left out)."""
    measured: list[float | None] = []
    original = mapping.MappingNavigator.choose

    def choose(nav: mapping.MappingNavigator, ways: frozenset, at: object) -> str:
        measured.append(measured_direction(nav, at))
        return original(nav, ways, at)

    mapping.MappingNavigator.choose = choose  # type: ignore[method-assign]
    try:
        spec = build_spec(RunOptions(path, seed=0, overrides=(("controller.follower", follower),)))
        report = build_report(simulate(spec))
    finally:
        mapping.MappingNavigator.choose = original  # type: ignore[method-assign]
    maze = spec.maze
    _, _, start_heading = maze.start_pose()
    phi = start_heading - math.pi / 2  # the map frame's north in the maze frame
    events = [
        e["truth"]["point"]
        for e in report["explore"]["junctions"]
        if e.get("truth") and e["truth"]["stage"] in ("explore", "return")
    ]
    edges = {frozenset(e) for e in maze.edges}
    out: list[float] = []
    wrong = 0
    here = maze.start
    for d, there in zip(measured, events):
        if d is not None and here and there and frozenset((here, there)) in edges:
            (ax, ay), (bx, by) = maze.points[here], maze.points[there]
            true = math.atan2(by - ay, bx - ax) - phi
            e = math.degrees(abs(math.atan2(math.sin(value_angle(d) - true), math.cos(
                value_angle(d) - true
            ))))  # fmt: skip
            if e > 20.0:
                wrong += 1
            else:
                out.append(e)
        here = there
    return out, wrong


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mazes", type=int, default=10)
    ap.add_argument("--angles", type=float, default=0.0)
    args = ap.parse_args()
    errors: list[float] = []
    wrong = 0
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.mazes):
            path = Path(tmp) / f"g{k:02d}.toml"
            write_maze_toml(path, generate_mapping(5, 5, 0.25, k, curves=0.0, angles=args.angles))
            for f in FOLLOWERS:
                e, w = _errors(path, f)
                errors += e
                wrong += w
    errors.sort()
    n = len(errors)
    print(
        f"{args.mazes} generated 5x5 mazes, angles {args.angles:g}, 3 followers, seed 0: "
        f"{n} straight segments"
    )
    print(
        f"heading error (deg): median {errors[n // 2]:.2f}, 95th percentile "
        f"{errors[int(0.95 * n)]:.2f}, largest {errors[-1]:.2f}; left out (over 20): {wrong}"
    )


if __name__ == "__main__":
    main()
