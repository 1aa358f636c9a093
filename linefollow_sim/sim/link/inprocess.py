"""A firmware object called in the simulator's own process: the built-in one, or trusted
code run with ``--in-process`` for speed. No wall: such code could reach the simulator's
memory, so only what the user vouches for runs here; its answers are checked all the same.
"""

from __future__ import annotations

import traceback
from typing import Any

from linefollow_sim.controller.contract import Command, Frame
from linefollow_sim.sim.link.base import FirmwareFault, Link, check_duties
from linefollow_sim.sim.link.payload import WallError, pose_value, report_value, text_member


def _flag(name: str, v: Any) -> bool:
    if v is not True and v is not False:
        raise FirmwareFault(f"{name} must be True or False, got {v!r:.80}")
    return v


class InProcessLink(Link):
    """Calls ``firmware.step(Frame)`` directly and reads its members (checked)."""

    transport = "in-process"

    def __init__(self, firmware: Any, name: str) -> None:
        self.fw = firmware
        self.name = name
        self._step = firmware.step
        self.has_stage = hasattr(firmware, "stage")
        self._has_waiting = hasattr(firmware, "waiting_for_start")
        self._has_phase = hasattr(firmware, "phase")
        self._estimate = getattr(firmware, "pose_estimate", None)
        self._cls = type(firmware).__name__

    def step(
        self, t_s: float, ir: tuple[int, ...], left: int, right: int, button: bool, log: bool
    ) -> tuple[float, float]:
        return self.step_frame(Frame(t_s, ir, left, right, button), log)

    def step_frame(self, frame: Frame, log: bool) -> tuple[float, float]:
        """The frame handed to the firmware as it is (a fresh one each tick: a firmware
        may keep it), its answer and members checked."""
        fw = self.fw
        try:
            cmd = self._step(frame)
            kind = type(cmd)  # a Command, or a plain pair (the built-in slew limit's)
            if (
                (kind is Command or kind is tuple)
                and len(cmd) == 2
                and type(cmd[0]) is float
                and type(cmd[1]) is float
            ):
                l_duty, r_duty = cmd  # the common case, checked without a call
                if not (-1.0 <= l_duty <= 1.0 and -1.0 <= r_duty <= 1.0):
                    check_duties(l_duty, r_duty)
            else:
                try:
                    l_duty, r_duty = cmd
                except (TypeError, ValueError):
                    raise FirmwareFault(
                        f"step() must return (left_duty, right_duty), got {cmd!r:.80}"
                    ) from None
                check_duties(l_duty, r_duty)
            done = fw.done  # the flags checked inline: no call per tick beyond step's own
            self.done = done if done is True or done is False else _flag("done", done)
            if self._has_waiting:
                w = fw.waiting_for_start
                self.waiting = w if w is True or w is False else _flag("waiting_for_start", w)
            if self.has_stage:
                stage = fw.stage
                if stage is not self.stage and stage != self.stage:
                    self.new_stage(text_member("stage", stage))
            if log:
                self._read_log_members()
            if self.done or self.waiting:
                self.status = text_member("status", getattr(fw, "status", ""))
                self.reason = text_member("reason", getattr(fw, "reason", ""))
        except (FirmwareFault, WallError) as exc:
            raise FirmwareFault(
                f"{self._cls} broke the run contract at t = {frame[0]:.3f} s: {exc}"
            ) from None
        except (Exception, SystemExit) as exc:  # sys.exit() ends its run, not the simulator
            raise FirmwareFault(
                f"{self._cls}.step raised {type(exc).__name__} at t = {frame[0]:.3f} s: {exc}",
                detail=traceback.format_exc(),
            ) from None
        return l_duty, r_duty

    def _read_log_members(self) -> None:
        if self._has_phase:
            self.phase = text_member("phase", self.fw.phase)
        if self._estimate is not None:
            self.pose = pose_value(self._estimate())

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
