"""How much Table I moves when an assumed default doubles (docs/physics.md).

For each figure: the paper's Table I experiment (its three lengths, the paper's
follower, ``--robots`` robots off the line each calibrated on its own, ``--trials``
placements a length) with the figure at twice its default (the drivetrain imperfections,
on by default: at 0 as well, each one off), against the same experiment on the defaults.
Prints a Markdown table of the mean absolute errors (%) of raw, the mean of eqs. (7)/(8)
and odometry, and writes them as JSON with ``--json``.

    python scripts/table_i_sensitivity.py [--robots 2] [--trials 8] [--json out.json]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.errors import InputError
from linefollow_sim.experiments.distance import TABLE_I_LENGTHS_M, distance_table
from linefollow_sim.robot.params import RobotParams

ROWS = ("raw", "raw_creep", "eq_mean", "odometry")
# (table, key, values to try); None: twice the default.
FIGURES = (
    ("wheel", "slip_stiffness_n", None),
    ("wheel", "cornering_stiffness_n_per_rad", None),
    ("chassis", "caster_drag_n_per_mps", None),
    ("motor", "speed_mismatch", None),
    ("tolerance", "wheel_diameter_sd", None),
    ("tolerance", "wheel_base_sd_m", None),
    ("ir", "noise_counts", None),
    ("ir", "gain_spread", None),
    ("ir", "footprint_sigma_m", None),
    ("motor", "friction_torque_nm", (0.0, 0.0036)),
    ("motor", "backlash_rad", (0.0, 0.07)),
    ("encoder", "pole_spread_counts", (0.0, 0.1)),
    ("encoder", "edge_jitter_counts", (0.0, 0.1)),
    ("wheel", "rolling_resistance", (0.0, 0.03)),
)


def with_value(robot: RobotParams, table: str, key: str, value: float) -> RobotParams:
    part = dataclasses.replace(getattr(robot, table), **{key: value})
    return dataclasses.replace(robot, **{table: part})


def table_i(robot: RobotParams, robots: int, trials: int) -> dict[str, float]:
    """The Table I errors (%), or NaN where the experiment cannot run (the robot cannot
    follow the calibration's lines)."""
    mission = MissionParams(follower="paper")
    try:
        result = distance_table(TABLE_I_LENGTHS_M, trials, robot, mission, robots=robots)
    except InputError as exc:
        print(f"  ({exc})", file=sys.stderr)
        return {row: float("nan") for row in ROWS}
    return {row: result["table_i_mean_abs_error_pct"][row] for row in ROWS}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", type=int, default=2)
    ap.add_argument("--trials", type=int, default=8)
    ap.add_argument("--json", type=Path)
    ap.add_argument("--only", nargs="*", default=None, help="only these keys (table.key)")
    args = ap.parse_args()
    base = RobotParams()
    out = {"defaults": table_i(base, args.robots, args.trials), "figures": []}
    print("| figure | value | " + " | ".join(ROWS) + " |")
    print("|---|---:|" + "---:|" * len(ROWS))
    print("| defaults | | " + " | ".join(f"{out['defaults'][r]:.3f}" for r in ROWS) + " |")
    for table, key, values in FIGURES:
        if args.only is not None and f"{table}.{key}" not in args.only:
            continue
        default = getattr(getattr(base, table), key)
        for value in values or (2 * default,):
            errs = table_i(with_value(base, table, key, value), args.robots, args.trials)
            out["figures"].append({"key": f"{table}.{key}", "value": value, "errors": errs})
            cells = " | ".join(f"{errs[r]:.3f}" for r in ROWS)
            print(f"| `{table}.{key}` | {value:g} | {cells} |", flush=True)
    if args.json:
        args.json.write_text(json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
