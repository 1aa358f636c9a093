"""Physical parameters of the simulated robot, with defaults from real hardware.

Defaults describe a Pololu 3pi+ 2040 Standard Edition class robot carrying a QTR-8A
reflectance array:
- motors: Pololu 30:1 Micro Metal Gearmotor MP 6V (3pi+ user's guide, section 5.3:
  720 RPM no-load, 0.33 kg*cm stall torque extrapolated, at 6 V);
- wheels: 32 mm diameter, silicone tyres; wheel base about 85 mm;
- encoders: 12 counts per motor revolution x 29.86:1 gearbox = 358.32 counts per wheel turn;
- IR array: Pololu QTR-8A, 8 sensors at 9.525 mm (0.375 in) pitch, 10-bit ADC.
Every value can be set from a robot TOML file (tables named as the fields below); unknown
keys are errors. Units are SI and named in the field names.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from linefollow_sim.controller.contract import RobotGeometry
from linefollow_sim.toml_params import load_params

GRAVITY_MPS2 = 9.81


def _positive(obj: object, *names: str) -> None:
    for n in names:
        if not getattr(obj, n) > 0:
            raise ValueError(f"{n} must be > 0, got {getattr(obj, n)!r}")


@dataclass(frozen=True, slots=True)
class ChassisParams:
    """Rigid body of the robot. The origin is the axle midpoint, taken as the centre of mass."""

    mass_kg: float = 0.12  # 3pi+ 2040 with four AAA NiMH cells, about 110-125 g
    moment_kgm2: float = 1.4e-4  # 97 mm disc: 0.5 * m * r^2
    wheel_base_m: float = 0.085  # wheel contact centre to centre
    wheel_load_fraction: float = 0.85  # share of the weight on the two wheels (rest on casters)
    caster_offset_m: float = 0.035  # front and rear ball casters, ahead of / behind the axle
    caster_drag_n_per_mps: float = 0.03  # viscous drag of each caster, per m/s of its speed

    def __post_init__(self) -> None:
        _positive(self, "mass_kg", "moment_kgm2", "wheel_base_m", "wheel_load_fraction")
        if not 0 < self.wheel_load_fraction <= 1:
            raise ValueError("wheel_load_fraction must be in (0, 1]")


@dataclass(frozen=True, slots=True)
class WheelParams:
    """Driven wheels and their grip on the floor (finite: they slip and skid)."""

    diameter_m: float = 0.032  # Pololu 32x7 mm wheels on the 3pi+
    grip_mu: float = 0.8  # friction coefficient, silicone tyre on melamine board
    # Tyre force per m/s of slip velocity at the contact (longitudinal creep and lateral
    # scrub), below the friction limit grip_mu * load. 20 N/(m/s) at 0.5 N load is a slip
    # stiffness of about 20 per unit slip at 0.5 m/s, the usual order for small rubber tyres.
    longitudinal_stiffness_n_per_mps: float = 20.0
    lateral_stiffness_n_per_mps: float = 30.0
    # Wheel plus gearbox and rotor inertia reflected to the wheel shaft (rotor ~7e-9 kg*m^2
    # times 29.86^2, plus the wheel).
    inertia_kgm2: float = 6.0e-6

    def __post_init__(self) -> None:
        _positive(
            self,
            "diameter_m",
            "grip_mu",
            "longitudinal_stiffness_n_per_mps",
            "lateral_stiffness_n_per_mps",
            "inertia_kgm2",
        )


@dataclass(frozen=True, slots=True)
class MotorParams:
    """Brushed DC gearmotors with H-bridge PWM: torque = stall * (duty - w / w_no_load).

    Duty 0 shorts the motor (brake), as the DRV8838 drivers on the 3pi+ do with EN low.
    ``speed_mismatch`` is the paper's "unequal RPM": the right motor's no-load speed over
    the left one's, minus 1 (0.03: the right motor is 3 % faster). Real N20-size
    gearmotors differ by several percent.
    """

    no_load_speed_rpm: float = 720.0  # at the wheel, full duty
    stall_torque_nm: float = 0.0324  # 0.33 kg*cm
    speed_mismatch: float = 0.03

    def __post_init__(self) -> None:
        _positive(self, "no_load_speed_rpm", "stall_torque_nm")
        if not -0.5 < self.speed_mismatch < 0.5:
            raise ValueError("speed_mismatch must be within (-0.5, 0.5)")

    def no_load_speeds_radps(self) -> tuple[float, float]:
        """(left, right) no-load wheel speeds in rad/s; right / left = 1 + speed_mismatch."""
        w = self.no_load_speed_rpm * 2 * math.pi / 60
        k = math.sqrt(1 + self.speed_mismatch)
        return w / k, w * k


@dataclass(frozen=True, slots=True)
class EncoderParams:
    """Quadrature encoders on the motor shafts, counted on both edges of one channel."""

    counts_per_motor_rev: float = 12.0
    gear_ratio: float = 29.86

    def __post_init__(self) -> None:
        _positive(self, "counts_per_motor_rev", "gear_ratio")

    @property
    def counts_per_wheel_rev(self) -> float:
        return self.counts_per_motor_rev * self.gear_ratio


@dataclass(frozen=True, slots=True)
class IRArrayParams:
    """A row of reflectance sensors across the robot, ahead of the axle.

    Sensor 0 is the leftmost. Raw reading of sensor i over reflectance r:
    ``offset_i + gain_i * span_counts * (1 - r) + noise``, clipped to the ADC range: dark
    reads high, as the QTR sensors do. gain_i and offset_i are drawn once per run from the
    spreads (part-to-part variation), so the controller must calibrate.
    """

    count: int = 8
    pitch_m: float = 0.009525
    forward_offset_m: float = 0.040  # array ahead of the axle
    footprint_sigma_m: float = 0.002  # Gaussian optical footprint at 3 mm height
    adc_bits: int = 10
    span_counts: float = 850.0
    offset_counts: float = 60.0
    noise_counts: float = 8.0  # standard deviation per reading
    gain_spread: float = 0.10  # standard deviation, relative
    offset_spread_counts: float = 15.0  # standard deviation

    def __post_init__(self) -> None:
        _positive(self, "count", "pitch_m", "adc_bits", "span_counts")
        if self.count < 3:
            raise ValueError("count must be at least 3")

    @property
    def adc_max(self) -> int:
        return (1 << self.adc_bits) - 1

    def lateral_offsets_m(self) -> tuple[float, ...]:
        """Sensor positions across the robot, left positive, in metres from the centre line."""
        mid = (self.count - 1) / 2
        return tuple((mid - i) * self.pitch_m for i in range(self.count))


@dataclass(frozen=True, slots=True)
class RobotParams:
    """Everything physical about the robot. Load from TOML with :func:`load_robot_params`."""

    chassis: ChassisParams = field(default_factory=ChassisParams)
    wheel: WheelParams = field(default_factory=WheelParams)
    motor: MotorParams = field(default_factory=MotorParams)
    encoder: EncoderParams = field(default_factory=EncoderParams)
    ir: IRArrayParams = field(default_factory=IRArrayParams)

    def nominal_geometry(self) -> RobotGeometry:
        """What the firmware is told about this robot."""
        return RobotGeometry(
            wheel_diameter_m=self.wheel.diameter_m,
            counts_per_wheel_rev=self.encoder.counts_per_wheel_rev,
            wheel_base_m=self.chassis.wheel_base_m,
            sensor_count=self.ir.count,
            sensor_pitch_m=self.ir.pitch_m,
            sensor_offset_m=self.ir.forward_offset_m,
            adc_max=self.ir.adc_max,
        )


def load_robot_params(path: str | Path) -> RobotParams:
    """Read a robot TOML file: tables [chassis], [wheel], [motor], [encoder], [ir]."""
    return load_params(RobotParams, Path(path))
