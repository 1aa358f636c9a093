"""The paper's Section II solver for mazes without loops or with "small loops".

Relative direction numbers (Section II): right = 1, front = 2, left = 3, back ("down") = 4.
Two preference sequences: Left-Front-Right-Down and Right-Front-Left-Down.

State: a junction counter and an array of one integer per junction depth. Arriving at a
junction: ``counter += 1``; the chosen way's number is *added* to ``array[counter]``.
Turning round at a dead end: ``counter -= 1``. Why the sum works (docs/paper.md, "The paper,
and how we read it"):
direction k is a rotation of (k - 2) quarter turns, so leaving by a, turning round and
leaving by b is direction a + b; the stored sum reduced to 1..4 (``(v - 1) % 4 + 1``) is the
net direction from the first arrival heading. A reduced 4 means the junction leads nowhere:
the robot goes back through it, which pops that level (``counter -= 1`` again, as for a dead
end) and clears it for the next junction at that depth. When the end zone is reached, the
reduced array from level 1 to the counter is the path: at the k-th junction of the fast run,
take ``array[k]``.

Corners (a single way out) are not junctions: they are followed and not counted.
"""

from linefollow_sim.controller.hand_rule import LoopGuard, single_way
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

NUMBER = {RIGHT: 1, STRAIGHT: 2, LEFT: 3, BACK: 4}
WAY = {1: RIGHT, 2: STRAIGHT, 3: LEFT, 4: BACK}
SEQUENCES = {
    "left": (LEFT, STRAIGHT, RIGHT),  # Left-Front-Right-Down
    "right": (RIGHT, STRAIGHT, LEFT),  # Right-Front-Left-Down
}
SEQUENCE_NAMES = {"left": "Left-Front-Right-Down", "right": "Right-Front-Left-Down"}


def reduce_direction(value: int) -> int:
    """A stored sum reduced to a direction number 1..4."""
    return (value - 1) % 4 + 1


class PreferenceNavigator(Navigator):
    """Section II: junction counter, direction array, preference sequence."""

    def __init__(self, preference: str = "left", guard: LoopGuard | None = None) -> None:
        if preference not in SEQUENCES:
            raise ValueError(f"preference must be left or right, got {preference!r}")
        self.name = "preference"
        self.preference = preference
        self._order = SEQUENCES[preference]
        self.counter = 0
        self.array: list = []  # array[k - 1] is the paper's array[k] (raw sums)
        self._guard = guard or LoopGuard()
        self._fast_counter: int | None = None
        self.failure = ""
        self.failure_reason = ""
        self.log: list = []  # (counter after the event, choice)

    @property
    def sequence_name(self) -> str:
        return SEQUENCE_NAMES[self.preference]

    def solved(self) -> list:
        """The reduced array up to the current counter: the path, 1-based values."""
        return [reduce_direction(v) for v in self.array[: self.counter]]

    def _fail(self, reason: str, status: str = OUTSIDE_CLASS) -> str:
        self.failure = status
        self.failure_reason = reason
        return BACK

    def choose(self, ways: frozenset, at: Arrival) -> str:
        if at.goal:
            return STOP_HERE
        if self._fast_counter is not None:
            return self._fast_choice(ways)
        guard = self._guard
        guard.arrive(at)
        if not ways:  # dead end: turn round, back down one level
            guard.turned(BACK)
            self.counter -= 1
            self.log.append((self.counter, BACK))
            if self.counter < 0:
                return self._fail(
                    "explored every branch back to the start and found no end zone",
                    GOAL_NOT_FOUND,
                )
            return BACK
        if len(ways) == 1:  # a corner
            way = single_way(ways)
            guard.turned(way)
            return way
        if guard.repeated():
            return self._fail("the same point was reached again in the same heading (a loop)")
        self.counter += 1
        while len(self.array) < self.counter:
            self.array.append(0)
        choice = BACK
        for w in self._order:
            if w in ways:
                choice = w
                break
        guard.turned(choice)
        level = self.counter - 1
        self.array[level] += NUMBER[choice]
        if reduce_direction(self.array[level]) == 4:
            # Every way of this junction is done: the robot leaves by the way it first came.
            self.array[level] = 0
            self.counter -= 2
            if self.counter < 0:
                return self._fail(
                    "every way of the first junction leads nowhere: no end zone found",
                    GOAL_NOT_FOUND,
                )
        self.log.append((self.counter, choice))
        return choice

    def _fast_choice(self, ways: frozenset) -> str:
        if len(ways) == 1:
            return single_way(ways)
        plan = self.solved()
        k = self._fast_counter or 0
        if k >= len(plan) or WAY[plan[k]] not in ways:
            want = WAY[plan[k]] if k < len(plan) else "nothing"
            self.failure = LOST
            self.failure_reason = (
                f"fast run: planned {want} at junction {k + 1}, ways {sorted(ways)}"
            )
            return BACK
        self._fast_counter = k + 1
        return WAY[plan[k]]

    def start_fast_run(self) -> None:
        self._fast_counter = 0

    def report(self) -> dict:
        return {
            "sequence": self.sequence_name,
            "array": self.solved(),
            "sums": self.array[: self.counter],
            "junctions_on_path": self.counter,
        }
