"""Reading a junction's ways at any angle from the array (Y junctions, 45-degree branches).

Beyond the paper, whose junctions are right angles. While the array crosses a junction
the robot holds the line's direction by its encoders (``mission/crossing.py``): the array
moves straight along the line it arrived on, its sensors at fixed places across it. A way
leaving the junction centre J at angle phi (0 straight on, positive to the left) is a
straight tape whose centre line crosses the row of sensor i (``lateral`` y_i to the left)
at ``along`` s_J + y_i cot(phi). A sensor off the line it arrived on reads that tape dark
for a stretch of travel, and the middle of that stretch lies on the way's centre line,
whatever the tape's width or the way's angle (the tape is a band of constant width). So:

1. each sensor's dark stretches (their middles) over the crossing, for the sensors
   farther than ``inner_m`` to either side of the middle (nearer, the line arrived on
   covers them);
2. per side, a way is a chain of such middles on neighbouring sensors (each the nearest
   in along to the previous one's, within ``chain_m``);
3. a chain of two or more is fitted by least squares, along = a + b lateral: the way's
   angle is atan2(1, b) to the left (atan2(-1, -b) to the right), J's along position a;
4. the way straight on is the middle sensors' tape still under the array at the end of
   the reading, as the right-angle crossing reads it.

With all ways at right angles this gives 90 degrees to each side and the right-angle
crossing's centre. Plain Python and math (MicroPython); not yet read by the mission
(docs/mapping.md says what is left).
"""

import math


class WayReading:
    """The dark stretches of each sensor over one crossing, and the ways they show."""

    def __init__(
        self, lateral_m: tuple[float, ...], line_width_m: float, chain_m: float = 0.03
    ) -> None:
        self.lateral_m = lateral_m  # each sensor's place left of the board's centre line
        self.inner_m = 0.5 * line_width_m + 0.25 * line_width_m  # the line arrived on, and play
        self.chain_m = chain_m  # neighbouring middles of one way differ by at most this (m)
        # where each sensor's dark stretch began (m; None: not dark), and the middles of
        # its closed stretches
        self.started: list[float | None] = [None] * len(lateral_m)
        self.middles: list[list[float]] = [[] for _ in lateral_m]
        self.last_mask = 0
        self.centre_m = 0.0  # J's along position, once :meth:`ways` has fitted it

    def add(self, along_m: float, mask: int) -> None:
        """One tick: the array ``along_m`` along the line held, sensor i dark in bit i."""
        for i in range(len(self.lateral_m)):
            dark = mask >> i & 1
            began = self.started[i]
            if dark and began is None:
                self.started[i] = along_m
            elif not dark and began is not None:
                self.middles[i].append(0.5 * (began + along_m))
                self.started[i] = None
        self.last_mask = mask

    def ways(self, centre_m: float, side_m: float = 0.0) -> list[float]:
        """The ways out (rad, 0 straight on, left positive), from the right round to the
        left; ``centre_m``: J's along position if no side way shows it (else refitted from
        them: :attr:`centre_m`); ``side_m``: the board's centre line that far left of the
        line arrived on (the crossing's side offset), which moves every sensor's lateral."""
        fits: list[tuple[bool, float, float, int]] = []
        for left in (False, True):
            for chain in self._chains(left, side_m):
                fit = _line(chain)
                if fit is not None:
                    fits.append((left, fit[0], fit[1], len(chain)))
        out: list[float] = []
        num = den = 0.0
        for left, a, b, n in fits:
            out.append(math.atan2(1.0, b) if left else math.atan2(-1.0, -b))
            num += n * a
            den += n
        self.centre_m = num / den if den > 0 else centre_m
        if self._straight():
            out.append(0.0)
        out.sort()
        return out

    def _straight(self) -> bool:
        """Tape under the middle sensors as the reading ends: a way straight on."""
        for i in range(len(self.lateral_m)):
            if abs(self.lateral_m[i]) < self.inner_m and self.last_mask >> i & 1:
                return True
        return False

    def _chains(self, left: bool, side_m: float) -> list[list[tuple[float, float]]]:
        """Per side, the middles linked outwards sensor by sensor: (lateral, along) lists
        (lateral from the line arrived on)."""
        lat = [y + side_m for y in self.lateral_m]
        order: list[tuple[float, int]] = []
        for i in range(len(lat)):
            if lat[i] > self.inner_m if left else lat[i] < -self.inner_m:
                order.append((abs(lat[i]), i))
        order.sort()
        chains: list[list[tuple[float, float]]] = []
        for _, i in order:
            y = lat[i]
            taken: list[int] = []  # chains this sensor extended already
            for x in self.middles[i]:
                best = -1
                best_d = self.chain_m
                for k in range(len(chains)):
                    last = chains[k][-1]
                    d = abs(last[1] - x)
                    if k not in taken and last[0] != y and d <= best_d:
                        best, best_d = k, d
                if best < 0:
                    best = len(chains)
                    chains.append([])
                chains[best].append((y, x))
                taken.append(best)
        return chains


