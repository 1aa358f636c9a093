"""One simulated run: build the world and the controller, step them, keep the log.

Step order per control tick: read the frame (time, IR, encoders) -> ``controller.step`` ->
apply duties -> log (decimated) -> ``steps_per_tick`` physics steps. The controller only
ever receives frames; truth stays on this side.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from linefollow_sim.controller.frame import Frame, RobotGeometry
from linefollow_sim.controller.mission import (
    EXPLORE,
    EXPLORED,
    FAST,
    FINISHED,
    PHASES,
    RUNNING,
    Mission,
    MissionParams,
)
from linefollow_sim.controller.navigation import HandRuleNavigator, Navigator
from linefollow_sim.floor import Floor, rasterise
from linefollow_sim.maze.model import Maze
from linefollow_sim.robot.params import RobotParams
from linefollow_sim.robot.world import World
from linefollow_sim.sim.runlog import STAGES, RunLog


@dataclass(frozen=True, slots=True)
class SimParams:
    """Time stepping and limits of a run (seconds)."""

    dt_s: float = 0.001  # physics step
    control_period_s: float = 0.002  # 500 Hz control loop, as a 3pi+ line follower runs
    max_time_s: float = 1800.0  # mapping a 60-junction maze takes several minutes
    log_period_s: float = 0.01
    raster_resolution_m: float = 0.001
    off_floor_margin_m: float = 0.05  # beyond the raster by this much: the robot is lost

    def __post_init__(self) -> None:
        for name in (
            "dt_s",
            "control_period_s",
            "max_time_s",
            "log_period_s",
            "raster_resolution_m",
        ):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0")
        if self.control_period_s < self.dt_s:
            raise ValueError("control_period_s must be at least dt_s")


def geometry_for(robot: RobotParams) -> RobotGeometry:
    """The controller's nominal geometry: the datasheet figures of the simulated parts."""
    return RobotGeometry(
        wheel_diameter_m=robot.wheel.diameter_m,
        counts_per_wheel_rev=robot.encoder.counts_per_wheel_rev,
        wheel_base_m=robot.chassis.wheel_base_m,
        sensor_count=robot.ir.count,
        sensor_pitch_m=robot.ir.pitch_m,
        sensor_offset_m=robot.ir.forward_offset_m,
        adc_max=robot.ir.adc_max,
    )


@dataclass
class StageResult:
    """One stage of a run: the exploration, or the fast run after the robot is put back."""

    name: str  # explore | fast
    start_s: float
    sim_time_s: float
    distance_m: float  # true path length of the axle midpoint during the stage
    goal_reached: bool  # the controller stopped with the true axle midpoint in the end zone
    finished: bool  # the controller said it reached the end zone


@dataclass
class RunResult:
    """What a run produced: the log, the simulator's verdict, and the controller's account."""

    status: str  # ok | lost | timeout | wrong_stop | outside_class
    reason: str
    goal_reached: bool  # the exploration found the goal: the true robot entered the end zone
    sim_time_s: float
    wall_time_s: float
    steps: int
    distance_m: float  # true path length of the axle midpoint, whole run
    log: RunLog
    controller: dict[str, object]
    stages: list[StageResult]
    floor: Floor = field(repr=False)

    def stage(self, name: str) -> StageResult | None:
        return next((st for st in self.stages if st.name == name), None)


