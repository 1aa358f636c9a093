"""A fixed-size window over the most recent values (MicroPython's deque has no clear()
or maxlen keyword, so the firmware keeps its own)."""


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
