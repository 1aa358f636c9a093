"""Phases ``end_zone`` and ``reverse``: drive into the end zone, stop, or back out of it.

The end zone is seen as dark under the whole array for longer than a tape width. The robot
drives its axle ``end_zone_drive_m`` into it and stops: the stage is over. While mapping
the robot goes on past the goal: inside the zone the array sees black all round and cannot
find a line to turn onto, so it backs its axle out to the zone's edge and turns round
there by its encoders (``reverse``), and the array is then over the goal's own line.
(Backing the array itself out would put the axle almost on the junction before the goal
on a short goal edge.)
"""

from linefollow_sim.controller.contract import STOP, Command
from linefollow_sim.controller.mission.phase import Phase
from linefollow_sim.controller.vocab import BACK, EXPLORE, EXPLORED, FINISHED


class EndZonePhase(Phase):
    name = "end_zone"

    def __init__(self) -> None:
        self.start_s = 0.0  # where the end zone was recognised
        self.edge_s = 0.0  # where the array reached the zone's edge
        self.choice = ""  # the navigator's answer at the goal

    def begin(self, s: float, edge_s: float, choice: str) -> None:
        self.start_s = s
        self.edge_s = edge_s
        self.choice = choice

    def step(self, m, t: float, s: float, mask: int, offset: float | None) -> Command:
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

    def step(self, m, t: float, s: float, mask: int, offset: float | None) -> Command:
        if s > self.to_s:
            forward = m.hold_axis()
            return Command(-forward[1], -forward[0])
        if abs(m.speed.mps) > m.p.stopped_mps:
            return STOP
        m.turning.blind = True
        m.begin_turn(BACK)
        return STOP
