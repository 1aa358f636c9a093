"""Sensor boards that are not a straight row, and RC (discharge-time) line sensors."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from linefollow_sim.controller.contract import RobotGeometry
from linefollow_sim.errors import ParamsError
from linefollow_sim.robot.ir_array import IRArray
from linefollow_sim.robot.params import (
    ActualParams,
    IRArrayParams,
    NominalParams,
    RobotParams,
    load_robot_params,
)
from linefollow_sim.robot.world import World, tick_core_available
from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES, exact_robot, nominal_truth

ROBOTS = Path(__file__).resolve().parent.parent / "robots"
BOARD = IRArrayParams(
    count=5,
    sensor_x_m=(0.026, 0.04, 0.04, 0.04, 0.026),
    sensor_y_m=(0.035, 0.012, 0.0, -0.012, -0.035),
)
QUIET_RC = IRArrayParams(
    kind="rc", noise_counts=0.0, gain_spread=0.0, offset_spread_counts=0.0, count=8
)


@pytest.fixture(scope="module")
def floor():
    return rasterise(load_maze(MAZES / "corners.toml"))


def test_the_default_geometry_is_the_straight_row_it_always_was():
    g = RobotParams().nominal_geometry()
    assert g.sensor_x_m == () and g.sensor_y_m == ()
    assert g.forward_offsets_m() == (0.04,) * 8
    assert g.lateral_offsets_m()[0] == pytest.approx(3.5 * 0.009525)


def test_a_board_layout_puts_each_sensor_where_the_file_says(floor):
    ir = IRArray(BOARD, nominal_truth(), floor, np.random.default_rng(0))
    # Heading east (0 rad): ahead is +x, left is +y.
    for (px, py), x, y in zip(ir.sensor_positions(0, 0, 0), BOARD.sensor_x_m, BOARD.sensor_y_m):
        assert (px, py) == pytest.approx((x, y))
    # The firmware is told the same layout.
    g = replace(RobotParams(), ir=BOARD).nominal_geometry()
    assert g.forward_offsets_m() == BOARD.sensor_x_m
    assert g.lateral_offsets_m() == BOARD.sensor_y_m


def test_a_board_moves_with_its_mounting_as_the_row_does(floor):
    moved = nominal_truth(exact_robot(actual=ActualParams(sensor_offset_m=0.041)))
    a = IRArray(BOARD, nominal_truth(), floor, np.random.default_rng(0))
    b = IRArray(BOARD, moved, floor, np.random.default_rng(0), nominal=NominalParams())
    for (xa, ya), (xb, yb) in zip(a.sensor_positions(0, 0, 0), b.sensor_positions(0, 0, 0)):
        assert (xb - xa, yb - ya) == pytest.approx((0.001, 0.0))


def test_the_rear_pair_of_a_board_sees_the_tape_where_the_front_three_do_not(floor):
    # Heading north up S-A (x = 0); A's branch runs east along y = 0.40 (tape 0.3905 to
    # 0.4095). Axle at 0.37: the rear pair (2.6 cm ahead) is over the branch. Axle at
    # 0.34: the front three (4 cm ahead) are on S-A only, the right rear one on the floor.
    ir = IRArray(BOARD, nominal_truth(), floor, np.random.default_rng(0))
    raw = ir.read(0.0, 0.37, math.pi / 2)
    assert raw[4] > 600  # the right rear sensor over the branch going east
    raw = ir.read(0.0, 0.34, math.pi / 2)
    assert raw[2] > 600 and raw[4] < 350


def test_a_layout_that_is_not_one_per_sensor_is_refused():
    with pytest.raises(ValueError, match="one position per sensor"):
        IRArrayParams(count=5, sensor_x_m=(0.03,) * 4, sensor_y_m=(0.01,) * 4)
    with pytest.raises(ValueError, match="leftmost"):
        IRArrayParams(count=3, sensor_x_m=(0.03,) * 3, sensor_y_m=(-0.01, 0.0, 0.01))
    with pytest.raises(ValueError, match="one per sensor"):
        RobotGeometry(sensor_count=3, sensor_x_m=(0.02,), sensor_y_m=(0.0,))


def test_an_rc_sensor_s_time_falls_as_the_reflectance_rises(floor):
    """t = white x (1 + k) / (r + k): dark floor slow, white fast, black past the timeout."""
    ir = IRArray(QUIET_RC, nominal_truth(), floor, np.random.default_rng(0))
    k, white = QUIET_RC.rc_dark_fraction, QUIET_RC.rc_white_us
    pairs = []
    for x in np.linspace(-0.02, 0.0, 21):  # the tape's edge passes under the sensors
        raw = ir.read(float(x), 0.2, math.pi / 2)
        for (px, py), t in zip(ir.sensor_positions(float(x), 0.2, math.pi / 2), raw):
            r = ir.reflectance(px, py)
            expect = min(QUIET_RC.rc_timeout_counts, int(white * (1 + k) / (r + k) + 0.5))
            assert t == expect
            pairs.append((r, t))
    pairs.sort()
    times = [t for _, t in pairs]
    assert times == sorted(times, reverse=True)  # more reflectance, sooner discharged
    assert times[0] == 1024  # over the tape: the timeout, as Pololu's reader returns
    assert 150 < times[-1] < 250  # over the white floor


def test_ambient_light_shortens_an_rc_read(floor):
    dark = IRArray(QUIET_RC, nominal_truth(), floor, np.random.default_rng(0))
    lit = IRArray(
        replace(QUIET_RC, rc_ambient=0.5), nominal_truth(), floor, np.random.default_rng(0)
    )
    a, b = dark.read(0.1, 0.2, math.pi / 2), lit.read(0.1, 0.2, math.pi / 2)
    assert all(tb < ta for ta, tb in zip(a, b))


def test_an_rc_read_longer_than_the_control_period_is_refused(floor):
    with pytest.raises(ParamsError, match="RC read takes up to 1056 us"):
        IRArray(QUIET_RC, nominal_truth(), floor, np.random.default_rng(0), read_period_s=0.001)
    assert QUIET_RC.read_duration_s == pytest.approx(1.056e-3)
    assert QUIET_RC.adc_max == 1024 and IRArrayParams().adc_max == 1023


def test_the_bundled_qtr_8a_file_is_the_default_robot():
    assert load_robot_params(ROBOTS / "qtr-8a.toml") == RobotParams()


def test_the_bundled_3pi_file_has_five_rc_sensors_on_its_board():
    robot = load_robot_params(ROBOTS / "pololu-3pi-2040.toml")
    assert robot.ir.kind == "rc" and robot.ir.count == 5
    g = robot.nominal_geometry()
    assert g.adc_max == 1024
    assert g.forward_offsets_m()[0] == 0.026 < g.forward_offsets_m()[2]
    json.dumps(g.as_dict())  # the geometry travels as JSON to a firmware


@pytest.mark.skipif(not tick_core_available(), reason="compiled tick core not built")
@pytest.mark.parametrize("robot_file", ["pololu-3pi-2040.toml"])
def test_both_cores_read_rc_sensors_on_a_board_bit_for_bit(robot_file, floor):
    robot = load_robot_params(ROBOTS / robot_file)
    robot = replace(robot, ir=replace(robot.ir, rc_ambient=0.3, ambient_period_s=1.0))
    out = {}
    for core in ("python", "compiled"):
        w = World(robot, floor, (0.0, 0.05, math.pi / 2), np.random.default_rng(5), core=core)
        w.set_duties(0.4, 0.42)
        readings = []
        for _ in range(400):
            w.advance(2)
            readings.append(w.sense())
        out[core] = readings
    assert out["python"] == out["compiled"]
    assert any(1024 in r[5] for r in out["python"]) and any(max(r[5]) < 1024 for r in out["python"])


def _rc_time_us(reflectance: float) -> float:
    """The RC model's discharge time (docs/physics.md), defaults, no spread or noise."""
    ir = IRArrayParams(kind="rc")
    k = ir.rc_dark_fraction
    return min(ir.rc_timeout_counts, ir.rc_white_us * (1 + k) / (reflectance + k))


