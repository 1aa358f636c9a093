"""The map on mazes with angled ways: the heading from the encoders where a junction was
misread, ways paired in order round a point met again, a sharp corner's overhang and a
junction read again after a turn named as the point they belong to, a turn that misses
its way choosing again, and a generated angled maze mapped in simulation."""

from __future__ import annotations

import math
from types import SimpleNamespace

import pytest

from linefollow_sim.controller.mapping import MappingNavigator
from linefollow_sim.controller.navigation import arrival
from linefollow_sim.controller.vocab import BACK, LEFT, RIGHT, STRAIGHT
from linefollow_sim.controller.way_angles import (
    absolute_value,
    agreement,
    choose_again,
    direction_value,
    match_ways,
    on_axis,
    settle_arrival,
    turn_between,
)
from linefollow_sim.evaluation.map_grading import grade_map
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.options import RunOptions, build_spec
from linefollow_sim.sim.loop import simulate
from linefollow_sim.track import load_maze
from linefollow_sim.track.generate import generate_mapping, write_maze_toml
from tests.conftest import driven_map


def _straight(s0: float, length: float, heading_rad: float, x0: float = 0.0, y0: float = 0.0):
    """An Arrival after a straight segment of ``length`` m driven along ``heading_rad``
    (odometry frame, 0 east), starting ``s0`` m into the run at (x0, y0)."""
    dx, dy = length * math.cos(heading_rad), length * math.sin(heading_rad)
    return arrival(
        x0 + dx, y0 + dy, heading_rad, s0 + length, length, False, None, dx, dy,
        heading_rad, heading_rad,
    )  # fmt: skip


def _nav(angled: bool) -> MappingNavigator:
    nav = MappingNavigator()
    nav.angled = angled
    return nav


def _corner_then_70_degrees(angled: bool) -> MappingNavigator:
    """North 0.5 m to a corner read as a right angle to the left, which the robot turns
    onto and finds running 70 degrees left of north: 0.4 m to a dead end."""
    nav = _nav(angled)
    assert nav.choose(frozenset({LEFT}), _straight(0.0, 0.5, math.pi / 2)) == LEFT
    heading = math.pi / 2 + math.radians(70.0)
    nav.choose(frozenset(), _straight(0.5, 0.4, heading, 0.0, 0.5))
    return nav


def test_a_way_misread_as_a_right_angle_is_placed_by_the_encoders_angle() -> None:
    """The map's direction for the edge is the one driven (70 degrees, not the reading's
    90) and the far point lies along it; the paper's rule (angled off) puts it due west."""
    nav = _corner_then_70_degrees(angled=True)
    d = nav.leaving[1][2]
    assert abs(math.degrees(turn_between(d, direction_value(math.radians(160.0))))) < 1.0
    x, y = nav.coordinate[2]
    assert math.hypot(x - 0.4 * math.cos(math.radians(160.0)), y - 0.5 - 0.4 * math.sin(
        math.radians(160.0)
    )) < 0.005  # fmt: skip
    plain = _corner_then_70_degrees(angled=False)
    assert plain.leaving[1][2] == 3  # west: the reading's right angle
    assert abs(plain.coordinate[2][1] - 0.5) < 1e-9


def test_a_straight_the_encoders_agree_with_keeps_the_reading_s_direction() -> None:
    """Within the heading check (here 3 degrees off) the reading's direction stands."""
    nav = _nav(True)
    nav.choose(frozenset({LEFT}), _straight(0.0, 0.5, math.pi / 2))
    nav.choose(frozenset(), _straight(0.5, 0.4, math.pi + math.radians(3.0), 0.0, 0.5))
    assert nav.leaving[1][2] == 3


def test_ways_pair_in_their_order_round_a_point_even_misread_by_45_degrees() -> None:
    # A T read once with a 45-degree way as straight on (2 for 2.5), now right.
    pairing = match_ways({1, 2, 4}, {1, 2.5, 4})
    assert pairing == {1: 1, 2.5: 2, 4: 4}
    assert match_ways({1, 2, 4}, {1, 4}) is None  # a way fewer: not paired by order
    assert match_ways({1, 2, 4}, {1.7, 2.7, 4.7}) is None  # a quarter turn round: another


