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

Either polarity: raw counts rise as the floor darkens, so a black tape on a white board
reads the sweep's high extreme and a white line on a black board its low one. Which is the
line is told (``set_polarity``) or found from the sweep (``sweep_polarity``): each sensor
spends most of the sweep over the floor, so the line is the minority extreme, the one the
sweep's mean reading lies farther from. Calibrated 0 is always the floor, 1000 the line.
An RC sensor (``rc``: Pololu's QTR-RC, the 3pi+ 2040's) reads a discharge time t, which
is inverse to the light the sensor receives (its phototransistor's current): half a
sensor's footprint over black tape reads about 300 us of 1024, not the midpoint. Each
reading is taken as ``adc_max x (1 - (adc_max / 8) / t)`` first (``linear``): linear in
1 / t, so in the light received and the tape's cover, on a scale like an ADC's counts
(the floor's 170 us about 250, a timeout about 900); the calibration then maps it to
0..1000 as it does an ADC's counts, and half a footprint over the tape reads about 500.
"""

TYPE_CHECKING = False  # (typing's, which MicroPython lacks: True for mypy only)
if TYPE_CHECKING:
    from typing import Final

DARK = "dark"  # the line reads darker than the floor (black tape on a white board)
LIGHT = "light"  # the line reads brighter (a white line on a black board)

# (Final: the compiled build reads them as constants, not from the module's dictionary.)
_TAPS: "Final" = 4  # moving-average length for the floor and tape levels
_STEP_CAP: "Final" = 100  # a tick's change larger than this is the sensor crossing an edge


class SensorCalibration:
    """Running floor/tape levels and noise per sensor; the mapping to calibrated 0..1000.

    (The readings and sums are typed float: the compiled build adds them as doubles, where
    it added boxed numbers. An ADC's counts are small ints, exact as doubles, so its sums
    and levels are the values the source's int arithmetic gives, bit for bit.)"""

    def __init__(self, count: int, rc: bool = False, adc_max: int = 1023) -> None:
        self.count = count
        self.rc = rc  # readings are RC discharge times: linearised first (``linear``)
        self._rc_max = float(adc_max)
        self._rc_k = adc_max * adc_max / 8.0
        self.minimum: list = [1 << 30] * count
        self.maximum: list = [-1] * count
        # The last _TAPS frames' readings, frame f's sensor i at (f % _TAPS) * count + i.
        self._taps: list = [0] * (_TAPS * count)
        self._step_sum: list = [0] * count  # (ints, or floats from an RC sensor)
        self._steps = 0
        self._scale: list | None = None
        self._sum: list = [0] * count  # each sensor's readings summed over the sweep
        self._frames = 0
        self.light = False  # True: the line is the low extreme (see set_polarity)
        self._gains: list | None = None
        self._gains_for: list | None = None

    def linear(self, raw: tuple) -> tuple:
        """The readings on a scale linear in the light received: an RC sensor's times
        as ``adc_max - adc_max^2 / (8 t)`` (inverse in t), an ADC's counts as they are."""
        if not self.rc:
            return raw
        top, k = self._rc_max, self._rc_k
        return tuple(top - k / (t if t > 1 else 1) for t in raw)

    def update(self, raw: tuple) -> None:
        """Widen the levels with one frame of raw readings."""
        if self.rc:
            raw = self.linear(raw)
        count = self.count
        taps = self._taps
        frames = self._frames
        at = frames % _TAPS * count  # this frame's place among the last frames
        last = (frames + _TAPS - 1) % _TAPS * count  # the frame before's
        steps, sums = self._step_sum, self._sum
        for i in range(count):
            x: float = raw[i]
            if frames:
                before: float = taps[last + i]
                d = x - before
                if d < 0:
                    d = -d
                step: float = steps[i]
                # (Each branch a float sum: a float-or-int operand is added boxed.)
                steps[i] = step + d if d < _STEP_CAP else step + _STEP_CAP
            total: float = sums[i]
            sums[i] = total + x
            taps[at + i] = x
        if frames:
            self._steps += 1
        frames += 1
        self._frames = frames
        if frames < _TAPS:
            return
        oldest = frames % _TAPS  # the last _TAPS frames summed oldest first, as they came
        lo, hi = self.minimum, self.maximum
        for i in range(count):
            total = taps[oldest * count + i]
            for k in range(1, _TAPS):
                tap: float = taps[(oldest + k) % _TAPS * count + i]
                total += tap
            v = total / _TAPS
            lo_i: float = lo[i]
            if v < lo_i:
                lo[i] = v
            hi_i: float = hi[i]
            if v > hi_i:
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

    def sweep_polarity(self) -> str:
        """DARK or LIGHT: where the sweep's mean reading lies between the levels, pooled
        over the sensors (the floor, the majority, pulls the mean towards its own level)."""
        if not self._frames or self.maximum[0] < 0:
            return DARK
        share = 0.0
        for total, lo, hi in zip(self._sum, self.minimum, self.maximum):
            share += (total / self._frames - lo) / max(hi - lo, 1)
        return LIGHT if share / self.count > 0.5 else DARK

    def set_polarity(self, polarity: str) -> None:
        """Read the line as the high (DARK) or the low (LIGHT) extreme from now on."""
        self.light = polarity == LIGHT
        self._gains = None

    def origin(self) -> list:
        """Each sensor's floor level: the calibrated 0 (counts)."""
        return self.maximum if self.light else self.minimum

    def gains(self) -> list:
        """Per-sensor factor from counts off :meth:`origin` to calibrated units: the
        :meth:`scale`, negated on a light line (its readings fall towards the line)."""
        scale = self.scale()
        if not self.light:
            return scale
        if self._gains is None or self._gains_for is not scale:
            self._gains = [-k for k in scale]
            self._gains_for = scale
        return self._gains

    def scale(self) -> list:
        """Per-sensor factor from counts above the floor level to the 0..1000 range."""
        if self._scale is None:
            self._scale = [1000.0 / max(h - lo, 1) for lo, h in zip(self.minimum, self.maximum)]
        return self._scale

    def calibrated(self, raw: tuple) -> list:
        """Readings mapped to 0..1000 (clipped)."""
        if self.rc:
            raw = self.linear(raw)
        out = []
        for v, lo, k in zip(raw, self.origin(), self.gains()):
            c = int((v - lo) * k)
            out.append(0 if c < 0 else (1000 if c > 1000 else c))
        return out
