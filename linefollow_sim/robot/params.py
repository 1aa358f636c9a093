"""Physical parameters of the simulated robot, with defaults from real hardware.

Defaults describe a Pololu 3pi+ 2040 Standard Edition class robot carrying a QTR-8A
reflectance array:
- motors: Pololu 30:1 Micro Metal Gearmotor MP 6V (3pi+ user's guide, section 5.3:
  720 RPM no-load, 0.33 kg*cm stall torque extrapolated, at 6 V);
- wheels: 32 mm diameter, silicone tyres; wheel base about 85 mm;
- encoders: 12 counts per motor revolution x 29.86:1 gearbox = 358.32 counts per wheel turn;
- IR array: Pololu QTR-8A, 8 sensors at 9.525 mm (0.375 in) pitch, 10-bit ADC.

The robot's geometry comes in three tables. ``[nominal]``: the datasheet figures, the only
ones the firmware is told. ``[tolerance]``: how far a real robot is from them (UMBmark's
E_d and E_b: wheel diameters that differ, an effective wheel base that is not the nominal
one; the sensor array's placement); each run draws its robot's true figures from its
seed. ``[actual]``: the true figures of one particular robot, when you know them; any
given here replace the draw.

Every value can be set from a robot TOML file (tables named as the fields below); unknown
keys are errors, every number is checked. Units are SI (m, kg, s, rad) and named in the
field names; the ``params`` command prints every key with its unit, default and source.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

import numpy as np

from linefollow_sim.controller.contract import RobotGeometry
from linefollow_sim.toml_params import check_fields, load_params, param_field

GRAVITY_MPS2 = 9.81


_p = param_field


class _Checked:
    """Every field checked (finite, in range) when the object is built."""

    __slots__ = ()

    def __post_init__(self) -> None:
        check_fields(self)
        self.validate()

    def validate(self) -> None:
        """Rules between fields (override); raise ValueError."""


@dataclass(frozen=True, slots=True)
class NominalParams(_Checked):
    """The datasheet figures: what the firmware author knows, and all the firmware is told."""

    wheel_diameter_m: float = _p(
        0.032, "m", "wheel diameter", 0.005, 0.5, "Pololu 32x7 mm wheel (item 3690)"
    )
    wheel_base_m: float = _p(
        0.085, "m", "wheel contact centre to centre", 0.01, 1.0, "3pi+ 2040: about 85 mm"
    )
    sensor_pitch_m: float = _p(0.009525, "m", "line sensor spacing", 0.001, 0.1, "QTR-8A: 0.375 in")
    sensor_offset_m: float = _p(
        0.040, "m", "sensor array ahead of the axle", 0.005, 0.5, "3pi+ line sensors, ~4 cm"
    )


@dataclass(frozen=True, slots=True)
class ToleranceParams(_Checked):
    """Manufacturing spread: each run's robot draws its true figures from these (normal).

    Relative spreads are fractions of the nominal figure. Defaults are a careful build:
    moulded wheels with silicone tyres (a tyre's diameter varies by a few tenths of a
    millimetre), 7 mm wide tyres whose effective contact point is not their centre, a
    sensor board screwed on by hand.
    """

    wheel_diameter_sd: float = _p(
        0.0025, "", "each wheel's diameter, relative (UMBmark's E_d)", 0.0, 0.2,
        "32 mm moulded wheel, +-0.1 mm class",
    )  # fmt: skip
    wheel_diameter_common_sd: float = _p(
        0.003, "", "both wheels' diameter together, relative (tyre batch, load)", 0.0, 0.2
    )
    wheel_base_sd_m: float = _p(
        0.001, "m", "effective wheel base (UMBmark's E_b)", 0.0, 0.05, "7 mm wide tyre"
    )
    sensor_pitch_sd: float = _p(0.002, "", "sensor spacing, relative", 0.0, 0.2, "PCB")
    sensor_offset_sd_m: float = _p(
        0.0005, "m", "array's distance ahead of the axle", 0.0, 0.05, "mounting"
    )
    sensor_lateral_sd_m: float = _p(
        0.0003, "m", "array's centre off the robot's centre line", 0.0, 0.05, "mounting"
    )


@dataclass(frozen=True, slots=True)
class ActualParams(_Checked):
    """The true figures of one particular robot; any left out are drawn (see tolerance)."""

    left_wheel_diameter_m: float | None = _p(None, "m", "left wheel", 0.005, 0.5)
    right_wheel_diameter_m: float | None = _p(None, "m", "right wheel", 0.005, 0.5)
    wheel_base_m: float | None = _p(None, "m", "effective wheel base", 0.01, 1.0)
    sensor_pitch_m: float | None = _p(None, "m", "sensor spacing", 0.001, 0.1)
    sensor_offset_m: float | None = _p(None, "m", "array ahead of the axle", 0.005, 0.5)
    sensor_lateral_m: float | None = _p(
        None, "m", "array's centre left of the centre line", -0.05, 0.05
    )


@dataclass(frozen=True, slots=True)
class ChassisParams(_Checked):
    """Rigid body of the robot. The origin is the axle midpoint, taken as the centre of mass."""

    mass_kg: float = _p(0.12, "kg", "mass", 0.01, 20.0, "3pi+ 2040 with 4 AAA NiMH: 110-125 g")
    moment_kgm2: float = _p(
        1.4e-4, "kg m^2", "moment of inertia about the axle midpoint", 1e-7, 10.0,
        "97 mm disc: 0.5 m r^2",
    )  # fmt: skip
    wheel_load_fraction: float = _p(
        0.85, "", "share of the weight on the two wheels (rest on casters)", 0.05, 1.0
    )
    caster_offset_m: float = _p(
        0.035, "m", "front and rear ball casters, ahead of / behind the axle", 0.0, 0.5
    )
    caster_drag_n_per_mps: float = _p(
        0.03, "N/(m/s)", "viscous drag of each caster per m/s of its speed", 0.0, 10.0
    )

    def validate(self) -> None:
        # A light, flat body spins up faster than one 1 ms step can follow.
        if self.moment_kgm2 < self.mass_kg * 1e-5:
            raise ValueError(
                f"moment_kgm2 {self.moment_kgm2:g} is too small for mass {self.mass_kg:g} kg "
                "(below mass x (3 mm)^2): the 1 ms physics step cannot follow it"
            )


@dataclass(frozen=True, slots=True)
class WheelParams(_Checked):
    """Driven wheels and their grip on the floor (finite: they slip and skid). The wheels'
    diameters are in ``[nominal]`` (and ``[tolerance]``, ``[actual]``)."""

    grip_mu: float = _p(
        0.8, "", "tyre friction coefficient", 0.05, 3.0, "silicone tyre on melamine board"
    )
    # The slip-velocity tyre (tyre = "slip_velocity", robots/ideal.toml's): force per m/s of
    # slip velocity at the contact (longitudinal creep and lateral scrub), below the
    # friction limit grip_mu * load. 20 N/(m/s) at 0.5 N load is a slip
    # stiffness of about 20 per unit slip at 0.5 m/s, the usual order for small rubber tyres.
    longitudinal_stiffness_n_per_mps: float = _p(
        20.0, "N/(m/s)", "tyre force per m/s of longitudinal slip", 0.1, 1e4
    )
    lateral_stiffness_n_per_mps: float = _p(
        30.0, "N/(m/s)", "tyre force per m/s of sideways slip", 0.1, 1e4
    )
    # The slip-ratio tyre (the default): force per unit slip ratio (w r - u) / |u| and per
    # rad of slip angle, which at 0.5 m/s equal the slip-velocity stiffnesses above (the
    # slip-velocity tyre, robots/ideal.toml's, is the model before issue 23).
    tyre: str = _p(
        "slip_ratio", "", "tyre model: force linear in slip ratio and slip angle, or in slip "
        "velocity", choices=("slip_velocity", "slip_ratio"),
        source="a real tyre's force follows the slip ratio (brush model, small slip)",
    )  # fmt: skip
    slip_stiffness_n: float = _p(
        10.0, "N", "slip_ratio tyre: longitudinal force per unit slip ratio", 0.01, 1e4,
        "assumed: 20 x the wheel's load, the order of rubber tyres",
    )  # fmt: skip
    cornering_stiffness_n_per_rad: float = _p(
        15.0, "N/rad", "slip_ratio tyre: lateral force per rad of slip angle", 0.01, 1e4,
        "assumed: 1.5 x the longitudinal",
    )  # fmt: skip
    slip_floor_mps: float = _p(
        0.25, "m/s", "slip_ratio tyre: the slip's denominator never below this speed",
        0.05, 10.0, "the 1 ms step's stability: 2 k dt / m below 1",
    )  # fmt: skip
    rolling_resistance: float = _p(
        0.015, "", "rolling resistance coefficient: a moment c_rr x load x radius against the "
        "roll (0: none)", 0.0, 0.2, "silicone tyre on a smooth board: 0.01-0.02 (assumed)",
    )  # fmt: skip
    lateral_grip_mu: float = _p(
        0.0, "", "the friction ellipse's lateral coefficient (0: grip_mu, a circle)", 0.0, 3.0
    )
    inertia_kgm2: float = _p(
        6.0e-6, "kg m^2", "wheel + gearbox + rotor inertia at the wheel shaft", 1e-8, 1e-2,
        "rotor ~7e-9 kg m^2 x 29.86^2, plus the wheel",
    )  # fmt: skip


@dataclass(frozen=True, slots=True)
class MotorParams(_Checked):
    """Brushed DC gearmotors with H-bridge PWM: torque = stall * (duty - w / w_no_load).

    Duty 0 shorts the motor (brake), as the DRV8838 drivers on the 3pi+ do with EN low.
    ``speed_mismatch`` is the paper's "unequal RPM": the right motor's no-load speed over
    the left one's, minus 1 (0.03: the right motor is 3 % faster). Real N20-size
    gearmotors differ by several percent.
    """

    no_load_speed_rpm: float = _p(
        720.0, "rpm", "no-load speed at the wheel, full duty", 1.0, 1e5,
        "30:1 Micro Metal Gearmotor MP 6V",
    )  # fmt: skip
    stall_torque_nm: float = _p(
        0.0324, "N m", "stall torque at the wheel", 1e-4, 100.0, "0.33 kg cm (MP 6V, 30:1)"
    )
    speed_mismatch: float = _p(
        0.03, "", "right motor's no-load speed over the left's, minus 1", -0.49, 0.49,
        "N20 gearmotors differ by several %",
    )  # fmt: skip
    # Gearbox friction (brushes, gears): the torque a motor loses to it at the wheel. A DC
    # motor's no-load current is what its friction costs: tau_c = stall x I_no_load /
    # I_stall (Pololu's Micro Metal Gearmotors datasheet, LP 6V 100:1 row: 0.02 of
    # 0.36 A, 5.6 %): 0.056 x 0.0324 N m. See docs/physics.md.
    friction_torque_nm: float = _p(
        0.0018, "N m", "gearbox friction at the wheel (Coulomb, with stiction): a deadband of "
        "friction / stall in duty", 0.0, 10.0,
        "0.056 x stall: Pololu micro metal gearmotor no-load / stall current",
    )  # fmt: skip
    backlash_rad: float = _p(
        0.035, "rad", "gear backlash at the wheel: the dead angle between motor and wheel",
        0.0, 0.5, "30:1 micro metal gearmotor class: 1-3 degrees (assumed)",
    )  # fmt: skip
    # A DC motor's current is its torque over k_t: I = stall_current x (duty - w / w_nl)
    # on the same line as the torque (negative: the motor brakes, current flows back).
    stall_current_a: float = _p(
        0.67, "A", "stall current at full duty (the report's motor current)", 0.001, 100.0,
        "Pololu micro metal gearmotor table, MP 6V: 0.67 A stall (extrapolated)",
    )  # fmt: skip
    # The battery's voltage falls as it discharges (NiMH under a motor load): the motors'
    # voltage is duty x battery, so their torque and speed fall with it.
    battery_sag_per_min: float = _p(
        0.0, "1/min", "battery sag: fraction of the voltage lost per minute of run", 0.0, 0.5
    )
    battery_min_fraction: float = _p(
        0.6, "", "battery sag: the voltage never falls below this fraction", 0.1, 1.0
    )

    def battery_fraction(self, t_s: float) -> float:
        """The battery voltage at ``t_s`` over its value at the start (1: no sag)."""
        if not self.battery_sag_per_min:
            return 1.0
        return max(self.battery_min_fraction, 1.0 - self.battery_sag_per_min * t_s / 60.0)

    def current_a(self, duty: float, omega_radps: float, no_load_radps: float) -> float:
        """The motor's current (A) at ``duty`` (after the battery's sag) and motor speed
        ``omega_radps`` (at the wheel's scale): the torque line over k_t. At stall it is
        ``stall_current_a x duty``; at free speed what friction costs."""
        return self.stall_current_a * (duty - omega_radps / no_load_radps)

    def no_load_speeds_radps(self) -> tuple[float, float]:
        """(left, right) no-load wheel speeds in rad/s; right / left = 1 + speed_mismatch."""
        w = self.no_load_speed_rpm * 2 * math.pi / 60
        k = math.sqrt(1 + self.speed_mismatch)
        return w / k, w * k


@dataclass(frozen=True, slots=True)
class EncoderParams(_Checked):
    """Quadrature encoders on the motor shafts, counted on both edges of one channel."""

    counts_per_motor_rev: float = _p(
        12.0, "counts", "counts per motor revolution", 1.0, 1e5, "3pi+ magnetic encoders"
    )
    gear_ratio: float = _p(29.86, "", "gearbox ratio", 1.0, 1e4, "30:1 gearmotor: 29.86:1")
    pole_spread_counts: float = _p(
        0.05, "counts", "uneven magnet poles: each edge's displacement (std, fixed per robot)",
        0.0, 0.2, "assumed; 0: even poles",
    )  # fmt: skip

    edge_jitter_counts: float = _p(
        0.05, "counts", "edge timing jitter: each edge crossing displaced at random (std)",
        0.0, 0.2, "assumed; 0: none",
    )  # fmt: skip

    def draw_poles(self, rng: np.random.Generator) -> tuple[float, ...]:
        """One wheel's edge displacements (counts), within +-0.45 count; none (and nothing
        drawn) when the poles are even and the edges do not jitter.

        Uneven poles repeat every motor turn (one displacement per edge of a turn). Jitter
        is drawn per edge crossing, over a table of ``JITTER_TURNS`` motor turns that then
        repeats (341 turns of 12 edges: 4092 counts, 11 wheel turns, 3.6 m of travel)."""
        if not (self.pole_spread_counts or self.edge_jitter_counts):
            return ()
        edges = max(1, round(self.counts_per_motor_rev))
        poles = rng.standard_normal(edges) * self.pole_spread_counts
        if not self.edge_jitter_counts:
            return tuple(np.clip(poles, -0.45, 0.45).tolist())  # Python floats, exact
        turns = max(1, 4092 // edges)
        jitter = rng.standard_normal(edges * turns) * self.edge_jitter_counts
        return tuple(np.clip(np.tile(poles, turns) + jitter, -0.45, 0.45).tolist())

    @property
    def counts_per_wheel_rev(self) -> float:
        return self.counts_per_motor_rev * self.gear_ratio


@dataclass(frozen=True, slots=True)
class IRArrayParams(_Checked):
    """The reflectance sensors ahead of the axle: a straight row, or any board layout.

    Sensor 0 is the leftmost. ``kind = "analog"`` (QTR-8A into an ADC): the raw reading of
    sensor i over reflectance r is ``offset_i + gain_i * span_counts * (1 - r) + noise``,
    clipped to the ADC range: dark reads high. ``kind = "rc"`` (QTR-RC, the 3pi+ 2040's
    line sensors): the reading is the time in microseconds the sensor's capacitor takes to
    discharge through its phototransistor, whose current is proportional to the IR it
    receives: ``t = rc_white_us * g_i * (1 + k) / (r + k + ambient) + offset_i + noise``
    (k = ``rc_dark_fraction``; g_i, offset_i the part-to-part spreads), and a sensor still
    charged at the timeout reads the timeout (1024 on the 3pi+ 2040). gain_i and offset_i
    are drawn once per run (part-to-part variation), so the firmware must calibrate. The
    row's spacing and placement are in ``[nominal]`` (and ``[tolerance]``, ``[actual]``);
    ``sensor_x_m``, ``sensor_y_m`` give a board's own layout instead.
    """

    count: int = _p(8, "", "sensors in the array", 3, 64, "QTR-8A")
    footprint_sigma_m: float = _p(
        0.002, "m", "Gaussian optical footprint (std)", 0.0, 0.02, "QTR at 3 mm height"
    )
    adc_bits: int = _p(10, "bits", "ADC resolution", 4, 16, "RP2040 / QTR-8A: 10-bit")
    span_counts: float = _p(850.0, "counts", "reading difference from white to black", 1.0, 65535.0)
    offset_counts: float = _p(60.0, "counts", "reading over white", 0.0, 65535.0)
    noise_counts: float = _p(8.0, "counts", "ADC noise per reading (std)", 0.0, 1000.0)
    gain_spread: float = _p(0.10, "", "part-to-part gain spread (relative std)", 0.0, 0.5)
    offset_spread_counts: float = _p(
        15.0, "counts", "part-to-part offset spread (std)", 0.0, 1000.0
    )
    # Ambient light (sunlight, room lights) adds to the IR the sensors receive: readings
    # fall (whiter) by up to ambient_counts, varying over ambient_period_s (0: none).
    ambient_counts: float = _p(
        0.0, "counts", "ambient light: readings lowered by up to this, varying in time", 0.0, 1000.0
    )
    ambient_period_s: float = _p(20.0, "s", "ambient light: period of its variation", 0.1, 3600.0)
    # The board's layout, when it is not one straight row: each sensor's position ahead of
    # the axle and left of the centre line (sensor 0 leftmost). Empty: the row of
    # [nominal] sensor_pitch_m at sensor_offset_m. The robot's [tolerance] moves and
    # stretches the board as it does the row.
    sensor_x_m: tuple[float, ...] = _p(
        (), "m", "each sensor ahead of the axle (empty: a straight row)", 0.005, 0.5
    )
    sensor_y_m: tuple[float, ...] = _p(
        (), "m", "each sensor left of the centre line (empty: a straight row)", -0.5, 0.5
    )
    kind: str = _p(
        "analog", "", "analog (an ADC reads a voltage) or rc (a discharge time)",
        choices=("analog", "rc"),
    )  # fmt: skip
    rc_white_us: float = _p(
        170.0, "us", "rc: discharge time over the white floor", 1.0, 1e5,
        "3pi+ 2040 over white board: about 170 (LineSensors.read())",
    )  # fmt: skip
    rc_dark_fraction: float = _p(
        0.12, "", "rc: phototransistor current with no reflection, over white's", 0.001, 10.0,
        "assumed: puts black tape past the timeout, as on the 3pi+",
    )  # fmt: skip
    rc_timeout_counts: int = _p(
        1024, "us", "rc: the reading of a sensor not discharged in time", 2, 65535,
        "Pololu pololu_3pi_2040_robot ir_sensors.py: TIMEOUT = 1024",
    )  # fmt: skip
    rc_charge_us: float = _p(
        32.0, "us", "rc: capacitor charge time before each read", 0.0, 1e4,
        "Pololu PIO reader: 255 loops at 8 MHz, ~32 us",
    )  # fmt: skip
    rc_ambient: float = _p(
        0.0, "", "rc: ambient IR at its peak, over the white floor's reflected IR", 0.0, 10.0
    )

    def validate(self) -> None:
        for name in ("sensor_x_m", "sensor_y_m"):
            got = len(getattr(self, name))
            if got and got != self.count:
                raise ValueError(f"{name}: one position per sensor ({self.count}), got {got}")
        if len(self.sensor_x_m) != len(self.sensor_y_m):
            raise ValueError("sensor_x_m and sensor_y_m: give both or neither")
        ys = self.sensor_y_m
        if any(a <= b for a, b in zip(ys, ys[1:])):
            raise ValueError("sensor_y_m: sensor 0 is the leftmost; each next one to its right")

    @property
    def adc_max(self) -> int:
        """The largest raw reading: the ADC's top, or the RC timeout."""
        if self.kind == "rc":
            return self.rc_timeout_counts
        return (1 << self.adc_bits) - 1

    @property
    def read_duration_s(self) -> float:
        """How long one read of the array takes at most (s): an RC read charges, then
        waits up to the timeout (1 us a count); an ADC conversion is taken as instant."""
        if self.kind == "rc":
            return (self.rc_charge_us + self.rc_timeout_counts) * 1e-6
        return 0.0