def simulate(
    maze: Maze,
    robot: RobotParams | None = None,
    mission: MissionParams | None = None,
    navigator: Navigator | None = None,
    seed: int = 0,
    sim: SimParams | None = None,
    floor: Floor | None = None,
    fast_run: bool = True,
) -> RunResult:
    """Run one mission on ``maze`` with one seeded generator for all randomness.

    With ``fast_run``, once the exploration stops in the end zone the robot is put back on
    the start (as in competitions) and the start button is pressed: the fast run follows.
    """
    robot = robot or RobotParams()
    mission = mission or MissionParams()
    sim = sim or SimParams()
    navigator = navigator or HandRuleNavigator()
    wall0 = time.perf_counter()
    rng = np.random.default_rng(seed)
    floor = floor or rasterise(maze, sim.raster_resolution_m)
    start_pose = maze.start_pose()
    world = World(robot, floor, start_pose, rng, sim.dt_s)
    controller = Mission(geometry_for(robot), mission, navigator)
    log = RunLog(PHASES, robot.ir.count)
    phase_index = {p: i for i, p in enumerate(PHASES)}
    stage_index = {st: i for i, st in enumerate(STAGES)}

    steps_per_tick = max(1, round(sim.control_period_s / sim.dt_s))
    ticks_per_log = max(1, round(sim.log_period_s / (steps_per_tick * sim.dt_s)))
    max_ticks = math.ceil(sim.max_time_s / (steps_per_tick * sim.dt_s))
    x_lo, y_lo, x_hi, y_hi = floor.extent_m
    margin = sim.off_floor_margin_m
    status, reason = "timeout", f"no result within {sim.max_time_s:g} s of simulated time"
    stages: list[StageResult] = []
    stage_name, stage_t0, stage_d0 = EXPLORE, 0.0, 0.0
    px, py, _ = world.pose()
    distance = 0.0
    steps = 0
    button = False
    goal_found = False  # the true robot entered the end zone while exploring
    world_advance = world.advance
    for tick in range(max_ticks + 1):
        t = steps * sim.dt_s
        x, y, heading = world.pose()
        distance += math.hypot(x - px, y - py)
        px, py = x, y
        counts = world.encoder_counts()
        ir = world.ir.read(x, y, heading)
        cmd = controller.step(Frame(t, ir, counts[0], counts[1], button))
        button = False
        world.set_duties(cmd.left_duty, cmd.right_duty)
        running = controller.status == RUNNING
        if running and controller.stage != stage_name:
            # The robot moved on by itself (mapping done, it drives back to the start).
            stages.append(
                StageResult(stage_name, stage_t0, t - stage_t0, distance - stage_d0, False, True)
            )
            stage_name, stage_t0, stage_d0 = controller.stage, t, distance
            log.mark(t, f"{stage_name} stage")
        if tick % ticks_per_log == 0 or not running:
            if stage_name == EXPLORE and not goal_found:
                goal_found = maze.in_end_zone(x, y)
            odo = controller.odo  # the robot's belief, logged beside the truth
            log.record(
                t,
                (x, y, heading),
                phase_index[controller.phase],
                (cmd.left_duty, cmd.right_duty),
                counts,
                ir,
                stage_index[controller.stage],
                (odo.x_m, odo.y_m, odo.heading_rad),
            )
        if not running:
            finished = controller.status in (EXPLORED, FINISHED)
            stages.append(
                StageResult(
                    stage_name,
                    stage_t0,
                    t - stage_t0,
                    distance - stage_d0,
                    finished and maze.in_end_zone(x, y),
                    finished,
                )
            )
            if not (controller.status == EXPLORED and fast_run):
                break
            # Put the robot back on the start, at rest, and press the start button.
            world.place(start_pose)
            px, py, _ = start_pose
            stage_name, stage_t0, stage_d0 = FAST, t, distance
            log.mark(t, "placed on the start")
            button = True
        elif not (x_lo - margin < x < x_hi + margin and y_lo - margin < y < y_hi + margin):
            status, reason = "lost", "the robot left the floor"
            break
        if tick == max_ticks:
            break
        world_advance(steps_per_tick)
        steps += steps_per_tick
    log.finish()

    last = stages[-1] if stages else None
    if last is not None and last.finished and (last.name == FAST or not fast_run):
        # The run's last stage ended where the controller said: was it the end zone?
        if last.goal_reached:
            status, reason = "ok", ""
        else:
            status, reason = "wrong_stop", f"the {last.name} stage stopped outside the end zone"
    elif controller.status not in (RUNNING, EXPLORED, FINISHED):
        status, reason = controller.status, controller.reason
    return RunResult(
        status=status,
        reason=reason,
        goal_reached=goal_found,
        sim_time_s=steps * sim.dt_s,
        wall_time_s=time.perf_counter() - wall0,
        steps=steps,
        distance_m=distance,
        log=log,
        controller=controller.report(),
        stages=stages,
        floor=floor,
    )
