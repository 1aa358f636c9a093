"""Per-sensor min/max calibration, as Pololu's QTR library does it.

A reading is mapped to 0 (lightest seen) .. 1000 (darkest seen) for that sensor, which
removes the part-to-part gain and offset spread of the array.
"""


class SensorCalibration:
    """Running min/max per sensor and the mapping to calibrated values 0..1000."""

    def __init__(self, count: int) -> None:
        self.minimum = [1 << 30] * count
        self.maximum = [-1] * count
        self._scale: list[float] | None = None

    def update(self, raw: tuple[int, ...]) -> None:
        """Widen the min/max with one frame of raw readings."""
        lo, hi = self.minimum, self.maximum
        for i, v in enumerate(raw):
            if v < lo[i]:
                lo[i] = v
            if v > hi[i]:
                hi[i] = v
        self._scale = None

    def contrast(self) -> int:
        """Smallest max - min over the sensors: how well calibration saw both tape and floor."""
        return min(h - lo for lo, h in zip(self.minimum, self.maximum))

    def scale(self) -> list[float]:
        """Per-sensor factor from counts above the minimum to the 0..1000 range."""
        if self._scale is None:
            self._scale = [1000.0 / max(h - lo, 1) for lo, h in zip(self.minimum, self.maximum)]
        return self._scale

    def calibrated(self, raw: tuple[int, ...]) -> list[int]:
        """Readings mapped to 0..1000 (clipped)."""
        out = []
        for v, lo, k in zip(raw, self.minimum, self.scale()):
            c = int((v - lo) * k)
            out.append(0 if c < 0 else (1000 if c > 1000 else c))
        return out
