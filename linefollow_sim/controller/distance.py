"""Section V: the linear distance of a segment from its (zigzag) encoder readings.

Symbols (per wheel; L left, R right), as the paper names them:

- ``W_Total``: total encoder distance of the wheel on the segment (WL_Total, WR_Total).
- ``N_R``, ``N_L``: corrective right and left rotations of the follower on the segment.
- ``F_C`` (F_LC, F_RC): distance a wheel covers during one rotation when it is the outer
  wheel; ``K``: the inner rotational constant, what an inner wheel covers during a rotation
  less what it would as the outer one (so an inner wheel covers F_C + K).
- ``F_L`` (F_LL, F_RL): linear distance the robot gains along the line during one rotation.
- ``C`` (C_L, C_R): one constant in place of cos(alpha) and cos(beta), the zigzag legs'
  angles to the line.
- ``h``: the lateral deviation at which the follower rotates (its trigger offset).
- ``R``: radius of the arc a wheel follows between rotations, from the motors' speed ratio
  by eq. (3): ``V_R / V_L = R'' / R' = 1 + B / R'`` (R' the inner, slower wheel's radius).

Equations, as functions named by number:

- (1) left:  ``D = [WL - F_LC (N_R + N_L) - K N_L] C_L + F_LL N_R``
- (2) right: ``D = [WR - F_RC (N_R + N_L) - K N_R] C_R + F_RL N_L``
- (4) ``S_h = R asin(h / R)``, ``S_2h = R asin(2h / R)``: arc lengths of arcs spanning h, 2h
- (5) ``X_2h = 2R sin(S_2h / 2R)``, ``X_h = R sin(S_h / R)``
- (6) ``S_D = W_lin - (N_R + N_L - 1) S_2h - S_h``, ``D_D = R sin(S_D / R)``
- (7) right: ``D = [(N_R + N_L - 1) X_2h + X_h + D_D] C_R + F_RL N_L``
- (8) left:  ``D = [(N_R + N_L - 1) X_2h + X_h + D_D] C_L + F_LL N_R``

where ``W_lin`` is the bracket of (1)/(2). With no rotation on a segment, (6)-(8) reduce to
the single arc ``D = R sin(W_lin / R) C``.

Estimators (:data:`ESTIMATORS`): ``raw`` (the mean of both wheels' encoder distances, the
paper's "length from wheel encoder"), ``raw_left``/``raw_right`` (each wheel's),
``eq1``/``eq8`` (left wheel), ``eq2``/``eq7`` (right wheel), and beyond the paper:
``eq_mean`` (the mean of eqs. 7 and 8: a single wheel's travel along the line differs from
the robot's by (B/2)(sin d_start - sin d_end) for headings d off the line, which the mean
cancels), ``raw_scaled`` (raw times one fitted scale: what calibration alone buys) and
``odometry`` (dead reckoning from both encoders, heading from the count difference, the
length of the displacement from one point to the next, times a fitted scale).

Plain Python and ``math``: this runs on the robot.
"""

import math

from linefollow_sim.controller.directions import length
from linefollow_sim.controller.params import Param, Params
from linefollow_sim.controller.segments import Segment

ESTIMATORS = (
    "raw",
    "raw_left",
    "raw_right",
    "raw_scaled",
    "eq1",
    "eq2",
    "eq7",
    "eq8",
    "eq_mean",
    "odometry",
)


