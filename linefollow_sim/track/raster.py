"""The floor as an image: the maze's tape and end zone rasterised by area coverage.

Each pixel holds the fraction of its area that tape covers (0..255 in a ``uint8``: the
floor has two materials, so coverage is all there is to store), computed exactly for the
axis-aligned tape rectangles: a tape edge or end falls where the maze file puts it to a
small fraction of a pixel (1 / 510 of one: 0.002 mm at 1 mm pixels), and a 19.05 mm tape is
19.05 mm wide, not 19 or 20. Reflectance is ``floor + (tape - floor) * coverage``.

Pixel (row, col) covers world x in [x0 + col*res, x0 + (col+1)*res) and y in
(y1 - (row+1)*res, y1 - row*res]: rows run south, as images do. All world <-> pixel
transforms live in :class:`Floor`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np

from linefollow_sim.errors import ParamsError
from linefollow_sim.track.model import Maze

_T = TypeVar("_T")

DEFAULT_RESOLUTION_M = 0.001  # 1 mm per pixel
DEFAULT_MARGIN_M = 0.15  # floor beyond the maze, room for the robot's body
DEFAULT_MAX_RASTER_MB = 1024.0
BYTES_PER_PIXEL = 5  # the coverage (uint8) and the blurred reflectance (float32)
_FULL = 255
START_CLEAR_M = 0.12
# Rows per strip of the sensors' blurred floor: a 7.7 m wide floor's strip arrays are
# 4 MB each (the kernel's padding, 9 rows at 1 mm, recomputed per strip: +14 % work).
BLUR_STRIP_ROWS = 128


@dataclass(frozen=True)
class Floor:
    """A rasterised maze. ``coverage[row, col]``: tape's share of the pixel, 0..255."""

    coverage: np.ndarray
    x0_m: float  # world x of the left edge of column 0
    y1_m: float  # world y of the top edge of row 0
    resolution_m: float
    floor_reflectance: float
    tape_reflectance: float
    patches: tuple = ()  # defects.Patch: glossy or dusty patches
    heights: Any = None  # defects.HeightField: an uneven floor (None: flat)

    @property
    def shape(self) -> tuple[int, int]:
        return (int(self.coverage.shape[0]), int(self.coverage.shape[1]))

    def memo(self, key: Hashable, make: Callable[[], _T]) -> _T:
        """``make()``, a value computed from this floor alone (and its maze) that a run
        reads and does not change: a :class:`KeptFloor` keeps it for the runs after."""
        return make()

    @property
    def image(self) -> np.ndarray:
        """Reflectance, float32 0..1 (computed: for renders; the sensors read :meth:`blurred`)."""
        k = np.float32((self.tape_reflectance - self.floor_reflectance) / _FULL)
        return np.float32(self.floor_reflectance) + self.coverage.astype(np.float32) * k

    @property
    def extent_m(self) -> tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) covered by the image."""
        rows, cols = self.coverage.shape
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
        r, c = math.floor(row), math.floor(col)
        rows, cols = self.coverage.shape
        if 0 <= r < rows and 0 <= c < cols:
            share = float(self.coverage[r, c]) / _FULL
            return self.floor_reflectance + (self.tape_reflectance - self.floor_reflectance) * share
        return self.floor_reflectance

    def blurred(self, sigma_m: float) -> np.ndarray:
        """Reflectance seen through a Gaussian sensor footprint of std ``sigma_m`` (float32).

        Built from the coverage in strips of rows (:data:`BLUR_STRIP_ROWS`, each padded by
        the kernel's reach, so each row is what a blur of the whole floor gives it): beside
        the result, only a few strip-sized arrays exist at a time.
        """
        rows, cols = self.coverage.shape
        out = np.empty((rows, cols), dtype=np.float32)
        self._blur_into(out, sigma_m, range(0, rows, self._strip(sigma_m)))
        return out

    def _strip(self, sigma_m: float) -> int:
        """Rows per strip of :meth:`blurred` (at least twice the kernel's padding)."""
        if sigma_m <= 0:
            return BLUR_STRIP_ROWS
        return max(BLUR_STRIP_ROWS, 2 * self._pad(sigma_m / self.resolution_m))

    @staticmethod
    def _pad(sigma_px: float) -> int:
        return int(math.ceil(4 * sigma_px)) + 1

    def _blur_into(self, out: np.ndarray, sigma_m: float, starts: range) -> None:
        """The strips of :meth:`blurred` starting at ``starts``, in that order, into ``out``
        (each strip's coverage rows are copied before its rows of ``out`` are written)."""
        rows = self.coverage.shape[0]
        strip = self._strip(sigma_m)
        lo = np.float32(self.floor_reflectance)
        k = np.float32((self.tape_reflectance - self.floor_reflectance) / _FULL)
        imperfect = self.heights is not None or bool(self.patches)
        if sigma_m <= 0:
            for r0 in starts:
                r1 = min(rows, r0 + strip)
                part = self._reflectance_rows(r0, r1, lo, k)
                out[r0:r1] = self._imperfect(part, part, 0, r0, 0.0) if imperfect else part
            return
        import cv2  # here and in the curves' drawing only: a floor's own tools need none

        sigma_px = sigma_m / self.resolution_m
        pad = self._pad(sigma_px)
        # (A floor of a few rows: OpenCV's vertical pass there is not the bare row's.)
        plain = not imperfect and rows > 2 * pad + 1
        bare = _bare_blur(self.coverage.shape[1], sigma_px, pad, lo) if plain else None
        for r0 in starts:
            r1 = min(rows, r0 + strip)
            a, b = max(0, r0 - pad), min(rows, r1 + pad)
            if bare is not None:
                _blur_reached(self.coverage, out, (a, r0, r1, b), sigma_px, pad, (lo, k, bare))
                continue
            part = self._reflectance_rows(a, b, lo, k)
            blurred = cv2.GaussianBlur(
                part, (0, 0), sigmaX=sigma_px, sigmaY=sigma_px, borderType=cv2.BORDER_REPLICATE
            )
            out[r0:r1] = blurred[r0 - a : r1 - a]
            del blurred
            if imperfect:
                out[r0:r1] = self._imperfect(out[r0:r1], part, r0 - a, r0, sigma_px)

    def _reflectance_rows(self, a: int, b: int, lo: np.float32, k: np.float32) -> np.ndarray:
        """Rows a..b of the unblurred reflectance (see :func:`_reflectance`)."""
        return _reflectance(self.coverage[a:b], lo, k)

    def _imperfect(
        self, seen: np.ndarray, part: np.ndarray, skip: int, r0: int, sigma_px: float
    ) -> np.ndarray:
        """Rows r0.. of the sensors' view on an uneven floor and under patches (see
        :mod:`linefollow_sim.track.defects`). ``part``: the strip's unblurred reflectance,
        padded by ``skip`` rows above."""
        import cv2

        from linefollow_sim.track.defects import SENSOR_HEIGHT_MM

        rows, cols = seen.shape
        xs = self.x0_m + (np.arange(cols) + 0.5) * self.resolution_m
        ys = self.y1_m - (np.arange(r0, r0 + rows) + 0.5) * self.resolution_m
        out = seen.astype(np.float64)
        if self.heights is not None:
            h = self.heights.mm(xs[None, :], ys[:, None])
            spread = 2.0 * self.heights.amp * math.sqrt(self.heights.WAVES / 2)
            h0 = SENSOR_HEIGHT_MM
            lo_s = sigma_px * max(0.2, (h0 - spread) / h0)
            hi_s = sigma_px * (h0 + spread) / h0
            views = []
            for s in (lo_s, hi_s):
                b = cv2.GaussianBlur(
                    part, (0, 0), sigmaX=s, sigmaY=s, borderType=cv2.BORDER_REPLICATE
                )
                views.append(b[skip : skip + rows].astype(np.float64))
            w = np.clip((h + spread) / (2 * spread), 0.0, 1.0) if spread > 0 else 0.5
            wide = (1 - w) * views[0] + w * views[1]
            contrast = (h0 / np.maximum(h0 + h, 0.3 * h0)) ** 2
            out = self.floor_reflectance + (wide - self.floor_reflectance) * contrast
        self._add_patches(out, xs, ys)
        return np.clip(out, 0.0, 1.0).astype(np.float32)

    def _add_patches(self, out: np.ndarray, xs: np.ndarray, ys: np.ndarray) -> None:
        """Each patch's shift added over its own box only (nothing changes beyond its
        radius): the cost is the patches' area, not their number times the strip's."""
        res = self.resolution_m
        for p in self.patches:
            # Pixel centres xs[c] = xs[0] + c res; ys[r] = ys[0] - r res.
            c0 = max(0, math.floor((p.x_m - p.r_m - xs[0]) / res))
            c1 = min(len(xs), math.ceil((p.x_m + p.r_m - xs[0]) / res) + 1)
            r0 = max(0, math.floor((ys[0] - p.y_m - p.r_m) / res))
            r1 = min(len(ys), math.ceil((ys[0] - p.y_m + p.r_m) / res) + 1)
            if c1 <= c0 or r1 <= r0:
                continue
            d = np.hypot(xs[None, c0:c1] - p.x_m, ys[r0:r1, None] - p.y_m)
            edge = 0.2 * p.r_m  # soft rim
            out[r0:r1, c0:c1] += p.delta * np.clip((p.r_m - d) / edge, 0.0, 1.0)


def _reflectance(coverage: np.ndarray, lo: np.float32, k: np.float32) -> np.ndarray:
    """The unblurred reflectance of ``coverage``'s pixels, float32: ``lo + coverage * k``,
    the same float32 operations as :attr:`Floor.image`, in one array (no temporaries)."""
    part = coverage.astype(np.float32)
    part *= k
    part += lo
    return part


def _bare_blur(cols: int, sigma_px: float, pad: int, lo: np.float32) -> np.ndarray:
    """A row of the blur of bare floor (reflectance ``lo`` everywhere), per column: what
    the blur gives every pixel out of the tape's reach. Per column, not one value: the
    last columns of a row are summed by OpenCV's scalar code, one bit off its vector code's."""
    import cv2

    flat = np.full((2 * pad + 1, cols), lo, dtype=np.float32)
    blurred = cv2.GaussianBlur(
        flat, (0, 0), sigmaX=sigma_px, sigmaY=sigma_px, borderType=cv2.BORDER_REPLICATE
    )
    return blurred[pad].copy()


# Columns of bare floor kept on either side of a blurred piece beyond the kernel's reach:
# OpenCV's scalar code sums a row's last few columns (fewer than 32 at any vector width),
# which then fall outside what is kept.
_SPAN_MARGIN = 32
_VECTOR_ALIGN = 64  # a multiple of every vector width's column count (float32: 4 to 16)


def _blur_reached(
    coverage: np.ndarray,
    out: np.ndarray,
    rows: tuple[int, int, int, int],
    sigma_px: float,
    pad: int,
    floor: tuple[np.float32, np.float32, np.ndarray],
) -> None:
    """Rows r0..r1 of :meth:`Floor.blurred` on a plain floor, ``rows`` = (a, r0, r1, b)
    with a..b the rows the kernel reads: bare floor's blur (``floor`` = (lo, k, bare row))
    everywhere, then the blur of each run of columns the tape reaches (its reach and a
    margin each side), the same bits as a blur of whole rows at a fraction of the work
    (an 8x8 maze's floor: 48 %). The strip's coverage is copied first: ``out`` may hold
    it in its own bytes (:func:`sensor_floor`)."""
    import cv2

    a, r0, r1, b = rows
    lo, k, bare = floor
    cov = coverage[a:b].copy()
    cols = cov.shape[1]
    out[r0:r1] = bare
    used = np.flatnonzero(cov.any(axis=0))
    if used.size == 0:
        return
    reach = pad + max(pad, _SPAN_MARGIN)  # from a tape column to the input a piece needs
    gaps = np.flatnonzero(np.diff(used) > 2 * reach)
    for s, e in zip(np.r_[used[0], used[gaps + 1]], np.r_[used[gaps], used[-1]] + 1):
        s0, e0 = max(0, int(s) - pad), min(cols, int(e) + pad)  # the columns tape reaches
        s1, e1 = max(0, s0 - reach + pad), min(cols, e0 + reach - pad)
        if e1 == cols:
            # A piece ending where the row ends: started on a multiple of the vector
            # widths, its last columns are the row's, summed by the same scalar code.
            s1 -= s1 % _VECTOR_ALIGN
        blurred = cv2.GaussianBlur(
            _reflectance(cov[:, s1:e1], lo, k),
            (0, 0),
            sigmaX=sigma_px,
            sigmaY=sigma_px,
            borderType=cv2.BORDER_REPLICATE,
        )
        out[r0:r1, s0:e0] = blurred[r0 - a : r1 - a, s0 - s1 : e0 - s1]


def raster_size(
    maze: Maze, resolution_m: float = DEFAULT_RESOLUTION_M, margin_m: float = DEFAULT_MARGIN_M
) -> tuple[int, int]:
    """(rows, cols) of the maze's floor raster."""
    x_min, y_min, x_max, y_max = maze.bounds_m(margin_m)
    if maze.image is not None:  # the image resampled (see TrackImage.coverage)
        return round(y_max / resolution_m), round(x_max / resolution_m)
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


def _overlap(lo: float, hi: float, n: int, res: float, origin: float) -> tuple[int, np.ndarray]:
    """First pixel index and each pixel's covered fraction along one axis for [lo, hi]."""
    a = (lo - origin) / res
    b = (hi - origin) / res
    i0 = max(0, math.floor(a))
    i1 = min(n, math.ceil(b))
    if i1 <= i0:
        return 0, np.zeros(0)
    idx = np.arange(i0, i1, dtype=np.float64)
    return i0, np.clip(np.minimum(idx + 1.0, b) - np.maximum(idx, a), 0.0, 1.0)


def fill_box(floor: Floor, xa: float, ya: float, xb: float, yb: float) -> None:
    """Tape over the axis-aligned box [xa, xb] x [ya, yb] (world m) into ``floor``'s
    coverage, by exact area coverage (the larger share counts where tape is already)."""
    rows, cols = floor.coverage.shape
    res = floor.resolution_m
    c0, fx = _overlap(xa, xb, cols, res, floor.x0_m)
    # Rows run south: row r spans y in (y1 - (r+1) res, y1 - r res].
    r0, fy = _overlap(floor.y1_m - yb, floor.y1_m - ya, rows, res, 0.0)
    if not len(fx) or not len(fy):
        return
    share = np.rint(np.outer(fy, fx) * _FULL).astype(np.uint8)
    view = floor.coverage[r0 : r0 + len(fy), c0 : c0 + len(fx)]
    np.maximum(view, share, out=view)


def fill_segment(
    floor: Floor, a: tuple[float, float], b: tuple[float, float], ex: float, ey: float
) -> None:
    """Tape over the axis-aligned segment a-b (world m), grown by ``ex`` across x and
    ``ey`` across y: an edge's tape (both half a width) or a marker's (half a width across
    it only)."""
    fill_box(
        floor,
        min(a[0], b[0]) - ex,
        min(a[1], b[1]) - ey,
        max(a[0], b[0]) + ex,
        max(a[1], b[1]) + ey,
    )


def _axis_aligned(a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Whether the straight a-b (m) runs along an axis (to a micrometre: a file's 1e-6 cm)."""
    return abs(a[0] - b[0]) <= 1e-8 or abs(a[1] - b[1]) <= 1e-8


def rasterise(
    maze: Maze,
    resolution_m: float = DEFAULT_RESOLUTION_M,
    margin_m: float = DEFAULT_MARGIN_M,
    max_mb: float = DEFAULT_MAX_RASTER_MB,
    coverage: np.ndarray | None = None,
) -> Floor:
    """Draw the maze: tape along every edge, the end zone, by exact area coverage.

    Each edge's tape is a rectangle that runs half a line width past both end points, so
    corners and junctions are filled and a dead end's tape ends half a width beyond its
    point. Where rectangles overlap a pixel the larger coverage counts (exact but at the
    inner corners of junctions, a few pixels). A raster over ``max_mb`` is refused with the
    figure (ParamsError) before anything is allocated. ``coverage``: a zeroed uint8 array
    of :func:`raster_size` to draw into (see :func:`sensor_floor`).
    """
    check_raster_budget(maze, resolution_m, max_mb)
    if maze.image is not None:
        return _image_floor(maze, resolution_m)
    x_min, y_min, x_max, y_max = maze.bounds_m(margin_m)
    rows, cols = raster_size(maze, resolution_m, margin_m)
    if coverage is None:
        coverage = np.zeros((rows, cols), dtype=np.uint8)
    floor = Floor(
        coverage, x_min, y_max, resolution_m, maze.floor_reflectance, maze.tape_reflectance
    )
    half = maze.line_width_m / 2
    imp = maze.imperfections
    curve_damage = None
    if imp is not None and (imp.gaps_per_m or imp.worn_edge_cm):
        # Curves get their own generators: the straights' damage stays as it was.
        curve_damage = (imp, (imp.rng(4), imp.rng(5)), (*maze.points[maze.start], START_CLEAR_M))
    for a, b in maze.edges:
        if (a, b) in maze.curves:
            draw_curve(floor, maze.edge_polyline(a, b), maze.line_width_m, curve_damage)
            continue
        if not _axis_aligned(maze.points[a], maze.points[b]):
            # A v2 straight at an angle: drawn (and damaged) as a curve's tape is, round
            # ends on its points (the axis tapes there fill the junction's square).
            draw_curve(floor, [maze.points[a], maze.points[b]], maze.line_width_m, curve_damage)
            continue
        fill_segment(floor, maze.points[a], maze.points[b], half, half)

    def fill_end_zone() -> None:
        # Calibration lines have no end zone; a contest floor's stop box takes its place.
        if maze.end_zone_size_m > 0 and maze.stop_box is None:
            gx, gy = maze.points[maze.goal]
            zone = maze.end_zone_size_m / 2
            fill_box(floor, gx - zone, gy - zone, gx + zone, gy + zone)

    fill_end_zone()
    draw_extras(floor, maze)
    if imp is None or not imp.any:
        return floor
    from linefollow_sim.track.defects import damage_tape

    if imp.gaps_per_m or imp.worn_edge_cm:
        segments = [
            (maze.points[a], maze.points[b])
            for a, b in maze.edges
            if (a, b) not in maze.curves and _axis_aligned(maze.points[a], maze.points[b])
        ]
        sx, sy = maze.points[maze.start]
        damage_tape(
            coverage,
            (floor.x0_m, floor.y1_m),
            resolution_m,
            segments,
            maze.line_width_m,
            imp,
            keep_clear=(sx, sy, START_CLEAR_M),
        )
        fill_end_zone()  # the end zone is a painted square: whole, whatever the tape's state
        draw_extras(floor, maze)
    return _with_seen_defects(floor, imp)


def draw_extras(floor: Floor, maze: Maze) -> None:
    """A contest floor's extras: the gaps cut into the line, the decoy tape (fork stubs,
    fake parallel lines) and the start and stop boxes' outlines, all in tape of the line's
    width. Boxes are outlines, as contests tape them: a filled box under the start would
    leave the calibration sweep no floor to see, and its outline crosses the line as one
    straight tape, which no part of the line looks like."""
    w = maze.line_width_m
    for a, b, at_m, length_m in maze.gaps:
        cut_gap(floor, maze.edge_polyline(a, b), at_m, length_m, w)
    for line in maze.decoys:
        draw_curve(floor, list(line), w)
    for box in maze.boxes:
        draw_box(floor, box, w)


def draw_box(floor: Floor, box: Any, width_m: float) -> None:
    """A box's outline in tape ``width_m`` wide, centred on its edges (exact coverage
    when the box is axis-aligned)."""
    corners = box.corners()
    quarter = box.heading_rad / (math.pi / 2)
    if abs(quarter - round(quarter)) < 1e-9:
        half = width_m / 2
        for p, q in zip(corners, corners[1:] + corners[:1]):
            fill_segment(floor, p, q, half, half)
        return
    draw_curve(floor, corners + corners[:1], width_m)


def cut_gap(
    floor: Floor, line: list[tuple[float, float]], at_m: float, length_m: float, width_m: float
) -> None:
    """Clear the tape along ``line`` from ``at_m`` to ``at_m + length_m`` (arc length),
    across its whole width and a pixel more: the tape's ends there are square."""
    from linefollow_sim.track.curves import resample

    pts = np.asarray(resample(line, min(0.002, floor.resolution_m)), dtype=np.float64)
    seg = np.hypot(*np.diff(pts, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    keep = np.interp(np.linspace(at_m, at_m + length_m, 64), s, np.arange(len(s)))
    xs = np.interp(keep, np.arange(len(s)), pts[:, 0])
    ys = np.interp(keep, np.arange(len(s)), pts[:, 1])
    tx, ty = np.gradient(xs), np.gradient(ys)
    norm = np.maximum(np.hypot(tx, ty), 1e-12)
    nx_, ny_ = -ty / norm, tx / norm
    half = width_m / 2 + 1.5 * floor.resolution_m
    shift = 4
    import cv2  # here only when a floor has gaps to cut

    for k in range(len(xs) - 1):
        quad = []
        for j, side in ((k, 1), (k + 1, 1), (k + 1, -1), (k, -1)):
            wx, wy = xs[j] + side * half * nx_[j], ys[j] + side * half * ny_[j]
            col, row = floor.world_to_pixel(wx, wy)
            quad.append((round(col * (1 << shift)), round(row * (1 << shift))))
        cv2.fillConvexPoly(floor.coverage, np.array(quad, np.int32), 0, cv2.LINE_8, shift)


def _with_seen_defects(floor: Floor, imp: Any) -> Floor:
    """``floor`` with the patches and height field its sensors will see through."""
    from linefollow_sim.track.defects import HeightField, draw_patches

    return dataclasses.replace(
        floor,
        patches=draw_patches(imp, floor.extent_m),
        heights=HeightField(imp) if imp.height_sd_mm else None,
    )


_SUPER = 8  # a curve's tape is drawn this much finer and averaged down: its coverage


def draw_curve(
    floor: Floor, line: list[tuple[float, float]], width_m: float, damage: Any = None
) -> None:
    """A curved tape along ``line`` into the coverage, a piece of at most 0.2 m at a time
    (each piece's fine raster covers only its own box: memory stays small). ``damage``:
    (imperfections, their two generators, keep-clear circle) to cut gaps and wear into it
    (sampled finer then, a pixel apart, so that a gap's ends fall where they should)."""
    from linefollow_sim.track.curves import resample

    step_m = 0.01 if damage is None else min(0.01, floor.resolution_m)
    pts = resample(line, step_m)
    cut = None
    if damage is not None:
        from linefollow_sim.track.defects import damage_curve

        arr = np.asarray(pts, dtype=np.float64)
        tangent = np.gradient(arr, axis=0)
        tangent /= np.maximum(np.hypot(tangent[:, 0], tangent[:, 1]), 1e-12)[:, None]
        normal = np.stack((-tangent[:, 1], tangent[:, 0]), axis=1)  # the tape's left
        imp, rngs, keep_clear = damage
        cut = (arr, normal, damage_curve(arr, width_m, imp, rngs, keep_clear))
    step = max(1, round(0.2 / step_m))  # points per piece; consecutive pieces share one
    for i in range(0, len(pts) - 1, step):
        _draw_piece(floor, pts[i : i + step + 1], width_m, cut, i)


def _draw_piece(
    floor: Floor,
    line: list[tuple[float, float]],
    width_m: float,
    cut: Any = None,
    first: int = 0,
) -> None:
    """One piece of a curved tape (area coverage to 1/64 pixel); ``cut``: the curve's
    samples, normals and damage, this piece starting at sample ``first``."""
    import cv2

    res = floor.resolution_m
    half = width_m / 2
    xs = [p[0] for p in line]
    ys = [p[1] for p in line]
    rows, cols = floor.coverage.shape
    c0 = max(0, int((min(xs) - half - floor.x0_m) / res) - 2)
    c1 = min(cols, int((max(xs) + half - floor.x0_m) / res) + 3)
    r0 = max(0, int((floor.y1_m - max(ys) - half) / res) - 2)
    r1 = min(rows, int((floor.y1_m - min(ys) + half) / res) + 3)
    fine = np.zeros(((r1 - r0) * _SUPER, (c1 - c0) * _SUPER), np.uint8)

    def to_fine(world: np.ndarray) -> np.ndarray:
        """World points (n x 2, m) as the fine raster's fixed-point pixel coordinates."""
        px = np.stack(
            (
                ((world[:, 0] - floor.x0_m) / res - c0) * _SUPER,
                ((floor.y1_m - world[:, 1]) / res - r0) * _SUPER,
            ),
            axis=1,
        )
        return np.round(px * (1 << shift)).astype(np.int32)

    shift = 4  # cv2 draws at 1/16 pixel precision
    cv2.polylines(
        fine,
        [to_fine(np.asarray(line, dtype=np.float64))],
        False,
        255,
        max(1, round(width_m / res * _SUPER)),
        cv2.LINE_8,
        shift,
    )
    if cut is not None:
        _cut_piece(fine, cut, first, len(line), half + 2 * res / _SUPER, to_fine, shift)
    share = cv2.resize(fine, (c1 - c0, r1 - r0), interpolation=cv2.INTER_AREA)
    view = floor.coverage[r0:r1, c0:c1]
    np.maximum(view, share, out=view)


def _cut_piece(
    fine: np.ndarray, cut: Any, first: int, n: int, band_m: float, to_fine: Any, shift: int
) -> None:
    """Gaps and wear into one piece's fine raster: between consecutive damaged samples,
    the tape's full width (and a little) is cleared and what remains of it drawn back."""
    import cv2

    pts, normal, damage = cut
    # Past the piece's own samples by a tape width: the round caps its neighbours' pieces
    # draw at their ends reach into this one, and are cut too.
    reach = int(np.ceil(2 * band_m / max(float(np.hypot(*(pts[1] - pts[0]))), 1e-9))) + 1
    k = np.arange(max(0, first - reach), min(len(pts) - 1, first + n - 1 + reach))
    k = k[damage.damaged[k] & damage.damaged[k + 1]]
    if not len(k):
        return
    band = np.zeros_like(fine)
    keep = np.zeros_like(fine)
    for a in k:
        b = a + 1
        for img, left_a, left_b, right_a, right_b in (
            (band, band_m, band_m, -band_m, -band_m),
            (keep, damage.top_m[a], damage.top_m[b], damage.bottom_m[a], damage.bottom_m[b]),
        ):
            if left_a <= right_a and left_b <= right_b:
                continue  # cut right across: nothing to draw back
            quad = np.array(
                [
                    pts[a] + normal[a] * left_a,
                    pts[b] + normal[b] * left_b,
                    pts[b] + normal[b] * right_b,
                    pts[a] + normal[a] * right_a,
                ]
            )
            cv2.fillConvexPoly(img, to_fine(quad), 255, cv2.LINE_8, shift)
    fine[(band > 0) & (keep == 0)] = 0


def _image_floor(maze: Maze, resolution_m: float) -> Floor:
    """An image track's floor: the image's coverage at ``resolution_m``, origin at its
    bottom-left corner (patches and an uneven floor apply; gaps and wear need tape
    segments, which an image does not have)."""
    coverage = maze.image.coverage(resolution_m)
    rows = coverage.shape[0]
    floor = Floor(
        coverage,
        0.0,
        rows * resolution_m,
        resolution_m,
        maze.floor_reflectance,
        maze.tape_reflectance,
    )
    imp = maze.imperfections
    if imp is None or not imp.any:
        return floor
    return _with_seen_defects(floor, imp)


@dataclass(frozen=True)
class SensorFloor(Floor):
    """A floor for the sensors only: its blurred view, computed where its coverage was.

    ``blurred(sigma_m)`` gives :attr:`seen`; the coverage is all zeros (the raster it held
    was consumed by the blur): the geometry (shape, extent, transforms) is all that is
    left to read. Made by :func:`sensor_floor`.
    """

    seen: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((0, 0)), repr=False)
    sigma_m: float = 0.0

    def blurred(self, sigma_m: float) -> np.ndarray:
        if sigma_m != self.sigma_m:
            raise ParamsError(f"this floor was blurred for sigma {self.sigma_m} m, not {sigma_m}")
        return self.seen


def sensor_floor(
    maze: Maze,
    sigma_m: float,
    resolution_m: float = DEFAULT_RESOLUTION_M,
    margin_m: float = DEFAULT_MARGIN_M,
    max_mb: float = DEFAULT_MAX_RASTER_MB,
) -> SensorFloor:
    """``rasterise(maze).blurred(sigma_m)`` bit for bit, in the memory of the blur alone.

    The coverage (1 byte a pixel) is drawn into the first quarter of the float32 result's
    own buffer, then blurred strip by strip from the bottom up: the strip starting at
    row s writes the bytes of coverage rows 4s.., and every strip still to come (above
    it) reads rows before s + pad <= 4s. The full coverage and the full blur never exist
    side by side (a 24x24 maze: 56 MB less at the peak). A graph maze only (an image
    track's coverage is resampled into an array of its own).
    """
    if maze.image is not None:
        raise ParamsError(f"{maze.source}: an image track has no sensor-only floor")
    check_raster_budget(maze, resolution_m, max_mb)
    rows, cols = raster_size(maze, resolution_m, margin_m)
    out = np.zeros((rows, cols), dtype=np.float32)
    coverage = out.reshape(-1).view(np.uint8)[: rows * cols].reshape(rows, cols)
    floor = rasterise(maze, resolution_m, margin_m, max_mb, coverage=coverage)
    floor._blur_into(out, sigma_m, range(0, rows, floor._strip(sigma_m))[::-1])
    zeros = np.broadcast_to(np.uint8(0), (rows, cols))
    fields = {f.name: getattr(floor, f.name) for f in dataclasses.fields(Floor)}
    return SensorFloor(**{**fields, "coverage": zeros}, seen=out, sigma_m=sigma_m)


@dataclass(frozen=True)
class KeptFloor(Floor):
    """A floor that keeps each blur it makes (read-only), for every run that follows on
    it: a batch worker's floors (the raster and its blur are the same for every job on
    a maze)."""

    blurs: dict[float, np.ndarray] = dataclasses.field(
        default_factory=dict, repr=False, compare=False
    )

    derived: dict[Hashable, Any] = dataclasses.field(
        default_factory=dict, repr=False, compare=False
    )

    def memo(self, key: Hashable, make: Callable[[], _T]) -> _T:
        if key not in self.derived:
            self.derived[key] = make()
        value: _T = self.derived[key]
        return value

    def blurred(self, sigma_m: float) -> np.ndarray:
        seen = self.blurs.get(sigma_m)
        if seen is None:
            seen = super().blurred(sigma_m)
            seen.flags.writeable = False  # shared by every run on this floor
            self.blurs[sigma_m] = seen
        return seen

    @property
    def nbytes(self) -> int:
        """The memory it holds: its coverage and its blurs."""
        return int(self.coverage.nbytes + sum(b.nbytes for b in self.blurs.values()))


def kept(floor: Floor) -> KeptFloor:
    """``floor`` as a :class:`KeptFloor` (the same arrays)."""
    return KeptFloor(**{f.name: getattr(floor, f.name) for f in dataclasses.fields(Floor)})
