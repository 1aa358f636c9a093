"""The run log: what happened, decimated, for the report and the renderers.

Truth (true pose) and what the robot saw and did (IR counts, encoder counts, duties, its
phase) side by side, one row every ``log_period_s``. Renders and reports read only this.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

STAGES = ("explore", "return", "fast")


@dataclass
class RunLog:
    """Rows are appended during the run and frozen into numpy arrays by :meth:`finish`."""

    phases: tuple[str, ...]
    sensor_count: int
    t_s: Any = field(default_factory=list)
    x_m: Any = field(default_factory=list)
    y_m: Any = field(default_factory=list)
    heading_rad: Any = field(default_factory=list)
    phase: Any = field(default_factory=list)  # index into ``phases``
    left_duty: Any = field(default_factory=list)
    right_duty: Any = field(default_factory=list)
    left_counts: Any = field(default_factory=list)
    right_counts: Any = field(default_factory=list)
    ir_raw: Any = field(default_factory=list)
    stage: Any = field(default_factory=list)  # index into STAGES
    est_x_m: Any = field(default_factory=list)  # the controller's own odometry (its frame)
    est_y_m: Any = field(default_factory=list)
    est_heading_rad: Any = field(default_factory=list)
    marks: list[tuple[float, str]] = field(default_factory=list)  # (t_s, what happened)

    def record(
        self,
        t_s: float,
        pose: tuple[float, float, float],
        phase: int,
        duties: tuple[float, float],
        counts: tuple[int, int],
        ir_raw: tuple[int, ...],
        stage: int = 0,
        estimate: tuple[float, float, float] = (0.0, 0.0, 0.0),
    ) -> None:
        self.t_s.append(t_s)
        self.x_m.append(pose[0])
        self.y_m.append(pose[1])
        self.heading_rad.append(pose[2])
        self.phase.append(phase)
        self.left_duty.append(duties[0])
        self.right_duty.append(duties[1])
        self.left_counts.append(counts[0])
        self.right_counts.append(counts[1])
        self.ir_raw.append(ir_raw)
        self.stage.append(stage)
        self.est_x_m.append(estimate[0])
        self.est_y_m.append(estimate[1])
        self.est_heading_rad.append(estimate[2])

    def mark(self, t_s: float, label: str) -> None:
        """Note an event of the run (e.g. the robot put back on the start)."""
        self.marks.append((t_s, label))

    def finish(self) -> None:
        """Turn the row lists into arrays (float64; counts int64; ir_raw int16 rows)."""
        for name in (
            "t_s",
            "x_m",
            "y_m",
            "heading_rad",
            "left_duty",
            "right_duty",
            "est_x_m",
            "est_y_m",
            "est_heading_rad",
        ):
            setattr(self, name, np.asarray(getattr(self, name), dtype=np.float64))
        for name in ("phase", "left_counts", "right_counts", "stage"):
            setattr(self, name, np.asarray(getattr(self, name), dtype=np.int64))
        self.ir_raw = np.asarray(self.ir_raw, dtype=np.int16).reshape(-1, self.sensor_count)

    def __len__(self) -> int:
        return len(self.t_s)
