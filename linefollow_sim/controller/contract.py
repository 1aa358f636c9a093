"""The run boundary: what firmware reads each control tick, what it commands, what it knows.

This is the contract between the simulator (or a real robot's adapter) and any firmware.
A firmware is any object with this shape (no base class needed)::

    class MyFirmware:
        def __init__(self, geometry): ...      # RobotGeometry: the robot's NOMINAL figures
        def step(self, frame) -> Command: ...  # once per control tick
        done: bool                             # True once it has stopped for good
        def report(self) -> dict: ...          # optional: lands in report.json "firmware"

Optional members the simulator uses when present (see :class:`Controller`): ``stage``,
``status`` and ``reason``, ``phase``, ``waiting_for_start``, ``pose_estimate()``.

Plain Python (``collections.namedtuple``, ``math``): the same firmware runs under
MicroPython on a robot.
"""

import math
from collections import namedtuple

from linefollow_sim.controller.params import Param, Params

# One control tick's inputs, as the firmware of a real robot reads them:
#   t_s           time since power-on, s
#   ir_raw        raw ADC counts, one per sensor, sensor 0 leftmost; dark reads high
#   left_counts   cumulative encoder counts of the left wheel, forward positive
#   right_counts  the same for the right wheel
#   button        the start button, pressed (True) for one tick
# A namedtuple (MicroPython has it; no keyword defaults there): give all five fields.
Frame = namedtuple("Frame", ("t_s", "ir_raw", "left_counts", "right_counts", "button"))

# Motor PWM duties, each -1..1 (negative is reverse; 0 brakes). Any (left, right) pair of
# numbers serves; the simulator refuses NaN or values outside -1..1.
Command = namedtuple("Command", ("left_duty", "right_duty"))

STOP = Command(0.0, 0.0)


