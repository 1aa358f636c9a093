"""Follow mode (``--algorithm follow``): a line-follower contest, start box to stop box.

After the calibration sweep the robot follows the one line at ``contest.duty``; no
junctions, no map. What the contest's floor puts in its way, and what the firmware does
(from its frames only: the dark sensors, the line's position, the encoders):

- a fork stub or a fake parallel line: more tape under the array than the line. The
  robot keeps to the line it was on: only the dark sensors within ``window_m`` of the
  line's last position count (the analog position is used while the array sees a
  single run of line width), so the other tape is ignored however near it comes;
- a gap or a dashed stretch: no tape under the array. The robot holds its heading (the
  mean encoder heading over the last ``axis_window_m`` of following) for up to
  ``gap_m``; longer, the line is lost (status ``lost``);
- a box edge: the whole array dark for no longer than ``edge_max_m``, the box's outline
  tape crossing the line. The robot holds its heading across it. It starts inside the
  start box, so the first edge is the start box's exit (``start_edges``); the next is the
  stop box's entry, and the robot stops with its axle at the box's centre (the rules' box
  length ``box_length_m``, known to the firmware as a rule, as the end zone's size is):
  status ``finished``. With ``check_far_side`` a bar after the start box's is the stop
  box's only once its far side is seen; otherwise it was the line crossing itself
  (:mod:`.stop_box`). A wide dark area (dark for longer than ``edge_max_m``: a filled
  stop box, an end zone) is where it stops too, its axle half the rules' end zone
  (``end_zone_size_m``) into it.
"""

import math

from linefollow_sim.controller.contract import STOP, Command
from linefollow_sim.controller.mission.phase import Phase
from linefollow_sim.controller.mission.stop_box import BACK_DUTY, STOPPING_M, StopBoxCheck
from linefollow_sim.controller.mission.stub_back_out import SEARCH, StubBackOut
from linefollow_sim.controller.navigation import Navigator
from linefollow_sim.controller.params import Param, Params
from linefollow_sim.controller.vocab import FINISHED


class ContestParams(Params):
    """The follow mode's settings (m, duty)."""

    FIELDS = (
        Param("duty", 0.5, "duty", "cruise duty of the follower", lo=0.05, hi=1.0),
        Param(
            "gap_m", 0.075, "m", "hold the heading this far without tape (a 40 mm gap)", lo=0.0,
            hi=0.5,
        ),
        Param(
            "window_m",
            0.016,
            "m",
            "only dark sensors this close to the line's last position count (decoys beside)",
            lo=0.001,
            hi=0.2,
        ),
        Param(
            "edge_max_m",
            0.05,
            "m",
            "the whole array dark no longer than this: a box edge (longer: a filled box)",
            lo=0.005,
            hi=0.5,
        ),
        Param(
            "keep_to_line",
            True,
            "",
            "keep to the line it was on (false: the centroid of all the tape under the array, "
            "as the maze follower steers; for comparison)",
        ),
        Param(
            "stub_m", 0.15, "m", "the line lost this soon after a fork: a stub, back out of it",
            lo=0.0, hi=1.0,
        ),
        Param("start_edges", 1, "", "box edges crossed before the stop box's", lo=0, hi=10),
        Param(
            "box_length_m", 0.40, "m", "the rules' stop box length along the line", lo=0.05,
            hi=5.0,
        ),
        Param(
            "check_far_side", True, "", "a bar is the stop box's entry only when its far "
            "edge or the line's end follows within box_length_m (false: the first bar after "
            "the start box's; a course that crosses itself then stops at the crossing)",
        ),
    )  # fmt: skip
    duty: float
    gap_m: float
    window_m: float
    edge_max_m: float
    keep_to_line: bool
    stub_m: float
    start_edges: int
    box_length_m: float
    check_far_side: bool


class FollowNavigator(Navigator):
    """A navigator with nothing to choose: the contest's line has no junctions."""

    name = "follow"

    def choose(self, ways: frozenset, at) -> str:  # noqa: ANN001 - the Arrival record
        raise ValueError("the follow mode has no junctions to choose at")


WIDE = 1e9  # _position: a run too wide to be the line (hold the heading, keep the track)


