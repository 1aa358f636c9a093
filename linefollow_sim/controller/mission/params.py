"""The built-in firmware's parameters: speeds, distances, guards, follower and navigator.

Distances in m, angles in rad, duties -1..1. Every value is checked when the object is
built (see :mod:`linefollow_sim.controller.params`).
"""

import math

from linefollow_sim.controller.distance import ESTIMATORS, DistanceCalibration
from linefollow_sim.controller.follow import BangBangParams, PaperParams, PidParams
from linefollow_sim.controller.mapping import MappingParams
from linefollow_sim.controller.mission.contest import ContestParams
from linefollow_sim.controller.params import Param, Params

ALGORITHMS = (
    "mapping",
    "preference",
    "left-hand",
    "right-hand",
    "measure-line",
    "race",
    "follow",
)
FOLLOWERS = ("pid", "bangbang", "paper")
RACE_MAX_SAMPLES = 20000  # the learnt course's samples at most (4 lists of 4-byte floats)


def _duty(name: str, default: float, doc: str) -> Param:
    return Param(name, default, "duty", doc, lo=0.0, hi=1.0, lo_open=True)


def _angle(name: str, degrees: float, doc: str, hi: float = 2 * math.pi) -> Param:
    return Param(name, math.radians(degrees), "rad", doc, lo=0.0, hi=hi, lo_open=True)


def _length(name: str, default: float, doc: str, hi: float = 0.5, lo_open: bool = True) -> Param:
    return Param(name, default, "m", doc, lo=0.0, hi=hi, lo_open=lo_open)