class RobotGeometry(Params):
    """What the firmware author knows about the robot: nominal figures from its datasheets.

    Never the simulated truth: a real wheel is never exactly its nominal diameter, nor the
    contact patches exactly the nominal wheel base apart. Defaults: Pololu 3pi+ 2040 with a
    QTR-8 array.
    """

    FIELDS = (
        Param(
            "wheel_diameter_m",
            0.032,
            "m",
            "wheel diameter (Pololu 32x7 mm wheel)",
            lo=0.005,
            hi=0.5,
        ),
        Param(
            "counts_per_wheel_rev",
            358.32,
            "counts",
            "encoder counts per wheel turn (12 CPR x 29.86:1)",
            lo=1.0,
            hi=1e6,
        ),
        Param("wheel_base_m", 0.085, "m", "wheel contact centre to centre", lo=0.01, hi=1.0),
        Param("sensor_count", 8, "", "line sensors in the array", lo=3, hi=64),
        Param(
            "sensor_pitch_m", 0.009525, "m", "sensor spacing (QTR-8: 0.375 in)", lo=0.001, hi=0.1
        ),
        Param("sensor_offset_m", 0.040, "m", "array ahead of the axle", lo=0.005, hi=0.5),
        Param("adc_max", 1023, "counts", "largest raw reading (10-bit ADC)", lo=1, hi=1 << 24),
        # A board whose sensors are not one straight row (the 3pi+ 2040's): each sensor's
        # position, sensor 0 leftmost; empty: the straight row above.
        Param(
            "sensor_x_m", (), "m", "each sensor ahead of the axle (empty: the row)", lo=-0.5, hi=0.5
        ),
        Param(
            "sensor_y_m",
            (),
            "m",
            "each sensor left of the centre line (empty: the row)",
            lo=-0.5,
            hi=0.5,
        ),  # fmt: skip
        # How the sensors are read: an ADC's voltage (counts rise with darkness, about
        # linearly in the tape's cover) or an RC discharge time (Pololu's QTR-RC and the
        # 3pi+ 2040's: the time is inverse to the light received, adc_max a timeout).
        Param(
            "sensor_kind",
            "analog",
            "",
            "analog (an ADC) or rc (a discharge time, us)",
            choices=("analog", "rc"),
        ),  # fmt: skip
    )
    wheel_diameter_m: float
    counts_per_wheel_rev: float
    wheel_base_m: float
    sensor_count: int
    sensor_pitch_m: float
    sensor_offset_m: float
    adc_max: int
    sensor_x_m: tuple
    sensor_y_m: tuple
    sensor_kind: str

    def validate(self) -> None:
        n = self.sensor_count
        for name in ("sensor_x_m", "sensor_y_m"):
            got = len(getattr(self, name))
            if got and got != n:
                raise ValueError(name + ": one per sensor (" + str(n) + "), got " + str(got))
        if len(self.sensor_x_m) != len(self.sensor_y_m):
            raise ValueError("sensor_x_m and sensor_y_m: give both or neither")

    @property
    def metres_per_count(self) -> float:
        return math.pi * self.wheel_diameter_m / self.counts_per_wheel_rev

    def lateral_offsets_m(self) -> tuple:
        """Sensor positions across the robot, left positive, in metres from the centre line."""
        if self.sensor_y_m:
            return self.sensor_y_m
        mid = (self.sensor_count - 1) / 2
        return tuple((mid - i) * self.sensor_pitch_m for i in range(self.sensor_count))

    def branch_offset_m(self) -> float:
        """How far ahead of the axle the array reads a side branch (m): a branch is half
        the array dark at once, which its rearmost sensor decides, beginning and ending
        there. On a row, ``sensor_offset_m``; on the 3pi+ 2040's board, the outer pair's
        26 mm, not the middle three's 40."""
        if self.sensor_x_m:
            return min(self.sensor_x_m)
        return self.sensor_offset_m

    def max_bearing_rad(self) -> float:
        """The largest angle off straight ahead at which a sensor sits, seen from the
        axle (rad): turning in place, that sensor crosses the line straight on after
        turning this far (QTR-8A's row: 40 degrees; the 3pi+ 2040's outer pair: 53)."""
        return max(
            math.atan2(abs(y), x)
            for x, y in zip(self.forward_offsets_m(), self.lateral_offsets_m())
        )

    def forward_offsets_m(self) -> tuple:
        """Each sensor's distance ahead of the axle (m): all ``sensor_offset_m`` on a row."""
        if self.sensor_x_m:
            return self.sensor_x_m
        return tuple(self.sensor_offset_m for _ in range(self.sensor_count))


class Controller:
    """The contract, written out (firmware need not inherit from it; any object of this
    shape serves). Members marked optional may be left out.

    - ``__init__(geometry)``: the robot's nominal :class:`RobotGeometry`; a firmware that
      takes parameters gets them as a second argument (a dict from ``--firmware-params``).
    - ``step(frame) -> Command``: called once per control tick with a :class:`Frame`.
    - ``done``: True once the firmware has stopped for good. The simulator then ends the
      run and grades where the robot stopped (in the end zone: ok; elsewhere: wrong_stop;
      never done: timeout).
    - ``waiting_for_start`` (optional): True while the firmware has stopped at the end of
      a stage and waits to be put back on the start; the simulator ends the stage, places
      the robot on the start at rest and presses the button (``frame.button``) once.
    - ``stage`` (optional): the name of the current stage (e.g. explore, return, fast).
    - ``status``, ``reason`` (optional): a failure the firmware noticed itself (e.g.
      "lost", "outside_class", "goal_not_found"): when it is done with a status other
      than running / explored / finished, the run ends with that status and reason.
    - ``phase`` (optional): what it is doing (for the log, the film, the telemetry).
    - ``pose_estimate()`` (optional): its own (x_m, y_m, heading_rad) in its start frame
      (the start at (0, 0), heading north = pi/2), for telemetry beside the truth.
    - ``report()`` (optional): a JSON-ready dict, written to report.json as "firmware".
    """

    done = False

    def __init__(self, geometry: RobotGeometry) -> None:
        self.geometry = geometry

    def step(self, frame: Frame) -> Command:
        raise NotImplementedError
