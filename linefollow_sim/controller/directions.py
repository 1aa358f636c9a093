"""Absolute directions (Section III: east 1, north 2, west 3, south 4) and plane geometry.

Plain Python: ``math.hypot`` does not exist in MicroPython, so lengths are written out
(the same expression on both, hence the same bits).
"""

import math

from linefollow_sim.controller.vocab import BACK, LEFT, RIGHT, STRAIGHT

EAST, NORTH, WEST, SOUTH = 1, 2, 3, 4
UNIT: dict[float, tuple[float, float]] = {
    EAST: (1.0, 0.0),
    NORTH: (0.0, 1.0),
    WEST: (-1.0, 0.0),
    SOUTH: (0.0, -1.0),
}
_RELATIVE_TURN = {0: STRAIGHT, 1: LEFT, 2: BACK, 3: RIGHT}  # (new - old) mod 4
_TO_ABSOLUTE = {STRAIGHT: 0, LEFT: 1, BACK: 2, RIGHT: 3}  # added to the heading, mod 4


def length(dx: float, dy: float) -> float:
    """Euclidean length of (dx, dy)."""
    return math.sqrt(dx * dx + dy * dy)


def relative_turn(heading: float, new_heading: float) -> str:
    """The turn from absolute direction ``heading`` to ``new_heading`` (Directions at any
    angle, Section III's numbers with every angle between: an angle token off the axes,
    see :mod:`linefollow_sim.controller.way_angles`)."""
    if type(heading) is int and type(new_heading) is int:
        return _RELATIVE_TURN[(new_heading - heading) % 4]
    from linefollow_sim.controller.way_angles import relative_name

    return relative_name(heading, new_heading)


def absolute(heading: float, way: str) -> float:
    """The absolute direction (1..4, or any value between for ways at other angles) of a
    relative way for a robot heading ``heading``."""
    if type(heading) is int and way in _TO_ABSOLUTE:
        return (heading - 1 + _TO_ABSOLUTE[way]) % 4 + 1
    from linefollow_sim.controller.way_angles import absolute_value

    return absolute_value(heading, way)


def unit(direction: float) -> tuple:
    """The unit vector (east, north) of a Direction: the axes' exact, else cos and sin."""
    u = UNIT.get(direction)
    if u is not None:
        return u
    angle = (direction - 1) * (math.pi / 2)
    return math.cos(angle), math.sin(angle)


def opposite(direction: float) -> float:
    if type(direction) is int:
        return (direction + 1) % 4 + 1
    from linefollow_sim.controller.way_angles import opposite_value

    return opposite_value(direction)


def heading_axis(heading_rad: float) -> int:
    """The absolute direction nearest a heading (rad, 0 east, counter-clockwise)."""
    return round(heading_rad / (math.pi / 2)) % 4 + 1
