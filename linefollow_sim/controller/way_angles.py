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
crossing's centre. Plain Python and math (MicroPython). The mission's phase ``angled``
reads junctions with it; the second half of the module is the map's on such a maze (the
heading checked against the encoders', ways paired in order round a point, a point named
again), which ``MappingNavigator`` calls where its ``angled`` is set: imported only there,
it leaves the right-angle firmware's bytecode as it was (docs/mapping.md).
"""

import math

from linefollow_sim.controller.line_sensor import dark_runs
from linefollow_sim.controller.vocab import BACK, STOP_HERE, STRAIGHT


class WayReading:
    """The dark stretches of each sensor over one crossing, and the ways they show."""

    def __init__(
        self, lateral_m: tuple[float, ...], line_width_m: float, chain_m: float = 0.03
    ) -> None:
        self.lateral_m = lateral_m  # each sensor's place left of the board's centre line
        self.inner_m = 0.5 * line_width_m + 0.25 * line_width_m  # the line arrived on, and play
        self.chain_m = chain_m  # neighbouring middles of one way differ by at most this (m)
        # The least angle two tapes can leave a point at and be seen as two: their centre
        # lines a tape width apart at the array's half-span H from it, 2 asin(w / 2H)
        # (the maze format's rule, track/formats/maze.py; 33.1 degrees for 1.9 cm tape
        # and the 3pi+'s array).
        half = max(abs(y) for y in lateral_m)
        self.least_rad = 2.0 * math.asin(min(1.0, line_width_m / (2.0 * half)))
        # A chain split in two ways nearer than that, less the split's reading error (4
        # degrees), is one way whose edge lines the corner's tape bent (docs/mapping.md).
        self.parted_rad = self.least_rad - SPLIT_ERROR_RAD
        # where each sensor's dark stretch began (m; None: not dark), and the middles of
        # its closed stretches
        self.started: list[float | None] = [None] * len(lateral_m)
        self.middles: list[list[float]] = [[] for _ in lateral_m]
        self.spans: list[list[tuple[float, float]]] = [[] for _ in lateral_m]  # (began, ended)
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
                self.spans[i].append((began, along_m))
                self.started[i] = None
        self.last_mask = mask

    def ways(self, centre_m: float, side_m: float = 0.0) -> list[float]:
        """The ways out (rad, 0 straight on, left positive), from the right round to the
        left; ``centre_m``: J's along position if no side way shows it (else refitted from
        them: :attr:`centre_m`); ``side_m``: the board's centre line that far left of the
        line arrived on (the crossing's side offset), which moves every sensor's lateral."""
        fits: list[tuple[bool, float, float, int]] = []
        for left in (False, True):
            chains = self._chains(left, side_m)
            lone = [c[0] for c in chains if len(c) == 1]
            for chain in chains:
                fit = _line(chain)
                if fit is None:
                    continue
                two = self._two_ways(chain, lone, side_m)
                if two is not None and len(two) == 2 and _close_pair(two, left, self.parted_rad):
                    two = None  # two ways nearer than two ways can be: one, its edges bent
                if two is None:
                    fits.append((left, fit[0], fit[1], len(chain)))
                else:
                    fits.extend((left, a, b, 0) for a, b in two)
        out: list[float] = []
        num = den = 0.0
        for left, a, b, n in fits:
            angle = _fit_angle(b, left)
            if n == 0 and any(abs(angle - o) < SPLIT_APART_RAD for o in out):
                continue  # an edge line of a way another chain read
            out.append(angle)
            num += n * a
            den += n
        self.centre_m = num / den if den > 0 else centre_m
        if self._straight():
            out.append(0.0)
        out.sort()
        return out

    def _two_ways(
        self, chain: list[tuple[float, float]], lone: list[tuple[float, float]], side_m: float
    ) -> list[tuple[float, float]] | None:
        """Two ways on one side whose tapes overlap under the inner sensors (a 45-degree
        way beside a right-angle one): there one dark stretch spans both, its middle on
        neither. A tape's edges run parallel to its centre line (its width across a
        sensor's row, w / sin phi, is the same on every sensor), so a chain of one way has
        its stretches' starts and ends on two parallel lines. Where these lines' angles
        differ by more than :data:`EDGE_SPLIT_RAD` the chain is two ways: the earlier
        tape's (the starts: each sensor's earliest start, a lone stretch on that sensor
        included) and the later's (the latest ends), each (a, b) as :func:`_line`'s
        (the intercepts the edges', half a width off the centre); an edge line whose
        points lie off it by more than :data:`EDGE_FIT_M` is not one tape's (the starts or
        ends of two ways mixed) and is left out. None: one way."""
        if len(chain) < 2:
            return None
        starts: list[tuple[float, float]] = []
        ends: list[tuple[float, float]] = []
        for y, x in chain:
            i = self._sensor(y, side_m)
            first, last = self._span(i, x)
            for ly, lx in lone:
                if ly == y:
                    b, e = self._span(i, lx)
                    first, last = min(first, b), max(last, e)
            starts.append((y, first))
            ends.append((y, last))
        fs, fe = _line(starts), _line(ends)
        if fs is None or fe is None:
            return None
        if abs(math.atan2(1.0, fs[1]) - math.atan2(1.0, fe[1])) <= EDGE_SPLIT_RAD:
            return None
        out = [f for f, pts in ((fs, starts), (fe, ends)) if _off_line(f, pts) <= EDGE_FIT_M]
        return out or None

    def _sensor(self, y: float, side_m: float) -> int:
        """The sensor whose lateral (from the line arrived on) is ``y``."""
        best, best_d = 0, 1.0
        for i in range(len(self.lateral_m)):
            d = abs(self.lateral_m[i] + side_m - y)
            if d < best_d:
                best, best_d = i, d
        return best

    def _span(self, i: int, middle: float) -> tuple[float, float]:
        """Sensor ``i``'s dark stretch whose middle is ``middle``: (began, ended)."""
        for b, e in self.spans[i]:
            if abs(0.5 * (b + e) - middle) < 1e-9:
                return b, e
        return middle, middle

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