def nearest_runs(lateral: list, mask: int, track: float, prefer: int, window: float) -> tuple:
    """The runs of dark sensors in ``mask`` as (distance from ``track``, high, low, first,
    last) (m, left +; sensor indices): the nearest, the next (or None each) and how many
    runs there are. ``prefer`` (+1 left, after backing out of a stub): a run within twice
    ``window`` ranks by how far it lies on the other side instead."""
    n = len(lateral)
    best = second = None
    runs = 0
    i = 0
    while i < n:
        if not mask >> i & 1:
            i += 1
            continue
        j = i
        while j + 1 < n and mask >> (j + 1) & 1:
            j += 1
        hi, lo = max(lateral[i], lateral[j]), min(lateral[i], lateral[j])
        d = max(0.0, lo - track, track - hi)
        if prefer and d <= 2 * window:  # after backing out of a stub
            d = -prefer * 0.5 * (hi + lo)  # the run farthest on the other side
        if best is None or d < best[0]:
            second, best = best, (d, hi, lo, i, j)
        elif second is None or d < second[0]:
            second = (d, hi, lo, i, j)
        runs += 1
        i = j + 1
    return best, second, runs


def middle_run(lateral: list, mask: int) -> float | None:
    """The offset (m, left +) of the dark sensor nearest the array's centre, or None."""
    best = None
    for i in range(len(lateral)):
        if mask >> i & 1 and (best is None or abs(lateral[i]) < abs(best)):
            best = lateral[i]
    return best