class DistanceCalibration(Params):
    """Section V constants. Defaults are the uncalibrated identity (C = 1, no rotations).

    ``linefollow-sim calibrate`` fits them on lines of known length; see its docs.
    """

    FIELDS = (
        Param(
            "c_left",
            1.0,
            "",
            "C_L: eq. (1)/(8) cos-of-angle constant",
            lo=0.0,
            hi=10.0,
            lo_open=True,
        ),
        Param(
            "c_right",
            1.0,
            "",
            "C_R: eq. (2)/(7) cos-of-angle constant",
            lo=0.0,
            hi=10.0,
            lo_open=True,
        ),
        Param(
            "f_lc_m", 0.0, "m", "F_LC: left wheel's circular distance per rotation", lo=-0.5, hi=0.5
        ),
        Param(
            "f_rc_m",
            0.0,
            "m",
            "F_RC: right wheel's circular distance per rotation",
            lo=-0.5,
            hi=0.5,
        ),
        Param(
            "f_ll_m", 0.0, "m", "F_LL: left wheel's linear distance per rotation", lo=-0.5, hi=0.5
        ),
        Param(
            "f_rl_m", 0.0, "m", "F_RL: right wheel's linear distance per rotation", lo=-0.5, hi=0.5
        ),
        Param("k_m", 0.0, "m", "K: inner rotational constant", lo=-0.5, hi=0.5),
        Param("h_m", 0.005, "m", "h: the follower's trigger offset", lo=0.0, hi=0.1, lo_open=True),
        Param("speed_ratio", 1.0, "", "V_R / V_L, for R by eq. (3)", lo=0.5, hi=2.0),
        Param("wheel_base_m", 0.085, "m", "B, for R by eq. (3)", lo=0.01, hi=1.0),
        Param(
            "tape_end_lag_m",
            0.0,
            "m",
            "how far past a tape's end the array reports it (calibrated)",
            lo=-0.05,
            hi=0.05,
        ),
        Param(
            "creep_lag_s",
            0.0,
            "s",
            "a moving robot's encoders lead the ground by this times its speed",
            lo=-0.1,
            hi=0.1,
        ),
        Param(
            "wheel_ratio",
            1.0,
            "",
            "UMBmark E_d: right wheel diameter over left, for the odometry's heading",
            lo=0.8,
            hi=1.25,
        ),
        Param(
            "wheel_base_scale",
            1.0,
            "",
            "UMBmark E_b: true wheel base over nominal, for the odometry's heading",
            lo=0.8,
            hi=1.25,
        ),
        Param(
            "raw_scale",
            1.0,
            "",
            "true distance per raw encoder distance (the calibration-only baseline)",
            lo=0.5,
            hi=2.0,
        ),
        # Tyre creep under the rolling drag makes the wheels turn a little more than the
        # ground moves (0.1-0.2 %).
        Param(
            "odometry_scale",
            1.0,
            "",
            "odometry's true distance per encoder distance",
            lo=0.5,
            hi=2.0,
        ),
        # Gear backlash: at each of the follower's stops the wheels roll on through the
        # play while the encoders on the motors stand, and the stop-pivot-go of a
        # corrective rotation reverses the torque on both wheels: a distance per rotation
        # the encoders miss (or, the play taken up again, count twice).
        Param(
            "odometry_per_rotation_m",
            0.0,
            "m",
            "odometry's encoder distance per corrective rotation the ground did not see "
            "(fitted: backlash taken up at each stop)",
            lo=-0.05,
            hi=0.05,
        ),
        Param(
            "follower",
            "",
            "",
            "the follower these constants were fitted with (calibrate writes it; empty: not "
            "said): a follower's rotations are in the constants",
            choices=("", "pid", "bangbang", "paper"),
        ),
    )
    c_left: float
    c_right: float
    follower: str
    f_lc_m: float
    f_rc_m: float
    f_ll_m: float
    f_rl_m: float
    k_m: float
    h_m: float
    speed_ratio: float
    wheel_base_m: float
    tape_end_lag_m: float
    creep_lag_s: float
    wheel_ratio: float
    wheel_base_scale: float
    raw_scale: float
    odometry_scale: float
    odometry_per_rotation_m: float

    def radii_m(self) -> tuple:
        """(R_left, R_right) of the wheels' arcs by eq. (3); inf when the motors match."""
        ratio, b = self.speed_ratio, self.wheel_base_m
        if ratio > 1.0:
            inner = b / (ratio - 1.0)  # the left wheel is slower: the inner circle
            return inner, inner + b
        if ratio < 1.0:
            inner = b / (1.0 / ratio - 1.0)
            return inner + b, inner
        return math.inf, math.inf


def eq3_inner_radius_m(speed_ratio: float, wheel_base_m: float) -> float:
    """Eq. (3): R' = B / (V_R / V_L - 1), the slower wheel's circle radius."""
    return wheel_base_m / (speed_ratio - 1.0)


def linear_part_m(
    w_total_m: float, f_c_m: float, k_m: float, n_r: int, n_l: int, n_inner: int
) -> float:
    """The bracket of eqs. (1)/(2): wheel distance less what rotations added."""
    return w_total_m - f_c_m * (n_r + n_l) - k_m * n_inner


def eq1_left_m(wl: float, n_r: int, n_l: int, cal: DistanceCalibration) -> float:
    """Eq. (1): D = [WL - F_LC (N_R + N_L) - K N_L] C_L + F_LL N_R."""
    return linear_part_m(wl, cal.f_lc_m, cal.k_m, n_r, n_l, n_l) * cal.c_left + cal.f_ll_m * n_r


def eq2_right_m(wr: float, n_r: int, n_l: int, cal: DistanceCalibration) -> float:
    """Eq. (2): D = [WR - F_RC (N_R + N_L) - K N_R] C_R + F_RL N_L."""
    return linear_part_m(wr, cal.f_rc_m, cal.k_m, n_r, n_l, n_r) * cal.c_right + cal.f_rl_m * n_l


def _chord(arc_m: float, radius_m: float) -> float:
    """R sin(s / R): the chord-wise extent of an arc of length s (s itself when R = inf)."""
    if math.isinf(radius_m):
        return arc_m
    return radius_m * math.sin(arc_m / radius_m)