def _fit_angle(b: float, left: bool) -> float:
    """The angle (rad, left positive) of a way whose middles fit along = a + b lateral,
    on the left side or the right."""
    return math.atan2(1.0, b) if left else math.atan2(-1.0, -b)


def _close_pair(two: list, left: bool, least_rad: float) -> bool:
    """Whether a chain's two edge-line ways (:meth:`WayReading._two_ways`) lie nearer
    in angle than ``least_rad``."""
    (_, b1), (_, b2) = two
    return abs(_fit_angle(b1, left) - _fit_angle(b2, left)) < least_rad


SPLIT_ERROR_RAD = math.radians(4.0)  # test_two_ways_35_to_55_degrees_apart_...'s bound
EDGE_SPLIT_RAD = math.radians(10.0)  # one tape's edge lines: parallel to a few degrees
SPLIT_APART_RAD = math.radians(25.0)  # ways on one side at least 33.1 degrees apart
EDGE_FIT_M = 0.003  # an edge's place on a row: a tick's travel plus the footprint's blur


def _off_line(fit: tuple[float, float], points: list[tuple[float, float]]) -> float:
    """The farthest of ``points`` (lateral, along) from along = a + b lateral (m)."""
    worst = 0.0
    for y, x in points:
        worst = max(worst, abs(x - fit[0] - fit[1] * y))
    return worst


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


# A Direction between the axes (a way at another angle) lies on a grid of this many steps
# a quarter turn (0.00025 degrees; within a single float's 24 bits up to 5): a value
# reached by other sums, opposite(opposite(d)) say, is then d to the bit, as the dicts
# keyed by direction need (unsnapped, (d + 1) % 4 + 1 twice lost d's last bit, and a
# point held one way twice: generated angled maze 18, paper follower). Coarser grids
# measured worse (3600 steps: 97 of 180 runs, 36000: 101, this: 103, none: 104).
DIRECTION_STEPS = 360000.0


def cyclic(direction: float) -> float:
    """``direction`` reduced to 1 <= d < 5 (mod 4); one between the axes on the grid of
    :data:`DIRECTION_STEPS`."""
    v = (direction - 1) % 4 + 1
    if v == int(v):
        return v
    v = math.floor(v * DIRECTION_STEPS + 0.5) / DIRECTION_STEPS
    return v - 4.0 if v >= 5.0 else v


def direction_value(angle_rad: float) -> float:
    """The Direction (1 <= d < 5, cyclic mod 4) of a heading (rad, 0 east, counter-
    clockwise); the axes give exactly 1, 2, 3, 4."""
    q = math.fmod(angle_rad / QUARTER, 4.0)
    if q < 0.0:
        q += 4.0
    return cyclic(q + 1.0)  # (on the grid of directions.DIRECTION_STEPS)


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
    for w in sorted(ways):  # (sorted: a set of strings iterates in its process's hash order)
        d = abs(math.atan2(math.sin(way_angle(w) - target), math.cos(way_angle(w) - target)))
        if d < best_d or d == best_d and best is None:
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


# A quarter turn (or a turn round) whose sweep passes a way at another angle takes a line
# only this far past that way's angle: turning left at a junction with ways "left" and
# "+48", the +48 line reaches the array's centre first and was taken for the left one
# (a fast run's turn on generated angled maze 2, which then met a dead end). 15 degrees
# puts it more than a sensor pitch past the centre on a 4 cm array (the right-angle
# turn's watched run is the one coming in at the edge turned towards) ...
PASS_MARGIN_RAD = math.radians(15.0)
# ... and never nearer than this to the turn's target: a way read at 60-70 degrees may lie
# 10 degrees off, and the robot arrived askew by a few (25 took 33 of 60 generated runs
# to a correct map, 15 took 32: scripts/curves_mapping.py --mazes 20 --curves 0 --angles 0.5).
PASS_CAP_RAD = math.radians(25.0)


