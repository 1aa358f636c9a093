"""The IR reflectance array: raw ADC readings of the floor under each sensor.

The floor raster is blurred once by the sensor footprint; each reading is then a bilinear
sample of that image at the sensor's position, turned into ADC counts with the sensor's
own gain and offset, plus Gaussian noise. Plain float maths on a flat memoryview: for 8
points it is several times faster than numpy's per-call overhead.
"""

from __future__ import annotations

import math

import numpy as np

from linefollow_sim.errors import ParamsError
from linefollow_sim.robot.params import IRArrayParams, NominalParams, RobotTruth
from linefollow_sim.track.raster import Floor

_NOISE_BLOCK = 4096  # readings' worth of noise drawn from the run's generator at once


class IRArray:
    """Reads the floor under each sensor of the array. Sensor 0 is the leftmost."""

    def __init__(
        self,
        params: IRArrayParams,
        truth: RobotTruth,
        floor: Floor,
        rng: np.random.Generator,
        read_period_s: float = 0.002,
        nominal: NominalParams | None = None,
    ) -> None:
        """``nominal``: the robot's nominal figures, which a board layout
        (``params.sensor_x_m``, ``sensor_y_m``) is stated against (default: the defaults)."""
        if params.read_duration_s > read_period_s:
            raise ParamsError(
                f"[ir] an RC read takes up to {params.read_duration_s * 1e6:g} us (charge "
                f"{params.rc_charge_us:g} us + timeout {params.rc_timeout_counts} us), longer "
                f"than the control period ({read_period_s * 1e6:g} us)"
            )
        self.params = params
        # float32: half the memory of a large floor; a memoryview still yields Python floats.
        blurred = np.ascontiguousarray(floor.blurred(params.footprint_sigma_m), dtype=np.float32)
        self._rows, self._cols = blurred.shape
        self._pixels = memoryview(blurred.ravel())  # type: ignore[arg-type]
        self._keep = blurred  # owns the buffer behind the memoryview
        self._x0 = floor.x0_m
        self._y1 = floor.y1_m
        self._inv_res = 1.0 / floor.resolution_m
        self._floor_reflectance = floor.floor_reflectance
        nom = nominal or NominalParams()
        self._forward = truth.sensor_offset_m
        self._lateral = truth.lateral_offsets_m(params.count, params.sensor_y_m, nom.sensor_pitch_m)
        self._forwards = truth.forward_offsets_m(
            params.count, params.sensor_x_m, nom.sensor_offset_m
        )
        self._board = bool(params.sensor_x_m)  # not one straight row
        self._rc = params.kind == "rc"
        n = params.count
        gains = 1.0 + params.gain_spread * rng.standard_normal(n)
        offsets = params.offset_counts + params.offset_spread_counts * rng.standard_normal(n)
        self.gains = tuple(float(g) * params.span_counts for g in gains)
        self.offsets = tuple(float(o) for o in offsets)
        self._rng = rng
        self.read_period_s = read_period_s
        self._block_tick = 0
        # Drawn only when there is ambient light: a perfect robot's random stream is unchanged.
        ambient = params.rc_ambient if self._rc else params.ambient_counts
        self._ambient_phase = float(rng.uniform(0, 2 * np.pi)) if ambient else 0.0
        self._noise: list[float] = []
        self._noise_i = 0
        self._adc_max = params.adc_max
        # (lateral m, forward m, a, b). Analog: a = gain, b = offset + gain, raw = b - a *
        # reflectance. RC: a = the white time x (1 + k) x relative gain, b = the offset's
        # spread, raw = b + a / (reflectance + k + ambient).
        self._dark = params.rc_dark_fraction
        if self._rc:
            scale = params.rc_white_us * (1.0 + self._dark) / params.span_counts
            ab = [(g * scale, o - params.offset_counts) for g, o in zip(self.gains, self.offsets)]
        else:
            ab = [(g, o + g) for g, o in zip(self.gains, self.offsets)]
        self._sensors = tuple(
            (lat, fwd, a, b) for lat, fwd, (a, b) in zip(self._lateral, self._forwards, ab)
        )
        self._half_span = max(abs(lat) for lat in self._lateral)
        # How far a board's sensors reach from the row's centre (0 on a row).
        self._board_reach = max(
            math.hypot(lat, fwd - self._forward) for lat, fwd in zip(self._lateral, self._forwards)
        ) if self._board else 0.0  # fmt: skip

    def _noise_block(self) -> np.ndarray:
        """The next block of reading noise (counts), drawn from the run's generator.

        Ambient light goes in here too: it lowers every sensor's reading alike and varies
        slowly, and the array is read once per control tick, so reading k of the block
        belongs to tick ``(block start + k) // n`` at ``read_period_s`` apart.
        """
        n = len(self._lateral)
        block = self._rng.standard_normal(_NOISE_BLOCK * n) * self.params.noise_counts
        if self._rc:
            return self._rc_block(block, n)
        amb = self.params.ambient_counts
        if amb:
            ticks = self._block_tick + np.repeat(np.arange(_NOISE_BLOCK), n)
            t = ticks * self.read_period_s
            w = 2 * np.pi / self.params.ambient_period_s
            block -= amb * (0.5 + 0.5 * np.sin(w * t + self._ambient_phase))
        self._block_tick += _NOISE_BLOCK
        return block

    def _rc_block(self, noise: np.ndarray, n: int) -> np.ndarray:
        """An RC array's block: (noise, ambient) per reading, interleaved. Ambient light
        adds to the current that discharges the capacitor, so it divides the time and
        cannot be folded into the additive noise as an ADC's can."""
        out = np.zeros(2 * noise.size)
        out[0::2] = noise
        amb = self.params.rc_ambient
        if amb:
            ticks = self._block_tick + np.repeat(np.arange(_NOISE_BLOCK), n)
            t = ticks * self.read_period_s
            w = 2 * np.pi / self.params.ambient_period_s
            out[1::2] = amb * (0.5 + 0.5 * np.sin(w * t + self._ambient_phase))
        self._block_tick += _NOISE_BLOCK
        return out

    def core_args(self) -> tuple:
        """What the compiled tick core needs to read this array as :meth:`read` does."""
        return (
            self._keep,
            self._rows,
            self._cols,
            self._x0,
            self._y1,
            self._inv_res,
            self._floor_reflectance,
            self._forward,
            self._adc_max,
            self._half_span,
            self._board_reach,
            int(self._rc),
            self._dark,
            self._sensors,
            self._noise_block,
        )

    def sensor_offsets(self) -> list[tuple[float, float]]:
        """Each sensor's (lateral, forward) offset from the axle midpoint, m (true, as
        built), in the array's order."""
        return list(zip(self._lateral, self._forwards))

    def sensor_positions(
        self, x_m: float, y_m: float, heading_rad: float
    ) -> list[tuple[float, float]]:
        """World positions of the sensors for a robot pose (axle midpoint and heading)."""
        c, s = math.cos(heading_rad), math.sin(heading_rad)
        out = []
        for lat, fwd in zip(self._lateral, self._forwards):
            fx, fy = x_m + fwd * c, y_m + fwd * s
            out.append((fx - lat * s, fy + lat * c))
        return out

    def reflectance(self, x_m: float, y_m: float) -> float:
        """Bilinear sample of the blurred floor at a world point (floor outside the image)."""
        col = (x_m - self._x0) * self._inv_res - 0.5
        row = (self._y1 - y_m) * self._inv_res - 0.5
        c0 = math.floor(col)
        r0 = math.floor(row)
        if c0 < 0 or r0 < 0 or c0 + 1 >= self._cols or r0 + 1 >= self._rows:
            return self._floor_reflectance
        fc, fr = col - c0, row - r0
        px, cols = self._pixels, self._cols
        i = r0 * cols + c0
        top = px[i] + (px[i + 1] - px[i]) * fc
        bottom = px[i + cols] + (px[i + cols + 1] - px[i + cols]) * fc
        return top + (bottom - top) * fr

    def read(self, x_m: float, y_m: float, heading_rad: float) -> tuple[int, ...]:
        """Raw counts of every sensor for a robot pose (ADC counts, or RC microseconds).

        The bilinear lookup of :meth:`reflectance` is inlined: this runs at the control rate
        and is the largest cost of a simulated step after pymunk itself.
        """
        n = len(self._lateral)
        per = 2 * n if self._rc else n
        if self._noise_i + per > len(self._noise):
            self._noise = self._noise_block().tolist()
            self._noise_i = 0
        noise, k = self._noise, self._noise_i
        self._noise_i = k + per
        c, s = math.cos(heading_rad), math.sin(heading_rad)
        inv = self._inv_res
        # Pixel coordinates of the array centre, and their change per metre leftwards.
        col_f = (x_m + self._forward * c - self._x0) * inv - 0.5
        row_f = (self._y1 - y_m - self._forward * s) * inv - 0.5
        dcol, drow = -s * inv, -c * inv
        if self._edge(col_f, row_f, dcol, drow, inv):
            refls = [
                self.reflectance(px, py) for px, py in self.sensor_positions(x_m, y_m, heading_rad)
            ]
        else:
            refls = self._inside(x_m, y_m, c, s, col_f, row_f, dcol, drow)
        top = self._adc_max
        out = []
        if self._rc:
            dark = self._dark
            for (_, _, a, b), refl in zip(self._sensors, refls):
                v = int(b + a / (refl + dark + noise[k + 1]) + noise[k] + 0.5)
                k += 2
                out.append(0 if v < 0 else (top if v > top else v))
            return tuple(out)
        for (_, _, gain, base), refl in zip(self._sensors, refls):
            v = int(base - gain * refl + noise[k] + 0.5)
            k += 1
            out.append(0 if v < 0 else (top if v > top else v))
        return tuple(out)

    def _edge(self, col_f: float, row_f: float, dcol: float, drow: float, inv: float) -> bool:
        """Whether some sensor may lie within a pixel of the image's edge: then every
        sensor takes the bounds-checked lookup."""
        # A row's sensors lie on a segment: if both ends are well inside the image, all are.
        reach = self._half_span
        ends_c = (col_f - reach * dcol, col_f + reach * dcol)
        ends_r = (row_f - reach * drow, row_f + reach * drow)
        if (
            min(ends_c) < 1
            or min(ends_r) < 1
            or max(ends_c) > self._cols - 2
            or max(ends_r) > self._rows - 2
        ):
            return True
        if self._board:  # a board's: within a circle round the row's centre
            r = self._board_reach * inv
            return (
                col_f - r < 1
                or row_f - r < 1
                or col_f + r > self._cols - 2
                or row_f + r > self._rows - 2
            )
        return False

    def _inside(
        self,
        x_m: float,
        y_m: float,
        c: float,
        s: float,
        col_f: float,
        row_f: float,
        dcol: float,
        drow: float,
    ) -> list[float]:
        """Every sensor's reflectance, all well inside the image (no bounds checks)."""
        px, cols = self._pixels, self._cols
        inv = self._inv_res
        out = []
        for lat, fwd, _, _ in self._sensors:
            if self._board:
                col_f = (x_m + fwd * c - self._x0) * inv - 0.5
                row_f = (self._y1 - y_m - fwd * s) * inv - 0.5
            col = col_f + lat * dcol
            row = row_f + lat * drow
            c0 = int(col)  # col, row > 0 here: truncation is floor
            r0 = int(row)
            fc = col - c0
            j = r0 * cols + c0
            a0 = px[j]
            b0 = px[j + cols]
            t = a0 + (px[j + 1] - a0) * fc
            out.append(t + (b0 + (px[j + cols + 1] - b0) * fc - t) * (row - r0))
        return out