def test_rc_times_are_linearised_so_half_a_footprint_on_the_tape_reads_half():
    """A discharge time is inverse to the light received: half covered reads ~300 us of
    1024, a fifth of the way on a linear calibration. Linear in 1 / t, it reads half."""
    from linefollow_sim.controller.calibration import SensorCalibration

    white, tape = 0.85, 0.05
    half = _rc_time_us(0.5 * (white + tape))
    for rc, expect in ((False, (150, 250)), (True, (450, 550))):
        cal = SensorCalibration(1, rc=rc, adc_max=1024)
        for r in [white] * 8 + [tape] * 8:  # the sweep: floor, then tape
            cal.update((round(_rc_time_us(r)),))
        assert expect[0] < cal.calibrated((round(half),))[0] < expect[1]
    assert 250 < half < 350  # the raw time: far below the midpoint of 170..1024


def test_the_firmware_is_told_the_sensors_kind():
    robot = load_robot_params(ROBOTS / "pololu-3pi-2040.toml")
    g = robot.nominal_geometry()
    assert g.sensor_kind == "rc" and g.adc_max == 1024
    assert RobotParams().nominal_geometry().sensor_kind == "analog"


def test_a_board_reads_a_branch_where_its_rearmost_sensors_are():
    g = load_robot_params(ROBOTS / "pololu-3pi-2040.toml").nominal_geometry()
    assert g.branch_offset_m() == 0.026 and g.sensor_offset_m == 0.04
    assert math.degrees(g.max_bearing_rad()) == pytest.approx(53.4, abs=0.1)
    row = RobotGeometry()
    assert row.branch_offset_m() == row.sensor_offset_m
    assert math.degrees(row.max_bearing_rad()) < 45.0  # within min_turn_rad: unchanged


