"""The follow mode's stop box, told apart from a crossing of the line.

A bar of tape across the line (the whole array dark for no longer than ``edge_max_m``)
is either the stop box's entry edge or another stretch of the line crossing it (a course
that loops over itself): the array cannot tell them apart while it crosses. They differ
after it. Within the rules' box length (``box_length_m``) past a stop box's entry, the
line ends or the box's far edge crosses it; past a crossing, the line goes on. So, with
``check_far_side``, the robot follows on past the bar: the far edge, or the line gone for
longer than a gap (``gap_m``), within ``box_length_m`` + :data:`FAR_MARGIN_M` make it the
stop box, and the robot backs (by its encoders, on the heading it held) to the box's
centre; the line still followed beyond that makes it a crossing, and the robot goes on.
"""

FAR_MARGIN_M = 0.08  # past the box's length: the far edge's tape and the array's lead
BACK_DUTY = 0.25  # backing to the centre: slow, straight (the heading held)
STOPPING_M = 0.02  # how far the robot runs on once it is told to stop (at the duties here)


class StopBoxCheck:
    """State of a bar that may be the stop box's entry (distances m of travel)."""

    def __init__(self) -> None:
        self.entry_s: float | None = None  # where the candidate bar was first seen
        self.centre_s = 0.0  # the axle at the box's centre, were it the stop box
        self.backing = False  # past the centre when the box was found: backing to it
        self.moving_back = False  # ... and stopped once, now reversing
        self.crossings = 0  # bars that turned out to be the line crossing itself
        self.gap_m = 0.0  # the longest gap past the bar: the course's once it goes on

    def begin(self, entry_s: float, centre_s: float) -> None:
        """A bar met where the stop box may be: look for its far side."""
        self.entry_s = entry_s
        self.centre_s = centre_s
        self.gap_m = 0.0

    def waiting(self) -> bool:
        """A bar has been met and its far side is not yet known."""
        return self.entry_s is not None

    def far_edge(self, s: float, box_length_m: float) -> bool:
        """Another bar at ``s``: the box's far edge when it is half a box or more on."""
        return self.entry_s is not None and s - self.entry_s > 0.5 * box_length_m

    def line_goes_on(self, s: float, box_length_m: float) -> bool:
        """The line followed at ``s``, past where a stop box's far side would be: a
        crossing (the bar no longer counts)."""
        if self.entry_s is None or s - self.entry_s <= box_length_m + FAR_MARGIN_M:
            return False
        self.entry_s = None
        self.crossings += 1
        return True

    def found(self, s: float) -> float:
        """The stop box it was: where to stop (m of travel); backing when past it."""
        self.entry_s = None
        self.backing = s > self.centre_s - STOPPING_M
        return self.centre_s + (STOPPING_M if self.backing else -STOPPING_M)
