"""The floor as a reflectance image: the maze's tape and end zone rasterised.

Reflectance is 0 (black) .. 1 (white). Pixel (row, col) covers world x in
[x0 + col*res, x0 + (col+1)*res) and y in (y1 - (row+1)*res, y1 - row*res]: rows run
south, as images do. All world <-> pixel transforms live in :class:`Floor`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from linefollow_sim.errors import ParamsError
from linefollow_sim.maze.model import Maze

DEFAULT_RESOLUTION_M = 0.001  # 1 mm per pixel
DEFAULT_MARGIN_M = 0.15  # floor beyond the maze, room for the robot's body
DEFAULT_MAX_RASTER_MB = 1024.0
BYTES_PER_PIXEL = 8  # the reflectance image and its blurred copy, float32 each


@dataclass(frozen=True)
class Floor:
    """A rasterised maze. ``image[row, col]`` is reflectance (float32, 0..1)."""

    image: np.ndarray
    x0_m: float  # world x of the left edge of column 0
    y1_m: float  # world y of the top edge of row 0
    resolution_m: float
    floor_reflectance: float
    tape_reflectance: float

    @property
    def shape(self) -> tuple[int, int]:
        return self.image.shape

    @property
    def extent_m(self) -> tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) covered by the image."""
        rows, cols = self.image.shape
        return (
            self.x0_m,
            self.y1_m - rows * self.resolution_m,
            self.x0_m + cols * self.resolution_m,
            self.y1_m,
        )

    def world_to_pixel(self, x_m: Any, y_m: Any) -> tuple[Any, Any]:
        """Continuous (col, row) of a world point; pixel centres sit at integer + 0.5."""
        return (x_m - self.x0_m) / self.resolution_m, (self.y1_m - y_m) / self.resolution_m

    def pixel_to_world(self, col: float, row: float) -> tuple[float, float]:
        """Inverse of :meth:`world_to_pixel`."""
        return self.x0_m + col * self.resolution_m, self.y1_m - row * self.resolution_m

    def reflectance_at(self, x_m: float, y_m: float) -> float:
        """Reflectance of the pixel under a world point (floor outside the image)."""
        col, row = self.world_to_pixel(x_m, y_m)
        r, c = int(np.floor(row)), int(np.floor(col))
        if 0 <= r < self.image.shape[0] and 0 <= c < self.image.shape[1]:
            return float(self.image[r, c])
        return self.floor_reflectance

    def blurred(self, sigma_m: float) -> np.ndarray:
        """The image seen through a Gaussian sensor footprint of std ``sigma_m`` (float32)."""
        if sigma_m <= 0:
            return self.image.copy()
        sigma_px = sigma_m / self.resolution_m
        return cv2.GaussianBlur(
            self.image, (0, 0), sigmaX=sigma_px, sigmaY=sigma_px, borderType=cv2.BORDER_REPLICATE
        )


def raster_size(
    maze: Maze, resolution_m: float = DEFAULT_RESOLUTION_M, margin_m: float = DEFAULT_MARGIN_M
) -> tuple[int, int]:
    """(rows, cols) of the maze's floor raster."""
    x_min, y_min, x_max, y_max = maze.bounds_m(margin_m)
    return (
        int(np.ceil((y_max - y_min) / resolution_m)),
        int(np.ceil((x_max - x_min) / resolution_m)),
    )


def check_raster_budget(
    maze: Maze, resolution_m: float = DEFAULT_RESOLUTION_M, max_mb: float = DEFAULT_MAX_RASTER_MB
) -> None:
    """Refuse, before allocating anything, a floor whose raster would exceed ``max_mb``."""
    rows, cols = raster_size(maze, resolution_m)
    mb = rows * cols * BYTES_PER_PIXEL / 1e6
    if mb > max_mb:
        raise ParamsError(
            f"{maze.source}: the floor raster would take {mb:,.0f} MB ({cols * resolution_m:.1f} x "
            f"{rows * resolution_m:.1f} m at {resolution_m * 1000:g} mm per pixel), over the "
            f"{max_mb:g} MB budget (sim.max_raster_mb); split the maze, or raise the budget"
        )


def rasterise(
    maze: Maze,
    resolution_m: float = DEFAULT_RESOLUTION_M,
    margin_m: float = DEFAULT_MARGIN_M,
    max_mb: float = DEFAULT_MAX_RASTER_MB,
) -> Floor:
    """Draw the maze: floor reflectance everywhere, tape along every edge, the end zone.

    A pixel is tape when its centre lies inside a tape rectangle. Each edge's rectangle
    runs half a line width past both end points, so corners and junctions are filled and a
    dead end's tape ends half a width beyond its point. A raster over ``max_mb`` is
    refused with the figure (ParamsError) before anything is allocated.
    """
    check_raster_budget(maze, resolution_m, max_mb)
    x_min, y_min, x_max, y_max = maze.bounds_m(margin_m)
    rows, cols = raster_size(maze, resolution_m, margin_m)
    image = np.full((rows, cols), maze.floor_reflectance, dtype=np.float32)
    floor = Floor(image, x_min, y_max, resolution_m, maze.floor_reflectance, maze.tape_reflectance)
    half = maze.line_width_m / 2

    def fill_box(xa: float, ya: float, xb: float, yb: float) -> None:
        # Pixel centres (c + 0.5, r + 0.5) inside [xa, xb] x [ya, yb].
        ca, ra = floor.world_to_pixel(xa, yb)
        cb, rb = floor.world_to_pixel(xb, ya)
        c0, c1 = int(np.ceil(ca - 0.5)), int(np.floor(cb - 0.5)) + 1
        r0, r1 = int(np.ceil(ra - 0.5)), int(np.floor(rb - 0.5)) + 1
        image[max(r0, 0) : max(r1, 0), max(c0, 0) : max(c1, 0)] = maze.tape_reflectance

    for a, b in maze.edges:
        (xa, ya), (xb, yb) = maze.points[a], maze.points[b]
        fill_box(min(xa, xb) - half, min(ya, yb) - half, max(xa, xb) + half, max(ya, yb) + half)
    if maze.end_zone_size_m > 0:  # calibration lines have none
        gx, gy = maze.points[maze.goal]
        zone = maze.end_zone_size_m / 2
        fill_box(gx - zone, gy - zone, gx + zone, gy + zone)
    return floor
