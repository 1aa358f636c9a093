"""Controller pieces, driven with synthetic frames: sensing, calibration, odometry, followers."""

from __future__ import annotations

import math

import pytest

from linefollow_sim.controller.calibration import SensorCalibration
from linefollow_sim.controller.contract import Frame, RobotGeometry
from linefollow_sim.controller.follow import (
    BangBangFollower,
    BangBangParams,
    PaperFollower,
    PaperParams,
    PidFollower,
    PidParams,
)
from linefollow_sim.controller.line_sensor import LineSensor, dark_runs
from linefollow_sim.controller.mission.motion import ramp as _ramp
from linefollow_sim.controller.odometry import Odometry

G = RobotGeometry()


def _sweep(cal: SensorCalibration, *frames: tuple) -> None:
    """Each frame held for a few ticks, as a sweep lingers over floor and tape."""
    for frame in frames:
        for _ in range(4):
            cal.update(frame)


def _sensor() -> LineSensor:
    cal = SensorCalibration(8)
    _sweep(cal, (0,) * 8, (1000,) * 8)
    return LineSensor(cal, G.lateral_offsets_m())


def test_dark_mask_and_runs():
    mask, _ = _sensor().sense((0, 900, 950, 100, 0, 800, 820, 0))
    assert mask == 0b01100110
    assert dark_runs(mask, 8) == [(1, 2), (5, 6)]
    assert dark_runs(0, 8) == []
    assert dark_runs(0xFF, 8) == [(0, 7)]


def test_line_offset_is_left_positive_and_none_without_tape():
    sensor = _sensor()
    assert sensor.sense((0, 0, 0, 1000, 1000, 0, 0, 0))[1] == pytest.approx(0.0)
    assert sensor.sense((0, 1000, 1000, 0, 0, 0, 0, 0))[1] == pytest.approx(2 * G.sensor_pitch_m)
    assert sensor.sense((10,) * 8) == (0, None)


def test_line_sensor_applies_the_calibration():
    cal = SensorCalibration(8)
    _sweep(cal, (100,) * 8, (300,) * 4 + (900,) * 4)
    sensor = LineSensor(cal, G.lateral_offsets_m())
    # 280 counts is dark for a sensor whose range is 100..300, light for one of 100..900.
    mask, _ = sensor.sense((280,) * 8)
    assert mask == 0b00001111


def test_calibration_maps_min_to_0_and_max_to_1000():
    cal = SensorCalibration(3)
    _sweep(cal, (100, 200, 300), (900, 700, 310))
    assert cal.calibrated((100, 700, 305)) == [0, 1000, 500]
    assert cal.calibrated((50, 800, 305)) == [0, 1000, 500]  # clipped
    assert cal.contrast() == 10


