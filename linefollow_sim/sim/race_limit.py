"""The physical limit of a circuit: the minimum lap time of a point mass on its centre line.

The simulator's side, from the truth: the centre line is traced on the floor raster from
the start pose (:func:`trace_centre_line`: a step along, then back onto the middle of the
tape across it; straight on over a crossing, where the tape is wider than a line), its
curvature taken over a few centimetres, and the fastest speed profile a point mass with
the robot's figures can drive on it (:func:`limit_lap`):

- top speed ``v_top``: the slower motor's no-load speed at the wheel, times its radius,
  less what its gearbox friction and the tyre's rolling resistance cost;
- lateral acceleration at most ``mu g f`` (the grip of the driven wheels, which carry the
  share ``f`` of the weight), so ``v <= sqrt(mu g f / |k|)`` in a curve of curvature k;
- forward acceleration at most the motors' (stall force, less the friction, falling
  linearly to zero at
  ``v_top``, a DC motor's line, moving the chassis and spinning up the wheels' inertia)
  and at most the grip; braking at most the grip.

The report's race section gives each lap's ratio to it. A line follower is not a point
mass (it turns by wheel speed differences and corrects), so a ratio of 1 is out of reach.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from linefollow_sim.robot.params import GRAVITY_MPS2, RobotParams
from linefollow_sim.track.raster import Floor

STEP_M = 0.005  # along the line
HALF_SPAN_M = 0.04  # how far across the line the tracer looks
CURVATURE_WINDOW_M = 0.04  # curvature over this much of the line
SMOOTH_M = 0.02  # the traced points averaged over this much either side (twice)


def _on_tape(floor: Floor, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    cov = floor.coverage
    rows, cols = cov.shape
    c, r = floor.world_to_pixel(x, y)
    c, r = c.astype(int), r.astype(int)
    inside = (r >= 0) & (r < rows) & (c >= 0) & (c < cols)
    out = np.zeros(x.shape, dtype=bool)
    out[inside] = cov[r[inside], c[inside]] > 127
    return out


def trace_centre_line(
    floor: Floor, start: tuple[float, float, float], line_width_m: float, max_len_m: float = 200.0
) -> list[tuple[float, float]]:
    """Points along the tape from ``start`` (x_m, y_m, heading_rad), closed when the trace
    comes back to its start; an open line ends where the tape does."""
    x, y, heading = start
    offsets = np.arange(-HALF_SPAN_M, HALF_SPAN_M + 1e-9, floor.resolution_m)
    pts = [(x, y)]
    gap = 0.0
    travelled = 0.0
    while travelled < max_len_m:
        x += STEP_M * math.cos(heading)
        y += STEP_M * math.sin(heading)
        travelled += STEP_M
        nx, ny = -math.sin(heading), math.cos(heading)
        tape = _on_tape(floor, x + offsets * nx, y + offsets * ny)
        if tape.any():
            gap = 0.0
            # The run of tape nearest the middle; straight on where it is a crossing.
            idx = np.nonzero(tape)[0]
            mid = len(offsets) // 2
            near = idx[np.argmin(np.abs(idx - mid))]
            lo = hi = near
            while lo > 0 and tape[lo - 1]:
                lo -= 1
            while hi < len(tape) - 1 and tape[hi + 1]:
                hi += 1
            width = (hi - lo + 1) * floor.resolution_m
            if width < 1.6 * line_width_m:
                shift = 0.5 * (offsets[lo] + offsets[hi])
                x, y = x + shift * nx, y + shift * ny
        else:
            gap += STEP_M
            if gap > 0.05:
                break
        pts.append((x, y))
        back = 8
        if len(pts) > back:
            bx, by = pts[-back]
            heading = math.atan2(y - by, x - bx)
        if travelled > 0.3 and math.hypot(x - pts[0][0], y - pts[0][1]) < STEP_M:
            break  # round: closed
    return pts


def smooth_closed(pts: list[tuple[float, float]]) -> np.ndarray:
    """The traced points averaged along the loop (the tracer's recentring steps are
    millimetres; curvature would make them metres)."""
    p = np.asarray(pts, dtype=float)
    k = max(1, round(SMOOTH_M / STEP_M))
    for _ in range(2):
        total = np.zeros_like(p)
        for j in range(-k, k + 1):
            total += np.roll(p, j, axis=0)
        p = total / (2 * k + 1)
    return p


def curvatures(pts: Any) -> tuple[np.ndarray, np.ndarray]:
    """(ds per point, |curvature| per point, 1/m) of a closed polyline, curvature over
    :data:`CURVATURE_WINDOW_M`."""
    p = np.asarray(pts)
    seg = np.hypot(*np.diff(p, axis=0).T)
    heading = np.unwrap(np.arctan2(*np.diff(p, axis=0).T[::-1]))
    k = max(1, round(CURVATURE_WINDOW_M / STEP_M / 2))
    turn = np.abs(np.roll(heading, -k) - np.roll(heading, k))
    turn[:k] = turn[k]
    turn[-k:] = turn[-k - 1]
    return seg, turn / (2 * k * STEP_M)


def robot_limits(robot: RobotParams) -> dict[str, float]:
    """The point mass's figures from the robot file (nominal wheels, the slower motor).

    Each motor's torque at the wheel, ``stall (1 - w / w_nl) - tau_f``, less ``tau_f``: the
    gearbox's friction and the tyre's rolling resistance (``c_rr`` x the wheel's load x
    r), so the top speed is ``w_nl r (1 - tau_f / stall)`` and the force at standstill
    ``2 (stall - tau_f) / r``, falling linearly to 0 there."""
    r = robot.nominal.wheel_diameter_m / 2
    wheel_load_n = robot.chassis.mass_kg * GRAVITY_MPS2 * robot.chassis.wheel_load_fraction / 2
    tau_f = robot.motor.friction_torque_nm + robot.wheel.rolling_resistance * wheel_load_n * r
    # (a motor whose friction holds it still: a crawl, not a division by zero)
    left = max(1e-6, 1 - tau_f / robot.motor.stall_torque_nm)
    v_top = min(robot.motor.no_load_speeds_radps()) * r * left
    grip = robot.wheel.grip_mu * GRAVITY_MPS2 * robot.chassis.wheel_load_fraction
    motor_force = 2 * max(0.0, robot.motor.stall_torque_nm - tau_f) / r
    # The motors also spin up the wheels (and gearboxes): 2 I / r^2 more mass to move.
    mass = robot.chassis.mass_kg + 2 * robot.wheel.inertia_kgm2 / r**2
    return {
        "v_top_mps": v_top,
        "lateral_mps2": grip,
        "brake_mps2": grip,
        "drive_mps2": min(grip, motor_force / mass),
        "motor_mps2": motor_force / mass,  # at standstill; falls to 0 at v_top
    }


def fastest_lap(ds: np.ndarray, cap: np.ndarray, lim: dict[str, float]) -> float:
    """The lap time (s) of the fastest speed profile under ``cap`` (m/s per point) that
    accelerates and brakes within ``lim``."""
    v = cap.copy()
    n = len(ds)
    v_top = lim["v_top_mps"]
    for _ in range(2):  # twice round: a closed lap has no start at rest
        for i in range(n):  # accelerating: the motors' force falls with speed
            j = i - 1
            # The grip, or the motors' force at this speed, whichever is less.
            a = min(lim["drive_mps2"], lim["motor_mps2"] * (1 - v[j] / v_top) + 1e-9)
            v[i] = min(v[i], math.sqrt(v[j] ** 2 + 2 * a * ds[j]))
        for i in range(n - 1, -1, -1):  # braking into what comes next
            j = (i + 1) % n
            v[i] = min(v[i], math.sqrt(v[j] ** 2 + 2 * lim["brake_mps2"] * ds[i]))
    return float(np.sum(ds / np.maximum(v, 1e-6)))


def limit_lap(pts: list[tuple[float, float]], robot: RobotParams) -> dict[str, Any]:
    """The point mass's fastest lap on the closed polyline ``pts``; and, for comparison
    (not the limit), the same with a differential drive's wheels: in a curve the outer
    wheel runs ``1 + B |k| / 2`` times the centre's speed, so the centre at most
    ``v_top / (1 + B |k| / 2)`` (``wheels_limit_lap_s``)."""
    lim = robot_limits(robot)
    ds, kappa = curvatures(smooth_closed(pts))
    v_top = lim["v_top_mps"]
    cap = np.minimum(v_top, np.sqrt(lim["lateral_mps2"] / np.maximum(kappa, 1e-9)))
    lap = fastest_lap(ds, cap, lim)
    half_base = robot.nominal.wheel_base_m / 2
    wheels = fastest_lap(ds, np.minimum(cap, v_top / (1 + half_base * kappa)), lim)
    return {
        "limit_lap_s": round(lap, 4),
        "course_m": round(float(np.sum(ds)), 4),
        "limit_mean_mps": round(float(np.sum(ds)) / lap, 4),
        **{k: round(val, 4) for k, val in lim.items()},
        "wheels_limit_lap_s": round(wheels, 4),
    }
