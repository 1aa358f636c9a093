"""Section V experiments: calibrating the distance constants, and the paper's Table I.

Simulator side. A *calibration line* is a straight tape of known length from the start
point to a dead end. The robot calibrates its sensors, follows the line and stops where it
ends; its controller measures the one segment (wheel distances, corrective rotations,
odometry). Everything fitted here uses only those measurements and the known lengths, as a
user with a tape measure would on a real robot:

- ``speed_ratio`` (for R, eq. 3): both motors at the same duty on the bare floor for a
  few seconds; the ratio of the wheels' encoder counts.
- ``tape_end_lag_m`` and ``odometry_scale``: a straight-line fit of the dead-reckoned
  length against the known length, ``odo = L / scale + lag``. The offset is where the
  array says a tape ends (the same on every line); the slope is the encoders' overcount
  (tyre creep). Every measurement is corrected by the offset before the fits below.
- ``f_lc_m``, ``f_rc_m`` (F_C): mean distance of a wheel during the rotations in which it is
  the outer wheel; ``k_m`` (K): mean of (inner - outer) wheel distance, both wheels;
  ``f_ll_m``, ``f_rl_m`` (F_L): the linear distance of the outer wheel during a rotation,
  the chord of its arc (the arc's angle from the two wheels' difference). All from the
  follower's recorded rotations. Eq. (1) then counts the left wheel's own travel along the
  line: legs times C, plus F_LL for each rotation in which it swings round the stopped right
  wheel, nothing for the rotations in which it is the stopped one. That holds for pivot
  rotations (the paper's Fig. 5, the default ``inner_ratio = 0``); with a moving inner
  wheel its travel during those rotations is lost, and C cannot make up for it.
- ``c_left``, ``c_right`` (C): least squares of eq. (1) / (2) against the known lengths,
  the only constants that need them.
- ``h_m``: the follower's own trigger offset.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from statistics import fmean, pstdev

import numpy as np

from linefollow_sim.controller.distance import (
    DistanceCalibration,
    eq1_left_m,
    eq2_right_m,
    estimate_m,
    linear_part_m,
)
from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.controller.segments import Segment
from linefollow_sim.controller.vocab import EXPLORED, FINISHED
from linefollow_sim.errors import ParamsError
from linefollow_sim.evaluation.records import FirmwareRecord
from linefollow_sim.floor import rasterise
from linefollow_sim.maze.model import Maze
from linefollow_sim.robot.params import RobotParams
from linefollow_sim.robot.world import World
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import BUILTIN, FirmwareSpec, RunSpec, SimParams

TABLE_ESTIMATORS = ("raw", "eq2", "eq8", "odometry")
CALIBRATION_LENGTHS_M = (0.12, 0.2, 0.35, 0.5, 0.7, 0.9, 1.2)
CALIBRATION_SEED_BASE = 10_000  # calibration seeds never overlap the experiments' seeds


def line_maze(length_m: float) -> Maze:
    """A straight calibration line, start to dead end, heading north; no end zone."""
    name = f"line-{length_m * 100:g}cm"
    return Maze(
        name=name,
        points={"S": (0.0, 0.0), "F": (0.0, length_m)},
        edges=(("S", "F"),),
        start="S",
        goal="F",
        end_zone_size_m=0.0,
        source=f"<{name}>",
        # What a spec carries (cm); a file cannot say "no end zone", a calibration line can.
        data={
            "name": name,
            "start": "S",
            "goal": "F",
            "edges": [["S", "F"]],
            "points": {"S": [0, 0], "F": [0, length_m * 100]},
            "end_zone_size": 0,
        },
    )


def line_spec(length_m: float, seed: int, robot: RobotParams, mission: MissionParams) -> RunSpec:
    """The run of one calibration line: follow it, stop where it ends, no fast run."""
    return RunSpec(
        maze=line_maze(length_m),
        robot=robot,
        firmware=FirmwareSpec(BUILTIN, mission.replace(algorithm="measure-line")),
        sim=SimParams(max_time_s=30 + 20 * length_m, fast_run=False),
        seed=seed,
    )


def measure_line(length_m: float, seed: int, robot: RobotParams, mission: MissionParams) -> Segment:
    """Drive one calibration line; return the firmware's measured segment."""
    spec = line_spec(length_m, seed, robot, mission)
    result = simulate(spec, floor=rasterise(spec.maze))
    record = FirmwareRecord.from_report(result.firmware)
    segments = [s for s in record.segments if s.end_event >= 0]
    fw_status = result.firmware.get("status")
    if fw_status not in (EXPLORED, FINISHED) or not segments:
        raise ParamsError(
            f"calibration line {length_m * 100:g} cm, seed {seed}: the robot did not finish "
            f"({result.status}: {result.reason or result.firmware.get('reason', '')}); "
            "this robot or controller cannot follow a plain line"
        )
    return segments[0]


