"""Section III: mapping any maze with the Point, Type, Explored and Coordinate arrays.

Absolute directions: east 1, north 2, west 3, south 4; the robot starts on point 0 at
(0, 0) heading north. At every point it reaches (junction, corner, dead end, the end zone):

- its coordinate is the previous point's plus the measured segment length along the
  current direction (the length comes from the mission's distance estimator);
- the point is *old* when that coordinate lies within ``tolerance_m`` of a known point's
  (see :class:`MappingParams` for the default and why), else it is new and gets the next
  number (Total_points);
- ``Point`` gets the point's number appended, repeats included; ``Type`` is its ways out
  minus one (dead end 0, corner 1, T 2, cross 3); ``Coordinate`` its (x, y).
- ``Explored`` is defined here as *the number of the point's ways the robot has driven
  along, in or out, minus one*, so a point is complete when Explored == Type. (The paper's
  Fig. 3 Explored row follows no single rule: S shows 1 with Type 0; see docs/paper.md,
  "The paper, and how we read it".)

Choice at a point: the unexplored way with the lowest absolute direction number; when the
point has none, drive along known edges to the nearest point (by path length on the map
so far) that has one; when no point has, mapping is finished. The adjacency list is read
off the Point array: consecutive entries are adjacent points (Section IV).
"""

import gc
import math
import sys

from linefollow_sim.controller.directions import absolute, length, opposite, relative_turn, unit
from linefollow_sim.controller.navigation import Arrival, Navigator
from linefollow_sim.controller.params import Param, Params
from linefollow_sim.controller.planning import (
    TimeModel,
    astar,
    dijkstra,
    edge_length,
    fastest_path,
    nearest,
    route_time_s,
)
from linefollow_sim.controller.vocab import (
    BACK,
    GOAL_NOT_FOUND,
    LOST,
    STOP_HERE,
)


class MappingParams(Params):
    """Mapping settings. Lengths in m.

    ``tolerance_m``: two points are the same when their coordinates are closer than this.
    The default, 6 cm, is half the shortest edge the bundled mazes allow (12 cm) so that two
    distinct points never match, and several times the drift the odometry estimator
    accumulates around the bundled mazes' loops (under 1 cm), so that a point met again is
    recognised.

    Beyond the paper (``topology`` and ``loop_closure`` both false: the paper's
    fixed-tolerance coordinate match): ``topology``: arriving along an edge already driven,
    the point is that edge's other end, whatever the coordinates say; a coordinate match
    must also agree in its ways (Type and directions) and have no other neighbour on the
    side the robot arrives from, and may then lie up to twice the tolerance away, but
    never three quarters of ``point_separation_m`` (the closest two points of a maze may
    be: the maze format's minimum). ``loop_closure``: when a new edge reaches a known point, every
    coordinate is re-solved by least squares over all measured edge vectors (the drift
    spread round the loop instead of left at the point where it closed).

    ``max_points``: the firmware bounds its own map. A new point beyond the budget ends the
    mapping ``goal_not_found`` with a reason that names the budget (a maze too large for
    the robot, or a map run away by misread points). The default, 250: the generated
    106-point maze of docs/hardware.md peaks at 77.1 kB of MicroPython heap with records
    off, map included; scaled linearly (an upper bound: not all of it grows with the map)
    250 points stay under 182 kB, within the RP2040's 190 kB.
    """

    FIELDS = (
        Param(
            "tolerance_m",
            0.06,
            "m",
            "coordinate match tolerance: a point this close to a known one is that one",
            lo=0.0,
            hi=1.0,
            lo_open=True,
        ),
        Param(
            "objective",
            "distance",
            "",
            "plan the shortest path or the fastest",
            choices=("distance", "time"),
        ),
        Param("topology", True, "", "beyond the paper: match points by the edges driven"),
        Param(
            "point_separation_m",
            0.12,
            "m",
            "the closest two points of a maze may be (the maze format's minimum)",
            lo=0.02,
            hi=10.0,
        ),
        Param("loop_closure", True, "", "beyond the paper: least-squares coordinates on loops"),
        Param(
            "return_to_start",
            "place",
            "",
            "after mapping: put back on the start, or drive back by the map",
            choices=("place", "drive"),
        ),
        Param(
            "max_points",
            250,
            "",
            "the map's point budget: a mapping that would need more stops goal_not_found "
            "(the robot's heap holds about this many, with room to plan)",
            lo=2,
            hi=100_000,
        ),
    )
    tolerance_m: float
    objective: str
    topology: bool
    point_separation_m: float
    loop_closure: bool
    return_to_start: str
    max_points: int


