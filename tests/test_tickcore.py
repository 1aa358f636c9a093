"""The compiled tick core: the same runs as the pure-Python reference, bit for bit."""

from __future__ import annotations

import json
import math
import shutil
import sysconfig

import numpy as np
import pytest

from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.errors import InputError
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.robot import world as world_module
from linefollow_sim.robot.params import RobotParams
from linefollow_sim.robot.world import World, chosen_tick_core, tick_core_available
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import FirmwareSpec, RunSpec
from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES

needs_core = pytest.mark.skipif(not tick_core_available(), reason="compiled tick core not built")


def _compiler() -> str | None:
    cc = (sysconfig.get_config_var("CC") or "cc").split()[0]
    return shutil.which(cc)


def test_the_compiled_core_is_built_where_a_compiler_exists():
    # CI has gcc: a build that silently fell back would leave the fast path untested.
    if _compiler() is None:
        pytest.skip("no C compiler here: the pure-Python path is the one installed")
    assert tick_core_available()
    assert chosen_tick_core() == "compiled"


def _report(spec: RunSpec, core: str, monkeypatch) -> dict:
    monkeypatch.setenv(world_module.CORE_ENV, core)
    result = simulate(spec)
    assert result.tick_core == core
    report = build_report(result)
    assert f"({core} tick core, " in report.pop("generator")
    report.pop("wall_time_s")
    return json.loads(json.dumps(report))


@needs_core
@pytest.mark.parametrize(
    ("maze", "follower", "seed"),
    [
        ("paper_fig2.toml", "bangbang", 3),
        ("large_loop.toml", "pid", 7),
        ("corners.toml", "paper", 1),
    ],
)
def test_both_cores_give_bit_identical_reports(maze, follower, seed, monkeypatch):
    spec = RunSpec(
        load_maze(MAZES / maze),
        seed=seed,
        firmware=FirmwareSpec(params=MissionParams(follower=follower)),
    )
    python = _report(spec, "python", monkeypatch)
    compiled = _report(spec, "compiled", monkeypatch)
    assert python["status"] == "ok"
    assert compiled == python


@needs_core
def test_both_cores_agree_off_the_image_edge_and_after_a_placement(monkeypatch):
    # Near the raster's edge the IR array takes its per-sensor bounds-checked path; a
    # placement stops the wheels but keeps the encoder counts.
    floor = rasterise(load_maze(MAZES / "corners.toml"))
    x0, y0, _, _ = floor.extent_m
    readings = {}
    for core in ("python", "compiled"):
        w = World(
            RobotParams(), floor, (x0 + 0.004, y0 + 0.05, 2.0), np.random.default_rng(4), core=core
        )
        seen = []
        for i in range(300):
            w.set_duties(0.6, -0.2 if i < 150 else 0.9)
            w.advance(2)
            seen.append(w.sense())
            if i == 200:
                w.place((x0 + 0.1, y0 + 0.1, 0.5))
        readings[core] = seen
    assert readings["compiled"] == readings["python"]
    assert any(min(s[5]) != max(s[5]) for s in readings["python"])  # it read something


def test_an_unknown_or_missing_core_is_a_clear_error(monkeypatch):
    monkeypatch.setenv(world_module.CORE_ENV, "turbo")
    with pytest.raises(InputError, match="auto, python or compiled"):
        chosen_tick_core()
    monkeypatch.setattr(world_module, "TickCore", None)
    monkeypatch.setenv(world_module.CORE_ENV, "compiled")
    with pytest.raises(InputError, match="not built"):
        chosen_tick_core()
    monkeypatch.setenv(world_module.CORE_ENV, "auto")
    assert chosen_tick_core() == "python"  # falls back, and the report says so


def test_the_python_core_runs_without_the_extension(monkeypatch):
    monkeypatch.setattr(world_module, "TickCore", None)
    monkeypatch.delenv(world_module.CORE_ENV, raising=False)
    result = simulate(RunSpec(load_maze(MAZES / "corners.toml"), seed=2))
    assert result.tick_core == "python"
    assert result.status == "ok"
    assert math.isfinite(result.distance_m)


@needs_core
def test_the_loops_one_call_gives_the_frame_both_cores_give(monkeypatch):
    # drive_sense (the compiled core's tick(): advance, read, make the Frame in C) and
    # sense_frame return what drive + sense + Frame(...) return on the Python core.
    from linefollow_sim.controller.contract import Frame

    floor = rasterise(load_maze(MAZES / "corners.toml"))
    x0, y0, _, _ = floor.extent_m
    seen = {}
    for core in ("python", "compiled"):
        w = World(
            RobotParams(), floor, (x0 + 0.004, y0 + 0.05, 2.0), np.random.default_rng(4), core=core
        )
        got = [w.sense_frame(0.0, True)]
        for i in range(200):
            left, right = 0.6, (-0.2 if i < 100 else 0.9)
            got.append(w.drive_sense(2, left, right, (i + 1) * 0.002, i % 7 == 0))
        seen[core] = got
    assert seen["compiled"] == seen["python"]
    for *_, frame in seen["compiled"]:
        assert type(frame) is Frame and len(frame) == 5 and type(frame.ir_raw) is tuple
    assert [f.button for *_, f in seen["compiled"][1:8]] == [True] + [False] * 6
    assert seen["compiled"][-1][3].t_s == 0.4
    assert any(min(f.ir_raw) != max(f.ir_raw) for *_, f in seen["compiled"])


@needs_core
def test_the_core_makes_only_namedtuple_frames_from_checked_arguments():
    from linefollow_sim.robot._tickcore import TickCore

    floor = rasterise(load_maze(MAZES / "corners.toml"))
    x0, y0, _, _ = floor.extent_m
    w = World(RobotParams(), floor, (x0 + 0.1, y0 + 0.1, 0.0), np.random.default_rng(1))
    core = w._core
    assert isinstance(core, TickCore)
    for bad in (dict, int, object):  # not a tuple subclass without members
        with pytest.raises(TypeError, match="namedtuple"):
            core.set_frame_type(bad)
    with pytest.raises(TypeError, match="t_s: a float"):
        core.frame(1, False)
    with pytest.raises(TypeError, match="button: True or False"):
        core.tick(2, 0.0, 0.0, 0.004, 1)
    with pytest.raises(TypeError, match=r"tick\(n_steps"):
        core.tick(2, 0.0, 0.0)
