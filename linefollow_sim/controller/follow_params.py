"""The line followers' parameters (:mod:`linefollow_sim.controller.follow`'s): plain
classes, apart from the followers, which may be compiled (mypyc makes a compiled class's
class attribute, such as ``FIELDS``, an instance slot the class cannot read).
"""

import math

from linefollow_sim.controller.params import Param, Params

# What both conditional-rotation followers (Section V's) are told: duty, h, theta.
CONDITIONAL_ROTATION = (
    Param("duty", 0.4, "duty", "both wheels while driving straight", lo=0.0, hi=1.0, lo_open=True),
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
)

RETRIGGER = Param(
    "retrigger_m", 0.02, "m", "travel before a second rotation to the same side", lo=0.0, hi=1.0
)


class BangBangParams(Params):
    """The paper's Section V follower (its Fig. 4 and 7).

    The robot drives straight until the line is ``h_m`` off the array's centre, then makes a
    conditional rotation of ``theta_rad`` towards it (the outer wheel at ``duty``, the inner
    at ``duty * inner_ratio``), then drives straight again: a zigzag whose legs make an
    angle with the line. Each rotation counts as one corrective turn (N_R or N_L).
    """

    # Tuple concatenation, not unpacking: MicroPython has no starred items in a display.
    FIELDS = CONDITIONAL_ROTATION + (
        # 0 pivots on the braked inner wheel (the paper's Fig. 5), but the sharper swing of
        # the array then makes junctions misread (11 of 56 regression runs); an inner wheel
        # at a quarter of the outer's speed reads them. A gearmotor's speed grows with
        # d - d0, d0 its deadband (gearbox friction over stall torque, 0.056 from Pololu's
        # no-load / stall current, and the tyre's rolling resistance, 0.004: 0.06): a
        # quarter of the duty (0.1) turned the inner wheel at 12 % of the outer's speed.
        # A quarter of the speed: (d0 + 0.25 (0.4 - d0)) / 0.4 = 0.36.
        Param(
            "inner_ratio", 0.36, "", "inner wheel duty during a rotation, relative", lo=0.0, hi=1.0
        ),
        RETRIGGER,
    )
    duty: float
    h_m: float
    theta_rad: float
    inner_ratio: float
    retrigger_m: float


class PaperParams(Params):
    """The paper's Section V follower, Fig. 4's conditional rotation with Fig. 5's wheel
    path (straight, arc, straight) read as a pivot: stop, rotate, go.

    The robot drives straight until the line is ``h_m`` off the array's centre; then it
    brakes to a stop, pivots by ``theta_rad`` towards the line on its braked inner wheel
    (the outer wheel at ``pivot_duty``), stops again and drives straight on. Each rotation
    counts as one corrective turn (N_R or N_L) and is measured from standstill to
    standstill, so F_C is the outer wheel's arc and the inner wheel covers nothing
    (K = -F_C), as the paper's model has it. How it stops (the duty ramped over
    ``brake_s``) and ends a pivot are this project's, not the paper's, which does not say.
    """

    # Tuple concatenation, not unpacking: MicroPython has no starred items in a display.
    FIELDS = CONDITIONAL_ROTATION + (
        Param(
            "pivot_duty",
            0.3,
            "duty",
            "the outer wheel during a rotation",
            lo=0.0,
            hi=1.0,
            lo_open=True,
        ),
        # Duty 0 at once short-brakes a wheel at 40 % duty with twice the force its tyre
        # can hold: it skids, and the robot slides on millimetres its encoders never count.
        Param(
            "brake_s",
            0.1,
            "s",
            "ramp a stop's duty down over this long, within the tyres' grip",
            lo=0.0,
            hi=2.0,
        ),
        # One encoder count is 0.28 mm on a 3pi+: no count in 30 ms is below 1 cm/s.
        Param(
            "still_s",
            0.03,
            "s",
            "no encoder count for this long: the robot stands still",
            lo=0.002,
            hi=1.0,
        ),
        Param("max_stop_s", 0.5, "s", "longest wait for a stop", lo=0.01, hi=5.0),
        RETRIGGER,
    )
    duty: float
    h_m: float
    theta_rad: float
    pivot_duty: float
    brake_s: float
    still_s: float
    max_stop_s: float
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
