"""The run log: what happened, decimated, for the report and the renderers.

Truth (true pose) and what the robot saw and did (IR counts, encoder counts, duties, its
stage and phase, its own pose estimate) side by side, one row every ``log_period_s``.
Renders and reports read only this. Stage and phase names are whatever the firmware
calls them, stored once in ``stages`` / ``phases`` and indexed per row.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import chain

import numpy as np


class RunLog:
    """Rows are appended during the run (typed arrays) and frozen into numpy by :meth:`finish`."""

    def __init__(self, sensor_count: int) -> None:
        self.sensor_count = sensor_count
        self.phases: list[str] = []
        self.stages: list[str] = []
        self._phase_ids: dict[str, int] = {}
        self._stage_ids: dict[str, int] = {}
        self.marks: list[tuple[float, str]] = []  # (t_s, what happened)
        # A row is three tuples appended (a list's append is cheap; 15 typed-array appends
        # a row were not, nor an int16 array's extend by the IR counts), turned into numpy
        # every CHUNK_ROWS rows (np.fromiter over the values: np.array over a list of
        # tuples costs several times more): memory stays the arrays'.
        self._float_rows: list[tuple[float, ...]] = []
        self._int_rows: list[tuple[int, int, int, int]] = []
        self._ir_rows: list[tuple[int, ...]] = []
        self._chunks: list[tuple[np.ndarray, np.ndarray]] = []
        self._ir_chunks: list[np.ndarray] = []
        self._n = 0
        self.finished = False
        # The columns as numpy arrays, filled by finish().
        self.t_s = self.x_m = self.y_m = self.heading_rad = np.zeros(0)
        self.left_duty = self.right_duty = np.zeros(0)
        self.left_current_a = self.right_current_a = np.zeros(0)
        self.est_x_m = self.est_y_m = self.est_heading_rad = np.zeros(0)
        self.phase = self.stage = self.left_counts = self.right_counts = np.zeros(0, np.int64)
        self.ir_raw = np.zeros((0, sensor_count), np.int16)

    def phase_id(self, name: str) -> int:
        i = self._phase_ids.get(name)
        if i is None:
            i = self._phase_ids[name] = len(self.phases)
            self.phases.append(name)
        return i

    def stage_id(self, name: str) -> int:
        i = self._stage_ids.get(name)
        if i is None:
            i = self._stage_ids[name] = len(self.stages)
            self.stages.append(name)
        return i

    def record(
        self,
        t_s: float,
        pose: tuple[float, float, float],
        phase: str,
        duties: tuple[float, float],
        counts: tuple[int, int],
        ir_raw: tuple[int, ...],
        stage: str,
        estimate: tuple[float, float, float],
        currents_a: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        """One row. ``currents_a``: the (left, right) motor currents as the row's duties
        take effect (A; the world's ``motor_currents_a``)."""
        p = self._phase_ids.get(phase)
        if p is None:
            p = self.phase_id(phase)
        st = self._stage_ids.get(stage)
        if st is None:
            st = self.stage_id(stage)
        rows = self._float_rows
        rows.append(
            (
                t_s,
                pose[0],
                pose[1],
                pose[2],
                duties[0],
                duties[1],
                currents_a[0],
                currents_a[1],
                estimate[0],
                estimate[1],
                estimate[2],
            )
        )
        self._int_rows.append((p, st, counts[0], counts[1]))
        self._ir_rows.append(ir_raw)
        self._n += 1
        if len(rows) >= CHUNK_ROWS:
            self._flush()

    def _flush(self) -> None:
        """The rows kept as tuples so far, as one chunk: a (columns, rows) array each of
        the floats and the integers."""
        n = len(self._float_rows)
        if n:
            floats = _values(self._float_rows, np.float64, n * len(_FLOATS))
            ints = _values(self._int_rows, np.int64, n * len(_INTS))
            ir = _values(self._ir_rows, np.int16, n * self.sensor_count)
            floats, ints = floats.reshape(-1, len(_FLOATS)), ints.reshape(-1, len(_INTS))
            self._chunks.append((floats.T.copy(), ints.T.copy()))
            self._ir_chunks.append(ir)
            self._float_rows, self._int_rows, self._ir_rows = [], [], []

    def mark(self, t_s: float, label: str) -> None:
        """Note an event of the run (e.g. the robot put back on the start)."""
        self.marks.append((t_s, label))

    def finish(self) -> None:
        """Expose the columns as numpy arrays (float64; ids and counts int64; ir_raw int16)."""
        self._flush()
        if self._chunks:
            floats = np.concatenate([f for f, _ in self._chunks], axis=1)
            ints = np.concatenate([i for _, i in self._chunks], axis=1)
        else:
            floats, ints = np.zeros((len(_FLOATS), 0)), np.zeros((len(_INTS), 0), np.int64)
        self._chunks = [(floats, ints)]  # one chunk: finish() again gives the same
        for k, name in enumerate(_FLOATS):
            setattr(self, name, floats[k])
        for k, name in enumerate(_INTS):
            setattr(self, name, ints[k])
        ir = np.concatenate(self._ir_chunks) if self._ir_chunks else np.zeros(0, np.int16)
        self._ir_chunks = [ir]  # one chunk: finish() again gives the same
        self.ir_raw = ir.reshape(-1, self.sensor_count)
        self.finished = True

    def stage_name(self, row: int) -> str:
        return self.stages[int(self.stage[row])]

    def phase_name(self, row: int) -> str:
        return self.phases[int(self.phase[row])]

    def __len__(self) -> int:
        return self._n


def _values(rows: Sequence[tuple[float, ...]], dtype: type, n: int) -> np.ndarray:
    """The rows' values in order, as one flat array of ``dtype`` (``n`` of them)."""
    return np.fromiter(chain.from_iterable(rows), dtype=dtype, count=n)


_FLOATS = (
    "t_s",
    "x_m",
    "y_m",
    "heading_rad",
    "left_duty",
    "right_duty",
    "left_current_a",
    "right_current_a",
    "est_x_m",
    "est_y_m",
    "est_heading_rad",
)
_INTS = ("phase", "stage", "left_counts", "right_counts")
CHUNK_ROWS = 4096  # rows kept as tuples before they are turned into numpy
