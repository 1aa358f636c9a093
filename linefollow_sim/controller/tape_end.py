"""Where a tape ends, to a fraction of a millimetre, from the array's analog readings.

As the end of a tape passes under the array, the sum of its calibrated readings (the
:attr:`LineSensor.darkness`) falls from its level on the tape to nothing, over the width of
a sensor's footprint. Half-way down is the moment the array's row stands over the end: a
symmetric footprint reads half of a straight edge when it is centred on it, whatever the
line's position across the array, and the sum of the sensors over the tape keeps that.
The first reading with no tape at all comes a few millimetres later, and how many depends
on where the line lay across the array, which is why a dead end placed from it wanders.

So the follower's last ticks are kept: (s, darkness, x, y, heading, line offset, t), those
in which the robot moved or turned (a stop for a rotation would flush the window). When
the tape is gone, the half-level crossing is interpolated between the two ticks either
side of it, and the end placed where the array's row met the line then: the axle's
position at that moment, the array's offset ahead of it along the heading, and the line's
offset across the array. Plain Python: this runs on the robot.
"""

import math

from linefollow_sim.controller.window import RecentRows

MIN_MOVE_M = 0.0001  # a tick is kept when the robot moved this far (or turned) since the last
MIN_TURN_RAD = 0.002
FADING = 0.85  # below this share of the level on the tape, its end is passing
LEVEL_FROM_M = 0.025  # the level on the tape: the readings this far before the loss ...
LEVEL_TO_M = 0.012  # ... to this far (a 2 mm footprint falls over 12 mm, the loss ~4 mm in)


_NAN = float("nan")


class TapeEndLocator:
    """Keeps the last ticks of following; finds where the tape ended."""

    def __init__(self, samples: int = 160) -> None:
        # Rows of floats in one array (a heap of tuples cost MicroPython 40 kB); a missing
        # offset is kept as NaN.
        self._trace = RecentRows(samples, 7)
        # Where the last kept tick was (distance m, heading rad): two floats, no tuple a tick.
        self._has_last = False
        self._last_s = 0.0
        self._last_heading = 0.0

    def clear(self) -> None:
        self._trace.clear()
        self._has_last = False

    def add(
        self,
        t_s: float,
        s_m: float,
        darkness: float,
        x_m: float,
        y_m: float,
        heading_rad: float,
        offset_m: float | None,
    ) -> None:
        if (
            self._has_last
            and abs(s_m - self._last_s) < MIN_MOVE_M
            and abs(heading_rad - self._last_heading) < (MIN_TURN_RAD)
        ):
            return  # standing still: keep the trace for what the robot passes over
        self._has_last = True
        self._last_s = s_m
        self._last_heading = heading_rad
        self._trace.append(
            (s_m, darkness, x_m, y_m, heading_rad, _NAN if offset_m is None else offset_m, t_s)
        )

    def locate(
        self, lost_s_m: float, sensor_offset_m: float, line_rad: float, creep_lag_s: float
    ) -> tuple | None:
        """(x_m, y_m, speed_mps): where the array's row met the line at the tape's end, in
        odometry, and the robot's speed then; None if the trace cannot tell (too short, or
        no clean fall).

        ``line_rad``: the line's direction in the odometry frame. The line is placed by
        the last clean reading before the fall (its position across the array then) and
        met by the array's row at the crossing: the robot may have turned in between.
        ``creep_lag_s``: a tyre creeps as it pushes the robot along, so a moving robot's
        encoders lead the ground by ``creep_lag_s`` times its speed; the crossing's
        position is moved back by that much.
        """
        # Read in place (no list of the trace's rows: see RecentRows); row i's value k is
        # data[rows.offset(i) + k], a missing offset NaN.
        rows = self._trace
        data = rows.values
        count = len(rows)
        level = 0.0
        n = 0
        for i in range(count):
            j = rows.offset(i)
            if lost_s_m - LEVEL_FROM_M <= data[j] <= lost_s_m - LEVEL_TO_M:
                level += data[j + 1]
                n += 1
        if n < 3:
            return None
        half = 0.5 * level / n
        # The last fall through the half level before the tape was lost.
        k = -1
        for i in range(count - 1, 0, -1):
            j = rows.offset(i)
            if data[j] > lost_s_m:
                continue
            if data[j + 1] < half <= data[rows.offset(i - 1) + 1]:
                k = i
                break
        if k < 0:
            return None
        a, b = rows.offset(k - 1), rows.offset(k)
        f = (data[a + 1] - half) / (data[a + 1] - data[b + 1])
        x = data[a + 2] + f * (data[b + 2] - data[a + 2])
        y = data[a + 3] + f * (data[b + 3] - data[a + 3])
        heading = data[a + 4] + f * (data[b + 4] - data[a + 4])
        # The encoders count in steps (0.28 mm on a 3pi+): the distance over the ticks
        # around the crossing, fitted by a straight line in time, places the crossing
        # between counts, and its slope is the speed.
        t_c = data[a + 6] + f * (data[b + 6] - data[a + 6])
        speed, s_fit = _line_fit(rows, max(0, k - 5), min(count, k + 5), t_c)
        along = s_fit - (data[a] + f * (data[b] - data[a]))
        x += along * math.cos(heading)
        y += along * math.sin(heading)
        # A point of the line: the last reading of it before the fall began (during the
        # fall the fading sensors pull it about).
        clean = -1
        for i in range(k - 1, -1, -1):
            j = rows.offset(i)
            if data[j + 5] == data[j + 5] and data[j + 1] >= FADING * half * 2:
                clean = j
                break
        c, s = math.cos(heading), math.sin(heading)
        ahead = sensor_offset_m - creep_lag_s * speed
        cx, cy = x + ahead * c, y + ahead * s  # the row's centre
        if clean < 0:
            return cx, cy, speed
        c0, s0 = math.cos(data[clean + 4]), math.sin(data[clean + 4])
        qx = data[clean + 2] + sensor_offset_m * c0 - data[clean + 5] * s0
        qy = data[clean + 3] + sensor_offset_m * s0 + data[clean + 5] * c0
        # Along the row (normal n = (-s, c)) to the line through q in direction d.
        dx, dy = math.cos(line_rad), math.sin(line_rad)
        lam = ((cx - qx) * dy - (cy - qy) * dx) / (s * dy + c * dx)
        return cx - lam * s, cy + lam * c, speed


def _line_fit(rows: RecentRows, i0: int, i1: int, t0_s: float) -> tuple:
    """(slope, intercept at 0) of the least-squares line through the points (t - t0_s, s)
    of rows ``i0`` to ``i1 - 1`` (s the row's value 0, t its value 6), read in place."""
    data = rows.values
    n = i1 - i0
    su = sv = suu = suv = 0.0
    for i in range(i0, i1):
        j = rows.offset(i)
        u = data[j + 6] - t0_s
        v = data[j]
        su += u
        sv += v
        suu += u * u
        suv += u * v
    den = n * suu - su * su
    if n < 2 or den <= 0.0:
        return 0.0, sv / n if n else 0.0
    slope = (n * suv - su * sv) / den
    return slope, (sv - slope * su) / n
