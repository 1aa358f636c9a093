"""Section V experiments: calibrating the distance constants, and the paper's Table I.

Simulator side. A *calibration line* is a straight tape of known length from the start
point to a dead end. The robot calibrates its sensors, follows the line and stops where it
ends; its controller measures the one segment (wheel distances, corrective rotations,
odometry). Everything fitted here uses only those measurements and the known lengths, as a
user with a tape measure would on a real robot.

**The experiment** (:func:`distance_table`) is run as one would run it on a bench: one
robot (its manufacturing errors drawn once, from ``robot_seed``, then fixed), every trial a
fresh placement on the start (heading and lateral offset drawn within the
:class:`Placement` spreads), a fresh seed (sensor spread, noise); the calibration's lines
and squares never share a seed or a placement stream with the table's.

**The calibration** (:func:`calibrate`), in this order:

1. ``speed_ratio`` (for R, eq. 3): both motors at the same duty on the bare floor for a
   few seconds; the ratio of the wheels' encoder counts.
2. UMBmark (Borenstein & Feng 1996), on tape: the robot follows a square of tape clockwise
   and anticlockwise for two laps; each lap turns it by exactly 2 pi, and each side's
   direction, read by the odometry on both laps, tells how far the encoders believe it
   turned. The two directions give the wheel-diameter ratio ``E_d`` (what the clockwise
   and anticlockwise laps disagree on) and the wheel-base scale ``E_b`` (what they agree
   on): see :func:`umbmark_fit`. The odometry uses them from then on.
3. The lines: ``tape_end_lag_m`` and ``odometry_scale`` from a straight-line fit of the
   dead-reckoned length against the known length, ``odo = L / scale + lag`` (the offset is
   what the array's reading of a tape's end is off by, the slope the encoders' overcount:
   tyre creep and the wheels' mean diameter); every measurement is corrected by the offset
   before the fits below. ``raw_scale``: the one scale that makes raw encoder distance
   unbiased (least squares through the origin), the calibration-only baseline.
4. ``f_lc_m``, ``f_rc_m`` (F_C): mean distance of a wheel in the rotations where it is the
   outer wheel; ``k_m`` (K): mean of (inner - outer), both wheels; ``f_ll_m``, ``f_rl_m``
   (F_L): the outer wheel's chord during a rotation. All from the follower's recorded
   rotations. ``c_left``, ``c_right`` (C): least squares of eq. (1) / (2) against the known
   lengths, the only constants that need them. ``h_m``: the follower's own trigger offset.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from statistics import fmean, pstdev, stdev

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
from linefollow_sim.robot.params import ActualParams, RobotParams, RobotTruth
from linefollow_sim.robot.world import World
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import BUILTIN, FirmwareSpec, RunSpec, SimParams
from linefollow_sim.track.model import Maze
from linefollow_sim.track.raster import rasterise

# The table's rows, in the paper's order and beyond it (see controller.distance). The raw
# rows are the encoders' own reading from the start to the tape end the array detects,
# nothing fitted; each fitted correction is then a row of its own, cumulative: the
# tape-end offset, the creep term, one scale (see :func:`table_estimate`).
TABLE_ESTIMATORS = (
    "raw_left",
    "raw_right",
    "raw",
    "raw_tape_end",
    "raw_creep",
    "raw_scaled",
    "eq1",
    "eq8",
    "eq2",
    "eq7",
    "eq_mean",
    "odometry",
)
ROW_NAMES = {
    "raw_left": "Encoder, left wheel",
    "raw_right": "Encoder, right wheel",
    "raw": "Encoder, mean of wheels",
    "raw_tape_end": " - tape-end offset *",
    "raw_creep": " - tape-end, creep *",
    "raw_scaled": " - both, x scale *",
    "eq1": "Eq. (1), left wheel",
    "eq8": "Eq. (8), left wheel",
    "eq2": "Eq. (2), right wheel",
    "eq7": "Eq. (7), right wheel",
    "eq_mean": "Mean of eqs. (7), (8) *",
    "odometry": "Odometry *",
}
TABLE_I_LENGTHS_M = (0.10, 0.14, 0.08)
# The paper's Table I (cm): actual, length from wheel encoder, length from formula.
PAPER_TABLE_I_CM = ((10.0, 10.23, 10.02), (14.0, 14.14, 14.04), (8.0, 7.90, 7.99))
CALIBRATION_LENGTHS_M = (0.12, 0.2, 0.35, 0.5, 0.7, 0.9, 1.2)
CALIBRATION_SEED_BASE = 10_000  # calibration seeds never overlap the experiments' seeds
SQUARE_SIDE_M = 0.8
BANGBANG_MIN_H_M = 0.004  # below it eqs. (1)/(2) cannot be fitted (check_follower_h)
SQUARE_LAPS = 2
# The streams the placements are drawn from: calibration and table apart.
_CALIBRATION_PLACEMENTS = 1
_TABLE_PLACEMENTS = 2


@dataclass(frozen=True)
class Placement:
    """How a person puts the robot on the start: heading and lateral offset, each drawn
    uniformly within +- its spread. Defaults: a careful person, by eye."""

    heading_rad: float = math.radians(4.0)
    lateral_m: float = 0.002

    def __post_init__(self) -> None:
        if not (0.0 <= self.heading_rad <= 0.35 and 0.0 <= self.lateral_m <= 0.02):
            raise ParamsError(
                "placement spreads: heading 0..20 degrees, lateral 0..20 mm "
                f"(got {math.degrees(self.heading_rad):g} degrees, {self.lateral_m * 1000:g} mm)"
            )

    def draw(self, rng: np.random.Generator) -> tuple[float, float]:
        """(lateral_m, heading_rad) of one placement."""
        lateral, heading = rng.uniform(-1.0, 1.0, 2)
        return float(lateral) * self.lateral_m, float(heading) * self.heading_rad

    def as_dict(self) -> dict[str, float]:
        return {
            "heading_spread_deg": math.degrees(self.heading_rad),
            "lateral_spread_mm": self.lateral_m * 1000,
        }


def robot_instance(robot: RobotParams, seed: int) -> RobotParams:
    """One robot off the line: its manufacturing errors drawn once from ``seed`` (within
    ``robot.tolerance``, keeping any figure ``robot.actual`` fixes), then fixed."""
    truth = RobotTruth.draw(robot, np.random.default_rng(seed))
    return dataclasses.replace(robot, actual=ActualParams(**truth.as_dict()))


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


def square_maze(side_m: float, clockwise: bool) -> Maze:
    """UMBmark's square, in tape: the start in the middle of the south side, the robot
    facing east (anticlockwise) or west (clockwise). A closed course, which no maze file
    can describe (a file's start is a dead end)."""
    h = side_m / 2
    points = {
        "S": (0.0, 0.0),
        "SE": (h, 0.0),
        "NE": (h, side_m),
        "NW": (-h, side_m),
        "SW": (-h, 0.0),
    }
    ring = ("S", "SW", "NW", "NE", "SE") if clockwise else ("S", "SE", "NE", "NW", "SW")
    edges = tuple((ring[i], ring[(i + 1) % 5]) for i in range(5))
    name = f"umbmark-{side_m * 100:g}cm-{'cw' if clockwise else 'ccw'}"
    return Maze(
        name=name,
        points=points,
        edges=edges,
        start="S",
        goal="NE",
        end_zone_size_m=0.0,
        source=f"<{name}>",
    )


def _spec(
    maze: Maze,
    seed: int,
    robot: RobotParams,
    mission: MissionParams,
    placement: tuple[float, float],
    max_time_s: float,
) -> RunSpec:
    lateral, heading = placement
    return RunSpec(
        maze=maze,
        robot=robot,
        firmware=FirmwareSpec(BUILTIN, mission.replace(algorithm="measure-line")),
        sim=SimParams(
            max_time_s=max_time_s,
            fast_run=False,
            start_lateral_m=lateral,
            start_heading_rad=heading,
        ),
        seed=seed,
    )


def line_spec(
    length_m: float,
    seed: int,
    robot: RobotParams,
    mission: MissionParams,
    placement: tuple[float, float] = (0.0, 0.0),
) -> RunSpec:
    """The run of one calibration line: follow it, stop where it ends, no fast run.
    ``placement``: (lateral_m, heading_rad) off the start."""
    return _spec(line_maze(length_m), seed, robot, mission, placement, 30 + 20 * length_m)


def measure_line(
    length_m: float,
    seed: int,
    robot: RobotParams,
    mission: MissionParams,
    placement: tuple[float, float] = (0.0, 0.0),
) -> Segment:
    """Drive one calibration line; return the firmware's measured segment."""
    spec = line_spec(length_m, seed, robot, mission, placement)
    return _measured(spec, f"calibration line {length_m * 100:g} cm, seed {seed}")[0]


def _measured(spec: RunSpec, what: str) -> list[Segment]:
    result = simulate(spec, floor=rasterise(spec.maze))
    record = FirmwareRecord.from_report(result.firmware)
    segments = [s for s in record.segments if s.end_event >= 0]
    fw_status = result.firmware.get("status")
    if fw_status not in (EXPLORED, FINISHED) or not segments:
        raise ParamsError(
            f"{what}: the robot did not finish "
            f"({result.status}: {result.reason or result.firmware.get('reason', '')}); "
            "this robot or controller cannot follow a plain line"
        )
    return segments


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


# -- UMBmark ----------------------------------------------------------------------------


@dataclass(frozen=True)
class Lap:
    """What the encoders say of whole laps round the square: the rotation they believe
    (rad, the true one is +-2 pi) and both wheels' distance summed (m), per lap."""

    rotation_rad: float
    wheel_sum_m: float


def square_laps(segments: list[Segment], clockwise: bool) -> list[Lap]:
    """Every pair of passes along the same side, one lap apart: the change in the side's
    odometry direction, and the wheels' travel in between."""
    sign = -1.0 if clockwise else 1.0
    sides = segments[1:]  # the first runs from the start to the first corner: half a side
    laps = []
    for k in range(len(sides) - 4):
        turned = sides[k + 4].axis_rad - sides[k].axis_rad
        # The believed rotation is within a few degrees of the true 2 pi.
        turned += 2 * math.pi * round((sign * 2 * math.pi - turned) / (2 * math.pi))
        wheels = sum(s.left_m + s.right_m for s in sides[k + 1 : k + 5])
        laps.append(Lap(turned, wheels))
    return laps


def umbmark_fit(
    anticlockwise: list[Lap], clockwise: list[Lap], wheel_base_m: float
) -> tuple[float, float]:
    """(E_d, E_b) from laps both ways round a closed course (UMBmark's two directions).

    With the left wheel covering ``(1 - d)`` and the right ``(1 + d)`` times its encoder
    distance and the true base ``E_b B``, a lap of wheel distances L, R turns the robot by
    ``((R - L) + d (R + L)) / (E_b B) = +-2 pi``; the encoders believe ``psi = (R - L) / B``.
    So ``B psi + d S = +-2 pi E_b B`` (S = R + L) both ways round:
    ``E_b = (psi_ccw - psi_cw) / (4 pi)`` and ``d = -B (psi_ccw + psi_cw) / (2 S)``,
    ``E_d = (1 + d) / (1 - d)``. Every lap in the lists is averaged.
    """
    if not anticlockwise or not clockwise:
        raise ParamsError("UMBmark needs at least one lap each way round")
    psi_ccw = fmean(lap.rotation_rad for lap in anticlockwise)
    psi_cw = fmean(lap.rotation_rad for lap in clockwise)
    wheels = fmean(lap.wheel_sum_m for lap in anticlockwise + clockwise)
    e_b = (psi_ccw - psi_cw) / (4 * math.pi)
    d = -wheel_base_m * (psi_ccw + psi_cw) / (2 * wheels)
    return (1 + d) / (1 - d), e_b


def umbmark(
    robot: RobotParams,
    mission: MissionParams,
    runs: int = 2,
    placement: Placement | None = None,
    side_m: float = SQUARE_SIDE_M,
) -> dict[str, float]:
    """Drive the square ``runs`` times each way (``SQUARE_LAPS`` laps a run) and fit E_d,
    E_b (:func:`umbmark_fit`): ``{"wheel_ratio", "wheel_base_scale", "laps"}``."""
    placement = placement or Placement()
    rng = np.random.default_rng([CALIBRATION_SEED_BASE, _CALIBRATION_PLACEMENTS, 1])
    corners = 4 * SQUARE_LAPS + 1
    square = mission.replace(stop_at_point=corners)
    laps: dict[bool, list[Lap]] = {True: [], False: []}
    for clockwise in (False, True):
        maze = square_maze(side_m, clockwise)
        for run in range(runs):
            seed = CALIBRATION_SEED_BASE + 5000 + 10 * run + int(clockwise)
            spec = _spec(maze, seed, robot, square, placement.draw(rng), 60 + 40 * side_m * 4)
            segments = _measured(spec, f"UMBmark square {'cw' if clockwise else 'ccw'} {run}")
            if len(segments) < corners:
                raise ParamsError(f"UMBmark square: the robot stopped at corner {len(segments)}")
            laps[clockwise] += square_laps(segments, clockwise)
    e_d, e_b = umbmark_fit(laps[False], laps[True], robot.nominal.wheel_base_m)
    return {"wheel_ratio": e_d, "wheel_base_scale": e_b, "laps": len(laps[False] + laps[True])}


# -- the lines ---------------------------------------------------------------------------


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


def _apart_from_length(values: list[float], lengths: list[float]) -> float:
    """How far ``values`` vary apart from a straight line in the lengths (their residual's
    standard deviation): a column the length and offset already explain cannot be fitted
    beside them (rotations that grow exactly with the length, as on synthetic lines)."""
    design = np.array([lengths, [1.0] * len(lengths)]).T
    coef = np.linalg.lstsq(design, np.array(values), rcond=None)[0]
    return float(np.std(np.array(values) - design @ coef))


def _least_squares_c(
    corrected: list[tuple[float, Segment]], cal: DistanceCalibration, wheel: str
) -> float:
    """Eq. (1)'s (``wheel`` left) or eq. (2)'s C by least squares over the lines:
    D = C W_lin + F_L N_outer, so C = sum(a (L - b)) / sum(a^2)."""
    num = den = 0.0
    for length, seg in corrected:
        if wheel == "left":
            a = linear_part_m(seg.left_m, cal.f_lc_m, cal.k_m, seg.n_right, seg.n_left, seg.n_left)
            b = cal.f_ll_m * seg.n_right
        else:
            a = linear_part_m(
                seg.right_m, cal.f_rc_m, cal.k_m, seg.n_right, seg.n_left, seg.n_right
            )
            b = cal.f_rl_m * seg.n_left
        num += a * (length - b)
        den += a * a
    return num / den


def fit_calibration(
    measured: list[tuple[float, Segment]],
    base: DistanceCalibration,
    default_lag_m: float,
) -> DistanceCalibration:
    """Fit the Section V constants from (known length, measured segment) pairs.

    ``base`` carries what was found before the lines: speed ratio, h, B, E_d and E_b.
    """
    wheel_base_m = base.wheel_base_m
    lengths = [length for length, _ in measured]
    speeds = [seg.end_mps for _, seg in measured]
    odo = [estimate_m(seg, "odometry", base) for _, seg in measured]
    if len(set(lengths)) < 2:
        raise ParamsError("calibration needs lines of at least two lengths")
    # odo = L / scale + lag + creep * v: the tape's end read late by a fixed distance, the
    # encoders leading the ground by a time (tyre creep), both at the end point. The creep
    # term only where the end speeds differ enough to tell it from the lag.
    spread = pstdev(speeds)
    # And a distance per corrective rotation (gear backlash at each stop), where the
    # lines' rotation counts differ enough to tell it from the offset.
    rotations = [float(seg.n_right + seg.n_left) for _, seg in measured]
    with_creep = spread > 0.03
    with_rotations = _apart_from_length(rotations, lengths) > 0.5
    columns = [lengths, [1.0] * len(lengths)]
    columns += ([speeds] if with_creep else []) + ([rotations] if with_rotations else [])
    coef = np.linalg.lstsq(np.array(columns).T, np.array(odo), rcond=None)[0]
    slope, lag = float(coef[0]), float(coef[1])
    creep = float(coef[2]) if with_creep else 0.0
    per_rotation = float(coef[2 + with_creep]) if with_rotations else 0.0
    corrected = [(length, _shift(seg, -lag - creep * seg.end_mps)) for length, seg in measured]
    lefts = [r for _, seg in corrected for r in seg.left_rotations]
    rights = [r for _, seg in corrected for r in seg.right_rotations]

    def mean(values: list[float]) -> float:
        return fmean(values) if values else 0.0

    f_lc = mean([dl for dl, _ in rights])  # left wheel outer in right rotations
    f_rc = mean([dr for _, dr in lefts])
    k_left = mean([dl for dl, _ in lefts]) - f_lc if lefts and rights else 0.0
    k_right = mean([dr for _, dr in rights]) - f_rc if lefts and rights else 0.0
    raws = [seg.raw_m for _, seg in corrected]
    cal = base.replace(
        f_lc_m=f_lc,
        f_rc_m=f_rc,
        k_m=0.5 * (k_left + k_right),
        f_ll_m=_chord_along(rights, outer_left=True, wheel_base_m=wheel_base_m),
        f_rl_m=_chord_along(lefts, outer_left=False, wheel_base_m=wheel_base_m),
        tape_end_lag_m=default_lag_m + lag,
        creep_lag_s=base.creep_lag_s + creep,
        odometry_scale=1.0 / slope,
        odometry_per_rotation_m=base.odometry_per_rotation_m + per_rotation,
        raw_scale=sum(r * L for r, L in zip(raws, lengths)) / sum(r * r for r in raws),
    )

    cal = cal.replace(
        c_left=_least_squares_c(corrected, cal, "left"),
        c_right=_least_squares_c(corrected, cal, "right"),
    )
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
    placement: Placement | None = None,
    square_runs: int = 2,
) -> DistanceCalibration:
    """Calibrate as the module docs say: free run, UMBmark square (``square_runs`` each
    way; 0 skips it), then the lines (each length ``trials`` times)."""
    check_follower_h(mission)
    placement = placement or Placement()
    base = mission.distance.replace(
        follower=mission.follower,
        h_m=mission.follower_h_m(),
        speed_ratio=free_run_speed_ratio(robot, CALIBRATION_SEED_BASE),
        wheel_base_m=robot.nominal.wheel_base_m,  # the firmware author's figure, not the truth
        tape_end_lag_m=0.0,
        creep_lag_s=0.0,
        wheel_ratio=1.0,
        wheel_base_scale=1.0,
    )
    if square_runs:
        fit = umbmark(robot, mission.replace(distance=base), square_runs, placement)
        base = base.replace(
            wheel_ratio=fit["wheel_ratio"], wheel_base_scale=fit["wheel_base_scale"]
        )
    lines_mission = mission.replace(distance=base)
    rng = np.random.default_rng([CALIBRATION_SEED_BASE, _CALIBRATION_PLACEMENTS, 0])
    measured = []
    for i, length in enumerate(lengths_m):
        for trial in range(trials):
            seed = CALIBRATION_SEED_BASE + 100 * i + trial
            segment = measure_line(length, seed, robot, lines_mission, placement.draw(rng))
            measured.append((length, segment))
    return fit_calibration(measured, base, default_lag_m=base.tape_end_lag_m)