def past_angled_ways(way: str, ways: frozenset, min_rad: float) -> float:
    """The least turn (rad) a turn ``way`` ("left", "right" or "back") takes a line at,
    from ``min_rad``: past every angle token of ``ways`` (the point's reading) that lies
    between straight on and the turn's target on the side turned towards."""
    sign = -1.0 if way == "right" else 1.0
    target = math.pi if way == BACK else QUARTER
    out = min_rad
    for w in ways:
        if is_angle_way(w):
            a = way_angle(w) * sign
            if 0.0 < a < target:
                out = max(out, a + PASS_MARGIN_RAD)
    return min(out, target - PASS_CAP_RAD) if out > min_rad else min_rad


def begin_turn(turn, m, way: str) -> None:  # noqa: ANN001 - TurnPhase, Mission
    """``turning.TurnPhase.begin``'s part for ways at other angles: to an angle token, the
    line under the centre (:func:`centre_run`), the encoders' turn within a tolerance of
    the way's angle (:func:`turn_window`); a right-angle turn on an angled maze takes a
    line only past the angled ways in its sweep (:func:`past_angled_ways`)."""
    if way[:1] not in ("+", "-"):
        # (the ways read at the point, as the built-in navigators keep them)
        seen = getattr(m.navigator, "_now", None) or frozenset()
        turn.min_rad = past_angled_ways(way, seen, turn.min_rad)
        return
    turn.middle = centre_run
    ahead = m.reopen[1] - m.odo.distance_m if m.reopen is not None else 0.0
    offset = m.g.sensor_offset_m
    turn.direction, turn.min_rad, turn.max_rad = turn_window(way, ahead, m.point_side_m, offset)


def centre_run(mask: int, count: int, from_left: bool) -> float | None:
    """The middle index of the run of dark sensors nearest the array's middle (ties: the
    one on the ``from_left`` side), None if none is dark: a turn to an angle takes its
    way there. Two ways 33-45 degrees apart lie under the array at once, and the run at
    the edge turned towards is the farther one (``line_sensor.edge_run_middle``, the
    right-angle turn's): the way asked for passed the centre unseen."""
    mid = 0.5 * (count - 1)
    best = None
    best_d = 0.0
    for i, j in dark_runs(mask, count):
        c = 0.5 * (i + j)
        d = abs(c - mid)
        if best is None or d < best_d or d == best_d and not from_left:
            best, best_d = c, d
    return best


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


# The map's heading on a maze with angled ways, from the encoders. A junction's reading
# gives its ways' angles, but a way at 60-80 degrees that darkens a whole half of the
# array at once reads as a right angle, and a 45-degree way beside another can read as
# straight on: a way left along at a misread angle turns the whole map after it. The
# segment driven shows the angle it really left at: its chord's direction in the odometry
# frame, less the frame's fitted drift (MappingNavigator._frame_at), is the map direction
# it ran along. Where that and the reading's disagree by more than HEADING_CHECK_RAD, the
# encoders win. The frame's prediction over one straight segment errs 0.6 degrees in the
# median, 2.0 at the 95th percentile and 5.1 at most on the generated right-angle mazes
# (10 mazes x 3 followers, default robot: `python scripts/heading_check.py`); the misreads
# are 15 degrees and more: the check sits between, twice the largest error.
HEADING_CHECK_RAD = math.radians(10.0)
MEASURE_MIN_M = 0.1  # shorter, the chord's direction is the side offsets at its ends


def measured_direction(nav, at) -> float | None:  # noqa: ANN001 - MappingNavigator, Arrival
    """The Direction a straight segment ran along by the encoders (None: too short)."""
    if at.segment_m < MEASURE_MIN_M:
        return None
    frame = nav._frame_at(at.travelled_m - 0.5 * at.segment_m, nav._quarters * QUARTER)
    return direction_value(math.atan2(at.seg_dy_m, at.seg_dx_m) - frame)


def driven_way(nav, prev: int, leave: float, at) -> float | None:  # noqa: ANN001
    """The way of point ``prev`` the straight segment just driven left along, where the
    encoders' direction (:func:`measured_direction`) disagrees with ``leave`` (the map's,
    from the reading) by more than ``HEADING_CHECK_RAD``; None where they agree.

    Another of the point's ways within the check is the one taken (the turn found another
    line); else the way meant was misread: its value becomes the one measured (a way not
    driven before; one driven before was measured then, so the robot left along a way the
    reading missed: it is added)."""
    if len(nav.ways[prev]) == 1:
        return None  # a dead end: turned round, the robot drives back along its one way
    meas = measured_direction(nav, at)
    if meas is None:
        return None
    if same_direction(leave, meas, HEADING_CHECK_RAD):
        axis = axis_way(nav, prev, leave, meas)
        return axis if axis is not None else angle_driven(nav, prev, leave, meas, at)
    meas = on_axis(meas)
    if not along_chord(nav, leave, meas, at):
        return None
    best = None
    best_d = HEADING_CHECK_RAD
    for w in nav.ways[prev]:
        d = abs(turn_between(w, meas))
        if d <= best_d:
            best, best_d = w, d
    if best is not None:
        return best
    ways = nav.ways[prev]
    if leave in ways and leave not in nav.driven[prev]:
        ways.discard(leave)
    else:
        nav.type[prev] += 1
    ways.add(meas)
    return meas


