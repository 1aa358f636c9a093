"""Phases ``end_zone`` and ``reverse``: drive into the end zone, stop, or back out of it.

The end zone is seen as dark under the whole array for longer than a tape width. The robot
drives its axle ``end_zone_drive_m`` into it and stops: the stage is over. While mapping
the robot goes on past the goal: inside the zone the array sees black all round and cannot
find a line to turn onto, so it backs its axle out to the zone's edge and turns round
there by its encoders (``reverse``), and the array is then over the goal's own line.
(Backing the array itself out would put the axle almost on the junction before the goal
on a short goal edge.)
"""

from linefollow_sim.controller.contract import STOP
from linefollow_sim.controller.mission.events import decide
from linefollow_sim.controller.mission.phase import Phase
from linefollow_sim.controller.vocab import (
    BACK,
    EXPLORE,
    EXPLORED,
    FINISHED,
    RUNNING,
    STRAIGHT,
)

TYPE_CHECKING = False  # (typing's, which MicroPython lacks: True for mypy only)
if TYPE_CHECKING:
    from linefollow_sim.controller.mission.mission import Mission

# The probe of a pass-through goal: from half a centimetre past the zone's far edge (its
# nominal size; the array's reading there is the line, not the zone's edge) to 1.5 cm.
PROBE_FROM_M = 0.005
PROBE_TO_M = 0.015


class EndZonePhase(Phase):
    name = "end_zone"

    def __init__(self) -> None:
        self.start_s = 0.0  # where the end zone was recognised
        self.edge_s = 0.0  # where the array reached the zone's edge
        self.choice = ""  # the navigator's answer at the goal
        self.probing = False  # crossing the zone to see whether the line goes on
        self.line_on = False  # the probe saw the line past the zone's far edge

    def begin(self, s: float, edge_s: float, choice: str) -> None:
        self.start_s = s
        self.edge_s = edge_s
        self.choice = choice
        self.probing = False

    def begin_probe(self, s: float, edge_s: float) -> None:
        """Cross the zone before deciding (the navigator asks for it while exploring)."""
        self.begin(s, edge_s, "")
        self.probing = True
        self.line_on = False

    def probe(
        self, m: "Mission", t: float, s: float, mask: int, offset: float | None
    ) -> tuple | None:
        """Drive the array across the zone; just past its far edge (by the nominal size),
        tape under part of the array, not all of it, is the line going on: the goal is
        a pass-through point with a way straight on. Then decide (None: still crossing)."""
        past = s - self.edge_s - m.p.end_zone_size_m
        angled = m.p.angled_ways
        if past >= PROBE_FROM_M and mask and mask != m.all_sensors:
            if angled:
                # (Imported here: off the heap of a run on right angles.)
                from linefollow_sim.controller.mission.skew import narrow

                if narrow(m, mask):
                    self.line_on = True
            else:
                self.line_on = True
        if past < PROBE_TO_M:
            return m.hold_axis()
        self.probing = False
        c = m.crossing
        goal_ahead = self.edge_s - s + m.g.sensor_offset_m + m.p.end_zone_size_m / 2
        # A line going on is still there at the window's end (a zone met at an angle
        # ends in a corner, as narrow as a line for a centimetre, then nothing).
        ways = frozenset((STRAIGHT,)) if self.line_on and (mask or not angled) else frozenset()
        self.choice = decide(m, t, ways, goal_ahead, c.axle_side_m(m), goal=True)
        if m.status != RUNNING and m.status != EXPLORED:
            return STOP
        if self.choice == STRAIGHT:  # on along the line past the zone (a segment opened)
            m.follower.reset()
            m.ignore_until = s + m.p.after_turn_ignore_m
            m.go("follow")
            return m.following.step(m, t, s, mask, offset)
        return None

    def step(self, m: "Mission", t: float, s: float, mask: int, offset: float | None) -> tuple:
        if self.probing:
            cmd = self.probe(m, t, s, mask, offset)
            if cmd is not None:
                return cmd
        if s - self.start_s < m.p.end_zone_drive_m:
            return m.hold_axis()
        if abs(m.speed.mps) > m.p.stopped_mps:
            return STOP
        if self.choice == BACK:
            m.reversing.to_s = self.edge_s + m.g.sensor_offset_m
            m.go("reverse")
            return STOP
        m.status = EXPLORED if m.stage == EXPLORE else FINISHED
        m.go("done")
        return STOP


class ReversePhase(Phase):
    name = "reverse"

    def __init__(self) -> None:
        self.to_s = 0.0  # back the axle up to here (encoder distance)

    def step(self, m: "Mission", t: float, s: float, mask: int, offset: float | None) -> tuple:
        if s > self.to_s:
            forward = m.hold_axis()
            return (-forward[1], -forward[0])
        if abs(m.speed.mps) > m.p.stopped_mps:
            return STOP
        m.turning.blind = True
        m.begin_turn(BACK)
        return STOP
