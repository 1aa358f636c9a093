"""Line followers: the paper's bang-bang conditional rotation, and PID.

Both map the line's lateral offset (m, left positive) to motor duties while the robot is
on a plain stretch of line; the mission decides when they are in charge.
"""

import math

from linefollow_sim.controller.kalman import LineKalman
from linefollow_sim.controller.odometry import Odometry
from linefollow_sim.controller.params import Param, Params


class BangBangParams(Params):
    """The paper's Section V follower (its Fig. 4 and 7).

    The robot drives straight until the line is ``h_m`` off the array's centre, then makes a
    conditional rotation of ``theta_rad`` towards it (the outer wheel at ``duty``, the inner
    at ``duty * inner_ratio``), then drives straight again: a zigzag whose legs make an
    angle with the line. Each rotation counts as one corrective turn (N_R or N_L).
    """

    FIELDS = (
        Param(
            "duty", 0.4, "duty", "both wheels while driving straight", lo=0.0, hi=1.0, lo_open=True
        ),
        Param(
            "h_m",
            0.005,
            "m",
            "h: line offset that triggers a rotation",
            lo=0.0,
            hi=0.05,
            lo_open=True,
        ),
        Param(
            "theta_rad",
            math.radians(10.0),
            "rad",
            "theta: the conditional rotation's angle",
            lo=0.0,
            hi=math.pi / 2,
            lo_open=True,
        ),
        # 0 pivots on the braked inner wheel (the paper's Fig. 5), but the sharper swing of
        # the array then makes junctions misread (11 of 56 regression runs); 0.25 reads them.
        Param(
            "inner_ratio", 0.25, "", "inner wheel duty during a rotation, relative", lo=0.0, hi=1.0
        ),
        Param(
            "retrigger_m",
            0.02,
            "m",
            "travel before a second rotation to the same side",
            lo=0.0,
            hi=1.0,
        ),
    )
    duty: float
    h_m: float
    theta_rad: float
    inner_ratio: float
    retrigger_m: float


class PidParams(Params):
    """PID on the weighted line position (Pololu's classic 3pi line follower)."""

    FIELDS = (
        Param("duty", 0.45, "duty", "base duty of both wheels", lo=0.0, hi=1.0, lo_open=True),
        Param("kp_per_m", 18.0, "1/m", "duty difference per metre of offset", lo=0.0, hi=1e4),
        Param(
            "kd_s_per_m", 0.35, "s/m", "duty difference per (m/s) of offset rate", lo=0.0, hi=1e3
        ),
        Param(
            "ki_per_m_s",
            0.0,
            "1/(m s)",
            "duty difference per (m s) of integrated offset",
            lo=0.0,
            hi=1e5,
        ),
        # The paper's suggested Kalman filter on the line position (controller/kalman.py):
        # offset and rate from the filter instead of the raw reading and a finite difference.
        Param("kalman", False, "", "filter the line position (the paper's suggestion)"),
        Param(
            "kalman_measurement_sd_m",
            0.001,
            "m",
            "line position noise of the array",
            lo=0.0,
            hi=0.1,
            lo_open=True,
        ),
        Param(
            "kalman_accel_sd_mps2",
            3.0,
            "m/s^2",
            "how fast the offset's rate may change",
            lo=0.0,
            hi=1e4,
            lo_open=True,
        ),
    )
    duty: float
    kp_per_m: float
    kd_s_per_m: float
    ki_per_m_s: float
    kalman: bool
    kalman_measurement_sd_m: float
    kalman_accel_sd_mps2: float


class BangBangFollower:
    """Conditional-rotation follower; counts corrective right and left turns."""

    def __init__(self, params: BangBangParams) -> None:
        self.p = params
        self.right_turns = 0  # N_R
        self.left_turns = 0  # N_L
        # Every finished rotation: (side, left wheel m, right wheel m) covered during it;
        # side +1 left, -1 right. Section V's F_C and K come from these.
        self.rotations: list = []
        self._turn_side = 0
        self._turn_start_wheels = (0.0, 0.0)
        self.reset()

    def reset(self) -> None:
        # An interrupted rotation stays counted (N_R, N_L) but is not measured.
        self._turn_side = 0  # +1 rotating left, -1 rotating right, 0 straight
        self._turn_start_rad = 0.0
        self._last_side = 0
        self._last_turn_m = -1.0

    def command(self, offset_m: float, t_s: float, odo: Odometry) -> tuple:
        p = self.p
        if self._turn_side:
            turned = (odo.rotation_rad - self._turn_start_rad) * self._turn_side
            if turned < p.theta_rad:
                outer, inner = p.duty, p.duty * p.inner_ratio
                return (inner, outer) if self._turn_side > 0 else (outer, inner)
            left0, right0 = self._turn_start_wheels
            self.rotations.append((self._turn_side, odo.left_m - left0, odo.right_m - right0))
            self._turn_side = 0
        side = 1 if offset_m >= p.h_m else (-1 if offset_m <= -p.h_m else 0)
        if side and (side != self._last_side or odo.distance_m - self._last_turn_m > p.retrigger_m):
            self._turn_side = side
            self._last_side = side
            self._turn_start_rad = odo.rotation_rad
            self._turn_start_wheels = (odo.left_m, odo.right_m)
            self._last_turn_m = odo.distance_m
            if side > 0:
                self.left_turns += 1
            else:
                self.right_turns += 1
            return self.command(offset_m, t_s, odo)
        return p.duty, p.duty


class PidFollower:
    """PID on the line offset: u = kp e + kd de/dt + ki int(e); duties base -/+ u."""

    def __init__(self, params: PidParams) -> None:
        self.p = params
        self.right_turns = 0  # a PID follower makes no discrete rotations
        self.left_turns = 0
        self.rotations: list = []
        self._kf = (
            LineKalman(params.kalman_measurement_sd_m, params.kalman_accel_sd_mps2)
            if params.kalman
            else None
        )
        self.reset()

    def reset(self) -> None:
        self._last_e: float | None = None
        self._last_t = 0.0
        self._integral = 0.0
        if self._kf is not None:
            self._kf.reset()

    def command(self, offset_m: float, t_s: float, odo: Odometry) -> tuple:
        p = self.p
        de = 0.0
        if self._last_e is not None and t_s > self._last_t:
            dt = t_s - self._last_t
            if self._kf is not None:
                offset_m, de = self._kf.step(offset_m, dt)
            else:
                de = (offset_m - self._last_e) / dt
            self._integral += offset_m * dt
        elif self._kf is not None:
            offset_m, _ = self._kf.step(offset_m, 0.0)
        self._last_e, self._last_t = offset_m, t_s
        u = p.kp_per_m * offset_m + p.kd_s_per_m * de + p.ki_per_m_s * self._integral
        left, right = p.duty - u, p.duty + u
        # A motor takes -1..1; a hard correction saturates (the contract refuses more).
        return max(-1.0, min(1.0, left)), max(-1.0, min(1.0, right))
