"""The loop's glue per tick: what the firmware sees stays the contract's, made cheaper."""

from __future__ import annotations

import inspect

from linefollow_sim.controller.contract import Command, Frame, RobotGeometry
from linefollow_sim.controller.mission import Mission, MissionParams
from linefollow_sim.controller.vocab import EXPLORED, FINISHED, LOST, RUNNING
from linefollow_sim.sim.link.base import Link
from linefollow_sim.sim.link.inprocess import InProcessLink


def test_the_missions_flags_are_plain_attributes_that_follow_its_status():
    m = Mission(RobotGeometry(), MissionParams())
    # Attributes, not properties: the loop reads them without a property's call (the
    # source's are in the instance's dict; the compiled build's are its native slots).
    for name in ("done", "waiting_for_start"):
        assert not isinstance(inspect.getattr_static(type(m), name, None), property), name
    flags = (
        vars(m)
        if hasattr(m, "__dict__")
        else {k: getattr(m, k) for k in ("done", "waiting_for_start")}
    )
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


class _Wander:
    """Drives straight, then curves, in turns: off the line and back, several times."""

    done = False

    def __init__(self) -> None:
        self.k = 0

    def step(self, frame: Frame) -> Command:
        self.k += 1
        return Command(0.5, 0.3 if (self.k // 300) % 2 else 0.5)


def test_the_loop_hands_the_off_line_meter_what_it_would_see_every_tick(monkeypatch):
    # The loop skips the meter on on-line ticks; a grid of no rows makes every tick look
    # off the line, so the meter is then fed every tick, as before the skip.
    from pathlib import Path

    from linefollow_sim.sim.loop import simulate
    from linefollow_sim.sim.offline import OffLineMeter
    from linefollow_sim.spec import RunSpec, SimParams
    from linefollow_sim.track import load_maze

    maze = load_maze(Path(__file__).resolve().parent.parent / "mazes" / "corners.toml")
    spec = RunSpec(maze, sim=SimParams(max_time_s=6.0))
    skipped = simulate(spec, wrap=lambda fw: _Wander()).off_line
    grid = OffLineMeter.grid
    monkeypatch.setattr(OffLineMeter, "grid", lambda self: (b"", 0, 0, *grid(self)[3:]))
    every_tick = simulate(spec, wrap=lambda fw: _Wander()).off_line
    assert skipped == every_tick
    assert skipped is not None and skipped["spells"] >= 2 and skipped["distance_cm"] > 0


def test_the_run_log_keeps_every_row_across_its_chunks_and_can_finish_twice():
    import numpy as np

    from linefollow_sim.sim import runlog
    from linefollow_sim.sim.runlog import RunLog

    n = 2 * runlog.CHUNK_ROWS + 5  # two whole chunks and a part
    log = RunLog(3)
    for i in range(n):
        log.record(
            i * 0.01,
            (i + 0.1, i + 0.2, i + 0.3),
            "follow" if i % 2 else "turn",
            (0.5, -0.25 * (i % 3)),
            (i, -i),
            (i % 7, 8, 9),
            "explore",
            (float("nan"), 1.0, 2.0),
            (0.125, i / 3),
        )
    assert len(log) == n
    log.finish()
    for _ in range(2):  # finish() again changes nothing
        assert log.t_s.tolist() == [i * 0.01 for i in range(n)]
        assert log.heading_rad.tolist() == [i + 0.3 for i in range(n)]
        assert log.right_current_a.tolist() == [i / 3 for i in range(n)]
        assert np.isnan(log.est_x_m).all() and (log.est_heading_rad == 2.0).all()
        assert log.right_counts.tolist() == [-i for i in range(n)]
        assert [log.phase_name(i) for i in (0, 1, n - 1)] == ["turn", "follow", "turn"]
        assert log.ir_raw.shape == (n, 3) and log.ir_raw[13].tolist() == [6, 8, 9]
        assert log.right_duty.dtype == np.float64 and log.stage.dtype == np.int64
        log.finish()
