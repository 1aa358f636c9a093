"""The run log: what happened, decimated, for the report and the renderers.

Truth (true pose) and what the robot saw and did (IR counts, encoder counts, duties, its
stage and phase, its own pose estimate) side by side, one row every ``log_period_s``.
Renders and reports read only this. Stage and phase names are whatever the firmware
calls them, stored once in ``stages`` / ``phases`` and indexed per row.
"""

from __future__ import annotations

from array import array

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
        self._cols: dict[str, array[float]] = {name: array("d") for name in _FLOATS}
        self._ints: dict[str, array[int]] = {name: array("q") for name in _INTS}
        self._ir = array("h")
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
        c, n = self._cols, self._ints
        c["t_s"].append(t_s)
        c["x_m"].append(pose[0])
        c["y_m"].append(pose[1])
        c["heading_rad"].append(pose[2])
        c["left_duty"].append(duties[0])
        c["right_duty"].append(duties[1])
        c["left_current_a"].append(currents_a[0])
        c["right_current_a"].append(currents_a[1])
        c["est_x_m"].append(estimate[0])
        c["est_y_m"].append(estimate[1])
        c["est_heading_rad"].append(estimate[2])
        n["phase"].append(self.phase_id(phase))
        n["stage"].append(self.stage_id(stage))
        n["left_counts"].append(counts[0])
        n["right_counts"].append(counts[1])
        self._ir.extend(ir_raw)

    def mark(self, t_s: float, label: str) -> None:
        """Note an event of the run (e.g. the robot put back on the start)."""
        self.marks.append((t_s, label))

    def finish(self) -> None:
        """Expose the columns as numpy arrays (float64; ids and counts int64; ir_raw int16)."""
        for name, col in self._cols.items():
            setattr(self, name, np.frombuffer(col, dtype=np.float64) if col else np.zeros(0))
        for name, icol in self._ints.items():
            setattr(
                self, name, np.frombuffer(icol, dtype=np.int64) if icol else np.zeros(0, np.int64)
            )
        ir = np.frombuffer(self._ir, dtype=np.int16) if self._ir else np.zeros(0, np.int16)
        self.ir_raw = ir.reshape(-1, self.sensor_count)
        self.finished = True

    def stage_name(self, row: int) -> str:
        return self.stages[int(self.stage[row])]

    def phase_name(self, row: int) -> str:
        return self.phases[int(self.phase[row])]

    def __len__(self) -> int:
        return len(self._cols["t_s"])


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
