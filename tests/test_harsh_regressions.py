"""Runs lost under the harsh settings of docs/robustness.md (motor mismatch 8 %, IR noise
30 counts), each pinned to the cause that was fixed."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from linefollow_sim.controller.contract import RobotGeometry
from linefollow_sim.controller.mission import Mission, MissionParams
from linefollow_sim.controller.navigation import Navigator
from linefollow_sim.controller.vocab import BACK
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.robot.params import RobotParams
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import FirmwareSpec, RunSpec
from linefollow_sim.track import load_maze

ROOT = Path(__file__).resolve().parent.parent
G = RobotGeometry()


class Scripted(Navigator):
    name = "scripted"

    def __init__(self, *answers: str) -> None:
        self.answers = list(answers)
        self.asked: list = []

    def choose(self, ways, at):
        self.asked.append((ways, at.goal))
        return self.answers.pop(0)


def test_one_outer_sensor_reading_amid_a_tape_end_gap_is_no_line_lost_sideways():
    # Past a tape's end, noise put the outermost sensor over the presence threshold for
    # one tick: that reading (3.3 cm off centre) was taken for the line leaving sideways,
    # and the robot turned 90 degrees towards it and was lost, instead of a dead end.
    m = Mission(G, MissionParams(), Scripted(BACK))
    nav = m.navigator
    m.go("follow")
    m.open_segment(-1)
    s = 0.40
    m.edge_s = s
    m.following.step(m, 1.0, s, 0b00011000, 0.0)  # the line, centred
    for k in range(40):  # the tape is gone from s = 0.40 on; one blip at k = 10
        s += 0.001
        m.edge_s = s
        blip = k == 10
        m.following.step(m, 1.1 + k * 0.002, s, 0, 0.0333 if blip else None)
        if m.phase != "follow":
            break
    assert m.following.search_rad is None
    assert nav.asked == [(frozenset(), False)]  # a dead end, decided
    assert m.phase == "stop" and m.stopping.pending == BACK
    # where the tape first ended, not where the blip was
    expected = 0.401 - s + G.sensor_offset_m - 0.019 / 2
    assert m.junctions[-1].ahead_m == pytest.approx(expected, abs=1e-9)


def _harsh_robot() -> RobotParams:
    r = RobotParams()
    motor = dataclasses.replace(r.motor, speed_mismatch=0.08)
    return dataclasses.replace(r, motor=motor, ir=dataclasses.replace(r.ir, noise_counts=30.0))


def test_comb_12cm_paper_seed_11_harsh_maps_the_maze():
    # Was `lost` at T3-D3's tape end (the blip above), 47 s in, after the end-zone probe.
    maze = load_maze(ROOT / "mazes" / "comb_12cm.toml")
    spec = RunSpec(
        maze,
        robot=_harsh_robot(),
        seed=11,
        firmware=FirmwareSpec(params=MissionParams(follower="paper")),
    )
    report = build_report(simulate(spec))
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"]


def _crossing_after(m: Mission, rad_per_m: float) -> float:
    """Follow 25 cm of line turning ``rad_per_m`` (the robot on it, centred), then begin a
    crossing at its end; the direction the crossing holds."""
    s = 0.0
    while s < 0.25:
        m.axis.add(s, rad_per_m * s, 0.0, 0.0, 0.0)
        s += 0.002
    m.edge_s = s
    m.crossing.begin(m, 1.0, s)
    return m.axis.held_rad


def test_a_crossing_off_a_curve_holds_the_curves_direction_at_the_junction_not_its_mean():
    # paper_fig2_curved seed 3: the curve runs into A, and the window's mean heading lags
    # the line there by half the window's turning: the robot crossed 20 degrees askew and
    # missed the way straight on.
    m = Mission(G, MissionParams(), Scripted())
    rate = 3.0  # rad/m: 17 degrees over the 10 cm window
    held = _crossing_after(m, rate)
    # the line's direction under the array (a sensor offset ahead of the axle) at 25 cm,
    # where the crossing began; the window's mean alone says 0.69
    assert held == pytest.approx(rate * (0.25 + G.sensor_offset_m), abs=0.01)
    m = Mission(G, MissionParams(), Scripted())
    assert _crossing_after(m, 0.0) == pytest.approx(0.0, abs=1e-12)  # a straight: the mean


def test_paper_fig2_curved_paper_seed_3_harsh_maps_the_maze():
    # Was `stuck`: A's cross read as a T off the curve (above), the loop never closed.
    maze = load_maze(ROOT / "mazes" / "paper_fig2_curved.toml")
    spec = RunSpec(
        maze,
        robot=_harsh_robot(),
        seed=3,
        firmware=FirmwareSpec(params=MissionParams(follower="paper")),
    )
    report = build_report(simulate(spec))
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"]