def test_directions_near_an_axis_are_the_axis() -> None:
    assert on_axis(2.04) == 2 and type(on_axis(2.04)) is int  # 3.6 degrees off
    assert on_axis(4.97) == 1  # cyclic: just short of east again
    assert on_axis(0.98 + 4.0 - 4.0) == 1
    assert on_axis(2.1) == 2.1  # 9 degrees off: an angled line


def test_a_sharp_corner_s_overhang_is_no_point() -> None:
    """Read as a corner with a way on (the tapes' overlap under the middle sensors), the
    way on ends 2 cm past it: the robot turns round, the way is dropped, the point is
    named again (no new point), and the next segment is measured from the point."""
    nav = _nav(True)
    ways = frozenset({LEFT, STRAIGHT})
    assert nav.choose(ways, _straight(0.0, 0.5, math.pi / 2)) == STRAIGHT  # north, 2 < 3
    assert nav.type[1] == 2
    choice = nav.choose(frozenset(), _straight(0.5, 0.02, math.pi / 2, 0.0, 0.5))
    assert choice == BACK
    assert nav.total_points == 2 and nav.point[-2:] == [1, 1]
    assert nav.type[1] == 1 and 2 not in nav.ways[1]
    # Back past the corner (not seen again so soon after the turn) to the start: the
    # edge already driven, whose length is the segment less the overhang.
    nav.choose(frozenset(), _straight(0.52, 0.52, -math.pi / 2, 0.0, 0.52))
    assert nav.point[-1] == 0
    assert abs(nav.edges[0 * nav.stride + 1][-1] - 0.5) < 1e-9


def test_a_junction_read_again_right_after_a_turn_is_the_same_point() -> None:
    nav = _nav(True)
    assert nav.choose(frozenset({LEFT, RIGHT}), _straight(0.0, 0.5, math.pi / 2)) == RIGHT
    # 2 cm after the turn the array meets the junction's tapes again.
    again = nav.choose(frozenset({LEFT, STRAIGHT}), _straight(0.5, 0.02, 0.0, 0.0, 0.5))
    assert again == STRAIGHT
    assert nav.total_points == 2 and nav.point[-2:] == [1, 1]
    nav.choose(frozenset(), _straight(0.52, 0.38, 0.0, 0.02, 0.5))
    x, y = nav.coordinate[2]
    assert abs(x - 0.4) < 1e-6 and abs(y - 0.5) < 1e-6  # the 2 cm carried


def test_a_turn_that_misses_its_way_chooses_another() -> None:
    """The way chosen first (lowest direction) is not where the reading put it: it is
    dropped, and the navigator answers with the other way, from the heading it arrived
    with."""
    nav = _nav(True)
    first = nav.choose(frozenset({"+45", RIGHT}), _straight(0.0, 0.5, math.pi / 2))
    assert first == RIGHT  # east, 1: the lowest absolute direction
    again = choose_again(nav)
    assert again == "+45"
    assert nav.type[1] == 1 and 1 not in nav.ways[1]
    assert nav.direction == pytest.approx(2.5)


def test_grading_skips_a_point_named_again_where_no_maze_point_is(tmp_path) -> None:
    path = tmp_path / "line.toml"
    path.write_text(
        'version = 1\nname = "line"\nstart = "S"\ngoal = "B"\n'
        'edges = [["S", "A"], ["A", "B"]]\n[points]\nS = [0, 0]\nA = [0, 40]\nB = [40, 40]\n'
    )
    maze = load_maze(path)
    mapping = {
        "point": [0, 1, 1, 2],
        "coordinate": [[0.0, 0.0], [0.0, 0.4], [0.4, 0.4]],
        "adjacency": {"0": [1], "1": [0, 2], "2": [1]},
        "goal": 2,
    }
    events = [
        {"stage": "explore", "point": name} for name in ("A", None, "B")
    ]  # fmt: skip
    got = grade_map(maze, mapping, {"events": events})
    assert got["map_correct"], got["problems"]
    assert got["matches"]["1"] == "A"
    # Named again somewhere else (a different map point): still a problem.
    mapping["point"] = [0, 1, 2, 1]
    events = [{"stage": "explore", "point": name} for name in ("A", "B", None)]
    assert any("?" in p for p in grade_map(maze, mapping, {"events": events})["problems"])