def along_chord(nav, leave: float, meas: float, at) -> bool:  # noqa: ANN001
    """Whether the segment arrived heading nearer its chord's direction ``meas`` than the
    way it left along, ``leave``: a straight, not a sideways step (an S-bend ends heading
    along the way it left along, a straight along its chord)."""
    end = nav._frame_at(at.travelled_m, nav._quarters * QUARTER)
    end = direction_value(at.seg_end_heading_rad - end)
    return abs(turn_between(end, meas)) < abs(turn_between(end, leave))


def angle_driven(nav, prev: int, leave: float, meas: float, at) -> float | None:  # noqa: ANN001
    """The encoders' direction ``meas`` for a way of point ``prev`` read at an angle
    (``leave`` off the axes), driven for the first time along a straight under the
    heading check; else None (the reading's stands). A reading at an angle errs by up to
    3 degrees (``scripts/way_angles.py``), and 10 where a way's tape merges with another's
    (under the check); the encoders' direction by 0.6 in the median, 2.0 at the 95th
    percentile (``scripts/heading_check.py``). Placed by the reading, each angled edge
    put its far point a few centimetres to the side, and their sum over a few edges took
    points met again 10-20 cm from the map's copy: past the reach of the match, a new
    copy of each."""
    if leave == int(leave) or leave in nav.driven[prev]:
        return None  # (a right angle: the axes hold; driven before: measured then)
    if not along_chord(nav, leave, meas, at):
        return None
    ways = nav.ways[prev]
    ways.discard(leave)
    ways.add(meas)
    return meas


def axis_way(nav, prev: int, leave: float, meas: float) -> float | None:  # noqa: ANN001
    """The axis a way ``leave`` of point ``prev``, off the axes by less than
    ``HEADING_CHECK_RAD`` but more than ``AXIS_RAD``, ran along by the encoders
    (``meas`` within ``AXIS_RAD`` of it), else None. Two small errors added up (a way
    read 2 degrees off, after a heading 5 degrees off) leave the map's heading 5-10
    degrees off an axis, under the heading check: uncorrected, every later way the map
    carries that offset and no straight snaps back onto the axes (a 1 m edge ends 10 cm
    to the side)."""
    axis = on_axis(meas)
    ways = nav.ways[prev]
    if axis != int(axis) or leave == int(leave) or axis in ways:
        return None
    if leave in nav.driven[prev]:
        return None  # (measured when driven: the map's value)
    ways.discard(leave)
    ways.add(axis)
    return axis


# A point met again is read again, and a way misread once (a 45-degree way as straight
# on) may be read right now, or the other way round: the ways are matched one for one in
# their order round the point (the cyclic shift that fits them best), each within this.
# Over the largest misread seen (45 degrees), under a right angle plus the least angle
# between two ways (33 degrees): a point whose ways are a quarter turn round is another.
RANK_TOLERANCE_RAD = math.radians(50.0)


def match_ways(stored: set, seen: set, tolerance_rad: float = RANK_TOLERANCE_RAD) -> dict | None:
    """{seen value: stored value}: the two sets of Directions paired in their order round
    the point (the cyclic shift with the least total angle between pairs), when they have
    as many ways and every pair lies within ``tolerance_rad``; else None."""
    if len(stored) != len(seen):
        return None
    a = sorted(stored)
    b = sorted(seen)
    n = len(a)
    best = None
    best_cost = 0.0
    for shift in range(n):
        cost = 0.0
        for i in range(n):
            d = abs(turn_between(a[(i + shift) % n], b[i]))
            if d > tolerance_rad:
                cost = -1.0
                break
            cost += d
        if cost >= 0.0 and (best is None or cost < best_cost):
            best, best_cost = shift, cost
    if best is None:
        return None
    out = {}
    for i in range(n):
        out[b[i]] = a[(i + best) % n]
    return out


# Read again with a way more or fewer (a branch missed once, or a corner's line read as a
# way on): the ways paired nearest first within this (the least angle between two ways
# a point may have, 33 degrees, less a reading's error).
COVER_TOLERANCE_RAD = math.radians(25.0)
UNION = False


def cover_ways(stored: set, seen: set, tolerance_rad: float = COVER_TOLERANCE_RAD) -> tuple:
    """({seen value: stored value}, [seen values paired with none]): each seen way with
    the nearest stored one not taken, nearest pairs first, within ``tolerance_rad``."""
    pairs = []
    for v in seen:
        for w in stored:
            d = abs(turn_between(w, v))
            if d <= tolerance_rad:
                pairs.append((d, v, w))
    pairs.sort()
    out: dict = {}
    taken = []
    for _, v, w in pairs:
        if v not in out and w not in taken:
            out[v] = w
            taken.append(w)
    return out, [v for v in seen if v not in out]


def one_way_off(stored: set, seen: set, back: float) -> dict | None:
    """{seen value: stored value} where the two sets differ by one way exactly and the
    rest pair (:func:`cover_ways`), the way arrived along (``back``) among them or the
    one seen now that the point lacks (dropped when a turn missed it, or never read);
    else None."""
    if abs(len(stored) - len(seen)) != 1:
        return None
    pairing, extra = cover_ways(stored, seen)
    if len(pairing) != min(len(stored), len(seen)) or back not in pairing and extra != [back]:
        return None
    return pairing


