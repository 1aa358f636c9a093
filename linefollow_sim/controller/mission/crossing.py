"""Phases ``crossing`` and ``to_centre``: read a junction while the array crosses it.

While the array crosses a junction the robot holds the line's direction by its encoders
(the array cannot steer there). A side branch is the whole half of the array dark, or all
of it but one sensor (a tape gap or worn edge out on the branch: ``branch_marks``), at any
tick of the crossing; the crossing ends when both outermost sensors see floor again (and
neither half shows a branch), half a tape width on from its start at the soonest. Tape
under the array anywhere from ``probe_from_m`` to ``probe_ahead_m`` further on is the way
on (met 30 degrees off the line, the line ahead sits under an outermost sensor; a tape gap
there hides part of the window, not all of it). The junction centre is midway between the
first and the last dark reading, one sensor offset ahead of where the array saw it. Then
the navigator decides: straight on (back to ``follow``), or drive the axle onto the centre
(``to_centre``) and turn there. Dark under the whole array for longer than ``end_zone_m``
is the end zone (phase ``end_zone``).

The robot rarely crosses a junction exactly on its line: a few millimetres to one side,
which after a turn becomes a few millimetres along the next segment, and it brakes a
centimetre past the centre, which after a turn is a centimetre to the side. The crossing
keeps the axle's side offset from the line (from the array's last reading before the
junction and the encoders since), so that segments end and start at the junction itself.
"""

from linefollow_sim.controller.contract import STOP
from linefollow_sim.controller.line_sensor import one_dark_run
from linefollow_sim.controller.mission.events import decide
from linefollow_sim.controller.mission.phase import Phase
from linefollow_sim.controller.vocab import EXPLORE, FAST, LEFT, RIGHT, RUNNING, STRAIGHT

TYPE_CHECKING = False  # (typing's, which MicroPython lacks: True for mypy only)
if TYPE_CHECKING:
    from linefollow_sim.controller.mission.mission import Mission

HISTORY = 64  # the mask's last changes kept (as the follow phase keeps them)


