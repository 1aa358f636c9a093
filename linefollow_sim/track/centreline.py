"""A track's centre line read from where it was drawn: a list of points, an SVG path, a
DXF polyline.

Every reader returns a :class:`CentreLine`: points in metres, x east, y north, and whether
the line closes on itself. Bad input is a :class:`TrackSourceError` naming the file (and
the line of a text file); sizes are bounded before anything large is built.

- Points (``.csv``, ``.txt``, ``.xy``, ``.dat``, anything else): one point a line, ``x, y``
  separated by a comma, semicolon, tab or spaces (quoted or not), in mm or cm
  (``units``); ``#`` starts a comment; the first line may be a header (``x,y``). A last
  point equal to the first closes the line.
- SVG (``.svg``, read by ``svgelements``): the first path (or polyline, polygon, line,
  rect, circle, ellipse) in the document, its first sub-path, with its transforms, in the
  document's own lengths (a drawing 200 mm wide is 200 mm wide; bare user units are CSS
  pixels, 96 to the inch). Curves are sampled every millimetre, straight pieces kept as
  they are. SVG's y runs down: it is turned to run north.
- DXF (``.dxf``, read by ``ezdxf``): the first LWPOLYLINE or POLYLINE of the model space,
  its arcs (bulges) sampled to a tenth of a millimetre, in the drawing's ``$INSUNITS``
  (``units`` where the drawing says none).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

from linefollow_sim.errors import InputError

MAX_FILE_BYTES = 50_000_000
MAX_POINTS = 1_000_000
MAX_COORD_M = 100.0  # a track 100 m from its origin is a typo
UNIT_M = {"mm": 0.001, "cm": 0.01}
SAMPLE_M = 0.001  # curves of SVG paths: a point every millimetre
_SPLIT = re.compile(r"[,;\s]+")


class TrackSourceError(InputError):
    """A centre-line source (points, SVG, DXF) cannot be read as a track."""


@dataclass(frozen=True)
class CentreLine:
    """A centre line in metres (x east, y north); ``closed``: the last point joins the first."""

    points: tuple[tuple[float, float], ...]
    closed: bool
    source: str

    def length_m(self) -> float:
        pts = list(self.points) + ([self.points[0]] if self.closed else [])
        return sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))


def read_centre_line(path: Path, units: str = "mm") -> CentreLine:
    """The centre line in ``path``, by its suffix (see the module's docstring)."""
    if units not in UNIT_M:
        raise TrackSourceError(f"units must be mm or cm, got {units!r}")
    if not path.is_file():
        raise TrackSourceError(f"{path}: no such file")
    if path.stat().st_size > MAX_FILE_BYTES:
        raise TrackSourceError(f"{path}: over {MAX_FILE_BYTES // 1_000_000} MB")
    suffix = path.suffix.lower()
    if suffix == ".svg":
        raw, closed = _read_svg(path)
    elif suffix == ".dxf":
        raw, closed = _read_dxf(path, units)
    else:
        raw, closed = _read_points(path, UNIT_M[units])
    return _checked(raw, closed, str(path))


def _checked(raw: list[tuple[float, float]], closed: bool, where: str) -> CentreLine:
    """Finite, bounded points; repeats dropped; a last point on the first closes the line."""
    pts: list[tuple[float, float]] = []
    for x, y in raw:
        if not (abs(x) <= MAX_COORD_M and abs(y) <= MAX_COORD_M):  # NaN fails this too
            raise TrackSourceError(
                f"{where}: point ({x:g}, {y:g}) m is not within {MAX_COORD_M:g} m of the origin"
            )
        if not pts or math.dist(pts[-1], (x, y)) > 1e-9:
            pts.append((x, y))
    if len(pts) > 2 and math.dist(pts[0], pts[-1]) <= 1e-9:
        pts.pop()
        closed = True
    if len(pts) < 2:
        raise TrackSourceError(f"{where}: a centre line needs at least two distinct points")
    return CentreLine(tuple(pts), closed, where)


def _read_points(path: Path, unit_m: float) -> tuple[list[tuple[float, float]], bool]:
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise TrackSourceError(f"{path}: not a text file of points (x, y a line)") from None
    out: list[tuple[float, float]] = []
    first = True
    for number, line in enumerate(text.splitlines(), start=1):
        body = line.split("#", 1)[0].strip()
        if not body:
            continue
        fields = [f.strip("\"'") for f in _SPLIT.split(body) if f]  # CSV may quote
        was_first, first = first, False
        if len(fields) != 2:
            raise TrackSourceError(
                f"{path}:{number}: a point is two numbers (x, y), got {len(fields)} field(s): "
                f"{body[:60]!r}"
            )
        try:
            x, y = float(fields[0]), float(fields[1])
        except ValueError:
            if was_first and not any(c.isdigit() for c in body):
                continue  # a header line: "x,y", "x_mm y_mm"
            bad = next(f for f in fields if not _is_number(f))
            raise TrackSourceError(f"{path}:{number}: {bad[:40]!r} is not a number") from None
        if not (math.isfinite(x) and math.isfinite(y)):
            raise TrackSourceError(f"{path}:{number}: coordinates must be finite, got {body!r}")
        if not (abs(x * unit_m) <= MAX_COORD_M and abs(y * unit_m) <= MAX_COORD_M):
            raise TrackSourceError(
                f"{path}:{number}: point ({fields[0]}, {fields[1]}) is more than "
                f"{MAX_COORD_M:g} m from the origin (read at {unit_m * 1000:g} mm a unit)"
            )
        out.append((x * unit_m, y * unit_m))
        if len(out) > MAX_POINTS:
            raise TrackSourceError(f"{path}: more than {MAX_POINTS} points")
    if not out:
        raise TrackSourceError(f"{path}: no points in it (x, y a line)")
    return out, False


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _read_svg(path: Path) -> tuple[list[tuple[float, float]], bool]:
    try:
        import svgelements as se
    except ImportError:
        raise TrackSourceError(
            f"{path}: reading SVG needs svgelements: pip install 'linefollow-sim[import]'"
        ) from None
    try:
        svg = se.SVG.parse(str(path))
    except Exception as exc:  # svgelements raises whatever its XML parser does
        raise TrackSourceError(f"{path}: not an SVG document ({exc})") from None
    shapes = (se.Path, se.Polyline, se.Polygon, se.SimpleLine, se.Rect, se.Circle, se.Ellipse)
    for element in svg.elements():
        if not isinstance(element, shapes) or isinstance(element, se.SVG):
            continue
        path_el = element if isinstance(element, se.Path) else se.Path(element)
        path_el = path_el.reify()  # transforms into the coordinates
        pts, closed = _svg_subpath(path_el, se)
        if len(pts) >= 2:
            mm_per_px = 25.4 / 96  # svgelements resolves every length to CSS pixels
            return [(x * mm_per_px / 1000, -y * mm_per_px / 1000) for x, y in pts], closed
    raise TrackSourceError(f"{path}: no path in the SVG (a <path>, <polyline> or <polygon>)")


def _svg_subpath(path_el, se) -> tuple[list[tuple[float, float]], bool]:  # noqa: ANN001
    """The first sub-path's points (CSS px, y down): lines as they are, curves sampled."""
    pts: list[tuple[float, float]] = []
    closed = False
    for seg in path_el:
        if isinstance(seg, se.Move):
            if pts:
                break  # a second sub-path: the centre line is the first
            if seg.end is not None:
                pts.append((float(seg.end.x), float(seg.end.y)))
            continue
        if seg.start is None or seg.end is None:
            continue
        if isinstance(seg, se.Close):
            closed = True
            break
        if isinstance(seg, se.Line):
            pts.append((float(seg.end.x), float(seg.end.y)))
            continue
        length_px = float(seg.length())
        n = max(2, min(100_000, math.ceil(length_px * 25.4 / 96 / (SAMPLE_M * 1000))))
        for k in range(1, n + 1):
            p = seg.point(k / n)
            pts.append((float(p.x), float(p.y)))
        if len(pts) > MAX_POINTS:
            raise TrackSourceError("the SVG path has more than a million points")
    return pts, closed


_INSUNITS_M = {1: 0.0254, 2: 0.3048, 4: 0.001, 5: 0.01, 6: 1.0}


def _read_dxf(path: Path, units: str) -> tuple[list[tuple[float, float]], bool]:
    try:
        import ezdxf
        from ezdxf import path as dxf_path
    except ImportError:
        raise TrackSourceError(
            f"{path}: reading DXF needs ezdxf: pip install 'linefollow-sim[import]'"
        ) from None
    try:
        doc = ezdxf.readfile(str(path))
    except (OSError, ezdxf.DXFError) as exc:
        raise TrackSourceError(f"{path}: not a DXF drawing ezdxf can read ({exc})") from None
    code = int(doc.header.get("$INSUNITS", 0))
    unit_m = _INSUNITS_M.get(code, UNIT_M[units])
    for entity in doc.modelspace().query("LWPOLYLINE POLYLINE"):
        closed = bool(
            getattr(entity, "closed" if entity.dxftype() == "LWPOLYLINE" else "is_closed")
        )
        p = dxf_path.make_path(entity)
        # Bounded before sampling: a polyline kilometres long would sample to millions.
        if any(
            not (abs(v.x) * unit_m <= MAX_COORD_M and abs(v.y) * unit_m <= MAX_COORD_M)
            for v in p.control_vertices()
        ):
            raise TrackSourceError(
                f"{path}: the polyline reaches beyond {MAX_COORD_M:g} m of the origin"
            )
        pts = [(float(v.x) * unit_m, float(v.y) * unit_m) for v in p.flattening(0.1e-3 / unit_m)]
        if len(pts) >= 2:
            if len(pts) > MAX_POINTS:
                raise TrackSourceError(f"{path}: the polyline has more than {MAX_POINTS} points")
            return pts, closed
    raise TrackSourceError(f"{path}: no polyline in the DXF's model space (LWPOLYLINE, POLYLINE)")
