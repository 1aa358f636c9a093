"""Runs lost under the harsh settings of docs/robustness.md (motor mismatch 8 %, IR noise
30 counts), each pinned to the cause that was fixed."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from linefollow_sim.controller.contract import RobotGeometry
from linefollow_sim.controller.mission import Mission, MissionParams
from linefollow_sim.controller.navigation import Navigator
from linefollow_sim.controller.vocab import BACK, LEFT, RIGHT, STRAIGHT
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


def _harsh_paper_report(maze_file: str, seed: int) -> dict:
    """The report of the paper follower's run on a bundled maze, harsh settings."""
    spec = RunSpec(
        load_maze(ROOT / "mazes" / maze_file),
        robot=_harsh_robot(),
        seed=seed,
        firmware=FirmwareSpec(params=MissionParams(follower="paper")),
    )
    return build_report(simulate(spec))


def test_comb_12cm_paper_seed_11_harsh_maps_the_maze():
    # Was `lost` at T3-D3's tape end (the blip above), 47 s in, after the end-zone probe.
    report = _harsh_paper_report("comb_12cm.toml", 11)
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"]


@pytest.mark.parametrize("seed", [6, 7])
def test_a_sagging_battery_does_not_stall_the_blind_turn(seed):
    # The blind turn out of the end zone slowed to a fixed 0.06 duty over its last
    # degrees: with the gearbox's friction on (a 0.056 deadband) and the battery 16 %
    # down, the wheels stood still and the run ended stuck. The turn now raises its
    # slowest duty while the encoders stand still, as the calibration sweep does.
    from linefollow_sim.track.formats import maze_from_mapping
    from linefollow_sim.track.generate import generate_mapping

    maze = maze_from_mapping(generate_mapping(5, 5, 0.25, seed), f"generated-{seed}.toml")
    robot = RobotParams()
    robot = dataclasses.replace(
        robot, motor=dataclasses.replace(robot.motor, battery_sag_per_min=0.4)
    )
    report = build_report(simulate(RunSpec(maze, robot=robot, seed=0)))
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"]


def test_a_crossing_begun_at_a_tapes_near_edge_lasts_half_a_tape_width():
    # The paper follower braked for a pivot with its array on a junction's near edge:
    # the grey readings there showed the right half dark, then, a millimetre of creep
    # later, the line alone, and the crossing ended before the array had crossed the
    # tape: the left branch, dark under the whole array next, was never read.
    m = Mission(G, MissionParams(), Scripted(STRAIGHT))
    nav = m.navigator
    m.go("follow")
    m.open_segment(-1)
    s = 0.5
    m.edge_s = s
    m.following.step(m, 2.0, s, 0b10110000, -0.009)  # the right half but one: a branch
    assert m.phase == "crossing"
    masks = [0b00011000] + [0xFF] * 19 + [0b00011000] * 40  # creep, the tape, the line on
    for k, mask in enumerate(masks):
        s += 0.0005 if k == 0 else 0.001
        m.edge_s = s
        m.crossing.step(m, 2.1 + 0.002 * k, s, mask, 0.0)
        if m.phase != "crossing":
            break
    assert nav.asked == [(frozenset({LEFT, RIGHT, STRAIGHT}), False)]


def test_paper_fig2_curved_paper_seed_4_harsh_reads_the_end_zone_in_the_fast_run():
    # Was `lost` in the fast run: braked for a pivot on the end zone's edge, the crossing
    # ended a millimetre after it began, and the zone's dark was read as a T (straight,
    # right) 1.5 cm in: past the plan's last point without an end zone.
    report = _harsh_paper_report("paper_fig2_curved.toml", 4)
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"]
    assert report["fast_run"]["stopped_in_end_zone"]
