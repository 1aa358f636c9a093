"""Navigators on synthetic junction sequences: Section II sums, hand rule and its reduction."""

from __future__ import annotations

import math

import pytest

from linefollow_sim.controller.directions import heading_axis
from linefollow_sim.controller.hand_rule import HandRuleNavigator, LoopGuard
from linefollow_sim.controller.navigation import Arrival, arrival
from linefollow_sim.controller.preference import PreferenceNavigator, reduce_direction
from linefollow_sim.controller.vocab import GOAL_NOT_FOUND, OUTSIDE_CLASS

L, S, R, B = "left", "straight", "right", "back"
BACK_WAY = B


def _at(i: int, heading: float = math.pi / 2) -> Arrival:
    """A distinct place for every event (so the loop guard stays quiet): segments of
    growing length never bring the robot back to a point it passed."""
    return arrival(float(i), 0.0, heading, float(i), 0.5 + 0.37 * i)


def _drive(nav, sequence):
    """Feed (ways, expected choice) pairs; return the choices."""
    out = []
    for i, (ways, expected) in enumerate(sequence):
        choice = nav.choose(frozenset(ways), _at(i))
        assert choice == expected, (i, ways, choice)
        out.append(choice)
    return out


def test_reduce_direction():
    assert [reduce_direction(v) for v in (1, 2, 3, 4, 5, 6, 8, 12)] == [1, 2, 3, 4, 1, 2, 4, 4]


def test_paper_fig1_right_front_left_down_gives_3_1_1():
    nav = PreferenceNavigator("right")
    _drive(
        nav,
        [
            ({L, R}, R),  # A: right (1) to the dead end
            ((), B),  # dead end: turn round, counter back to 0
            ({L, S}, S),  # A again heading west: front (2); A holds 1 + 2 = 3
            ({S, R}, R),  # B: right (1)
            ({S, R}, R),  # C: right (1) to the end point
        ],
    )
    assert nav.solved() == [3, 1, 1]
    assert nav.report()["sequence"] == "Right-Front-Left-Down"
    nav.start_fast_run()
    # The fast run meets A, B, C only: left, right, right.
    assert [
        nav.choose(frozenset(w), _at(10 + i)) for i, w in enumerate([{L, R}, {S, R}, {S, R}])
    ] == [
        L,
        R,
        R,
    ]
    assert nav.failure == ""


def test_corners_are_not_junctions():
    nav = PreferenceNavigator("left")
    assert nav.choose(frozenset({R}), _at(0)) == R
    assert nav.counter == 0 and nav.array == []


def test_a_junction_that_leads_nowhere_pops_its_level():
    # P (level 1) -> J (level 2) whose two branches are dead ends -> back to P -> on.
    nav = PreferenceNavigator("left")
    _drive(
        nav,
        [
            ({L, S}, L),  # P: left (3)
            ({L, R}, L),  # J: left (3)
            ((), B),
            ({S, R}, S),  # J from the west branch: front (2): 3 + 2 = 5 -> right (1)
            ((), B),
            ({L, S}, L),  # J from the east branch: left (3): 8 -> 4 = back: pop
            ({L, S}, L),  # P from J's side, heading back east: left (3): 3 + 3 = 6 -> 2
        ],
    )
    assert nav.solved() == [2]  # at P: straight on
    assert nav.array == [6, 0]  # J's level was cleared for the next junction at depth 2


def test_back_below_the_start_is_no_goal_found():
    """Every branch explored back to the start, no end zone on the way."""
    nav = PreferenceNavigator("left")
    nav.choose(frozenset(), _at(0))
    assert nav.failure == GOAL_NOT_FOUND


def _seg(length_m: float) -> Arrival:
    return arrival(0.0, 0.0, 0.0, 0.0, length_m)


def test_loop_guard_trips_on_same_point_same_heading():
    """Round a 0.5 m square loop: the start corner comes again in the same heading."""
    guard = LoopGuard(tolerance_m=0.05)
    guard.arrive(_seg(0.5))  # north to the first corner
    assert not guard.repeated()
    for _ in range(3):  # right, three more sides of the square
        guard.turned(R)
        guard.arrive(_seg(0.5))
        assert not guard.repeated()
    guard.turned(R)
    guard.arrive(_seg(0.51))  # round again: 1 cm of length error, same heading
    assert guard.repeated()
    assert heading_axis(0.0) == 1 and heading_axis(math.pi / 2) == 2
    assert heading_axis(-math.pi / 2) == 4 and heading_axis(3.1) == 3


def test_loop_guard_tells_headings_apart_and_ignores_the_encoder_heading():
    guard = LoopGuard(tolerance_m=0.05)
    guard.arrive(_seg(0.5))
    assert not guard.repeated()
    guard.turned(BACK_WAY)  # a dead end beyond: back through the same point, heading south
    guard.arrive(_seg(0.0))
    assert not guard.repeated()
    # The arrival's own (drifting) heading and position play no part.
    guard.arrive(arrival(9.0, 9.0, 2.0, 99.0, 0.0))
    assert guard.repeated()


def test_preference_stops_on_a_loop():
    nav = PreferenceNavigator("left")
    nav.choose(frozenset({L, R}), _seg(0.5))  # left: west
    for _ in range(3):  # corners, each turning left, round a square back to the junction
        nav.choose(frozenset({L}), _seg(0.5))
    nav.choose(frozenset({L, R}), _seg(0.5))  # arriving heading north again
    assert nav.failure == OUTSIDE_CLASS


@pytest.mark.parametrize(
    ("turns", "reduced"),
    [
        ("LBR", "B"),
        ("LBS", "R"),
        ("RBL", "B"),
        ("SBL", "R"),
        ("SBS", "B"),
        ("LBL", "S"),
        ("SLBLR", "SSR"),  # the reduction cascades as the path grows
        ("LSRBLL", "LR"),  # RBL -> B, then SBL -> R
    ],
)
def test_hand_rule_path_reduction(turns, reduced):
    letters = {"L": L, "S": S, "R": R, "B": B}
    nav = HandRuleNavigator("left")
    for t in turns:
        nav._push(letters[t])
    assert nav.report()["path"] == reduced


def test_hand_rule_explores_left_first_and_replays_the_reduced_path():
    nav = HandRuleNavigator("left")
    _drive(nav, [({L, R}, L), ((), B), ({L, S}, L), ({R}, R)])
    assert nav.report() == {"explored": "LBL", "path": "S"}  # the corner is not recorded
    nav.start_fast_run()
    assert nav.choose(frozenset({L, R, S}), _at(9)) == S
    assert nav.choose(frozenset({R}), _at(10)) == R  # corners are followed
