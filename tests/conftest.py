"""Shared fixtures: paths to the bundled mazes and a helper to write maze files."""

from __future__ import annotations

import importlib.util
import sys
import textwrap
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parent.parent
MAZES = ROOT / "mazes"


@pytest.fixture
def write_maze(tmp_path: Path):
    """Write TOML text (dedented) to a file in tmp_path and return its path."""

    def _write(text: str, name: str = "maze.toml") -> Path:
        path = tmp_path / name
        path.write_text(textwrap.dedent(text))
        return path

    return _write


def builtin_spec(maze, seed: int = 0, robot=None, **mission):
    """A RunSpec of the built-in firmware with some MissionParams fields set."""
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.robot.params import RobotParams
    from linefollow_sim.spec import FirmwareSpec, RunSpec

    return RunSpec(
        maze,
        robot=robot or RobotParams(),
        firmware=FirmwareSpec("builtin", MissionParams(**mission)),
        seed=seed,
    )


def run_builtin(maze, seed: int = 0, robot=None, **mission):
    """Simulate the built-in firmware (see builtin_spec)."""
    from linefollow_sim.sim.loop import simulate

    return simulate(builtin_spec(maze, seed, robot, **mission))


def report_builtin(maze, seed: int = 0, robot=None, **mission) -> dict:
    """The report of a built-in firmware run (see builtin_spec)."""
    from linefollow_sim.evaluation.report import build_report

    return build_report(run_builtin(maze, seed, robot, **mission))


def exact_robot(**tables):
    """A robot built exactly to its nominal figures (no manufacturing spread)."""
    from linefollow_sim.robot.params import RobotParams, ToleranceParams

    zero = ToleranceParams(
        wheel_diameter_sd=0.0,
        wheel_diameter_common_sd=0.0,
        wheel_base_sd_m=0.0,
        sensor_pitch_sd=0.0,
        sensor_offset_sd_m=0.0,
        sensor_lateral_sd_m=0.0,
    )
    return RobotParams(tolerance=zero, **tables)


def ideal_robot(**tables):
    """robots/ideal.toml: the default robot with an ideal drivetrain (no gearbox friction
    or backlash, exact encoder edges, the slip-velocity tyre, no rolling resistance), the
    default robot before issue 23. For tests about that ideal physics (each says why)."""
    import dataclasses

    from linefollow_sim.robot.params import load_robot_params

    return dataclasses.replace(load_robot_params(ROOT / "robots" / "ideal.toml"), **tables)


def nominal_truth(robot=None):
    """The true figures of an exact robot: its nominal ones."""
    import numpy as np

    from linefollow_sim.robot.params import RobotTruth

    return RobotTruth.draw(robot or exact_robot(), np.random.default_rng(0))


def load_script(path: Path, name: str) -> ModuleType:
    """A script or example that is not a package module, imported from its file (and kept
    in sys.modules under ``name``, for the classes it defines to be found again)."""
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot load {path}")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def driven_map(names: list, order: list, xy: dict, plan: list) -> tuple:
    """A robot's map (``mapping`` as the report holds it, ids by position in ``names``,
    coordinates from ``xy`` in cm) driven through the points ``order``, and the grading
    events that name them: for grade_map."""
    ids = [names.index(n) for n in order]
    adjacency: dict = {}
    for a, b in zip(ids, ids[1:]):
        adjacency.setdefault(str(a), []).append(b)
        adjacency.setdefault(str(b), []).append(a)
    mapping = {
        "point": ids,
        "coordinate": [[xy[n][0] / 100, xy[n][1] / 100] for n in names],
        "type": [0] * len(names),
        "explored": [0] * len(names),
        "adjacency": adjacency,
        "goal": names.index("G"),
        "plan": {"path": [names.index(n) for n in plan]},
    }
    return mapping, {"events": [{"stage": "explore", "point": n} for n in order[1:]]}
