"""The built-in firmware: the robot's top-level state machine, from power-on to the end zone.

Phases (each in its own module): ``calibrate`` (sweep the array over the line, record
min/max) -> ``follow`` (a line follower in charge) -> at a junction ``crossing`` (note side
branches while the array crosses them, drive straight) -> the navigator's decision -> back
to ``follow`` (straight on) or ``to_centre`` (axle onto the junction centre by encoder
distance) -> ``stop`` -> ``turn`` (rotate in place until the array acquires the new line)
-> ``stop`` -> ``follow``. A line that ends is a dead end (turn round). Dark under the
whole array for longer than a tape width is the end zone (``end_zone``; ``reverse`` out of
it to go on mapping). ``done`` and ``lost`` end it.

Everything here comes from frames (IR counts, encoder counts, time) and the robot's own
nominal geometry; the junction positions it reports are its own dead-reckoning estimates.
A :class:`Mission` is a firmware by the run contract (``step``, ``done``, ...).
"""

import math

from linefollow_sim.controller.calibration import SensorCalibration
from linefollow_sim.controller.contract import STOP, Command, Frame, RobotGeometry
from linefollow_sim.controller.follow import BangBangFollower, PaperFollower, PidFollower
from linefollow_sim.controller.line_sensor import LineSensor
from linefollow_sim.controller.mapping import MappingNavigator
from linefollow_sim.controller.mission.calibrate import CalibratePhase
from linefollow_sim.controller.mission.crossing import CrossingPhase, ToCentrePhase
from linefollow_sim.controller.mission.end_zone import EndZonePhase, ReversePhase
from linefollow_sim.controller.mission.following import FollowPhase
from linefollow_sim.controller.mission.motion import LineAxis, SlewLimiter, WheelSpeed
from linefollow_sim.controller.mission.params import MissionParams
from linefollow_sim.controller.mission.phase import Idle, Phase
from linefollow_sim.controller.mission.turning import BackUpPhase, StopPhase, TurnPhase
from linefollow_sim.controller.navigation import Navigator
from linefollow_sim.controller.odometry import Odometry
from linefollow_sim.controller.planning import TimeModel
from linefollow_sim.controller.segments import START, Segment, SegmentRecorder
from linefollow_sim.controller.tape_end import TapeEndLocator
from linefollow_sim.controller.vocab import EXPLORE, EXPLORED, FAST, LEFT, LOST, RIGHT, RUNNING


def navigator_for(params: MissionParams) -> Navigator:
    """The built-in navigator that ``params.algorithm`` names."""
    algorithm = params.algorithm
    if algorithm == "mapping":
        nav = MappingNavigator(params.mapping)
        nav.angled = params.angled_ways
        return nav
    if algorithm == "preference":  # Section II's solver: loaded only for its own runs
        from linefollow_sim.controller.preference import PreferenceNavigator

        return PreferenceNavigator(params.preference)
    if algorithm == "measure-line":
        from linefollow_sim.controller.hand_rule import StopAtFirstDeadEnd

        return StopAtFirstDeadEnd(params.stop_at_point)
    # The race's and the contest's modules are loaded only for their own algorithm: on the
    # robot, a mapping run's bytecode then leaves their share of the heap free.
    if algorithm == "race":
        from linefollow_sim.controller.mission.race import RaceNavigator

        return RaceNavigator()
    if algorithm == "follow":
        from linefollow_sim.controller.mission.contest import FollowNavigator

        return FollowNavigator()
    from linefollow_sim.controller.hand_rule import HandRuleNavigator

    return HandRuleNavigator(LEFT if algorithm == "left-hand" else RIGHT)


def follower_for(params: MissionParams):  # noqa: ANN201 - any follower
    """The line follower that ``params.follower`` names."""
    if params.follower == "pid":
        if params.algorithm == "race":  # the same PID at the race's cruise duty
            return PidFollower(params.pid.replace(duty=params.race_duty))
        if params.algorithm == "follow":  # the same PID at the follow mode's cruise duty
            return PidFollower(params.pid.replace(duty=params.contest.duty))
        return PidFollower(params.pid)
    if params.follower == "paper":
        return PaperFollower(params.paper)
    return BangBangFollower(params.bangbang)


