"""The wall follower (Pololu's 3pi maze solver), its loop guard, and the one-line
navigator for calibration runs: navigators of their own algorithms, loaded only for them
(a mapping run leaves their bytecode off the robot's heap). The contract is
:mod:`linefollow_sim.controller.navigation`'s.
"""

from linefollow_sim.controller.directions import NORTH, UNIT, absolute
from linefollow_sim.controller.navigation import Arrival, Navigator
from linefollow_sim.controller.vocab import (
    BACK,
    GOAL_NOT_FOUND,
    LEFT,
    LOST,
    OUTSIDE_CLASS,
    RIGHT,
    STOP_HERE,
    STRAIGHT,
)


def single_way(ways: frozenset) -> str:
    """The one way of a corner."""
    for w in ways:
        return w
    raise ValueError("no way out")


class LoopGuard:
    """Notices when exploration can never end: the same point reached in the same heading.

    In a maze without loops every branch of a junction is returned from once, so a
    (point, arrival heading) pair never repeats; in a loop the preference and hand rules
    may circle for ever. Points are told apart within ``tolerance_m``, by the paper's own
    bookkeeping (Section III): each segment's length along the absolute direction, which
    the turns taken update. The encoders' heading, which drifts with every turn on a robot
    whose wheel base is not exactly the nominal one, never enters.

    Call :meth:`arrive` at every point, :meth:`repeated` at junctions and :meth:`turned`
    with every way taken.
    """

    def __init__(self, tolerance_m: float = 0.08) -> None:
        self.tolerance_m = tolerance_m
        self.direction: float = NORTH  # the robot starts heading north
        self.x_m = 0.0
        self.y_m = 0.0
        self._seen: list = []

    def arrive(self, at: Arrival) -> None:
        ux, uy = UNIT[self.direction]
        self.x_m += at.segment_m * ux
        self.y_m += at.segment_m * uy

    def turned(self, way: str) -> None:
        self.direction = absolute(self.direction, way)

    def at_start(self) -> bool:
        """Back where the robot started (the start point, by the same bookkeeping)."""
        return self.x_m**2 + self.y_m**2 < self.tolerance_m**2

    def repeated(self) -> bool:
        """This point was reached before, in this heading (and remember it)."""
        x0, y0, d0 = self.x_m, self.y_m, self.direction
        tol2 = self.tolerance_m**2
        for x, y, d in self._seen:
            if d == d0 and (x - x0) ** 2 + (y - y0) ** 2 < tol2:
                return True
        self._seen.append((x0, y0, d0))
        return False


class HandRuleNavigator(Navigator):
    """Wall follower with Pololu's path reduction (the 3pi maze solver), as a baseline.

    Exploring: at every junction the first open way in a fixed order (left hand: left,
    straight, right; back at a dead end); corners are simply followed. The turns at
    junctions and dead ends are recorded (L, S, R, B) and reduced as they come: every
    ``xBy`` becomes the single turn with the same total angle (``LBR`` -> ``B``, ``LBL`` ->
    ``S``, ``SBL`` -> ``R``, ...). The fast run replays the reduced string. Solves mazes
    without loops.
    """

    _ANGLE = {STRAIGHT: 0, RIGHT: 90, BACK: 180, LEFT: 270}
    _TURN = {0: STRAIGHT, 90: RIGHT, 180: BACK, 270: LEFT}
    _LETTER = {LEFT: "L", STRAIGHT: "S", RIGHT: "R", BACK: "B"}

    def __init__(self, hand: str = LEFT, guard: LoopGuard | None = None) -> None:
        if hand not in (LEFT, RIGHT):
            raise ValueError(f"hand must be left or right, got {hand!r}")
        self.name = f"{hand}-hand"
        self._order = (LEFT, STRAIGHT, RIGHT) if hand == LEFT else (RIGHT, STRAIGHT, LEFT)
        self.explored: list = []  # every recorded turn, unreduced
        self.path: list = []  # reduced as it grows
        self._guard = guard or LoopGuard()
        self._replay: list | None = None
        self.failure = ""
        self.failure_reason = ""

    def _push(self, turn: str) -> None:
        self.explored.append(turn)
        self.path.append(turn)
        while len(self.path) >= 3 and self.path[-2] == BACK:
            total = sum(self._ANGLE[t] for t in self.path[-3:]) % 360
            self.path[-3:] = [self._TURN[total]]

    def choose(self, ways: frozenset, at: Arrival) -> str:
        if at.goal:
            return STOP_HERE
        if self._replay is not None:
            return self._replay_choice(ways)
        guard = self._guard
        guard.arrive(at)
        if len(ways) == 1:  # a corner: no choice, nothing to remember
            way = single_way(ways)
            guard.turned(way)
            return way
        if not ways and guard.at_start():
            # The start is a dead end: the hand has been all round what it can reach.
            self.failure = GOAL_NOT_FOUND
            self.failure_reason = "back at the start: the hand explored all it reaches, no end zone"
        elif guard.repeated():
            self.failure = OUTSIDE_CLASS
            self.failure_reason = "the same point was reached again in the same heading (a loop)"
        choice = BACK
        for w in self._order:
            if w in ways:
                choice = w
                break
        guard.turned(choice)
        self._push(choice)
        return choice

    def _replay_choice(self, ways: frozenset) -> str:
        if len(ways) == 1:
            return single_way(ways)
        replay = self._replay or []
        if not replay or replay[0] not in ways:
            want = replay[0] if replay else "nothing"
            self.failure = LOST
            self.failure_reason = f"fast run: planned {want} but the junction offers {sorted(ways)}"
            return BACK
        return replay.pop(0)

    def start_fast_run(self) -> None:
        self._replay = list(self.path)

    def report(self) -> dict:
        return {
            "explored": "".join(self._LETTER[t] for t in self.explored),
            "path": "".join(self._LETTER[t] for t in self.path),
        }


class StopAtFirstDeadEnd(Navigator):
    """For measuring one line: follow it (and its corners) and stop where it ends, or at
    the ``stop_at_point``-th point (a closed course, such as UMBmark's square, has no end)."""

    name = "measure-line"

    def __init__(self, stop_at_point: int = 0) -> None:
        self.failure = ""
        self.failure_reason = ""
        self.stop_at_point = stop_at_point
        self.points = 0

    def choose(self, ways: frozenset, at: Arrival) -> str:
        self.points += 1
        if not ways or at.goal or self.points == self.stop_at_point:
            return STOP_HERE
        if len(ways) == 1:
            return single_way(ways)
        self.failure = LOST
        self.failure_reason = f"a calibration line has no junctions, saw {sorted(ways)}"
        return BACK
