"""Race mode's learnt course: record a lap, plan a speed profile on it, know where it is.

All from the robot's own side (encoders, the IR array, nominal figures):

- :class:`CourseRecorder`: the encoder heading every ``spacing_m`` of encoder distance
  from the lap's start (a bounded list: at most ``max_samples``), and the side markers
  seen, until the course starts over (the heading's shape from the start to past its
  first big turn comes round again): the lap is closed, its length known.
- :func:`curvature`, :func:`speed_profile`: the course's curvature (signed, 1/m) from
  the recorded heading, and the fastest speed the robot's nominal figures allow at each
  sample: in a curve under ``sqrt(a_lat / |k|)``, reached by accelerating at most what
  the motors give at that speed, and braking at most ``a_brake`` before each curve.
- :class:`CoursePosition`: where the robot is along the recorded lap on the next laps,
  encoder distance corrected at each side marker (the recorded one nearest) and at each
  distinctive curve (the recent heading's shape matched against the recorded one), so
  drift in distance does not brake at the wrong place.

Plain Python and math: runs under MicroPython.
"""

import math
from array import array

LEFT_MARK, RIGHT_MARK = 1, 2  # a side marker's side


def floats(n: int, value: float) -> array:
    """``n`` single-precision floats (4 bytes each, where a list holds a pointer to a
    boxed float: a recorded lap of 20 m at 1 cm is 8 kB a list, not 40)."""
    out = array("f")
    for _ in range(n):
        out.append(value)
    return out


def wrap_pi(a: float) -> float:
    """``a`` (rad) brought into -pi..pi."""
    return (a + math.pi) % (2 * math.pi) - math.pi


SIGNATURE_TURN_RAD = 1.0  # the lap's signature: from its start to past its first big turn
SIGNATURE_PAST_M = 0.1
SIGNATURE_SD_RAD = 0.05  # a heading mismatch per sample this small: the same place
TWO_PI = 2 * math.pi
MAX_TURN_DRIFT_RAD = 0.8  # the encoders' heading may drift this much over a lap


class CourseRecorder:
    """Heading against distance over one lap, at a fixed spacing, bounded.

    ``add`` once a tick with the odometry. The lap closes where the course starts over:
    where the heading's changes over the last stretch match those from the start to just
    past its first big turn (the lap's signature), best; dead reckoning drifts too much
    on a lap to say it (a few degrees of heading per metre). ``closed`` then, with the lap
    known (``lap_m``, ``turn_rad``); ``overflow`` when it ran past ``max_samples``
    without closing (no profile: the caller falls back to the fixed-duty follower).
    """

    def __init__(self, spacing_m: float, max_samples: int, min_lap_m: float) -> None:
        self.spacing_m = spacing_m
        self.max_samples = max_samples
        self.min_lap = int(min_lap_m / spacing_m)
        self.heading = floats(0, 0.0)  # rotation (rad) at sample i, i * spacing_m on
        self.markers: list = []  # (s_m, side) of each side marker seen
        self.lap_m = 0.0
        self.turn_rad = 0.0  # the lap's net turn: 2 pi round a loop, 0 on a figure-eight
        self.closed = False
        self.overflow = False
        self._s0 = 0.0  # encoder distance where the lap began
        self._sig = 0  # samples in the signature (0: its turn not yet seen)
        self._best = (-1.0, 0)  # (mismatch, lap in samples) of the best match so far

    def begin(self, odo) -> None:  # noqa: ANN001 - the mission's Odometry
        self._s0 = odo.distance_m
        self.heading = floats(1, odo.rotation_rad)

    def start_s(self) -> float:
        """Encoder distance (m) where the lap began."""
        return self._s0

    def add(self, odo, marker: int) -> bool:  # noqa: ANN001
        """Record this tick; True the tick the lap closes."""
        if self.closed or self.overflow or not self.heading:
            return False
        h = self.heading
        s = odo.distance_m - self._s0
        if marker and len(self.markers) < self.max_samples:
            self.markers.append((s, marker))
        while len(h) * self.spacing_m <= s:
            if len(h) >= self.max_samples:
                self.overflow = True
                return False
            h.append(odo.rotation_rad)
            if not self._sig:
                if abs(h[-1] - h[0]) > SIGNATURE_TURN_RAD:
                    self._sig = len(h) + int(SIGNATURE_PAST_M / self.spacing_m)
            elif len(h) > self._sig + self.min_lap and self._match():
                return True
        return False

    def _match(self) -> bool:
        """Compare the newest ``_sig`` samples with the signature; close the lap once
        past the best match."""
        h, w = self.heading, self._sig
        start = len(h) - 1 - w
        total = err = 0.0
        for q in range(w + 1):
            d = h[start + q] - h[q]
            total += d
            err += d * d
        err -= total * total / (w + 1)  # a constant offset is no mismatch (a swing at q 0)
        best, at = self._best
        # Round a closed lap the robot has turned whole turns (0 on a figure-eight): the
        # same shape after a quarter turn is another corner like the first.
        turned = h[start] - h[0]
        whole = abs(turned - TWO_PI * round(turned / TWO_PI)) < MAX_TURN_DRIFT_RAD
        if whole and err < w * SIGNATURE_SD_RAD * SIGNATURE_SD_RAD and (best < 0.0 or err < best):
            self._best = (err, start)
            return False
        if best < 0.0 or start - at < 3:
            return False
        # Past the best match: the lap is that many samples.
        self.lap_m = at * self.spacing_m
        self.turn_rad = h[at] - h[0]
        self.heading = h[:at]
        self.markers = [mk for mk in self.markers if mk[0] < self.lap_m]
        self.closed = True
        return True