def branch_marks(group: int, outer: int) -> tuple:
    """(marks, weak): the readings of a half of the array (bits ``group``, ``outer`` its
    outermost sensor's bit) that show a side branch.

    ``marks``: the whole half dark, or on a half of three sensors or more all but one
    between its innermost and its outermost (a tape gap or a worn edge 1-2 cm out on the
    branch hides one sensor there). ``weak`` (-1: none): all but the outermost, which is
    also what a line met at 60 degrees darkens (the paper's follower pivoting on a curve):
    a branch only while the robot drives on across it (``weak_branch_m``).
    """
    marks = {group}
    bits = [1 << i for i in range(32) if group >> i & 1]
    for b in bits[1:-1]:
        marks.add(group ^ b)
    return marks, (group ^ outer if len(bits) >= 3 else -1)


class Mission:
    """The built-in firmware: ``step(frame) -> Command`` once per control tick.

    ``Mission(geometry)`` is the default mapping firmware; ``params`` choose the algorithm,
    the follower and every speed and guard; ``navigator`` replaces the built-in navigator
    (any object with the navigator contract of :mod:`linefollow_sim.controller.navigation`).
    """

    def __init__(
        self,
        geometry: RobotGeometry,
        params: MissionParams | None = None,
        navigator=None,  # noqa: ANN001 - any object with the navigator contract (duck typed)
    ) -> None:
        params = params if params is not None else MissionParams()
        self.g = geometry
        self.p = params
        self.navigator = navigator if navigator is not None else navigator_for(params)
        self.odo = self.new_odometry()
        self.calibration = SensorCalibration(
            geometry.sensor_count, geometry.sensor_kind == "rc", geometry.adc_max
        )
        lateral = geometry.lateral_offsets_m()
        self.line = LineSensor(self.calibration, lateral, geometry.sensor_x_m)
        self.follower = follower_for(params)
        n = geometry.sensor_count
        self.middle_group = 0  # the sensors within a line width of the middle
        for i in range(n):
            if abs(lateral[i]) <= params.line_width_m:
                self.middle_group |= 1 << i
        self.mid_sensor = (n - 1) / 2
        self.left_group = (1 << (n // 2)) - 1  # sensors 0 .. n/2-1
        self.right_group = ((1 << n) - 1) ^ ((1 << (n - n // 2)) - 1)
        self.all_sensors = (1 << n) - 1
        self.outer_sensors = 1 | 1 << (n - 1)
        self.left_marks, self.left_weak = branch_marks(self.left_group, 1)
        self.right_marks, self.right_weak = branch_marks(self.right_group, 1 << (n - 1))
        # The probe must come before the junction centre, which the axle reaches one sensor
        # offset after the array, less half a tape, less the braking lead: on a robot whose
        # array sits closer to the axle the probe comes sooner.
        self.probe_m = min(
            params.probe_ahead_m,
            geometry.sensor_offset_m - params.line_width_m / 2 - params.brake_lead_m - 0.003,
        )
        self.probe_from_m = min(params.probe_from_m, 0.5 * self.probe_m)
        self.branch_offset_m = geometry.branch_offset_m()  # where the array reads a branch
        # A turn takes a line no sooner than 5 degrees past the angle at which the outermost
        # sensor crosses the line straight on (a board's outer pair sits 53 degrees out;
        # a QTR-8A row's 40, within min_turn_rad's 45).
        self.min_turn_rad = max(params.min_turn_rad, geometry.max_bearing_rad() + math.radians(5.0))
        self.stage = EXPLORE
        self.status = RUNNING
        self.reason = ""
        self.junctions: list = []  # JunctionEvent records (with params.records)
        self.junction_count = 0
        self.recorder = SegmentRecorder(params.records)
        self.time_model = TimeModel()  # measured while exploring, for time-optimal plans
        self.speed = WheelSpeed()
        self.axis = LineAxis(params.axis_window_m, geometry.sensor_offset_m)
        self.tape_end = TapeEndLocator()
        self.slew = SlewLimiter(params.max_duty_rate_per_s)
        self.seg_t0 = 0.0
        self.turn_t0 = 0.0
        self.turn_kind = ""
        self.reopen: tuple | None = None  # (event, s of point, was back): next segment's start
        self.point_side_m = 0.0  # the axle's offset from the line at that point, left +
        self.point_mps = 0.0  # the speed where the robot met the point it is deciding at
        self.ignore_until = 0.0
        self.now = 0.0
        self.edge_s = 0.0
        self._tick_s = 0.0
        self._build_phases(params)
        self.phase = "calibrate"
        self._current: Phase = self.following  # once calibrated

    def _build_phases(self, params: MissionParams) -> None:
        """The phases; each keeps its own state. The race's and the contest's are made
        (and their modules loaded) for their own algorithm only."""
        self.calibrating = CalibratePhase(params.calibrate_sweep_rad)
        self.following = FollowPhase()
        self.crossing = CrossingPhase()
        self.to_centre = ToCentrePhase()
        self.stopping = StopPhase()
        self.turning = TurnPhase()
        self.backing = BackUpPhase()
        self.end_zone = EndZonePhase()
        self.reversing = ReversePhase()
        self.racing = None  # the race's phase, for --algorithm race only
        self.contesting = None  # the contest's, for --algorithm follow only
        extra: list = []
        if params.algorithm == "race":
            from linefollow_sim.controller.mission.race import RacePhase

            self.racing = RacePhase()
            extra.append(self.racing)
        if params.algorithm == "follow":
            from linefollow_sim.controller.mission.contest import ContestPhase

            self.contesting = ContestPhase()
            extra.append(self.contesting)
        self._phases: dict = {}
        for ph in (
            self.following,
            self.crossing,
            self.to_centre,
            self.stopping,
            self.turning,
            self.backing,
            self.end_zone,
            self.reversing,
            Idle("done"),
            Idle("lost"),
        ) + tuple(extra):
            self._phases[ph.name] = ph

    # -- the contract ------------------------------------------------------------------
    # ``done`` (stopped for good: finished, or failed) and ``waiting_for_start`` (the
    # exploration stopped in the end zone: waiting for the start button) are plain
    # attributes, kept by ``status``'s setter: the loop reads them every tick, and a
    # property read costs ten times an attribute's. ``status`` is written a few times a run.
    @property
    def status(self) -> str:
        """running, explored, finished, or why the run failed (lost, ...)."""
        return self._status

    @status.setter
    def status(self, value: str) -> None:
        self._status = value
        self.done = value != RUNNING and value != EXPLORED
        self.waiting_for_start = value == EXPLORED

    def pose_estimate(self) -> tuple:
        """Dead-reckoned (x_m, y_m, heading_rad), start (0, 0) heading north."""
        odo = self.odo
        return odo.x_m, odo.y_m, odo.heading_rad

    def step(self, frame: Frame) -> tuple:
        """One control tick: update odometry and sensing, run the phase, return duties."""
        odo = self.odo
        odo.update(frame)
        t = frame[0]
        self.now = t
        s = odo.distance_m
        # A reading changed somewhere between the last tick and this one: the midpoint is
        # the unbiased estimate of where (half a tick of travel, ~0.5 mm at 0.5 m/s).
        self.edge_s = 0.5 * (self._tick_s + s)
        self._tick_s = s
        self.speed.add(t, odo.left_m, odo.right_m)
        self.recorder.tick(odo)
        if self.waiting_for_start and frame[4]:
            self.start_fast_run()
        if self.done or self.waiting_for_start:  # status != RUNNING, without the property
            return STOP
        cmd: tuple  # a Command, or a plain (left, right) pair (the follow phase's)
        if self.phase == "calibrate":
            cmd = self.calibrating.step(self, frame[1])
        else:
            mask, offset = self.line.sense(frame[1], s, odo.rotation_rad)
            cmd = self._current.step(self, t, s, mask, offset)
        return self.slew.limit(cmd, t)

    # -- what the phases share -----------------------------------------------------------
    def new_odometry(self) -> Odometry:
        """Odometry at the robot's nominal geometry, with its UMBmark corrections."""
        cal = self.p.distance
        return Odometry(self.g, cal.wheel_ratio, cal.wheel_base_scale)

    def branches(self, mask: int) -> tuple:
        """(left, right): whether this reading, on a crossing, shows a side branch on each
        side (weak readings included: the robot drives straight across)."""
        left = mask & self.left_group
        right = mask & self.right_group
        return (
            left in self.left_marks or left == self.left_weak,
            right in self.right_marks or right == self.right_weak,
        )

    def go(self, phase: str) -> None:
        self.phase = phase
        self._current = self._phases[phase]

    def fail(self, reason: str, status: str = LOST) -> Command:
        """End the run here with ``status`` (lost, outside_class, ...) and ``reason``."""
        self.status = status
        self.reason = reason
        self.go("lost")
        return STOP

    def axle_ahead(self, ahead_m: float, side_m: float = 0.0) -> tuple:
        """The point ``ahead_m`` ahead of the axle and ``side_m`` to its left (odometry)."""
        h = self.odo.heading_rad
        c, s = math.cos(h), math.sin(h)
        return self.odo.x_m + ahead_m * c - side_m * s, self.odo.y_m + ahead_m * s + side_m * c

    def open_segment(self, start_event: int, offset_m: float = 0.0, side_m: float = 0.0) -> None:
        f = self.follower
        counts = (f.right_turns, f.left_turns, len(f.rotations))
        self.recorder.open(self.odo, counts, start_event, self.stage, offset_m, side_m)
        self.seg_t0 = self.now

    def close_segment(self, end_event: int, offset_m: float, side_m: float) -> Segment | None:
        f = self.follower
        counts = (f.right_turns, f.left_turns, f.rotations, self.point_mps)
        self.point_mps = 0.0
        seg = self.recorder.close(self.odo, counts, end_event, offset_m, side_m)
        if not self.p.records:
            f.rotations.clear()  # only the open segment's rotations are ever read
        return seg

    def hold_axis(self, duty: float | None = None) -> tuple:
        """Drive at junction speed (or ``duty``) along the line's direction, by the encoders.

        Where the array cannot steer (crossing a junction, onto its centre, into the end
        zone), hold the mean heading the follower kept before it.
        """
        err = self.axis.held_rad - self.odo.rotation_rad
        u = max(-0.15, min(0.15, self.p.heading_gain_per_rad * err))
        d = self.p.junction_duty if duty is None else duty
        return (max(-1.0, d - u), min(1.0, d + u))

    def begin_turn(self, way: str) -> None:
        self.stopping.pending = way
        self.turn_kind = way
        self.turn_t0 = self.now
        self.go("stop")

    def start_fast_run(self, start_offset_m: float = 0.0) -> None:
        """The start button, pressed after the robot was put back on the start; or the
        robot's own start after driving back (the start point then ``start_offset_m``
        ahead of the axle, negative: behind)."""
        self.odo = self.new_odometry()
        self.speed.clear()
        self.axis.clear()  # headings of the old odometry mean nothing to the new one
        self.tape_end.clear()
        self.axis.held_rad = 0.0
        self.navigator.start_fast_run()
        self.follower.reset()
        self.stage = FAST
        self.status = RUNNING
        self.following.reset()
        self.ignore_until = 0.0
        self.stopping.pending = ""
        self.reopen = None
        self._tick_s = self.edge_s = 0.0
        self.open_segment(START, start_offset_m)
        self.go("follow")

    # -- reporting ---------------------------------------------------------------------
    def report(self) -> dict:
        """The firmware's own account of the run (its frame: start (0, 0), north up)."""
        nav = self.navigator
        out = {
            "status": self.status,
            "reason": self.reason,
            "phase": self.phase,
            "junctions": [j.as_dict() for j in self.junctions],
            "corrective_turns": {
                "right": self.follower.right_turns,
                "left": self.follower.left_turns,
            },
            "segments": [seg.as_dict() for seg in self.recorder.segments],
            "time_model": self.time_model.as_dict(),
            "navigator_name": nav.name,
            "navigator": nav.report(),
        }
        if self.racing is not None:  # how often it lost the line, and its pace after
            out["race"] = self.racing.report()
        if self.contesting is not None:  # the box edges it crossed, the longest gap
            out["follow"] = self.contesting.report()
        return out
