"""Bundled-maze runs the paper's follower lost at the default settings (issue 21 part 4:
every bundled maze mapped on seeds 0-15 with all three followers), each pinned to the cause
that was fixed. The harsh settings' are in tests/test_harsh_regressions.py."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.controller.mission.motion import LineAxis
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import FirmwareSpec, RunSpec
from linefollow_sim.track import load_maze

ROOT = Path(__file__).resolve().parent.parent
L = 0.04  # the array's offset ahead of the axle, m


def _arc(axis: LineAxis, kappa: float, length_m: float, s0: float = 0.0) -> float:
    """Follow an arc of curvature ``kappa`` (rad/m) perfectly for ``length_m`` from ``s0``:
    the axle on the line, heading along it; the array, L ahead, sees the line L^2 kappa / 2
    to the inside. Returns where it ends."""
    s = s0
    for k in range(round(length_m / 0.001) + 1):
        s = s0 + k * 0.001
        axis.add(s, kappa * s, 0.5 * L * L * kappa, 0.0, 0.0)
    return s


def test_the_held_direction_off_a_curve_is_the_lines_where_the_junction_is():
    # paper_fig2_curved's 24 cm radius: the window's mean lags the line under the array
    # by curvature x (skipped stretch + half the window), 14 degrees; the held direction
    # is the line's under the array where the junction begins.
    kappa = 1 / 0.24
    axis = LineAxis(window_m=0.1, sensor_offset_m=L)
    s = _arc(axis, kappa, 0.30)
    at_array = kappa * (s + L)  # the line's direction under the array
    assert at_array - axis.mean(s, 0.0) > math.radians(10.0)
    axis.hold(s, 0.0)
    assert axis.held_rad == pytest.approx(at_array, abs=math.radians(1.0))
    # The blocks start again at the junction: 12 cm of the same curve on, fewer than three
    # blocks tell of it, and the held direction is the window's mean.
    s = _arc(axis, kappa, 0.12, s0=s + 0.001)
    mean = axis.mean(s, 0.0)
    axis.hold(s, 0.0)
    assert axis.held_rad == mean


def test_a_follower_weaving_along_a_straight_line_holds_the_windows_mean():
    # A swing of +-0.1 rad every 6 cm or so turns the blocks one way and back: no curve.
    axis = LineAxis(window_m=0.1, sensor_offset_m=L)
    for k in range(301):
        s = k * 0.001
        psi = 0.1 * math.sin(s / 0.01)
        axis.add(s, psi, -0.01 * (0.1 * -math.cos(s / 0.01) + 0.1) - L * psi, 0.0, 0.0)
    mean = axis.mean(0.3, 9.0)
    axis.hold(0.3, 9.0)
    assert axis.held_rad == mean


def test_a_gentle_curve_turning_less_than_the_threshold_keeps_the_mean():
    # A 1 m radius turns the three blocks' directions by 0.1 rad (under 15 degrees): the
    # correction would be 3 degrees, within a follower's swing; the mean is held.
    axis = LineAxis(window_m=0.1, sensor_offset_m=L)
    s = _arc(axis, 1.0, 0.30)
    mean = axis.mean(s, 0.0)
    axis.hold(s, 0.0)
    assert axis.held_rad == mean


def _run(maze: str, seed: int) -> dict:
    spec = RunSpec(
        load_maze(ROOT / "mazes" / maze),
        seed=seed,
        firmware=FirmwareSpec(params=MissionParams(follower="paper")),
    )
    return build_report(simulate(spec))


@pytest.mark.parametrize("seed", [6, 11])
def test_paper_fig2_curved_paper_follower_reads_a_off_the_curve(seed):
    # Was `stuck` (39 map points): off the curve the held direction was 19-20 degrees
    # short of the line south of A, the robot crossed A askew and the way straight on
    # stayed under its outermost sensor past the probe: A read as a T, the map ran away.
    report = _run("paper_fig2_curved.toml", seed)
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"]
    a_from_the_curve = [
        j for j in report["explore"]["junctions"] if (j.get("truth") or {}).get("point") == "A"
    ]
    assert a_from_the_curve and all(j["truth"]["verdict"] == "ok" for j in a_from_the_curve)


def test_small_loop_paper_seed_15_reads_j2s_left_branch():
    # Was `stuck` (43 map points): braked for a pivot with the array on J2's near edge,
    # the crossing ended a millimetre after it began and J2 read (straight, right).
    report = _run("small_loop.toml", 15)
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"]
    j2 = [j for j in report["explore"]["junctions"] if (j.get("truth") or {}).get("point") == "J2"]
    assert j2 and all(j["truth"]["verdict"] == "ok" for j in j2)