def test_a_generated_angled_maze_is_mapped_on_the_default_robot(tmp_path) -> None:
    """Generated 5x5 maze seed 3 (curves 0, angles 0.5: a Y, 45-degree branches, angled
    straights), bang-bang follower, seed 0: one of the runs that map correctly
    (`python scripts/curves_mapping.py --curves 0 --angles 0.5`)."""
    path = tmp_path / "g03.toml"
    write_maze_toml(path, generate_mapping(5, 5, 0.25, 3, curves=0.0, angles=0.5))
    spec = build_spec(RunOptions(path, seed=0, overrides=(("controller.follower", "bangbang"),)))
    assert spec.firmware.mission_params().angled_ways
    report = build_report(simulate(spec))
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"], report["truth"]["problems"]


def test_a_fast_run_turns_past_a_45_degree_way_to_the_right_angle_one(tmp_path) -> None:
    """Generated angled maze 2, PID, seed 1: the fast run turns left at P3_0, whose
    +50 way lies inside the quarter turn's sweep. Taking the first line there (the +50
    one) leads to a dead end and the run ends ``lost`` (with the pass taken out); the
    turn passes that way first. (Seed 0 showed it until the reading of close splits,
    docs/mapping.md, changed that run's trajectory from its seventh point on.)"""
    path = tmp_path / "g02.toml"
    write_maze_toml(path, generate_mapping(5, 5, 0.25, 2, curves=0.0, angles=0.5))
    report = build_report(simulate(build_spec(RunOptions(path, seed=1))))
    assert report["status"] == "ok", report["reason"]
    assert report["truth"]["map_correct"], report["truth"]["problems"]
    assert "P4_2" in report["truth"]["bends_rounded"]


def _read_7_degrees_short_of_west(heading_rad: float) -> MappingNavigator:
    """North 0.5 m to a corner whose way is read 83 degrees to the left (7 short of
    west: a reading 2 degrees off after a heading 5 off), then driven along
    ``heading_rad`` 0.4 m to a dead end."""
    nav = _nav(True)
    assert nav.choose(frozenset({"+83"}), _straight(0.0, 0.5, math.pi / 2)) == "+83"
    nav.choose(frozenset(), _straight(0.5, 0.4, heading_rad, 0.0, 0.5))
    return nav


def test_a_way_read_near_an_axis_and_driven_along_it_is_the_axis() -> None:
    """Under the heading check (7 degrees) but off the axes' 5: the encoders, within 5
    degrees of west, set the way and the map's heading on the axis (else every later
    way carries the 7 degrees); the edge's far end lies due west."""
    nav = _read_7_degrees_short_of_west(math.pi)
    assert nav.leaving[1][2] == 3 and 3 in nav.ways[1]
    assert not any(abs(w - (2 + 83 / 90)) < 1e-9 for w in nav.ways[1])
    assert nav.direction == 3
    assert abs(nav.coordinate[2][1] - 0.5) < 1e-9


def test_a_way_read_at_an_angle_takes_the_encoders_direction() -> None:
    """Driven 9 degrees short of west (an angled line, no axis within 5 degrees of the
    encoders' direction) after a reading of 83: the way, the map's heading and the edge
    take the encoders' 81 degrees (a reading at an angle errs by more than they do), and
    the reading's value is no longer one of the point's ways."""
    heading = math.pi - math.radians(9.0)
    nav = _read_7_degrees_short_of_west(heading)
    driven = direction_value(heading)  # (the map frame is the odometry frame here)
    assert abs(turn_between(nav.leaving[1][2], driven)) < 1e-6
    assert abs(turn_between(nav.direction, driven)) < 1e-6
    assert not any(abs(w - (2 + 83 / 90)) < 1e-9 for w in nav.ways[1])
    x, y = nav.coordinate[2]
    assert math.hypot(x - 0.4 * math.cos(heading), y - 0.5 - 0.4 * math.sin(heading)) < 1e-6


def test_a_point_met_along_a_way_it_lacks_is_recognised_by_the_others() -> None:
    """A junction (-65, +64 off the arrival) whose way arrived along now (west, 3) the map
    dropped when a turn missed it: the other two pair, and it is the point, with the
    paper's reach (1); with another way unpaired instead it is not."""
    stored = {1.71, 4.32}
    assert agreement(stored, {1.71, 3, 4.28}, 3) == (1, 3)
    assert agreement(stored, {1.71, 3, 2.6}, 3) == (0, 3)
    assert agreement({1.71, 3, 4.32}, {1.71, 3, 4.28}, 3) == (2, 3)


