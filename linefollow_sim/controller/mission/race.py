"""Race mode: follow a closed circuit as fast as the line allows, lap after lap.

No junctions, no map. After the calibration sweep, by default (``race_mode`` profile) the
robot learns the course as robotrace robots do: a first lap at ``race_learn_duty``
records the encoder heading against distance and the side markers it passes
(:mod:`.race_profile`), until its dead-reckoned pose comes back over the start heading
the same way. From then on it drives a speed profile planned on that lap with the
robot's nominal figures (top speed, the motors' acceleration, the tyres' grip): full
speed on the straights, braking before each curve to a speed whose lateral acceleration
the tyres hold, its position along the course corrected at each side marker and each
distinctive curve. A lap longer than ``race_course_max_m`` (no closed lap recorded), or
``race_mode`` fixed, or a follower other than the PID: the fixed-duty follower at
``race_duty`` throughout (the firmware's report says which and why).

Across a short loss of the line it keeps its last command for ``race_lost_m``; longer, it
backs up the way it came (each wheel back to where it was when the line was lost, then
straight: it rejoins the line heading the right way) for at most ``race_back_m``. On a
profile, the stretch where it lost the line is planned at ``race_slow_down`` of its speed
from then on, and it goes on at the learning lap's pace until it finds the line; without
one, the cruise is lowered. No line within the back-up: it sweeps, turning in place up to
57 degrees to the left, then as far to the right, and takes the first line the array
sees; none: lost.
"""

import math

from linefollow_sim.controller.mission.phase import Phase
from linefollow_sim.controller.mission.race_profile import (
    CoursePosition,
    CourseRecorder,
    curvature,
    floats,
    side_marker,
    speed_profile,
)
from linefollow_sim.controller.navigation import Navigator

LEARN, PROFILE, FIXED = "learn", "profile", "fixed"
# At full duty the outer wheel cannot speed up to steer: the base gives way by this share
# of the steering (all of it steers hard and slows the robot; none, half the steering).
STEER_RESERVE = 0.5
CURVATURE_WINDOW = 2  # samples either side: curvature over 4 cm at 1 cm spacing
MATCH_WINDOW_M = 0.3  # the recent course matched against the recorded lap
SLOW_BEFORE_M, SLOW_AFTER_M = 0.3, 0.1  # a loss slows this stretch around where it was


class RaceNavigator(Navigator):
    """A navigator with nothing to choose: a circuit has no junctions to decide at."""

    name = "race"

    def choose(self, ways: frozenset, at) -> str:  # noqa: ANN001 - the Arrival record
        raise ValueError("a race circuit has no junctions to choose at")


