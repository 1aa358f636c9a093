"""How far to the side straight segments end, against the S-bend threshold (docs/mapping.md).

    python scripts/side_steps.py [--seeds 2] [MAZE ...]

Maps each maze (default: the bundled right-angle and curved mazes, not the circuits) with
the three followers, seeds 0..N-1, with the defaults and with the harsh parts (motor
mismatch 8 %, IR noise 30), and prints, per setting: how many segments the mapping
tested for an S-bend and how many it took for one (on these mazes, every one would be a
mistake), the worst sideways end of a tested segment (cm, at its length) and as a share
of the threshold; and the worst of the segments it did not test (after a turn, with the
frame's fit not yet learnt), which the threshold would have had to meet without the gate.
"""

from __future__ import annotations

import argparse
import dataclasses as dc
import math
from pathlib import Path

from linefollow_sim.controller import mapping as m
from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.robot.params import RobotParams
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import FirmwareSpec, RunSpec
from linefollow_sim.track import load_maze

ROOT = Path(__file__).resolve().parent.parent


def _side_m(nav: m.MappingNavigator, at: m.Arrival) -> float:
    """The segment's sideways end as MappingNavigator._side_step measures it (m)."""
    frame = nav._frame_at(at.travelled_m - 0.5 * at.segment_m, nav._quarters * m.QUARTER)
    chord = math.sqrt(at.seg_dx_m**2 + at.seg_dy_m**2)
    angle = math.atan2(at.seg_dy_m, at.seg_dx_m) - frame
    ux, uy = m.unit(nav.direction)
    return abs(ux * chord * math.sin(angle) - uy * chord * math.cos(angle))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mazes", nargs="*", type=Path)
    ap.add_argument("--seeds", type=int, default=2)
    args = ap.parse_args()
    paths = args.mazes or sorted((ROOT / "mazes").glob("*.toml"))
    paths = [p for p in paths if not load_maze(p).laps]  # circuits: nothing to map
    stats: dict = {}
    original = m.MappingNavigator._side_step

    def watched(nav: m.MappingNavigator, at: m.Arrival) -> tuple | None:
        found = original(nav, at)
        if at.segment_m > 0 and nav._frames:
            frames = nav._frames
            tested = len(frames) >= 3 or frames[-1][1] == nav._quarters * m.QUARTER
            side = _side_m(nav, at)
            key = "tested" if tested else "untested"
            stats[key] = max(stats.get(key, (0.0, 0.0)), (side, at.segment_m))
            if tested:
                threshold = max(m.SIDE_STEP_M, m.SIDE_STEP_SHARE * at.segment_m)
                stats["share"] = max(stats.get("share", 0.0), side / threshold)
                stats["count"] = stats.get("count", 0) + 1
        if found is not None:
            stats["found"] = stats.get("found", 0) + 1
        return found

    m.MappingNavigator._side_step = watched  # type: ignore[method-assign]
    base = RobotParams()
    harsh = dc.replace(
        base,
        motor=dc.replace(base.motor, speed_mismatch=0.08),
        ir=dc.replace(base.ir, noise_counts=30.0),
    )
    for name, robot in (("default", base), ("harsh", harsh)):
        stats.clear()
        runs = 0
        for path in paths:
            maze = load_maze(path)
            for follower in ("pid", "bangbang", "paper"):
                for seed in range(args.seeds):
                    params = MissionParams(follower=follower)
                    spec = RunSpec(maze, robot=robot, firmware=FirmwareSpec("builtin", params))
                    result = simulate(dc.replace(spec, seed=seed))
                    build_report(result)
                    if result.status == "firmware_error":  # the watch itself broke
                        raise SystemExit(f"{path.name} {follower} {seed}: {result.error}")
                    runs += 1
        side, at = stats.get("tested", (0.0, 0.0))
        far, far_at = stats.get("untested", (0.0, 0.0))
        print(
            f"{name}: {runs} runs, {stats.get('count', 0)} segments tested, "
            f"{stats.get('found', 0)} taken for S-bends; worst tested {side * 100:.1f} cm "
            f"at {at * 100:.0f} cm ({stats.get('share', 0.0):.2f} of the threshold); worst "
            f"untested {far * 100:.1f} cm at {far_at * 100:.0f} cm",
            flush=True,
        )


if __name__ == "__main__":
    main()