@dataclass(frozen=True, slots=True)
class RobotParams:
    """Everything physical about the robot. Load from TOML with :func:`load_robot_params`."""

    nominal: NominalParams = field(default_factory=NominalParams)
    tolerance: ToleranceParams = field(default_factory=ToleranceParams)
    actual: ActualParams = field(default_factory=ActualParams)
    chassis: ChassisParams = field(default_factory=ChassisParams)
    wheel: WheelParams = field(default_factory=WheelParams)
    motor: MotorParams = field(default_factory=MotorParams)
    encoder: EncoderParams = field(default_factory=EncoderParams)
    ir: IRArrayParams = field(default_factory=IRArrayParams)

    # Keys that lived elsewhere before the nominal / actual split: a clear hint, not just
    # "unknown key".
    MOVED: ClassVar[dict[str, str]] = {
        "wheel.diameter_m": "nominal.wheel_diameter_m (or actual.left/right_wheel_diameter_m)",
        "chassis.wheel_base_m": "nominal.wheel_base_m (or actual.wheel_base_m)",
        "ir.pitch_m": "nominal.sensor_pitch_m (or actual.sensor_pitch_m)",
        "ir.forward_offset_m": "nominal.sensor_offset_m (or actual.sensor_offset_m)",
    }

    def __post_init__(self) -> None:
        # Tables are checked one by one; what the firmware is told combines them (counts
        # per wheel turn = counts per motor turn x gear ratio), so its bounds are checked here.
        try:
            self.nominal_geometry()
        except ValueError as exc:
            e = self.encoder
            hint = (
                f" ([encoder] counts_per_motor_rev {e.counts_per_motor_rev:g} x gear_ratio "
                f"{e.gear_ratio:g})"
                if "counts_per_wheel_rev" in str(exc)
                else ""
            )
            raise ValueError(f"what the firmware is told: {exc}{hint}") from None

    def nominal_geometry(self) -> RobotGeometry:
        """What the firmware is told about this robot: datasheet figures only."""
        n = self.nominal
        return RobotGeometry(
            wheel_diameter_m=n.wheel_diameter_m,
            counts_per_wheel_rev=self.encoder.counts_per_wheel_rev,
            wheel_base_m=n.wheel_base_m,
            sensor_count=self.ir.count,
            sensor_pitch_m=n.sensor_pitch_m,
            sensor_offset_m=n.sensor_offset_m,
            adc_max=self.ir.adc_max,
            sensor_x_m=self.ir.sensor_x_m,
            sensor_y_m=self.ir.sensor_y_m,
            sensor_kind=self.ir.kind,
        )


