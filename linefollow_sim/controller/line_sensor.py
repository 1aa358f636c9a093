"""What the IR array says about the line: dark sensors, line position, dark runs.

One pass per tick over the raw readings: calibrate (0..1000), mark the dark sensors, and
average the line position, as Pololu's QTR ``readLineBlack`` does.
"""

from linefollow_sim.controller.calibration import SensorCalibration

DARK_THRESHOLD = 500  # calibrated value (0..1000) above which a sensor is over tape
PRESENT_THRESHOLD = 150  # any sensor above this: some tape is under the array


class LineSensor:
    """Turns raw readings into (dark mask, line offset) with a calibration."""

    def __init__(self, calibration: SensorCalibration, lateral_m: tuple[float, ...]) -> None:
        self.calibration = calibration
        self._lateral = lateral_m

    def sense(self, raw: tuple[int, ...]) -> tuple[int, float | None]:
        """(mask, offset): bit i of mask set when sensor i (0 = leftmost) is dark; offset is
        the weighted line position across the array in m, left positive, None if no tape.
        Sensors below the presence threshold do not count towards the position.
        """
        cal = self.calibration
        scale = cal.scale()
        mask = 0
        bit = 1
        total = 0.0
        moment = 0.0
        for v, lo, k, y in zip(raw, cal.minimum, scale, self._lateral):
            c = (v - lo) * k
            if c > 1000.0:
                c = 1000.0
            if c > PRESENT_THRESHOLD:
                total += c
                moment += c * y
                if c > DARK_THRESHOLD:
                    mask |= bit
            bit <<= 1
        return mask, (moment / total if total else None)


def dark_runs(mask: int, count: int) -> list[tuple[int, int]]:
    """Contiguous runs of dark sensors, left to right, as (first, last) indices."""
    runs = []
    i = 0
    while i < count:
        if mask >> i & 1:
            j = i
            while j + 1 < count and mask >> (j + 1) & 1:
                j += 1
            runs.append((i, j))
            i = j + 1
        else:
            i += 1
    return runs
