"""Phase ``follow``: a line follower in charge, watching for what comes next.

- half of the array dark, or all of a half but one inner sensor (a side branch, a
  crossing line, the end zone; see ``branch_marks``): the crossing begins (phase
  ``crossing``, in the same tick); all of a half but its outermost sensor (a gap over
  it), for ``weak_branch_m`` to one and a half tape widths of travel and then over: a
  branch was crossed, the crossing began where it was first seen;
- no tape under the array for ``gap_m``: the line ended, a dead end. Its point lies half a
  tape width before where the array lost the tape; the robot turns round there. While it
  makes sure, it drives on along the line's direction: the follower's last command can be
  a hard turn (its derivative term kicks as the tape's end leaves the array), and repeated
  it spins the robot in place, where no distance is driven and no gap ever completes.
  Tape that the array meets amid that gap more than a line width from where it lost the
  line, none of it within a line width of the middle, is another line beyond the dead
  end, not the line going on across a tape gap: the dead end is decided then.
"""

import math

from linefollow_sim.controller.contract import STOP
from linefollow_sim.controller.line_sensor import one_dark_run
from linefollow_sim.controller.mission.events import decide
from linefollow_sim.controller.mission.phase import Phase
from linefollow_sim.controller.vocab import BACK, LEFT, RIGHT, RUNNING

TYPE_CHECKING = False  # (typing's, which MicroPython lacks: True for mypy only)
if TYPE_CHECKING:
    from linefollow_sim.controller.mission.mission import Mission

# A weak branch reading counts only if it began with the robot heading along the line (a
# follower swinging 10 degrees off it on a bend sees a line as steeply as a branch).
WEAK_HEADING_RAD = math.radians(5.0)
HISTORY = 64  # the mask's last changes kept while following
ANGLED_AFTER_M = 0.05  # no angled junction read this soon after a turn (the line left)
# A line that reappears after a gap more than a line width from where the array lost it,
# the middle of the array light, for BEYOND_TICKS readings in a row, is another line
# beyond a dead end, not the line going on (a gap's far side lies where the line was: 3
# cm across in the few millimetres of a gap is a line at 85 degrees to the one followed).
BEYOND_TICKS = 2