def test_only_segments_along_the_axes_teach_the_odometry_frame() -> None:
    """A way read at an angle errs by a few degrees (under the heading check): the chord
    driven along it would teach the frame that error, and the encoders' direction after
    it would agree with the next misread. On an angled maze the frame learns from the
    axes' segments only; the right-angle map from every straight."""
    for angled, samples in ((True, 1), (False, 2)):
        nav = _nav(angled)
        nav.choose(frozenset({"+45"}), _straight(0.0, 0.5, math.pi / 2))
        nav.choose(frozenset(), _straight(0.5, 0.4, math.radians(139.0), 0.0, 0.5))
        assert len(nav._frames) == samples, angled


def test_a_way_misread_from_both_sides_is_asked_for_as_read_now() -> None:
    """A junction's 65-degree ways read as right angles twice, from two sides: the way
    the map holds at 3.3 is read now as "right" (2.7, 54 degrees off: over the pairing's
    25) and the one at 4.3 as "left" (0.7): each is asked for as read now, the nearest
    pairs first, not by the map's angle (a turn of 36 degrees that finds no line)."""
    ways = {1.7, 3.3, 4.3}
    nav = SimpleNamespace(direction=3.7, ways=[set(), ways], leaving={}, driven=[set(), {1.7}])
    outs = {absolute_value(3.7, w) for w in (LEFT, RIGHT)} | {1.7}  # 0.7, 2.7
    tokens = settle_arrival(nav, 1, 0, None, frozenset({LEFT, RIGHT}), outs)
    assert tokens[3.3] == RIGHT and tokens[4.3] == LEFT


def test_a_way_arrived_along_settled_onto_another_it_holds_keeps_the_count() -> None:
    """A point holding ways 1, 1.5 and 2 (two besides the one it was first met along),
    met now along 1 by the encoders and read 1.5 and 4.5: the pairing in order round
    takes 1.5 for the way arrived along, which the encoders' 1 replaces, though 1 is one
    of its ways already. The point's count of ways is what it holds: it is not left
    waiting for a way it no longer has (the next choice there asked the planner for a
    path to itself: IndexError, a firmware_error)."""
    nav = SimpleNamespace(
        direction=3, ways=[set(), {1, 1.5, 2}], leaving={}, driven=[set(), set()], type=[0, 2]
    )
    settle_arrival(nav, 1, 0, None, frozenset({"+135", "-135"}), {1, 1.5, 4.5})
    assert nav.type[1] == len(nav.ways[1]) - 1


BEND_MAZE = (
    'version = 2\nname = "bend"\nstart = "S"\ngoal = "G"\n'
    'edges = [["S", "A"], ["A", "B"], ["B", "G"], ["A", "C"]]\n'
    "[points]\nS = [0, 0]\nA = [0, 40]\nB = [{bx}, {by}]\nG = [{gx}, {gy}]\nC = [-30, 40]\n"
)


def test_a_bend_the_follower_rounded_is_part_of_its_edge(tmp_path) -> None:
    """B bends the line 45 degrees on to G: a map that never stopped at B (A to G in one
    edge) is the maze's, the bend named in ``bends_rounded``; a map that read B is too."""
    bx, by = 0, 80
    path = tmp_path / "bend.toml"
    path.write_text(BEND_MAZE.format(bx=bx, by=by, gx=30, gy=110))
    maze = load_maze(path)
    from linefollow_sim.evaluation.map_grading import bends

    assert bends(maze) == ["B"]  # (A is a T: not a bend; S and G are ends)
    xy = {"S": (0, 0), "A": (0, 40), "B": (bx, by), "G": (30, 110), "C": (-30, 40)}
    rounded = driven_map(
        ["S", "A", "C", "G"], ["S", "A", "C", "A", "G"], xy, ["S", "A", "G"]
    )  # fmt: skip
    got = grade_map(maze, *rounded)
    assert got["map_correct"] and got["path_optimal"], got["problems"]
    assert got["bends_rounded"] == ["B"]
    assert got["plan_true_length_cm"] == pytest.approx(40 + 40 + 30 * 2**0.5, abs=1e-3)
    held = driven_map(
        ["S", "A", "C", "B", "G"], ["S", "A", "C", "A", "B", "G"], xy, ["S", "A", "B", "G"]
    )  # fmt: skip
    got = grade_map(maze, *held)
    assert got["map_correct"] and got["bends_rounded"] == [], got["problems"]


