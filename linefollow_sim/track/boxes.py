"""Start and stop boxes: the rectangles a line-following contest draws on its floor.

A box has a centre, a size (``width_m`` across its heading, ``length_m`` along it: the
contest's 25 x 40 cm box is 0.25 x 0.40) and a heading (the way the robot drives through
it). Its size is measured between the centre lines of its outline's tape. The robot starts
in the start box; its run ends well when the whole chassis footprint lies inside the stop
box and the robot has stopped. All lengths m, angles rad (a file's cm and degrees are
converted on load, :mod:`linefollow_sim.track.formats.extras`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

START, STOP = "start", "stop"
ROLES = (START, STOP)

Point = tuple[float, float]


@dataclass(frozen=True)
class Box:
    """A rectangle on the floor (m, rad); see the module's docstring."""

    role: str  # start | stop
    x_m: float
    y_m: float
    width_m: float  # across the heading
    length_m: float  # along the heading
    heading_rad: float

    def local(self, x_m: float, y_m: float) -> Point:
        """(along, across) of a world point in the box's frame (its centre the origin,
        ``along`` on its heading, ``across`` to its left)."""
        dx, dy = x_m - self.x_m, y_m - self.y_m
        c, s = math.cos(self.heading_rad), math.sin(self.heading_rad)
        return dx * c + dy * s, -dx * s + dy * c

    def world(self, along_m: float, across_m: float) -> Point:
        """Inverse of :meth:`local`."""
        c, s = math.cos(self.heading_rad), math.sin(self.heading_rad)
        return self.x_m + along_m * c - across_m * s, self.y_m + along_m * s + across_m * c

    def corners(self, grow_m: float = 0.0) -> list[Point]:
        """The four corners (counter-clockwise from the rear right), the box grown by
        ``grow_m`` on every side."""
        a, w = self.length_m / 2 + grow_m, self.width_m / 2 + grow_m
        return [self.world(-a, -w), self.world(a, -w), self.world(a, w), self.world(-a, w)]

    def outside_m(self, x_m: float, y_m: float) -> float:
        """How far a world point lies outside the box (0 inside or on its edge)."""
        along, across = self.local(x_m, y_m)
        da = max(0.0, abs(along) - self.length_m / 2)
        dc = max(0.0, abs(across) - self.width_m / 2)
        return math.hypot(da, dc)

    def contains(self, x_m: float, y_m: float) -> bool:
        return self.outside_m(x_m, y_m) == 0.0

    def footprint_outside_m(self, outline: list[Point]) -> float:
        """How far the farthest corner of a (convex) outline lies outside the box: 0 when
        the whole outline is inside (a convex outline is inside when its corners are)."""
        return max(self.outside_m(x, y) for x, y in outline)

    def bounds_m(self, grow_m: float = 0.0) -> tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) of the box grown by ``grow_m``."""
        xs, ys = zip(*self.corners(grow_m))
        return min(xs), min(ys), max(xs), max(ys)

    def as_dict(self) -> dict[str, Any]:
        """The box for a report (cm, degrees)."""
        return {
            "role": self.role,
            "centre_cm": [round(self.x_m * 100, 3), round(self.y_m * 100, 3)],
            "size_cm": [round(self.width_m * 100, 3), round(self.length_m * 100, 3)],
            "heading_deg": round(math.degrees(self.heading_rad), 3),
        }


def footprint(
    pose: tuple[float, float, float], front_m: float, rear_m: float, half_width_m: float
) -> list[Point]:
    """The corners of a robot's rectangular outline at ``pose`` (axle midpoint, heading):
    ``front_m`` ahead of the axle, ``rear_m`` behind it, ``half_width_m`` either side."""
    x, y, h = pose
    c, s = math.cos(h), math.sin(h)
    out = []
    for along, across in (
        (-rear_m, -half_width_m),
        (front_m, -half_width_m),
        (front_m, half_width_m),
        (-rear_m, half_width_m),
    ):
        out.append((x + along * c - across * s, y + along * s + across * c))
    return out


STOPPED_MPS = 0.02  # below this true speed the robot has stopped


def stop_box_verdict(
    box: Box, outline: list[Point], speed_mps: float
) -> tuple[bool, str, dict[str, Any]]:
    """(ok, reason, detail): the run ends well when the chassis outline (its corners,
    world m) lies wholly inside the stop box and the robot has stopped (true speed below
    ``STOPPED_MPS``); the reason says how far out, or how fast."""
    out_m = box.footprint_outside_m(outline)
    detail = {
        "inside": out_m == 0.0,
        "outside_cm": round(out_m * 100, 2),
        "speed_mps": round(speed_mps, 4),
        "box": box.as_dict(),
        "footprint_cm": [[round(x * 100, 2), round(y * 100, 2)] for x, y in outline],
    }
    if out_m > 0.0:
        far = max(outline, key=lambda p: box.outside_m(*p))
        reason = (
            f"the chassis is not wholly inside the stop box: a corner at ({far[0] * 100:.1f}, "
            f"{far[1] * 100:.1f}) cm is {out_m * 100:.1f} cm out"
        )
        return False, reason, detail
    if speed_mps >= STOPPED_MPS:
        return False, f"in the stop box but still moving ({speed_mps:.3f} m/s)", detail
    return True, "", detail
