"""One simulated run: build the world and the firmware from a spec, step them, keep the log.

Step order per control tick: read the frame (time, IR, encoders) -> the firmware's link
``step`` (in process, or across the process wall) -> check and apply the duties -> log
(decimated) -> ``steps_per_tick`` physics steps. The firmware only ever receives frames
and its nominal geometry; truth stays on this side.

The loop knows the firmware only through its link (:mod:`linefollow_sim.sim.link`):
the duties, ``done``, ``waiting``, ``stage``, ``phase``, ``status``/``reason``, the pose
estimate and the report, every one checked. A stage ends when the firmware is done or
waits for the start; the simulator grades where the robot stopped. Whatever the firmware
does wrong ends its own run (``firmware_error``, ``firmware_timeout``), with a result.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from linefollow_sim.controller.vocab import (
    EXPLORE,
    EXPLORED,
    FAST,
    FINISHED,
    LOST,
    OK,
    RUNNING,
    STUCK,
    TIMEOUT,
    WRONG_STOP,
)
from linefollow_sim.robot.world import World
from linefollow_sim.sim.firmware import open_link, wrap_link
from linefollow_sim.sim.link.base import FirmwareFault, Link
from linefollow_sim.sim.link.instep import LinkTick
from linefollow_sim.sim.runlog import RunLog
from linefollow_sim.sim.watchdog import CHECK_EVERY, StallWatch
from linefollow_sim.spec import RunSpec
from linefollow_sim.track.raster import Floor, rasterise, sensor_floor

# Firmware statuses that are not failures (the run is then graded by where it stopped).
_NOT_FAILURES = (RUNNING, EXPLORED, FINISHED, "", "ok", "done")
PROGRESS_TICKS = 250  # half a simulated second at 500 Hz


@dataclass
class StageResult:
    """One stage of a run: the exploration, the drive back, or the fast run."""

    name: str  # explore | return | fast (or the firmware's own stage names)
    start_s: float
    sim_time_s: float
    distance_m: float  # true path length of the axle midpoint during the stage
    goal_reached: bool  # the true axle midpoint entered the end zone during the stage
    stopped_in_end_zone: bool  # the firmware ended the stage with the axle in the end zone
    finished: bool  # the firmware ended the stage itself (not a failure, not the clock)


@dataclass
class RunResult:
    """What a run produced: the log, the simulator's verdict, and the firmware's account."""

    spec: RunSpec
    status: str  # ok | lost | timeout | wrong_stop | firmware_error | firmware_timeout | ...
    reason: str
    goal_reached: bool  # before the fast run, the true robot entered the end zone
    sim_time_s: float
    wall_time_s: float
    steps: int
    distance_m: float  # true path length of the axle midpoint, whole run
    log: RunLog
    firmware: dict[str, Any]  # the firmware's report() ({} if it has none)
    firmware_name: str
    stages: list[StageResult]
    # The floor raster, or None where the run let it go (see _Run): then :attr:`floor`
    # draws it again, for the renders only.
    kept_floor: Floor | None = field(repr=False)
    truth: dict[str, Any] = field(default_factory=dict)  # the simulated robot's true figures
    error: str = ""  # firmware_error: the traceback or the broken rule
    tick_core: str = "python"  # which tick core ran the world: python | compiled
    end_pose: tuple[float, float, float] = (0.0, 0.0, 0.0)  # true (x_m, y_m, heading_rad)
    end_stage: str = ""  # the stage the run ended in
    race: dict[str, Any] | None = None  # a race track: laps, lap times, off-track time
    transport: str = ""  # how the firmware ran: in-process | process
    off_line: dict[str, Any] | None = None  # time and distance off the line (sim/offline.py)
    stop_box: dict[str, Any] | None = None  # a contest floor: the chassis against the stop box
    # A firmware in its own process: (bytes it wrote to standard error, their tail)
    firmware_output: tuple[int, str] | None = None

    def stage(self, name: str) -> StageResult | None:
        return next((st for st in self.stages if st.name == name), None)

    @property
    def floor(self) -> Floor:
        """The floor the run was on (the same raster, drawn again if it was let go)."""
        if self.kept_floor is None:
            sim = self.spec.sim
            self.kept_floor = rasterise(
                self.spec.maze, sim.raster_resolution_m, max_mb=sim.max_raster_mb
            )
        return self.kept_floor


def _check_start_pose(maze: Any, floor: Floor) -> None:
    """A start off the line or heading across it is bad input, named before any tick."""
    from linefollow_sim.errors import MazeFormatError
    from linefollow_sim.track.start_check import check_start

    start = check_start(maze, floor)
    if not start.ok:
        x, y, _ = maze.start_pose()
        raise MazeFormatError(
            f"{maze.source}: 'start' ({x * 100:g}, {y * 100:g}) cm: {start.text()}"
        )


class _Run:
    """The state of one run between its ticks (see :func:`simulate`)."""

    def __init__(self, spec: RunSpec, floor: Floor | None) -> None:
        maze, sim = spec.maze, spec.sim
        self.spec = spec
        self.wall0 = time.perf_counter()
        rng = np.random.default_rng(spec.seed)
        # A graph maze's floor built here, with no race judge to read its coverage: the
        # sensors' blur alone is made (sensor_floor), and RunResult.floor draws the
        # coverage again if a render asks for it.
        release = floor is None and maze.image is None and maze.graph_known and not maze.laps
        if release:
            self.floor: Floor | None = sensor_floor(
                maze,
                spec.robot.ir.footprint_sigma_m,
                sim.raster_resolution_m,
                max_mb=sim.max_raster_mb,
            )
        else:
            self.floor = floor or rasterise(maze, sim.raster_resolution_m, max_mb=sim.max_raster_mb)
        if not maze.graph_known:  # a track whose file states its start pose: on the line?
            _check_start_pose(maze, self.floor)
        self.start_pose = sim.placed(maze.start_pose())
        self.steps_per_tick = max(1, round(sim.control_period_s / sim.dt_s))
        self.tick_s = self.steps_per_tick * sim.dt_s
        self.world = World(
            spec.robot, self.floor, self.start_pose, rng, sim.dt_s, control_period_s=self.tick_s
        )
        self.log = RunLog(spec.robot.ir.count)
        self.status, self.reason = (
            TIMEOUT,
            f"no result within {sim.max_time_s:g} s of simulated time",
        )
        self.error = ""
        self.stages: list[StageResult] = []
        self.stage_name, self.stage_t0, self.stage_d0 = EXPLORE, 0.0, 0.0
        self.distance = 0.0
        self.steps = 0
        self.goal_found = False  # the true robot entered the end zone before the fast run
        self.entered = False  # ... during the current stage
        self.placed_once = False
        self.ended = False  # the firmware ended the run itself
        self.race_over = False
        self.extent_m = self.floor.extent_m
        self.watch = StallWatch(
            self.extent_m, sim.stall_s, len(maze.points) if maze.graph_known else None
        )
        from linefollow_sim.sim.offline import make_meter

        self.offline, self.outline = make_meter(maze, self.floor, self.tick_s, self.world)
        self.stop_box: dict[str, Any] | None = None
        self.judge = None
        if maze.laps:
            from linefollow_sim.sim.race import RaceJudge

            self.judge = RaceJudge(
                maze, self.floor, self.world.ir.sensor_offsets(), self.tick_s, spec.robot
            )
        if release:
            self.floor = None  # the blur is the sensors' now; nothing else reads the floor

    def end_stage(self, t: float, goal_reached: bool, stopped: bool, finished: bool) -> None:
        self.stages.append(
            StageResult(
                self.stage_name,
                self.stage_t0,
                t - self.stage_t0,
                self.distance - self.stage_d0,
                goal_reached,
                stopped,
                finished,
            )
        )

    def drive(self, link: Link, progress: Callable[[float, str, Any], None] | None) -> None:
        """Tick until the firmware ends the run, the race is over, the robot leaves the
        floor or the clock runs out (a FirmwareFault propagates). One function on purpose:
        what runs every tick stays inline (a call a tick costs; docs/performance.md), and
        what runs rarely (the watchdog, a new stage) is a method of its own."""
        sim, world, log, maze = self.spec.sim, self.world, self.log, self.spec.maze
        ticks_per_log = max(1, round(sim.log_period_s / self.tick_s))
        max_ticks = math.ceil(sim.max_time_s / self.tick_s)
        x_lo, y_lo, x_hi, y_hi = self.extent_m
        margin = sim.off_floor_margin_m
        zx0, zy0, zx1, zy1 = maze.end_zone_box_m()
        px, py, _ = world.pose()
        drive_sense, judge, dt = world.drive_sense, self.judge, sim.dt_s
        off_line, hypot = self.offline.tick, math.hypot
        # The link's tick, a compiled object: its step called and its members read
        # natively (an interpreted link's members are a dictionary look-up each).
        ticker: LinkTick = link.ticker()
        n_steps = self.steps_per_tick
        # The log rows' motor currents computed here where the world allows (its
        # motor_currents_a's arithmetic, without its call): the terms, or None.
        terms = world.current_terms()
        stall_a, nl_left, nl_right = 0.0, 1.0, 1.0  # (floats: the row's arithmetic in doubles)
        wheels: Any = None
        if terms is not None:
            stall_a, nl_left, nl_right, wheels = terms
        # The off-line meter's grid, read here: an on-line tick (nearly all of them) is not
        # handed to the meter, but the last one is, before the next off-line tick.
        near, n_rows, n_cols, ox0, oy1, per_m = self.offline.grid()
        on_t = on_x = on_y = 0.0
        pending = False
        self._laps = 0  # laps the judge had counted at the last check
        button = placed = False  # placed: the next stage's name comes with the next tick
        # One call a tick reads the robot and makes the firmware's Frame (t_s, ir_raw,
        # left_counts, right_counts, button), and the next advances the world and reads it
        # again: the tick core's own two, in one, where it is compiled.
        x, y, heading, frame = world.sense_frame(self.steps * dt, button)
        for tick in range(max_ticks + 1):
            t = frame[0]
            self.distance += hypot(x - px, y - py)
            px, py = x, y
            fr, fc = (oy1 - y) * per_m, (x - ox0) * per_m  # OffLineMeter.on_line
            if fr >= 0.0 and fc >= 0.0:
                r, c = int(fr), int(fc)
                on = r < n_rows and c < n_cols and near[r * n_cols + c] != 0
            else:
                on = False
            if on:
                on_t, on_x, on_y, pending = t, x, y, True
            else:
                if pending:
                    off_line(on_t, on_x, on_y)
                    pending = False
                if off_line(t, x, y):  # off the line longer than the track allows
                    self.status, self.reason = "off_line", self.offline.reason()
                    return
            if judge is not None and judge.tick(t, x, y, heading):
                # The official stops the race after the last lap: a finish, not a failure.
                self.end_stage(t, self.entered, True, True)
                self.race_over = True
                return
            if tick % CHECK_EVERY == 0 and self._stuck(link, t, x, y):
                return
            logged = tick % ticks_per_log == 0
            left, right = ticker.step(frame, logged)
            button = False
            running = not (ticker.done or ticker.waiting)
            has_stage = ticker.has_stage
            now_stage = ticker.stage if has_stage else self.stage_name
            if placed:
                placed = False
                self.stage_name = now_stage if has_stage else FAST
            if not self.entered and zx0 <= x <= zx1 and zy0 <= y <= zy1:
                self.entered = True
                self.goal_found = self.goal_found or not self.placed_once
            if running and now_stage != self.stage_name:
                self._next_stage(t, now_stage)
            if logged or not running:
                if not logged:
                    link.refresh()
                if wheels is not None:
                    speeds: tuple[float, float, float, float] = wheels()  # (typed: no iterator)
                    w_left, w_right = speeds[0], speeds[2]
                    currents = (
                        stall_a * (left - w_left / nl_left),
                        stall_a * (right - w_right / nl_right),
                    )
                else:
                    currents = world.motor_currents_a(left, right)
                log.record(
                    t,
                    (x, y, heading),
                    link.phase,
                    (left, right),
                    (frame[2], frame[3]),
                    frame[1],
                    self.stage_name,
                    link.pose,
                    currents,
                )
            if not running:
                if not self._stage_over(link, t, x, y):
                    return
                placed = button = True
                px, py, _ = self.start_pose
            elif not (x_lo - margin < x < x_hi + margin and y_lo - margin < y < y_hi + margin):
                self.status, self.reason = LOST, "the robot left the floor"
                return
            if tick == max_ticks:
                return
            if progress is not None and tick % PROGRESS_TICKS == 0:
                progress(t, self.stage_name, link)
            self.steps += n_steps
            x, y, heading, frame = drive_sense(n_steps, left, right, self.steps * dt, button)

    def _stuck(self, link: Link, t: float, x: float, y: float) -> bool:
        """The watchdog's checks, every CHECK_EVERY ticks: a new lap counts as progress;
        no new ground for too long, or a map past its bound, ends the run stuck."""
        judge, watch = self.judge, self.watch
        if judge is not None and len(judge.crossings) != self._laps:
            self._laps = len(judge.crossings)
            watch.progress(t)
        if watch.stalled(t, x, y):
            self.status, self.reason = STUCK, watch.reason(self.stage_name)
            return True
        lost_map = watch.too_many_points(link.points_mapped())
        if lost_map:
            self.status, self.reason = STUCK, lost_map
            return True
        return False

    def _next_stage(self, t: float, stage: str) -> None:
        """The firmware moved on by itself (e.g. mapping done, it drives back)."""
        self.end_stage(t, self.entered, False, True)
        self.stage_name, self.stage_t0, self.stage_d0 = stage, t, self.distance
        self.entered = False
        self.watch.progress(t)
        self.log.mark(t, f"{self.stage_name} stage")

    def _stage_over(self, link: Link, t: float, x: float, y: float) -> bool:
        """The firmware stopped: end the stage; True when the robot is put back on the start
        (at rest, the button pressed next tick) for the fast run."""
        finished = link.waiting or link.status in _NOT_FAILURES
        in_zone = self.spec.maze.in_end_zone(x, y)
        self.end_stage(t, self.entered, finished and in_zone, finished)
        if not (link.waiting and self.spec.sim.fast_run):
            self.ended = True
            return False
        self.world.place(self.start_pose)
        self.stage_name, self.stage_t0, self.stage_d0 = FAST, t, self.distance
        self.entered = False
        self.placed_once = True
        self.watch.progress(t)
        self.log.mark(t, "placed on the start")
        return True

    def verdict(self, link: Link | None) -> None:
        """The run's status and reason, once it is over (the firmware's fault is set)."""
        if self.error:
            return
        if self.race_over:
            self.status, self.reason = OK, ""
        elif self.ended and link is not None:
            last = self.stages[-1]
            if not last.finished:  # it stopped because it failed, and says why
                self.status, self.reason = link.status, link.reason
            elif last.stopped_in_end_zone:
                self.status, self.reason = OK, ""
            else:
                self.status = WRONG_STOP
                self.reason = f"the {last.name} stage stopped outside the end zone"
            if self.spec.maze.stop_box is not None and last.finished:
                from linefollow_sim.sim.offline import judge_stop

                self.status, self.reason, self.stop_box = judge_stop(
                    self.spec.maze.stop_box, self.world, self.outline, last.name
                )

    def fault(self, exc: FirmwareFault) -> None:
        self.status, self.reason = exc.status, str(exc).splitlines()[0]
        self.error = str(exc) + ("\n" + exc.detail if exc.detail else "")


def simulate(
    spec: RunSpec,
    floor: Floor | None = None,
    wrap: Callable[[Any], Any] | None = None,
    progress: Callable[[float, str, Any], None] | None = None,
) -> RunResult:
    """Run ``spec``: one seeded generator for all randomness, the firmware by contract.

    ``floor`` may pass a raster of ``spec.maze`` built before (batch runs reuse it).
    ``wrap``, if given, is applied to an in-process firmware once it is built, and the run
    drives what it returns (e.g. a :class:`~linefollow_sim.sim.recording.FrameRecorder`).
    ``progress``, if given, is called every ``PROGRESS_TICKS`` control ticks with the
    simulated time, the stage and the firmware's link (for a display).
    With ``spec.sim.fast_run``, once the firmware waits for the start (the exploration
    stopped in the end zone) the robot is put back on the start, as in competitions, and
    the start button pressed: the fast run follows.
    A firmware that fails, hangs or breaks the contract ends its run with a status; the
    result (and its report) always comes back.
    """
    run = _Run(spec, floor)
    link: Link | None = None
    report: dict[str, Any] = {}
    output = None
    try:
        link = open_link(spec.firmware, spec.firmware_geometry(), run.tick_s)
        if wrap is not None:
            link = wrap_link(link, wrap)
        run.drive(link, progress)
        report = link.finish()
    except FirmwareFault as exc:
        run.fault(exc)
    finally:
        if link is not None:
            link.close()
            output = link.output()
    run.log.finish()
    run.verdict(link)
    world = run.world
    return RunResult(
        spec=spec,
        status=run.status,
        reason=run.reason,
        goal_reached=run.goal_found,
        sim_time_s=run.steps * spec.sim.dt_s,
        wall_time_s=time.perf_counter() - run.wall0,
        steps=run.steps,
        distance_m=run.distance,
        log=run.log,
        firmware=report,
        firmware_name=link.name if link is not None else "firmware",
        stages=run.stages,
        kept_floor=run.floor,
        truth=world.truth(),
        error=run.error,
        tick_core=world.core,
        end_pose=world.pose(),
        end_stage=run.stage_name,
        race=run.judge.report() if run.judge is not None else None,
        transport="in-process" if spec.firmware.runs_in_process else "process",
        off_line=run.offline.report(),
        stop_box=run.stop_box,
        firmware_output=output,
    )
