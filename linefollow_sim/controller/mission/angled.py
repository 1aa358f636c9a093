"""Phase ``angled``: read a junction whose ways leave at angles other than right angles.

Beyond the paper (its junctions are right angles). A way leaving the line at 45 degrees
does not darken a whole half of the array at once, as a right-angle branch does: the line's
dark run widens towards it, then a second dark run parts from the line and walks out to the
array's edge (a Y: the line's run widens both ways, then splits in two and the middle goes
light). The follow phase keeps the dark mask's changes while it follows
(``FollowPhase.history``); a second dark run for ``SPLIT_M`` of travel, after the line's run
was wider than ``WIDE_SHARE`` line widths, begins this phase (:func:`split_began`), which
this module's lazy import keeps off the heap of a run on right angles.

The phase holds the line's direction by the encoders (as the right-angle crossing does),
feeds every change of the mask since the widening began to a
:class:`~linefollow_sim.controller.way_angles.WayReading`, and ends once no sensor off the
line has been dark for ``CLEAR_M`` (or after ``MAX_M``). The ways out come as the reading's
angles relative to the line arrived on: within ``AXIS_TOLERANCE_RAD`` of straight on or of
a right angle the right-angle ways ("straight", "left", "right"), else angle tokens ("+45":
:func:`~linefollow_sim.controller.way_angles.angle_way`). The junction centre is the
reading's fitted centre, one array offset ahead; then the navigator decides, as at any
point (:func:`~linefollow_sim.controller.mission.events.decide`).
"""

import math

from linefollow_sim.controller.contract import STOP
from linefollow_sim.controller.mission.events import decide
from linefollow_sim.controller.mission.phase import Phase
from linefollow_sim.controller.vocab import EXPLORE, LEFT, RIGHT, RUNNING, STRAIGHT
from linefollow_sim.controller.way_angles import WayReading, angle_way

SPLIT_M = 0.002  # a second dark run counts once it lasted this much travel (not a flicker)
WIDE_SHARE = 1.4  # ... and the line's run spanned more than this many line widths before
SPLIT_HEADING_RAD = math.radians(12.0)  # ... with the robot heading along the line
LOOK_BACK_M = 0.08  # how far back the widening is looked for
CLEAR_M = 0.01  # the reading ends this far past the last dark sensor off the line
MAX_M = 0.10  # ... or this far past its beginning
FEED_BEFORE_M = 0.03  # a right-angle crossing read on by angle: its changes from this before
AXIS_TOLERANCE_RAD = math.radians(5.0)  # a way this close to an axis is a right-angle way


def begin_if_split(m, follow, t: float, s: float, mask: int, offset: float | None) -> tuple | None:  # noqa: ANN001, E501
    """Hand over to the angled crossing (made the first time) if the follow phase's dark
    runs show an angled junction; else None (the follower goes on)."""
    split_s = follow.split_s
    if split_s is None:
        return None
    began = split_began(m, follow.history, split_s)
    if began is None:
        return None
    return _begin(m, follow, t, s, began, mask, offset, began)


def split_began(m, history: list, split_s: float) -> float | None:  # noqa: ANN001 - Mission
    """Where the line's run began to widen (m of travel), if the second dark run that
    began at ``split_s`` parted from a widened line; None if not (a noise flicker, a line
    beside the one followed)."""
    if m.edge_s - split_s < SPLIT_M:
        return None
    rot = m.odo.rotation_rad
    if abs(rot - m.axis.mean(m.odo.distance_m, rot)) > SPLIT_HEADING_RAD:
        return None  # swung off the line (a bend, a pivot): a line seen steeply, not a way
    lateral = m.g.lateral_offsets_m()
    wide = WIDE_SHARE * m.p.line_width_m
    began = None
    for k in range(len(history) - 1, -1, -1):
        s_k, mask = history[k][0], history[k][1]
        if s_k < split_s - LOOK_BACK_M:
            break
        if s_k >= split_s:
            continue
        span = _one_run_span(mask, lateral)
        if span is None:
            if began is not None:
                break  # the widening's beginning: the mask before it was not one run
            continue
        if span > wide:
            began = s_k
        elif began is not None:
            return s_k  # the last reading of the plain line before it widened
    return began