def curvature(heading: array, turn_rad: float, spacing_m: float, window: int) -> array:
    """Signed curvature (1/m, left +) at each sample of a closed lap's recorded heading
    (``turn_rad`` the lap's net turn, added where the lap wraps round): the heading
    change over ``window`` samples either side."""
    n = len(heading)
    out = floats(n, 0.0)
    span = 2 * window * spacing_m
    for i in range(n):
        out[i] = (
            unwrapped(heading, turn_rad, i + window) - unwrapped(heading, turn_rad, i - window)
        ) / span
    return out


def speed_profile(
    kappa: array,
    spacing_m: float,
    v_top: float,
    a_lat: float,
    a_motor: float,
    a_grip: float,
    a_brake: float,
    caps: array | None = None,
) -> array:
    """The fastest speed (m/s) at each sample of a closed lap of curvatures ``kappa``.

    In a curve at most ``sqrt(a_lat / |k|)``; accelerating at most ``min(a_grip, a_motor
    (1 - v / v_top))`` (a DC motor's force falls to nothing at top speed); braking at most
    ``a_brake`` into whatever comes next. ``caps`` (m/s per sample, optional) lower it
    further (stretches where the line was lost).
    """
    n = len(kappa)
    v = floats(n, 0.0)
    for i in range(n):
        k = abs(kappa[i])
        top = v_top if k < 1e-9 else min(v_top, math.sqrt(a_lat / k))
        if caps is not None and caps[i] < top:
            top = caps[i]
        v[i] = top
    two_ds = 2.0 * spacing_m
    for _ in range(2):  # twice round: a closed lap has no start at rest
        for i in range(n):
            u = v[i - 1]
            a = min(a_grip, a_motor * (1.0 - u / v_top))
            if a < 0.0:
                a = 0.0
            reach = math.sqrt(u * u + two_ds * a)
            if reach < v[i]:
                v[i] = reach
        for i in range(n - 1, -1, -1):
            w = v[(i + 1) % n]
            reach = math.sqrt(w * w + two_ds * a_brake)
            if reach < v[i]:
                v[i] = reach
    return v


