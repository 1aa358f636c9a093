"""Line followers: the paper's conditional rotation (stop-pivot-go, and a rolling variant), PID.

Both map the line's lateral offset (m, left positive) to motor duties while the robot is
on a plain stretch of line; the mission decides when they are in charge.
"""

from linefollow_sim.controller.follow_params import BangBangParams, PaperParams, PidParams
from linefollow_sim.controller.kalman import LineKalman
from linefollow_sim.controller.odometry import Odometry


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


_DRIVE, _BRAKE_IN, _PIVOT, _BRAKE_OUT = 0, 1, 2, 3


class PaperFollower:
    """Stop, pivot on the braked inner wheel by theta, stop, go (see :class:`PaperParams`).

    Counts corrective right and left turns and records each rotation's wheel distances,
    standstill to standstill: ``(side, left m, right m)``, side +1 left, -1 right.
    """

    def __init__(self, params: PaperParams) -> None:
        self.p = params
        self.right_turns = 0  # N_R
        self.left_turns = 0  # N_L
        self.rotations: list = []
        self.reset()

    def reset(self) -> None:
        # An interrupted rotation stays counted (N_R, N_L) but is not measured.
        self._state = _DRIVE
        self._side = 0
        self._last_side = 0
        self._last_turn_m = -1.0
        self._since_t = 0.0  # when the present stop began
        self._wheels = (0.0, 0.0)  # the wheels' distances at the last count change
        self._moved_t = 0.0  # when a wheel last counted
        self._turn_start = (0.0, 0.0, 0.0)  # left m, right m, rotation rad at the pivot's start
        # How early to cut the pivot: what the last ones turned on after the cut (a third of
        # theta until one has been measured).
        self._lead_rad = self.p.theta_rad / 3

    def _braking(self, t_s: float, duties: tuple) -> tuple:
        """The duties ramped down from ``duties`` over ``brake_s`` since the stop began."""
        p = self.p
        left = 1.0 - (t_s - self._since_t) / p.brake_s if p.brake_s > 0 else 0.0
        if left <= 0.0:
            return 0.0, 0.0
        return duties[0] * left, duties[1] * left

    def _still(self, t_s: float, odo: Odometry) -> bool:
        """No encoder count on either wheel for ``still_s`` (or waited ``max_stop_s``)."""
        wheels = (odo.left_m, odo.right_m)
        if wheels != self._wheels:
            self._wheels = wheels
            self._moved_t = t_s
        p = self.p
        return t_s - self._moved_t >= p.still_s or t_s - self._since_t >= p.max_stop_s

    def _stop(self, state: int, t_s: float, odo: Odometry, duties: tuple) -> tuple:
        self._state = state
        self._since_t = t_s
        self._wheels = (odo.left_m, odo.right_m)
        self._moved_t = t_s
        return duties

    def command(self, offset_m: float, t_s: float, odo: Odometry) -> tuple:
        p = self.p
        state = self._state
        if state == _BRAKE_IN:
            if not self._still(t_s, odo) or t_s - self._since_t < p.brake_s:
                return self._braking(t_s, (p.duty, p.duty))
            self._state = state = _PIVOT
            self._turn_start = (odo.left_m, odo.right_m, odo.rotation_rad)
        if state == _PIVOT:
            remaining = p.theta_rad - (odo.rotation_rad - self._turn_start[2]) * self._side
            if remaining > self._lead_rad:
                # The inner wheel braked (duty 0 shorts its motor), the outer one drives,
                # slowing over the last half of the angle so that it stops where it should
                # (and its tyre does not skid as it stops).
                duty = p.pivot_duty * max(0.25, min(1.0, 2.0 * remaining / p.theta_rad))
                return (0.0, duty) if self._side > 0 else (duty, 0.0)
            return self._stop(_BRAKE_OUT, t_s, odo, (0.0, 0.0))
        if state == _BRAKE_OUT:
            if not self._still(t_s, odo):
                return 0.0, 0.0  # slowed already: braking now does not skid
            left0, right0, rot0 = self._turn_start
            self.rotations.append((self._side, odo.left_m - left0, odo.right_m - right0))
            # The robot turns on while it brakes: cut the next pivot that much earlier.
            over = (odo.rotation_rad - rot0) * self._side - p.theta_rad
            self._lead_rad = max(0.0, min(0.9 * p.theta_rad, self._lead_rad + 0.5 * over))
            self._state = _DRIVE
        side = 1 if offset_m >= p.h_m else (-1 if offset_m <= -p.h_m else 0)
        if side and (side != self._last_side or odo.distance_m - self._last_turn_m > p.retrigger_m):
            self._side = side
            self._last_side = side
            self._last_turn_m = odo.distance_m
            if side > 0:
                self.left_turns += 1
            else:
                self.right_turns += 1
            return self._stop(_BRAKE_IN, t_s, odo, (p.duty, p.duty))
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

    def command(
        self, offset_m: float, t_s: float, odo: Odometry, duty: float | None = None
    ) -> tuple:
        """(left, right) duties; ``duty`` the base instead of the parameters' (a race's
        speed profile)."""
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
        base = p.duty if duty is None else duty
        left, right = base - u, base + u
        # A motor takes -1..1; a hard correction saturates (the contract refuses more).
        return max(-1.0, min(1.0, left)), max(-1.0, min(1.0, right))
