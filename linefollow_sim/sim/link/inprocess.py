"""A firmware object called in the simulator's own process: the built-in one, or trusted
code run with ``--in-process`` for speed. No wall: such code could reach the simulator's
memory, so only what the user vouches for runs here; its answers are checked all the same.
"""

from __future__ import annotations

import traceback
from typing import Any

from linefollow_sim.controller.contract import Frame
from linefollow_sim.sim.link.base import FirmwareFault, Link
from linefollow_sim.sim.link.instep import InProcessStep, LinkTick
from linefollow_sim.sim.link.payload import WallError, report_value


class InProcessLink(Link):
    """Calls ``firmware.step(Frame)`` directly and reads its members (checked): its
    ``step_frame`` and its :meth:`ticker` are
    :class:`~linefollow_sim.sim.link.instep.InProcessStep`'s."""

    transport = "in-process"

    def __init__(self, firmware: Any, name: str) -> None:
        self.fw = firmware
        self.name = name
        self.has_stage = hasattr(firmware, "stage")
        self._cls = type(firmware).__name__
        # The tick's work (instep.py, compiled with the loop): the loop calls it directly.
        self._tick = InProcessStep(self, firmware)
        self.step_frame = self._tick.step  # type: ignore[method-assign]

    def step(
        self, t_s: float, ir: tuple[int, ...], left: int, right: int, button: bool, log: bool
    ) -> tuple[float, float]:
        return self.step_frame(Frame(t_s, ir, left, right, button), log)

    def ticker(self) -> LinkTick:
        return self._tick

    def _read_log_members(self) -> None:
        self._tick.read_log_members()

    def refresh(self) -> None:
        self._guarded(self._read_log_members, "reading its phase or pose")

    def finish(self) -> dict[str, Any]:
        report = getattr(self.fw, "report", None)
        if report is None:
            return {}
        return self._guarded(lambda: report_value(report()), "in report()")

    def _guarded(self, read: Any, what: str) -> Any:
        """``read()``, what it raises turned into the run's FirmwareFault."""
        try:
            return read()
        except WallError as exc:
            raise FirmwareFault(f"{self._cls} broke the run contract: {exc}") from None
        except (Exception, SystemExit) as exc:  # sys.exit() ends its run, not the simulator
            raise FirmwareFault(
                f"{self._cls} raised {type(exc).__name__} {what}: {exc}",
                detail=traceback.format_exc(),
            ) from None

    def points_mapped(self) -> int | None:
        points = getattr(getattr(self.fw, "navigator", None), "total_points", None)
        return points if isinstance(points, int) else None
