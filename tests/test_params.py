"""Firmware parameters (plain-Python Params tables): checked, frozen, round-tripped."""

from __future__ import annotations

import math

import pytest

from linefollow_sim.controller.contract import RobotGeometry
from linefollow_sim.controller.follow import PidParams
from linefollow_sim.controller.mission import MissionParams


def test_every_value_is_checked_when_built():
    with pytest.raises(ValueError, match="duty: must be > 0 and <= 1, got 1.5"):
        PidParams(duty=1.5)
    with pytest.raises(ValueError, match="must be a finite number, got nan"):
        PidParams(kp_per_m=math.nan)
    with pytest.raises(ValueError, match="expected true or false"):
        PidParams(kalman=1)
    with pytest.raises(ValueError, match="follower: must be one of pid, bangbang"):
        MissionParams(follower="wobble")
    with pytest.raises(ValueError, match="unknown parameter"):
        MissionParams(speed=3)
    with pytest.raises(ValueError, match="min_turn_rad must be below max_turn_rad"):
        MissionParams(min_turn_rad=2.0, max_turn_rad=1.0)
    with pytest.raises(ValueError, match="sensor_count: expected an integer"):
        RobotGeometry(sensor_count=8.0)


def test_params_are_frozen_and_replace_makes_a_checked_copy():
    p = MissionParams()
    with pytest.raises(AttributeError, match="frozen"):
        p.follower = "bangbang"
    q = p.replace(follower="bangbang")
    assert (p.follower, q.follower) == ("pid", "bangbang")
    with pytest.raises(ValueError):
        p.replace(junction_duty=-0.1)


def test_nested_params_round_trip_through_plain_data():
    p = MissionParams(algorithm="preference", pid=PidParams(kp_per_m=20.0))
    data = p.as_dict()
    assert data["pid"]["kp_per_m"] == 20.0 and data["mapping"]["objective"] == "distance"
    assert MissionParams.from_dict(data) == p
    assert MissionParams.from_dict(data) != MissionParams()
