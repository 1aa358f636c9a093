"""What the IR array says about the line: dark sensors, line position, dark runs.

"Dark" is the line's side of the calibration, whichever its polarity: on a white line on
black a sensor over the line is "dark" (calibrated towards 1000) as over a black tape.

One pass per tick over the raw readings: calibrate (0..1000), mark the dark sensors, and
average the line position, as Pololu's QTR ``readLineBlack`` does, with thresholds set
from each sensor's measured noise so that a noisy ADC neither invents tape nor flickers:

- tape is present when a sensor reads above ``PRESENT_THRESHOLD`` or six noise
  deviations, whichever is higher (the floor reads about 1.5 deviations up after
  calibration: 4.5 deviations of margin);
- the line's position is the centroid of every sensor's reading above a floor of
  ``WEIGHT_FLOOR`` or four noise deviations, less that floor: a sensor a few millimetres
  beside the tape reads a few per cent, and that is what tells where a 19 mm line lies
  between two sensors that both read full black (cutting it off at the presence threshold
  left a dead band of +-2.5 mm, where the follower got no correction and the motor
  mismatch parked the robot at one edge of it); taking the floor off keeps the position
  continuous as a sensor's reading rises through it;
- ``darkness``: the sum of all calibrated readings, unclipped, which falls smoothly as a
  tape's end passes under the array (see :mod:`linefollow_sim.controller.tape_end`);
- a sensor is dark above ``DARK_THRESHOLD`` plus a hysteresis of two noise deviations,
  and stays dark until it falls below ``DARK_THRESHOLD`` less the same: a symmetric band,
  so the midpoint of a crossing (the junction centre) does not move.

A board whose sensors are not one row (the 3pi+ 2040's: the outer pair 14 mm behind the
middle three) sees a branch with its front sensors first: half the array is dark at once
only while the front sensor is still on the tape as the rear one reaches it (5 mm of a
19 mm tape, less when the line is met at an angle). So each sensor ahead of the rearmost
keeps reading dark in the mask for as far of travel as it is ahead of it (``hold``), as
long as the robot does not rotate more than ``HOLD_ROTATION_RAD`` meanwhile (turning in
place, where travel stands still and a held reading would go stale): the mask then reads
as a row at the rearmost sensors, where the mission reads a branch
(``RobotGeometry.branch_offset_m``). The line's position stays the live one.
"""

from linefollow_sim.controller.calibration import SensorCalibration

HOLD_ROTATION_RAD = 0.1  # a held reading lapses once the robot has turned this far

DARK_THRESHOLD = 500  # calibrated value (0..1000) above which a sensor is over tape
PRESENT_THRESHOLD = 150  # above this (or six noise deviations): some tape under the sensor
WEIGHT_FLOOR = 30  # above this (or four noise deviations) a reading weighs in the position


class _Sensor:
    """One sensor's numbers for :meth:`LineSensor.sense`: its floor level (counts) and
    gain (calibrated units per count), its thresholds (calibrated units) and its lateral
    position (m). Attributes, not items of a list per quantity: the compiled build reads
    them as doubles, where a list's item is a boxed float to unbox (docs/performance.md)."""

    def __init__(
        self,
        lo: float,
        gain: float,
        floor: float,
        present: float,
        dark_on: float,
        dark_off: float,
        lateral: float,
    ) -> None:
        self.lo = lo
        self.gain = gain
        self.floor = floor
        self.present = present
        self.dark_on = dark_on
        self.dark_off = dark_off
        self.lateral = lateral