def test_calibration_levels_and_thresholds_come_through_the_noise():
    """Over a noisy ADC (30 counts), single-reading extremes lie 3 deviations out; the
    levels from 4-sample averages do not, the noise is measured, and the floor's readings
    stay below the presence threshold that noise sets."""
    import random

    rng = random.Random(3)
    cal = SensorCalibration(8)
    for k in range(800):  # a sweep: floor, then tape, under every sensor
        level = 200 if (k // 100) % 2 == 0 else 900
        cal.update(tuple(round(level + rng.gauss(0, 30)) for _ in range(8)))
    assert all(140 < lo < 185 for lo in cal.minimum)  # single readings reach 200 - 100
    assert all(26 < sd < 34 for sd in cal.noise_counts())
    sensor = LineSensor(cal, G.lateral_offsets_m())
    phantoms = 0
    for _ in range(2000):
        _, offset = sensor.sense(tuple(round(200 + rng.gauss(0, 30)) for _ in range(8)))
        phantoms += offset is not None
    assert phantoms < 5  # bare floor: no tape invented


def test_the_dark_mask_has_hysteresis():
    cal = SensorCalibration(8)
    for k in range(40):
        cal.update(tuple(((0, 1000)[(k // 8) % 2] + (k % 2) * 40,) * 8))  # 20 counts of noise
    sensor = LineSensor(cal, G.lateral_offsets_m())
    near = 500  # just on the threshold: light coming from light, dark coming from dark
    assert sensor.sense((near,) * 8)[0] == 0
    assert sensor.sense((1000,) * 8)[0] == 0xFF
    assert sensor.sense((near,) * 8)[0] == 0xFF


def _frame(left_m: float, right_m: float, t: float = 0.0) -> Frame:
    per = G.metres_per_count
    return Frame(t, (0,) * 8, round(left_m / per), round(right_m / per), False)


def test_odometry_straight_and_in_place_rotation():
    odo = Odometry(G)
    odo.update(_frame(0.0, 0.0))
    odo.update(_frame(0.5, 0.5))
    assert odo.distance_m == pytest.approx(0.5, abs=G.metres_per_count)
    assert odo.y_m == pytest.approx(0.5, abs=G.metres_per_count)  # starts heading north
    assert odo.x_m == pytest.approx(0.0, abs=1e-9)
    quarter = math.pi / 2 * G.wheel_base_m / 2
    odo.update(_frame(0.5 - quarter, 0.5 + quarter))
    assert odo.rotation_rad == pytest.approx(math.pi / 2, abs=0.01)
    assert odo.heading_rad == pytest.approx(math.pi, abs=0.01)


def test_odometry_umbmark_corrections_scale_the_heading_not_the_raw_wheels():
    """E_b: a true base 2 % wider turns the robot 2 % less for the same counts; E_d: the
    right wheel larger by 1 % bends a 'straight' run, the raw distances stay the encoders'."""
    quarter = math.pi / 2 * G.wheel_base_m / 2
    wide = Odometry(G, wheel_base_scale=1.02)
    wide.update(_frame(0.0, 0.0))
    wide.update(_frame(-quarter, quarter))
    assert wide.rotation_rad == pytest.approx(math.pi / 2 / 1.02, abs=0.005)
    assert wide.heading_rad - math.pi / 2 == pytest.approx(wide.rotation_rad)
    bent = Odometry(G, wheel_ratio=1.01)
    bent.update(_frame(0.0, 0.0))
    for k in range(1, 101):
        bent.update(_frame(0.005 * k, 0.005 * k))
    assert bent.left_m == bent.right_m == pytest.approx(0.5, abs=G.metres_per_count)
    # The right wheel really covers 1 % more than the left: an arc to the left.
    assert bent.rotation_rad == pytest.approx(0.5 * 2 * 0.01 / 2.01 / G.wheel_base_m, rel=0.02)
    assert bent.x_m < 0


def test_paper_follower_stops_pivots_on_the_inner_wheel_and_goes():
    p = PaperParams(duty=0.4, h_m=0.005, theta_rad=math.radians(10), brake_s=0.02)
    f = PaperFollower(p)
    odo = Odometry(G)
    odo.update(_frame(0.0, 0.0))
    assert f.command(0.001, 0.0, odo) == (0.4, 0.4)  # within h: straight on
    # The line 6 mm to the left: brake (duty ramps down), counted as a left rotation.
    assert f.command(0.006, 0.002, odo) == (0.4, 0.4)
    assert f.left_turns == 1
    left, right = f.command(0.006, 0.012, odo)
    assert 0 < left == right < 0.4
    # Standing still (no count for still_s) after the ramp: the pivot, left wheel braked.
    left, right = f.command(0.006, 0.05, odo)
    assert left == 0.0 and right == p.pivot_duty
    # The right wheel swings round: cut once the angle, less the learnt lead, is reached.
    arc = G.wheel_base_m * math.radians(10)
    odo.update(_frame(0.0, arc, 0.1))
    assert f.command(0.0, 0.1, odo) == (0.0, 0.0)
    assert f.command(0.0, 0.2, odo) == (0.4, 0.4)  # still again: recorded, and go
    assert f.rotations == [(1, 0.0, pytest.approx(arc, abs=G.metres_per_count))]


def test_bangbang_rotates_towards_the_line_by_theta_then_goes_straight():
    p = BangBangParams(duty=0.4, h_m=0.005, theta_rad=math.radians(16), inner_ratio=0.25)
    f = BangBangFollower(p)
    odo = Odometry(G)
    odo.update(_frame(0.0, 0.0))
    assert f.command(0.001, 0.0, odo) == (0.4, 0.4)  # within h: straight
    left, right = f.command(0.006, 0.0, odo)  # line 6 mm to the left: rotate left
    assert (left, right) == pytest.approx((0.1, 0.4))
    assert (f.left_turns, f.right_turns) == (1, 0)
    # Rotate the robot by theta on the encoders: the rotation ends.
    arc = p.theta_rad * G.wheel_base_m
    odo.update(_frame(0.0, arc))
    assert f.command(0.006, 0.1, odo) == (0.4, 0.4)
    # Same side again straight away: no second rotation (retrigger distance not reached).
    assert f.command(0.006, 0.1, odo) == (0.4, 0.4)
    # The other side: a right rotation.
    left, right = f.command(-0.007, 0.2, odo)
    assert (left, right) == pytest.approx((0.4, 0.1))
    assert (f.left_turns, f.right_turns) == (1, 1)


def test_pid_steers_towards_the_line():
    f = PidFollower(PidParams(duty=0.4, kp_per_m=10.0, kd_s_per_m=0.0))
    odo = Odometry(G)
    left, right = f.command(0.01, 0.0, odo)
    assert right > left  # line to the left: the right wheel speeds up
    assert (left + right) / 2 == pytest.approx(0.4)


def test_duty_ramp_limits_growth_only():
    assert _ramp(0.0, 0.5, 0.1) == pytest.approx(0.1)
    assert _ramp(0.5, 0.0, 0.1) == 0.0  # braking acts at once
    assert _ramp(0.3, -0.3, 0.1) == pytest.approx(-0.1)  # reversal: via the brake
    assert _ramp(-0.2, -0.25, 0.1) == pytest.approx(-0.25)


def test_pid_duties_saturate_within_the_motor_range():
    f = PidFollower(PidParams(duty=0.45, kp_per_m=18.0, kd_s_per_m=0.0))
    left, right = f.command(0.2, 0.0, Odometry(G))  # the line far off to the left
    assert (left, right) == (-1.0, 1.0)