class RacePhase(Phase):
    name = "race"

    BACK_DUTY = 0.3  # backing up to the line: slow and straight
    # Turning in place to look for the line after a back-up found nothing:
    SWEEP_DUTY = 0.25
    # How far either way the sweep turns: past it, a line found would be rejoined the
    # wrong way round more often than not (the robot was heading along it when it lost it).
    SWEEP_RAD = 1.0

    def __init__(self) -> None:
        self.lost_at: float | None = None  # distance where the array last lost the line
        self.back_from: float | None = None  # distance where it began to back up
        self.last = (0.0, 0.0)
        self.pace = 1.0  # share of the fixed follower's command: lowered after each loss
        self.recoveries = 0
        self.mode = ""  # learn, profile or fixed; set on the first tick
        self.why = ""  # why it races at a fixed duty
        self.course: CourseRecorder | None = None
        self.where: CoursePosition | None = None
        self.speeds = floats(0, 0.0)  # m/s planned at each sample of the learnt lap
        self.kappa = floats(0, 0.0)  # its curvature, 1/m
        self.caps = floats(0, 0.0)  # m/s at most there (lowered where the line was lost)
        self.laps = 0  # profiled laps begun
        self._marker = 0  # the side marker under the array last tick
        self._lost_wheels = (0.0, 0.0)  # each wheel's distance (m) where the line was lost
        self._v = (0.0, 0.0, 0.0)  # (t, s, m/s): speed along the line
        self.sweep_from: float | None = None  # the rotation (rad) where the sweep began
        self.sweep_side = 1  # 1 turning left (first), -1 turning right
        self.sweeps = 0  # back-ups that had to sweep for the line

    def reset(self) -> None:
        self.lost_at = None
        self.back_from = None
        self.sweep_from = None

    def _begin(self, m) -> None:  # noqa: ANN001 - the mission
        p = m.p
        if p.race_mode == FIXED:
            self._fixed("race_mode is fixed")
        elif p.follower != "pid":
            self._fixed("the speed profile steers with the PID follower, not " + p.follower)
        else:
            self.mode = LEARN
            n = int(p.race_course_max_m / p.race_spacing_m) + 1
            self.course = CourseRecorder(p.race_spacing_m, n, 0.5)
            self.course.begin(m.odo)

    def _fixed(self, why: str) -> None:
        self.mode = FIXED
        self.why = why

    def step(self, m, t: float, s: float, mask: int, offset) -> tuple:  # noqa: ANN001
        if not self.mode:
            self._begin(m)
        self._speed(t, s)
        marker = side_marker(mask, m.g.sensor_count)
        edge = marker if marker != self._marker else 0
        self._marker = marker
        where = self.where  # None until the lap is learnt
        if self.mode == LEARN:
            self._learn(m, s, edge)
        elif where is not None:
            where.tick(s, m.odo.rotation_rad)
            if edge:
                where.marker(s, edge)
        if offset is None:
            return self._lost(m, s)
        self.lost_at = None
        self.back_from = None
        self.sweep_from = None
        if where is not None:
            self.last = self._profiled(m, t, s, offset, where)
            return self.last
        duty = m.p.race_learn_duty if self.mode == LEARN else m.p.race_duty
        left, right = _follow(m, offset, t, duty)
        pace = 1.0 if self.mode == LEARN else self.pace
        self.last = (left * pace, right * pace)
        return self.last

    def _speed(self, t: float, s: float) -> None:
        """The speed along the line over the last 20 ms or more (m/s)."""
        t0, s0, v = self._v
        if t - t0 >= 0.02:
            self._v = (t, s, (s - s0) / (t - t0))

    def _learn(self, m, s: float, edge: int) -> None:  # noqa: ANN001
        course = self.course
        if course is None:
            return
        if course.add(m.odo, edge):
            p = m.p
            self.kappa = curvature(
                course.heading, course.turn_rad, p.race_spacing_m, CURVATURE_WINDOW
            )
            self.caps = floats(len(self.kappa), p.race_top_mps)
            self._plan(p)
            window = int(MATCH_WINDOW_M / p.race_spacing_m)
            where = CoursePosition(course, p.race_align_m, window)
            # The lap closed some way back: the position starts from there.
            where.start(course.start_s() + course.lap_m)
            self.where = where
            m.slew.rate = p.race_duty_rate_per_s  # the learning lap kept the default
            self.mode = PROFILE
            self.laps = 1
        elif course.overflow:
            self._fixed(
                "no closed lap within race_course_max_m ("
                + str(m.p.race_course_max_m)
                + " m): the course was not learnt"
            )
            self.course = None  # its memory back

    def _plan(self, p) -> None:  # noqa: ANN001 - MissionParams
        self.speeds = speed_profile(
            self.kappa,
            p.race_spacing_m,
            p.race_top_mps,
            p.race_grip_mps2 * p.race_corner_share,
            p.race_motor_mps2,
            p.race_grip_mps2 * p.race_brake_share,
            p.race_grip_mps2 * p.race_brake_share,
            self.caps,
        )

    def _profiled(self, m, t: float, s: float, offset: float, where: CoursePosition) -> tuple:  # noqa: ANN001
        """The PID at the base duty the speed profile asks for here."""
        p = m.p
        v = self._v[2]
        sp = p.race_spacing_m
        n = len(self.speeds)
        i = int(where.at(s + max(v, 0.0) * p.race_lead_s) / sp) % n
        target = self.speeds[i]
        # Open loop: the duty that runs at that speed (the speed measured lags the
        # braking by tens of milliseconds; closing the loop on it brakes late, then over).
        duty = target / p.race_top_mps
        # The PID's steering alone (base 0); the outer wheel keeps some room to steer.
        u = m.follower.command(offset, t, m.odo, 0.0)[1]
        # The recorded curve under the array fed forward: the wheel speed difference it
        # takes (B k v), a share of it (the PID's offset does the rest, and corrects).
        j = int(where.at(s + m.g.sensor_offset_m) / sp) % n
        ff = 0.5 * self.kappa[j] * m.g.wheel_base_m * max(v, 0.0) / p.race_top_mps
        u += p.race_feedforward * ff
        u = max(-1.0, min(1.0, u))
        duty = max(-1.0, min(1.0 - STEER_RESERVE * abs(u), duty))
        return (max(-1.0, min(1.0, duty - u)), max(-1.0, min(1.0, duty + u)))

    def _lost(self, m, s: float) -> tuple:  # noqa: ANN001
        p = m.p
        if self.back_from is not None:  # backing up (s falls as the wheels reverse)
            if self.sweep_from is not None or self.back_from - s > p.race_back_m:
                return self._sweep(m)
            return self._back(m)
        if self.lost_at is None:
            self.lost_at = s
            self._lost_wheels = (m.odo.left_m, m.odo.right_m)
            where = self.where
            if where is not None:  # too fast here: slower there from the next lap on
                self._slow_here(p, where.at(s))
                # And slower now: the same turn at the learning lap's pace, so that a
                # back-up straight finds the line again.
                last = self.last
                top = max(abs(last[0]), abs(last[1]), 1e-6)
                k = min(1.0, p.race_learn_duty / top)
                self.last = (last[0] * k, last[1] * k)
        if s - self.lost_at > p.race_lost_m:
            if self.recoveries >= p.race_max_recoveries:
                return m.fail("lost the line " + str(self.recoveries + 1) + " times")
            self.back_from = s
            self.recoveries += 1
            if self.mode != PROFILE:
                self.pace *= p.race_slow_down
            return self._back(m)
        return self.last

    def _back(self, m) -> tuple:  # noqa: ANN001
        """Back up the way it came: each wheel back to where it was when the line was
        lost (undoing a turn made since, which a straight back-up would not), then
        straight on back."""
        left0, right0 = self._lost_wheels
        dl, dr = m.odo.left_m - left0, m.odo.right_m - right0
        most = max(dl, dr)
        if most < 0.005:
            return (-self.BACK_DUTY, -self.BACK_DUTY)
        return (-self.BACK_DUTY * max(0.0, dl) / most, -self.BACK_DUTY * max(0.0, dr) / most)

    def _sweep(self, m) -> tuple:  # noqa: ANN001
        """Backed up ``race_back_m`` without finding the line: turn in place up to
        SWEEP_RAD to the left, then as far to the right, until the array sees it."""
        rot = m.odo.rotation_rad
        if self.sweep_from is None:
            self.sweep_from = rot
            self.sweep_side = 1
            self.sweeps += 1
        turned = rot - self.sweep_from
        if self.sweep_side == 1 and turned >= self.SWEEP_RAD:
            self.sweep_side = -1
        if self.sweep_side == -1 and turned <= -self.SWEEP_RAD:
            return m.fail(
                "lost the line, backed up "
                + str(round(m.p.race_back_m * 100))
                + " cm and swept "
                + str(round(math.degrees(self.SWEEP_RAD)))
                + " degrees either way without finding it"
            )
        d = self.SWEEP_DUTY * self.sweep_side
        return (-d, d)

    def _slow_here(self, p, at_m: float) -> None:  # noqa: ANN001
        """Plan the stretch before and after ``at_m`` (m along the lap) slower."""
        sp = p.race_spacing_m
        n = len(self.caps)
        i0 = int((at_m - SLOW_BEFORE_M) / sp)
        for k in range(i0, int((at_m + SLOW_AFTER_M) / sp) + 1):
            j = k % n
            self.caps[j] = min(self.caps[j], self.speeds[j]) * p.race_slow_down
        self._plan(p)

    def report(self) -> dict:
        """What the race firmware did: its mode, why, the course it learnt."""
        out = {"recoveries": self.recoveries, "pace": self.pace, "mode": self.mode}
        out["sweeps"] = self.sweeps
        if self.why:
            out["why"] = self.why
        where = self.where
        if where is not None:
            out["lap_m"] = round(where.lap_m, 4)
            out["turn_rad"] = round(where.turn_rad, 4)
            out["markers"] = len(where.markers)
            out["corrections"] = where.corrections
            out["top_profile_mps"] = round(max(self.speeds), 4)
            out["min_profile_mps"] = round(min(self.speeds), 4)
        return out


def _follow(m, offset: float, t: float, duty: float) -> tuple:  # noqa: ANN001
    """The mission's follower at base ``duty`` (the PID takes it; others keep theirs)."""
    f = m.follower
    if m.p.follower == "pid":
        return f.command(offset, t, m.odo, duty)
    return f.command(offset, t, m.odo)
