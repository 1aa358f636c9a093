"""A plain PID line follower, written against the run contract only.

    linefollow-sim run mazes/corners.toml --out out/lf \
        --firmware examples/line_follower.py:LineFollower

It calibrates by turning in place over the line (each sensor's darkest and lightest
reading), follows the line with PID on the weighted line position, spins towards the side
where it last saw the line when it loses it (a corner), and stops for good once the whole
array has been dark for 8 cm (the end zone). Plain Python and ``math``: the
same file runs under MicroPython.

Parameters (``--firmware-params FILE.toml``, all optional): ``duty`` (base duty, 0.35),
``kp`` (duty per unit of line position, 0.9), ``kd`` (duty per unit/s, 0.02).
"""

import math

from linefollow_sim.controller.contract import Command

SWEEP_RAD = math.radians(50.0)


class LineFollower:
    def __init__(self, geometry, params=None):
        p = params or {}
        self.duty = float(p.get("duty", 0.35))
        self.kp = float(p.get("kp", 0.9))
        self.kd = float(p.get("kd", 0.02))
        self.n = geometry.sensor_count
        self.m_per_count = math.pi * geometry.wheel_diameter_m / geometry.counts_per_wheel_rev
        self.base_m = geometry.wheel_base_m
        self.lo = [geometry.adc_max] * self.n
        self.hi = [0] * self.n
        self.targets = [SWEEP_RAD, -SWEEP_RAD, 0.0]  # calibration sweep, by the encoders
        self.done = False
        self.status = "running"
        self.reason = ""
        self.phase = "calibrate"
        self.last_pos = 0.0
        self.last_t = 0.0
        self.dark_from = None  # distance at which the whole array went dark
        self.lost_from = None  # rotation at which the line was lost

    def step(self, frame):
        t, raw = frame[0], frame[1]
        left_m = frame[2] * self.m_per_count
        right_m = frame[3] * self.m_per_count
        distance = 0.5 * (left_m + right_m)
        rotation = (right_m - left_m) / self.base_m
        if self.done:
            return Command(0.0, 0.0)
        if self.phase == "calibrate":
            for i in range(self.n):
                self.lo[i] = min(self.lo[i], raw[i])
                self.hi[i] = max(self.hi[i], raw[i])
            while self.targets:
                err = self.targets[0] - rotation
                if abs(err) > math.radians(2.0):
                    d = 0.2 if err > 0 else -0.2
                    return Command(-d, d)
                self.targets.pop(0)
            self.phase = "follow"
        # Calibrated readings 0 (floor) .. 1 (tape); position -1 (right) .. +1 (left).
        values = []
        for i in range(self.n):
            span = max(self.hi[i] - self.lo[i], 1)
            values.append(min(1.0, max(0.0, (raw[i] - self.lo[i]) / span)))
        dark = sum(1 for v in values if v > 0.5)
        if dark == self.n:  # the whole array on tape: the end zone (or a crossing line)
            if self.dark_from is None:
                self.dark_from = distance
            if distance - self.dark_from > 0.08:  # axle 4 cm into the zone
                self.done = True
                self.phase = "done"
                return Command(0.0, 0.0)
        else:
            self.dark_from = None
        total = sum(values)
        if total < 0.3:  # no line: spin towards where it was last seen
            if self.lost_from is None:
                self.lost_from = rotation
            if abs(rotation - self.lost_from) > math.radians(400.0):
                self.done = True
                self.status = "lost"
                self.reason = "spun round and found no line"
                return Command(0.0, 0.0)
            self.phase = "search"
            d = 0.25 if self.last_pos > 0 else -0.25
            return Command(-d, d)
        self.lost_from = None
        self.phase = "follow"
        mid = (self.n - 1) / 2
        pos = sum(v * (mid - i) for i, v in enumerate(values)) / (total * mid)
        dt = t - self.last_t
        rate = (pos - self.last_pos) / dt if dt > 0 else 0.0
        self.last_pos, self.last_t = pos, t
        u = self.kp * pos + self.kd * rate
        base = self.duty * (1.0 - 0.6 * abs(pos))  # slow down where the line bends away
        left = max(-1.0, min(1.0, base - u))
        right = max(-1.0, min(1.0, base + u))
        return Command(left, right)

    def report(self):
        return {"status": self.status, "reason": self.reason, "calibration": [self.lo, self.hi]}