class ContestPhase(Phase):
    name = "contest"

    def __init__(self) -> None:
        self.track = 0.0  # the line's last position across the array, m, left +
        self.gap_from: float | None = None  # distance where the array lost the line
        self.dark_from: float | None = None  # distance where the whole array went dark
        self.dark_full = False  # ... and whether every sensor was dark at once since
        self.edges = 0  # box edges crossed
        self.stop_at: float | None = None  # stop once the encoders have driven this far
        self.lost_gaps = 0
        self.longest_gap_m = 0.0
        self.last_s = 0.0  # the distance at the last position
        self.tail_to = 0.0  # past a box edge, hold the heading until the array is clear
        self.lateral = None  # each sensor's offset across the array (nominal), m, left +
        self.fork_s: float | None = None  # where other tape beside the line was first seen
        self.fork_last = 0.0  # ... and last seen
        self.fork_side = 0  # which side it was on (+1 left)
        self.prefer = 0  # backed out of a stub: take the tape on this side (+1 left)
        self.prefer_to = 0.0  # ... until here
        # The odometry's (x m, y m) of the line 3 cm before the fork, and the line's
        # heading there (rad): where a stub taken is backed out to.
        self.fork_pose: tuple | None = None
        self.out = StubBackOut()  # backing out of a stub taken
        self.box = StopBoxCheck()  # a bar that may be the stop box's entry, or a crossing

    def _position(self, m, s: float, mask: int, offset) -> float | None:  # noqa: ANN001
        """The line's position (m, left +) from the run of dark sensors nearest its last
        position, or None when no run is within the window (see the module's docstring).
        A run wider than the line (a fork stub still joined to it) is the line at its end
        nearest the last position."""
        if not m.p.contest.keep_to_line:
            return offset
        lateral = self.lateral
        if lateral is None:
            lateral = self.lateral = m.g.lateral_offsets_m()
        window = m.p.contest.window_m * (1 if self.gap_from is None else 2)
        best, second, runs = nearest_runs(lateral, mask, self.track, self.prefer, window)
        if best is None or best[0] > window:
            return None
        _, hi, lo, i, j = best
        if second is not None and second[0] <= 3 * window:  # two tapes: a fork, a decoy
            self._fork(m, s, 1 if second[1] + second[2] > hi + lo else -1)
        pitch = abs(lateral[0] - lateral[-1]) / max(1, len(lateral) - 1)
        width = m.p.line_width_m
        if hi - lo > 2 * width + pitch:
            return WIDE  # more than a line and a stub: a box edge met askew, or its tail
        if hi - lo <= width + 0.5 * pitch:  # one line's worth of dark sensors
            middle = 0.5 * (hi + lo)
            if runs == 1 and offset is not None and abs(offset - middle) <= 0.5 * pitch:
                return offset  # the analog position, precise between sensors
            return middle
        # Wider: a stub still joined to the line; the line is at the end nearest it was.
        inset = max(0.0, 0.5 * (width - pitch))
        a, b = hi - inset, lo + inset
        left = abs(a - self.track) <= abs(b - self.track)
        if self.prefer:
            left = self.prefer > 0
        self._fork(m, s, -1 if left else 1)
        return a if left else b

    def _fork(self, m, s: float, side: int) -> None:  # noqa: ANN001
        """Other tape beside the line, on ``side`` (+1 left): where a fork began. A new
        fork records where the line is (odometry), 3 cm behind the axle, and its heading:
        the axle's offset from the line is the array's reading of it and the heading's
        angle to the line over the array's lead (as LineAxis.side_reference reads it)."""
        if self.fork_s is None or s - self.fork_last > 0.05:
            self.fork_s = s
            odo = m.odo
            rot = odo.rotation_rad
            line = m.axis.mean(s, rot)
            side_m = -(self.track + m.g.sensor_offset_m * (rot - line))  # axle, left +
            dx, dy = -math.sin(line), math.cos(line)  # the line's direction (odometry)
            x = odo.x_m + side_m * dy - 0.03 * dx  # the left normal is (-dy, dx)
            y = odo.y_m - side_m * dx - 0.03 * dy
            self.fork_pose = (x, y, line)
        self.fork_last = s
        self.fork_side = side

    def _edge(self, m, mask: int) -> bool:  # noqa: ANN001
        """The whole array dark, or all of it but a sensor at one end (a box edge met a
        little askew darkens one end first and leaves it last)."""
        full = m.all_sensors
        right_end = m.outer_sensors ^ 1
        return mask == full or mask == full ^ 1 or mask == full ^ right_end

    def step(self, m, t: float, s: float, mask: int, offset) -> tuple:  # noqa: ANN001
        c = m.p.contest
        odo = m.odo
        box = self.box
        stop_at = self.stop_at
        if stop_at is not None and (s <= stop_at if box.backing else s >= stop_at):
            # Done only once no wheel has turned a count over the speed window: the
            # window lags the wheels, and the stop box is judged by the true speed
            # against the same stopped_mps (it saw 0.021 m/s when done at 0.02).
            if abs(m.speed.mps) > m.p.stopped_mps / 2:
                return STOP
            m.status = FINISHED
            m.go("done")
            return STOP
        if box.backing:  # past the stop box's centre when its far side was seen: back to it
            return self._back_to_centre(m)
        if self.out.stage is not None:  # backing out of a stub
            cmd = self._back_out(m, s, mask)
            if cmd is not None:
                return cmd
        if self.prefer and s > self.prefer_to:
            self.prefer = 0
        if self._edge(m, mask):  # a box edge, or a filled box: hold the heading
            return self._on_bar(m, s, mask)
        if self.dark_from is not None:
            # A box edge darkens the whole array at some point (met askew, one end
            # first): all but an end sensor throughout is a wide line with a stub at
            # that end (a 19 mm line covers three of the 3pi+'s five sensors).
            if s - self.dark_from <= c.edge_max_m and self.stop_at is None and self.dark_full:
                self.edges += 1
                if self.edges > c.start_edges and not box.waiting():
                    self._stop_box(m, self.dark_from)
            self.dark_from = None
            self.tail_to = s + m.p.line_width_m
        pos = self._position(m, s, mask, offset)
        if pos == WIDE or (s < self.tail_to and pos is not None and abs(pos - self.track) > 0.005):
            # A box edge's first or last sensors: not the line, whose position is kept.
            if self.gap_from is None and self.dark_from is None:
                m.axis.hold(s, odo.rotation_rad)
            return m.hold_axis(c.duty)
        if pos is None:
            return self._on_gap(m, s)
        if box.line_goes_on(s, c.box_length_m):
            self.edges -= 1  # the bar was the line crossing itself
            self.longest_gap_m = max(self.longest_gap_m, box.gap_m)
        if self.gap_from is not None:
            if box.waiting():  # a gap of the course, or tape beyond the line's end in a box
                box.gap_m = max(box.gap_m, s - self.gap_from)
            else:
                self.longest_gap_m = max(self.longest_gap_m, s - self.gap_from)
            self.gap_from = None
        elif c.keep_to_line:
            # The line moves across the array no faster than the robot drives along it
            # (45 degrees off): a jump is other tape coming or going at the array's side
            # (a box edge's near side, a decoy's end), which would kick the follower.
            most = max(0.0005, s - self.last_s)
            pos = max(self.track - most, min(self.track + most, pos))
        self.last_s = s
        self.track = pos
        m.axis.add(s, odo.rotation_rad, pos, odo.x_m, odo.y_m)
        left, right = m.follower.command(pos, t, odo)
        return Command(left, right)

    def _on_bar(self, m, s: float, mask: int) -> tuple:  # noqa: ANN001
        """The whole array dark (a bar across the line, or a filled box): hold the heading."""
        c = m.p.contest
        box = self.box
        if self.dark_from is None:
            self.dark_from = m.edge_s
            self.dark_full = False
            m.axis.hold(s, m.odo.rotation_rad)
        self.dark_full = self.dark_full or mask == m.all_sensors
        dark_from = self.dark_from
        if box.far_edge(dark_from, c.box_length_m):
            self.stop_at = box.found(s)
        if self.stop_at is None and s - dark_from > c.edge_max_m:
            # A wide dark area: a filled stop box (or an end zone), whose far side
            # may come soon: stop with the axle half the rules' end zone in.
            lead = m.g.sensor_offset_m + m.p.end_zone_size_m / 2 - 0.01
            self.stop_at = dark_from + lead
        return m.hold_axis(c.duty)

    def _on_gap(self, m, s: float) -> tuple:  # noqa: ANN001
        """No tape near the line's last position: a gap bridged on the heading held, the
        line's end in a stop box, a stub taken (backed out of), or the line lost."""
        c = m.p.contest
        gap_from = self.gap_from
        if gap_from is None:
            gap_from = self.gap_from = m.edge_s
            m.axis.hold(s, m.odo.rotation_rad)
        if s - gap_from > c.gap_m and self.box.waiting():
            self.stop_at = self.box.found(s)  # the line ended past a bar: the stop box
        if s - gap_from > c.gap_m and self.stop_at is None:
            fork = self.fork_s
            near = fork is not None and gap_from - fork < c.stub_m
            if near and self.fork_pose is not None and self.out.can_begin():
                # The tape ended soon after a fork: a stub was taken. Back out to
                # the line before the fork and take the other tape.
                self.out.begin(m.odo.rotation_rad)
                self.prefer = self.fork_side
                self.gap_from = None
                self.fork_s = None
                return STOP
            return m.fail("lost the line: no tape for " + str(round(c.gap_m * 100, 1)) + " cm")
        return m.hold_axis(c.duty)

    def _back_out(self, m, s: float, mask: int) -> tuple | None:  # noqa: ANN001
        """A tick of backing out of a stub (:mod:`.stub_back_out`); None when back on the
        line, which is then followed afresh."""
        out = self.out
        mid = (
            middle_run(self.lateral or m.g.lateral_offsets_m(), mask)
            if out.stage == SEARCH
            else None
        )
        cmd = out.step(m, self.fork_pose, self.prefer, mid)  # type: ignore[arg-type]
        if cmd is not None or out.stage is not None:
            return cmd
        self.gap_from = None
        self.fork_s = None
        self.track = mid  # type: ignore[assignment]
        self.prefer_to = s + m.p.contest.stub_m + 0.05
        m.axis.clear()
        m.follower.reset()
        return None

    def _stop_box(self, m, edge_s: float) -> None:  # noqa: ANN001
        """The stop box's entry seen at ``edge_s`` (the array at its near edge): stop with
        the axle at the box's centre, or (``check_far_side``) look for its far side first."""
        c = m.p.contest
        centre = edge_s + m.p.line_width_m / 2 + c.box_length_m / 2 + m.g.sensor_offset_m
        if c.check_far_side:
            self.box.begin(edge_s, centre)
        else:
            self.stop_at = centre - STOPPING_M

    def _back_to_centre(self, m) -> tuple:  # noqa: ANN001
        """Stop, then reverse on the heading held to the stop box's centre."""
        box = self.box
        if not box.moving_back:
            if abs(m.speed.mps) > m.p.stopped_mps:
                return STOP
            box.moving_back = True
        return m.hold_axis(-BACK_DUTY)

    def report(self) -> dict:
        return {
            "box_edges": self.edges,
            "crossings": self.box.crossings,
            "stubs_backed_out": self.out.backs,
            "stop_box_seen": self.stop_at is not None,
            "longest_gap_cm": round(self.longest_gap_m * 100, 2),
        }
