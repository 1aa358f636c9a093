"""Locating a tape's end from the array's analog readings (controller/tape_end.py)."""

from __future__ import annotations

import math

import pytest

from linefollow_sim.controller.tape_end import TapeEndLocator

A = 0.04  # the array ahead of the axle, m


def _fall(s_m: float, end_m: float, sigma_m: float = 0.002) -> float:
    """The darkness of a Gaussian footprint passing a straight tape end at end_m."""
    return 2000.0 * 0.5 * math.erfc((s_m + A - end_m) / (sigma_m * math.sqrt(2)))


def _drive(locator: TapeEndLocator, end_m: float, heading: float = math.pi / 2) -> float:
    """Drive north at 0.4 m/s, 2 ms ticks, until the tape is lost; return where."""
    t = s = 0.0
    while True:
        dark = _fall(s, end_m)
        offset = 0.001 if dark > 300 else None
        locator.add(t, s, dark, 0.0, s, heading, offset)
        if offset is None:
            return s
        t += 0.002
        s += 0.0008


def test_the_half_level_crossing_is_the_tape_end_to_a_hundredth_of_a_millimetre():
    for end in (0.1, 0.1003, 0.2517):
        locator = TapeEndLocator()
        lost = _drive(locator, end)
        assert lost > end - A + 0.001  # the tape is lost only past its end
        x, y, speed = locator.locate(lost, A, math.pi / 2, 0.0)
        assert y == pytest.approx(end, abs=1e-5)
        assert x == pytest.approx(-0.001, abs=1e-6)  # on the line, 1 mm left of the array
        assert speed == pytest.approx(0.4, rel=1e-6)


def test_a_moving_robot_s_end_moves_back_by_its_creep():
    locator = TapeEndLocator()
    lost = _drive(locator, 0.15)
    _, y, speed = locator.locate(lost, A, math.pi / 2, 0.003)
    assert y == pytest.approx(0.15 - 0.003 * speed, abs=1e-5)


def test_standing_still_keeps_the_trace_and_too_short_a_trace_cannot_tell():
    locator = TapeEndLocator(samples=20)
    for k in range(20):
        locator.add(0.002 * k, 0.01 + 0.0005 * k, 2000.0, 0.0, 0.0, math.pi / 2, 0.0)
    for k in range(500):  # a long stop: nothing new to keep
        locator.add(0.1 + 0.002 * k, 0.02, 2000.0, 0.0, 0.0, math.pi / 2, 0.0)
    # Only the stop's first tick (it moved there) joined; the window still holds the run-up.
    kept = [v[0] for v in locator._trace]
    assert kept[-1] == pytest.approx(0.02) and kept[0] == pytest.approx(0.0105)
    assert TapeEndLocator().locate(0.1, A, math.pi / 2, 0.0) is None