class CoursePosition:
    """Where the robot is along a recorded lap (m from its start, 0 .. lap_m).

    The encoders' distance, shifted at each side marker to the recorded marker of that
    side nearest (within ``reach_m``) and, through a distinctive curve, to where the last
    ``window`` samples' heading changes match the recorded ones best (within
    ``reach_m``).
    """

    def __init__(self, course: CourseRecorder, reach_m: float, window: int) -> None:
        self.heading = course.heading
        self.turn_rad = course.turn_rad
        self.markers = course.markers
        self.spacing_m = course.spacing_m
        self.lap_m = course.lap_m
        self.n = len(course.heading)
        self.reach = max(1, int(reach_m / course.spacing_m + 0.5))
        self.reach_m = reach_m
        self.window = min(window, self.n // 2)
        self.shift_m = 0.0  # added to the encoder distance
        self.s0 = 0.0  # encoder distance at the lap's start
        self.corrections = 0
        self.last_correction_m = 0.0
        self._recent = [0.0] * (self.window + 1)  # live heading, a ring, one per sample
        self._count = 0
        self._next_m = 0.0
        self._curve_turn = 0.5  # rad over the window: a curve distinctive enough

    def start(self, s_enc: float) -> None:
        """The lap (and the position) begins at encoder distance ``s_enc``."""
        self.s0 = s_enc
        self._count = 0
        self._next_m = 0.0

    def at(self, s_enc: float) -> float:
        """Position along the lap (m) at encoder distance ``s_enc``."""
        return (s_enc - self.s0 + self.shift_m) % self.lap_m

    def marker(self, s_enc: float, side: int) -> bool:
        """A side marker seen here: snap to the recorded one nearest. True if it moved."""
        here = self.at(s_enc)
        best = None
        for s_m, mk in self.markers:
            if mk != side:
                continue
            d = wrap_centre(s_m - here, self.lap_m)
            if abs(d) <= self.reach_m and (best is None or abs(d) < abs(best)):
                best = d
        if best is None:
            return False
        self._move(best)
        return True

    def _move(self, d: float) -> None:
        self.shift_m += d
        self.corrections += 1
        self.last_correction_m = d

    def tick(self, s_enc: float, rotation_rad: float) -> None:
        """Once a tick: keep the live heading per sample and match it through curves."""
        if s_enc - self.s0 < self._next_m:
            return
        self._next_m += self.spacing_m
        w = self.window
        self._recent[self._count % (w + 1)] = rotation_rad
        self._count += 1
        if self._count <= w or w < 2:
            return
        newest = self._recent[(self._count - 1) % (w + 1)]
        oldest = self._recent[self._count % (w + 1)]
        if abs(newest - oldest) < self._curve_turn:
            return  # a straight says nothing about where along it the robot is
        self._match(self.at(s_enc), w)

    def _match(self, here: float, w: int) -> None:
        """Shift to where the recorded heading changes over the last ``w`` samples match
        the live ones best."""
        h, turn, sp = self.heading, self.turn_rad, self.spacing_m
        end = int(here / sp + 0.5)  # the recorded sample nearest to here
        base = self._count - 1 - w
        best_err, best_k, err0 = -1.0, 0, 0.0
        for k in range(-self.reach, self.reach + 1):
            total = err = 0.0
            j0 = end + k - w
            for q in range(w + 1):
                d = self._recent[(base + q) % (w + 1)] - unwrapped(h, turn, j0 + q)
                total += d
                err += d * d
            err -= total * total / (w + 1)  # the heading's drift since: no mismatch
            if k == 0:
                err0 = err
            if best_err < 0.0 or err < best_err:
                best_err, best_k = err, k
        # Along an arc of one radius every shift fits as well: move only for a clearly
        # better fit (the curve's entry or exit in the window).
        if best_k and err0 - best_err > w * 0.0004:
            self._move(best_k * sp)


def unwrapped(h: array, turn_rad: float, j: int) -> float:
    """Recorded heading at sample ``j`` of the lap repeated without end."""
    n = len(h)
    return h[j % n] + turn_rad * (j // n)


def wrap_centre(d: float, lap_m: float) -> float:
    """``d`` (m along a lap) brought into -lap/2 .. lap/2."""
    return (d + 0.5 * lap_m) % lap_m - 0.5 * lap_m


def side_marker(mask: int, n: int) -> int:
    """LEFT_MARK / RIGHT_MARK when an outermost sensor is dark apart from the line (a light
    sensor between it and the dark run the line makes), else 0. The whole array dark (a
    crossing) or a line at the array's edge is no marker."""
    left = mask & 1 and not mask & 2 and mask >> 2
    right = mask >> (n - 1) & 1 and not mask >> (n - 2) & 1 and mask & ((1 << (n - 2)) - 1)
    if left and not right:
        return LEFT_MARK
    if right and not left:
        return RIGHT_MARK
    return 0
