"""Reading a junction's ways at any angle from the array's dark stretches, and Section
III's Direction values for ways at any angle."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest

from linefollow_sim.controller.way_angles import (
    WayReading,
    direction_value,
    same_direction,
    turn_between,
    value_angle,
)
from linefollow_sim.robot.ir_array import IRArray
from linefollow_sim.robot.params import IRArrayParams
from linefollow_sim.track.formats import maze_from_mapping
from linefollow_sim.track.raster import rasterise
from tests.conftest import nominal_truth

PITCH = 0.009525  # the QTR-8A's
WIDTH = 0.019
LATERAL = tuple((3.5 - i) * PITCH for i in range(8))  # sensor 0 leftmost


def _ray_distance(x: float, y: float, centre: float, phi: float) -> float:
    ux, uy = math.cos(phi), math.sin(phi)
    t = max(0.0, (x - centre) * ux + y * uy)
    return math.hypot(x - centre - t * ux, y - t * uy)


def _cross(ways_deg: list[float], side_m: float = 0.0, centre: float = 0.10) -> WayReading:
    """The array driven straight across a junction at ``centre`` m whose ways out leave at
    ``ways_deg`` (0 straight on, left positive), the board ``side_m`` left of the line."""
    reading = WayReading(LATERAL, WIDTH)
    rays = [math.radians(a) for a in ways_deg] + [math.pi]  # and the way in
    for k in range(161):
        s = 0.001 * k
        mask = 0
        for i, y in enumerate(LATERAL):
            if min(_ray_distance(s, y + side_m, centre, phi) for phi in rays) <= WIDTH / 2:
                mask |= 1 << i
        reading.add(s, mask)
    return reading


@pytest.mark.parametrize(
    "ways",
    [[], [0], [90, -90], [0, 90], [-45, 45], [0, 45], [-90, 45], [0, -135], [-60, 60], [-100, 35]],
)
@pytest.mark.parametrize("side_cm", [0.0, 0.4])
def test_each_way_s_angle_and_the_centre_are_read(ways, side_cm):
    """To 3 degrees: a way seen by two sensors only (0.95 cm apart), its middles read to
    the millimetre of travel a tick (0.6 mm at 0.3 m/s and 500 Hz), is good to 3."""
    reading = _cross(ways, side_cm / 100)
    got = reading.ways(0.09, side_cm / 100)
    assert len(got) == len(ways)
    for want, angle in zip(sorted(ways), got):
        assert math.degrees(angle) == pytest.approx(want, abs=3.0)
    if any(w != 0 for w in ways):
        assert reading.centre_m == pytest.approx(0.10, abs=0.002)
    else:
        assert reading.centre_m == 0.09  # nothing to the side: the first guess stands


@pytest.mark.parametrize("ways", [[0, 45, 90], [51, 90], [56, 90], [-90, -51], [47, 90]])
@pytest.mark.parametrize("side_cm", [-0.4, 0.0, 0.4])
def test_two_ways_35_to_55_degrees_apart_on_one_side_are_two(ways, side_cm):
    """Their tapes overlap under the inner sensors, one stretch spanning both: its starts
    follow the earlier tape, its ends the later one (a tape's edges run parallel to its
    centre line), so the overlap is read as the two ways, each to 4 degrees."""
    got = [math.degrees(a) for a in _cross(ways, side_cm / 100).ways(0.10, side_cm / 100)]
    assert len(got) == len(ways)
    for want, angle in zip(sorted(ways), got):
        assert angle == pytest.approx(want, abs=4.0)


def test_a_chain_of_one_tape_is_not_split():
    """One way's stretches: their starts and ends lie on parallel lines (no split)."""
    reading = _cross([45])
    chains = reading._chains(True, 0.0)
    assert [reading._two_ways(c, [], 0.0) for c in chains if len(c) > 1] == [None]


def test_the_ways_of_an_angled_maze_under_the_simulated_array():
    """The simulator's blurred floor (the QTR-8A footprint) of a Y junction and of a
    45-degree branch, read by a threshold half-way between tape and floor."""
    data = {
        "version": 2,
        "name": "y",
        "start": "S",
        "goal": "G",
        "edges": [["S", "A"], ["A", "B"], ["A", "C"], ["B", "D"], ["D", "E"], ["D", "G"]],
        "points": {
            "S": [0, 0],
            "A": [0, 30],
            "B": [25, 55],
            "C": [-25, 55],
            "D": [25, 85],
            "E": [25, 115],
            "G": [55, 115],
        },
    }
    maze = maze_from_mapping(data, "y.toml")
    ir = IRArray(IRArrayParams(), nominal_truth(), rasterise(maze), np.random.default_rng(0))
    half = 0.5 * (maze.tape_reflectance + maze.floor_reflectance)
    for (x, y0), heading, want in (
        ((0.0, 0.20), math.pi / 2, [-45.0, 45.0]),  # S to the Y junction A
        ((0.25, 0.75), math.pi / 2, [-45.0, 0.0]),  # B to D: straight on and a branch
    ):
        reading = WayReading(LATERAL, WIDTH)
        for k in range(141):
            along = 0.001 * k
            xa, ya = x + along * math.cos(heading), y0 + along * math.sin(heading)
            mask = 0
            for i, (sx, sy) in enumerate(ir.sensor_positions(xa, ya, heading)):
                if ir.reflectance(sx, sy) < half:
                    mask |= 1 << i
            reading.add(along + 0.04, mask)  # the array 4 cm ahead of the axle
        got = [math.degrees(a) for a in reading.ways(0.10)]
        assert got == pytest.approx(want, abs=2.0)
        assert reading.centre_m == pytest.approx(0.10, abs=0.002)


