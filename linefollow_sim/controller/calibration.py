"""Per-sensor calibration from a sweep over the line, as Pololu's QTR library does it,
made robust to a noisy ADC.

A reading is mapped to 0 (the floor) .. 1000 (the tape) for that sensor, which removes
the part-to-part gain and offset spread of the array. The floor and tape levels are the
lowest and highest of a *4-sample moving average* of the sweep's readings, not of single
readings: a single noisy reading's extreme lies 3 noise deviations out, and a floor level
taken from it would put every floor reading a few hundredths above zero, where noise
alone then crosses the "tape present" threshold. The sweep also measures each sensor's
noise (the mean size of one tick's change, capped so that crossing a tape edge does not
count), from which :mod:`line_sensor` sets its thresholds.
"""

_TAPS = 4  # moving-average length for the floor and tape levels
_STEP_CAP = 100  # a tick's change larger than this is the sensor crossing an edge


class SensorCalibration:
    """Running floor/tape levels and noise per sensor; the mapping to calibrated 0..1000."""

    def __init__(self, count: int) -> None:
        self.count = count
        self.minimum: list = [1 << 30] * count
        self.maximum: list = [-1] * count
        self._recent: list = []  # the last _TAPS raw frames
        self._last: tuple | None = None
        self._step_sum = [0] * count
        self._steps = 0
        self._scale: list | None = None

    def update(self, raw: tuple) -> None:
        """Widen the levels with one frame of raw readings."""
        recent = self._recent
        recent.append(raw)
        if len(recent) > _TAPS:
            recent.pop(0)
        last = self._last
        if last is not None:
            sums = self._step_sum
            for i in range(self.count):
                d = raw[i] - last[i]
                if d < 0:
                    d = -d
                sums[i] += d if d < _STEP_CAP else _STEP_CAP
            self._steps += 1
        self._last = raw
        if len(recent) < _TAPS:
            return
        lo, hi = self.minimum, self.maximum
        for i in range(self.count):
            total = 0
            for frame in recent:
                total += frame[i]
            v = total / _TAPS
            if v < lo[i]:
                lo[i] = v
            if v > hi[i]:
                hi[i] = v
        self._scale = None

    def contrast(self) -> int:
        """Smallest tape - floor level over the sensors: how well the sweep saw both."""
        if self.maximum[0] < 0:
            return 0
        return int(min(h - lo for lo, h in zip(self.minimum, self.maximum)))

    def noise_counts(self) -> list:
        """Each sensor's reading noise (standard deviation, raw counts), from the sweep:
        the mean absolute change of one tick is 2 / sqrt(pi) of it for white noise."""
        if not self._steps:
            return [0.0] * self.count
        return [s / self._steps / 1.128 for s in self._step_sum]

    def scale(self) -> list:
        """Per-sensor factor from counts above the floor level to the 0..1000 range."""
        if self._scale is None:
            self._scale = [1000.0 / max(h - lo, 1) for lo, h in zip(self.minimum, self.maximum)]
        return self._scale

    def calibrated(self, raw: tuple) -> list:
        """Readings mapped to 0..1000 (clipped)."""
        out = []
        for v, lo, k in zip(raw, self.minimum, self.scale()):
            c = int((v - lo) * k)
            out.append(0 if c < 0 else (1000 if c > 1000 else c))
        return out
