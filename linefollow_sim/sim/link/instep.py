"""The in-process link's tick, in a module of its own so that it compiles with the loop
(controller_build.py): a compiled class cannot be a base of the interpreted links, so the
link (:class:`~linefollow_sim.sim.link.inprocess.InProcessLink`) holds one of these and
hands the loop its :meth:`InProcessStep.step` as its ``step_frame``.

The checks are the link's own (a pair of numbers within -1..1, the flags True or False,
the texts bounded); the link's members are written only when they change, so the common
tick writes none.
"""

from __future__ import annotations

import traceback
from typing import Any

from linefollow_sim.controller.contract import Command
from linefollow_sim.sim.link.base import FirmwareFault, check_duties
from linefollow_sim.sim.link.payload import (
    MAX_POSE_M,
    MAX_TEXT,
    WallError,
    pose_value,
    text_member,
)


def _flag(name: str, v: Any) -> bool:
    if v is not True and v is not False:
        raise FirmwareFault(f"{name} must be True or False, got {v!r:.80}")
    return bool(v)


class InProcessStep:
    """``step(frame, log)``: the firmware stepped, its answer and members checked, and the
    link's ``done``, ``waiting``, ``stage`` (on log ticks ``phase``, ``pose``; once it
    stops ``status``, ``reason``) brought up to date."""

    def __init__(self, link: Any, firmware: Any) -> None:
        self.link = link
        self.fw = firmware
        self.fw_step = firmware.step
        self.cls: str = type(firmware).__name__
        self.has_stage: bool = hasattr(firmware, "stage")
        self.has_waiting: bool = hasattr(firmware, "waiting_for_start")
        self.has_phase: bool = hasattr(firmware, "phase")
        self.estimate: Any = getattr(firmware, "pose_estimate", None)
        self.done: bool = bool(link.done)
        self.waiting: bool = bool(link.waiting)
        self.stage: Any = link.stage
        self.phase: Any = None  # the phase last read (the link's is written when it changes)

    def step(self, frame: Any, log: bool) -> tuple[float, float]:
        """The frame handed to the firmware as it is (a fresh one each tick: a firmware
        may keep it), its answer and members checked."""
        try:
            return self._step(frame, log)
        except (FirmwareFault, WallError) as exc:
            raise FirmwareFault(
                f"{self.cls} broke the run contract at t = {frame[0]:.3f} s: {exc}"
            ) from None
        except (Exception, SystemExit) as exc:  # sys.exit() ends its run, not the simulator
            raise FirmwareFault(
                f"{self.cls}.step raised {type(exc).__name__} at t = {frame[0]:.3f} s: {exc}",
                detail=traceback.format_exc(),
            ) from None

    def _step(self, frame: Any, log: bool) -> tuple[float, float]:
        fw = self.fw
        cmd: Any = self.fw_step(frame)
        kind = type(cmd)  # a Command, or a plain pair (the built-in slew limit's)
        if (
            (kind is Command or kind is tuple)
            and len(cmd) == 2
            and type(cmd[0]) is float
            and type(cmd[1]) is float
        ):
            l_duty: Any = cmd[0]  # the common case, checked without a call
            r_duty: Any = cmd[1]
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
        link = self.link
        d = fw.done  # the flags checked inline: no call per tick beyond step's own
        done = d if d is True or d is False else _flag("done", d)
        if done is not self.done:
            self.done = done
            link.done = done
        if self.has_waiting:
            w = fw.waiting_for_start
            waiting = w if w is True or w is False else _flag("waiting_for_start", w)
            if waiting is not self.waiting:
                self.waiting = waiting
                link.waiting = waiting
        if self.has_stage:
            stage = fw.stage
            if stage is not self.stage and stage != self.stage:
                link.new_stage(text_member("stage", stage))
                self.stage = link.stage
        if log:
            self.read_log_members()
        if self.done or self.waiting:
            link.status = text_member("status", getattr(fw, "status", ""))
            link.reason = text_member("reason", getattr(fw, "reason", ""))
        return l_duty, r_duty

    def read_log_members(self) -> None:
        """The firmware's phase and pose estimate, checked, into the link (the usual
        answers checked inline, as ``text_member`` and ``pose_value`` check them)."""
        link = self.link
        if self.has_phase:
            phase = self.fw.phase
            if phase is not self.phase:
                if type(phase) is not str or len(phase) > MAX_TEXT:
                    phase = text_member("phase", phase)
                self.phase = phase
                link.phase = phase
        if self.estimate is not None:
            pose = self.estimate()
            if type(pose) is tuple and len(pose) == 3:
                x, y, h = pose[0], pose[1], pose[2]
                if (
                    type(x) is float
                    and type(y) is float
                    and type(h) is float
                    and abs(x) <= MAX_POSE_M
                    and abs(y) <= MAX_POSE_M
                    and abs(h) <= MAX_POSE_M
                ):
                    link.pose = (x, y, h)
                    return
            link.pose = pose_value(pose)
