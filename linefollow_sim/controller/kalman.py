"""A Kalman filter on the line position, the paper's suggestion (Section VI).

The paper proposes a Kalman filter "applied to the line following portion" but builds
none. This is the textbook one for a noisy position sensor: state (e, de/dt), the line's
lateral offset under the array and its rate, constant-velocity model with white
acceleration noise; the IR array's weighted line position is the measurement. The PID
follower can use its estimates in place of the raw offset and a finite difference
(``PidParams.kalman``). Plain Python: 2 x 2 matrices written out.
"""


class LineKalman:
    """Constant-velocity Kalman filter on one coordinate (m, m/s)."""

    def __init__(self, measurement_sd_m: float, accel_sd_mps2: float) -> None:
        self.r = measurement_sd_m**2
        self.q = accel_sd_mps2**2
        self.reset()

    def reset(self) -> None:
        self.e = 0.0
        self.de = 0.0
        # Covariance: start unsure of both.
        self.p00, self.p01, self.p11 = 1e-4, 0.0, 1e-2
        self._started = False

    def step(self, z_m: float, dt_s: float) -> tuple[float, float]:
        """Predict by ``dt_s``, update with measurement ``z_m``; return (e, de/dt)."""
        if not self._started:
            self.e, self._started = z_m, True
            return self.e, self.de
        # Predict: e += de dt; P = F P F' + Q (white acceleration).
        dt = dt_s
        self.e += self.de * dt
        p00 = self.p00 + dt * (2 * self.p01 + dt * self.p11)
        p01 = self.p01 + dt * self.p11
        p11 = self.p11
        q = self.q
        p00 += q * dt**4 / 4
        p01 += q * dt**3 / 2
        p11 += q * dt**2
        # Update with the measured position.
        s = p00 + self.r
        k0, k1 = p00 / s, p01 / s
        innovation = z_m - self.e
        self.e += k0 * innovation
        self.de += k1 * innovation
        self.p00 = (1 - k0) * p00
        self.p01 = (1 - k0) * p01
        self.p11 = p11 - k1 * p01
        return self.e, self.de
