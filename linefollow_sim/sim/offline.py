"""Off-line time and distance, in every mode: how long the robot was off its line.

On the line (the truth, never shown to the firmware): some of the line lies within
``reach_m`` of the chassis centre (the axle midpoint, the body's origin), ``reach_m`` being
the chassis' half width: the line runs under the robot, as contests judge it. The line is
the track's graph drawn as its centre lines (gaps bridged, decoy tape and box outlines not
counted) with a maze's end zone square or a contest's stop box, or, on an image track
without a graph, every pixel of tape in the picture. The test is a look-up in a grid of
``CELL_M`` squares made once per run (the squares within ``reach_m`` of the line), so that
a tick costs a few operations.

:class:`OffLineMeter` is fed every control tick (like the race judge) and counts the time
and the true distance driven off the line, and the longest spell. Where the track is
judged by it (an image track without a graph, a contest floor with a stop box; not a race,
whose judge has its own rules, nor a maze, where it is only measured) a spell longer than
``limit_s`` ends the run: status ``off_line``, with when and how long.
"""

from __future__ import annotations

import math
from typing import Any

import cv2
import numpy as np

from linefollow_sim.track.model import Maze
from linefollow_sim.track.raster import Floor

CELL_M = 0.005  # the on-line grid's squares
OFF_LINE_LIMIT_S = 1.0  # a contest's rule: off the line longer than this, the run fails
OFF_LINE = "off_line"


def judged(maze: Maze) -> bool:
    """Whether an off-line spell over the limit fails a run on this track: an image
    track without a graph, or a contest floor (a stop box); not a race."""
    if maze.laps:
        return False
    return not maze.graph_known or maze.stop_box is not None