def end_correction_m(seg: Segment, cal: DistanceCalibration) -> tuple[float, float]:
    """(tape-end offset, creep) the firmware took off the segment's end (m), from the
    calibration it ran with: the fitted ``tape_end_lag_m``, and ``creep_lag_s`` times the
    speed at the end (0 where the analog fall did not place the end: no creep applied)."""
    return cal.tape_end_lag_m, cal.creep_lag_s * seg.end_mps


def table_estimate(seg: Segment, name: str, cal: DistanceCalibration) -> float:
    """One Table I row's length of a measured segment (m).

    The firmware closes a dead end's segment at the tape's end it detects, moved back by
    the fitted offset and creep term; the ``raw*`` rows add those back: ``raw`` (and
    ``raw_left``, ``raw_right``) is the encoder counts x nominal circumference / counts
    per turn from the start to the tape's end as the array detects it, nothing fitted
    (to within the cosine of the heading off the line, micrometres);
    ``raw_tape_end`` takes off the fitted offset, ``raw_creep`` the creep term too (the
    firmware's own segment), ``raw_scaled`` multiplies that by the fitted scale. The
    equations' and odometry's rows start from the firmware's segment, as their constants
    were fitted on it.
    """
    lag, creep = end_correction_m(seg, cal)
    if name == "raw":
        return seg.raw_m + lag + creep
    if name == "raw_left":
        return seg.left_m + lag + creep
    if name == "raw_right":
        return seg.right_m + lag + creep
    if name == "raw_tape_end":
        return seg.raw_m + creep
    if name == "raw_creep":
        return seg.raw_m
    return estimate_m(seg, name, cal)