def _line(points: list[tuple[float, float]]) -> tuple[float, float] | None:
    """(a, b) of along = a + b lateral through (lateral, along) points, least squares
    (None: fewer than two sensors)."""
    n = len(points)
    if n < 2:
        return None
    my = mx = 0.0
    for y, x in points:
        my += y
        mx += x
    my /= n
    mx /= n
    syy = sxy = 0.0
    for y, x in points:
        syy += (y - my) * (y - my)
        sxy += (y - my) * (x - mx)
    if syy <= 0.0:
        return None
    b = sxy / syy
    return mx - b * my, b


# Section III's Direction for ways at any angle: east 1, north 2, west 3, south 4 as the
# paper numbers them, and every angle between by its share of a quarter turn (north-east
# 1.5): "Values can be different, but increment must be in a cyclic order" (mod 4).
QUARTER = math.pi / 2


def direction_value(angle_rad: float) -> float:
    """The Direction (1 <= d < 5, cyclic mod 4) of a heading (rad, 0 east, counter-
    clockwise); the axes give exactly 1, 2, 3, 4."""
    q = math.fmod(angle_rad / QUARTER, 4.0)
    if q < 0.0:
        q += 4.0
    v = q + 1.0
    return 1.0 if v >= 5.0 else v


def value_angle(direction: float) -> float:
    """The heading (rad, counter-clockwise from east) of a Direction value."""
    return (direction - 1.0) * QUARTER


def turn_between(direction: float, new_direction: float) -> float:
    """The turn (rad, left positive, in (-pi, pi]) from one Direction to another."""
    d = math.fmod(new_direction - direction, 4.0)
    if d > 2.0:
        d -= 4.0
    elif d <= -2.0:
        d += 4.0
    return d * QUARTER


def same_direction(a: float, b: float, tolerance_rad: float) -> bool:
    """Whether two Direction values are one way (within ``tolerance_rad``, mod a turn):
    the map's match of a way seen again, at any angle."""
    return abs(turn_between(a, b)) <= tolerance_rad


# A way out at an angle other than a right angle travels as a string, as the right-angle
# ways do ("left", "straight", "right"): its angle in whole degrees, left positive, signed
# ("+45", "-30"); the navigator's contract and the reports keep their types.
def angle_way(angle_rad: float) -> str:
    """The way token of a way out ``angle_rad`` (rad, left positive) off straight on."""
    deg = int(math.floor(math.degrees(angle_rad) + 0.5))
    return ("+" if deg >= 0 else "-") + str(abs(deg))


def way_angle(way: str) -> float:
    """The angle (rad, left positive, in (-pi, pi]) of a way: an angle token or one of
    "straight" 0, "left" pi/2, "right" -pi/2, "back" pi."""
    if way == "straight":
        return 0.0
    if way == "left":
        return QUARTER
    if way == "right":
        return -QUARTER
    if way == "back":
        return math.pi
    return math.radians(int(way))


def is_angle_way(way: str) -> bool:
    """Whether ``way`` is an angle token (not one of the right-angle ways)."""
    return way[:1] in ("+", "-")


def absolute_value(direction: float, way: str) -> float:
    """The Direction of a relative way (an angle token or a right-angle way) for a robot
    heading along Direction ``direction`` (an axis gives exactly 1, 2, 3 or 4)."""
    v = direction_value(value_angle(direction) + way_angle(way))
    r = math.floor(v + 0.5)
    if abs(v - r) < 1e-9:  # on an axis: the paper's integer
        return int(r) if r < 5 else 1
    return v