def near_line_grid(maze: Maze, floor: Floor, reach_m: float) -> np.ndarray:
    """Boolean grid of ``CELL_M`` squares over the floor (row 0 at its top): True where
    the line lies within ``reach_m`` (see the module's docstring)."""
    x0, y0, x1, y1 = floor.extent_m
    rows = max(1, math.ceil((y1 - y0) / CELL_M))
    cols = max(1, math.ceil((x1 - x0) / CELL_M))
    line = np.zeros((rows, cols), np.uint8)
    if maze.graph_known:
        for a, b in maze.edges:
            pts = np.asarray(maze.edge_polyline(a, b), dtype=np.float64)
            px = np.stack(((pts[:, 0] - x0) / CELL_M, (y1 - pts[:, 1]) / CELL_M), axis=1)
            cv2.polylines(line, [np.round(px * 16).astype(np.int32)], False, 1, 1, cv2.LINE_8, 4)
        if maze.end_zone_size_m > 0 and maze.stop_box is None:
            # The end zone is a painted square of tape: a robot over it is on the line
            # (the explorer crosses it to see whether the line goes on past the goal).
            zx0, zy0, zx1, zy1 = maze.end_zone_box_m()
            c0, c1 = int((zx0 - x0) / CELL_M), int((zx1 - x0) / CELL_M)
            r0, r1 = int((y1 - zy1) / CELL_M), int((y1 - zy0) / CELL_M)
            line[max(0, r0) : max(0, r1 + 1), max(0, c0) : max(0, c1 + 1)] = 1
        box = maze.stop_box
        if box is not None:
            # Inside the stop box the robot is where the course ends (the line may stop
            # short of its far side, and a robot stops, or backs, to the box's centre).
            corners = [((x - x0) / CELL_M, (y1 - y) / CELL_M) for x, y in box.corners()]
            cv2.fillPoly(
                line, [np.round(np.asarray(corners) * 16).astype(np.int32)], 1, cv2.LINE_8, 4
            )
    else:
        k = max(1, round(CELL_M / floor.resolution_m))
        cov = floor.coverage > 127
        r, c = cov.shape
        pad = np.zeros(((r + k - 1) // k * k, (c + k - 1) // k * k), bool)
        pad[:r, :c] = cov
        cells = np.asarray(pad.reshape(pad.shape[0] // k, k, pad.shape[1] // k, k).any(axis=(1, 3)))
        h, w = min(rows, cells.shape[0]), min(cols, cells.shape[1])
        line[:h, :w] = cells[:h, :w]
    radius = max(0, round(reach_m / CELL_M))
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * radius + 1, 2 * radius + 1))
    return np.asarray(cv2.dilate(line, kernel) > 0)


class OffLineMeter:
    """Counts time and distance off the line, tick by tick (see the module's docstring)."""

    def __init__(
        self, maze: Maze, floor: Floor, tick_s: float, reach_m: float, limit_s: float | None
    ) -> None:
        near = floor.memo(("near_line", reach_m), lambda: near_line_grid(maze, floor, reach_m))
        self._near = near.astype(np.uint8).tobytes()  # flat: a bytes index is cheap per tick
        self._x0, _, _, self._y1 = floor.extent_m
        self._rows, self._cols = near.shape
        self._inv_cell = 1.0 / CELL_M
        self._tick_s = tick_s
        self.reach_m = reach_m
        self.limit_s = limit_s  # None: only measured
        self._ticks = 0  # ticks off the line (integers: no drift in the sums)
        self.distance_m = 0.0
        self.spells = 0
        self.longest_s = 0.0
        self.longest_from_s: float | None = None
        self._spell_from: float | None = None
        self._spell_ticks = 0
        self._limit_ticks = math.floor(limit_s / tick_s + 1e-9) if limit_s is not None else None
        self._last_x: float | None = None  # the last tick's position
        self._last_y: float | None = None

    def grid(self) -> tuple[bytes, int, int, float, float, float]:
        """(near, rows, cols, x0_m, y1_m, cells per m) as :meth:`on_line` reads them: for a
        loop that tests a tick itself and calls :meth:`tick` off the line only (an on-line
        tick changes nothing but the last position, which that loop hands back first)."""
        return self._near, self._rows, self._cols, self._x0, self._y1, self._inv_cell

    def on_line(self, x_m: float, y_m: float) -> bool:
        """Whether the line lies within ``reach_m`` of world point (x, y)."""
        fr = (self._y1 - y_m) * self._inv_cell
        fc = (x_m - self._x0) * self._inv_cell
        if fr < 0.0 or fc < 0.0:
            return False
        r, c = int(fr), int(fc)
        return r < self._rows and c < self._cols and self._near[r * self._cols + c] != 0

    def tick(self, t_s: float, x_m: float, y_m: float) -> bool:
        """One control tick of the true robot; True once a spell is over the limit."""
        last_x, last_y = self._last_x, self._last_y
        self._last_x, self._last_y = x_m, y_m
        if self.on_line(x_m, y_m):
            self._spell_from = None
            return False
        if self._spell_from is None:
            self._spell_from = t_s
            self._spell_ticks = 0
            self.spells += 1
        self._spell_ticks += 1
        self._ticks += 1
        if last_x is not None and last_y is not None:
            self.distance_m += math.hypot(x_m - last_x, y_m - last_y)
        if self._spell_ticks * self._tick_s > self.longest_s:
            self.longest_s = self._spell_ticks * self._tick_s
            self.longest_from_s = self._spell_from
        return self._limit_ticks is not None and self._spell_ticks > self._limit_ticks

    @property
    def time_s(self) -> float:
        """Time off the line so far, s."""
        return self._ticks * self._tick_s

    def reason(self) -> str:
        """Why the run failed (the longest spell, which went over the limit)."""
        return (
            f"off the line for more than {self.limit_s:g} s (from {self.longest_from_s:.2f} s "
            f"in: no line within {self.reach_m * 100:.1f} cm of the chassis centre)"
        )

    def report(self) -> dict[str, Any]:
        return {
            "time_s": round(self.time_s, 4),
            "distance_cm": round(self.distance_m * 100, 2),
            "spells": self.spells,
            "longest_s": round(self.longest_s, 4),
            "longest_from_s": (
                round(self.longest_from_s, 4) if self.longest_from_s is not None else None
            ),
            "limit_s": self.limit_s,
            "reach_cm": round(self.reach_m * 100, 2),
            "rule": "off the line: no line within reach_cm of the chassis centre",
        }


def chassis_outline(world: Any) -> tuple[float, float, float]:
    """(front_m, rear_m, half_width_m) of the true robot's chassis outline, from its robot
    file's dimensions: the smallest rectangle about the axle holding its wheels (their
    diameter; the wheel base plus a 7 mm tyre), its casters and its IR sensors (their true
    positions)."""
    truth = world.robot_truth
    radius = max(truth.left_wheel_diameter_m, truth.right_wheel_diameter_m) / 2
    sensors = world.ir.sensor_positions(0.0, 0.0, 0.0)  # (ahead, left) of the axle
    caster = world.params.chassis.caster_offset_m
    front = max(radius, caster, max(p[0] for p in sensors))
    rear = max(radius, caster, max(-p[0] for p in sensors))
    half = max(truth.wheel_base_m / 2 + 0.0035, max(abs(p[1]) for p in sensors))
    return front, rear, half


def make_meter(
    maze: Maze, floor: Floor, tick_s: float, world: Any
) -> tuple[OffLineMeter, tuple[float, float, float]]:
    """The run's off-line meter (its reach: the true chassis' half width; its limit where
    the track is :func:`judged`) and the chassis outline it was sized from."""
    outline = chassis_outline(world)
    box = maze.stop_box
    if box is not None:
        fits_box(box, outline, maze.source)
    limit = OFF_LINE_LIMIT_S if judged(maze) else None
    return OffLineMeter(maze, floor, tick_s, outline[2], limit), outline


def fits_box(box: Any, outline: tuple[float, float, float], source: str) -> None:
    """Refuse (an input error naming the file) a stop box the chassis outline (front_m,
    rear_m, half_width_m) fits in no way round: no run could end well in it."""
    length, width = outline[0] + outline[1], 2 * outline[2]
    big, small = max(box.length_m, box.width_m), min(box.length_m, box.width_m)
    if max(length, width) > big or min(length, width) > small:
        from linefollow_sim.errors import MazeFormatError

        raise MazeFormatError(
            f"{source}: 'boxes': the stop box ({box.width_m * 100:g} x {box.length_m * 100:g} "
            f"cm) cannot hold the robot's chassis ({width * 100:.1f} x {length * 100:.1f} cm, "
            "from its robot file): no run could stop in it"
        )


def judge_stop(
    box: Any, world: Any, outline: tuple[float, float, float], stage: str
) -> tuple[str, str, dict[str, Any]]:
    """(status, reason, detail) of a run the firmware ended on a contest floor: ``ok``
    when the true chassis outline is inside the stop box and the robot has stopped, else
    ``wrong_stop`` saying how far out (:func:`~linefollow_sim.track.boxes.stop_box_verdict`)."""
    from linefollow_sim.track.boxes import footprint, stop_box_verdict

    x, y, h, vx, vy, _ = world.state()
    ok, reason, detail = stop_box_verdict(box, footprint((x, y, h), *outline), math.hypot(vx, vy))
    if ok:
        return "ok", "", detail
    return "wrong_stop", f"the {stage} stage stopped: {reason}", detail
