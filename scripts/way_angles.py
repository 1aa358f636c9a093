"""How well the array reads a junction's ways at any angle (docs/mapping.md).

    python scripts/way_angles.py

Drives the default robot's array (QTR-8A: 8 sensors at 9.525 mm) straight across
junctions of 1.9 cm tape whose ways leave at the angles listed, over the simulator's
blurred floor (the sensors' footprint, ``robot.ir.footprint_sigma_m``), dark where the floor
reads below half-way between tape and floor, a reading every millimetre of travel, the
board 0 and 4 mm to the side of the line. Prints, per junction, the ways
``controller/way_angles.py`` reads (degrees, 0 straight on, left positive) and its
junction centre's error along the line.
"""

from __future__ import annotations

import math

import numpy as np

from linefollow_sim.controller.way_angles import WayReading
from linefollow_sim.robot.ir_array import IRArray
from linefollow_sim.robot.params import (
    IRArrayParams,
    NominalParams,
    RobotParams,
    RobotTruth,
    ToleranceParams,
)
from linefollow_sim.track.formats import maze_from_mapping
from linefollow_sim.track.raster import rasterise

JUNCTIONS = (
    (90, -90),
    (0, 90),
    (45, -45),
    (0, 45),
    (0, -45, 90),
    (-90, 45),
    (0, -135),
    (60, -60),
    (-100, 35),
    (0, 45, 90),
)
RUN_CM = 30.0  # each way's length; the way in comes from the south
SPREADS = (  # an exact robot: its array where the nominal figures put it
    "wheel_diameter_sd",
    "wheel_diameter_common_sd",
    "wheel_base_sd_m",
    "sensor_pitch_sd",
    "sensor_offset_sd_m",
    "sensor_lateral_sd_m",
)


def _maze(ways: tuple[int, ...]) -> dict:
    points = {"S": [0.0, 0.0], "J": [0.0, RUN_CM]}
    edges = [["S", "J"]]
    for k, w in enumerate(ways):
        a = math.radians(90 + w)
        points[f"W{k}"] = [round(RUN_CM * math.cos(a), 3), round(RUN_CM * (1 + math.sin(a)), 3)]
        edges.append(["J", f"W{k}"])
    return {
        "version": 2,
        "name": "junction",
        "start": "S",
        "goal": "W0",
        "edges": edges,
        "points": points,
        "end_zone_size": 1.0,  # (a maze needs one; a centimetre, far from the junction)
    }


def read(ways: tuple[int, ...], side_m: float) -> tuple[list[float], float]:
    maze = maze_from_mapping(_maze(ways), "<junction>")
    exact = RobotParams(tolerance=ToleranceParams(**{k: 0.0 for k in SPREADS}))
    truth = RobotTruth.draw(exact, np.random.default_rng(0))
    ir = IRArray(IRArrayParams(), truth, rasterise(maze), np.random.default_rng(0))
    half = 0.5 * (maze.tape_reflectance + maze.floor_reflectance)
    pitch = NominalParams().sensor_pitch_m
    lateral = tuple((3.5 - i) * pitch for i in range(8))
    reading = WayReading(lateral, maze.line_width_m)
    j = RUN_CM / 100
    for k in range(161):
        along = j - 0.10 + 0.001 * k  # the array's along position
        mask = 0
        for i, (sx, sy) in enumerate(ir.sensor_positions(-side_m, along - 0.04, math.pi / 2)):
            if ir.reflectance(sx, sy) < half:
                mask |= 1 << i
        reading.add(along, mask)
    got = reading.ways(j - 0.01, side_m)
    return [math.degrees(a) for a in got], (reading.centre_m - j) * 100


def main() -> None:
    print(f"{'ways (deg)':<16} {'side mm':>7}  {'read (deg)':<28} {'centre cm':>9}")
    worst = 0.0
    for ways in JUNCTIONS:
        for side in (0.0, 0.004):
            got, centre = read(ways, side)
            text = " ".join(f"{a:.1f}" for a in got)
            if len(got) == len(ways) and ways != (0, 45, 90):
                worst = max(worst, *(abs(a - w) for a, w in zip(got, sorted(ways))))
            print(f"{' '.join(map(str, ways)):<16} {side * 1000:>7.0f}  {text:<28} {centre:>+9.2f}")
    print(f"worst angle error, all but (0 45 90): {worst:.1f} deg")


if __name__ == "__main__":
    main()
