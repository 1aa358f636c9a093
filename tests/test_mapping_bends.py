"""Mapping beyond right angles: S-bends and curves placed by their dead-reckoned
displacement, the firmware's own point budget, a pass-through goal."""

from __future__ import annotations

import math

import pytest

from linefollow_sim.controller.mapping import MappingNavigator, MappingParams
from linefollow_sim.controller.navigation import arrival
from linefollow_sim.controller.vocab import GOAL_NOT_FOUND, STOP_HERE, STRAIGHT
from linefollow_sim.errors import MazeFormatError
from linefollow_sim.track import load_maze
from linefollow_sim.track.generate import generate
from tests.conftest import report_builtin

# A loop whose east side is an S-bend: A to D steps 15 cm east over 100 cm north, no net
# turn. Placed along its axis (the paper's rule), D lands 15 cm west of where it is, and
# the loop never closes.
S_BEND = """
version = 2
name = "s-bend"
start = "S"
goal = "F"
edges = [["S", "A"], ["A", "B"], ["D", "F"], ["B", "G"], ["G", "D"]]
curves = [["A", "D", "north", "north"]]

[points]
S = [0, 0]
A = [0, 40]
B = [-40, 40]
D = [15, 140]
F = [15, 180]
G = [-40, 140]
"""

# The goal F in the middle of the line A-C: the robot crosses its end zone, maps it as one
# point with a way straight on, and closes the loop beyond it.
PASS_THROUGH = """
name = "pass-through"
start = "S"
goal = "F"
edges = [["S", "A"], ["A", "B"], ["A", "F"], ["F", "C"], ["C", "D"], ["B", "D"]]

[points]
S = [0, 0]
A = [0, 40]
B = [-50, 40]
F = [0, 80]
C = [0, 120]
D = [-50, 120]
"""


def _mapped(report: dict, worst_cm: float = 3.0) -> None:
    assert report["status"] == "ok", report["reason"]
    truth = report["truth"]
    assert truth["map_correct"], truth["problems"]
    assert truth["path_optimal"]
    assert truth["max_point_error_cm"] < worst_cm


@pytest.mark.parametrize("follower", ["pid", "bangbang", "paper"])
def test_an_s_bend_is_placed_by_its_displacement(write_maze, follower):
    maze = load_maze(write_maze(S_BEND))
    report = report_builtin(maze, 0, follower=follower)
    _mapped(report)
    ids = {v: int(k) for k, v in report["truth"]["matches"].items()}
    # The S-bend is a curved edge of the map, its far end 15 cm to the side.
    a, d = sorted((ids["A"], ids["D"]))
    x_a, _ = report["mapping"]["coordinate"][a]
    x_d, _ = report["mapping"]["coordinate"][d]
    assert abs(abs(x_d - x_a) - 0.15) < 0.03


def test_a_straight_segment_a_few_cm_to_the_side_keeps_the_papers_rule():
    """The threshold: 6 cm (and 6 % of the length) to the side. Below it, a segment is a
    straight along its absolute direction, whatever the odometry's displacement says."""

    def after_a_straight(dx_m: float, dy_m: float) -> tuple:
        nav = MappingNavigator()
        # A straight 50 cm north teaches the frame (odometry and map agree).
        nav._arrive(frozenset({STRAIGHT}), arrival(0, 0, 0, 0.5, 0.5, False, None, 0.0, 0.5))
        at = arrival(0, 0, 0, 1.5, 1.0, False, None, dx_m, dy_m)
        n = nav._arrive(frozenset({"left"}), at)
        return nav.coordinate[n], bool(nav.curved)

    # Driving on north 1 m, the odometry drifted 4 cm east: a straight, the paper's rule.
    assert after_a_straight(0.04, 1.0) == ((0.0, 1.5), False)
    coord, curved = after_a_straight(0.12, 0.99)  # 12 cm: an S-bend, by its displacement
    assert coord == pytest.approx((0.12, 1.49)) and curved
    # Without a straight before it (no frame learned), the paper's rule whatever the step.
    nav = MappingNavigator()
    n = nav._arrive(frozenset({"left"}), arrival(0, 0, 0, 1.0, 1.0, False, None, 0.12, 0.99))
    assert nav.coordinate[n] == (0.0, 1.0)


