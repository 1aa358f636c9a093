"""Phase ``calibrate``: sweep the array over the line and record each sensor's min/max.

From rest on the start, the robot turns ``calibrate_sweep_rad`` left, the same right, and
back to straight (by its encoders), then waits to stand still. Too little contrast on any
sensor (it never saw both tape and floor) ends the run. Then the line's polarity: the
controller file's ``line_polarity``, or (``auto``) what the sweep saw (see
:mod:`linefollow_sim.controller.calibration`).
"""

import math

from linefollow_sim.controller.contract import STOP
from linefollow_sim.controller.segments import START

# The slowest duty the sweep turns at near a target; a gearbox whose friction holds the
# wheels at it (a deadband) raises it by STICTION_STEP every STILL_TICKS it stands still.
MIN_DUTY = 0.06
STILL_TICKS = 25  # 50 ms at the 2 ms tick
STICTION_STEP = 0.01


class CalibratePhase:
    name = "calibrate"

    def __init__(self, sweep_rad: float) -> None:
        self._targets = [sweep_rad, -sweep_rad, 0.0]
        self.min_duty = MIN_DUTY  # raised while the wheels stand still (see step)
        self._still = 0
        self._last_rad = 0.0

    def _rotate_towards(self, m, target_rad: float, duty: float) -> tuple | None:
        err = target_rad - m.odo.rotation_rad
        if abs(err) < math.radians(1.5):
            return None
        # Slow down over the last few degrees so the brake does not overshoot.
        d = min(duty, max(self.min_duty, 0.5 * abs(err)))
        d = d if err > 0 else -d
        return (-d, d)

    def unstick(self, m, duty: float) -> None:
        """Commanded to turn, the encoders unmoved for STILL_TICKS: the duty is inside
        the motors' deadband (gearbox friction); raise the slowest duty a step, up to
        ``duty``. The turns call it too: a battery running down widens the deadband."""
        rad = m.odo.rotation_rad
        self._still = self._still + 1 if rad == self._last_rad else 0
        self._last_rad = rad
        if self._still >= STILL_TICKS:
            self.min_duty = min(duty, self.min_duty + STICTION_STEP)
            self._still = 0

    def step(self, m, raw: tuple) -> tuple:
        m.calibration.update(raw)
        while self._targets:
            cmd = self._rotate_towards(m, self._targets[0], m.p.calibrate_duty)
            if cmd is not None:
                self.unstick(m, m.p.calibrate_duty)
                return cmd
            self._targets.pop(0)
        if abs(m.speed.mps) > m.p.stopped_mps:
            return STOP
        contrast = m.calibration.contrast()
        if contrast < m.p.min_contrast_counts:
            return m.fail(f"calibration saw too little contrast ({contrast} counts)")
        polarity = m.p.line_polarity
        m.calibration.set_polarity(
            m.calibration.sweep_polarity() if polarity == "auto" else polarity
        )
        m.follower.reset()
        m.open_segment(START)
        m.go({"race": "race", "follow": "contest"}.get(m.p.algorithm, "follow"))
        return STOP