def free_run_speed_ratio(
    robot: RobotParams, seed: int = 0, duty: float = 0.4, seconds: float = 3.0
) -> float:
    """Both motors at one duty on the bare floor: right over left encoder counts (eq. 3)."""
    maze = line_maze(0.2)
    world = World(robot, rasterise(maze), (0.0, 0.0, math.pi / 2), np.random.default_rng(seed))
    world.set_duties(duty, duty)
    world.advance(round(0.5 / world.dt_s))  # past the start transient
    l0, r0 = world.encoder_counts()
    world.advance(round(seconds / world.dt_s))
    l1, r1 = world.encoder_counts()
    return (r1 - r0) / (l1 - l0)


def _shift(seg: Segment, by_m: float) -> Segment:
    """The same segment with its far end moved by ``by_m`` along the line."""
    c, s = math.cos(seg.axis_rad), math.sin(seg.axis_rad)
    out = Segment.from_dict(seg.as_dict())
    out.left_m += by_m
    out.right_m += by_m
    out.dx_m += by_m * c
    out.dy_m += by_m * s
    return out


def _chord_along(
    rotations: list[tuple[float, float]], outer_left: bool, wheel_base_m: float
) -> float:
    """F_L: the outer wheel's linear distance during a rotation, the chord of its arc.

    The arc (length F_C) turns by the rotation's angle theta = (outer - inner) / B, both
    from the encoders; its chord is 2 (F_C / theta) sin(theta / 2).
    """
    if not rotations:
        return 0.0
    chords = []
    for dl, dr in rotations:
        outer, inner = (dl, dr) if outer_left else (dr, dl)
        theta = (outer - inner) / wheel_base_m
        chords.append(outer if theta <= 0 else 2 * (outer / theta) * math.sin(theta / 2))
    return fmean(chords)


def fit_calibration(
    measured: list[tuple[float, Segment]],
    speed_ratio: float,
    h_m: float,
    wheel_base_m: float,
    default_lag_m: float,
) -> DistanceCalibration:
    """Fit the Section V constants from (known length, measured segment) pairs."""
    base = DistanceCalibration(h_m=h_m, speed_ratio=speed_ratio, wheel_base_m=wheel_base_m)
    lengths = [length for length, _ in measured]
    odo = [estimate_m(seg, "odometry", base) for _, seg in measured]
    slope, lag = (
        np.polyfit(lengths, odo, 1) if len(set(lengths)) > 1 else (1.0, fmean(odo) - fmean(lengths))
    )
    lag, slope = float(lag), float(slope)
    corrected = [(length, _shift(seg, -lag)) for length, seg in measured]
    lefts = [r for _, seg in corrected for r in seg.left_rotations]
    rights = [r for _, seg in corrected for r in seg.right_rotations]

    def mean(values: list[float]) -> float:
        return fmean(values) if values else 0.0

    f_lc = mean([dl for dl, _ in rights])  # left wheel outer in right rotations
    f_rc = mean([dr for _, dr in lefts])
    k_left = mean([dl for dl, _ in lefts]) - f_lc if lefts and rights else 0.0
    k_right = mean([dr for _, dr in rights]) - f_rc if lefts and rights else 0.0
    cal = base.replace(
        f_lc_m=f_lc,
        f_rc_m=f_rc,
        k_m=0.5 * (k_left + k_right),
        f_ll_m=_chord_along(rights, outer_left=True, wheel_base_m=wheel_base_m),
        f_rl_m=_chord_along(lefts, outer_left=False, wheel_base_m=wheel_base_m),
        tape_end_lag_m=default_lag_m + lag,
        odometry_scale=1.0 / slope,
    )

    def least_squares_c(wheel: str) -> float:
        # D = C * W_lin + F_L * N_outer  ->  C = sum(a (L - b)) / sum(a^2)
        num = den = 0.0
        for length, seg in corrected:
            if wheel == "left":
                a = linear_part_m(
                    seg.left_m, cal.f_lc_m, cal.k_m, seg.n_right, seg.n_left, seg.n_left
                )
                b = cal.f_ll_m * seg.n_right
            else:
                a = linear_part_m(
                    seg.right_m, cal.f_rc_m, cal.k_m, seg.n_right, seg.n_left, seg.n_right
                )
                b = cal.f_rl_m * seg.n_left
            num += a * (length - b)
            den += a * a
        return num / den

    cal = cal.replace(c_left=least_squares_c("left"), c_right=least_squares_c("right"))
    # The fitted C make eqs. (1) and (2) unbiased on the calibration lines.
    bias_left = fmean(eq1_left_m(s.left_m, s.n_right, s.n_left, cal) - L for L, s in corrected)
    bias_right = fmean(eq2_right_m(s.right_m, s.n_right, s.n_left, cal) - L for L, s in corrected)
    if abs(bias_left) > 0.01 or abs(bias_right) > 0.01:
        raise ParamsError(
            f"calibration did not converge (eq. 1 bias {bias_left * 100:.2f} cm, "
            f"eq. 2 {bias_right * 100:.2f} cm)"
        )
    return cal


