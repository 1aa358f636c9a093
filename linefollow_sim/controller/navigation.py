"""Deciding which way to go at a point: the strategy the mission asks at every point.

Ways are relative to the robot's heading on arrival: "left", "straight", "right", and
"back" (turn round). A navigator sees only what the robot saw (the ways out), where its own
dead reckoning puts the point, and its own memory. After the exploration reaches the end
zone, ``start_fast_run`` switches it to replaying what it learnt.

The navigator contract (:class:`Navigator`, written out; no base class needed):

- ``name``: what the report files its record under;
- ``choose(ways, at) -> str``: one of ``ways`` (a frozenset of LEFT / STRAIGHT / RIGHT;
  empty at a dead end), BACK, or STOP_HERE to end the stage here;
- ``start_fast_run()``: the robot was put back on the start: replay the solved path;
- ``report() -> dict``: what the strategy wants recorded;
- ``failure`` / ``failure_reason``: "" while all is well; a status (e.g. OUTSIDE_CLASS)
  and why, to stop the run;
- optional: ``handles_loops`` (True: no exploration budget, its exploration ends by
  itself), ``returning`` (True once it drives back to the start by itself after
  exploring), ``ready_for_fast_run`` (True when, back on the start, the mission should
  turn round and start the fast run itself).
"""

from collections import namedtuple

# Where the robot believes it is at a point (its odometry frame: start (0, 0), north):
#   x_m, y_m, heading_rad  its dead-reckoned pose; travelled_m  distance since the start
#   segment_m  length of the segment that ends here, by the mission's estimator
#   goal  this point is the end zone;  time_model  the mission's TimeModel
#   seg_dx_m, seg_dy_m  the segment's displacement, point to point (odometry frame)
#   seg_start_heading_rad, seg_end_heading_rad  the heading where it began and ended: a
#       segment that turned by a quarter turn or more was a curve
Arrival = namedtuple(
    "Arrival",
    (
        "x_m",
        "y_m",
        "heading_rad",
        "travelled_m",
        "segment_m",
        "goal",
        "time_model",
        "seg_dx_m",
        "seg_dy_m",
        "seg_start_heading_rad",
        "seg_end_heading_rad",
    ),
)


def arrival(
    x_m: float,
    y_m: float,
    heading_rad: float,
    travelled_m: float,
    segment_m: float = 0.0,
    goal: bool = False,
    time_model: object = None,
    seg_dx_m: float = 0.0,
    seg_dy_m: float = 0.0,
    seg_start_heading_rad: float = 0.0,
    seg_end_heading_rad: float = 0.0,
) -> Arrival:
    """An :data:`Arrival` with defaults (MicroPython's namedtuple has none)."""
    return Arrival(
        x_m,
        y_m,
        heading_rad,
        travelled_m,
        segment_m,
        goal,
        time_model,
        seg_dx_m,
        seg_dy_m,
        seg_start_heading_rad,
        seg_end_heading_rad,
    )


class Navigator:
    """The navigator contract, written out (see the module docs)."""

    name = "navigator"
    failure = ""
    failure_reason = ""
    handles_loops = False
    returning = False
    ready_for_fast_run = False

    def choose(self, ways: frozenset, at: Arrival) -> str:
        raise NotImplementedError

    def start_fast_run(self) -> None:
        pass

    def report(self) -> dict:
        return {}