def test_direction_values_keep_the_paper_s_numbers_and_a_cyclic_order():
    assert [direction_value(k * math.pi / 2) for k in range(4)] == [1.0, 2.0, 3.0, 4.0]
    assert direction_value(-math.pi / 2) == 4.0 and direction_value(2 * math.pi) == 1.0
    assert direction_value(math.pi / 4) == pytest.approx(1.5)  # north-east, between 1 and 2
    assert value_angle(direction_value(2.2)) == pytest.approx(2.2)
    assert turn_between(1.0, 2.0) == pytest.approx(math.pi / 2)  # east to north: left
    assert turn_between(4.5, 1.0) == pytest.approx(math.pi / 4)  # across the wrap
    assert turn_between(1.0, 3.0) == pytest.approx(math.pi)  # turning round
    assert same_direction(4.98, 1.01, math.radians(5))
    assert not same_direction(1.0, 1.5, math.radians(30))


@pytest.mark.skipif(shutil.which("node") is None, reason="node is not installed")
def test_the_way_reading_runs_under_micropython_to_the_same_bits(tmp_path):
    from tests.conftest import ROOT, load_script

    mpy = load_script(ROOT / "scripts" / "micropython_replay.py", "micropython_replay")
    masks = []
    reading = _cross([-100, 35])
    for k in range(161):  # the same crossing, its masks replayed
        mask = 0
        for i, y in enumerate(LATERAL):
            rays = [math.radians(-100), math.radians(35), math.pi]
            if min(_ray_distance(0.001 * k, y, 0.10, phi) for phi in rays) <= WIDTH / 2:
                mask |= 1 << i
        masks.append(mask)
    want = reading.ways(0.09) + [reading.centre_m]
    flash = mpy.flash_dir(tmp_path / "flash")
    (flash / "ways_check.py").write_text(
        "from linefollow_sim.controller.way_angles import WayReading\n"
        f"r = WayReading({LATERAL!r}, {WIDTH!r})\n"
        f"for k, m in enumerate({masks!r}):\n"
        "    r.add(0.001 * k, m)\n"
        "w = r.ways(0.09) + [r.centre_m]\n"
        "print('WAYS', repr(w))\n"
    )
    proc = mpy.run_micropython("run", flash, "ways_check.py")
    assert proc.returncode == 0, proc.stderr
    line = next(ln for ln in proc.stdout.splitlines() if ln.startswith("WAYS "))
    assert [float(v) for v in line[6:-1].split(",")] == want


# A junction reading recorded from a run (generated angled maze 11, bang-bang follower,
# seed 0): the sensors' mask at each change, (along m, mask: bit i dark, sensor 0 the
# leftmost), the array 4 mm right of the line. One tape leaves to the left.
BENT_CHAIN = (
    (1.504794123467636, 48),
    (1.5139825279690933, 56),
    (1.5173492716032149, 24),
    (1.5230306514857954, 28),
    (1.5290627338302634, 14),
    (1.5340427087890685, 15),
    (1.5345336922357111, 7),
    (1.5416880224582195, 3),
    (1.5657462113437142, 1),
    (1.5783013594792927, 0),
)


def test_a_chain_split_nearer_than_two_tapes_can_part_is_one_way():
    """Its stretches start on one line and end on another 25 degrees apart (the tape of
    the line arrived on under the inner sensors bends them): the split read two ways, 37
    and 62 degrees. Two tapes leaving a point nearer than 2 asin(w / 2H) (33.1 degrees,
    the maze format's least angle) cannot be told apart by the array: less the split's
    4-degree error, a chain whose two edge lines lie nearer is one way, its centre line's
    fit (between the two)."""
    reading = WayReading(LATERAL, WIDTH)
    for along, mask in BENT_CHAIN:
        reading.add(along, mask)
    centre, side = 1.5340427087890685, -0.0040366723044120145
    assert math.degrees(reading.least_rad) == pytest.approx(33.1, abs=0.1)
    got = [math.degrees(a) for a in reading.ways(centre, side)]
    assert len(got) == 1 and 37.0 < got[0] < 62.0
    reading.parted_rad = 0.0  # every split kept
    split = [math.degrees(a) for a in reading.ways(centre, side)]
    assert len(split) == 2 and 20.0 < split[1] - split[0] < 29.0  # (parted: 29.1)