def _one_run_span(mask: int, lateral: tuple) -> float | None:
    """The lateral span (m) of the dark sensors when they form one run, else None."""
    lo = hi = None
    prev = -2
    for i in range(len(lateral)):
        if mask >> i & 1:
            if lo is not None and prev != i - 1:
                return None
            if lo is None:
                lo = i
            hi = i
            prev = i
    if lo is None or hi is None:
        return None
    return abs(lateral[lo] - lateral[hi])


class AngledCrossingPhase(Phase):
    """Cross a junction with ways at any angle, reading them; then ask the navigator."""

    name = "angled"

    def __init__(self, m) -> None:  # noqa: ANN001 - Mission
        lateral = m.g.lateral_offsets_m()
        self.lateral = lateral
        self.line_width_m = m.p.line_width_m
        # The sensors a line width or more off the line arrived on: dark only over a way
        # leaving it (the follower keeps the line within a few millimetres of the middle).
        self.off_line = 0
        for i in range(len(lateral)):
            if abs(lateral[i]) > m.p.line_width_m:
                self.off_line |= 1 << i
        self.reading = WayReading(lateral, m.p.line_width_m)
        self.begin_s = 0.0
        self.begin_t = 0.0
        self.last_off_s = 0.0  # where a sensor off the line was last dark
        self.turned_sum = 0.0
        self.turned_n = 0
        self.side_ref: tuple = (0.0, None, None)

    def begin(self, m, t: float, s: float, begin_s: float, history: list, feed_s: float) -> None:  # noqa: ANN001, E501
        """The junction began at ``begin_s``: hold the line's direction from before it,
        and read every change of the mask since ``feed_s``."""
        self.begin_s = begin_s
        self.begin_t = t
        m.axis.hold(begin_s, m.odo.rotation_rad)
        self.side_ref = m.axis.side_reference(begin_s, m.g.sensor_offset_m)
        m.crossing.side_ref = self.side_ref  # the stop after it reads the axle's side there
        self.reading = WayReading(self.lateral, self.line_width_m)
        self.turned_sum = 0.0  # the heading off the line, summed over readings off it
        self.turned_n = 0
        for s_k, mask, rot in history:
            if s_k >= feed_s:
                self.add(m, s_k, mask, rot)
        self.last_off_s = m.edge_s

    def add(self, m, along_m: float, mask: int, rotation_rad: float) -> None:  # noqa: ANN001
        """One reading; where a sensor off the line is dark, note the heading off the
        line's held direction (the follower steered towards the way before the reading
        began, and the ways' angles are read against the travel)."""
        self.reading.add(along_m, mask)
        if mask & self.off_line:
            self.turned_sum += rotation_rad - m.axis.held_rad
            self.turned_n += 1

    def step(self, m, t: float, s: float, mask: int, offset: float | None) -> tuple:  # noqa: ANN001
        if mask == m.all_sensors:
            # The whole array dark: the end zone (or a right-angle line), the crossing's.
            m.crossing.begin(m, t, s, m.edge_s)
            m.go("crossing")
            return m.crossing.step(m, t, s, mask, offset)
        if mask != self.reading.last_mask:
            self.add(m, m.edge_s, mask, m.odo.rotation_rad)
        if mask & self.off_line:
            self.last_off_s = m.edge_s
        if m.edge_s - self.last_off_s < CLEAR_M and m.edge_s - self.begin_s < MAX_M:
            return m.hold_axis()
        side = self.axle_side_m(m)
        if m.edge_s < self.probe_s(m, side) and m.edge_s - self.begin_s < MAX_M:
            return m.hold_axis()
        turned = self.turned_sum / self.turned_n if self.turned_n else 0.0
        ways = []
        for a in self.reading.ways(self.begin_s, side):
            ways.append(relative_way(a if a == 0.0 else a + turned))
        if not ways:
            # No way read at all (no tape under the middle, no way fitted): not a
            # junction the reading can tell; the follower takes over again.
            m.follower.reset()
            m.go("follow")
            return m.following.step(m, t, s, mask, offset)
        centre_s = self.reading.centre_m + m.branch_offset_m
        choice = decide(m, t, frozenset(ways), centre_s - s, side)
        if m.status != RUNNING:
            return STOP
        if choice == STRAIGHT:
            if m.stage == EXPLORE:
                lost = (t - self.begin_t) - (s - self.begin_s) / m.time_model.cruise_mps
                m.time_model.add_turn(STRAIGHT, max(0.0, lost))
            m.follower.reset()
            m.ignore_until = s + m.p.after_turn_ignore_m
            m.go("follow")
            return m.following.step(m, t, s, mask, offset)
        m.to_centre.begin(centre_s, choice)
        m.go("to_centre")
        return m.hold_axis()

    def probe_s(self, m, side: float) -> float:  # noqa: ANN001 - Mission
        """Where (m of travel) the tape under the middle sensors tells a way on: as late as
        the stop on the centre allows (the crossing's probe bound: a sensor offset past
        the centre less half a tape, the braking lead and 3 mm). The line arrived on ends
        half a width past the centre and a way leaving backwards (135 degrees) overlaps
        it 1-2 cm on under the middle sensors: a reading ended sooner, where the last
        way off the line left the array before the centre, read that as a way on."""
        self.reading.ways(self.begin_s, side)  # (its centre)
        lead = m.branch_offset_m - 0.5 * m.p.line_width_m - m.p.brake_lead_m - 0.003
        return self.reading.centre_m + lead

    def axle_side_m(self, m) -> float:  # noqa: ANN001 - Mission
        """The axle's offset from the line arrived on now (left positive)."""
        return m.axis.side_now(self.side_ref, m.odo.x_m, m.odo.y_m)


