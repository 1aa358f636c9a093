"""A fixed-size window over the most recent values (MicroPython's deque has no clear()
or maxlen keyword, so the firmware keeps its own)."""

import sys
from array import array

# Where RecentRows keeps its values: MicroPython in an array of doubles (8 bytes a value,
# where a list holds a heap block per float), CPython in a list of the appended floats
# themselves, written without converting anything (an array's or a memoryview's item
# assignment boxes its index and converts its float: the compiled build's largest cost a
# tick, docs/performance.md). The values read back are the same floats either way.
_PACKED = sys.implementation.name == "micropython"


class RecentWindow:
    """The last ``size`` appended values, oldest first."""

    __slots__ = ("_items", "_size", "_start")

    def __init__(self, size: int) -> None:
        if size < 1:
            raise ValueError("a window holds at least one value")
        self._size = size
        self._items: list = []
        self._start = 0  # index of the oldest value once the window is full

    def append(self, value: object) -> None:
        items = self._items
        if len(items) < self._size:
            items.append(value)
        else:
            items[self._start] = value
            self._start = (self._start + 1) % self._size

    def clear(self) -> None:
        self._items = []
        self._start = 0

    def __len__(self) -> int:
        return len(self._items)

    def oldest(self):
        return self._items[self._start]

    def newest(self):
        return self._items[self._start - 1]

    def __iter__(self):
        items, start = self._items, self._start
        for i in range(len(items)):
            yield items[(start + i) % len(items)]


class RecentRows:
    """The last ``size`` rows of ``width`` floats, oldest first, kept in one flat sequence:
    on MicroPython an array of doubles (a tuple of boxed floats costs about 100 bytes a
    row, the array 8 bytes a value: the firmware's largest fixed cost on a 190 kB heap),
    on CPython a list (see ``_PACKED``). Rows come back as tuples of the same floats.

    The hot paths read values in place, without a tuple or a list per row: the ``i``-th
    oldest row's value ``k`` is ``rows.values[rows.offset(i) + k]``. A list of the rows made
    at each junction (400 rows: a 2 kB block and 400 tuples) is what fragmented the
    robot's heap until no 2 kB block was left.
    """

    __slots__ = ("_data", "_size", "_width", "_count", "_next")

    def __init__(self, size: int, width: int) -> None:
        if size < 1 or width < 1:
            raise ValueError("a window holds at least one row of one value")
        self._size = size
        self._width = width
        self._data: list = [0.0] * (size * width)
        if _PACKED:
            self._data = array("d", self._data)  # type: ignore[assignment]
        self._count = 0
        self._next = 0  # the row the next append writes

    def append(self, row: tuple) -> None:
        w = self._width
        base = self._next * w
        data = self._data
        for k in range(w):
            data[base + k] = row[k]
        self._next = (self._next + 1) % self._size
        if self._count < self._size:
            self._count += 1

    def clear(self) -> None:
        self._count = 0
        self._next = 0

    def __len__(self) -> int:
        return self._count

    @property
    def values(self) -> list:
        """The flat list (on MicroPython: array) the rows live in (read it at
        :meth:`offset`; do not resize)."""
        return self._data

    def offset(self, i: int) -> int:
        """Where the ``i``-th row (0 the oldest, ``len - 1`` the newest) starts in
        :attr:`values`."""
        return (self._next - self._count + i) % self._size * self._width

    def __iter__(self):
        """The rows as tuples, oldest first (the hot paths read :attr:`values` in place)."""
        w = self._width
        for i in range(self._count):
            j = self.offset(i)
            yield tuple(self._data[j : j + w])
