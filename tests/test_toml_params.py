"""Parameter files: TOML tables into frozen dataclasses; unknown keys are errors."""

from __future__ import annotations

import pytest

from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.errors import ParamsError
from linefollow_sim.robot.params import RobotParams, load_robot_params
from linefollow_sim.toml_params import load_params, replace_path


def test_robot_file_overrides_only_what_it_names(tmp_path):
    path = tmp_path / "robot.toml"
    path.write_text("[motor]\nspeed_mismatch = 0.05\n[nominal]\nwheel_diameter_m = 0.0325\n")
    robot = load_robot_params(path)
    assert robot.motor.speed_mismatch == 0.05
    assert robot.nominal.wheel_diameter_m == 0.0325
    assert robot.nominal_geometry().wheel_diameter_m == 0.0325
    assert robot.chassis == RobotParams().chassis


def test_unknown_keys_are_errors_naming_the_file(tmp_path):
    path = tmp_path / "robot.toml"
    path.write_text("[motor]\nspeed_mismatch = 0.05\nturbo = true\n")
    with pytest.raises(ParamsError, match=r"robot\.toml: \[motor\] unknown key\(s\) turbo"):
        load_robot_params(path)
    path.write_text("[motors]\nspeed_mismatch = 0.05\n")
    with pytest.raises(ParamsError, match="unknown key"):
        load_robot_params(path)


def test_types_and_ranges_are_checked(tmp_path):
    path = tmp_path / "robot.toml"
    path.write_text('[wheel]\ngrip_mu = "big"\n')
    with pytest.raises(ParamsError, match="expected a number"):
        load_robot_params(path)
    path.write_text("[chassis]\nmass_kg = -0.1\n")
    with pytest.raises(ParamsError, match=r"mass_kg: must be >= 0.01 and <= 20, got -0.1"):
        load_robot_params(path)
    path.write_text("[ir]\ncount = 8.5\n")
    with pytest.raises(ParamsError, match="expected an integer"):
        load_robot_params(path)


def test_controller_file_with_nested_follower_tables(tmp_path):
    path = tmp_path / "controller.toml"
    path.write_text('follower = "bangbang"\n[bangbang]\nh_m = 0.004\n')
    params = load_params(MissionParams, path)
    assert params.follower == "bangbang" and params.bangbang.h_m == 0.004
    path.write_text('follower = "wobble"\n')
    with pytest.raises(ParamsError, match="follower: must be one of"):
        load_params(MissionParams, path)


def test_syntax_errors_name_the_line(tmp_path):
    path = tmp_path / "robot.toml"
    path.write_text("[motor]\nspeed_mismatch = \n")
    with pytest.raises(ParamsError, match="line 2"):
        load_robot_params(path)


def test_replace_path_sets_a_nested_field():
    robot = replace_path(RobotParams(), "motor.speed_mismatch", 0.04)
    assert robot.motor.speed_mismatch == 0.04
    with pytest.raises(ParamsError, match="unknown parameter"):
        replace_path(RobotParams(), "motor.warp", 1.0)


def test_a_key_that_moved_to_the_nominal_table_says_where(tmp_path):
    path = tmp_path / "robot.toml"
    path.write_text("[wheel]\ndiameter_m = 0.0325\n")
    with pytest.raises(ParamsError, match=r"\[wheel\] diameter_m has moved: set nominal"):
        load_robot_params(path)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[chassis]\nmass_kg = inf\n", "mass_kg: must be a finite number"),
        ("[chassis]\nmoment_kgm2 = 1e-12\n", "moment_kgm2: must be >= 1e-07"),
        ("[chassis]\nmass_kg = 2.0\nmoment_kgm2 = 1e-6\n", "too small for mass 2 kg"),
        ("[ir]\nnoise_counts = -1\n", "noise_counts: must be >= 0"),
        ("[ir]\ngain_spread = nan\n", "gain_spread: must be a finite number"),
        ("[ir]\nfootprint_sigma_m = inf\n", "footprint_sigma_m: must be a finite number"),
        ("[tolerance]\nwheel_base_sd_m = -0.001\n", "wheel_base_sd_m: must be >= 0"),
        ("[actual]\nwheel_base_m = nan\n", "wheel_base_m: must be a finite number"),
    ],
)
def test_every_robot_number_is_finite_and_in_range(tmp_path, text, message):
    path = tmp_path / "robot.toml"
    path.write_text(text)
    with pytest.raises(ParamsError, match=message):
        load_robot_params(path)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("junction_duty = nan\n", "junction_duty: must be a finite number"),
        ("[pid]\nduty = 5\n", "duty: must be > 0 and <= 1, got 5.0"),
        ("[pid]\nkalman_measurement_sd_m = 0\n", "kalman_measurement_sd_m: must be > 0"),
        ("[distance]\nspeed_ratio = 0\n", "speed_ratio: must be >= 0.5"),
        ("[distance]\nodometry_scale = -1\n", "odometry_scale: must be >= 0.5"),
        ("max_duty_rate_per_s = 0\n", "max_duty_rate_per_s: must be > 0"),
        ("min_turn_rad = 2.0\nmax_turn_rad = 1.0\n", "min_turn_rad must be below max_turn_rad"),
    ],
)
def test_every_controller_number_is_checked(tmp_path, text, message):
    path = tmp_path / "controller.toml"
    path.write_text(text)
    with pytest.raises(ParamsError, match=message):
        load_params(MissionParams, path)
