"""What the loop knows of a firmware: a link, in process or across a process wall.

Both links (:mod:`.inprocess`, :mod:`.process`) have the same face: :meth:`Link.step`
(or :meth:`Link.step_frame`, the same with the readings as one Frame) turns one tick's
readings into two checked duties and refreshes ``done``, ``waiting``, ``stage`` (and on
log ticks ``phase`` and ``pose``); :meth:`Link.finish` returns the
firmware's checked report; :meth:`Link.close` lets it go. Whatever the firmware does
wrong ends its own run with a :class:`FirmwareFault` (a status and a reason), never the
simulator.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from linefollow_sim.controller.contract import Frame
from linefollow_sim.controller.vocab import FIRMWARE_ERROR, RUNNING

if TYPE_CHECKING:
    from linefollow_sim.sim.link.instep import LinkTick

NO_ESTIMATE = (math.nan, math.nan, math.nan)
# Each stage change is a stage result and a log mark, and progress for the stall watch:
# bounded, so a firmware flipping its stage every tick cannot run the clock out on memory.
MAX_STAGE_CHANGES = 1000


class FirmwareFault(Exception):
    """The firmware ended its run: ``status`` (firmware_error, firmware_timeout) and why."""

    def __init__(self, message: str, status: str = FIRMWARE_ERROR, detail: str = "") -> None:
        super().__init__(message)
        self.status = status
        self.detail = detail  # a traceback or the process's last words, for the report


def check_duties(left: Any, right: Any) -> tuple[float, float]:
    """Two numbers within -1..1 (NaN fails), or a FirmwareFault saying which is wrong."""
    for name, v in (("left_duty", left), ("right_duty", right)):
        if isinstance(v, bool) or not isinstance(v, int | float):
            raise FirmwareFault(f"step() returned {name} = {v!r:.80}, not a number")
        if not -1.0 <= v <= 1.0:
            raise FirmwareFault(f"step() returned {name} = {v!r}, outside -1..1")
    return left, right


class Link:
    """The state the loop reads after each :meth:`step` (see the module docstring)."""

    transport = ""  # in-process | process
    name = "firmware"
    done = False
    waiting = False
    stage = ""
    phase = "run"
    status = RUNNING
    reason = ""
    pose: tuple[float, float, float] = NO_ESTIMATE
    has_stage = False
    stage_changes = 0

    def new_stage(self, stage: str) -> None:
        """Take ``stage`` (checked, different from the current one) as the stage."""
        self.stage_changes += 1
        if self.stage_changes > MAX_STAGE_CHANGES:
            raise FirmwareFault(
                f"the firmware changed its stage more than {MAX_STAGE_CHANGES} times"
            )
        self.stage = stage

    def step(
        self, t_s: float, ir: tuple[int, ...], left: int, right: int, button: bool, log: bool
    ) -> tuple[float, float]:
        raise NotImplementedError

    def step_frame(self, frame: Frame, log: bool) -> tuple[float, float]:
        """:meth:`step` with the tick's inputs as one
        :class:`~linefollow_sim.controller.contract.Frame` (the loop's call; the in-process
        link hands it to the firmware as it is)."""
        t_s, ir, left, right, button = frame
        return self.step(t_s, ir, left, right, button, log)

    def ticker(self) -> LinkTick:
        """What the loop steps each tick: :meth:`step_frame`, with the members it reads
        every tick (``done``, ``waiting``, ``has_stage``, ``stage``) as a compiled object's
        (:mod:`.instep`)."""
        from linefollow_sim.sim.link.instep import LinkTick

        return LinkTick(self)

    def refresh(self) -> None:
        """Read ``phase`` and the pose estimate now (a stage ended off a log tick)."""

    def finish(self) -> dict[str, Any]:
        """The firmware's report, checked ({} when it has none)."""
        return {}

    def close(self) -> None:
        """Let the firmware go (a process is ended, whatever it is doing)."""

    def output(self) -> tuple[int, str] | None:
        """What a firmware in its own process wrote to its standard error (its ``print``):
        (bytes in all, the last ``STDERR_KEEP`` of them as text); None in-process, where
        it printed straight to the simulator's own streams."""
        return None

    def points_mapped(self) -> int | None:
        """For a progress line: the built-in mapping's point count (None elsewhere)."""
        return None