def calibrate(
    robot: RobotParams,
    mission: MissionParams,
    lengths_m: tuple[float, ...] = CALIBRATION_LENGTHS_M,
    trials: int = 3,
) -> DistanceCalibration:
    """Drive the calibration lines and fit every constant (see the module docs)."""
    uncalibrated = mission.replace(distance=mission.distance.replace(tape_end_lag_m=0.003))
    measured = []
    for i, length in enumerate(lengths_m):
        for trial in range(trials):
            seed = CALIBRATION_SEED_BASE + 100 * i + trial
            measured.append((length, measure_line(length, seed, robot, uncalibrated)))
    return fit_calibration(
        measured,
        speed_ratio=free_run_speed_ratio(robot, CALIBRATION_SEED_BASE),
        h_m=mission.bangbang.h_m,
        wheel_base_m=robot.nominal.wheel_base_m,  # the firmware author's figure, not the truth
        default_lag_m=uncalibrated.distance.tape_end_lag_m,
    )


@dataclass
class TableRow:
    actual_m: float
    estimates: dict[str, list[float]]  # estimator -> one value per trial

    def as_dict(self) -> dict[str, object]:
        row: dict[str, object] = {"actual_cm": round(self.actual_m * 100, 4)}
        for name, values in self.estimates.items():
            row[f"{name}_cm"] = round(fmean(values) * 100, 4)
            row[f"{name}_sd_cm"] = round(pstdev(values) * 100, 4)
            row[f"{name}_error_pct"] = round(
                100 * fmean(abs(v / self.actual_m - 1) for v in values), 4
            )
        return row


def distance_table(
    lengths_m: tuple[float, ...],
    trials: int,
    robot: RobotParams,
    mission: MissionParams,
    estimators: tuple[str, ...] = ("raw", "eq1", "eq2", "eq7", "eq8", "odometry"),
) -> dict[str, object]:
    """The Table I experiment: each length driven ``trials`` times (seeds 0..trials-1)."""
    rows = []
    for i, length in enumerate(lengths_m):
        est: dict[str, list[float]] = {name: [] for name in estimators}
        for trial in range(trials):
            seg = measure_line(length, 1000 * i + trial, robot, mission)
            for name in estimators:
                est[name].append(estimate_m(seg, name, mission.distance))
        rows.append(TableRow(length, est))
    mean_abs = {
        name: round(
            100 * fmean(abs(v / r.actual_m - 1) for r in rows for v in r.estimates[name]), 4
        )
        for name in estimators
    }
    return {
        "follower": mission.follower,
        "trials": trials,
        "calibration": mission.distance.as_dict(),
        "rows": [r.as_dict() for r in rows],
        "mean_abs_error_pct": mean_abs,
    }


def format_table(result: dict, estimators: tuple[str, ...] = TABLE_ESTIMATORS) -> str:
    """The table as text, laid out like the paper's Table I (one column per length)."""
    rows = result["rows"]
    names = {
        "raw": "Length from wheel encoder",
        "eq2": "Length from eq. (2)",
        "eq8": "Length from eq. (8)",
        "odometry": "Length from odometry",
        "eq1": "Length from eq. (1)",
        "eq7": "Length from eq. (7)",
    }
    width = 12
    lines = [
        f"{'Type of length (cm)':<28}"
        + "".join(f"{'test ' + str(i + 1):>{width}}" for i in range(len(rows)))
    ]
    lines.append(f"{'Actual length':<28}" + "".join(f"{r['actual_cm']:>{width}.2f}" for r in rows))
    for name in estimators:
        lines.append(
            f"{names[name]:<28}"
            + "".join(f"{r[name + '_cm']:>7.2f}±{r[name + '_sd_cm']:<4.2f}" for r in rows)
        )
    lines.append("")
    lines.append(
        f"mean absolute error, % ({result['follower']} follower, {result['trials']} trials each):"
    )
    for name in estimators:
        lines.append(f"  {name:<9} {result['mean_abs_error_pct'][name]:.3f}")
    return "\n".join(lines)


def write_calibration_toml(path: Path, cal: DistanceCalibration, note: str) -> None:
    """Write a calibration file that ``--calibration`` reads back (top-level keys)."""
    lines = [f"# {line}" for line in note.splitlines()]
    lines += [f"{name} = {value!r}" for name, value in cal.as_dict().items()]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")
