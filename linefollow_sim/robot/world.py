"""The physics world: a pymunk rigid body driven by two wheel motors, and its sensors.

Step order (fixed ``dt_s``): read chassis velocity -> wheel contact velocities in the body
frame -> motor and tyre update per wheel -> caster drag -> world-frame force and torque on
the chassis -> ``space.step``. Sensors are read on demand (at the control rate) from the
current state. Nothing here knows about the controller.
"""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np
import pymunk

from linefollow_sim.controller.contract import Frame  # the run boundary's record
from linefollow_sim.errors import InputError
from linefollow_sim.robot.body_access import ChipmunkBodyAccess, body_access
from linefollow_sim.robot.encoders import Encoder
from linefollow_sim.robot.ir_array import IRArray
from linefollow_sim.robot.motors import WheelMotor
from linefollow_sim.robot.params import GRAVITY_MPS2, RobotParams, RobotTruth
from linefollow_sim.track.raster import Floor

try:  # the optional compiled tick core (setup.py builds it where a C compiler exists)
    from linefollow_sim.robot._tickcore import TickCore
except ImportError:  # pragma: no cover - depends on the installation
    TickCore = None  # type: ignore[misc,assignment]

CORE_ENV = "LINEFOLLOW_SIM_TICK_CORE"  # auto (default) | python | compiled
PYTHON_CORE, COMPILED_CORE = "python", "compiled"


def tick_core_available() -> bool:
    """Whether the compiled tick core was built for this installation."""
    return TickCore is not None


def chosen_tick_core(choice: str | None = None) -> str:
    """The tick core a world will use: ``choice`` or ``$LINEFOLLOW_SIM_TICK_CORE``.

    ``auto`` picks the compiled core when it is built; ``compiled`` without it is an error.
    """
    choice = (choice or os.environ.get(CORE_ENV, "") or "auto").strip().lower()
    if choice == "auto":
        return COMPILED_CORE if TickCore is not None else PYTHON_CORE
    if choice == PYTHON_CORE:
        return PYTHON_CORE
    if choice == COMPILED_CORE:
        if TickCore is None:
            raise InputError(
                f"{CORE_ENV}=compiled, but the compiled tick core is not built "
                "(reinstall with a C compiler: pip install -e .)"
            )
        return COMPILED_CORE
    raise InputError(f"{CORE_ENV} must be auto, python or compiled, not {choice!r}")


def wheel_motors(
    params: RobotParams, truth: RobotTruth, dt_s: float
) -> tuple[WheelMotor, WheelMotor]:
    """The (left, right) wheel and motor models of this robot: its motors' no-load speeds,
    its true wheel diameters, each wheel's share of the chassis' weight as the tyre's load,
    stepped every ``dt_s`` (s)."""
    ch, wh = params.chassis, params.wheel
    load = ch.mass_kg * GRAVITY_MPS2 * ch.wheel_load_fraction / 2
    w_left, w_right = params.motor.no_load_speeds_radps()
    common: dict[str, Any] = dict(
        stall_torque_nm=params.motor.stall_torque_nm,
        inertia_kgm2=wh.inertia_kgm2,
        longitudinal_stiffness_n_per_mps=wh.longitudinal_stiffness_n_per_mps,
        lateral_stiffness_n_per_mps=wh.lateral_stiffness_n_per_mps,
        max_friction_n=wh.grip_mu * load,
        dt_s=dt_s,
        backlash_rad=params.motor.backlash_rad,
        slip_ratio=(
            (wh.slip_stiffness_n, wh.cornering_stiffness_n_per_rad, wh.slip_floor_mps)
            if wh.tyre == "slip_ratio"
            else None
        ),
        lateral_max_n=wh.lateral_grip_mu * load if wh.lateral_grip_mu else None,
    )
    # Rolling resistance is a moment c_rr N r against the wheel's roll: it adds to the
    # gearbox's friction, both resisting the spin (0 + 0 when both are off).
    fric, crr = params.motor.friction_torque_nm, wh.rolling_resistance
    r_left, r_right = truth.left_wheel_diameter_m / 2, truth.right_wheel_diameter_m / 2
    left = WheelMotor(
        no_load_speed_radps=w_left,
        wheel_radius_m=r_left,
        friction_torque_nm=fric + crr * load * r_left,
        **common,
    )
    right = WheelMotor(
        no_load_speed_radps=w_right,
        wheel_radius_m=r_right,
        friction_torque_nm=fric + crr * load * r_right,
        **common,
    )
    return left, right


