"""Track files that name an image: a photo, a scan or a drawing of a real floor.

    name = "my-track"
    image = "track.png"          # relative to this file; PNG, JPEG, BMP, ...
    mm_per_px = 1.0              # the image's scale
    threshold = 128              # optional: grey level below which (dark_is_tape) is tape;
    dark_is_tape = true          #   without it, grey levels are tape coverage (255 - grey);
                                 #   false: the bright part is the line (a white line on a
                                 #   black board: reflectances 0.05 floor, 0.85 line)
    floor_reflectance = 0.85     # optional: the board and the line as they are (either may
    tape_reflectance = 0.05      #   be the brighter; defaults follow dark_is_tape)
    start = [x_cm, y_cm, heading_deg]
    finish = [x_cm, y_cm]        # the end zone's centre (or the race's start/finish line)
    end_zone_size = 12           # cm, optional (default 12); 0: no end zone
    [[boxes]]                    # optional: start and stop boxes drawn in the image (see
                                 #   track/formats/extras.py; the stop box replaces the
                                 #   end zone); or boxes = "find": found in the picture
    laps = 3                     # optional: a closed circuit raced for this many laps
    finish_heading = 0           # optional: the race's direction at the finish, degrees
                                 #   (default: the start heading)

World coordinates: x east, y north, the origin at the image's bottom-left corner (lengths
in cm, as in maze files). Without a graph the run is graded by where it ends (the end
zone, or laps); a graph given beside the image (``points``, ``edges`` in the image's cm,
as in a v1 maze file) is graded as a maze. A PNG written by ``show --floor-only`` reads
back, with ``mm_per_px = 1`` and no threshold, to the same floor.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from linefollow_sim.errors import MazeFormatError
from linefollow_sim.track.formats.keys import unknown_keys_text
from linefollow_sim.track.model import Maze

KEYS = {
    "name",
    "description",
    "image",
    "mm_per_px",
    "threshold",
    "dark_is_tape",
    "start",
    "finish",
    "end_zone_size",
    "laps",
    "finish_heading",
    "line_width",
    "floor_reflectance",
    "tape_reflectance",
    "points",
    "edges",
    "imperfections",
    "boxes",
}
MAX_IMAGE_PX = 400_000_000  # 20 x 20 m at 1 mm: larger is refused from its header
# (Pillow's own decompression-bomb limit, about 179 million pixels, comes first)


@dataclass(frozen=True)
class TrackImage:
    """The floor image of a track: where it is and how to read it (lengths in m)."""

    path: str
    mm_per_px: float
    threshold: float | None  # None: grey levels are coverage
    dark_is_tape: bool
    width_m: float
    height_m: float

    def coverage(self, resolution_m: float) -> np.ndarray:
        """Tape coverage 0..255 (uint8) resampled to ``resolution_m`` per pixel, rows south."""
        import cv2

        grey = _read_grey(self.path)
        if self.threshold is not None:
            tape = grey < self.threshold if self.dark_is_tape else grey > self.threshold
            cov = np.where(tape, 255, 0).astype(np.uint8)
        else:
            cov = (255 - grey) if self.dark_is_tape else grey.copy()
        scale = self.mm_per_px / 1000 / resolution_m
        if abs(scale - 1.0) > 1e-9:
            size = (max(1, round(cov.shape[1] * scale)), max(1, round(cov.shape[0] * scale)))
            interp = cv2.INTER_AREA if scale < 1 else cv2.INTER_LINEAR
            cov = np.asarray(cv2.resize(cov, size, interpolation=interp), dtype=np.uint8)
        return np.ascontiguousarray(cov, dtype=np.uint8)


def _read_grey(path: str, size: tuple[int, int] | None = None) -> np.ndarray:
    """The image in grey levels; a transparent background counts as white floor.
    ``size``: the (rows, cols) its header gave, which the decoded image must have."""
    import cv2

    img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if img is None:
        raise MazeFormatError(f"{path}: not an image OpenCV can read")
    if size is not None and img.shape[:2] != size:
        raise MazeFormatError(
            f"{path}: its header says {size[1]} x {size[0]} px, its data {img.shape[1]} x "
            f"{img.shape[0]}"
        )
    if img.dtype == np.uint16:  # 16-bit scans: to 8 bits
        img = (img / 257).astype(np.uint8)
    elif img.dtype != np.uint8:
        raise MazeFormatError(f"{path}: {img.dtype} samples; {_SAMPLES}")
    if img.ndim == 3 and img.shape[2] == 4:
        alpha = img[:, :, 3:4].astype(np.float32) / 255
        rgb = img[:, :, :3].astype(np.float32) * alpha + 255 * (1 - alpha)
        img = rgb.astype(np.uint8)
    if img.ndim == 3:
        img = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    return img


# Pillow's modes whose samples are floats: not grey levels we read (a float TIFF read as
# integers would be all tape). Mode "I" is a 16-bit PNG to some Pillow versions: judged
# once decoded (32-bit integer samples are refused then, by their type).
UNSUPPORTED_MODES = {"F": "32-bit float"}
_SAMPLES = "an image track reads 8- or 16-bit grey levels or colours (save it as an 8-bit PNG)"


def image_header(path: Path) -> tuple[int, int, str]:
    """(rows, cols, Pillow mode) from the image's header, without decoding its pixels
    (Pillow's ``Image.open`` is lazy). MazeFormatError for a file Pillow cannot size, or
    one beyond Pillow's decompression-bomb limit."""
    import warnings

    from PIL import Image, UnidentifiedImageError

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            with Image.open(path) as im:
                cols, rows = im.size
                return rows, cols, im.mode
    except Image.DecompressionBombError:
        limit = 2 * (Image.MAX_IMAGE_PIXELS or 0)
        raise MazeFormatError(f"{path}: over {limit:,} px: too large") from None
    except UnidentifiedImageError:
        raise MazeFormatError(
            f"{path}: not an image whose size its header gives (PNG, JPEG, BMP, TIFF, ...)"
        ) from None
    except (OSError, ValueError, SyntaxError) as exc:  # a broken header
        raise MazeFormatError(f"{path}: unreadable image header ({exc})") from None


def _image_size(path: Path, image: str, where: str) -> tuple[int, int]:
    """(rows, cols) of a track's image: the header's size and sample format checked
    first, then the image decoded once (it must decode, to that size)."""
    try:
        rows, cols, mode = image_header(path)
    except MazeFormatError as exc:
        raise MazeFormatError(f"{where}: image {image!r}: {exc}") from None
    if rows * cols > MAX_IMAGE_PX:
        raise MazeFormatError(f"{where}: image {image!r} is {cols} x {rows} px: too large")
    if mode in UNSUPPORTED_MODES:
        raise MazeFormatError(
            f"{where}: image {image!r}: {UNSUPPORTED_MODES[mode]} samples; {_SAMPLES}"
        )
    try:
        _read_grey(str(path), (rows, cols))
    except MazeFormatError as exc:
        raise MazeFormatError(f"{where}: image {image!r}: {exc}") from None
    return rows, cols


def _finite(v: Any) -> float | None:
    """``v`` as a float if it is a finite number (a 300-digit integer is not one)."""
    if isinstance(v, bool) or not isinstance(v, int | float):
        return None
    try:
        x = float(v)
    except OverflowError:
        return None
    return x if math.isfinite(x) else None


def _toml(value: Any) -> str:
    """A value as the file spells it (``true``, not Python's ``True``), at most 40 characters."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return f"{value!r:.40}"


def _num(data: dict[str, Any], key: str, where: str, lo: float, hi: float) -> float:
    v = _finite(data[key])
    if v is None:
        raise MazeFormatError(f"{where}: '{key}' must be a finite number, got {_toml(data[key])}")
    if not lo <= v <= hi:
        raise MazeFormatError(f"{where}: '{key}' must be from {lo:g} to {hi:g}, got {v:g}")
    return v


_PAIR_SHAPE = {"start": "[x_cm, y_cm, heading_deg]", "finish": "[x_cm, y_cm]"}


def _pair(data: dict[str, Any], key: str, where: str, n: int) -> list[float]:
    v = data.get(key)
    if not isinstance(v, list) or len(v) != n:
        shape = f" {_PAIR_SHAPE[key]}" if key in _PAIR_SHAPE else ""
        raise MazeFormatError(
            f"{where}: '{key}' must be a list of {n} numbers{shape}, got {_toml(v)}"
        )
    out = []
    for i, x in enumerate(v):
        f = _finite(x)
        if f is None:
            raise MazeFormatError(f"{where}: '{key}'[{i}] must be a finite number, got {_toml(x)}")
        out.append(f)
    return out


def _image_path(data: dict[str, Any], source: str) -> Path:
    """The table's keys checked, and its picture's path (relative to the track file)."""
    where = source
    unknown = sorted(set(data) - KEYS)
    if unknown:
        raise MazeFormatError(
            f"{where}: unknown key(s) for an image track: {unknown_keys_text(unknown, KEYS)}"
        )
    for key in ("name", "image", "mm_per_px", "start", "finish"):
        if key not in data:
            raise MazeFormatError(f"{where}: an image track needs '{key}'")
    name, image = data["name"], data["image"]
    if not isinstance(name, str) or not name:
        raise MazeFormatError(f"{where}: 'name' must be a non-empty string")
    if not isinstance(image, str) or not image:
        raise MazeFormatError(f"{where}: 'image' must be a file name")
    base = Path(source).parent if source not in ("", "<memory>") else Path(".")
    path = (base / image) if not Path(image).is_absolute() else Path(image)
    if not path.is_file():
        what = "not a regular file" if path.exists() else "no such file"
        raise MazeFormatError(f"{where}: image {image!r}: {what} ({path})")
    return path


def _reflectances(data: dict[str, Any], where: str, dark: bool) -> tuple[float, float]:
    """(floor, tape) reflectances: the picture's polarity unless the file says otherwise
    (a bright line, ``dark_is_tape = false``, is a white line on a black board)."""
    floor_d, tape_d = (0.85, 0.05) if dark else (0.05, 0.85)
    floor_r = (
        _num(data, "floor_reflectance", where, 0.0, 1.0) if "floor_reflectance" in data else floor_d
    )
    tape_r = (
        _num(data, "tape_reflectance", where, 0.0, 1.0) if "tape_reflectance" in data else tape_d
    )
    if tape_r == floor_r:
        raise MazeFormatError(
            f"{where}: 'tape_reflectance' must differ from 'floor_reflectance' (no line to see)"
        )
    return floor_r, tape_r


def _graph(
    data: dict[str, Any], where: str, start_cm: tuple[float, float], finish_cm: tuple[float, float]
) -> tuple[dict[str, tuple[float, float]], list[tuple[str, str]], str, str]:
    """(points cm, edges, start, goal): the file's graph over the picture, or none (the
    start and finish points alone)."""
    if "points" in data or "edges" in data:
        from linefollow_sim.track.formats.maze import graph_part

        points, edges = graph_part(data, where)
        start = _named(points, start_cm, where, "start")
        goal = _named(points, finish_cm, where, "finish")
        _check_graph_path(points, edges, start, goal, where)
        return points, edges, start, goal
    return {"S": start_cm, "F": finish_cm}, [], "S", "F"


def _boxes(
    data: dict[str, Any], where: str, picture: TrackImage, start: tuple[float, float, float]
) -> tuple[Any, ...]:
    """The contest's boxes: found in the picture (``boxes = "find"``) or the file's own."""
    from linefollow_sim.track.formats.extras import boxes_from, find_boxes

    sx, sy, sdeg = start
    if data.get("boxes") == "find":  # found in the picture
        lw = _num(data, "line_width", where, 0.3, 6.0) if "line_width" in data else 1.9
        mm = picture.mm_per_px
        tape = picture.coverage(mm / 1000) > 127
        return find_boxes(tape, mm, lw, (sx, sy, math.radians(sdeg)), where)
    w_cm, h_cm = picture.width_m * 100, picture.height_m * 100
    return boxes_from(
        data, where, (0.0, 0.0, w_cm, h_cm), 0.0, f"the image: 0-{w_cm:g} x 0-{h_cm:g} cm", (sx, sy)
    )


def track_from_mapping(data: dict[str, Any], source: str) -> Maze:
    """Validate an image track table and build its :class:`Maze` (SI units)."""
    where = source
    path = _image_path(data, source)
    name, image = data["name"], data["image"]
    mm = _num(data, "mm_per_px", where, 0.05, 50.0)
    threshold = _num(data, "threshold", where, 0.0, 255.0) if "threshold" in data else None
    dark = data.get("dark_is_tape", True)
    if dark is not True and dark is not False:
        raise MazeFormatError(f"{where}: 'dark_is_tape' must be true or false")
    if path.stat().st_size > 200_000_000:
        raise MazeFormatError(f"{where}: image {image!r} is over 200 MB")
    rows, cols = _image_size(path, image, where)  # a 68 kB JPEG can say 30000 x 30000
    width_m, height_m = cols * mm / 1000, rows * mm / 1000
    sx, sy, sdeg = _pair(data, "start", where, 3)
    fx, fy = _pair(data, "finish", where, 2)
    for label, (x, y) in (("start", (sx, sy)), ("finish", (fx, fy))):
        if not (0 <= x <= width_m * 100 and 0 <= y <= height_m * 100):
            raise MazeFormatError(
                f"{where}: '{label}' ({x:g}, {y:g}) cm is outside the image "
                f"({width_m * 100:g} x {height_m * 100:g} cm)"
            )
    zone = _num(data, "end_zone_size", where, 0.0, 100.0) if "end_zone_size" in data else 12.0
    if "laps" in data and (isinstance(data["laps"], bool) or not isinstance(data["laps"], int)):
        raise MazeFormatError(f"{where}: 'laps' must be a whole number")
    laps = int(_num(data, "laps", where, 0, 1000)) if "laps" in data else 0
    finish_heading = (
        math.radians(_num(data, "finish_heading", where, -360.0, 360.0))
        if "finish_heading" in data
        else None
    )
    picture = TrackImage(str(path), mm, threshold, dark, width_m, height_m)
    boxes = _boxes(data, where, picture, (sx, sy, sdeg))
    if not laps and zone <= 0 and not any(b.role == "stop" for b in boxes):
        raise MazeFormatError(f"{where}: no end zone and no laps: a run could never finish")
    if not laps and not boxes and max(abs(sx - fx), abs(sy - fy)) <= zone / 2:
        raise MazeFormatError(
            f"{where}: 'finish' ({fx:g}, {fy:g}) cm: its {zone:g} cm end zone covers the start "
            f"({sx:g}, {sy:g}) cm, so the robot would start in it: put the finish farther along "
            "the line, or make 'end_zone_size' smaller"
        )
    line = _num(data, "line_width", where, 0.3, 6.0) if "line_width" in data else 1.9
    floor_r, tape_r = _reflectances(data, where, dark)
    cm = 0.01
    from linefollow_sim.track.formats.maze import imperfections_table

    points, edges, start, goal = _graph(data, where, (sx, sy), (fx, fy))
    imperfections = imperfections_table(data, where)
    for key in ("gaps_per_m", "worn_edge_cm"):
        if imperfections is not None and getattr(imperfections, key):
            raise MazeFormatError(
                f"{where}: [imperfections] {key}: not on an image track (its tape is the "
                "picture's, with no segments to cut or wear: draw them into the image); "
                "patches and an uneven floor apply"
            )
    description = data.get("description", "")
    if not isinstance(description, str):
        raise MazeFormatError(f"{where}: 'description' must be a string")
    return Maze(
        name=name,
        description=description,
        source=source,
        points={p: (x * cm, y * cm) for p, (x, y) in points.items()},
        edges=tuple(edges),
        start=start,
        goal=goal,
        line_width_m=line * cm,
        end_zone_size_m=zone * cm,
        floor_reflectance=floor_r,
        tape_reflectance=tape_r,
        imperfections=imperfections,
        data=copy.deepcopy(data),
        image=picture,
        start_heading_rad=math.radians(sdeg),
        laps=laps,
        finish_heading_rad=finish_heading,
        boxes=boxes,
    )


def _check_graph_path(
    points: dict[str, tuple[float, float]],
    edges: list[tuple[str, str]],
    start: str,
    goal: str,
    where: str,
) -> None:
    """The graph's start and finish are two points joined by a path."""
    if start == goal:
        raise MazeFormatError(f"{where}: the start and the finish are the same graph point")
    seen, todo = {start}, [start]
    while todo:
        p = todo.pop()
        for a, b in edges:
            for x, y in ((a, b), (b, a)):
                if x == p and y not in seen:
                    seen.add(y)
                    todo.append(y)
    if goal not in seen:
        raise MazeFormatError(f"{where}: no path in the graph from the start to the finish")


def _named(
    points: dict[str, tuple[float, float]], xy: tuple[float, float], where: str, what: str
) -> str:
    """The graph point at ``xy`` (within 1 cm): the start or finish must be one."""
    for name, (x, y) in points.items():
        if math.hypot(x - xy[0], y - xy[1]) <= 1.0:
            return name
    raise MazeFormatError(
        f"{where}: the {what} ({xy[0]:g}, {xy[1]:g}) cm is not a point of the graph"
    )