TOKEN_AXIS_RAD = math.radians(5.0)  # a measured turn this near a right angle read: that way


def way_token(turn_rad: float, ways: frozenset, tolerance_rad: float = TOKEN_AXIS_RAD) -> str:
    """The way to ask the mission for, for a turn of ``turn_rad`` (left positive) the map
    measured: the right-angle way the robot reads within ``tolerance_rad`` of it, else
    the turn's angle token (the turn looks for the line near that angle)."""
    for name, angle in (("straight", 0.0), ("left", QUARTER), ("right", -QUARTER)):
        if name in ways and abs(turn_rad - angle) <= tolerance_rad:
            return name
    return angle_way(turn_rad)


def _read_values(direction: float, ways: frozenset) -> dict:
    """{Direction: way} of the ways read by a robot heading along ``direction``."""
    read: dict = {}
    for w in ways:
        read[absolute_value(direction, w)] = w
    return read


def read_now(nav, n: int, heading: float, direction: float) -> str | None:  # noqa: ANN001
    """The map's way ``direction`` out of point ``n`` as the robot, arrived heading along
    ``heading``, reads it now: the point's ways and those read paired in their order
    round it (:func:`match_ways`, each pair within 50 degrees); None where they do not
    pair. The fast run's way where the map holds it 20-50 degrees off what is read now,
    which its angle's token would miss."""
    read = _read_values(heading, nav._now)
    pairing = match_ways(nav.ways[n], set(read) | {opposite_value(heading)})
    if pairing is not None:
        for value, stored in pairing.items():
            if stored == direction and value in read:
                return read[value]
    return None


def settle_arrival(nav, n: int, prev: int, known, ways: frozenset, outs: set) -> dict:  # noqa: ANN001, E501
    """On a maze with angled ways, arrived at point ``n`` (``known``: along an edge driven
    before) reading ``ways`` (their Directions ``outs``, the way back included): anchor
    the map's heading on the way arrived along as the map holds it, correct that way where
    the reading that made it was off, and return {the point's way: the way as read now}.

    Along a known edge the way arrived along is that edge's (measured when first driven).
    Else the ways are paired in order round the point (:func:`match_ways`): the one the
    robot arrived along is kept (the heading anchored on it) within ``HEADING_CHECK_RAD``
    of the encoders' direction, else, not driven before, it takes the encoders' value (it
    was misread from the other side). A new point keeps its reading."""
    direction = nav.direction
    back = opposite_value(direction)
    read = _read_values(direction, ways)
    if nav.ways[n] is outs:  # a new point: its ways are this reading
        return read
    pairing = match_ways(nav.ways[n], outs)
    arrived = nav.leaving[n].get(prev) if known is not None else None
    if arrived is None and pairing is not None:
        arrived = pairing[back]
        if not same_direction(arrived, back, HEADING_CHECK_RAD) and arrived not in nav.driven[n]:
            if back in nav.ways[n]:
                nav.type[n] -= 1  # two of its ways are one: the point holds what it has
            nav.ways[n].discard(arrived)
            nav.ways[n].add(back)
            pairing[back] = back
            arrived = back
    if arrived is None:
        arrived = canonical(nav.ways[n], back)
    nav.direction = opposite_value(arrived)
    tokens: dict = {}
    if pairing is None:
        # A way more or fewer than the map holds: pair what pairs; a way seen now that
        # pairs with none was missed before (it is added: the map's point is the union
        # of its readings).
        pairing, extra = cover_ways(nav.ways[n], outs)
        for v in extra:
            if UNION and v != back or v == back == arrived:
                # (the way arrived along is one, though the map lacks it: one_way_off)
                nav.ways[n].add(v)
                nav.type[n] += 1
                pairing[v] = v
        # The rest, for the way to ask for only: nearest first within TOKEN_TOLERANCE_RAD.
        wide, _ = cover_ways(nav.ways[n], outs, TOKEN_TOLERANCE_RAD)
        taken = list(pairing.values())
        for v in sorted(wide):
            if v not in pairing and wide[v] not in taken:
                pairing[v] = wide[v]
                taken.append(wide[v])
    for v in read:
        if v in pairing:
            tokens[pairing[v]] = read[v]
    return tokens


# A way read twice, from two sides, each time 25-30 degrees off (a 65-degree way read as
# a right angle): the way read now nearest a way the map holds is the one to turn to
# (pairs taken nearest first; a point's ways lie 33 degrees apart at least).
TOKEN_TOLERANCE_RAD = math.radians(60.0)


def opposite_value(direction: float) -> float:
    """The Direction opposite ``direction`` (the axes' integers kept)."""
    return cyclic(direction + 2)


# Turning further than this from the way arrived along is turning back (the other ways lie
# at least the least angle between two ways, 33 degrees, off it).
BACK_RAD = math.radians(160.0)


