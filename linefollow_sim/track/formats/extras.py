"""A contest floor's extras in a track file: start and stop boxes, gaps, decoy tape.

    [[boxes]]                  # at most one start box and one stop box
    role = "start"             # start | stop
    centre = [x_cm, y_cm]
    size = [25, 40]            # cm: across its heading, along it (tape centre to centre)
    heading = 90               # degrees: the way the robot drives through it

    gaps = [["A", "B", 30, 4]] # maze files: 4 cm without tape, 30 cm along edge A-B from A
    decoys = [[[x, y], [x, y], ...], ...]   # maze files: tape that is not the line (fork
                               # stubs, fake parallel lines): polylines in cm

Every number is checked (finite, sizes positive and bounded, the box on the floor), the
counts are bounded, and every error names the file and the key.
"""

from __future__ import annotations

import math
from typing import Any

from linefollow_sim.errors import MazeFormatError
from linefollow_sim.track.boxes import ROLES, START, STOP, Box
from linefollow_sim.track.formats.keys import unknown_keys_text

BOX_KEYS = {"role", "centre", "size", "heading"}
MAX_BOX_CM = 500.0  # a box larger than 5 m is a typo
MIN_BOX_CM = 5.0  # and one smaller than 5 cm holds no robot
MAX_GAPS = 1000
MAX_GAP_CM = 20.0
MAX_DECOYS = 500
MAX_DECOY_POINTS = 500
MAX_COORD_CM = 1e5
FLOOR_MARGIN_CM = 15.0  # a maze's floor: its points +- this (raster.DEFAULT_MARGIN_M)

Point = tuple[float, float]


def _num(v: Any, where: str, key: str) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise MazeFormatError(f"{where}: '{key}' must be a number, got {v!r:.40}")
    try:
        x = float(v)
    except OverflowError:
        raise MazeFormatError(f"{where}: '{key}' is far too large") from None
    if not math.isfinite(x) or abs(x) > MAX_COORD_CM:
        raise MazeFormatError(f"{where}: '{key}' must be a finite number within 1 km, got {v!r}")
    return x


def _pair(v: Any, where: str, key: str) -> Point:
    if not isinstance(v, list) or len(v) != 2:
        raise MazeFormatError(f"{where}: '{key}' must be [x, y] numbers, got {v!r:.60}")
    return _num(v[0], where, f"{key}[0]"), _num(v[1], where, f"{key}[1]")


def box_roles(data: dict[str, Any], where: str) -> list[str]:
    """The roles of the file's ``[[boxes]]``, in order, after checking the array's shape
    (an array of at most two tables, each with a known role, one of each at most): a
    floor's kind (a start box makes it a contest floor) is read from them before its
    line is checked."""
    raw = data.get("boxes", [])
    if not isinstance(raw, list):
        raise MazeFormatError(f"{where}: 'boxes' must be an array of tables ([[boxes]])")
    if len(raw) > len(ROLES):
        raise MazeFormatError(
            f"{where}: 'boxes' has {len(raw)} boxes; at most {len(ROLES)} (one start, one stop)"
        )
    roles: list[str] = []
    for i, b in enumerate(raw):
        key = f"boxes[{i}]"
        if not isinstance(b, dict):
            raise MazeFormatError(f"{where}: '{key}' must be a table (role, centre, size, heading)")
        unknown = sorted(set(b) - BOX_KEYS)
        if unknown:
            raise MazeFormatError(
                f"{where}: '{key}': unknown key(s): {unknown_keys_text(unknown, BOX_KEYS)}"
            )
        missing = [k for k in ("role", "centre", "size") if k not in b]
        if missing:
            raise MazeFormatError(f"{where}: '{key}' needs {', '.join(missing)}")
        role = b["role"]
        if not isinstance(role, str) or role not in ROLES:
            raise MazeFormatError(f"{where}: '{key}.role' must be start or stop, got {role!r:.40}")
        if role in roles:
            raise MazeFormatError(f"{where}: '{key}': a second {role} box (one of each at most)")
        roles.append(role)
    return roles


