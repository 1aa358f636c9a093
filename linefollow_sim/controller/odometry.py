"""Encoder odometry: wheel distances, travelled distance, heading and dead-reckoned pose.

Differential drive, midpoint integration between control ticks:
``ds = (dl + dr) / 2``, ``dpsi = (dr - dl) / B``; the pose starts at (0, 0) heading north
(pi/2), the paper's initial direction (Section III).

The wheel distances (``left_m``, ``right_m``, ``distance_m``) are the encoders' own, at the
nominal wheel diameter: Section V's raw figures. The heading and pose may be corrected for
a robot's systematic errors as UMBmark (Borenstein & Feng 1996) defines them: ``E_d``, the
right wheel's diameter over the left's, and ``E_b``, the true wheel base over the nominal
one. With ``E_d`` the left wheel travels ``2 / (E_d + 1)`` and the right ``2 E_d / (E_d +
1)`` times its encoder distance (their mean unchanged: the overall scale is a separate
straight-line calibration), and the heading turns by ``(dr - dl) / (E_b B)``.
"""

import math

from linefollow_sim.controller.contract import Frame, RobotGeometry


class Odometry:
    """Dead reckoning from cumulative encoder counts."""

    def __init__(
        self, geometry: RobotGeometry, wheel_ratio: float = 1.0, wheel_base_scale: float = 1.0
    ) -> None:
        self._m_per_count = geometry.metres_per_count
        self._base = geometry.wheel_base_m * wheel_base_scale
        self._left_k = 2.0 / (wheel_ratio + 1.0)  # E_d's share of each wheel
        self._right_k = 2.0 * wheel_ratio / (wheel_ratio + 1.0)
        self._l0: int | None = None
        self._r0 = 0
        self.left_m = 0.0
        self.right_m = 0.0
        self.x_m = 0.0
        self.y_m = 0.0
        self.heading_rad = math.pi / 2

    @property
    def distance_m(self) -> float:
        """Mean wheel distance since the start (the 'raw' encoder distance)."""
        return 0.5 * (self.left_m + self.right_m)

    @property
    def rotation_rad(self) -> float:
        """Heading change since the start, from the count difference."""
        return (self.right_m * self._right_k - self.left_m * self._left_k) / self._base

    def update(self, frame: Frame) -> None:
        if self._l0 is None:
            self._l0, self._r0 = frame.left_counts, frame.right_counts
        left: float = (frame.left_counts - self._l0) * self._m_per_count
        right: float = (frame.right_counts - self._r0) * self._m_per_count
        dl, dr = left - self.left_m, right - self.right_m
        self.left_m, self.right_m = left, right
        dl *= self._left_k
        dr *= self._right_k
        ds = 0.5 * (dl + dr)
        dpsi = (dr - dl) / self._base
        mid = self.heading_rad + 0.5 * dpsi
        self.x_m += ds * math.cos(mid)
        self.y_m += ds * math.sin(mid)
        self.heading_rad += dpsi