# MicroPython: the garbage collected before each point's map entries are made. Until a
# collection frees the ticks' garbage, MicroPython allocates from the lowest block still
# free, further up the heap with every tick; right after one, from the lowest hole. The
# map's entries, kept to the end of the run, then lie packed low, not one every few dozen
# blocks all the way up (which left no room in one piece for what grows). A collection a
# point met, where the filling heap brings one every few dozen ticks anyway (the 11x11
# map allocates 1.5 kB a tick); CPython (the simulator) never collects here.
COLLECT_ON_ARRIVAL = sys.implementation.name == "micropython"
FRAME_SAMPLES = 12  # straight segments the encoders' heading drift is fitted over
MAX_DRIFT_PER_M = 0.3  # rad/m: beyond a 2.5 % wheel mismatch, a fit is noise
MAX_TURN_ERROR = 0.1  # rad/rad: beyond a 10 % wheel base error, a fit is noise
RIDGE = 0.01  # the fit's pull of both rates towards 0 (per unit weight)
QUARTER = math.pi / 2
QUARTERS = {0: 0, 1: 1, 2: 2, 3: -1}  # a change of absolute direction as quarter turns
# A segment with no net turn that ends this far to the side of the line it left along (or
# this share of its length, on long ones) is an S-bend: placed by its displacement.
SIDE_STEP_M = 0.06
SIDE_STEP_SHARE = 0.06
CURVE_WEIGHT = 0.25  # loop closure: a curve's dead-reckoned displacement against a straight