def boxes_from(
    data: dict[str, Any],
    where: str,
    floor_cm: tuple[float, float, float, float],
    line_width_cm: float,
    floor_text: str,
    start_cm: Point | None = None,
) -> tuple[Box, ...]:
    """The file's ``[[boxes]]``, checked, in m; each box with its outline's tape must lie
    within ``floor_cm`` (x0, y0, x1, y1), which ``floor_text`` names in an error; the
    start box must hold ``start_cm`` (the start, when given), and the boxes must not
    overlap (their outlines' tape included)."""
    roles = box_roles(data, where)
    out: list[Box] = []
    for i, (b, role) in enumerate(zip(data.get("boxes", []), roles)):
        key = f"boxes[{i}]"
        cx, cy = _pair(b["centre"], where, f"{key}.centre")
        w, length = _pair(b["size"], where, f"{key}.size")
        for label, v in (("size[0]", w), ("size[1]", length)):
            if not MIN_BOX_CM <= v <= MAX_BOX_CM:
                raise MazeFormatError(
                    f"{where}: '{key}.{label}' must be from {MIN_BOX_CM:g} to {MAX_BOX_CM:g} cm, "
                    f"got {v:g}"
                )
        heading = _num(b.get("heading", 0.0), where, f"{key}.heading")
        if abs(heading) > 360.0:
            raise MazeFormatError(f"{where}: '{key}.heading' must be within +-360 degrees")
        cm = 0.01
        box = Box(role, cx * cm, cy * cm, w * cm, length * cm, math.radians(heading))
        x0, y0, x1, y1 = (v / cm for v in box.bounds_m(line_width_cm * cm / 2))
        fx0, fy0, fx1, fy1 = floor_cm
        if x0 < fx0 - 1e-6 or y0 < fy0 - 1e-6 or x1 > fx1 + 1e-6 or y1 > fy1 + 1e-6:
            raise MazeFormatError(
                f"{where}: '{key}' ({role} box at ({cx:g}, {cy:g}) cm, {w:g} x {length:g} cm) "
                f"reaches ({x0:.1f}, {y0:.1f})-({x1:.1f}, {y1:.1f}) cm: off the floor "
                f"({floor_text})"
            )
        if role == START and start_cm is not None and not box.contains(*(v * cm for v in start_cm)):
            raise MazeFormatError(
                f"{where}: '{key}' (start box at ({cx:g}, {cy:g}) cm, {w:g} x {length:g} cm) "
                f"does not hold the start ({start_cm[0]:g}, {start_cm[1]:g}) cm: the robot "
                "starts inside its start box"
            )
        grow = line_width_cm * cm / 2
        if out and overlap(out[0], box, grow):
            raise MazeFormatError(
                f"{where}: '{key}' ({role} box at ({cx:g}, {cy:g}) cm) and 'boxes[0]' (the "
                f"{out[0].role} box) overlap, their outlines' tape included: keep them apart"
            )
        out.append(box)
    return tuple(out)


def overlap(a: Box, b: Box, grow_m: float) -> bool:
    """Whether two boxes, each grown by ``grow_m``, overlap (or touch): no side of either
    separates them (the separating axis test for two rectangles)."""
    ca, cb = a.corners(grow_m), b.corners(grow_m)
    for box in (a, b):
        for ux, uy in (
            (math.cos(box.heading_rad), math.sin(box.heading_rad)),
            (-math.sin(box.heading_rad), math.cos(box.heading_rad)),
        ):
            pa = [x * ux + y * uy for x, y in ca]
            pb = [x * ux + y * uy for x, y in cb]
            if max(pa) < min(pb) or max(pb) < min(pa):
                return False
    return True


def holds_line(box: Box, polylines: list[list[Point]]) -> bool:
    """Whether some of the line (``polylines``, m) runs inside ``box``: each segment
    clipped to the box in its own frame (Liang-Barsky), so the cost is one test a segment
    however long the line."""
    ha, hw = box.length_m / 2, box.width_m / 2
    for line in polylines:
        for pa, pb in zip(line, line[1:]):
            (a0, c0), (a1, c1) = box.local(*pa), box.local(*pb)
            lo, hi = 0.0, 1.0
            for p, q in (
                (a0 - a1, a0 + ha),
                (a1 - a0, ha - a0),
                (c0 - c1, c0 + hw),
                (c1 - c0, hw - c0),
            ):
                if p == 0.0:
                    if q < 0.0:
                        lo, hi = 1.0, 0.0  # parallel to this side and outside it
                    continue
                r = q / p
                if p < 0.0:
                    lo = max(lo, r)
                else:
                    hi = min(hi, r)
            if lo <= hi:
                return True
    return False


