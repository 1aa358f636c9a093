"""The loop's view of a link each tick, in a module of its own so that it compiles with
the loop (controller_build.py): a compiled class cannot be a base of the interpreted
links, so a link *holds* one of these (:meth:`~linefollow_sim.sim.link.base.Link.ticker`)
and the loop calls it.

:class:`LinkTick` steps any link through its ``step_frame`` and copies the members the
loop reads every tick (``done``, ``waiting``, ``has_stage``, ``stage``) into its own
attributes: the compiled loop reads those as a C struct's fields, where a link's are an
interpreted object's (a dictionary look-up each). :class:`InProcessStep` is the
in-process link's: it steps the firmware itself, with the link's checks (a pair of
numbers within -1..1, the flags True or False, the texts bounded); the link's members
are written only when they change, so the common tick writes none. The built-in
firmware (a :class:`~linefollow_sim.controller.mission.mission.Mission`, exactly) is
stepped and read as the compiled object it is, with the same checks.
"""

from __future__ import annotations

import traceback
from typing import Any

from linefollow_sim.controller.contract import Command
from linefollow_sim.controller.mission.mission import Mission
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


class LinkTick:
    """``step(frame, log)``: the link's ``step_frame``, then the members the loop reads
    each tick copied (the link checked them)."""

    def __init__(self, link: Any) -> None:
        self.link = link
        self.done: bool = bool(link.done)
        self.waiting: bool = bool(link.waiting)
        self.has_stage: bool = bool(link.has_stage)
        self.stage: Any = link.stage

    def step(self, frame: Any, log: bool) -> tuple[float, float]:
        link = self.link
        left, right = link.step_frame(frame, log)
        self.done = bool(link.done)
        self.waiting = bool(link.waiting)
        self.has_stage = bool(link.has_stage)
        self.stage = link.stage
        return left, right


class InProcessStep(LinkTick):
    """``step(frame, log)``: the firmware stepped, its answer and members checked, and the
    link's ``done``, ``waiting``, ``stage`` (on log ticks ``phase``, ``pose``; once it
    stops ``status``, ``reason``) brought up to date."""

    def __init__(self, link: Any, firmware: Any) -> None:
        super().__init__(link)
        self.fw = firmware
        self.fw_step = firmware.step
        # The built-in firmware, exactly (not a class derived from it): called natively.
        self.mission: Mission | None = firmware if type(firmware) is Mission else None
        self.cls: str = type(firmware).__name__
        self.has_stage = hasattr(firmware, "stage")
        self.has_waiting: bool = hasattr(firmware, "waiting_for_start")
        self.has_phase: bool = hasattr(firmware, "phase")
        self.estimate: Any = getattr(firmware, "pose_estimate", None)
        self.phase: Any = None  # the phase last read (the link's is written when it changes)

    def step(self, frame: Any, log: bool) -> tuple[float, float]:
        """The frame handed to the firmware as it is (a fresh one each tick: a firmware
        may keep it), its answer and members checked."""
        try:
            m = self.mission
            if m is not None:
                return self._mission_step(m, frame, log)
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

    def _duties(self, cmd: Any) -> tuple[float, float]:
        """The answer's two duties, checked (a Command or a plain pair of floats: no call)."""
        kind = type(cmd)  # a Command, or a plain pair (the built-in slew limit's)
        if (kind is Command or kind is tuple) and len(cmd) == 2:
            pair: tuple = cmd
            a, b = pair[0], pair[1]
            if type(a) is float and type(b) is float:
                left: float = a
                right: float = b
                if not (-1.0 <= left <= 1.0 and -1.0 <= right <= 1.0):
                    check_duties(left, right)
                return left, right
        try:
            l_duty, r_duty = cmd
        except (TypeError, ValueError):
            raise FirmwareFault(
                f"step() must return (left_duty, right_duty), got {cmd!r:.80}"
            ) from None
        check_duties(l_duty, r_duty)
        return l_duty, r_duty

    def _mission_step(self, m: Mission, frame: Any, log: bool) -> tuple[float, float]:
        """:meth:`_step` for the built-in firmware: its members are typed (the flags
        bools, set by its status), read as the compiled object's."""
        duties = self._duties(m.step(frame))
        link = self.link
        done = m.done
        if done is not self.done:
            self.done = done
            link.done = done
        waiting = m.waiting_for_start
        if waiting is not self.waiting:
            self.waiting = waiting
            link.waiting = waiting
        stage = m.stage
        if stage is not self.stage and stage != self.stage:
            link.new_stage(text_member("stage", stage))
            self.stage = link.stage
        if log:
            self.read_log_members()
        if done or waiting:
            link.status = text_member("status", m.status)
            link.reason = text_member("reason", m.reason)
        return duties

    def _step(self, frame: Any, log: bool) -> tuple[float, float]:
        fw = self.fw
        duties = self._duties(self.fw_step(frame))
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
        return duties

    def read_log_members(self) -> None:
        """The firmware's phase and pose estimate, checked, into the link (the usual
        answers checked inline, as ``text_member`` and ``pose_value`` check them)."""
        link = self.link
        m = self.mission
        if self.has_phase:
            phase = m.phase if m is not None else self.fw.phase
            if phase is not self.phase:
                if type(phase) is not str or len(phase) > MAX_TEXT:
                    phase = text_member("phase", phase)
                self.phase = phase
                link.phase = phase
        if self.estimate is not None:
            pose = m.pose_estimate() if m is not None else self.estimate()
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
