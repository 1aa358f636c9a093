"""The follow mode's way out of a fork stub it has taken (see :mod:`.contest`).

When the tape ends soon after a fork, the robot backs out to the line 3 cm before the
fork (the contest phase's ``fork_pose``, by the odometry), in stages: AIM (turn in place,
the tail towards that point), BACK (reverse to it, steering the tail at it), ALIGN (turn
in place to the line's heading there), SEARCH (turn towards the other tape until the
array sees tape). Backing straight along the stub would take the robot past the fork to
the line's side.
"""

import math

from linefollow_sim.controller.contract import STOP, Command

AIM, BACK, ALIGN, SEARCH = "aim", "back", "align", "search"
MAX_BACK_OUTS = 10  # stubs backed out of in one run, at most


def _wrap(angle_rad: float) -> float:
    """The angle within +-pi."""
    return math.atan2(math.sin(angle_rad), math.cos(angle_rad))


class StubBackOut:
    """The back-out's stage and what it keeps between ticks (m, rad)."""

    def __init__(self) -> None:
        self.stage: str | None = None  # None, or AIM, BACK, ALIGN, SEARCH
        self.back_dir = (0.0, 0.0)  # BACK: the way from the goal to the robot when it began
        self.settle = False  # between the stages: wait for the wheels to stop
        self.backs = 0  # stubs backed out of
        self.search_rad = 0.0  # rotation where the back-out began

    def can_begin(self) -> bool:
        """Another back-out is allowed (bounded: a floor of stubs cannot loop for ever)."""
        return self.backs < MAX_BACK_OUTS

    def begin(self, rotation_rad: float) -> None:
        """The tape ended soon after a fork: back out, starting from this rotation."""
        self.stage = AIM
        self.settle = True
        self.search_rad = rotation_rad
        self.backs += 1

    def step(self, m, fork_pose: tuple, prefer: int, mid: float | None) -> Command | None:  # noqa: ANN001
        """One tick of the back-out towards ``fork_pose`` (x m, y m, line heading rad),
        turning to the ``prefer`` side (+1 left) in SEARCH, where ``mid`` is the middle of
        the dark run the array sees (None: none). None once the line is found."""
        odo = m.odo
        rot = odo.rotation_rad
        if self.settle:
            if abs(m.speed.mps) > m.p.stopped_mps:
                return STOP
            self.settle = False
        x, y, line = fork_pose
        vx, vy = odo.x_m - x, odo.y_m - y  # from the goal to the axle
        dist = math.sqrt(vx * vx + vy * vy)
        # The heading that puts the tail towards the goal (0 when on it).
        aim = _wrap(math.atan2(vy, vx) - math.pi / 2 - rot) if dist > 0.02 else 0.0
        stage = self.stage
        if abs(rot - self.search_rad) > 2 * m.p.max_search_rad:
            return m.fail("backed out of a fork stub and found no line beside it")
        turn = m.p.turn_slow_duty
        if stage == AIM:
            if abs(aim) > 0.05:
                d = turn if aim > 0 else -turn
                return Command(-d, d)
            self.stage = BACK
            self.back_dir = (vx / dist, vy / dist) if dist > 0.02 else (0.0, 0.0)
            self.settle = True
            return STOP
        if stage == BACK:
            if vx * self.back_dir[0] + vy * self.back_dir[1] > 0 and dist < 1.0:
                u = max(-0.15, min(0.15, m.p.heading_gain_per_rad * aim))
                return Command(-0.25 - u, -0.25 + u)
            self.stage = ALIGN
            self.settle = True
            return STOP
        if stage == ALIGN:
            err = _wrap(line - rot)
            if abs(err) > 0.03:
                d = turn if err > 0 else -turn
                return Command(-d, d)
            self.stage = SEARCH
            self.settle = True
            return STOP
        if mid is None:
            d = turn * prefer
            return Command(-d, d)
        self.stage = None
        return None