def gaps_apart(gaps: list[tuple[str, str, float, float]], where: str) -> None:
    """Refuse two gaps (``gaps[i]``: a, b, from_m, length_m along the edge's own way) that
    overlap or touch on an edge: together they would be one longer stretch without tape
    than a gap may be."""
    by_edge: dict[tuple[str, str], list[tuple[float, float, int]]] = {}
    for i, (a, b, at, length) in enumerate(gaps):
        by_edge.setdefault((a, b), []).append((at, at + length, i))
    for (a, b), spans in by_edge.items():
        spans.sort()
        for (s0, e0, i), (s1, e1, j) in zip(spans, spans[1:]):
            if s1 <= e0 + 1e-9:
                first, second = sorted((i, j))
                raise MazeFormatError(
                    f"{where}: 'gaps[{second}]' and 'gaps[{first}]' overlap or touch on edge "
                    f"{a}-{b} ({s0 * 100:g}-{e0 * 100:g} and {s1 * 100:g}-{e1 * 100:g} cm from "
                    f"{a}): together {(max(e0, e1) - s0) * 100:g} cm without tape; keep gaps "
                    f"apart (each at most {MAX_GAP_CM:g} cm)"
                )


def gaps_from(
    data: dict[str, Any], where: str, lengths_cm: dict[tuple[str, str], float]
) -> tuple[tuple[str, str, float, float], ...]:
    """``gaps = [[a, b, from_cm, length_cm], ...]`` on the maze's edges (``lengths_cm``:
    each edge's length, keyed both ways), in m."""
    raw = data.get("gaps", [])
    if not isinstance(raw, list) or len(raw) > MAX_GAPS:
        raise MazeFormatError(f"{where}: 'gaps' must be an array of at most {MAX_GAPS} gaps")
    out = []
    for i, g in enumerate(raw):
        key = f"gaps[{i}]"
        if not isinstance(g, list) or len(g) != 4 or not all(isinstance(v, str) for v in g[:2]):
            raise MazeFormatError(
                f"{where}: '{key}' must be [a, b, from_cm, length_cm], got {g!r:.60}"
            )
        a, b = g[0], g[1]
        if (a, b) not in lengths_cm:
            raise MazeFormatError(f"{where}: '{key}': no edge {a}-{b}")
        at, length = _num(g[2], where, f"{key}[2]"), _num(g[3], where, f"{key}[3]")
        if not 0 < length <= MAX_GAP_CM:
            raise MazeFormatError(
                f"{where}: '{key}[3]' (the gap's length) must be > 0 and <= {MAX_GAP_CM:g} cm"
            )
        if at < 0 or at + length > lengths_cm[(a, b)]:
            raise MazeFormatError(
                f"{where}: '{key}': the gap {at:g}-{at + length:g} cm does not lie on edge "
                f"{a}-{b} ({lengths_cm[(a, b)]:.1f} cm long)"
            )
        out.append((a, b, at / 100, length / 100))
    return tuple(out)


def decoys_from(
    data: dict[str, Any], where: str, floor_cm: tuple[float, float, float, float]
) -> tuple[tuple[Point, ...], ...]:
    """``decoys``: polylines of tape that is not the line (cm, within ``floor_cm``), in m."""
    raw = data.get("decoys", [])
    if not isinstance(raw, list) or len(raw) > MAX_DECOYS:
        raise MazeFormatError(
            f"{where}: 'decoys' must be an array of at most {MAX_DECOYS} polylines"
        )
    out = []
    fx0, fy0, fx1, fy1 = floor_cm
    for i, line in enumerate(raw):
        key = f"decoys[{i}]"
        if not isinstance(line, list) or not 2 <= len(line) <= MAX_DECOY_POINTS:
            raise MazeFormatError(
                f"{where}: '{key}' must be a polyline of 2 to {MAX_DECOY_POINTS} [x, y] points"
            )
        pts = [_pair(p, where, f"{key}[{k}]") for k, p in enumerate(line)]
        for k, (x, y) in enumerate(pts):
            if not (fx0 <= x <= fx1 and fy0 <= y <= fy1):
                raise MazeFormatError(f"{where}: '{key}[{k}]' ({x:g}, {y:g}) cm is off the floor")
        out.append(tuple((x / 100, y / 100) for x, y in pts))
    return tuple(out)