def relative_name(direction: float, new_direction: float) -> str:
    """The relative way from Direction ``direction`` to ``new_direction``: a right-angle
    way when the turn is a multiple of a quarter, else its angle token."""
    turn = turn_between(direction, new_direction)
    q = math.floor(turn / QUARTER + 0.5)
    if abs(turn - q * QUARTER) < 1e-9:
        return ("straight", "left", "back", "right")[int(q) % 4]
    return angle_way(turn)


# The map matches a way at another angle than a right angle within this: under half the
# least angle between two ways of a point (33.1 degrees for 1.9 cm tape, the format's).
WAY_TOLERANCE_RAD = math.radians(15.0)


def nearest_way(way: str, ways: frozenset, tolerance_rad: float = WAY_TOLERANCE_RAD) -> str | None:
    """The way of ``ways`` nearest in angle to ``way`` within ``tolerance_rad`` (None:
    none is): a way read again a degree or two off the map's."""
    if way in ways:
        return way
    target = way_angle(way)
    best = None
    best_d = tolerance_rad
    for w in ways:
        d = abs(math.atan2(math.sin(way_angle(w) - target), math.cos(way_angle(w) - target)))
        if d <= best_d:
            best, best_d = w, d
    return best


def angled_turn_cost_s(turn: str, side_s: float, back_s: float) -> float:
    """A turn's cost at any angle (s): a quarter turn's ``side_s`` scaled by the angle up
    to a quarter, then towards turning round's ``back_s`` (the turn in place is most of
    it: its time grows with the angle)."""
    a = abs(way_angle(turn))
    if a <= QUARTER:
        return side_s * a / QUARTER
    return side_s + (back_s - side_s) * (a - QUARTER) / QUARTER


# A turn to an angle takes the line under the centre once the encoders' turn is within
# this of the way's angle (the ways at a point lie at least 33 degrees apart: the line
# taken is the nearest to the target).
ANGLE_TOLERANCE_RAD = math.radians(15.0)


def turn_window(
    way: str, ahead_m: float = 0.0, side_m: float = 0.0, offset_m: float = 0.04
) -> tuple[int, float, float]:
    """(direction +1 left / -1 right, least turn, most turn) in rad for a turn to the
    angle token ``way``: the line is taken between them.

    The array, ``offset_m`` ahead of the axle, meets the way's line where it crosses its
    circle round the axle: with the junction ``ahead_m`` ahead of the axle and the axle
    ``side_m`` left of the line (the junction that far to its right), the array's centre
    lies on the way (angle phi) at the turn theta with
    offset sin(phi - theta) = ahead sin(phi) + side cos(phi) (a centimetre short of the
    junction turns a 135-degree way's line 10 degrees nearer on a 4 cm array)."""
    phi = way_angle(way)
    k = (ahead_m * math.sin(phi) + side_m * math.cos(phi)) / offset_m
    k = max(-0.9, min(0.9, k))
    target = phi - math.asin(k)
    a = abs(target)
    return (1 if target > 0 else -1), max(0.0, a - ANGLE_TOLERANCE_RAD), a + ANGLE_TOLERANCE_RAD


def turned_by(way: str, along_m: float, side_m: float) -> tuple[float, float]:
    """Where a point lies after a turn by the angle token ``way`` (as
    ``turning.turned_offsets``): (ahead, to the left) of the axle, for a point that lay
    ``along_m`` ahead of it, on a line the axle was ``side_m`` to the left of: the point
    (along, -side) rotated by the turn."""
    theta = way_angle(way)
    c, sn = math.cos(theta), math.sin(theta)
    return along_m * c - side_m * sn, -along_m * sn - side_m * c


def canonical(ways: set, direction: float, tolerance_rad: float = WAY_TOLERANCE_RAD) -> float:
    """The value of ``ways`` within ``tolerance_rad`` of ``direction``, else itself."""
    for w in ways:
        if same_direction(w, direction, tolerance_rad):
            return w
    return direction


def same_ways(a: set, b: set, tolerance_rad: float = WAY_TOLERANCE_RAD) -> bool:
    """Whether two sets of Directions agree one for one within ``tolerance_rad``."""
    if len(a) != len(b):
        return False
    return all(any(same_direction(w, v, tolerance_rad) for v in b) for w in a)
