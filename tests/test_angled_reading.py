"""The right-angle crossing's tests of a junction at other angles (``mission/skew.py``)
and the map's way on dropped where the array, on the junction centre, shows none."""

from __future__ import annotations

import math
from types import SimpleNamespace

from linefollow_sim.controller.mapping import MappingNavigator
from linefollow_sim.controller.mission.skew import at_centre, crossed_twice, skewed
from linefollow_sim.controller.navigation import arrival
from linefollow_sim.controller.vocab import RIGHT, STRAIGHT

PITCH = 0.009525  # the QTR-8A's
LATERAL = tuple((3.5 - i) * PITCH for i in range(8))  # sensor 0 leftmost
LINE = 0 | 1 << 3 | 1 << 4  # the line followed, under the middle pair


def _mission(edge_s: float = 0.2, navigator: object = None) -> SimpleNamespace:
    return SimpleNamespace(
        g=SimpleNamespace(sensor_count=8, lateral_offsets_m=lambda: LATERAL, sensor_x_m=()),
        axis=SimpleNamespace(held_rad=0.0),
        p=SimpleNamespace(line_width_m=0.019),
        edge_s=edge_s,
        navigator=navigator,
    )


def _history(rows: list[tuple[float, int]]) -> list[tuple[float, int, float]]:
    return [(s, mask, 0.0) for s, mask in rows]


def test_an_outer_sensor_crossing_two_tapes_is_two_ways_on_one_side() -> None:
    """Sensor 0 dark, light for 5 mm, dark again: two tapes (a 45-degree way beside a
    right-angle one); a single tape, or a 1 mm flicker, is not."""
    two = _history([(0.09, LINE), (0.10, LINE | 1), (0.119, LINE | 2), (0.124, LINE | 3)])
    assert crossed_twice(_mission(), 0.10, two, 0)
    one = _history([(0.09, LINE), (0.10, LINE | 1), (0.119, LINE)])
    assert not crossed_twice(_mission(), 0.10, one, 0)
    flicker = _history([(0.10, LINE | 1), (0.119, LINE), (0.1195, LINE | 1), (0.121, LINE)])
    assert not crossed_twice(_mission(), 0.10, flicker, 0)


def test_a_way_leaving_backwards_is_askew_though_it_reached_the_array_early() -> None:
    """A way at 135 degrees reaches the outermost sensor first, its neighbour 9 mm later
    (before the crossing began, the mask unchanged since long before the look-back):
    askew. The line followed drifting under the inner one first is not read."""
    back = _history([(0.0, LINE), (0.091, LINE | 1), (0.10, LINE | 3)])
    assert skewed(_mission(0.11), 0.10, back)
    drift = _history([(0.0, LINE), (0.05, LINE | 2), (0.10, LINE | 3)])
    assert not skewed(_mission(0.11), 0.10, drift)


def _at_corner(ways: frozenset) -> MappingNavigator:
    """North 0.5 m to a point read with ``ways``."""
    nav = MappingNavigator()
    nav.angled = True
    north = math.pi / 2
    at = arrival(0.0, 0.5, north, 0.5, 0.5, False, None, 0.0, 0.5, north, north)
    assert nav.choose(ways, at) == RIGHT
    return nav


def test_no_tape_straight_on_at_the_centre_drops_the_way_on() -> None:
    """A corner read with a way on (a sharp corner's overlap): on its centre the array,
    4 cm on, shows no tape near the middle, and the map drops the way straight on."""
    nav = _at_corner(frozenset({RIGHT, STRAIGHT}))
    assert nav.type[1] == 2 and 2 in nav.ways[1]
    at_centre(_mission(navigator=nav), 0)
    assert nav.type[1] == 1 and 2 not in nav.ways[1] and 1 in nav.ways[1]


def test_tape_straight_on_at_the_centre_keeps_the_way_on() -> None:
    nav = _at_corner(frozenset({RIGHT, STRAIGHT}))
    at_centre(_mission(navigator=nav), LINE)
    assert nav.type[1] == 2 and 2 in nav.ways[1]
