"""The loop's view of a link (sim/link/instep.py): what it steps and reads each tick is
the link's own answer and members, whichever link it is."""

from __future__ import annotations

import pytest

from linefollow_sim.controller.contract import Frame, RobotGeometry
from linefollow_sim.controller.mission import Mission, MissionParams
from linefollow_sim.sim.link.base import FirmwareFault, Link
from linefollow_sim.sim.link.inprocess import InProcessLink
from linefollow_sim.sim.link.instep import InProcessStep, LinkTick
from linefollow_sim.sim.recording import FrameRecorder


class _Scripted(Link):
    """A link (as a process link is: not in process) whose members change as it steps."""

    def __init__(self) -> None:
        self.n = 0

    def step(self, t_s, ir, left, right, button, log):  # type: ignore[no-untyped-def,override]
        self.n += 1
        if self.n == 2:
            self.has_stage = True
            self.new_stage("return")
        if self.n == 3:
            self.waiting = True
        if self.n == 4:
            self.done = True
        return 0.25, -0.5


def test_a_links_tick_copies_its_members_after_each_step() -> None:
    link = _Scripted()
    tick = link.ticker()
    assert type(tick) is LinkTick
    frame = Frame(0.002, (1, 2, 3), 0, 0, False)
    seen = []
    for _ in range(4):
        duties = tick.step(frame, False)
        seen.append((duties, tick.has_stage, tick.stage, tick.waiting, tick.done))
    assert seen == [
        ((0.25, -0.5), False, "", False, False),
        ((0.25, -0.5), True, "return", False, False),
        ((0.25, -0.5), True, "return", True, False),
        ((0.25, -0.5), True, "return", True, True),
    ]


def _frames(n: int) -> list[Frame]:
    # A sweep's readings: the array passes over a line and back.
    out = []
    for k in range(n):
        pos = (k // 5) % 16
        ir = tuple(900 if abs(i * 2 - pos) < 2 else 120 for i in range(8))
        out.append(Frame(0.002 * (k + 1), ir, k // 3, k // 4, False))
    return out


def test_the_built_in_firmware_is_stepped_natively_with_the_same_answers() -> None:
    geometry, params = RobotGeometry(), MissionParams()
    native = InProcessLink(Mission(geometry, params), "mission")
    # The same firmware behind a recorder (its members forwarded): stepped as any is.
    generic = InProcessLink(FrameRecorder(Mission(geometry, params)), "recorded")
    a, b = native.ticker(), generic.ticker()
    assert isinstance(a, InProcessStep) and a.mission is not None
    assert isinstance(b, InProcessStep) and b.mission is None
    for k, frame in enumerate(_frames(600)):
        log = k % 5 == 0
        assert a.step(frame, log) == b.step(frame, log)
        assert (a.done, a.waiting, a.stage) == (b.done, b.waiting, b.stage)
        assert (native.phase, native.pose, native.status) == (
            generic.phase,
            generic.pose,
            generic.status,
        )


@pytest.mark.parametrize(
    ("answer", "why"),
    [((2.0, 0.0), "outside -1..1"), ((0.5, float("nan")), "outside -1..1"), (3, "must return")],
)
def test_a_bad_answer_ends_the_run(answer: object, why: str) -> None:
    class Wrong:
        done = False

        def step(self, frame):  # type: ignore[no-untyped-def]
            return answer

    tick = InProcessLink(Wrong(), "wrong").ticker()
    with pytest.raises(FirmwareFault, match=why):
        tick.step(Frame(0.002, (0,) * 8, 0, 0, False), False)