def test_a_right_angle_corner_left_off_the_map_is_still_missing(tmp_path) -> None:
    """The same maze with B a right-angle corner (G due east of it): a map without B is
    not the maze's (the paper's firmware reads every right-angle turn)."""
    path = tmp_path / "corner.toml"
    path.write_text(BEND_MAZE.format(bx=0, by=80, gx=40, gy=80))
    maze = load_maze(path)
    xy = {"S": (0, 0), "A": (0, 40), "G": (40, 80), "C": (-30, 40)}
    mapping, grading = driven_map(
        ["S", "A", "C", "G"], ["S", "A", "C", "A", "G"], xy, ["S", "A", "G"]
    )  # fmt: skip
    got = grade_map(maze, mapping, grading)
    assert not got["map_correct"]
    assert "maze points not on the map: B" in got["problems"]
    assert got["bends_rounded"] == []


def test_a_quarter_turn_takes_a_line_only_past_the_angled_ways_in_its_sweep() -> None:
    """Turning left at a point read "left" and "+48", the +48 line reaches the array's
    centre first: the turn takes a line only 15 degrees past it (and never within 25 of
    its target); ways outside the sweep, or on the other side, leave it as it was."""
    from linefollow_sim.controller.way_angles import past_angled_ways

    m45 = math.radians(45.0)
    deg = math.degrees
    assert deg(past_angled_ways(LEFT, frozenset({LEFT, "+48"}), m45)) == pytest.approx(63.0)
    assert deg(past_angled_ways(RIGHT, frozenset({RIGHT, "-62"}), m45)) == pytest.approx(65.0)
    assert past_angled_ways(LEFT, frozenset({LEFT, "-48"}), m45) == m45  # the other side
    assert past_angled_ways(LEFT, frozenset({LEFT, "+120"}), m45) == m45  # past the target
    assert past_angled_ways(LEFT, frozenset({LEFT, STRAIGHT}), m45) == m45
    assert past_angled_ways(LEFT, frozenset({"+20"}), m45) == m45  # (35: under the least)
    back = past_angled_ways(BACK, frozenset({"+150"}), math.radians(150.0))
    assert deg(back) == pytest.approx(155.0)


def _round_the_square(angled: bool, ways_again: frozenset) -> MappingNavigator:
    """North 0.5 m to P1, read a T (on, right); east, north, west round a 0.4 m square by
    its three corners, and south 0.4 m back onto P1 along a new edge, reading
    ``ways_again`` there."""
    nav = _nav(angled)
    assert nav.choose(frozenset({STRAIGHT, RIGHT}), _straight(0.0, 0.5, math.pi / 2)) == RIGHT
    s, x, y = 0.5, 0.0, 0.5
    for heading in (0.0, math.pi / 2, math.pi):
        assert nav.choose(frozenset({LEFT}), _straight(s, 0.4, heading, x, y)) == LEFT
        s, x, y = s + 0.4, x + 0.4 * math.cos(heading), y + 0.4 * math.sin(heading)
    nav.choose(ways_again, _straight(s, 0.4, -math.pi / 2, x, y))
    return nav


def test_a_known_point_met_again_with_its_ways_misread_is_that_point_on_an_angled_maze() -> None:
    """Back on P1 from the north, its ways read as a lone right turn (they are left and
    straight on): on an angled maze, where such misreads happen, a point this near (no
    other maze point can lie within half the least separation, 6 cm) is P1; on a
    right-angle maze the ways must agree, as before."""
    nav = _round_the_square(True, frozenset({RIGHT}))
    assert nav.point[-1] == 1 and nav.total_points == 5
    plain = _round_the_square(False, frozenset({RIGHT}))
    assert plain.point[-1] == 5  # a new point
    read_right = _round_the_square(False, frozenset({LEFT, STRAIGHT}))
    assert read_right.point[-1] == 1