MAX_FOUND = 50  # rectangular holes in a picture: more is no contest floor
MIN_HOLE_CM = 3.0  # a hole narrower than this is no part of a box


def find_boxes(
    tape: Any,
    mm_per_px: float,
    line_width_cm: float,
    start: tuple[float, float, float],
    where: str,
) -> tuple[Box, ...]:
    """Start and stop boxes found in an image track's picture (``boxes = "find"``): the
    rectangular holes in its tape (a box's outline encloses one, or two where the line
    runs through it), holes side by side joined, each grown by half the tape's width to
    its tape's centre line. The box holding the start (x_cm, y_cm, heading_rad) is the
    start box, heading along the start heading's nearer side; exactly one other must be
    found, the stop box. ``tape``: a boolean image, rows south."""
    import cv2
    import numpy as np

    mask = np.ascontiguousarray(tape, dtype=np.uint8)
    px_cm = mm_per_px / 10
    contours, hierarchy = cv2.findContours(mask, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_SIMPLE)
    holes: list[Any] = []
    for k, c in enumerate(contours):
        if hierarchy is None or hierarchy[0][k][3] < 0:
            continue  # an outer contour: tape, not a hole in it
        (_, _), (w, h), _ = cv2.minAreaRect(c)
        if min(w, h) * px_cm < MIN_HOLE_CM or cv2.contourArea(c) < 0.9 * w * h:
            continue
        holes.append(c.reshape(-1, 2))
        if len(holes) > MAX_FOUND:
            raise MazeFormatError(
                f"{where}: 'boxes' = \"find\": over {MAX_FOUND} rectangles in the picture; "
                "give the boxes as [[boxes]] tables"
            )
    groups = [[h] for h in holes]
    merged = True
    while merged:  # join holes side by side that together fill a rectangle
        merged = False
        for i in range(len(groups)):
            for j in range(i + 1, len(groups)):
                pts = np.concatenate(groups[i] + groups[j]).astype(np.float32)
                (_, _), (w, h), _ = cv2.minAreaRect(pts)
                inner = sum(cv2.contourArea(c.astype(np.float32)) for c in groups[i] + groups[j])
                strip = max(w, h) * line_width_cm / px_cm * 1.5
                if inner + strip >= 0.95 * w * h:
                    groups[i] = groups[i] + groups.pop(j)
                    merged = True
                    break
            if merged:
                break
    rows = mask.shape[0]
    found = []
    for g in groups:
        (cx, cy), (w, h), angle = cv2.minAreaRect(np.concatenate(g).astype(np.float32))
        # To world cm (y north), the tape's centre line half a width out.
        x_cm, y_cm = (cx + 0.5) * px_cm, (rows - cy - 0.5) * px_cm  # pixel centres
        long_cm, short_cm = max(w, h) * px_cm + line_width_cm, min(w, h) * px_cm + line_width_cm
        long_deg = -angle if w >= h else -(angle + 90.0)  # image rows run south
        found.append((x_cm, y_cm, short_cm, long_cm, math.radians(long_deg)))
    sx, sy, sh = start
    inside = [
        f
        for f in found
        if Box(START, f[0] / 100, f[1] / 100, f[2] / 100, f[3] / 100, f[4]).contains(
            sx / 100, sy / 100
        )
    ]
    if len(found) != 2 or len(inside) != 1:
        raise MazeFormatError(
            f"{where}: 'boxes' = \"find\": found {len(found)} box(es) in the picture, "
            f"{len(inside)} holding the start; a start box round the start and one stop box "
            "are needed (or give them as [[boxes]] tables)"
        )
    out = []
    for f in found:
        x, y, w, length, heading = f
        role = START if f is inside[0] else STOP
        if role == START and math.cos(heading - sh) < 0:
            heading += math.pi  # through the start box the way the robot starts
        heading = math.atan2(math.sin(heading), math.cos(heading))
        out.append(Box(role, x / 100, y / 100, w / 100, length / 100, heading))
    return tuple(sorted(out, key=lambda b: b.role))
