"""The points the robot recognised, and the decision taken at each one.

At every point (junction, corner, dead end, end zone) the mission closes the segment that
ends there, asks the navigator which way, records a :class:`JunctionEvent` and opens the
next segment (or notes where it will start, after a turn). The navigator's answer may end
the stage or the run.
"""

from linefollow_sim.controller.distance import estimate_m
from linefollow_sim.controller.navigation import Arrival
from linefollow_sim.controller.vocab import (
    BACK,
    EXPLORE,
    EXPLORED,
    FINISHED,
    OUTSIDE_CLASS,
    RETURN,
    STOP_HERE,
    STRAIGHT,
    WAYS,
)

KINDS = ("dead_end", "corner", "t", "cross")  # by the number of ways out besides the way in


class JunctionEvent:
    """A point the robot recognised, in its own odometry frame (start (0, 0), north up)."""

    __slots__ = ("t_s", "x_m", "y_m", "heading_rad", "ways", "choice", "stage", "ahead_m", "goal")

    def __init__(
        self,
        t_s: float,
        x_m: float,
        y_m: float,
        heading_rad: float,
        ways: tuple,
        choice: str,
        stage: str,
        ahead_m: float,
        goal: bool = False,
    ) -> None:
        self.t_s = t_s
        self.x_m = x_m
        self.y_m = y_m
        self.heading_rad = heading_rad
        self.ways = ways  # relative ways out seen on arrival (no "back")
        self.choice = choice
        self.stage = stage  # explore | return | fast
        self.ahead_m = ahead_m  # how far ahead of the axle the point was believed to be
        self.goal = goal  # the end zone

    @property
    def kind(self) -> str:
        """goal, or dead_end, corner, t, cross from the number of ways out."""
        if self.goal:
            return "goal"
        return KINDS[min(len(self.ways), len(KINDS) - 1)]

    def as_dict(self) -> dict:
        return {
            "t_s": round(self.t_s, 4),
            "x_m": self.x_m,
            "y_m": self.y_m,
            "kind": self.kind,
            "ways": list(self.ways),
            "choice": self.choice,
            "stage": self.stage,
            "ahead_m": self.ahead_m,
            "goal": self.goal,
        }


def decide(
    m,
    t: float,
    ways: frozenset,
    ahead_m: float,
    axle_side_m: float = 0.0,
    goal: bool = False,
) -> str:
    """Ask the navigator at a point ``ahead_m`` ahead of the axle and record the event.

    ``m`` is the :class:`Mission`; ``axle_side_m`` the axle's offset from the line (left
    positive): the point, on the line, lies that far to the other side. Closes the
    segment that ends at this point and says where the next one starts; may end the stage
    or the run.
    """
    side = -axle_side_m
    x, y = m.axle_ahead(ahead_m, side)
    odo = m.odo
    index = m.junction_count
    m.junction_count += 1
    seg = m.close_segment(index, ahead_m, side)
    seg_m = estimate_m(seg, m.p.distance_estimator, m.p.distance) if seg else 0.0
    if seg is not None and m.stage == EXPLORE and seg_m > 0.05:
        m.time_model.add_cruise(seg_m, t - m.seg_t0)
    if seg is not None:
        geo = (seg.dx_m, seg.dy_m, seg.start_heading_rad, seg.end_heading_rad)
    else:
        geo = (0.0, 0.0, odo.heading_rad, odo.heading_rad)
    arrival = Arrival(x, y, odo.heading_rad, odo.distance_m, seg_m, goal, m.time_model, *geo)
    nav = m.navigator
    choice = nav.choose(ways, arrival)
    # A way at an angle the robot read differently now (a degree or two off, or as a
    # right angle): the turn to that angle looks for the line within its tolerance.
    impossible = (
        choice not in (BACK, STOP_HERE) and choice not in ways and not (choice[:1] in "+-" and ways)
    )
    if choice == STRAIGHT and not impossible:
        m.open_segment(index, ahead_m, side)  # the point is still ahead of the axle
    else:
        m.reopen = (index, odo.distance_m + ahead_m, choice == BACK)
        m.point_side_m = axle_side_m
    if m.p.records:
        m.junctions.append(
            JunctionEvent(
                t,
                x,
                y,
                odo.heading_rad,
                # the right-angle ways in order, then any angle tokens, left to right
                tuple(w for w in WAYS if w in ways)
                + tuple(sorted((w for w in ways if w not in WAYS), key=int, reverse=True)),
                choice,
                m.stage,
                ahead_m,
                goal,
            )
        )
    if m.stage == EXPLORE and getattr(nav, "returning", False):
        m.stage = RETURN  # mapping done: the robot drives itself back to the start
    if impossible:
        # The navigator's plan disagrees with what the robot sees (a misread junction, or
        # a wrong map): the robot cannot go on honestly.
        m.fail(f"the navigator chose {choice}, but the robot sees {sorted(ways)}")
    elif nav.failure:
        m.fail(nav.failure_reason, nav.failure)
    elif choice == STOP_HERE and not goal:
        m.status = EXPLORED if m.stage == EXPLORE else FINISHED
        m.go("done")
    elif (
        m.stage == EXPLORE
        and not getattr(nav, "handles_loops", False)
        and odo.distance_m > m.p.max_explore_m
    ):
        m.fail(f"exploration budget of {m.p.max_explore_m:g} m exceeded", OUTSIDE_CLASS)
    return choice