@dataclass(frozen=True, slots=True)
class RobotTruth:
    """One simulated robot's true figures (m): the nominal ones plus its manufacturing
    errors. Never shown to the firmware; the report records them."""

    left_wheel_diameter_m: float
    right_wheel_diameter_m: float
    wheel_base_m: float
    sensor_pitch_m: float
    sensor_offset_m: float
    sensor_lateral_m: float  # the array's centre left of the robot's centre line

    @classmethod
    def draw(cls, robot: RobotParams, rng: np.random.Generator) -> RobotTruth:
        """Draw the true figures (always seven normals, in this order, so that fixing one
        figure in ``[actual]`` does not shift the rest of the run's random stream)."""
        n, tol, act = robot.nominal, robot.tolerance, robot.actual
        z = rng.standard_normal(7)
        common = tol.wheel_diameter_common_sd * float(z[0])
        drawn = (
            n.wheel_diameter_m * (1 + common + tol.wheel_diameter_sd * float(z[1])),
            n.wheel_diameter_m * (1 + common + tol.wheel_diameter_sd * float(z[2])),
            n.wheel_base_m + tol.wheel_base_sd_m * float(z[3]),
            n.sensor_pitch_m * (1 + tol.sensor_pitch_sd * float(z[4])),
            n.sensor_offset_m + tol.sensor_offset_sd_m * float(z[5]),
            tol.sensor_lateral_sd_m * float(z[6]),
        )
        given = (
            act.left_wheel_diameter_m,
            act.right_wheel_diameter_m,
            act.wheel_base_m,
            act.sensor_pitch_m,
            act.sensor_offset_m,
            act.sensor_lateral_m,
        )
        values = [g if g is not None else d for g, d in zip(given, drawn)]
        return cls(*values)

    def lateral_offsets_m(
        self, count: int, board_y_m: tuple[float, ...] = (), nominal_pitch_m: float = 1.0
    ) -> tuple[float, ...]:
        """True sensor positions across the robot, left positive, from the centre line.

        ``board_y_m``: a board's nominal layout (empty: the row), stretched by the true
        over the nominal pitch (``nominal_pitch_m``) as the row is."""
        if board_y_m:
            scale = self.sensor_pitch_m / nominal_pitch_m
            return tuple(self.sensor_lateral_m + y * scale for y in board_y_m)
        mid = (count - 1) / 2
        return tuple(self.sensor_lateral_m + (mid - i) * self.sensor_pitch_m for i in range(count))

    def forward_offsets_m(
        self, count: int, board_x_m: tuple[float, ...] = (), nominal_offset_m: float = 0.0
    ) -> tuple[float, ...]:
        """True sensor positions ahead of the axle: the row's true offset, or a board's
        layout moved by how far the true mounting is off the nominal one."""
        if board_x_m:
            return tuple(x + (self.sensor_offset_m - nominal_offset_m) for x in board_x_m)
        return tuple(self.sensor_offset_m for _ in range(count))

    def as_dict(self) -> dict[str, float]:
        return {name: getattr(self, name) for name in self.__slots__}


def load_robot_params(path: str | Path) -> RobotParams:
    """Read a robot TOML file: tables [nominal], [tolerance], [actual], [chassis], [wheel],
    [motor], [encoder], [ir]."""
    return load_params(RobotParams, Path(path))


def write_robot_toml(path: str | Path, robot: RobotParams, note: str = "") -> None:
    """Write ``robot`` as a robot file that :func:`load_robot_params` reads back (every
    table, every figure; an unset ``[actual]`` figure is left out)."""
    from linefollow_sim.toml_params import params_as_dict

    lines = [f"# {line}" for line in note.splitlines()]
    for table, values in params_as_dict(robot).items():
        lines.append(f"\n[{table}]")
        for key, value in values.items():
            if value is None:
                continue
            lines.append(
                f"{key} = {str(value).lower() if isinstance(value, bool) else repr(value)}"
            )
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines) + "\n")
