"""The loop's glue per tick: what the firmware sees stays the contract's, made cheaper."""

from __future__ import annotations

from linefollow_sim.controller.contract import Command, Frame, RobotGeometry
from linefollow_sim.controller.mission import Mission, MissionParams
from linefollow_sim.controller.vocab import EXPLORED, FINISHED, LOST, RUNNING
from linefollow_sim.sim.link.base import Link
from linefollow_sim.sim.link.inprocess import InProcessLink


def test_the_missions_flags_are_plain_attributes_that_follow_its_status():
    m = Mission(RobotGeometry(), MissionParams())
    flags = vars(m)  # instance attributes: the loop reads them without a property's call
    assert (flags["done"], flags["waiting_for_start"]) == (False, False)
    for status, done, waiting in (
        (EXPLORED, False, True),
        (RUNNING, False, False),
        (LOST, True, False),
        (FINISHED, True, False),
    ):
        m.status = status
        assert (m.status, m.done, m.waiting_for_start) == (status, done, waiting)
    m.fail("gone", LOST)
    assert m.done and not m.waiting_for_start and m.reason == "gone"


class _Keeper:
    """A firmware that keeps every frame it is given (the contract lets it)."""

    done = False

    def __init__(self) -> None:
        self.frames: list[Frame] = []

    def step(self, frame: Frame) -> Command:
        self.frames.append(frame)
        return Command(0.25, -0.5)


def test_the_in_process_link_hands_the_loops_frame_over_and_the_old_call_still_works():
    fw = _Keeper()
    link = InProcessLink(fw, "keeper")
    first = Frame(0.002, (1, 2, 3), 4, 5, True)
    assert link.step_frame(first, False) == (0.25, -0.5)
    assert link.step(0.004, (6, 7, 8), 9, 10, False, True) == (0.25, -0.5)
    assert fw.frames[0] is first
    assert fw.frames[1] == Frame(0.004, (6, 7, 8), 9, 10, False)
    assert type(fw.frames[1]) is Frame


def test_a_link_with_only_step_answers_step_frame_by_it():
    class Echo(Link):
        def step(self, t_s, ir, left, right, button, log):  # type: ignore[override]
            self.seen = (t_s, ir, left, right, button, log)
            return 0.0, 0.0

    link = Echo()
    assert link.step_frame(Frame(1.0, (2,), 3, 4, False), True) == (0.0, 0.0)
    assert link.seen == (1.0, (2,), 3, 4, False, True)