def leave_token(nav, n: int, direction: float) -> str:  # noqa: ANN001 - MappingNavigator
    """The way to ask the mission for, leaving point ``n`` along the map's ``direction``
    (the robot heading along ``nav.direction``): a way driven before by its measured
    angle (:func:`way_token`), else as the robot reads it now (the pairing of
    :func:`settle_arrival`), else by the map's angle. On the fast run (every way of the
    plan driven) a right-angle way read within 15 degrees of the measured angle is taken
    as read, and where no way read lies within 15 degrees of it, the way read that pairs
    with it (:func:`read_now`)."""
    turn = turn_between(nav.direction, direction)
    nav._arrived = (nav.direction, nav._quarters)  # (choose_again turns from here)
    nav._quarters += turn / QUARTER
    nav.direction = direction
    if abs(turn) > BACK_RAD or not nav._now:
        return "back"  # (no way seen: a dead end, whatever the map's angles say)
    token = getattr(nav, "_tokens", {}).get(direction)
    if token is None or direction in nav.driven[n]:
        if nav._plan is not None:
            # The fast run: every way of the plan was driven, and no two ways of a point
            # lie nearer than twice WAY_TOLERANCE_RAD: a right-angle way read now within
            # it is the way planned, taken as read (an angle token's turn looks for a line
            # near its angle, and past a phantom may take another).
            token = way_token(turn, nav._now, WAY_TOLERANCE_RAD)
            if nearest_way(token, nav._now) is not None:
                return token  # a way read within 15 degrees: the turn finds its line
            return read_now(nav, n, nav._arrived[0], direction) or token
        return way_token(turn, nav._now)
    return token


def no_way_on(nav) -> None:  # noqa: ANN001 - MappingNavigator
    """The array on the point just met showed no tape straight on (``mission/skew.py``'s
    ``at_centre``): the way on the map holds there, within :data:`COVER_TOLERANCE_RAD` of
    the arrival's heading and not driven, is no way (a sharp corner's overlap read as one)
    and is dropped."""
    if len(nav.point) < 2:
        return
    n, prev = nav.point[-1], nav.point[-2]
    back = nav.leaving[n].get(prev)
    if n == prev or back is None:
        return
    on = opposite_value(back)
    for w in sorted(nav.ways[n]):
        if w not in nav.driven[n] and same_direction(w, on, COVER_TOLERANCE_RAD):
            nav.ways[n].discard(w)
            nav.type[n] -= 1
            return


def corner_overhang(nav, at) -> bool:  # noqa: ANN001 - MappingNavigator, Arrival
    """Whether the dead end the robot just met, straight on past the point it left, is no
    point but the tape's overhang at a sharp corner: closer to that point than half the
    least edge a maze may have (``point_separation_m``), along a way not driven before.

    A corner turning by more than 120 degrees reads as a way on besides its own (the
    tapes' overlap runs on past the corner under the middle sensors for 2 cm, as a line
    would). The way is dropped, the robot turns round, and the map has it leave the point
    back along the way it came by (it drives past the corner, which it does not see again
    so soon after its turn). The Point array repeats the point (no edge)."""
    prev = nav.point[-1]
    leave = nav.direction
    if at.goal or at.segment_m >= 0.5 * nav.p.point_separation_m:
        return False
    if leave not in nav.ways[prev] or leave in nav.driven[prev]:
        return False
    nav.ways[prev].discard(leave)
    nav.type[prev] -= 1
    nav.point.append(prev)
    nav.direction = canonical(nav.ways[prev], opposite_value(leave))
    nav._quarters += 2.0
    nav._carry = at  # the next segment starts out here, not on the point
    return True


def read_again(nav, ways: frozenset, at) -> str:  # noqa: ANN001 - MappingNavigator, Arrival
    """The way on ("" if this is not so) when the junction just met is the point the robot
    turned at, read again: closer to it than half the least edge a maze may have
    (``point_separation_m``), ways seen, not the end zone. After a turn onto a way at an
    angle the array can meet the junction's other tapes again; the robot goes on along the
    way it turned to (straight on, or the way read nearest to it), and the Point array
    repeats the point (no edge)."""
    if not ways or at.goal or at.segment_m >= 0.5 * nav.p.point_separation_m:
        return ""
    if len(nav.point) < 2 or nav.point[-1] == nav.point[-2]:
        return ""  # (once: a second reading this close is a point of its own)
    nav.point.append(nav.point[-1])
    nav._carry = at  # the next segment starts here, not on the point
    return nearest_way("straight", ways) or "+0"


def carried(nav, at):  # noqa: ANN001, ANN201 - MappingNavigator, Arrival
    """``at`` with the segment measured from the point left, where the last reading
    (:func:`corner_overhang`, :func:`read_again`) named that point again: the short stretch
    driven before it added (its displacement; its length signed by whether it ran along
    the segment or back against it)."""
    c = getattr(nav, "_carry", None)
    nav._carry = None
    if c is None:
        return at
    from linefollow_sim.controller.navigation import arrival

    dot = c.seg_dx_m * at.seg_dx_m + c.seg_dy_m * at.seg_dy_m
    seg = at.segment_m + (c.segment_m if dot >= 0.0 else -c.segment_m)
    return arrival(
        at.x_m,
        at.y_m,
        at.heading_rad,
        at.travelled_m,
        max(0.0, seg),
        at.goal,
        at.time_model,
        at.seg_dx_m + c.seg_dx_m,
        at.seg_dy_m + c.seg_dy_m,
        at.seg_start_heading_rad,
        at.seg_end_heading_rad,
    )


