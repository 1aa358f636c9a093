"""The mission's sense of its own motion: wheel speed, the line's direction, duty slew.

Small pieces the phases share, each from encoder data only.
"""

import math

from linefollow_sim.controller.window import RecentRows, RecentWindow

# The line's curve, read over following between junctions (LineAxis.hold): blocks this
# long, the last three of them turning one way by more than this in all.
BLOCK_M = 0.05
CURVE_TURN_RAD = 0.2618  # 15 degrees


def ramp(current: float, target: float, step: float) -> float:
    """Move ``current`` towards ``target``: at once towards zero, by ``step`` away from it."""
    if current * target < 0.0:
        current = 0.0  # reversing: cut to the brake first
    if abs(target) <= abs(current):
        return target
    if target > current:
        return min(target, current + step)
    return max(target, current - step)


class SlewLimiter:
    """Limits how fast each wheel's duty may grow (1/s); cutting the duty acts at once.

    A 3pi+ motor's stall force is about four times its tyre's grip: a duty step spins the
    wheel and the encoders count ground that was not covered.
    """

    def __init__(self, max_rate_per_s: float) -> None:
        self.rate = max_rate_per_s
        self._out = (0.0, 0.0)
        self._t = 0.0

    def limit(self, cmd: tuple, t_s: float) -> tuple:
        step = self.rate * (t_s - self._t)
        self._t = t_s
        if cmd == self._out:  # the usual tick: nothing to limit
            return cmd
        left = ramp(self._out[0], cmd[0], step)
        right = ramp(self._out[1], cmd[1], step)
        self._out = (left, right)
        if left == cmd[0] and right == cmd[1]:
            return cmd
        # A plain pair (the contract's Command is any pair): a namedtuple's constructor is
        # a Python function, ten times a tuple's cost, and this runs on most ticks.
        return left, right


class WheelSpeed:
    """Wheel speeds from positions over the last ticks (one count in one 2 ms tick is
    0.14 m/s: speed from counts needs a window)."""

    def __init__(self, ticks: int = 12) -> None:
        self._history = RecentWindow(ticks)

    def add(self, t_s: float, left_m: float, right_m: float) -> None:
        self._history.append((t_s, left_m, right_m))

    def clear(self) -> None:
        self._history.clear()

    @property
    def mps(self) -> float:
        """The faster wheel's speed over the window, m/s (0 with no history)."""
        hist = self._history
        if len(hist) < 2:
            return 0.0
        t0, l0, r0 = hist.oldest()
        t, left, right = hist.newest()
        return max(abs(left - l0), abs(right - r0)) / (t - t0) if t > t0 else 0.0