class MappingNavigator(Navigator):
    """Explores and maps, then plans and replays the best path (``start_fast_run``).

    ``angled`` (the mission's ``angled_ways``): a maze whose ways meet at other angles; the
    map's heading is then checked against the encoders' on each straight segment and a
    point's ways are paired in their order round it (way_angles' functions, docs/mapping.md
    "The firmware at angled junctions")."""

    name = "mapping"
    handles_loops = True  # no exploration budget: mapping ends when every way is explored
    probes_end_zone = True  # cross the end zone before deciding: the line may go on

    def __init__(self, params: MappingParams | None = None) -> None:
        self.p = params or MappingParams()
        self.point: list = [0]  # the Point array
        self.passed: list = []  # Point-array indices of bends rounded unseen (no event)
        self.type: list = [0]  # Type by point number (the start is a dead end)
        self.coordinate: list = [(0.0, 0.0)]
        self.ways: list = [{2}]  # absolute directions out of each point
        self.driven: list = [set()]  # directions driven along, in or out
        self.goal: int | None = None
        self.direction: float = 2  # Direction: the robot's absolute heading
        # The map's edges are keyed by one int, a * stride + b (no point number reaches
        # max_points), not by an (a, b) tuple: on MicroPython a tuple
        # is a heap object, allocated wherever the heap has a hole when the edge is found
        # and kept to the end, and a few hundred of them scattered through the heap leave
        # no room for the dicts' tables to grow (docs/hardware.md); a small int is none.
        # What grows with every edge is kept by point where it can be (``leaving``,
        # ``neighbour``): a few small tables, where one dict over the map would need one
        # table of kilobytes in one piece each time it grows.
        self.stride: int = self.p.max_points
        self.edges: dict = {}  # a * stride + b, a < b -> measured lengths
        self.edge_order: list = []  # the keys of edges, in the order they were found
        self.leaving: list = [{}]  # by point a: {b: direction from a to b}
        self.neighbour: list = [{}]  # by point a: {direction: b}
        # Curved edges (a segment that turned a quarter turn or more between its points):
        # a * stride + b, a < b -> the measured displacement vectors from a to b, map frame.
        self.curved: dict = {}
        self._frame_rad = 0.0  # odometry heading minus map heading (the encoders' drift)
        # (distance m, map rotation rad, frame rad, weight) of the last straight segments
        self._frames: list = []
        self._quarters: float = 0  # the map heading's quarter turns since the start, unwrapped
        self._route: list = []  # points still to drive through on a trip
        self._plan: list | None = None  # the fast run's points
        self._plan_i = 0
        self.plan_info: dict = {}
        self.failure = ""
        self.failure_reason = ""
        self.finished = False
        self.returning = False
        self.ready_for_fast_run = False  # drove back to the start: the mission starts the run
        self._model = TimeModel()
        self._now: frozenset = frozenset()  # the ways seen at the point deciding now
        # A maze with ways at other angles (the mission's ``angled_ways``): the map's
        # heading is checked against the encoders' on every straight segment.
        self.angled = False  # (its state in way_angles' functions: _tokens, _arrived, _carry)

    # -- arrays ------------------------------------------------------------------------
    @property
    def total_points(self) -> int:
        return len(self.coordinate)

    def explored(self, n: int) -> int:
        return len(self.driven[n]) - 1

    def incomplete(self) -> set:
        return {n for n in range(self.total_points) if self.explored(n) < self.type[n]}

    def graph(self) -> dict:
        """Adjacency with lengths from the coordinates (Section IV), edges in found order."""
        g: dict = {}
        for n in range(self.total_points):
            g[n] = []
        stride = self.stride
        for key in self.edge_order:
            a, b = key // stride, key % stride
            if key in self.curved:  # a curve: its cost is the length driven along it
                lengths = self.edges[key]
                d = sum(lengths) / len(lengths)
            else:
                (xa, ya), (xb, yb) = self.coordinate[a], self.coordinate[b]
                d = length(xb - xa, yb - ya)
            g[a].append((b, d))
            g[b].append((a, d))
        return g

    def adjacency(self) -> dict:
        """The paper's adjacency list, read off the Point array (consecutive entries)."""
        adj: dict = {}
        for n in range(self.total_points):
            adj[n] = []
        for a, b in zip(self.point, self.point[1:]):
            if a != b:
                if b not in adj[a]:
                    adj[a].append(b)
                if a not in adj[b]:
                    adj[b].append(a)
        return adj

    # -- exploring -----------------------------------------------------------------------
    def _locate(self, coord: tuple, prev: int, outs: set | None = None) -> int | None:
        """The known point at ``coord``, reached from ``prev`` along a new edge: within the
        tolerance (the paper's rule, ``outs`` None), or, with the topology check: never
        ``prev`` itself (the robot just drove a measured edge away from it), ways ``outs``
        that agree, within twice the tolerance capped below the closest two points of a
        maze may be (on an angled maze, any ways within half that closest distance)."""
        p = self.p
        tol = p.tolerance_m
        wide = min(2.0 * tol, 0.75 * p.point_separation_m)
        arrival_side = opposite(self.direction)
        best, best_d = None, math.inf
        for n, (x, y) in enumerate(self.coordinate):
            if n == prev and outs is not None:
                continue
            d = length(x - coord[0], y - coord[1])
            # 2: the ways agree; 1: all but one (angled mazes only); 0: they do not.
            agrees = 2 if outs is not None and self.ways[n] == outs else 0
            side = arrival_side
            if outs is not None and self.angled:
                # Ways at other angles, misread once, may read right now: matched in
                # their order round the point (way_angles.agreement).
                from linefollow_sim.controller.way_angles import agreement

                agrees, side = agreement(self.ways[n], outs, arrival_side)
            if outs is not None and p.topology:
                # A different kind of point cannot be this one; on an angled maze, where
                # a way is misread now and then, one nearer than half the least point
                # separation (no other point can be) is, whatever its ways read.
                if not agrees and not (self.angled and d < 0.5 * p.point_separation_m):
                    continue
                if self.neighbour[n].get(side, prev) != prev:
                    continue  # that side of it leads somewhere else already
            reach = wide if agrees == 2 else tol
            if d < reach and d < best_d:
                best, best_d = n, d
        return best

    def _curve(self, at: Arrival) -> tuple | None:
        """(quarter turns, displacement in the map frame) when the segment just driven
        turned by a quarter turn or more on its way (a curve), else None.

        The displacement is the odometry's, point to point, turned into the map's frame by
        the offset between the two that the last straight segment showed (its odometry
        direction against the map direction it ran along: the encoders' heading drifts,
        the map's directions do not). The end headings only count the quarter turns: where
        a curve runs into its point the robot is still turning when it meets it; a
        straight the robot set off along askew (its turn stopped short) ends along the
        line, no turn in the map's frame."""
        # The turn: the heading it arrived with, in the map's frame, against the direction
        # it left in (not against the heading it set off with: a turn at the last point
        # stopped short leaves the follower to finish it on the segment).
        end_frame = self._frame_at(at.travelled_m, self._quarters * math.pi / 2)
        turn = at.seg_end_heading_rad - end_frame - (self.direction - 1) * math.pi / 2
        turn = math.atan2(math.sin(turn), math.cos(turn))
        quarters = int(math.floor(turn / (math.pi / 2) + 0.5))
        # ... and the heading turned as much on the segment itself (the encoders alone).
        own = at.seg_end_heading_rad - at.seg_start_heading_rad
        if quarters == 0 or at.segment_m <= 0.0 or int(math.floor(own / QUARTER + 0.5)) != quarters:
            return None
        chord = math.sqrt(at.seg_dx_m * at.seg_dx_m + at.seg_dy_m * at.seg_dy_m)
        # The frame half-way round the curve: half its turn and half its length on.
        mid_rad = (self._quarters + 0.5 * quarters) * math.pi / 2
        frame = self._frame_at(at.travelled_m - 0.5 * at.segment_m, mid_rad)
        angle = math.atan2(at.seg_dy_m, at.seg_dx_m) - frame
        return quarters, (chord * math.cos(angle), chord * math.sin(angle))

    def _side_step(self, at: Arrival) -> tuple | None:
        """(0, displacement in the map frame) when a segment with no net turn ended more
        than ``SIDE_STEP_M`` to the side of the line it left along (an S-bend), else None.

        The displacement is turned into the map frame as a curve's is (the frame where the
        robot was half-way along), once three straight segments have taught the frame's
        fit, or without a turn since the last (before, a quarter turn's error, 3 degrees
        with a wheel base 3 % off, puts a 1 m straight up to 8.5 cm to the side: every
        segment keeps the paper's rule then; scripts/side_steps.py measures). A
        straight segment ends a few centimetres to the side at most (the frame's error
        times its length, the point's side offset): right-angle mazes stay under the
        threshold, and their segments keep the paper's rule."""
        frames = self._frames
        if at.segment_m <= 0.0 or not frames:
            return None
        if len(frames) < 3 and frames[-1][1] != self._quarters * QUARTER:
            return None  # turned since the last straight, and too few to fit the turn error
        frame = self._frame_at(at.travelled_m - 0.5 * at.segment_m, self._quarters * math.pi / 2)
        chord = math.sqrt(at.seg_dx_m * at.seg_dx_m + at.seg_dy_m * at.seg_dy_m)
        angle = math.atan2(at.seg_dy_m, at.seg_dx_m) - frame
        vx, vy = chord * math.cos(angle), chord * math.sin(angle)
        ux, uy = unit(self.direction)
        side = ux * vy - uy * vx  # to the left of the direction the segment left in
        if abs(side) <= max(SIDE_STEP_M, SIDE_STEP_SHARE * at.segment_m):
            return None
        return 0, (vx, vy)

    def _learn_frame(self, at: Arrival, direction: float) -> None:
        """The odometry frame's offset from the map's, from a straight segment's travel
        (its chord's direction: the frame where the robot was half-way along)."""
        if at.segment_m < 0.1:
            return  # too short to show a direction
        angle = math.atan2(at.seg_dy_m, at.seg_dx_m) - (direction - 1) * math.pi / 2
        self._frame_rad = math.atan2(math.sin(angle), math.cos(angle))
        # The chord's direction is good to (side offsets at its ends) / length: weigh
        # each by its length squared.
        s_mid = at.travelled_m - 0.5 * at.segment_m
        rot = self._quarters * math.pi / 2
        self._frames.append((s_mid, rot, self._frame_rad, at.segment_m**2))
        if len(self._frames) > FRAME_SAMPLES:
            self._frames.pop(0)

    def _frame_at(self, s_m: float, rotation_rad: float) -> float:
        """The frame offset where the robot had driven ``s_m`` and turned ``rotation_rad``
        (the map's heading, unwrapped). The encoders' heading drifts with distance (a wheel
        1 % larger than the other turns it 7 degrees a metre) and with turning (a wheel base
        3 % off adds 3 degrees a quarter turn): frame = f0 + k rotation + r distance,
        fitted to the last straight segments' frames by weighted least squares (k and r
        held near 0 when the samples cannot tell them). The last frame alone with fewer
        than three samples."""
        samples = self._frames
        if len(samples) < 3:
            return self._frame_rad
        ref = self._frame_rad  # angles relative to the latest, unwrapped
        w_sum = s_sum = h_sum = f_sum = 0.0
        rel = []
        for s, h, f, w in samples:
            d = math.atan2(math.sin(f - ref), math.cos(f - ref))
            rel.append((s, h, d, w))
            w_sum += w
            s_sum += w * s
            h_sum += w * h
            f_sum += w * d
        s0, h0, f0 = s_sum / w_sum, h_sum / w_sum, f_sum / w_sum
        # Normal equations of the centred fit d - f0 = k (h - h0) + r (s - s0).
        hh = hs = ss = hf = sf = 0.0
        for s, h, d, w in rel:
            dh, ds, df = h - h0, s - s0, d - f0
            hh += w * dh * dh
            hs += w * dh * ds
            ss += w * ds * ds
            hf += w * dh * df
            sf += w * ds * df
        hh += RIDGE * w_sum * 10.0  # rad^2: no turns, no turning error
        ss += RIDGE * w_sum  # m^2: samples within ~10 cm, no drift rate
        det = hh * ss - hs * hs
        k = (hf * ss - sf * hs) / det
        r = (sf * hh - hf * hs) / det
        k = max(-MAX_TURN_ERROR, min(MAX_TURN_ERROR, k))
        r = max(-MAX_DRIFT_PER_M, min(MAX_DRIFT_PER_M, r))
        return ref + f0 + k * (rotation_rad - h0) + r * (s_m - s0)

    def _arrive(self, ways: frozenset, at: Arrival) -> int:
        if COLLECT_ON_ARRIVAL:
            gc.collect()
        prev = self.point[-1]
        dx, dy = unit(self.direction)
        px, py = self.coordinate[prev]
        curve = self._curve(at)
        leave = self.direction  # the direction the segment left prev in
        fixed = None
        if curve is None and self.angled:
            # Left along another angle than the reading's (checked before the S-bend's
            # test: a straight misread by 20 degrees ends far to the side of it).
            from linefollow_sim.controller.way_angles import heading_check

            fixed = heading_check(self, prev, leave, at)
            if fixed is not None:
                leave = fixed
                dx, dy = unit(fixed)
        if curve is None and fixed is None:
            curve = self._side_step(at)
        if curve is None:
            coord = (px + at.segment_m * dx, py + at.segment_m * dy)
            if fixed is None and (leave == int(leave) or not self.angled):
                self._learn_frame(at, leave)  # (an angle's reading errs: the axes teach)
        elif curve[0] == 0:  # an S-bend: a sideways step, no net turn
            vx, vy = curve[1]
            coord = (px + vx, py + vy)
        else:
            quarters, (vx, vy) = curve
            coord = (px + vx, py + vy)
            self.direction = (leave - 1 + quarters) % 4 + 1  # arriving along the curve's end
            self._quarters += quarters
        if self.angled:
            from linefollow_sim.controller.way_angles import on_axis

            self.direction = on_axis(self.direction)  # (way_angles.AXIS_RAD)
        outs = {absolute(self.direction, w) for w in ways} | {opposite(self.direction)}
        # Along an edge already driven the point is that edge's other end (topology check).
        known = self.neighbour[prev].get(leave) if self.p.topology else None
        n = known
        if n is None:
            n = self._locate(coord, prev, outs if self.p.topology else None)
        # A loop closes when a new edge reaches a known point; re-solving is worth it only
        # when the two estimates of that point disagree (by more than 2 mm).
        closes_loop = False
        if n is not None and known is None:
            kx, ky = self.coordinate[n]
            closes_loop = length(coord[0] - kx, coord[1] - ky) > 0.002
        if n is None and self.total_points >= self.p.max_points:
            # Out of memory for the map: stop, and say so, rather than let the heap fail.
            self.finished = True
            self.failure = GOAL_NOT_FOUND
            self.failure_reason = (
                f"the map reached its budget of {self.p.max_points} points "
                "(mapping.max_points) before every way was explored"
            )
            return -1
        if n is None:
            n = self.total_points
            self.coordinate.append(coord)
            self.type.append(len(ways))
            self.ways.append(outs)
            self.driven.append(set())
            self.leaving.append({})
            self.neighbour.append({})
        if at.goal:
            self.goal = n
        if self.angled:
            # Arrived along the way the map holds (way_angles.settle_arrival).
            from linefollow_sim.controller.way_angles import settle_arrival

            self._tokens = settle_arrival(self, n, prev, known, ways, outs)
        self.point.append(n)
        self.driven[prev].add(leave)
        self.driven[n].add(opposite(self.direction))
        key = min(prev, n) * self.stride + max(prev, n)
        if key not in self.edges:
            self.edges[key] = []
            self.edge_order.append(key)
        self.edges[key].append(at.segment_m)
        if curve is not None:
            vx, vy = curve[1]
            vec = (vx, vy) if prev < n else (-vx, -vy)
            if key not in self.curved:
                self.curved[key] = []
            self.curved[key].append(vec)
        self.leaving[prev][n] = leave
        self.leaving[n][prev] = opposite(self.direction)
        self.neighbour[prev][leave] = n
        self.neighbour[n][opposite(self.direction)] = prev
        if closes_loop and self.p.loop_closure:
            self._adjust()
        return n

    def _adjust(self, sweeps: int = 300) -> None:
        """Least squares over all edges: each says p_b - p_a = length * unit(direction) (a
        curve: its measured displacement, weighing ``CURVE_WEIGHT``: dead reckoning through
        a bend against a length along a known axis, so a loop's mismatch goes mostly into
        the curve).

        Solved by Gauss-Seidel on the normal equations with point 0 held at (0, 0): each
        point moves to the mean of where its edges put it. Plain Python, a few hundred
        sweeps over at most a few hundred edges.
        """
        vectors: list = [[] for _ in range(self.total_points)]
        stride = self.stride
        for key in self.edge_order:
            a, b = key // stride, key % stride
            if key in self.curved:  # a curve: its measured displacement, a to b
                vs = self.curved[key]
                vx = sum(v[0] for v in vs) / len(vs)
                vy = sum(v[1] for v in vs) / len(vs)
                vectors[b].append((a, vx, vy, CURVE_WEIGHT))
                vectors[a].append((b, -vx, -vy, CURVE_WEIGHT))
                continue
            lengths = self.edges[key]
            d = self.leaving[a][b]
            ux, uy = unit(d)
            mean = sum(lengths) / len(lengths)
            vectors[b].append((a, mean * ux, mean * uy, 1.0))  # p_b = p_a + v, weight 1
            vectors[a].append((b, -mean * ux, -mean * uy, 1.0))
        coords = [list(c) for c in self.coordinate]
        for _ in range(sweeps):
            moved = 0.0
            for n in range(1, self.total_points):
                vs = vectors[n]
                if not vs:
                    continue
                # The weighted mean of where its edges put it (all weights 1 without
                # curves: then the plain mean, to the last bit).
                w = sum(v[3] for v in vs)
                x = sum(v[3] * (coords[v[0]][0] + v[1]) for v in vs) / w
                y = sum(v[3] * (coords[v[0]][1] + v[2]) for v in vs) / w
                moved = max(moved, abs(x - coords[n][0]), abs(y - coords[n][1]))
                coords[n][0], coords[n][1] = x, y
            if moved < 1e-4:  # 0.1 mm: far below what the map can resolve
                break
        if COLLECT_ON_ARRIVAL:
            # MicroPython: the last sweep's floats lie wherever its garbage left holes, all
            # over the heap, to the next loop's closing; made again after a collection
            # (x 1.0: the same value, a new float), they lie together.
            gc.collect()
        self.coordinate = [(x * 1.0, y * 1.0) for x, y in coords]

    def _leave(self, n: int, direction: float) -> str:
        if self.angled:  # ways at any angle, as the robot reads them now
            from linefollow_sim.controller.way_angles import leave_token

            return leave_token(self, n, direction)
        way = relative_turn(self.direction, direction)
        self._quarters += QUARTERS[int(direction - self.direction) % 4]
        self.direction = direction
        return way

    def choose(self, ways: frozenset, at: Arrival) -> str:
        if isinstance(at.time_model, TimeModel):
            self._model = at.time_model
        self._now = ways
        if self._plan is not None:
            return self._follow_plan(ways, at)
        if self.angled:
            from linefollow_sim.controller.way_angles import named_again

            again, at = named_again(self, ways, at)
            if again:
                return again
        n = self._arrive(ways, at)
        if n < 0:
            return STOP_HERE  # over the point budget (failure set)
        if self._route and self._route[0] == n and len(self._route) > 1:
            # On a trip along known edges: on to the next point of the route.
            self._route.pop(0)
            return self._leave(n, self.leaving[n][self._route[0]])
        self._route = []  # arrived (or somewhere unexpected): decide afresh
        return self._decide(n)

    def _decide(self, n: int) -> str:
        """At point ``n``, no trip under way: the next open way, near or far."""
        open_ways = sorted(self.ways[n] - self.driven[n])
        if open_ways:
            return self._leave(n, open_ways[0])
        path, _ = nearest(self.graph(), n, self.incomplete())
        if not path:
            self.finished = True
            if self.goal is None:
                # Every way of every point explored, and no end zone among them: there is
                # nothing to plan to, and no fast run to start.
                self.failure = GOAL_NOT_FOUND
                self.failure_reason = "mapped every way of every point and found no end zone"
                return STOP_HERE
            if self.p.return_to_start == "drive" and n != 0:
                self.returning = True
                home, _ = dijkstra(self.graph(), n, 0)
                self._route = home[1:]  # like any trip: the points still ahead
                return self._leave(n, self.leaving[n][home[1]])
            if self.returning and n == 0:
                # Back on the start (a dead end): the mission turns round, then starts the
                # fast run, which plans from here.
                self.returning = False
                self.ready_for_fast_run = True
                return BACK
            return STOP_HERE
        self._route = path[1:]
        return self._leave(n, self.leaving[n][path[1]])

    # -- planning and the fast run --------------------------------------------------------
    def plan(self, start: int = 0, model: TimeModel | None = None) -> list:
        """The fast run's points, start to goal, by the objective; records plan_info."""
        if self.goal is None:
            return []
        g = self.graph()
        path, length = dijkstra(g, start, self.goal)
        _, a_length = astar(g, start, self.goal, self.coordinate)
        info: dict = {
            "objective": self.p.objective,
            "dijkstra_length_m": length,
            "astar_length_m": a_length,
        }
        model = model or TimeModel()
        if self.p.objective == "time":
            path, seconds = fastest_path(g, self.leaving, start, 2, self.goal, model)
            info["expected_time_s"] = seconds
        else:
            info["expected_time_s"] = route_time_s(path, g, self.leaving, model)
        info["path"] = path
        info["length_m"] = sum(edge_length(g, a, b) for a, b in zip(path, path[1:]))
        info["time_model"] = model.as_dict()
        self.plan_info = info
        return path

    def start_fast_run(self) -> None:
        """Plan from the start (the robot is there, heading north) and replay."""
        self.ready_for_fast_run = False
        self._plan = self.plan(0, self._model)
        self._plan_i = 0  # index in the plan of the last point passed
        self.direction = 2
        if not self._plan:
            self.failure = GOAL_NOT_FOUND
            self.failure_reason = "the map has no end zone: nothing to plan to"

    def _follow_plan(self, ways: frozenset, at: Arrival) -> str:
        plan = self._plan or []
        if at.goal:
            return STOP_HERE
        i = self._plan_i + 1
        if self.angled:  # a bend met or rounded inside the plan (way_angles.plan_bend)
            from linefollow_sim.controller.way_angles import plan_bend

            inside, i = plan_bend(self, plan, i, ways, at)
            if inside:
                return inside
        if i + 1 >= len(plan):
            self.failure = LOST
            self.failure_reason = "fast run: past the plan's last point without an end zone"
            return BACK
        n, target = plan[i], plan[i + 1]
        # Arrived along the edge from the plan's last point (a curve ends turned).
        self.direction = opposite(self.leaving[n][plan[i - 1]])
        way = relative_turn(self.direction, self.leaving[n][target])
        if self.angled:
            from linefollow_sim.controller.way_angles import plan_token

            way = plan_token(self, self.leaving[n][target], ways)
        if way not in ways and not (way[:1] in ("+", "-") and ways):
            self.failure = LOST
            self.failure_reason = (
                f"fast run: at point {n} the plan turns {way}, the robot sees {sorted(ways)}"
            )
            return BACK
        self._plan_i = i
        return self._leave(n, self.leaving[n][target])

    def report(self) -> dict:
        return {
            "point": list(self.point),
            "passed": list(self.passed),
            "type": list(self.type),
            "explored": [self.explored(n) for n in range(self.total_points)],
            "coordinate": [list(c) for c in self.coordinate],
            "total_points": self.total_points,
            "adjacency": {str(k): v for k, v in self.adjacency().items()},
            "goal": self.goal,
            "finished": self.finished,
            "plan": self.plan_info,
        }