# A map direction this close to one of the start's axes is that axis, as a way read this
# close to a right angle is one (mission/angled.py's AXIS_TOLERANCE_RAD): the heading,
# carried on from reading to reading across angled points, is set back on the axes
# wherever the maze's lines run along them.
AXIS_RAD = math.radians(5.0)


def on_axis(direction: float) -> float:
    """``direction``, or the axis (1, 2, 3, 4) within ``AXIS_RAD`` of it."""
    r = math.floor(direction + 0.5)
    if abs(direction - r) * QUARTER <= AXIS_RAD:
        return int(r - 1) % 4 + 1
    return cyclic(direction)  # (a curve's end: its quarter turns added, on the grid)


def agreement(stored: set, seen: set, back: float) -> tuple:
    """(2 they agree, 1 partly, 0 not; the stored way arrived along) for a point's ways
    ``stored`` and those read now ``seen`` (``back`` among them, the way arrived along):
    paired in order round (:func:`match_ways`: 2), or, with one way more or fewer, all
    the others (:func:`one_way_off`: 1, the paper's reach only)."""
    pairing = match_ways(stored, seen)
    if pairing is not None:
        return 2, pairing[back]
    pairing = one_way_off(stored, seen, back)
    if pairing is not None:
        return 1, pairing.get(back, back)
    return 0, back


def heading_check(nav, prev: int, leave: float, at) -> float | None:  # noqa: ANN001
    """:func:`driven_way`, and where it differs from ``leave`` the map's heading set to
    it (the quarter turns the frame's fit counts included)."""
    fixed = driven_way(nav, prev, leave, at)
    if fixed is not None:
        nav._quarters += turn_between(leave, fixed) / QUARTER
        nav.direction = fixed
    return fixed


# A junction read along an edge already driven end to end, this much short of its
# measured length (or a quarter of it, on long ones), lies inside that edge: no junction
# can (the edge was driven without one), so it is a bend rounded the other time, or a
# phantom. 8 cm: the least edge is 12 cm, and a reading's centre errs a centimetre or two.
INSIDE_EDGE_M = 0.08
INSIDE_EDGE_SHARE = 0.25


def _edge_m(nav, a: int, b) -> float | None:  # noqa: ANN001 - MappingNavigator
    """The mean measured length (m) of the driven edge from ``a`` to ``b`` (None: no such
    edge, or ``b`` None)."""
    if b is None:
        return None
    lengths = nav.edges.get(min(a, b) * nav.stride + max(a, b))
    return sum(lengths) / len(lengths) if lengths else None


def _slack_m(edge_m: float) -> float:
    """How far short of (or past) an edge's measured length a reading lies inside it (or
    beyond its far end): :data:`INSIDE_EDGE_M`, or a share of a long edge."""
    return max(INSIDE_EDGE_M, INSIDE_EDGE_SHARE * edge_m)


def inside_edge(nav, prev: int, known, ways: frozenset, at) -> str:  # noqa: ANN001
    """The way on ("" if this is not so) when the junction just met lies inside the
    driven edge from ``prev`` to ``known`` (None: the edge is new): the segment driven
    from ``prev`` (with any stretch carried) is well short of the edge's measured length.
    The robot goes on along the way read nearest straight on, within a bend's turn
    (:data:`BEND_TURN_RAD`; none: not so); the stretch is carried into the next segment
    (:func:`carried`), so the edge keeps its whole length."""
    edge_m = _edge_m(nav, prev, known)
    if edge_m is None:
        return ""
    c = getattr(nav, "_carry", None)
    driven_m = at.segment_m + (c.segment_m if c is not None else 0.0)
    if driven_m >= edge_m - _slack_m(edge_m):
        return ""
    on = nearest_way(STRAIGHT, ways, BEND_TURN_RAD)
    if on is None:
        return ""  # no way on within a bend's turn: not a bend read again
    nav._carry = carried(nav, at)
    return on


def named_again(nav, ways: frozenset, at) -> tuple:  # noqa: ANN001 - MappingNavigator
    """(the way to take, "" to map the point as any; the Arrival to map it with): a sharp
    corner's overhang (:func:`corner_overhang`: back), the junction read again after a
    turn (:func:`read_again`), else ``at`` with any stretch since the point named again
    carried (:func:`carried`)."""
    if not ways and corner_overhang(nav, at):
        return BACK, at
    if ways and not at.goal and len(nav.point) > 1:
        prev = nav.point[-1]
        inside = inside_edge(nav, prev, nav.neighbour[prev].get(nav.direction), ways, at)
        if inside:
            nav.point.append(prev)  # (no point, no edge: the Point array repeats prev)
            return inside, at
    again = read_again(nav, ways, at)
    if again:
        return again, at
    at = carried(nav, at)
    return "", passed_bend(nav, at) or at