class LineSensor:
    """Turns raw readings into (dark mask, line offset) with a calibration."""

    def __init__(
        self, calibration: SensorCalibration, lateral_m: tuple, forward_m: tuple = ()
    ) -> None:
        self.calibration = calibration
        self._lateral: tuple[float, ...] = lateral_m
        # Each sensor's distance ahead of the rearmost (m): how far its reading is held.
        rear = min(forward_m) if forward_m else 0.0
        self._hold: list[float] = (
            [x - rear for x in forward_m] if forward_m and max(forward_m) > rear else []
        )
        self._dark_s: list[float] = [-1e9] * len(self._hold)  # where each sensor last read dark (m)
        self._dark_rot: list[float] = [0.0] * len(self._hold)  # and the rotation then (rad)
        self._mask = 0
        # Each sensor's numbers, made again when the calibration's floor levels or scale
        # are other lists than they were made from (its gains follow from the two: the
        # scale, negated where the floor level is the maximum).
        self._sensors: list[_Sensor] = []
        self._made_for: tuple = (None, None)
        # The sum of the calibrated readings, not clipped: how much tape the array sees.
        self.darkness = 0.0

    def _tune(self, lo: list, gain: list, scale: list) -> None:
        """Each sensor's numbers: the calibration's ``lo`` and ``gain`` (read for
        ``scale``), and thresholds from its noise, in calibrated units."""
        noise = self.calibration.noise_counts()
        lateral = self._lateral
        sensors = []
        for i in range(len(lateral)):
            sd_c = noise[i] * scale[i]
            band = min(2.0 * sd_c, 200.0)
            sensors.append(
                _Sensor(
                    lo[i],
                    gain[i],
                    max(WEIGHT_FLOOR, 4.0 * sd_c),
                    max(PRESENT_THRESHOLD, 6.0 * sd_c),
                    DARK_THRESHOLD + band,
                    DARK_THRESHOLD - band,
                    lateral[i],
                )
            )
        self._sensors = sensors
        self._made_for = (lo, scale)

    def sense(self, raw: tuple[float, ...], s_m: float = 0.0, rotation_rad: float = 0.0) -> tuple:
        """(mask, offset): bit i of mask set when sensor i (0 = leftmost) is dark; offset is
        the weighted line position across the array in m, left positive, None if no tape.
        Readings below a sensor's noise floor do not count towards the position.
        ``s_m``, ``rotation_rad``: the distance driven and the rotation (odometry), for a
        board's held readings (see the module's docs; a row ignores them).
        """
        cal = self.calibration
        if cal.rc:
            raw = cal.linear(raw)
        scale = cal.scale()
        # The floor level and signed gain (a light line's readings fall towards it); on a
        # dark line these are the minimum and scale themselves.
        lo = cal.origin()
        gain = cal.gains()
        made = self._made_for
        if made[0] is not lo or made[1] is not scale:
            self._tune(lo, gain, scale)
        sensors = self._sensors
        previous = self._mask
        mask = 0
        bit = 1
        total = 0.0
        moment = 0.0
        seen = False
        darkness = 0.0
        # Indexed, not enumerate(zip(...)): no iterator and no tuple per sensor each tick.
        # (Typed for the compiled build: its arithmetic in doubles, as CPython's here.)
        for i in range(min(len(raw), len(sensors))):
            sensor = sensors[i]
            reading: float = raw[i]
            c = (reading - sensor.lo) * sensor.gain
            darkness += c
            if c > 1000.0:
                c = 1000.0
            if c > sensor.floor:
                w = c - sensor.floor
                total += w
                moment += w * sensor.lateral
                if c > sensor.present:
                    seen = True
            if c > (sensor.dark_off if previous & bit else sensor.dark_on):
                mask |= bit
            bit <<= 1
        self._mask = mask
        self.darkness = darkness
        if self._hold:
            mask = self._held(mask, s_m, rotation_rad)
        return mask, (moment / total if seen else None)

    def _held(self, mask: int, s_m: float, rotation_rad: float) -> int:
        """``mask`` with each front sensor's dark reading held for its distance ahead of
        the rearmost sensor, while the robot drives on without turning."""
        hold, dark_s, dark_rot = self._hold, self._dark_s, self._dark_rot
        for i in range(len(hold)):
            if mask >> i & 1:
                dark_s[i] = s_m
                dark_rot[i] = rotation_rad
            elif 0.0 <= s_m - dark_s[i] < hold[i]:
                turned = rotation_rad - dark_rot[i]
                if -HOLD_ROTATION_RAD < turned < HOLD_ROTATION_RAD:
                    mask |= 1 << i
        return mask


def dark_runs(mask: int, count: int) -> list:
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


def one_dark_run(mask: int) -> bool:
    """Whether the dark sensors of ``mask`` form exactly one run (len(dark_runs) == 1),
    found without building the runs: the turn phase asks every tick."""
    if mask <= 0:
        return False
    while not mask & 1:  # shift out the light sensors on the right end of the mask
        mask >>= 1
    return mask & (mask + 1) == 0


def edge_run_middle(mask: int, count: int, from_left: bool) -> float | None:
    """The middle index of the leftmost (``from_left``) or rightmost run of dark sensors
    (``0.5 * (first + last)`` of that run of :func:`dark_runs`), None if none is dark.
    Found without building the list of runs: the turn phase asks every tick."""
    if not mask & ((1 << count) - 1):
        return None
    step = 1 if from_left else -1
    i = 0 if from_left else count - 1
    while not mask >> i & 1:
        i += step
    j = i
    while 0 <= j + step < count and mask >> (j + step) & 1:
        j += step
    return 0.5 * (i + j)
