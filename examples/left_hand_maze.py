"""A left-hand-rule maze solver, written against the run contract only.

    linefollow-sim run mazes/paper_fig1.toml --out out/lh \
        --firmware examples/left_hand_maze.py:LeftHandSolver

The oldest maze rule: keep your left hand on the wall. At every junction take the left way
if there is one, else straight on, else the right; turn round at a dead end. In a maze
without loops that reaches the end zone. Phases:

- ``calibrate``: turn in place over the line, record each sensor's darkest and lightest;
- ``follow``: proportional line following; the outer sensors on tape mark a branch:
  note which sides, drive on until the array is past it (``cross``), look straight ahead;
- ``to_centre``: drive the axle onto the junction (the array is ``sensor_offset_m`` ahead);
- ``turn``: turn in place until the new line is under the middle of the array;
- the whole array dark for 6 cm is the end zone: stop for good.

Plain Python and ``math``, nothing but the contract: the same file runs under MicroPython.
"""

import math

from linefollow_sim.controller.contract import Command

DUTY = 0.3
SLOW = 0.2


class LeftHandSolver:
    def __init__(self, geometry, params=None):
        self.n = geometry.sensor_count
        self.offset_m = geometry.sensor_offset_m
        self.m_per_count = math.pi * geometry.wheel_diameter_m / geometry.counts_per_wheel_rev
        self.base_m = geometry.wheel_base_m
        self.lo = [geometry.adc_max] * self.n
        self.hi = [0] * self.n
        self.sweep = [math.radians(50), -math.radians(50), 0.0]
        self.done = False
        self.status = "running"
        self.reason = ""
        self.phase = "calibrate"
        self.turns = ""  # every decision, L S R B
        self.sides = ""  # branch sides seen while crossing
        self.mark = 0.0  # a distance the current phase measures from
        self.turn_from = 0.0
        self.turn_dir = 0  # +1 left, -1 right
        self.turn_min = 0.0
        self.gap_from = None
        self.pending = ""

    # -- sensing --------------------------------------------------------------------------
    def _dark(self, raw):
        """Which sensors see tape (0 = leftmost), from the calibrated readings."""
        out = []
        for i in range(self.n):
            span = max(self.hi[i] - self.lo[i], 1)
            out.append((raw[i] - self.lo[i]) / span > 0.5)
        return out

    def _position(self, dark):
        """Line position, left positive, in sensor pitches (None: no tape)."""
        mid = (self.n - 1) / 2
        idx = [mid - i for i in range(self.n) if dark[i]]
        return sum(idx) / len(idx) if idx else None

    # -- the tick ---------------------------------------------------------------------------
    def step(self, frame):
        raw = frame[1]
        left_m = frame[2] * self.m_per_count
        right_m = frame[3] * self.m_per_count
        s = 0.5 * (left_m + right_m)
        rot = (right_m - left_m) / self.base_m
        if self.done:
            return Command(0.0, 0.0)
        if self.phase == "calibrate":
            for i in range(self.n):
                self.lo[i] = min(self.lo[i], raw[i])
                self.hi[i] = max(self.hi[i], raw[i])
            while self.sweep:
                err = self.sweep[0] - rot
                if abs(err) > math.radians(2.0):
                    d = 0.2 if err > 0 else -0.2
                    return Command(-d, d)
                self.sweep.pop(0)
            self.phase = "follow"
        dark = self._dark(raw)
        half = self.n // 2
        left_branch = all(dark[:half])
        right_branch = all(dark[half:])
        if self.phase == "follow":
            if left_branch or right_branch:
                self.phase, self.mark, self.sides = "cross", s, ""
            else:
                pos = self._position(dark)
                if pos is None:  # the line ended: a dead end
                    if self.gap_from is None:
                        self.gap_from = s
                    if s - self.gap_from > 0.01:
                        self.gap_from = None
                        return self._begin_turn("B", rot)
                    return Command(DUTY, DUTY)
                self.gap_from = None
                u = 0.05 * pos
                return Command(DUTY - u, DUTY + u)
        if self.phase == "cross":
            if all(dark) and s - self.mark > 0.06:
                self.done = True  # the end zone
                self.phase = "done"
                return Command(0.0, 0.0)
            if left_branch:
                self.sides += "L"
            if right_branch:
                self.sides += "R"
            if not dark[0] and not dark[-1] and s - self.mark > 0.03:
                ahead = any(dark[half - 1 : half + 1])
                if "L" in self.sides:
                    way = "L"
                elif ahead:
                    way = "S"
                else:
                    way = "R"
                self.turns += way
                if way == "S":
                    self.phase = "follow"
                else:
                    # The array is past the junction: the axle has the rest of the sensor
                    # offset to go, less the 3 cm driven since the crossing began.
                    self.phase = "to_centre"
                    self.mark = s + self.offset_m - 0.03
                    self.pending = way
            return Command(SLOW, SLOW)
        if self.phase == "to_centre":
            if s >= self.mark:
                return self._begin_turn(self.pending, rot)
            return Command(SLOW, SLOW)
        if self.phase == "turn":
            turned = (rot - self.turn_from) * self.turn_dir
            if turned > self.turn_min and (dark[half - 1] or dark[half]):
                self.phase = "follow"
                return Command(0.0, 0.0)
            if turned > self.turn_min + math.radians(120):
                self.done = True
                self.status = "lost"
                self.reason = "a turn found no line"
                return Command(0.0, 0.0)
            d = 0.25 * self.turn_dir
            return Command(-d, d)
        return Command(0.0, 0.0)

    def turn_dir_for(self, way):
        return 1 if way in ("L", "B") else -1

    def _begin_turn(self, way, rot):
        if way == "B":
            self.turns += "B"
        self.phase = "turn"
        self.turn_from = rot
        self.turn_dir = self.turn_dir_for(way)
        self.turn_min = math.radians(150 if way == "B" else 60)
        return Command(0.0, 0.0)

    def report(self):
        return {"status": self.status, "reason": self.reason, "turns": self.turns}