def check_follower_h(mission: MissionParams) -> None:
    """Refuse, before any run, a conditional-rotation follower whose trigger offset h
    reaches half the tape width the firmware expects: the array's centre then leaves the
    tape before a rotation, and corners read as dead ends (measured on the UMBmark square:
    h = 9.4 mm laps it on all four robots, 10 mm stops at the fifth corner, 12 mm at the
    fourth to sixth). The rolling bang-bang follower also below ``BANGBANG_MIN_H_M``.
    Measured to run (one robot, the paper's lengths): the paper's follower at h = 2, 6,
    9 and 9.4 mm, bang-bang at 4, 5, 6, 9 and 9.4 mm."""
    if mission.follower not in ("paper", "bangbang"):
        return
    h, half = mission.follower_h_m(), mission.line_width_m / 2
    if mission.follower == "bangbang" and h < BANGBANG_MIN_H_M:
        raise ParamsError(
            f"bangbang follower: h = {h * 1000:g} mm is below {BANGBANG_MIN_H_M * 1000:g} mm: "
            "the rolling follower then turns so often that eqs. (1) and (2), which leave "
            "out the inner wheel's travel in a rotation, cannot be fitted to the "
            "calibration lines (measured: at 2 and 3 mm their bias stays above 1 cm); use "
            "h of 4 mm or more, or the paper's follower, which stops to rotate"
        )
    if h >= half:
        raise ParamsError(
            f"{mission.follower} follower: h = {h * 1000:g} mm reaches half the tape width "
            f"({half * 1000:g} mm, line_width_m = {mission.line_width_m * 1000:g} mm): the "
            "array's centre leaves the tape before the robot rotates and corners read as "
            f"dead ends; use h below {half * 1000:g} mm (or a wider tape)"
        )


