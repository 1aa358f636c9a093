"""The controller's compiled build (mypyc, at install) against its plain source: the same
reports bit for bit, the build named, the source chosen by LFS_PURE_CONTROLLER=1 or
where it is newer than its build."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import types
from pathlib import Path

import pytest

from linefollow_sim import controller_build
from linefollow_sim.controller_build import COMPILED_MODULES, PURE_ENV

ROOT = Path(__file__).resolve().parent.parent

_CHILD = r"""
import json, sys
from linefollow_sim.controller_build import controller_build
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import FirmwareSpec, RunSpec
from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.robot.params import RobotParams, load_robot_params
from linefollow_sim.track import load_maze
maze = load_maze(sys.argv[1])
params = MissionParams(follower=sys.argv[2], algorithm=sys.argv[3])
robot = load_robot_params(sys.argv[4]) if sys.argv[4] else RobotParams()
spec = RunSpec(maze, seed=2, robot=robot, firmware=FirmwareSpec(params=params))
report = build_report(simulate(spec))
report.pop("wall_time_s")
print(json.dumps({"build": controller_build(), "report": report}))
"""


def _run(pure: bool, maze: str, follower: str, algorithm: str, robot: str) -> dict:
    env = {k: v for k, v in os.environ.items() if k != PURE_ENV}
    if pure:
        env[PURE_ENV] = "1"
    proc = subprocess.run(
        [sys.executable, "-c", _CHILD, str(ROOT / "mazes" / maze), follower, algorithm, robot],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
        check=True,
    )
    return json.loads(proc.stdout.splitlines()[-1])


def test_this_install_runs_the_compiled_build() -> None:
    # pip install -e '.[test]' builds it here (mypy and gcc are had): not built is a failure.
    if os.environ.get(PURE_ENV) == "1":
        pytest.fail(f"{PURE_ENV}=1 is set: this test checks the compiled build")
    stale = controller_build.stale_modules()
    assert not stale, f"edited since the build (pip install -e . builds them again): {stale}"
    assert controller_build.controller_build() == "compiled"


@pytest.mark.parametrize(
    ("maze", "follower", "algorithm", "robot"),
    [
        ("paper_fig2.toml", "pid", "mapping", ""),
        ("tree_deep.toml", "bangbang", "preference", ""),
        # The race's and the follow mode's phases (plain Python) on the compiled mission.
        ("circuit.toml", "pid", "race", ""),
        ("contest/contest_19mm.toml", "pid", "follow", ""),
        # RC sensors (floats where an ADC gives ints) and a staggered array.
        ("paper_fig2.toml", "paper", "mapping", "robots/pololu-3pi-2040.toml"),
    ],
)
def test_the_compiled_and_the_source_controller_report_the_same(
    maze: str, follower: str, algorithm: str, robot: str
) -> None:
    robot = str(ROOT / robot) if robot else ""
    compiled = _run(False, maze, follower, algorithm, robot)
    pure = _run(True, maze, follower, algorithm, robot)
    assert (compiled["build"], pure["build"]) == ("compiled", "python")
    a, b = compiled["report"], pure["report"]
    assert a.pop("generator").endswith("compiled controller)")
    assert b.pop("generator").endswith("python controller)")
    assert a["status"] == "ok"
    assert a == b


def test_a_source_newer_than_its_build_runs_instead(tmp_path: Path, monkeypatch) -> None:  # noqa: ANN001
    name = COMPILED_MODULES[0]
    src = tmp_path.joinpath(*name.split(".")).with_suffix(".py")
    src.parent.mkdir(parents=True)
    built = src.with_suffix(controller_build.importlib.machinery.EXTENSION_SUFFIXES[0])
    built.write_bytes(b"")
    src.write_text("")
    monkeypatch.setattr(controller_build, "_ROOT", tmp_path)
    monkeypatch.delenv(PURE_ENV, raising=False)
    os.utime(built, (1_000_000, 1_000_000))
    assert controller_build._stale(name)
    spec = controller_build._SourceFirst().find_spec(name, None)
    assert spec is not None and spec.origin == str(src)
    os.utime(built, None)  # built after the edit: the build runs
    os.utime(src, (1_000_000, 1_000_000))
    assert controller_build._SourceFirst().find_spec(name, None) is None


def test_one_stale_module_makes_every_compiled_module_run_its_source(
    tmp_path: Path,
    monkeypatch,  # noqa: ANN001
) -> None:
    # The builds call each other's compiled code directly: an edited module's source
    # loaded alone would not run where a compiled caller uses it.
    stale, other = COMPILED_MODULES[0], COMPILED_MODULES[-1]
    for name in (stale, other):
        src = tmp_path.joinpath(*name.split(".")).with_suffix(".py")
        src.parent.mkdir(parents=True, exist_ok=True)
        src.write_text("")
        built = src.with_suffix(controller_build.importlib.machinery.EXTENSION_SUFFIXES[0])
        built.write_bytes(b"")
        if name == stale:
            os.utime(built, (1_000_000, 1_000_000))
    monkeypatch.setattr(controller_build, "_ROOT", tmp_path)
    monkeypatch.delenv(PURE_ENV, raising=False)
    assert controller_build.stale_modules() == [stale]
    finder = controller_build._SourceFirst()
    spec = finder.find_spec(other, None)
    assert spec is not None and spec.origin == str(controller_build._source(other))


# Class attributes the controller reads through its instances only (self.SKIP_M, a
# phase's name): in the build an instance default, unreadable through the class. Any
# other must read the same.
PHASES = (
    "Follow",
    "Crossing",
    "ToCentre",
    "Stop",
    "BackUp",
    "Turn",
    "EndZone",
    "Reverse",
    "Calibrate",
)
INSTANCE_DEFAULTS = (
    {("LineAxis", "SKIP_M"), ("RaceNavigator", "name")}
    | {(f"{p}Phase", "name") for p in PHASES}
    | {("RacePhase", a) for a in ("name", "BACK_DUTY", "SWEEP_DUTY", "SWEEP_RAD")}
)


def test_the_builds_classes_read_as_the_sources_do() -> None:
    """mypyc turns a class attribute into an instance slot unless it is declared ClassVar:
    every class attribute of a compiled module must read the same through its class (or,
    for :data:`INSTANCE_DEFAULTS`, through an instance)."""
    import importlib
    import importlib.util
    import inspect

    for name in COMPILED_MODULES:
        built = importlib.import_module(name)
        spec = importlib.util.spec_from_file_location("_source_of_" + name, _source(name))
        assert spec is not None and spec.loader is not None
        source = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = source  # (a dataclass's annotations resolve through it)
        try:
            spec.loader.exec_module(source)
        finally:
            del sys.modules[spec.name]
        for cls_name, cls in vars(source).items():
            if not inspect.isclass(cls) or cls.__module__ != source.__name__:
                continue
            for attr, value in vars(cls).items():
                if attr.startswith("__") or callable(value) or isinstance(value, property):
                    continue
                if isinstance(value, (types.MemberDescriptorType, classmethod, staticmethod)):
                    continue  # a __slots__ entry, a method
                if (cls_name, attr) in INSTANCE_DEFAULTS:
                    continue
                if attr in getattr(cls, "__dataclass_fields__", {}):
                    continue  # a dataclass field's default: an instance's, by construction
                assert getattr(getattr(built, cls_name), attr) == value, (name, cls_name, attr)
    from linefollow_sim.controller.mission.following import FollowPhase
    from linefollow_sim.controller.mission.motion import LineAxis

    assert LineAxis(0.1, 0.04).SKIP_M == 0.01
    assert FollowPhase().name == "follow"


def _source(name: str) -> Path:
    return ROOT.joinpath(*name.split(".")).with_suffix(".py")