class World:
    """One robot on one floor. Pose is the axle midpoint (x_m, y_m) and heading (rad)."""

    def __init__(
        self,
        params: RobotParams,
        floor: Floor,
        start_pose: tuple[float, float, float],
        rng: np.random.Generator,
        dt_s: float = 0.001,
        fast_body_access: bool = True,
        core: str | None = None,
        control_period_s: float = 0.002,
    ) -> None:
        self.params = params
        self.dt_s = dt_s
        # This robot's true figures first: the rest of the run's random stream follows.
        self.robot_truth = truth = RobotTruth.draw(params, rng)
        ch = params.chassis
        self.space = pymunk.Space()
        self.body = pymunk.Body(ch.mass_kg, ch.moment_kgm2)
        self.body.position = start_pose[0], start_pose[1]
        self.body.angle = start_pose[2]
        self.space.add(self.body)
        self._body = body_access(self.space, self.body, fast_body_access)
        self._kernels = self._body.kernels()

        w_left, w_right = params.motor.no_load_speeds_radps()
        self._no_load = w_left, w_right
        self.left, self.right = wheel_motors(params, truth, dt_s)
        self.ir = IRArray(params.ir, truth, floor, rng, control_period_s, params.nominal)
        enc = params.encoder
        # After the IR array's draws: a robot with even poles keeps its random stream.
        self._encoders = (
            Encoder(enc.counts_per_wheel_rev, enc.draw_poles(rng)),
            Encoder(enc.counts_per_wheel_rev, enc.draw_poles(rng)),
        )
        self._encoder = self._encoders[0]
        self._half_base = truth.wheel_base_m / 2
        self._caster_2k = 2 * ch.caster_drag_n_per_mps
        self._caster_yaw = 2 * ch.caster_drag_n_per_mps * ch.caster_offset_m**2
        self.left_duty = 0.0
        self.right_duty = 0.0
        self.steps = 0  # physics steps so far (the battery sags with time)
        self._sag = params.motor.battery_sag_per_min > 0
        self.core = chosen_tick_core(core)
        if self.core == COMPILED_CORE and not isinstance(self._body, ChipmunkBodyAccess):
            self.core = PYTHON_CORE  # the C core needs Chipmunk's own functions
        self._core = self._compiled_core() if self.core == COMPILED_CORE else None
        if self._core is not None:
            # The core's own bound methods, never the world's: a bound method of the world
            # kept on it is a reference cycle, and the world (its floor's blur: 25 MB on an
            # 8x8 maze) would then outlive its run until a full collection.
            self.sense = self._core.sense  # type: ignore[method-assign]
            self._core.set_frame_type(Frame)
            self.sense_frame = self._core.frame  # type: ignore[method-assign]
            if not self._sag:  # the loop's calls go straight to C
                self.drive = self._core.advance  # type: ignore[method-assign,assignment]
                self.drive_sense = self._core.tick  # type: ignore[method-assign,assignment]

    def _compiled_core(self) -> TickCore:
        """The C tick core over the same body, wheels, encoder and IR array."""
        from pymunk._chipmunk import ffi, lib  # internal, as in body_access

        def fn(name: str) -> int:
            return int(ffi.cast("uintptr_t", ffi.addressof(lib, name)))

        fns = tuple(
            fn(name)
            for name in (
                "cpBodyGetPosition",
                "cpBodyGetVelocity",
                "cpBodyGetAngle",
                "cpBodyGetAngularVelocity",
                "cpBodySetForce",
                "cpBodySetTorque",
                "cpSpaceStep",
            )
        )
        body = int(ffi.cast("uintptr_t", self.body._body))
        space = int(ffi.cast("uintptr_t", self.space._space))
        ir = self.ir
        return TickCore(
            fns,
            body,
            space,
            self.left.constants(),
            self.right.constants(),
            (self._half_base, self._caster_2k, self._caster_yaw, self.dt_s),
            self._encoder.counts_per_rad,
            self._encoders[0].poles,
            self._encoders[1].poles,
            *ir.core_args(),
            (self.space, self.body, ir),
        )

    def set_duties(self, left: float, right: float) -> None:
        """PWM duty of each motor, clipped to -1..1 (sign is direction)."""
        self.left_duty = -1.0 if left < -1.0 else (1.0 if left > 1.0 else left)
        self.right_duty = -1.0 if right < -1.0 else (1.0 if right > 1.0 else right)

    def drive(self, n_steps: int, left: float, right: float) -> None:
        """Set the duties (each already within -1..1: the loop checked them) and advance
        ``n_steps``: the loop's one call per tick. With the compiled core and no battery
        sag this is the core's own ``advance`` (the duties are then not kept here)."""
        self.left_duty, self.right_duty = left, right
        self.advance(n_steps)

    def sense_frame(self, t_s: float, button: bool) -> tuple[float, float, float, Frame]:
        """(x_m, y_m, heading_rad) of the true pose and the firmware's
        ``Frame(t_s, ir, left_counts, right_counts, button)`` read now (see :meth:`sense`)."""
        x, y, heading, left, right, ir = self.sense()
        return x, y, heading, Frame(t_s, ir, left, right, button)

    def drive_sense(
        self, n_steps: int, left: float, right: float, t_s: float, button: bool
    ) -> tuple[float, float, float, Frame]:
        """:meth:`drive`, then :meth:`sense_frame`: the loop's one call per tick (the
        compiled core's ``tick`` where there is no battery sag)."""
        self.drive(n_steps, left, right)
        return self.sense_frame(t_s, button)

    def _duties(self) -> tuple[float, float]:
        """The duties the motors see: the commanded ones times the battery's sag (its
        voltage taken once per :meth:`advance` call: once per control tick in a run)."""
        if not self._sag:
            return self.left_duty, self.right_duty
        v = self.params.motor.battery_fraction(self.steps * self.dt_s)
        return self.left_duty * v, self.right_duty * v

    def _advance_compiled(self, n_steps: int) -> None:
        dl, dr = self._duties()
        self._core.advance(n_steps, dl, dr)  # type: ignore[union-attr]
        self.steps += n_steps

    def sense(self) -> tuple[float, float, float, int, int, tuple[int, ...]]:
        """What the robot's own parts read now: (x_m, y_m, heading_rad) of the true pose
        (for the log), the (left, right) encoder counts and the IR array's raw counts."""
        x, y, heading = self.pose()
        left, right = self.encoder_counts()
        return x, y, heading, left, right, self.ir.read(x, y, heading)

    def step(self) -> None:
        """Advance the world by one fixed time step."""
        self.advance(1)

    def advance(self, n_steps: int) -> None:
        """Advance by ``n_steps`` fixed steps with the current duties.

        Lookups are hoisted out of the loop: this is the simulator's innermost loop.
        """
        if self._core is not None:
            self._advance_compiled(n_steps)
            return
        b, sp, get_vel, get_angle, get_omega, set_force, set_torque, space_step = self._kernels
        left, right = self.left.step, self.right.step
        (dl, dr), dt = self._duties(), self.dt_s
        self.steps += n_steps
        hb, k2, k_yaw = self._half_base, self._caster_2k, self._caster_yaw
        cos, sin = math.cos, math.sin
        for _ in range(n_steps):
            vel = get_vel(b)
            vx, vy = vel.x, vel.y
            angle = get_angle(b)
            w = get_omega(b)
            c, s = cos(angle), sin(angle)
            u = vx * c + vy * s  # forward speed of the axle midpoint
            v = vy * c - vx * s  # sideways (left) speed
            fl, ll = left(dl, u - w * hb, v)
            fr, lr = right(dr, u + w * hb, v)
            # Two casters at +-offset on the centre line: drag on the forward and sideways
            # speed of each; their sideways drags also resist yaw.
            fx_b = fl + fr - k2 * u
            fy_b = ll + lr - k2 * v
            set_force(b, (fx_b * c - fy_b * s, fx_b * s + fy_b * c))
            set_torque(b, hb * (fr - fl) - k_yaw * w)
            space_step(sp, dt)

    def place(self, pose: tuple[float, float, float]) -> None:
        """Pick the robot up and put it down at rest at ``pose`` (x_m, y_m, heading_rad).

        The wheels stop; their encoder counts stay where they were, as on a real robot.
        """
        self.body.position = pose[0], pose[1]
        self.body.angle = pose[2]
        self.body.velocity = 0.0, 0.0
        self.body.angular_velocity = 0.0
        if self._core is not None:
            _, left_angle, _, right_angle = self._core.wheels()
            self._core.set_wheels(0.0, left_angle, 0.0, right_angle)
        self.left.omega_radps = 0.0
        self.right.omega_radps = 0.0

    def wheel_speeds_radps(self) -> tuple[float, float]:
        """(left, right) true wheel spin rates."""
        if self._core is not None:
            left, _, right, _ = self._core.wheels()
            return left, right
        return self.left.omega_radps, self.right.omega_radps

    def current_terms(self) -> tuple[float, float, float, Any] | None:
        """What :meth:`motor_currents_a` computes from, for a caller that computes it
        inline: (stall current A, left and right no-load speeds rad/s, the compiled core's
        ``wheels``), where there is no battery sag and the core is compiled; else None."""
        if self._sag or self._core is None:
            return None
        nl_left, nl_right = self._no_load
        return self.params.motor.stall_current_a, nl_left, nl_right, self._core.wheels

    def motor_currents_a(self, left_duty: float, right_duty: float) -> tuple[float, float]:
        """(left, right) motor currents (A) as ``left_duty``, ``right_duty`` take effect
        now (the battery's sag applied), from the motors' speeds: the torque line over
        k_t, so a held wheel draws its stall current x duty. Called at the log's rows,
        not every step: the tick stays as it is."""
        m = self.params.motor
        v = m.battery_fraction(self.steps * self.dt_s) if self._sag else 1.0
        w_left, w_right = self.wheel_speeds_radps()
        nl_left, nl_right = self._no_load
        return m.current_a(left_duty * v, w_left, nl_left), m.current_a(
            right_duty * v, w_right, nl_right
        )

    def pose(self) -> tuple[float, float, float]:
        """True (x_m, y_m, heading_rad) of the axle midpoint."""
        x, y, a, _, _, _ = self._body.state()
        return x, y, a

    def state(self) -> tuple[float, float, float, float, float, float]:
        """True (x_m, y_m, heading_rad, vx_mps, vy_mps, omega_radps)."""
        return self._body.state()

    def encoder_counts(self) -> tuple[int, int]:
        """(left, right) cumulative counts."""
        if self._core is not None:
            _, left, _, right = self._core.wheels()
            return self._encoders[0].counts(left), self._encoders[1].counts(right)
        left_enc, right_enc = self._encoders
        return left_enc.counts(self.left.angle_rad), right_enc.counts(self.right.angle_rad)

    def truth(self) -> dict[str, float]:
        """The simulated robot's true figures (what a report grades the firmware against)."""
        return self.robot_truth.as_dict()