class MissionParams(Params):
    """Everything the built-in firmware (:class:`Mission`) can be told. See FIELDS."""

    FIELDS = (
        Param(
            "algorithm",
            "mapping",
            "",
            "how the robot explores: Section III mapping, Section II preference array, a "
            "hand rule with path reduction, or one calibration line",
            choices=ALGORITHMS,
        ),
        Param(
            "preference",
            "left",
            "",
            "Section II sequence: left (Left-Front-Right-Down) or right (Right-Front-Left-Down)",
            choices=("left", "right"),
        ),
        Param(
            "race_duty",
            0.9,
            "duty",
            "race: the follower's cruise duty on a circuit (the bundled circuit: 1.0 laps "
            "2.5 % faster, 0.9 leaves the outer wheel room to steer)",
            lo=0.05,
            hi=1.0,
        ),
        Param(
            "race_lost_m",
            0.06,
            "m",
            "race: keep the last command this far without the line, then back up to find it",
            lo=0.0,
            hi=1.0,
        ),
        Param(
            "race_back_m",
            0.3,
            "m",
            "race: back up at most this far to find a lost line again, then stop lost",
            lo=0.0,
            hi=2.0,
        ),
        Param(
            "race_max_recoveries",
            20,
            "",
            "race: after this many losses of the line, stop lost (a line that is no circuit)",
            lo=0,
            hi=10000,
        ),
        Param(
            "race_slow_down",
            0.9,
            "",
            "race: after each loss of the line, the cruise is this share of what it was",
            lo=0.3,
            hi=1.0,
        ),
        Param(
            "race_mode",
            "profile",
            "",
            "race: learn the course on a first lap at race_learn_duty, then drive a speed "
            "profile on it (profile); or follow at race_duty throughout (fixed)",
            choices=("profile", "fixed"),
        ),
        _duty("race_learn_duty", 0.5, "race: the learning lap's duty (safe on 8 cm corners)"),
        # The nominal figures the profile is planned with: the datasheets', not the robot's
        # truth (robot/params.py's defaults come from the same sheets).
        Param(
            "race_top_mps",
            1.206,
            "m/s",
            "race: speed at full duty (30:1 Micro Metal Gearmotor MP 6V: 720 rpm, 32 mm wheel)",
            lo=0.05,
            hi=20.0,
        ),
        Param(
            "race_motor_mps2",
            24.3,
            "m/s^2",
            "race: the motors' acceleration from standstill, falling to 0 at race_top_mps "
            "(2 x 0.0324 N m stall / 16 mm over 120 g + the wheels' inertia)",
            lo=0.1,
            hi=1000.0,
        ),
        Param(
            "race_grip_mps2",
            6.67,
            "m/s^2",
            "race: what the tyres hold, mu g f (silicone on melamine mu 0.8, 85 % of the "
            "weight on the wheels)",
            lo=0.1,
            hi=100.0,
        ),
        Param(
            "race_corner_share",
            0.8,
            "",
            "race: share of the grip the profile uses across a curve (the follower's "
            "corrections need the rest)",
            lo=0.05,
            hi=1.0,
        ),
        Param(
            "race_brake_share",
            0.8,
            "",
            "race: share of the grip the profile uses to brake and accelerate",
            lo=0.05,
            hi=1.0,
        ),
        Param(
            "race_lead_s",
            0.06,
            "s",
            "race: the speed asked for is the profile's this long ahead (the motors' lag)",
            lo=0.0,
            hi=1.0,
        ),
        # The array sees a curve 4 cm before the axle is in it, and a PID steers only once
        # the line is off centre: fed the recorded curvature ahead, the robot turns with
        # the line (the laps of the 8-10 cm circuits 3-4 % faster).
        Param(
            "race_feedforward",
            0.75,
            "",
            "race, on the profile: share of the recorded curve's wheel speed difference "
            "(under the array) fed forward to the steering",
            lo=0.0,
            hi=2.0,
        ),
        # The slew limit of a start from standstill (max_duty_rate_per_s) holds a wheel
        # back for 75 ms out of every curve: at speed, its motor's back EMF leaves it far
        # less force to spin the tyre with.
        Param(
            "race_duty_rate_per_s",
            30.0,
            "1/s",
            "race, on the profile: how fast a wheel's duty may grow",
            lo=0.0,
            hi=1e6,
            lo_open=True,
        ),
        Param(
            "race_spacing_m",
            0.01,
            "m",
            "race: the learnt course's sample spacing",
            lo=0.002,
            hi=0.1,
        ),
        Param(
            "race_course_max_m",
            20.0,
            "m",
            "race: the longest lap the firmware records (longer: the fixed-duty follower)",
            lo=0.5,
            hi=200.0,
        ),
        _length(
            "race_align_m",
            0.1,
            "race: a marker or a curve moves the position along the course at most this far",
            1.0,
        ),
        Param(
            "records",
            True,
            "",
            "keep every junction and segment for the report (the simulator grades them); "
            "false on a robot's small heap: the mission runs the same without them",
        ),
        Param(
            "stop_at_point",
            0,
            "",
            "measure-line: stop at this point (0: where the line ends)",
            lo=0,
            hi=10000,
        ),
        Param("mapping", None, "", "Section III/IV mapping settings", cls=MappingParams),
        Param(
            "contest",
            None,
            "",
            "follow mode: a contest's line, start to stop box",
            cls=ContestParams,
        ),
        Param("follower", "pid", "", "line follower", choices=FOLLOWERS),
        Param("pid", None, "", "PID follower", cls=PidParams),
        Param("bangbang", None, "", "conditional rotation on the move", cls=BangBangParams),
        Param("paper", None, "", "the paper's follower: stop, rotate, go", cls=PaperParams),
        _length("line_width_m", 0.019, "tape width the firmware expects (3/4 inch)", hi=0.1),
        Param(
            "angled_ways",
            False,
            "",
            "read junctions whose ways meet at other angles than right angles "
            "(mission/angled.py; run turns it on for a maze with angled ways)",
        ),
        _length(
            "end_zone_size_m",
            0.12,
            "side of the rules' end-zone square; its centre is the goal point",
            hi=1.0,
        ),
        # Section V constants (fitted by `linefollow-sim calibrate`) and the estimator the
        # mapping uses for segment lengths.
        Param("distance", None, "", "Section V distance constants", cls=DistanceCalibration),
        Param(
            "distance_estimator",
            "odometry",
            "",
            "segment length estimator the mapping uses",
            choices=ESTIMATORS,
        ),
        _angle("calibrate_sweep_rad", 55.0, "sensor calibration: sweep this far each way", math.pi),
        _duty("calibrate_duty", 0.25, "sensor calibration sweep duty"),
        Param(
            "line_polarity",
            "auto",
            "",
            "the line darker than the floor (dark), brighter (light: a white line on black), "
            "or auto: found from the calibration sweep",
            choices=("auto", "dark", "light"),
        ),
        Param(
            "min_contrast_counts",
            150,
            "counts",
            "calibration fails below this max - min on any sensor",
            lo=1,
            hi=1 << 24,
        ),
        _duty("junction_duty", 0.25, "speed while crossing a junction and driving onto it"),
        _duty("turn_duty", 0.30, "turning in place"),
        _duty("turn_slow_duty", 0.15, "turning once the new line is in sight (less overshoot)"),
        # Longer than a 2 cm tape gap seen through the sensors' footprint: a gap is driven
        # across, not taken for a dead end (whose point comes from where the tape ended,
        # whatever this is).
        _length("gap_m", 0.025, "no tape under the array for this long: the line ended", 0.2),
        _length(
            "weak_branch_m",
            0.012,
            "all of a half of the array dark but its outermost sensor for this long (and no "
            "longer than 1.5 line widths), then over: a side branch crossed (a tape gap hid "
            "that sensor; a wide line, or one met steeply, darkens as much for longer)",
            0.05,
        ),
        _length(
            "lost_side_m",
            0.02,
            "the line lost with its centre this far or more off the array's: it left "
            "sideways, turn towards it (a tape's end leaves the array end on)",
            0.1,
        ),
        _angle("max_search_rad", 90.0, "turning towards a line lost sideways: give up after"),
        _length("end_zone_m", 0.035, "all dark for longer than this: the end zone"),
        # Past a crossing, where to look for a way straight on: from far enough that the
        # centre sensors have left a crossing tape met at 15 deg (the outer ones leave it
        # up to 3.5 pitches * tan(15 deg) = 9 mm earlier) to short of the junction centre.
        # Tape seen anywhere in that window counts: a 1 cm tape gap just past a junction
        # hides part of it, not all (the decision at its end: deciding 3 mm later, braking
        # from there, misread crossings of the paper's follower under harsh noise).
        _length("probe_from_m", 0.01, "past a crossing, tape this far on or more is a way on", 0.2),
        _length(
            "probe_ahead_m",
            0.02,
            "past a crossing, look up to this far on for a way straight on (at most: short "
            "of the junction centre less the braking lead)",
            0.2,
        ),
        _length(
            "brake_lead_m", 0.004, "start braking this far before the junction centre", 0.1, False
        ),
        _length(
            "centre_tolerance_m",
            0.003,
            "stopped farther past a junction centre than this, back up onto it to turn",
            0.1,
        ),
        _duty("back_up_duty", 0.12, "backing up onto a junction centre"),
        _length(
            "end_zone_drive_m",
            0.05,
            "after the end zone is seen, drive the axle into it",
            0.5,
            False,
        ),
        Param(
            "stopped_mps",
            0.02,
            "m/s",
            "below this wheel speed the robot counts as stopped",
            lo=0.0,
            hi=1.0,
            lo_open=True,
        ),
        _angle("min_turn_rad", 45.0, "a turn takes a line no sooner than this"),
        _angle("max_turn_rad", 150.0, "a turn that found no line by this is lost"),
        _angle("min_back_rad", 150.0, "turning round takes a line no sooner than this"),
        _angle("max_back_rad", 250.0, "turning round that found no line by this is lost"),
        _length(
            "after_turn_ignore_m", 0.01, "after a turn, ignore junctions this long", 0.5, False
        ),
        # Turn guards are measured from the line's direction, the mean encoder heading over
        # this much following before the junction, not from the heading the robot happened
        # to have (the bang-bang follower meets junctions up to 20 degrees off the line).
        _length(
            "axis_window_m",
            0.10,
            "the line's direction: mean heading over this much following",
            1.0,
        ),
        Param(
            "heading_gain_per_rad",
            1.0,
            "1/rad",
            "duty difference per rad of heading error while holding the line's direction",
            lo=0.0,
            hi=100.0,
        ),
        # A 3pi+ motor's stall force is about four times the tyre's grip, so a duty step
        # spins the wheel and the encoders count ground not covered; 8/s (0 to 0.45 in
        # 56 ms) keeps most of a start within the grip.
        Param(
            "max_duty_rate_per_s",
            8.0,
            "1/s",
            "how fast a wheel's duty may grow",
            lo=0.0,
            hi=1e6,
            lo_open=True,
        ),
        # A solver that has driven this far is taken to be circling a loop it cannot handle
        # (status outside_class), whatever its own loop check says. Not for navigators that
        # map loops (the mapping): their exploration ends by itself.
        Param(
            "max_explore_m",
            60.0,
            "m",
            "exploration budget of the solvers that cannot handle loops",
            lo=0.0,
            hi=1e5,
            lo_open=True,
        ),
    )
    algorithm: str
    preference: str
    records: bool
    race_duty: float
    race_lost_m: float
    race_back_m: float
    race_max_recoveries: int
    race_slow_down: float
    race_mode: str
    race_learn_duty: float
    race_top_mps: float
    race_motor_mps2: float
    race_grip_mps2: float
    race_corner_share: float
    race_brake_share: float
    race_lead_s: float
    race_duty_rate_per_s: float
    race_feedforward: float
    race_spacing_m: float
    race_course_max_m: float
    race_align_m: float
    stop_at_point: int
    mapping: MappingParams
    contest: ContestParams
    follower: str
    pid: PidParams
    bangbang: BangBangParams
    paper: PaperParams
    line_width_m: float
    angled_ways: bool
    end_zone_size_m: float
    distance: DistanceCalibration
    distance_estimator: str
    calibrate_sweep_rad: float
    calibrate_duty: float
    line_polarity: str
    min_contrast_counts: int
    junction_duty: float
    turn_duty: float
    turn_slow_duty: float
    gap_m: float
    weak_branch_m: float
    lost_side_m: float
    max_search_rad: float
    end_zone_m: float
    probe_from_m: float
    probe_ahead_m: float
    brake_lead_m: float
    centre_tolerance_m: float
    back_up_duty: float
    end_zone_drive_m: float
    stopped_mps: float
    min_turn_rad: float
    max_turn_rad: float
    min_back_rad: float
    max_back_rad: float
    after_turn_ignore_m: float
    axis_window_m: float
    heading_gain_per_rad: float
    max_duty_rate_per_s: float
    max_explore_m: float

    def follower_h_m(self) -> float:
        """h of the conditional-rotation followers (Section V); the bang-bang's for PID."""
        return self.paper.h_m if self.follower == "paper" else self.bangbang.h_m

    def validate(self) -> None:
        if self.min_turn_rad >= self.max_turn_rad:
            raise ValueError("min_turn_rad must be below max_turn_rad")
        if self.min_back_rad >= self.max_back_rad:
            raise ValueError("min_back_rad must be below max_back_rad")
        if self.probe_from_m >= self.probe_ahead_m:
            raise ValueError("probe_from_m must be below probe_ahead_m")
        if self.turn_slow_duty > self.turn_duty:
            raise ValueError("turn_slow_duty must not exceed turn_duty")
        if self.race_course_max_m / self.race_spacing_m > RACE_MAX_SAMPLES:
            raise ValueError(
                "race_course_max_m / race_spacing_m: at most "
                + str(RACE_MAX_SAMPLES)
                + " samples of the learnt course"
            )