class CrossingPhase(Phase):
    name = "crossing"

    def __init__(self) -> None:
        self.begin_s = 0.0  # where the array first saw the crossing
        self.begin_t = 0.0
        self.end_s = -1.0  # where both outermost sensors saw floor again (-1: not yet)
        self.all_dark_s: float | None = None  # where the whole array went dark
        self.ways: set = set()
        self.weak_from: dict = {}  # way -> where its weak reading began
        self.side_ref: tuple = (0.0, None, None)  # the axle's side offset before the junction

    def begin(self, m: "Mission", t: float, s: float, begin_s: float | None = None) -> None:
        """The crossing begins; ``begin_s``: it began there already (seen after the fact),
        the line's direction and the side offset read from before that."""
        self.begin_s = m.edge_s if begin_s is None else begin_s
        self.begin_t = t
        ref_s = s if begin_s is None else begin_s
        m.axis.hold(ref_s, m.odo.rotation_rad)
        self.side_ref = m.axis.side_reference(ref_s, m.g.sensor_offset_m)
        self.end_s = -1.0
        self.all_dark_s = None
        self.ways = set()
        self.weak_from = {}

    def step(self, m: "Mission", t: float, s: float, mask: int, offset: float | None) -> tuple:
        p = m.p
        f = m.following
        if mask != f.last_mask:  # the mask's changes, for a reading at other angles
            f.last_mask = mask
            f.history.append((m.edge_s, mask, m.odo.rotation_rad))
            if len(f.history) > HISTORY:
                f.history.pop(0)
        if mask == m.all_sensors:
            if self.all_dark_s is None:
                self.all_dark_s = m.edge_s
            if s - self.all_dark_s > p.end_zone_m:
                if m.stage != FAST and getattr(m.navigator, "probes_end_zone", False):
                    # Cross the zone first: the line may go on past it (a pass-through goal).
                    m.end_zone.begin_probe(s, self.all_dark_s)
                    m.go("end_zone")
                    return m.hold_axis()
                # The goal point is the end zone's centre, half its size past its edge.
                goal_ahead = self.all_dark_s - s + m.g.sensor_offset_m
                goal_ahead += p.end_zone_size_m / 2
                choice = decide(m, t, frozenset(), goal_ahead, self.axle_side_m(m), goal=True)
                m.end_zone.begin(s, self.all_dark_s, choice)
                m.go("end_zone")
                return m.hold_axis()
        else:
            self.all_dark_s = None
        if self.end_s < 0:
            lm, rm = mask & m.left_group, mask & m.right_group
            left = self.side(m, LEFT, lm in m.left_marks, lm == m.left_weak)
            right = self.side(m, RIGHT, rm in m.right_marks, rm == m.right_weak)
            # A tape under the array darkens each sensor for at least its width, so the
            # crossing is not behind the array before it has moved half a width on (less
            # is noise at the tape's near edge: the paper's follower, braked for a pivot
            # there, has the array creep a millimetre across grey readings).
            half_on = m.edge_s - self.begin_s >= 0.5 * p.line_width_m
            if half_on and not (left or right or mask & m.outer_sensors):
                self.end_s = m.edge_s
        elif s < self.end_s + m.probe_m:
            # Tape ahead, once the crossing tape is behind; with angled ways, only at the
            # window's end (a corner turning back 120 degrees leaves its tapes' overlap
            # under the middle sensors for 1-2 cm past the crossing: mapping.md).
            if mask and s >= self.end_s + m.probe_from_m and not m.p.angled_ways:
                self.ways.add(STRAIGHT)
        else:
            if mask:
                self.ways.add(STRAIGHT)
            centre_s = 0.5 * (self.begin_s + self.end_s) + m.branch_offset_m
            if m.p.angled_ways and not m.g.sensor_x_m:
                # (Imported here: off the heap of a run on right angles.)
                from linefollow_sim.controller.mission.skew import skewed

                if mask and not one_dark_run(mask) or skewed(m, self.begin_s, f.history):
                    # Not a right angle (a second tape beside the one ahead past the
                    # crossing, or a branch askew; not the tape ahead off the middle alone:
                    # a curve leaving the junction puts it there too): read on by angle
                    # (mission/angled.py; on a board whose sensors are one row, which the
                    # reading assumes).
                    from linefollow_sim.controller.mission.angled import read_on

                    return read_on(m, t, s, self.begin_s, mask, offset)
            choice = decide(m, t, frozenset(self.ways), centre_s - s, self.axle_side_m(m))
            if m.status != RUNNING:
                return STOP
            if choice == STRAIGHT:
                if m.stage == EXPLORE:
                    crossed = s - self.begin_s
                    lost = (t - self.begin_t) - crossed / m.time_model.cruise_mps
                    m.time_model.add_turn(STRAIGHT, max(0.0, lost))
                m.follower.reset()
                m.ignore_until = s + p.after_turn_ignore_m
                m.go("follow")
                return m.following.step(m, t, s, mask, offset)
            m.to_centre.begin(centre_s, choice)
            m.go("to_centre")
        return m.hold_axis()

    def side(self, m: "Mission", way: str, strong: bool, weak: bool) -> bool:
        """Whether this reading shows a branch ``way``, noting it: a strong reading at
        once, a weak one (all of the half but its outermost sensor, also what a line met
        steeply darkens) once it has lasted ``weak_branch_m``."""
        if strong:
            self.ways.add(way)
        if not weak:
            self.weak_from.pop(way, None)
            return strong
        start = self.weak_from.setdefault(way, m.edge_s)
        if m.edge_s - start >= m.p.weak_branch_m:
            self.ways.add(way)
        return True

    def axle_side_m(self, m) -> float:
        """The axle's offset from the line now (left positive): before the junction,
        plus the encoders' sideways travel since, across the line's held direction."""
        return m.axis.side_now(self.side_ref, m.odo.x_m, m.odo.y_m)


class ToCentrePhase(Phase):
    """Drive the axle onto the junction centre by encoder distance, then turn."""

    name = "to_centre"

    def __init__(self) -> None:
        self.centre_s = 0.0
        self.way = ""

    def begin(self, centre_s: float, way: str) -> None:
        self.centre_s = centre_s
        self.way = way

    def step(self, m: "Mission", t: float, s: float, mask: int, offset: float | None) -> tuple:
        if s >= self.centre_s - m.p.brake_lead_m:
            if m.p.angled_ways and m.stage == EXPLORE:
                from linefollow_sim.controller.mission.skew import at_centre

                at_centre(m, mask)
            m.begin_turn(self.way)
            return STOP
        return m.hold_axis()
