"""The physics world: motors, wheels with finite grip, eq. (3) circles, encoder slip."""

from __future__ import annotations

import gc
import math
import weakref
from dataclasses import replace

import numpy as np
import pytest

from linefollow_sim.robot.params import ChassisParams, MotorParams, RobotParams, WheelParams
from linefollow_sim.robot.world import World, tick_core_available
from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES, exact_robot


@pytest.fixture(scope="module")
def floor():
    return rasterise(load_maze(MAZES / "corners.toml"))


def _world(floor, params: RobotParams, fast: bool = True) -> World:
    return World(
        params, floor, (0.0, 0.0, math.pi / 2), np.random.default_rng(0), fast_body_access=fast
    )


def _free_run(world: World, duty: float, seconds: float) -> list[tuple[float, float, float]]:
    world.set_duties(duty, duty)
    poses = []
    for i in range(round(seconds / world.dt_s)):
        world.step()
        if i % 10 == 0:
            poses.append(world.pose())
    return poses


def _fit_circle(points: np.ndarray) -> float:
    """Least-squares circle radius through (N, 2) points (Kasa fit)."""
    x, y = points[:, 0], points[:, 1]
    a = np.column_stack([2 * x, 2 * y, np.ones_like(x)])
    b = x**2 + y**2
    cx, cy, c = np.linalg.lstsq(a, b, rcond=None)[0]
    return float(math.sqrt(c + cx**2 + cy**2))


@pytest.mark.parametrize("mismatch", [0.02, 0.05])
def test_motor_mismatch_drives_the_circle_of_equation_3(floor, mismatch):
    params = exact_robot(motor=MotorParams(speed_mismatch=mismatch))
    world = _world(floor, params)
    poses = np.array(_free_run(world, 0.5, 6.0))[100:]  # after the start transient
    radius = _fit_circle(poses[:, :2])
    # Eq. (3): speed ratio = R''/R' = 1 + B/R'; the axle midpoint runs at R' + B/2.
    left_w, right_w = world.wheel_speeds_radps()
    ratio = right_w / left_w
    b = params.nominal.wheel_base_m
    r_left = b / (ratio - 1)
    assert ratio == pytest.approx(1 + mismatch, rel=0.01)
    assert radius == pytest.approx(r_left + b / 2, rel=0.03)
    # It turns towards the slower (left) wheel: counter-clockwise.
    assert poses[-1][2] > poses[0][2]


def test_equal_motors_drive_straight(floor):
    world = _world(floor, exact_robot(motor=MotorParams(speed_mismatch=0.0)))
    poses = _free_run(world, 0.5, 2.0)
    x, y, heading = poses[-1]
    assert abs(x) < 1e-6 and y > 1.0
    assert heading == pytest.approx(math.pi / 2, abs=1e-9)


def test_speed_follows_the_motor_line(floor):
    params = exact_robot(motor=MotorParams(speed_mismatch=0.0))
    world = _world(floor, params)
    _free_run(world, 0.6, 1.5)
    _, _, _, vx, vy, _ = world.state()
    no_load = (
        params.motor.no_load_speed_rpm * 2 * math.pi / 60 * params.nominal.wheel_diameter_m / 2
    )
    speed = math.hypot(vx, vy)
    # The gearbox's friction and the tyres' rolling resistance take a deadband d0 off the
    # duty (the default robot's: friction / stall + c_rr N r / stall, about 0.06) ...
    c, w, m = params.chassis, params.wheel, params.motor
    rolling = w.rolling_resistance * c.mass_kg * 9.81 * c.wheel_load_fraction / 2
    d0 = (m.friction_torque_nm + rolling * params.nominal.wheel_diameter_m / 2) / m.stall_torque_nm
    assert 0.05 < d0 < 0.07
    # ... and under the small caster drag the robot runs just below that line's speed.
    assert 0.95 * (0.6 - d0) * no_load < speed < (0.6 - d0) * no_load


def test_wheel_spin_becomes_encoder_error(floor):
    """With little grip the wheels spin on the start: the encoders overcount the travel."""
    slippery = exact_robot(
        wheel=WheelParams(grip_mu=0.1),
        motor=MotorParams(speed_mismatch=0.0),
    )
    grippy = exact_robot(motor=MotorParams(speed_mismatch=0.0))
    m_per_count = math.pi * 0.032 / 358.32
    errors = {}
    for name, params in (("slippery", slippery), ("grippy", grippy)):
        world = _world(floor, params)
        poses = _free_run(world, 0.5, 1.0)
        travelled = poses[-1][1] - 0.0
        counted = sum(world.encoder_counts()) / 2 * m_per_count
        errors[name] = counted / travelled - 1
    assert errors["slippery"] > 0.2
    # Even good tyres skid a little on a 0.5-duty step start (stall force is 4x the grip).
    assert errors["grippy"] < 0.03
    assert errors["slippery"] > 10 * errors["grippy"]


def test_lateral_grip_is_finite(floor):
    """A sideways shove beyond mu * load slides the robot; the tyres then stop it."""
    params = RobotParams()
    world = _world(floor, params)
    world.body.velocity = (0.5, 0.0)  # sideways for a robot heading north
    world.step()
    _, _, _, vx, _, _ = world.state()
    load = params.chassis.mass_kg * 9.81 * params.chassis.wheel_load_fraction
    max_decel = params.wheel.grip_mu * load / params.chassis.mass_kg
    assert 0.5 - vx <= max_decel * world.dt_s * 1.05 + 1e-9
    for _ in range(500):
        world.step()
    assert abs(world.state()[3]) < 1e-3


def test_fast_and_public_body_access_give_identical_runs(floor):
    params = RobotParams()
    a, b = _world(floor, params, fast=True), _world(floor, params, fast=False)
    assert type(a._body).__name__ == "ChipmunkBodyAccess"
    assert type(b._body).__name__ == "PublicBodyAccess"
    pa = _free_run(a, 0.4, 0.5)
    pb = _free_run(b, 0.4, 0.5)
    assert pa == pb


def test_params_reject_nonsense():
    with pytest.raises(ValueError):
        ChassisParams(mass_kg=-1.0)
    with pytest.raises(ValueError):
        MotorParams(speed_mismatch=0.9)
    assert replace(RobotParams().motor, speed_mismatch=0.0).no_load_speeds_radps()[
        0
    ] == pytest.approx(720 * 2 * math.pi / 60)


@pytest.mark.parametrize("core", ["python"] + (["compiled"] if tick_core_available() else []))
def test_a_world_is_freed_when_its_last_reference_goes(floor, core):
    # No reference cycle through the world (a bound method of its own kept on it was
    # one): its floor's blur is freed when the run lets it go, not at a full collection.
    world = World(
        RobotParams(), floor, (0.0, 0.0, math.pi / 2), np.random.default_rng(0), core=core
    )
    world.drive(4, 0.3, 0.3)
    gone = weakref.ref(world)
    was = gc.isenabled()
    gc.disable()
    try:
        del world
        assert gone() is None
    finally:
        if was:
            gc.enable()