def eq4_arc_lengths_m(h_m: float, radius_m: float) -> tuple[float, float]:
    """Eq. (4): (S_h, S_2h) = (R asin(h/R), R asin(2h/R)); h, 2h when R = inf."""
    if math.isinf(radius_m):
        return h_m, 2 * h_m
    return radius_m * math.asin(min(1.0, h_m / radius_m)), radius_m * math.asin(
        min(1.0, 2 * h_m / radius_m)
    )


def eq5_chords_m(s_h: float, s_2h: float, radius_m: float) -> tuple[float, float]:
    """Eq. (5): (X_h, X_2h) = (R sin(S_h / R), 2R sin(S_2h / 2R))."""
    x_2h = s_2h if math.isinf(radius_m) else 2 * radius_m * math.sin(s_2h / (2 * radius_m))
    return _chord(s_h, radius_m), x_2h


def eq6_last_arc_m(w_lin_m: float, n: int, s_h: float, s_2h: float, radius_m: float) -> float:
    """Eq. (6): D_D = R sin(S_D / R), S_D = W_lin - (n - 1) S_2h - S_h, n = N_R + N_L."""
    return _chord(w_lin_m - (n - 1) * s_2h - s_h, radius_m)


def _arc_sum_m(w_lin_m: float, n: int, h_m: float, radius_m: float) -> float:
    """The bracket of eqs. (7)/(8): (n - 1) X_2h + X_h + D_D (one arc when n = 0)."""
    if n == 0:
        return _chord(w_lin_m, radius_m)
    s_h, s_2h = eq4_arc_lengths_m(h_m, radius_m)
    x_h, x_2h = eq5_chords_m(s_h, s_2h, radius_m)
    return (n - 1) * x_2h + x_h + eq6_last_arc_m(w_lin_m, n, s_h, s_2h, radius_m)


def eq8_left_m(wl: float, n_r: int, n_l: int, cal: DistanceCalibration) -> float:
    """Eq. (8): D = [(N_R + N_L - 1) X_2h + X_h + D_D] C_L + F_LL N_R (left wheel)."""
    w_lin = linear_part_m(wl, cal.f_lc_m, cal.k_m, n_r, n_l, n_l)
    r_left, _ = cal.radii_m()
    return _arc_sum_m(w_lin, n_r + n_l, cal.h_m, r_left) * cal.c_left + cal.f_ll_m * n_r


def eq7_right_m(wr: float, n_r: int, n_l: int, cal: DistanceCalibration) -> float:
    """Eq. (7): D = [(N_R + N_L - 1) X_2h + X_h + D_D] C_R + F_RL N_L (right wheel)."""
    w_lin = linear_part_m(wr, cal.f_rc_m, cal.k_m, n_r, n_l, n_r)
    _, r_right = cal.radii_m()
    return _arc_sum_m(w_lin, n_r + n_l, cal.h_m, r_right) * cal.c_right + cal.f_rl_m * n_l


def odometry_projection_m(dx_m: float, dy_m: float, axis_rad: float | None = None) -> float:
    """Beyond the paper: the dead-reckoned displacement projected on the segment's direction.

    A segment is straight, so the best estimate of its direction is the dead-reckoned chord
    itself, and the projection is the chord's length (``axis_rad`` None). Projecting on the
    mean heading instead loses ``1 - cos(delta)`` when the robot's heading was ``delta`` off
    on average: 0.4 % for 5 degrees, which a short line right after the start has.
    """
    if axis_rad is None:
        return length(dx_m, dy_m)
    return dx_m * math.cos(axis_rad) + dy_m * math.sin(axis_rad)


def estimate_m(segment: Segment, estimator: str, cal: DistanceCalibration) -> float:
    """A segment's length by one estimator (see ESTIMATORS)."""
    wl, wr, n_r, n_l = segment.left_m, segment.right_m, segment.n_right, segment.n_left
    if estimator == "raw":
        return segment.raw_m
    if estimator == "raw_left":
        return wl
    if estimator == "raw_right":
        return wr
    if estimator == "raw_scaled":
        return cal.raw_scale * segment.raw_m
    if estimator == "eq_mean":  # beyond the paper: the two wheels' arcs averaged
        return 0.5 * (eq7_right_m(wr, n_r, n_l, cal) + eq8_left_m(wl, n_r, n_l, cal))
    if estimator == "eq1":
        return eq1_left_m(wl, n_r, n_l, cal)
    if estimator == "eq2":
        return eq2_right_m(wr, n_r, n_l, cal)
    if estimator == "eq7":
        return eq7_right_m(wr, n_r, n_l, cal)
    if estimator == "eq8":
        return eq8_left_m(wl, n_r, n_l, cal)
    if estimator == "odometry":
        chord = odometry_projection_m(segment.dx_m, segment.dy_m)
        return cal.odometry_scale * (chord - cal.odometry_per_rotation_m * (n_r + n_l))
    raise ValueError(f"unknown distance estimator {estimator!r}; choose from {ESTIMATORS}")
