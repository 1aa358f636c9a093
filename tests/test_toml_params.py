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