def relative_way(angle_rad: float) -> str:
    """The way out at ``angle_rad`` (left positive) off straight on: a right-angle way
    within ``AXIS_TOLERANCE_RAD`` of one, else its angle token."""
    if abs(angle_rad) <= AXIS_TOLERANCE_RAD:
        return STRAIGHT
    if abs(angle_rad - math.pi / 2) <= AXIS_TOLERANCE_RAD:
        return LEFT
    if abs(angle_rad + math.pi / 2) <= AXIS_TOLERANCE_RAD:
        return RIGHT
    return angle_way(angle_rad)


def read_on(m, t: float, s: float, begin_s: float, mask: int, offset: float | None) -> tuple:  # noqa: ANN001, E501
    """The right-angle crossing that began at ``begin_s`` saw ways at other angles: read
    them on in phase ``angled``, from the mask's changes since ``LOOK_BACK_M`` before."""
    return _begin(m, m.following, t, s, begin_s, mask, offset, begin_s - FEED_BEFORE_M)


def _begin(
    m, follow, t: float, s: float, began: float, mask: int, offset: float | None, feed_s: float
) -> tuple:  # noqa: ANN001, E501
    if follow.angled is None:
        follow.angled = AngledCrossingPhase(m)
        m._phases[follow.angled.name] = follow.angled
    follow.angled.begin(m, t, s, began, follow.history, feed_s)
    follow.history = []
    follow.split_s = None
    follow.weak_s = None
    m.go(follow.angled.name)
    return follow.angled.step(m, t, s, mask, offset)


def missed_turn(turn, m, turned: float) -> bool:  # noqa: ANN001 - TurnPhase, Mission
    """A turn on a maze with angled ways passed its window with no line: the reading that
    gave the way was off (or the way is not there). The navigator hears of it
    (the built-in mapping's :func:`~linefollow_sim.controller.way_angles.choose_again`)
    and may choose another way, turned to from here (True: the turn begins again, from
    the line's direction it began from, to that way); else the turn goes on to the next
    line, as far as turning round goes (the line it came by, at worst), and the segment
    driven shows the way taken (False)."""
    way = ""
    if getattr(m.navigator, "angled", False):
        from linefollow_sim.controller.way_angles import choose_again

        way = choose_again(m.navigator)
    if way:
        m.turn_kind = way
        turn.begin(m, way)  # (the line's held direction stays: start_rad is as it was)
        return True
    turn.min_rad = turned
    turn.max_rad = m.p.max_back_rad
    return False
