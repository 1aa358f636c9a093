"""Drivetrain imperfections: gearbox friction (a deadband), gear backlash, uneven and
jittery encoder edges, the slip-ratio tyre, rolling resistance; all on by default.

Each effect is tested on the default robot; where a test isolates one effect (or
amplifies it past a count's quantisation), it starts from robots/ideal.toml (every
imperfection off) and says so."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from linefollow_sim.robot.params import MotorParams, RobotParams
from linefollow_sim.robot.world import World, tick_core_available
from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES, ideal_robot

CORES = ["python"] + (["compiled"] if tick_core_available() else [])


@pytest.fixture(scope="module")
def floor():
    return rasterise(load_maze(MAZES / "corners.toml"))


def _robot(**motor) -> RobotParams:
    return replace(RobotParams(), motor=replace(MotorParams(), **motor))


def _world(robot: RobotParams, floor, core: str) -> World:
    return World(robot, floor, (0.0, 0.0, math.pi / 2), np.random.default_rng(0), core=core)


@pytest.mark.parametrize("core", CORES)
def test_below_the_friction_deadband_a_robot_at_rest_does_not_move(floor, core):
    """The default robot: gearbox friction 5.6 % of stall (and rolling resistance) hold
    it still below a duty of about 0.06."""
    robot = RobotParams()
    assert robot.motor.friction_torque_nm / robot.motor.stall_torque_nm == pytest.approx(
        0.056, abs=0.001
    )
    still = _world(robot, floor, core)
    at_rest = still.encoder_counts()  # uneven poles: the first edge may sit below 0
    still.set_duties(0.05, 0.05)
    still.advance(1000)
    assert still.encoder_counts() == at_rest
    assert still.pose()[1] == pytest.approx(0.0, abs=1e-9)
    moving = _world(robot, floor, core)
    moving.set_duties(0.08, 0.08)
    moving.advance(1000)
    assert min(moving.encoder_counts()) > 20 and moving.pose()[1] > 0.005
    # Without the friction (the ideal drivetrain) the same 0.05 drives.
    free = _world(ideal_robot(), floor, core)
    free.set_duties(0.05, 0.05)
    free.advance(1000)
    assert min(free.encoder_counts()) > 20


def _braking_overrun_rad(robot: RobotParams, floor, core: str) -> float:
    """Drive forward, then brake to rest: how much further the wheel (the ground) turned
    than the encoder on the motor, during the braking, in rad at the wheel."""
    w = _world(robot, floor, core)
    w.set_duties(0.15, 0.15)
    w.advance(500)  # the motor pushes: the gears on their forward faces
    (l0, r0), (x0, y0, _) = w.encoder_counts(), w.pose()
    w.set_duties(0.0, 0.0)  # the torque reverses: the motor now holds the wheel back
    w.advance(500)
    (l1, r1), (x1, y1, _) = w.encoder_counts(), w.pose()
    truth = w.robot_truth
    radius = (truth.left_wheel_diameter_m + truth.right_wheel_diameter_m) / 4
    per_rad = robot.encoder.counts_per_wheel_rev / (2 * math.pi)
    ground = math.hypot(x1 - x0, y1 - y0) / radius
    return ground - 0.5 * ((l1 - l0) + (r1 - r0)) / per_rad


def _with_backlash(robot: RobotParams, backlash_rad: float) -> RobotParams:
    return replace(robot, motor=replace(robot.motor, backlash_rad=backlash_rad))


@pytest.mark.parametrize("core", CORES)
@pytest.mark.parametrize("base", ["default", "ideal"])
def test_backlash_is_a_dead_band_on_reversal_in_the_encoder_against_the_ground(floor, core, base):
    """When the torque reverses (the motor brakes), the wheel rolls on through the play
    while the motor's encoder does not: the ground gains the backlash on the encoder.
    On the default robot (2 degrees, every other imperfection on) against the same robot
    without play; and 6 degrees on the ideal drivetrain, the effect alone and three
    counts wide."""
    robot = RobotParams() if base == "default" else _with_backlash(ideal_robot(), 0.105)
    backlash = robot.motor.backlash_rad
    overrun = _braking_overrun_rad(robot, floor, core)
    exact = _braking_overrun_rad(_with_backlash(robot, 0.0), floor, core)
    assert abs(exact) < math.radians(2.0)  # a count, and the tyres' creep and skid
    assert overrun - exact == pytest.approx(backlash, abs=math.radians(1.5))


@pytest.mark.skipif(not tick_core_available(), reason="compiled tick core not built")
def test_both_cores_drive_an_imperfect_drivetrain_bit_for_bit(floor):
    robot = _robot(friction_torque_nm=0.002, backlash_rad=0.04)
    states = {}
    for core in ("python", "compiled"):
        w = _world(robot, floor, core)
        out = []
        for k in range(300):
            d = 0.4 * math.sin(k / 20)  # reversals, and duties inside the deadband
            w.set_duties(d, 0.9 * d)
            w.advance(3)
            out.append((w.state(), w.encoder_counts()))
        states[core] = out
    assert states["python"] == states["compiled"]


def test_uneven_poles_move_each_edge_of_a_motor_turn_by_its_own_fixed_fraction():
    from linefollow_sim.robot.encoders import Encoder
    from linefollow_sim.robot.params import EncoderParams

    enc_params = EncoderParams(pole_spread_counts=0.15, edge_jitter_counts=0.0)  # poles alone
    poles = enc_params.draw_poles(np.random.default_rng(4))
    assert len(poles) == 12 and max(map(abs, poles)) <= 0.45 and len(set(poles)) == 12
    enc = Encoder(enc_params.counts_per_wheel_rev, poles)
    even = Encoder(enc_params.counts_per_wheel_rev)
    for n in range(-30, 30):  # edge n sits at n + poles[n mod 12] counts, every turn
        at = (n + poles[n % 12]) / enc.counts_per_rad
        assert enc.counts(at + 1e-9) == n and enc.counts(at - 1e-9) == n - 1
        assert even.counts(n / even.counts_per_rad + 1e-9) == n
    even_params = EncoderParams(pole_spread_counts=0.0, edge_jitter_counts=0.0)
    assert even_params.draw_poles(np.random.default_rng(4)) == ()  # nothing drawn


@pytest.mark.skipif(not tick_core_available(), reason="compiled tick core not built")
def test_both_cores_count_uneven_poles_alike(floor):
    from linefollow_sim.robot.params import EncoderParams

    robot = replace(
        RobotParams(), encoder=EncoderParams(pole_spread_counts=0.2, edge_jitter_counts=0.1)
    )
    seen = {}
    for core in ("python", "compiled"):
        w = _world(robot, floor, core)
        w.set_duties(-0.3, 0.3)  # one wheel backwards: negative counts too
        out = []
        for _ in range(400):
            w.advance(1)
            out.append(w.sense()[3:5] + w.encoder_counts())
        seen[core] = out
    assert seen["python"] == seen["compiled"]
    assert seen["python"][-1][0] < -10 < 10 < seen["python"][-1][1]


def _lead_at_speeds_m(tyre: str, floor, speeds: tuple[float, ...]) -> list[float]:
    """Accelerating gently from rest (no caster drag, equal motors): how far the
    encoders' distance leads the ground's when the robot passes each speed."""
    from linefollow_sim.robot.params import ChassisParams, WheelParams

    robot = replace(
        _robot(speed_mismatch=0.0),
        wheel=replace(WheelParams(), tyre=tyre),
        chassis=replace(ChassisParams(), caster_drag_n_per_mps=0.0),
    )
    w = World(robot, floor, (0.0, -0.5, math.pi / 2), np.random.default_rng(0), core="python")
    radius = (w.robot_truth.left_wheel_diameter_m + w.robot_truth.right_wheel_diameter_m) / 4
    ground, out, todo = 0.0, [], list(speeds)
    for k in range(4000):
        w.set_duties(min(1.0, k / 3000), min(1.0, k / 3000))
        w.advance(1)
        _, _, a, vx, vy, _ = w.state()
        u = vx * math.cos(a) + vy * math.sin(a)
        ground += u * w.dt_s
        while todo and u >= todo[0]:
            todo.pop(0)
            out.append(0.5 * (w.left.angle_rad + w.right.angle_rad) * radius - ground)
    return out


def test_a_slip_ratio_tyre_s_encoder_lead_grows_with_speed_squared(floor):
    """Force per unit slip ratio: the slip velocity is F u / C, so under acceleration the
    lead grows as m u^2 / 4C (above the floor speed): its curvature in u is m / 2C. A
    tyre linear in slip velocity leads by m u / 2k: straight in u (the constant creep
    time calibration used to fit)."""
    h = 0.3
    lo, mid, hi = _lead_at_speeds_m("slip_ratio", floor, (0.4, 0.4 + h, 0.4 + 2 * h))
    curvature = (hi - 2 * mid + lo) / h**2  # d2 lead / du2
    mass, stiffness = RobotParams().chassis.mass_kg, RobotParams().wheel.slip_stiffness_n
    assert curvature == pytest.approx(mass / (2 * stiffness), rel=0.1)
    lo, mid, hi = _lead_at_speeds_m("slip_velocity", floor, (0.4, 0.4 + h, 0.4 + 2 * h))
    assert abs(hi - 2 * mid + lo) / h**2 < 0.05 * mass / (2 * stiffness)
    assert hi - lo > 0.001  # it does lead, by a millimetre over 0.6 m/s


@pytest.mark.skipif(not tick_core_available(), reason="compiled tick core not built")
def test_both_cores_drive_a_slip_ratio_tyre_on_a_friction_ellipse_bit_for_bit(floor):
    from linefollow_sim.robot.params import WheelParams

    wheel = replace(WheelParams(), tyre="slip_ratio", lateral_grip_mu=0.6)
    robot = replace(_robot(friction_torque_nm=0.001, backlash_rad=0.02), wheel=wheel)
    states = {}
    for core in ("python", "compiled"):
        w = _world(robot, floor, core)
        out = []
        for k in range(400):
            d = 0.8 * math.sin(k / 30)  # hard turns and reversals: the ellipse saturates
            w.set_duties(d, -0.5 * d)
            w.advance(3)
            out.append((w.state(), w.encoder_counts()))
        states[core] = out
    assert states["python"] == states["compiled"]


def test_every_imperfection_is_on_by_default_and_the_bundled_ideal_robot_turns_them_off():
    default = RobotParams()
    assert default.motor.friction_torque_nm > 0 and default.motor.backlash_rad > 0
    assert default.encoder.pole_spread_counts > 0 and default.encoder.edge_jitter_counts > 0
    assert default.wheel.tyre == "slip_ratio" and default.wheel.rolling_resistance > 0
    ideal = ideal_robot()
    assert ideal.motor.friction_torque_nm == 0 == ideal.motor.backlash_rad
    assert ideal.encoder.pole_spread_counts == 0 == ideal.encoder.edge_jitter_counts
    assert ideal.wheel.tyre == "slip_velocity" and ideal.wheel.rolling_resistance == 0
    # Nothing else differs: the ideal robot is the default one with its drivetrain ideal.
    m, e, w = default.motor, default.encoder, default.wheel
    assert (
        replace(
            ideal,
            motor=replace(
                ideal.motor, friction_torque_nm=m.friction_torque_nm, backlash_rad=m.backlash_rad
            ),
            encoder=replace(
                ideal.encoder,
                pole_spread_counts=e.pole_spread_counts,
                edge_jitter_counts=e.edge_jitter_counts,
            ),
            wheel=replace(ideal.wheel, tyre=w.tyre, rolling_resistance=w.rolling_resistance),
        )
        == default
    )


@pytest.mark.parametrize("core", CORES)
def test_rolling_resistance_slows_a_free_run_by_the_moment_it_costs(floor, core):
    """Steady on the flat: stall (d - w / w_nl) = c_rr N r, so w drops by
    w_nl c_rr N r / stall (the casters' drag aside, the same in both runs)."""
    from linefollow_sim.robot.params import WheelParams

    crr = 0.02
    speeds = []
    base = RobotParams()  # every other imperfection on, the same in both runs
    for c in (0.0, crr):
        robot = replace(base, wheel=replace(WheelParams(), rolling_resistance=c))
        w = _world(replace(robot, motor=replace(robot.motor, speed_mismatch=0.0)), floor, core)
        w.set_duties(0.4, 0.4)
        w.advance(1500)
        speeds.append(w.wheel_speeds_radps()[0])
    m = RobotParams()
    load = m.chassis.mass_kg * 9.81 * m.chassis.wheel_load_fraction / 2
    w_nl = m.motor.no_load_speed_rpm * 2 * math.pi / 60
    drop = w_nl * crr * load * (m.nominal.wheel_diameter_m / 2) / m.motor.stall_torque_nm
    assert speeds[0] - speeds[1] == pytest.approx(drop, rel=0.15)


def test_edge_jitter_displaces_every_crossing_on_its_own_not_once_a_turn():
    from linefollow_sim.robot.params import EncoderParams

    # Each alone (the defaults have both).
    jitter_params = EncoderParams(edge_jitter_counts=0.1, pole_spread_counts=0.0)
    jitter = jitter_params.draw_poles(np.random.default_rng(2))
    assert len(jitter) == 4092  # 341 motor turns of 12 edges, then it repeats
    assert float(np.std(jitter)) == pytest.approx(0.1, rel=0.1)
    turns = np.array(jitter).reshape(341, 12)
    assert float(np.std(turns[1:] - turns[:-1])) > 0.1  # not the same each turn
    poles_params = EncoderParams(pole_spread_counts=0.1, edge_jitter_counts=0.0)
    poles = poles_params.draw_poles(np.random.default_rng(2))
    assert len(poles) == 12  # uneven poles alone: the same every turn


@pytest.mark.parametrize("core", CORES)
def test_a_held_wheel_draws_its_stall_current_times_the_duty(floor, core):
    """Stiction holds the wheels below the deadband: no back-EMF, so I = I_stall x d;
    and at the first instant of a full duty from rest, the stall current itself."""
    friction = 0.056 * MotorParams().stall_torque_nm
    w = _world(_robot(friction_torque_nm=friction), floor, core)
    assert w.motor_currents_a(1.0, -1.0) == (0.67, -0.67)  # at rest: stall, either way
    at_rest = w.encoder_counts()
    w.set_duties(0.05, 0.05)
    w.advance(500)
    assert w.encoder_counts() == at_rest  # held
    assert w.motor_currents_a(0.05, 0.05) == pytest.approx((0.05 * 0.67, 0.05 * 0.67))


@pytest.mark.parametrize("core", CORES)
def test_at_free_speed_a_motor_draws_what_its_friction_costs(floor, core):
    """Free running on the flat (no caster drag): the motor's torque is its gearbox
    friction and the tyre's rolling resistance, so its current is the no-load current,
    I_stall x (friction + c_rr N r) / stall. The default robot."""

    base = RobotParams()
    motor = replace(base.motor, speed_mismatch=0.0)
    robot = replace(base, motor=motor, chassis=replace(base.chassis, caster_drag_n_per_mps=0.0))
    w = _world(robot, floor, core)
    w.set_duties(1.0, 1.0)
    w.advance(2000)
    c = base.chassis
    rolling = (
        base.wheel.rolling_resistance
        * c.mass_kg * 9.81 * c.wheel_load_fraction / 2
        * base.nominal.wheel_diameter_m / 2
    )  # fmt: skip
    friction = motor.friction_torque_nm + rolling
    no_load = motor.stall_current_a * friction / motor.stall_torque_nm
    left, right = w.motor_currents_a(1.0, 1.0)
    assert left == pytest.approx(no_load, rel=0.05) and right == pytest.approx(no_load, rel=0.05)
    # Pololu's MP 6V: ~40 mA free-run (the gearbox's friction alone: 37 mA)
    assert no_load == pytest.approx(0.04, abs=0.003)


def test_the_report_gives_each_motor_s_mean_and_peak_current():
    from tests.conftest import report_builtin

    report = report_builtin(load_maze(MAZES / "corners.toml"), follower="paper")
    motors = report["motors"]
    assert motors["stall_current_a"] == 0.67
    for side in ("left", "right"):
        mean, peak = motors[side]["mean_current_a"], motors[side]["peak_current_a"]
        # Driving at a fraction of full duty: a few tenths of stall on average, and a
        # peak (a start or a brake from speed) below the stall current.
        assert 0.02 < mean < peak <= 0.67


def test_the_calibration_sweep_turns_through_a_deadband_twice_the_datasheet_s():
    """Gearbox friction 0.0036 N m: below a duty of 0.11 the wheels stand; the sweep's
    slowest duty (0.06) is raised while its encoders stand still, and the run goes on."""
    from tests.conftest import run_builtin

    robot = _robot(friction_torque_nm=0.0036)
    result = run_builtin(load_maze(MAZES / "corners.toml"), 0, robot=robot, follower="paper")
    phases = {result.log.phase_name(i) for i in range(len(result.log))}
    assert "follow" in phases  # past the calibration
    assert result.status == "ok", result.reason