class FollowPhase(Phase):
    name = "follow"

    def __init__(self) -> None:
        self.gap_start: float | None = None  # where the array last lost the tape
        self.weak_s: float | None = None  # where a weak branch reading began
        self.weak_ways: set = set()  # the sides it showed

        self.last_offset = 0.0  # the line's last position across the array, m, left +
        self.search_rad: float | None = None  # rotation where a search for the line began
        self.search_dir = 1
        self.seen_ticks = 0  # readings in a row with the line seen
        self.gap_before: float | None = None  # the gap the last reading broke, if any
        # The mask's changes while following, (where, mask, rotation), the last HISTORY: what
        # an angled junction's reading begins with (``mission/angled.py``).
        self.history: list = []
        self.last_mask = 0
        self.split_s: float | None = None  # where the mask last became two dark runs or more
        self.angled: object = None  # the angled crossing phase, made when first needed
        self.beyond_ticks = 0  # readings in a row of tape off the middle only, amid a gap

    def reset(self) -> None:
        self.gap_start = None
        self.seen_ticks = 0
        self.beyond_ticks = 0
        self.gap_before = None
        self.weak_s = None
        self.last_offset = 0.0
        self.search_rad = None
        self.history = []
        self.split_s = None

    def step(self, m: "Mission", t: float, s: float, mask: int, offset: float | None) -> tuple:
        gap = self.gap_start
        if (
            gap is not None
            and offset is not None
            and not mask & m.middle_group
            and abs(offset - self.last_offset) > m.p.line_width_m
        ):
            # (BEYOND_TICKS; with no sensor dark only the analog readings place the line:
            # the gap goes on)
            if mask:
                self.beyond_ticks += 1
                if self.beyond_ticks >= BEYOND_TICKS:
                    return self._dead_end_at(m, t, s, gap)
            return m.hold_axis()
        self.beyond_ticks = 0
        if s < m.ignore_until:
            if self.history:
                self.history = []
                self.split_s = None
        else:
            if mask != self.last_mask:
                # Keep the mask's change, and where it became two dark runs or more.
                self.last_mask = mask
                history = self.history
                history.append((m.edge_s, mask, m.odo.rotation_rad))
                if len(history) > HISTORY:
                    history.pop(0)
                if mask and not one_dark_run(mask):
                    if self.split_s is None:
                        self.split_s = m.edge_s
                else:
                    self.split_s = None
            left, right = mask & m.left_group, mask & m.right_group
            begin_s = None
            after = False  # begun after the fact, from a weak reading now over
            if left in m.left_marks or right in m.right_marks:
                begin_s = m.edge_s
            elif left == m.left_weak or right == m.right_weak:
                if self.weak_s is None:
                    rot = m.odo.rotation_rad
                    if abs(rot - m.axis.mean(s, rot)) < WEAK_HEADING_RAD:
                        self.weak_s = m.edge_s
                        self.weak_ways = set()

                if self.weak_s is not None:
                    self.weak_ways.add(LEFT if left == m.left_weak else RIGHT)
            elif self.weak_s is not None:
                # A weak reading as long as a tape is wide, and over: a branch crossed. (A
                # wide line, or one met steeply, darkens as much, but for longer or shorter.)
                across = m.edge_s - self.weak_s
                if m.p.weak_branch_m <= across <= 1.5 * m.p.line_width_m:
                    begin_s = self.weak_s
                    after = True
                self.weak_s = None
            elif (
                self.split_s is not None
                and s >= m.ignore_until + ANGLED_AFTER_M
                and m.p.angled_ways
                and not m.g.sensor_x_m  # angled ways are read on a row of sensors
            ):
                from linefollow_sim.controller.mission.angled import begin_if_split

                cmd = begin_if_split(m, self, t, s, mask, offset)
                if cmd is not None:
                    return cmd
            if begin_s is not None:
                m.crossing.begin(m, t, s, begin_s)
                if after:  # with the ways the weak reading showed
                    m.crossing.ways |= self.weak_ways
                self.weak_s = None
                m.go("crossing")
                return m.crossing.step(m, t, s, mask, offset)
        odo = m.odo
        m.tape_end.add(t, s, m.line.darkness, odo.x_m, odo.y_m, odo.heading_rad, offset)
        if offset is None and self.seen_ticks == 1 and self.gap_before is not None:
            # One reading amid a gap is noise (30 counts put an outer sensor over the
            # presence threshold now and then past a tape's end): the gap goes on, and the
            # lone reading's position tells nothing about where the line went.
            self.gap_start = self.gap_before
            self.last_offset = 0.0
        if offset is None:
            self.seen_ticks = 0
        if (
            offset is None
            and self.search_rad is None
            and self.gap_start is None
            and abs(self.last_offset) >= m.p.lost_side_m
        ):
            # The line left the array sideways (the follower cut a bend too tight): no
            # tape's end, which leaves the array end on. Turn towards it.
            self.search_rad = odo.rotation_rad
            self.search_dir = 1 if self.last_offset > 0 else -1
        if self.search_rad is not None:
            if offset is None:
                turned = (odo.rotation_rad - self.search_rad) * self.search_dir
                if turned > m.p.max_search_rad:
                    return m.fail("lost the line off the side of the array")
                d = m.p.turn_slow_duty * self.search_dir
                return (-d, d)
            self.search_rad = None
            m.follower.reset()
        if offset is None:
            if self.gap_start is None:
                self.gap_start = m.edge_s
                m.axis.hold(s, m.odo.rotation_rad)
            if s - self.gap_start > m.p.gap_m:
                # The tape ended: a dead end. Its point lies half a tape width before the
                # end of the tape.
                return self._dead_end_at(m, t, s, self.gap_start)
            return m.hold_axis()
        self.gap_before = self.gap_start
        self.gap_start = None
        self.seen_ticks += 1
        self.last_offset = offset
        m.axis.add(s, odo.rotation_rad, offset, odo.x_m, odo.y_m)
        # The follower's (left, right) pair as it is: a Command built every follow tick
        # cost 2.5k instructions (a namedtuple's constructor is a Python function).
        return m.follower.command(offset, t, m.odo)

    def _dead_end_at(self, m: "Mission", t: float, s: float, gap_s: float) -> tuple:
        """The tape ended where the gap began (``gap_s``, m of travel): a dead end, and
        the robot turns round."""
        ahead, side = self.dead_end(m, s, gap_s)
        self.gap_start = None
        self.beyond_ticks = 0
        decide(m, t, frozenset(), ahead, side)
        if m.status == RUNNING:
            m.begin_turn(BACK)
        return STOP

    def dead_end(self, m: "Mission", s: float, lost_s: float) -> tuple:
        """(ahead_m, axle_side_m): the dead end's point from the axle now, along the
        heading, and the axle's offset to the left of it (``decide``'s terms). From the
        tape's end located in the analog readings when they tell
        (:mod:`linefollow_sim.controller.tape_end`), else from where the array lost it
        (``lost_s``)."""
        back = m.p.line_width_m / 2 + m.p.distance.tape_end_lag_m
        line = math.pi / 2 + m.axis.held_rad  # the line's direction in the odometry frame
        cal = m.p.distance
        found = m.tape_end.locate(lost_s, m.g.sensor_offset_m, line, cal.creep_lag_s)
        if found is None:
            ahead = lost_s - s + m.g.sensor_offset_m - back
            ref = m.axis.side_reference(lost_s, m.g.sensor_offset_m)
            return ahead, m.axis.side_now(ref, m.odo.x_m, m.odo.y_m)
        qx, qy, m.point_mps = found
        dx = qx - back * math.cos(line) - m.odo.x_m
        dy = qy - back * math.sin(line) - m.odo.y_m
        c, sn = math.cos(m.odo.heading_rad), math.sin(m.odo.heading_rad)
        return dx * c + dy * sn, dx * sn - dy * c