def test_an_angled_run_is_the_same_whatever_the_process_s_string_hash(tmp_path) -> None:
    """Generated angled maze 7, bang-bang, seed 0, in two processes whose string hashes
    differ (PYTHONHASHSEED): the same report (wall clock aside). A set of way tokens
    iterates in its process's hash order; a choice that hung on it (a tie between "left"
    and "right", both a right angle off straight on) went one way or the other."""
    import json
    import os
    import subprocess
    import sys

    path = tmp_path / "g07.toml"
    write_maze_toml(path, generate_mapping(5, 5, 0.25, 7, curves=0.0, angles=0.5))
    reports = []
    for hash_seed in ("1", "2"):
        out = tmp_path / f"out{hash_seed}"
        env = {**os.environ, "PYTHONHASHSEED": hash_seed}
        cmd = [sys.executable, "-m", "linefollow_sim", "run", str(path), "--seed", "0"]
        cmd += ["--set", "controller.follower=bangbang", "--no-png", "--quiet", "--out", str(out)]
        subprocess.run(cmd, env=env, check=False, capture_output=True)
        report = json.loads((out / "report.json").read_text())
        report.pop("wall_time_s")
        reports.append(report)
    assert reports[0] == reports[1]


def test_a_point_passed_unseen_must_be_a_bend(tmp_path) -> None:
    """The firmware's ``passed`` names Point-array entries no event stands for (a bend it
    read once, rounded the next time); one that is no bend (here the T junction A) is a
    problem, not a skipped event."""
    path = tmp_path / "bend.toml"
    path.write_text(BEND_MAZE.format(bx=0, by=80, gx=30, gy=110))
    maze = load_maze(path)
    xy = {"S": (0, 0), "A": (0, 40), "B": (0, 80), "G": (30, 110), "C": (-30, 40)}
    names = ["S", "A", "B", "G", "C"]
    order = ["S", "A", "B", "G", "B", "A", "C"]
    for index, name in ((4, "B"), (5, "A")):
        mapping, grading = driven_map(names, order, xy, ["S", "A", "B", "G"])
        mapping["passed"] = [index]  # that entry's event dropped: none stood for it
        del grading["events"][index - 1]
        got = grade_map(maze, mapping, grading)
        if name == "B":
            assert got["map_correct"], got["problems"]
        else:
            assert "passed unseen but not bends: A" in got["problems"]


def test_a_fast_run_takes_a_right_angle_way_read_within_15_degrees_of_the_planned_turn() -> None:
    """Generated angled maze 18, bang-bang: the fast run's way on at P1_1 was measured 6
    degrees left of straight on, and read now as straight on (beside two other ways). Sent
    as "+6", the turn's search took the diagonal line to P0_0 and the run ended ``lost``.
    On the fast run every way was driven and no two ways of a point lie within twice 15
    degrees: the way read within 15 degrees is the one planned. Exploring, the measured
    angle's token stands (the right-angle way only within 5 degrees)."""
    from linefollow_sim.controller.way_angles import leave_token

    nav = _nav(True)
    way = direction_value(math.radians(96.0))  # 6 degrees left of north
    nav.ways[0] = {way, 4}
    nav.driven[0] = {way}
    nav._now = frozenset({LEFT, STRAIGHT, RIGHT})
    nav._plan = [0, 1]
    assert leave_token(nav, 0, way) == STRAIGHT
    nav.direction, nav._plan = 2, None
    assert leave_token(nav, 0, way) == "+6"


def test_a_fast_run_takes_the_way_read_now_that_pairs_with_the_planned_one() -> None:
    """Generated angled maze 27, PID, both seeds: the fast run's way at P2_1 was held 41
    degrees off the way read now (-90 against -49; the map was graded correct: it places
    points, not angles). Sent by the map's angle, the turn took another line and the run
    ended ``lost``. Where no way read lies within 15 degrees of the map's, the point's
    ways and those read now pair in order round it: the planned way is the one read in
    its place. A way read within 15 degrees keeps the map's measured angle (the turn
    finds the line near it); exploring, the map's angle stands."""
    from linefollow_sim.controller.way_angles import leave_token

    nav = _nav(True)
    way = direction_value(math.radians(90.0 + 62.0))  # held 62 degrees left of north
    nav.ways[0] = {way, 4}
    nav.driven[0] = {way, 4}
    nav._now = frozenset({"+109"})  # the one way read now besides the way back
    nav._plan = [0, 1]
    assert leave_token(nav, 0, way) == "+109"
    nav.direction, nav._now = 2, frozenset({"+70"})  # within 15: the map's angle, measured
    assert leave_token(nav, 0, way) == "+62"
    nav.direction, nav._now = 2, frozenset({"-109"})  # on the other side: no pairing
    assert leave_token(nav, 0, way) == "+62"
    nav.direction, nav._now, nav._plan = 2, frozenset({"+109"}), None
    assert leave_token(nav, 0, way) == "+62"