# -- the table ---------------------------------------------------------------------------


@dataclass
class TableRow:
    actual_m: float
    estimates: dict[str, list[float]]  # estimator -> one value per trial

    def cell(self, name: str) -> dict[str, object]:
        values = self.estimates[name]
        return {
            "mean_cm": round(fmean(values) * 100, 4),
            "sd_cm": round((stdev(values) if len(values) > 1 else 0.0) * 100, 4),
            "n": len(values),
            "mean_abs_error_pct": round(100 * fmean(abs(v / self.actual_m - 1) for v in values), 4),
            "values_cm": [round(v * 100, 4) for v in values],
        }

    def as_dict(self) -> dict[str, object]:
        return {
            "actual_cm": round(self.actual_m * 100, 4),
            "estimates": {name: self.cell(name) for name in self.estimates},
        }


def measure_rows(
    lengths_m: tuple[float, ...],
    trials: int,
    robot: RobotParams,
    mission: MissionParams,
    placement: Placement,
    estimators: tuple[str, ...] = TABLE_ESTIMATORS,
    robot_index: int = 0,
) -> list[TableRow]:
    """Each length driven ``trials`` times by one robot, each a fresh seed and placement
    (seeds ``100000 robot_index + 1000 i + trial``; placements from their own stream)."""
    rng = np.random.default_rng([CALIBRATION_SEED_BASE, _TABLE_PLACEMENTS, robot_index])
    rows = []
    for i, length in enumerate(lengths_m):
        est: dict[str, list[float]] = {name: [] for name in estimators}
        for trial in range(trials):
            seed = 100_000 * robot_index + 1000 * i + trial
            seg = measure_line(length, seed, robot, mission, placement.draw(rng))
            for name in estimators:
                est[name].append(table_estimate(seg, name, mission.distance))
        rows.append(TableRow(length, est))
    return rows