# A point whose two ways turn the line by less than this is a bend (as the grading's
# map_grading.BEND_MAX_TURN_DEG): the follower may round it without a reading.
BEND_TURN_RAD = math.radians(80.0)
BEND_MATCH_RAD = math.radians(25.0)  # the encoders' turn through a bend against the map's


def beyond_bend(nav, prev: int, k, on: float, at) -> float | None:  # noqa: ANN001
    """The stretch (m) driven past map point ``k`` when the segment from ``prev`` ran
    along the driven edge to ``k``, a bend the map holds (two ways, turning the line by
    less than :data:`BEND_TURN_RAD`), and on along its way ``on``: well beyond the
    edge's measured length (:data:`INSIDE_EDGE_M`), the encoders turning as the bend
    does (within :data:`BEND_MATCH_RAD`). The robot rounded a bend it read another
    time. None: it did not."""
    if k is None or len(nav.ways[k]) != 2:
        return None
    edge_m = _edge_m(nav, prev, k)
    back = nav.leaving[k].get(prev)
    if edge_m is None or back is None:
        return None
    if at.segment_m <= edge_m + _slack_m(edge_m):
        return None
    bend = turn_between(opposite_value(back), on)
    if abs(bend) >= BEND_TURN_RAD:
        return None
    own = at.seg_end_heading_rad - at.seg_start_heading_rad
    if abs(math.atan2(math.sin(own - bend), math.cos(own - bend))) > BEND_MATCH_RAD:
        return None
    return at.segment_m - edge_m


def plan_bend(nav, plan: list, i: int, ways: frozenset, at) -> tuple:  # noqa: ANN001
    """The fast run at the reading after plan point ``i - 1``: (the way on, ``i``) for a
    bend read inside the planned edge (:func:`inside_edge`); else ("", the plan index of
    the point met: ``i + 1`` where the plan's point ``i`` is a bend rounded unseen,
    :func:`beyond_bend`)."""
    if i >= len(plan):
        return "", i
    inside = inside_edge(nav, plan[i - 1], plan[i], ways, at)
    if inside:
        return inside, i
    at = carried(nav, at)
    on = nav.leaving[plan[i]].get(plan[i + 1]) if i + 1 < len(plan) else None
    if on is not None and beyond_bend(nav, plan[i - 1], plan[i], on, at) is not None:
        nav._plan_i = i
        return "", i + 1
    return "", i


def passed_bend(nav, at):  # noqa: ANN001, ANN201 - MappingNavigator, Arrival
    """Exploring: where the segment just driven rounded a bend the map holds
    (:func:`beyond_bend`), the Point array gets the bend (its index in ``nav.passed``:
    no junction event stands for it) and the arrival is measured from it, along its
    other way, on the heading the robot ended with (None: no bend was passed)."""
    prev = nav.point[-1]
    k = nav.neighbour[prev].get(nav.direction)
    back = nav.leaving[k].get(prev) if k is not None else None
    if back is None:
        return None
    on, apart = back, -1.0
    for w in nav.ways[k]:  # (the way farther round from back: no set order relied on)
        d = abs(turn_between(back, w))
        if d > apart:
            on, apart = w, d
    rest = beyond_bend(nav, prev, k, on, at)
    if rest is None:
        return None
    nav.driven[prev].add(nav.direction)
    nav.driven[k].add(back)
    nav.point.append(k)
    nav.passed.append(len(nav.point) - 1)
    nav.direction = on
    from linefollow_sim.controller.navigation import arrival

    h = at.seg_end_heading_rad
    return arrival(
        at.x_m, at.y_m, at.heading_rad, at.travelled_m, rest, at.goal, at.time_model,
        rest * math.cos(h), rest * math.sin(h), h, h,
    )  # fmt: skip


def plan_token(nav, direction: float, ways: frozenset) -> str:  # noqa: ANN001
    """The fast run's way along the map's ``direction``: every way of the plan was driven,
    so by its measured angle (:func:`way_token`: the turn looks for its line)."""
    return way_token(turn_between(nav.direction, direction), ways)


def choose_again(nav) -> str:  # noqa: ANN001 - MappingNavigator
    """The mission's turn found no line near the way it was sent along (an angled way's
    window, or a right angle's): a way not driven yet was misread, or is not there. It
    is dropped, and the choice made again at the same point, from the heading the robot
    arrived with: the way to turn to instead ("" where there is none to give: the turn
    goes on to the next line, and the segment driven shows the way taken)."""
    n = nav.point[-1]
    w = nav.direction
    if w not in nav.ways[n] or w in nav.driven[n] or nav._plan is not None:
        return ""
    nav.ways[n].discard(w)
    nav.type[n] -= 1
    nav.direction, nav._quarters = nav._arrived
    nav._route = []
    way = nav._decide(n)
    if way == STOP_HERE or nav.failure:
        nav.failure = ""
        nav.finished = False
        return ""
    return "+0" if way == STRAIGHT else way