def _board_sensor():
    from linefollow_sim.controller.calibration import SensorCalibration
    from linefollow_sim.controller.line_sensor import LineSensor

    cal = SensorCalibration(5)
    for frame in [(100,) * 5] * 8 + [(900,) * 5] * 8:
        cal.update(frame)
    return LineSensor(cal, BOARD.sensor_y_m, BOARD.sensor_x_m)


def test_a_board_s_front_sensors_hold_a_branch_until_the_rear_ones_reach_it():
    """The middle three sit 14 mm ahead of the outer pair: driving over a branch, sensor 1
    leaves it before sensor 0 reaches it (a 19 mm tape met at an angle); held for its
    14 mm, the left half reads dark at once, as on a row."""
    dark, light = 900, 100
    line = _board_sensor()
    # Sensor 1 on the branch from 0 to 10 mm, sensor 0 (14 mm behind) from 12 mm on.
    left_half_seen = False
    for mm in range(0, 25):
        s1 = dark if mm < 10 else light
        s0 = dark if mm >= 12 else light
        mask, _ = line.sense((s0, s1, dark, light, light), mm * 0.001, 0.0)
        left_half_seen |= mask & 0b11 == 0b11
        if mm >= 24:  # 14 mm after sensor 1 left the tape: its hold has lapsed
            assert not mask & 0b10
    assert left_half_seen
    # Without the hold (a row: no forward offsets) the half is never dark at once.
    row = _board_sensor()
    row._hold = []
    seen = False
    for mm in range(0, 25):
        raw = (dark if mm >= 12 else light, dark if mm < 10 else light, dark, light, light)
        seen |= row.sense(raw, mm * 0.001, 0.0)[0] & 0b11 == 0b11
    assert not seen


def test_a_held_reading_lapses_when_the_robot_turns_in_place():
    dark, light = 900, 100
    line = _board_sensor()
    line.sense((light, dark, dark, light, light), 0.0, 0.0)
    assert line.sense((light, light, dark, light, light), 0.001, 0.05)[0] & 0b10  # held
    assert not line.sense((light, light, dark, light, light), 0.001, 0.2)[0] & 0b10


@pytest.mark.parametrize("follower", ["pid", "bangbang", "paper"])
def test_the_3pi_2040_board_maps_corners_with_every_follower(follower):
    """RC times linearised, the branch read at the outer pair, the turn past its bearing."""
    from tests.conftest import report_builtin

    robot = load_robot_params(ROBOTS / "pololu-3pi-2040.toml")
    report = report_builtin(load_maze(MAZES / "corners.toml"), 0, robot=robot, follower=follower)
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"] and report["truth"]["path_optimal"]
    assert report["truth"]["max_point_error_cm"] < 5.0
