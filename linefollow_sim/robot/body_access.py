"""Fast access to one pymunk body's state.

pymunk's public properties build Vec2d objects and guard the space on every call: about
1 us per read here, five times pymunk's whole step for one body. The world reads and writes
the chassis every 1 ms step, so it goes through pymunk's own cffi handle to Chipmunk
(``pymunk._chipmunk``), the calls pymunk's properties make underneath. ``PublicBodyAccess``
does the same through the public API; a test checks the two give identical runs, and the
world falls back to it if a pymunk release moves the internals.
"""

from __future__ import annotations

from typing import Protocol

import pymunk


class BodyAccess(Protocol):
    def state(self) -> tuple[float, float, float, float, float, float]:
        """(x_m, y_m, angle_rad, vx_mps, vy_mps, omega_radps) in the world frame."""
        ...

    def kernels(self) -> tuple:
        """(body, space, get_velocity, get_angle, get_omega, set_force, set_torque, step):
        functions of (body) / (body, value) / (space, dt) for the innermost loop, which
        calls them without a Python method in between."""
        ...


class PublicBodyAccess:
    """Body access through pymunk's public API (slow, always available)."""

    def __init__(self, space: pymunk.Space, body: pymunk.Body) -> None:
        self._space = space
        self._body = body

    def state(self) -> tuple[float, float, float, float, float, float]:
        b = self._body
        p, v = b.position, b.velocity
        return p.x, p.y, b.angle, v.x, v.y, b.angular_velocity

    def kernels(self) -> tuple:
        def set_force(b: pymunk.Body, f: tuple[float, float]) -> None:
            b.force = f

        def set_torque(b: pymunk.Body, t: float) -> None:
            b.torque = t

        return (
            self._body,
            self._space,
            lambda b: b.velocity,
            lambda b: b.angle,
            lambda b: b.angular_velocity,
            set_force,
            set_torque,
            lambda sp, dt: sp.step(dt),
        )


class ChipmunkBodyAccess:
    """Body access through Chipmunk's C functions (what pymunk's properties call)."""

    def __init__(self, space: pymunk.Space, body: pymunk.Body) -> None:
        from pymunk._chipmunk import lib  # internal, see module docstring

        self._lib = lib
        self._space_ptr = space._space
        self._body_ptr = body._body
        self._space = space  # keep the Python objects (and their C memory) alive
        self._body = body
        self._get_pos = lib.cpBodyGetPosition
        self._get_vel = lib.cpBodyGetVelocity
        self._get_angle = lib.cpBodyGetAngle
        self._get_omega = lib.cpBodyGetAngularVelocity
        self._set_force = lib.cpBodySetForce
        self._set_torque = lib.cpBodySetTorque
        self._step = lib.cpSpaceStep

    def state(self) -> tuple[float, float, float, float, float, float]:
        b = self._body_ptr
        p = self._get_pos(b)
        v = self._get_vel(b)
        return p.x, p.y, self._get_angle(b), v.x, v.y, self._get_omega(b)

    def kernels(self) -> tuple:
        return (
            self._body_ptr,
            self._space_ptr,
            self._get_vel,
            self._get_angle,
            self._get_omega,
            self._set_force,
            self._set_torque,
            self._step,
        )


def body_access(space: pymunk.Space, body: pymunk.Body, fast: bool = True) -> BodyAccess:
    """The fastest access that works with the installed pymunk."""
    if fast:
        try:
            return ChipmunkBodyAccess(space, body)
        except (ImportError, AttributeError):
            pass
    return PublicBodyAccess(space, body)