def test_generated_mazes_with_curves_and_s_bends_are_mapped():
    """One generated maze with curves and S-bends, each follower (scripts/curves_mapping.py
    measures many)."""
    maze = generate(5, 5, 0.25, 3, curves=0.5)
    kinds = {leave == arrive for leave, arrive in maze.curves.values()}
    assert kinds == {True, False}  # both S-bends and rounded corners
    for follower in ("pid", "bangbang", "paper"):
        # The paper's follower stops and rotates at every correction, and each reversal
        # takes up the gearbox's backlash (on by default): its worst point on this maze is
        # 5.3 cm on the default robot, 1.6 cm on robots/ideal.toml; the others' 1.2-1.3.
        worst = 6.0 if follower == "paper" else 3.0
        _mapped(report_builtin(maze, 0, follower=follower), worst)


def _chain_run(nav: MappingNavigator, points: int) -> str:
    """Drive ``nav`` north along a comb of T junctions 20 cm apart (perfect sensing)."""
    for k in range(points):
        at = arrival(0.0, 0.2 * (k + 1), 0.0, 0.2 * (k + 1), 0.2, False)
        choice = nav.choose(frozenset({STRAIGHT, "right"}), at)
        if choice == STOP_HERE:
            return choice
    return ""


def test_the_firmware_stops_at_its_point_budget_and_says_so():
    nav = MappingNavigator(MappingParams(max_points=5))
    assert _chain_run(nav, 10) == STOP_HERE
    assert nav.total_points == 5
    assert nav.failure == GOAL_NOT_FOUND
    assert "budget of 5 points" in nav.failure_reason
    roomy = MappingNavigator(MappingParams(max_points=50))
    assert _chain_run(roomy, 10) == "" and not roomy.failure


def test_the_point_budget_ends_a_simulated_run_goal_not_found():
    from linefollow_sim.track.generate import generate as gen

    maze = gen(4, 4, 0.2, 1)
    report = report_builtin(maze, 0, mapping=MappingParams(max_points=4))
    assert report["status"] == GOAL_NOT_FOUND
    assert "mapping.max_points" in report["reason"]


@pytest.mark.parametrize("follower", ["pid", "bangbang", "paper"])
def test_a_pass_through_goal_is_one_map_point(write_maze, follower):
    maze = load_maze(write_maze(PASS_THROUGH))
    report = report_builtin(maze, 0, follower=follower)
    _mapped(report)
    assert report["fast_run"]["goal_reached"]
    ids = {v: int(k) for k, v in report["truth"]["matches"].items()}
    goal = ids["F"]
    assert report["mapping"]["goal"] == goal
    assert report["mapping"]["type"][goal] == 1  # a way in and a way straight on
    names = [report["truth"]["matches"][str(p)] for p in report["explore"]["points"]]
    i = names.index("F")
    assert {names[i - 1], names[i + 1]} == {"A", "C"}  # driven through, not turned at


def test_pass_through_goal_rules(write_maze):
    load_maze(write_maze(PASS_THROUGH))
    # Too close to the next point: half the 12 cm zone and a 12 cm edge, 18 cm.
    short = PASS_THROUGH.replace("C = [0, 120]", "C = [0, 96]").replace(
        "D = [-50, 120]", "D = [-50, 96]"
    )
    with pytest.raises(MazeFormatError, match="pass-through goal's edges must be at least 18"):
        load_maze(write_maze(short))
    # Two edges at a right angle: no pass-through.
    corner = PASS_THROUGH.replace("C = [0, 120]", "C = [40, 80]").replace(
        "D = [-50, 120]", "D = [40, 140]"
    )
    corner = corner.replace('["B", "D"]', '["B", "E"], ["E", "D"]') + "E = [-50, 140]\n"
    with pytest.raises(MazeFormatError, match="goal point 'F' has two edges at an angle"):
        load_maze(write_maze(corner))


def test_an_s_bends_frame_and_the_heading_after_it():
    """Through an S-bend the heading stays the one it left along (no quarter turn), and
    the bend teaches no frame (its chord is off the axis)."""
    nav = MappingNavigator()
    at = arrival(0, 0, 0, 0.5, 0.5, False, None, 0.0, 0.5)
    nav.choose(frozenset({STRAIGHT, "left"}), at)  # a straight 50 cm north: one frame
    frames = len(nav._frames)
    step = arrival(0, 0, 0, 1.5, 1.0, False, None, 0.15, 0.99, math.pi / 2, math.pi / 2)
    nav.choose(frozenset({STRAIGHT, "left"}), step)
    assert nav.coordinate[2] == pytest.approx((0.15, 1.49))
    assert nav.ways[2] == {2, 3, 4}  # arrived heading north: straight on is north
    assert len(nav._frames) == frames