def distance_table(
    lengths_m: tuple[float, ...],
    trials: int,
    robot: RobotParams,
    mission: MissionParams,
    placement: Placement | None = None,
    estimators: tuple[str, ...] = TABLE_ESTIMATORS,
    robots: int = 0,
    robot_seed: int = 1,
    progress: Callable[[str], None] | None = None,
) -> dict[str, object]:
    """The Table I experiment.

    ``robots`` 0: the one robot ``robot`` describes, with the calibration in ``mission``.
    ``robots`` N > 0: N robots off the line (:func:`robot_instance`, seeds ``robot_seed``
    ..), each calibrated on its own (:func:`calibrate`) and driven ``trials`` times per
    length; the cells pool them (n = N x trials), like with like: every length the same
    robots, placements drawn the same way.
    """
    check_follower_h(mission)
    placement = placement or Placement()
    say = progress or (lambda _msg: None)
    pooled: list[TableRow] = [TableRow(length, {e: [] for e in estimators}) for length in lengths_m]
    instances = []
    fleet = range(robots) if robots else [0]
    for k in fleet:
        inst, inst_mission = robot, mission
        if robots:
            inst = robot_instance(robot, robot_seed + k)
            say(f"robot {k + 1}/{robots}: calibrating")
            inst_mission = mission.replace(distance=calibrate(inst, mission, placement=placement))
        say(f"robot {k + 1}/{len(fleet)}: {len(lengths_m)} lengths x {trials} trials")
        for row, mine in zip(
            pooled, measure_rows(lengths_m, trials, inst, inst_mission, placement, estimators, k)
        ):
            for name in estimators:
                row.estimates[name] += mine.estimates[name]
        instances.append(
            {
                "robot_seed": robot_seed + k if robots else None,
                "actual": dataclasses.asdict(inst.actual),
                "calibration": inst_mission.distance.as_dict(),
            }
        )

    def mean_abs(selected: list[TableRow]) -> dict[str, float]:
        return {
            name: round(
                100 * fmean(abs(v / r.actual_m - 1) for r in selected for v in r.estimates[name]),
                4,
            )
            for name in estimators
        }

    table_i = [r for r in pooled if any(abs(r.actual_m - t) < 1e-9 for t in TABLE_I_LENGTHS_M)]
    return {
        "follower": mission.follower,
        "trials": trials,
        "robots": len(fleet),
        "n_per_cell": len(fleet) * trials,
        "placement": placement.as_dict(),
        "robot_instances": instances,
        "rows": [r.as_dict() for r in pooled],
        "mean_abs_error_pct": mean_abs(pooled),
        "table_i_mean_abs_error_pct": mean_abs(table_i) if table_i else None,
        "paper_table_i_cm": [
            {"actual_cm": a, "encoder_cm": e, "formula_cm": f} for a, e, f in PAPER_TABLE_I_CM
        ],
    }