class LineAxis:
    """The line's direction in the encoders' heading, from the last ``window_m`` of
    following, and the one held across a junction (``held_rad``), where the array cannot
    steer.

    A follower's heading swings about the line, and right after a turn the swing has not
    settled, so the mean heading alone is off by as much as 20 degrees on a short segment.
    The array says how far the robot's swing took it across the line: the array's
    lateral position ``e`` relative to the line grows as ``de/ds = (psi - axis) + L
    dpsi/ds`` (L the array's offset ahead of the axle), so over the window

        axis = mean(psi) + (offset_end - offset_start + L (psi_end - psi_start)) / span

    (``offset`` the line's position across the array, left positive): the mean heading
    corrected by where the swing left the robot. The last ``SKIP_M`` before the asked
    distance are left out: as the array nears a junction (or a tape's end) its outer
    sensors already see the other tape (a 2 mm footprint), which pulls the line's position
    over by a centimetre and would tilt the estimate by several degrees.

    On a curve the window's mean lags the line's direction where the window ends by the
    curvature times the distance from the window's centre to there: on a 24 cm radius
    (``paper_fig2_curved.toml``'s) about 14 degrees, and every follower met the junction at
    the curve's end 17 to 20 degrees off, the held direction steering the robot off the line
    ahead. The held direction (:meth:`hold`) adds that lag back where the line is seen to
    curve: the same estimate over each ``BLOCK_M`` (5 cm) of following since the last
    junction, the last three of them turning one way, step by step, by more than
    ``CURVE_TURN_RAD`` (15 degrees) in all, which is beyond what the followers' swing gives
    on a straight line (their blocks' spread there stays under 11 degrees on every bundled
    maze, 16 seeds, default and harsh settings). The curvature is that turn over the
    distance between the first and the last block's centres.
    """

    SKIP_M = 0.01

    def __init__(self, window_m: float, sensor_offset_m: float, samples: int = 400) -> None:
        self.window_m = window_m
        self.sensor_offset_m = sensor_offset_m
        # (distance m, rotation rad, line offset m, odometry x m, y m)
        self._samples = RecentRows(samples, 5)
        self.held_rad = 0.0
        # The line's direction over each BLOCK_M of following since the last junction (the
        # window's formula: the area under the rotation, plus offset + L rotation, from
        # where the block began to where it ended, over its length), the last four.
        self._blocks: list = []
        self._area = self._s = self._psi = self._mark_v = 0.0
        self._mark_s = -1.0  # where the present block began (-1: none yet)

    def add(self, s_m: float, rotation_rad: float, offset_m: float, x_m: float, y_m: float) -> None:
        self._samples.append((s_m, rotation_rad, offset_m, x_m, y_m))
        self._area += 0.5 * (self._psi + rotation_rad) * (s_m - self._s)
        self._s, self._psi = s_m, rotation_rad
        span = s_m - self._mark_s
        if span >= BLOCK_M:
            v = self._area + offset_m + self.sensor_offset_m * rotation_rad
            if self._mark_s >= 0.0:
                blocks = self._blocks
                blocks.append((v - self._mark_v) / span)
                if len(blocks) > 4:
                    blocks.pop(0)
            self._mark_s, self._mark_v = s_m, v

    def clear(self) -> None:
        self._samples.clear()
        self._blocks = []
        self._mark_s = -1.0

    def mean(self, s_m: float, fallback_rad: float) -> float:
        """The line's direction over the last ``window_m`` before ``s_m`` (``fallback_rad``
        if nothing was followed)."""
        last = s_m - self.SKIP_M
        first = last - self.window_m
        rows = self._samples
        data = rows.values
        # One pass over the window in place (no list of its rows: see RecentRows), in the
        # order and with the arithmetic of the sums over the rows in the window: the
        # tick mean's total, the distance mean's area, the first and last row.
        n = 0
        total = area = 0.0
        d0 = psi0 = off0 = d1 = psi1 = off1 = 0.0
        for i in range(len(rows)):
            j = rows.offset(i)
            d = data[j]
            if not first <= d <= last:
                continue
            psi = data[j + 1]
            if n:
                area += 0.5 * (psi1 + psi) * (d - d1)
            else:
                d0, psi0, off0 = d, psi, data[j + 2]
            total += psi
            d1, psi1, off1 = d, psi, data[j + 2]
            n += 1
        if not n:
            return fallback_rad
        span = d1 - d0
        if span < 0.02:  # too little following to read the swing from
            return total / n
        # The mean over distance, not over ticks: the robot creeps right after a turn,
        # where its heading is furthest off, and a tick mean would weight that most.
        mean = area / span
        return mean + (off1 - off0 + self.sensor_offset_m * (psi1 - psi0)) / span

    def side_reference(self, s_m: float, sensor_offset_m: float) -> tuple:
        """(side_m, x_m, y_m): the axle's offset from the line (left positive) where the
        array last read the line clean, ``SKIP_M`` to 3 cm before ``s_m``, and the
        odometry position it was at.
        The array sees the line ``offset`` to its left, and the heading's angle to the
        line puts ``L sin(angle)`` between axle and array. (0, None, None) with no such
        reading."""
        rows = self._samples
        data = rows.values
        for i in range(len(rows) - 1, -1, -1):  # newest first, in place
            j = rows.offset(i)
            d = data[j]
            if d > s_m - self.SKIP_M:
                continue
            if d < s_m - 0.03:
                break
            side = -(data[j + 2] + sensor_offset_m * (data[j + 1] - self.held_rad))
            return side, data[j + 3], data[j + 4]
        return 0.0, None, None

    def side_now(self, ref: tuple, x_m: float, y_m: float) -> float:
        """The axle's offset from the line now: the reference's, plus the odometry's
        sideways travel since across the line's held direction."""
        side, x0, y0 = ref
        if x0 is None:
            return side
        heading = math.pi / 2 + self.held_rad  # the line's direction in the odometry frame
        return side - (x_m - x0) * math.sin(heading) + (y_m - y0) * math.cos(heading)

    def hold(self, s_m: float, fallback_rad: float) -> None:
        """From here on hold the line's present direction: the window's mean, plus, on a
        curve, the line's turn from the window's centre to ``s_m`` (the last three
        blocks' turn over the 2 ``BLOCK_M`` between their centres). The blocks start
        again: the stretch of line they measure ends here."""
        held = self.mean(s_m, fallback_rad)
        b = self._blocks
        # Not a block that reaches into what the junction's tape pulls.
        k = len(b) - 1 if self._mark_s > s_m - self.SKIP_M else len(b)
        if k >= 3:
            turn = b[k - 1] - b[k - 3]
            step1, step2 = b[k - 2] - b[k - 3], b[k - 1] - b[k - 2]
            if abs(turn) > CURVE_TURN_RAD and step1 * turn > 0.0 and step2 * turn > 0.0:
                held += turn * (self.SKIP_M + 0.5 * self.window_m) / (2 * BLOCK_M)
        self.held_rad = held
        self._blocks = []
        self._mark_s = -1.0
