"""The race official: laps of a closed circuit, timed from the true robot.

The start/finish line passes through the track's ``finish`` point, across
``finish_heading`` (the start heading unless the track file says). A lap is counted each
time the true axle midpoint crosses it going forwards (within ``LINE_HALF_WIDTH_M`` of the
finish point) after having been at least ``ARM_M`` behind it; lap times run from crossing
to crossing, the first from the first crossing (a robot started behind the line: a flying
lap after the calibration and the start; started on or past it, timing begins when it
next comes round). The race ends after the track's ``laps``.
Off-track time: ticks of the timed laps when no sensor of the array is over any tape (the
floor's truth).

Checkpoints: the course is cut into ``CELL_M`` squares, those holding tape. A crossing
after the first counts as a lap only when the robot has passed over at least
``LAP_COVERAGE`` of them since the last one: a robot shuttling over the finish line, or
cutting across the floor, completes no lap.

Each lap's ratio to the circuit's physical limit (:mod:`.race_limit`: a point mass with
the robot's top speed, grip and motors on the true centre line) is in the report.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from linefollow_sim.robot.params import RobotParams
from linefollow_sim.track.model import Maze
from linefollow_sim.track.raster import Floor

LINE_HALF_WIDTH_M = 0.15  # the finish line's reach either side of the finish point
ARM_M = 0.05  # a crossing counts once the robot has been this far behind the line
CELL_M = 0.05  # checkpoint squares of the course
LAP_COVERAGE = 0.8  # share of the course's squares a lap must pass over


def course_cells(floor: Floor) -> tuple[np.ndarray, float, float]:
    """The checkpoint squares holding tape (a boolean grid; row 0 at the floor's top), and
    the world position of the grid's top-left corner."""
    cov = floor.coverage
    k = max(1, round(CELL_M / floor.resolution_m))
    rows, cols = cov.shape
    pad = np.zeros(((rows + k - 1) // k * k, (cols + k - 1) // k * k), dtype=bool)
    pad[:rows, :cols] = cov > 127
    cells = np.asarray(pad.reshape(pad.shape[0] // k, k, pad.shape[1] // k, k).any(axis=(1, 3)))
    return cells, floor.x0_m, floor.y1_m


class RaceJudge:
    """Counts and times laps; :meth:`tick` says when the race is over."""

    def __init__(
        self,
        maze: Maze,
        floor: Floor,
        sensor_offsets: Any,
        tick_s: float,
        robot: RobotParams | None = None,
    ) -> None:
        self.laps = maze.laps
        self._maze = maze
        self._robot = robot
        self.fx, self.fy = maze.points[maze.goal]
        heading = maze.finish_heading_rad
        if heading is None:
            heading = maze.start_pose()[2]
        self.ux, self.uy = math.cos(heading), math.sin(heading)
        self._armed = False  # the robot has been clearly behind the line since its last lap
        self._floor = floor
        # The sensors' offsets (lateral, forward, m), the middle first: on the line a
        # middle sensor is over tape, so the off-track check usually stops at its first.
        offsets = list(sensor_offsets)
        mid = (len(offsets) - 1) / 2
        order = sorted(range(len(offsets)), key=lambda i: abs(i - mid))
        self._offsets = [offsets[i] for i in order]
        cov = np.ascontiguousarray(floor.coverage)
        self._cov = cov.data.cast("B")  # flat, a Python int per item
        self._cov_shape = (int(cov.shape[0]), int(cov.shape[1]))
        self._last_cell: tuple[int, int] | None = None
        self._tick_s = tick_s
        self._prev: float | None = None
        self.crossings: list[float] = []
        self.off_track_s = 0.0
        self.done = False
        self._cells, self._cx0, self._cy1 = floor.memo("course_cells", lambda: course_cells(floor))
        self._cell_m = floor.resolution_m * max(1, round(CELL_M / floor.resolution_m))
        self._course = int(self._cells.sum())
        self._seen = np.zeros_like(self._cells)
        self.refused = 0  # crossings that were not laps (the course not covered)

    def _pass_over(self, x: float, y: float) -> None:
        """Mark the checkpoint squares under and next to the robot as passed."""
        r = int((self._cy1 - y) / self._cell_m)
        c = int((x - self._cx0) / self._cell_m)
        if (r, c) == self._last_cell:
            return  # marked at an earlier tick, and not cleared since
        self._last_cell = (r, c)
        rows, cols = self._seen.shape
        self._seen[max(r - 1, 0) : min(r + 2, rows), max(c - 1, 0) : min(c + 2, cols)] = True

    def coverage(self) -> float:
        """Share of the course's checkpoint squares passed since the last lap."""
        if self._course == 0:
            return 1.0
        return float((self._seen & self._cells).sum()) / self._course

    def _on_tape(self, x: float, y: float, heading: float) -> bool:
        """Any sensor over tape (a pixel more than half covered), for the true pose: the
        positions as the IR array computes them, the pixel as the floor's world_to_pixel."""
        f = self._floor
        rows, cols = self._cov_shape
        cov, x0, y1, res = self._cov, f.x0_m, f.y1_m, f.resolution_m
        c, s = math.cos(heading), math.sin(heading)
        for lat, fwd in self._offsets:
            fx, fy = x + fwd * c, y + fwd * s
            col = int((fx - lat * s - x0) / res)
            row = int((y1 - (fy + lat * c)) / res)
            if 0 <= row < rows and 0 <= col < cols and cov[row * cols + col] > 127:
                return True
        return False

    def tick(self, t_s: float, x: float, y: float, heading: float) -> bool:
        """One control tick of the true robot; True once the last lap is done."""
        if self.crossings and not self._on_tape(x, y, heading):  # timed laps only
            self.off_track_s += self._tick_s
        dx, dy = x - self.fx, y - self.fy
        along = dx * self.ux + dy * self.uy
        across = abs(dx * self.uy - dy * self.ux)
        prev, self._prev = self._prev, along
        if -ARM_M > along > -LINE_HALF_WIDTH_M * 2 and across < LINE_HALF_WIDTH_M:
            self._armed = True
        if self.crossings:
            self._pass_over(x, y)
        crossed = prev is not None and prev < 0.0 <= along and across < LINE_HALF_WIDTH_M
        if crossed and self._armed:
            self._armed = False
            if self.crossings and self.coverage() < LAP_COVERAGE:
                self.refused += 1  # back over the line without going round: no lap
                return self.done
            self.crossings.append(t_s)
            self._seen[:] = False
            self._last_cell = None
            if len(self.crossings) > self.laps:
                self.done = True
        return self.done

    def limit(self) -> dict[str, Any] | None:
        """The circuit's physical limit for this robot (None: the line does not close)."""
        if self._robot is None:
            return None
        from linefollow_sim.sim.race_limit import limit_lap, trace_centre_line

        start, width = self._maze.start_pose(), self._maze.line_width_m
        traced = self._floor.memo(
            ("centre_line", start, width),
            lambda: tuple(trace_centre_line(self._floor, start, width)),
        )
        pts = list(traced)
        x0, y0 = pts[0]
        x1, y1 = pts[-1]
        if len(pts) < 20 or math.hypot(x1 - x0, y1 - y0) > 0.02:
            return None
        return limit_lap(pts, self._robot)

    def report(self) -> dict[str, Any]:
        times = [round(b - a, 4) for a, b in zip(self.crossings, self.crossings[1:])]
        limit = self.limit()
        ratios = None
        if limit is not None:
            ratios = [round(t / limit["limit_lap_s"], 4) for t in times]
        return {
            "laps": self.laps,
            "laps_done": len(times),
            "lap_times_s": times,
            "best_lap_s": min(times) if times else None,
            "total_s": round(sum(times), 4) if times else None,
            "first_crossing_s": round(self.crossings[0], 4) if self.crossings else None,
            "off_track_s": round(self.off_track_s, 4),
            "finished": self.done,
            "crossings_refused": self.refused,
            "lap_rule": f"a lap passes over at least {LAP_COVERAGE:.0%} of the course",
            "limit": limit,
            "lap_ratio": ratios,
        }
