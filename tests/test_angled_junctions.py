"""The firmware at junctions whose ways leave at other angles than right angles: a Y is
seen as a junction, its ways read by angle, and the robot turns to a target angle."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from linefollow_sim.controller.directions import absolute, opposite, relative_turn, unit
from linefollow_sim.controller.mission.turning import turned_offsets
from linefollow_sim.controller.planning import TimeModel
from linefollow_sim.controller.vocab import BACK, LEFT, RIGHT, STRAIGHT
from linefollow_sim.controller.way_angles import nearest_way, turn_window, way_angle
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.options import RunOptions, build_spec
from linefollow_sim.sim.loop import simulate

# S north to a Y junction A, its ways at 45 degrees either side; B a 45-degree corner on
# to the goal G straight north.
Y_MAZE = """
version = 2
name = "y"
start = "S"
goal = "G"
edges = [["S", "A"], ["A", "B"], ["A", "C"], ["B", "G"]]
[points]
S = [0, 0]
A = [0, 40]
B = [30, 70]
C = [-30, 70]
G = [30, 100]
"""


# The goal at the end of a 45-degree line: the end zone is crossed diagonally.
Y_GOAL_MAZE = """
version = 2
name = "y_goal"
start = "S"
goal = "B"
edges = [["S", "A"], ["A", "B"], ["A", "C"]]
[points]
S = [0, 0]
A = [0, 40]
B = [30, 70]
C = [-30, 70]
"""

# S north to A, a branch 45 degrees to the left (to C), the goal B straight on.
BRANCH_MAZE = """
version = 2
name = "branch45"
start = "S"
goal = "B"
edges = [["S", "A"], ["A", "B"], ["A", "C"]]
[points]
S = [0, 0]
A = [0, 40]
B = [0, 80]
C = [-30, 70]
"""


def _run(tmp_path_factory: pytest.TempPathFactory, text: str) -> dict:
    path = tmp_path_factory.mktemp("angled") / "maze.toml"
    path.write_text(text)
    # As `run` builds it: a maze with angled ways turns the firmware's angled reading on.
    # On the ideal drivetrain (robots/ideal.toml), where the reading was built and
    # measured: with the default one's backlash and friction the Y and the branch maze
    # are not mapped yet (docs/mapping.md, `python scripts/angled_junctions.py`).
    spec = build_spec(RunOptions(path, seed=1, robot_file=IDEAL))
    assert spec.firmware.mission_params().angled_ways
    return build_report(simulate(spec))


IDEAL = Path(__file__).resolve().parent.parent / "robots" / "ideal.toml"


@pytest.fixture(scope="module")
def y_run(tmp_path_factory: pytest.TempPathFactory) -> dict:
    return _run(tmp_path_factory, Y_MAZE)


@pytest.mark.parametrize("text", [Y_MAZE, Y_GOAL_MAZE, BRANCH_MAZE], ids=["y", "y_goal", "branch"])
def test_a_y_junction_and_a_45_degree_branch_are_mapped(
    tmp_path_factory: pytest.TempPathFactory, text: str
) -> None:
    """The default firmware (PID), ideal drivetrain: the run ends in the end zone with the
    maze's points and edges, none of them farther than 4 cm (the Y's arms and the corner
    read by angle, the end zone met along a 45-degree line read as a goal with no line
    going on)."""
    report = _run(tmp_path_factory, text)
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"], report["truth"]["problems"]
    assert report["truth"]["max_point_error_cm"] < 4.0


def test_a_y_junction_is_a_junction_with_its_two_ways_read_by_angle(y_run: dict) -> None:
    first = y_run["explore"]["junctions"][0]
    assert first["truth"]["point"] == "A"
    angles = sorted(math.degrees(way_angle(w)) for w in first["ways"])
    assert len(angles) == 2
    assert angles[0] == pytest.approx(-45.0, abs=3.0)
    assert angles[1] == pytest.approx(45.0, abs=3.0)
    assert first["truth"]["centre_error_cm"] < 2.0


def test_the_robot_turns_to_the_way_it_chose_and_follows_it_to_the_next_point(
    y_run: dict,
) -> None:
    first, second = y_run["explore"]["junctions"][:2]
    assert first["choice"] in first["ways"] and first["choice"] not in (LEFT, RIGHT)
    # The lowest Direction first (Section III): the way to the right, north-east.
    assert way_angle(first["choice"]) < 0
    assert second["truth"]["point"] == "B"
    assert second["truth"]["centre_error_cm"] < 4.0


def test_an_angle_token_turns_a_point_like_the_right_angle_ways() -> None:
    for way, deg in ((LEFT, 90), (RIGHT, -90), (BACK, 180)):
        token = ("+" if deg > 0 else "-") + str(abs(deg))
        got = turned_offsets(token, 0.03, 0.01)
        assert got == pytest.approx(turned_offsets(way, 0.03, 0.01), abs=1e-12)
    ahead, left = turned_offsets("+45", 0.02, 0.0)  # a point 2 cm ahead, turned 45 left
    assert ahead == pytest.approx(0.02 / math.sqrt(2)) and left == pytest.approx(-ahead)


def test_directions_at_any_angle_keep_the_papers_numbers_on_the_axes() -> None:
    assert absolute(2, LEFT) == 3 and type(absolute(2, LEFT)) is int
    assert absolute(2, "-45") == pytest.approx(1.5)  # north, 45 to the right: north-east
    assert absolute(1.5, "+45") == 2 and type(absolute(1.5, "+45")) is int
    assert opposite(1.5) == pytest.approx(3.5)
    assert relative_turn(2, 1.5) == "-45" and relative_turn(1.5, 3.5) == BACK
    assert relative_turn(2, 3) == LEFT
    assert unit(1.5) == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))
    assert unit(2) == (0.0, 1.0)


def test_a_way_read_again_a_degree_off_matches_within_the_tolerance() -> None:
    ways = frozenset({"+46", "-44"})
    assert nearest_way("-45", ways) == "-44"
    assert nearest_way("+10", ways, math.radians(15)) is None
    assert nearest_way(STRAIGHT, frozenset({STRAIGHT}), 0.1) == STRAIGHT


def test_turns_at_other_angles_are_charged_by_their_angle() -> None:
    model = TimeModel()
    assert model.turn_cost_s("+45") == pytest.approx(0.5 * model.turn_s[LEFT])
    assert model.turn_cost_s("-90") == pytest.approx(model.turn_s[RIGHT])
    half = 0.5 * (model.turn_s[LEFT] + model.turn_s[BACK])
    assert model.turn_cost_s("+135") == pytest.approx(half)
    assert model.turn_cost_s(LEFT) == model.turn_s[LEFT]  # the right angles as measured


def test_a_turn_to_an_angle_aims_where_the_array_meets_the_ways_line() -> None:
    """On the junction the array meets the way at its own angle; a centre 1.5 cm ahead
    (the robot stopped short) brings a 135-degree way's line 15.4 degrees nearer on a 4 cm
    array; the window is 15 degrees either side."""
    tol = math.radians(15.0)
    direction, lo, hi = turn_window("+135")
    assert direction == 1
    assert lo == pytest.approx(math.radians(135) - tol) and hi == pytest.approx(
        math.radians(135) + tol
    )
    _, lo, hi = turn_window("-135", ahead_m=0.015, side_m=0.0, offset_m=0.04)
    centre = 0.5 * (lo + hi)
    assert math.degrees(centre) == pytest.approx(
        135 - math.degrees(math.asin(0.015 * math.sin(math.radians(135)) / 0.04))
    )
    assert math.degrees(centre) == pytest.approx(119.6, abs=0.1)


def _default_robot_run(tmp_path: Path, follower: str, seed: int) -> dict:
    path = tmp_path / "y.toml"
    path.write_text(Y_MAZE)
    spec = build_spec(RunOptions(path, seed=seed, overrides=(("controller.follower", follower),)))
    return build_report(simulate(spec))


def test_a_bend_read_inside_an_edge_driven_before_is_no_point(tmp_path: Path) -> None:
    """Default robot, PID, seed 0: going up, the follower rounds the 45-degree corner B
    unseen (A to G one edge, 67 cm by the encoders); coming back it reads B as a
    junction 33 cm on. No junction can lie inside an edge driven end to end: the Point
    array names G again (no point, no edge) and the robot follows on. Before, B was taken
    for A (the edge's other end), 40 cm off."""
    report = _default_robot_run(tmp_path, "pid", 0)
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"], report["truth"]["problems"]
    assert report["truth"]["bends_rounded"] == ["B"]
    points = report["mapping"]["point"]
    assert any(a == b for a, b in zip(points, points[1:]))  # (G named again at B)


def test_a_bend_read_once_and_rounded_the_next_time_is_passed(tmp_path: Path) -> None:
    """Default robot, paper follower, seed 0: B is read as a bend on the way up and
    rounded coming back from the goal, the robot meeting A 68 cm on along an edge the map
    has at 28: the Point array gets B, listed in ``passed`` (no junction event stands for
    it), and the arrival is measured from B. Before, A met so far beyond B was taken for
    a new point, 64 cm off, and the run ended ``stuck``."""
    report = _default_robot_run(tmp_path, "paper", 0)
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"], report["truth"]["problems"]
    mapping = report["mapping"]
    assert len(mapping["passed"]) == 1
    b = mapping["point"][mapping["passed"][0]]
    assert report["truth"]["matches"][str(b)] == "B"
