"""The mission's sense of its own motion: wheel speed, the line's direction, duty slew.

Small pieces the phases share, each from encoder data only.
"""

from linefollow_sim.controller.contract import Command
from linefollow_sim.controller.window import RecentWindow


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
        return Command(left, right)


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
    """The line's direction: the mean encoder heading over the last ``window_m`` of
    following (a follower's heading swings about the line), and the one held across a
    junction (``held_rad``), where the array cannot steer."""

    def __init__(self, window_m: float, samples: int = 400) -> None:
        self.window_m = window_m
        self._samples = RecentWindow(samples)  # (distance m, rotation rad)
        self.held_rad = 0.0

    def add(self, s_m: float, rotation_rad: float) -> None:
        self._samples.append((s_m, rotation_rad))

    def clear(self) -> None:
        self._samples.clear()

    def mean(self, s_m: float, fallback_rad: float) -> float:
        """Mean heading over the last ``window_m`` before ``s_m`` (``fallback_rad`` if none)."""
        recent = [psi for d, psi in self._samples if d >= s_m - self.window_m]
        if not recent:
            return fallback_rad
        return sum(recent) / len(recent)

    def hold(self, s_m: float, fallback_rad: float) -> None:
        """From here on hold the line's present direction."""
        self.held_rad = self.mean(s_m, fallback_rad)
