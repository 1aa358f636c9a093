"""The right-angle crossing's tests of a junction at other angles (``mission/skew.py``),
the map's way on dropped where the array, on the junction centre, shows none, and the
turn to an angle taking the way on the centre."""

from __future__ import annotations

import importlib
import math
import sys
from types import SimpleNamespace

import pytest

from linefollow_sim.controller.mapping import MappingNavigator
from linefollow_sim.controller.mission.angled import AngledCrossingPhase
from linefollow_sim.controller.mission.skew import at_centre, crossed_twice, skewed
from linefollow_sim.controller.navigation import arrival
from linefollow_sim.controller.vocab import LEFT, RIGHT, STRAIGHT
from linefollow_sim.controller.way_angles import WayReading
from linefollow_sim.controller_build import PURE_ENV
from tests.test_way_angles import WIDTH, _ray_distance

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
    # The history beginning inside the look-back (the follower's changes since the last
    # turn): the mask before its first change was the line followed alone.
    assert skewed(_mission(0.11), 0.10, _history([(0.091, LINE | 1), (0.10, LINE | 3)]))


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


def _fed(ways_deg: list[float], until_m: float) -> WayReading:
    """The array driven across a junction at 0.10 m (ways as in test_way_angles) up to
    ``until_m``, the tapes' ends round (the sharpest overlap a corner leaves)."""
    reading = WayReading(LATERAL, WIDTH)
    rays = [math.radians(a) for a in ways_deg] + [math.pi]
    for k in range(round(until_m / 0.001) + 1):
        s = 0.001 * k
        mask = 0
        for i, y in enumerate(LATERAL):
            if min(_ray_distance(s, y, 0.10, phi) for phi in rays) <= WIDTH / 2:
                mask |= 1 << i
        reading.add(s, mask)
    return reading


def test_the_way_on_is_told_as_late_as_the_stop_on_the_centre_allows() -> None:
    """Past a way leaving backwards (135 degrees) the last sensor off the line clears
    before the centre: 1 cm on the line arrived on still lies under the middle (a way
    on, read too soon); at the probe point, 2.35 cm past the centre, it does not."""
    m = SimpleNamespace(
        g=SimpleNamespace(lateral_offsets_m=lambda: LATERAL),
        p=SimpleNamespace(line_width_m=WIDTH, brake_lead_m=0.004),
        branch_offset_m=0.04,
    )
    phase = AngledCrossingPhase(m)
    phase.begin_s = 0.07
    assert math.radians(0) in _fed([135], 0.1005).ways(0.07)  # too soon: a way on
    phase.reading = _fed([135], 0.11)
    probe = phase.probe_s(m, 0.0)
    assert probe == pytest.approx(0.10 + 0.04 - WIDTH / 2 - 0.004 - 0.003, abs=0.002)
    phase.reading = _fed([135], probe)
    assert [math.degrees(a) for a in phase.reading.ways(0.07)] == pytest.approx([135], abs=3)
    phase.reading = _fed([0, 135], probe)
    assert len(phase.reading.ways(0.07)) == 2  # a line on is still there


def _turn_mission(rotation_rad: float) -> SimpleNamespace:
    """What TurnPhase reads of the mission: the robot turned ``rotation_rad`` left."""
    stops: list[str] = []
    return SimpleNamespace(
        axis=SimpleNamespace(held_rad=0.0, clear=lambda: None),
        p=SimpleNamespace(
            min_back_rad=2.5,
            max_back_rad=3.6,
            max_turn_rad=2.4,
            angled_ways=True,
            turn_duty=0.3,
            turn_slow_duty=0.15,
        ),
        min_turn_rad=0.5,
        navigator=None,
        reopen=None,
        odo=SimpleNamespace(distance_m=0.0, rotation_rad=rotation_rad),
        point_side_m=0.0,
        g=SimpleNamespace(sensor_offset_m=0.04, sensor_count=8),
        mid_sensor=3.5,
        go=stops.append,
        stops=stops,
    )


def _plain_turn_phase(monkeypatch) -> type:
    """TurnPhase from its plain source (what MicroPython runs; a compiled one takes only
    a Mission), the module imported before restored after the test."""
    name = "linefollow_sim.controller.mission.turning"
    monkeypatch.setenv(PURE_ENV, "1")
    monkeypatch.setattr(
        sys.modules["linefollow_sim.controller.mission"], "turning", sys.modules[name]
    )
    monkeypatch.delitem(sys.modules, name)
    module = importlib.import_module(name)
    assert module.__file__.endswith(".py")
    return module.TurnPhase


def test_a_turn_to_an_angle_takes_the_run_on_the_centre_beside_another_way(monkeypatch) -> None:
    """Turned 45 degrees towards a way read at +48 with a right-angle way 39 degrees
    beyond it: both lie under the array, the far one at its left edge (sensors 0-1), the
    one asked for on the centre (3-4). The turn to the angle takes it; a right-angle
    turn left watches the run at the edge, still coming, and turns on."""
    turn_phase = _plain_turn_phase(monkeypatch)
    mask = 1 << 0 | 1 << 1 | 1 << 3 | 1 << 4
    for way, taken in (("+48", True), (LEFT, False)):
        m = _turn_mission(0.0)
        turn = turn_phase()
        turn.begin(m, way)
        m.odo.rotation_rad = math.radians(45.0)
        turn.step(m, 0.0, 0.0, mask, None)
        assert (m.stops == ["stop"]) is taken, way
