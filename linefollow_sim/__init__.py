"""linefollow-sim: a 2D physics simulator of differential-drive line-maze robots.

Data flows one way: maze file -> Maze -> Floor raster -> World (pymunk, sensors) ->
firmware (frames in, wheel commands out) -> RunLog -> report and renders.

The public API (imported lazily, so ``import linefollow_sim`` stays cheap)::

    from linefollow_sim import FirmwareSpec, RunSpec, load_maze, simulate

    spec = RunSpec(load_maze("mazes/corners.toml"), firmware=FirmwareSpec("my_fw.py:MyFirmware"))
    result = simulate(spec)          # a RunResult: status, stages, log, firmware report
    report = build_report(result)    # the report.json dictionary
    write_outputs(result, "out", html=True)  # report.json, run.png, run.html (as the CLI)
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

from linefollow_sim import controller_build as _controller_build

__version__ = "0.2.0"

# The controller's compiled build or its source (see linefollow_sim.controller_build).
_controller_build.install()

_API = {
    "load_maze": "linefollow_sim.track.formats",
    "Maze": "linefollow_sim.track.model",
    "RunSpec": "linefollow_sim.spec",
    "FirmwareSpec": "linefollow_sim.spec",
    "SimParams": "linefollow_sim.spec",
    "simulate": "linefollow_sim.sim.loop",
    "RunResult": "linefollow_sim.sim.loop",
    "StageResult": "linefollow_sim.sim.loop",
    "build_report": "linefollow_sim.evaluation.report",
    "write_outputs": "linefollow_sim.render.outputs",
    "RobotParams": "linefollow_sim.robot.params",
    "load_robot_params": "linefollow_sim.robot.params",
    "MissionParams": "linefollow_sim.controller.mission.params",
    "Mission": "linefollow_sim.controller.mission.mission",
    "RobotGeometry": "linefollow_sim.controller.contract",
    "Frame": "linefollow_sim.controller.contract",
    "Command": "linefollow_sim.controller.contract",
    "check_controller": "linefollow_sim.controller.check",
    "InputError": "linefollow_sim.errors",
}

__all__ = sorted(_API) + ["__version__"]


def __getattr__(name: str) -> Any:
    module = _API.get(name)
    if module is None:
        raise AttributeError(f"module 'linefollow_sim' has no attribute {name!r}")
    value = getattr(import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return __all__