def format_table(result: dict, estimators: tuple[str, ...] = TABLE_ESTIMATORS) -> str:
    """The table as text, laid out like the paper's Table I (one column per length), each
    cell mean +- sd over the trials, the last column the mean absolute error."""
    rows = result["rows"]
    label_w, width = 28, 14
    n = result["n_per_cell"]
    lines = [
        f"{'Type of length (cm)':<{label_w}}"
        + "".join(f"{'test ' + str(i + 1):>{width}}" for i in range(len(rows)))
        + f"{'error %':>10}"
    ]
    lines.append(
        f"{'Actual length':<{label_w}}" + "".join(f"{r['actual_cm']:>{width}.2f}" for r in rows)
    )
    for name in estimators:
        cells = "".join(
            f"{r['estimates'][name]['mean_cm']:>8.2f}±{r['estimates'][name]['sd_cm']:<5.2f}"
            for r in rows
        )
        lines.append(
            f"{ROW_NAMES[name]:<{label_w}}{cells}{result['mean_abs_error_pct'][name]:>10.3f}"
        )
    paper = {round(a, 4): (e, f) for a, e, f in PAPER_TABLE_I_CM}
    if any(round(r["actual_cm"], 4) in paper for r in rows):
        for label, k in (("Paper: wheel encoder", 0), ("Paper: formula", 1)):
            cells = "".join(
                f"{paper[round(r['actual_cm'], 4)][k]:>{width}.2f}"
                if round(r["actual_cm"], 4) in paper
                else f"{'':>{width}}"
                for r in rows
            )
            lines.append(f"{label:<{label_w}}{cells}")
    place = result["placement"]
    lines.append("")
    lines.append(
        f"{result['follower']} follower; mean ± sd of {n} trials per length "
        f"({result['robots']} robot{'s' if result['robots'] > 1 else ''}, each calibrated on "
        f"its own lines), each a fresh placement (heading within "
        f"±{place['heading_spread_deg']:g} degrees, lateral ±{place['lateral_spread_mm']:g} "
        "mm) and seed; error: mean absolute, all lengths."
    )
    lines.append("* beyond the paper")
    table_i = result.get("table_i_mean_abs_error_pct")
    if table_i:
        lines.append("")
        lines.append("Mean absolute error on the paper's Table I lengths (10, 14, 8 cm), %:")
        lines.append("  paper: encoder 1.5, formula 0.2 (one run each)")
        lines.append("  here:  " + ", ".join(f"{name} {table_i[name]:.3f}" for name in estimators))
    return "\n".join(lines)


def write_calibration_toml(path: Path, cal: DistanceCalibration, note: str) -> None:
    """Write a calibration file that ``--calibration`` reads back (top-level keys)."""
    from linefollow_sim.toml_params import toml_value

    lines = [f"# {line}" for line in note.splitlines()]
    lines += [f"{name} = {toml_value(value)}" for name, value in cal.as_dict().items()]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")
